// Recovery files: their two places, the metadata key that never leaks into the document,
// discovery after a crash (a writer killed with SIGKILL), and removal.
#include "io/autosave.h"

#include "io/json_format.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <ctime>
#include <sys/stat.h>
#include <thread>

namespace curvedit::io {
namespace {

using test::TempDir;

model::Document sample(double shift) {
    model::Document d;
    core::CurveSpec s;
    s.type = core::CurveType::Polyline;
    s.points = {{shift, 0}, {100, 200}, {300, 100}};
    d.curves.push_back({"line", s, R"({"color":"red"})"});
    // Written as the user wrote it: a recovery must not turn 2.50 into 2.5 or reorder keys.
    d.extraJson = R"({"view":{"zoom":2.50,"id":12345678901234567890123},"a":1})";
    return d;
}

class Autosave : public ::testing::Test {
protected:
    void SetUp() override {
        const char* old = std::getenv("XDG_STATE_HOME");
        m_oldState = old ? std::optional<std::string>(old) : std::nullopt;
        ::setenv("XDG_STATE_HOME", (m_dir / "state").c_str(), 1);
        std::filesystem::create_directory(m_dir / "docs");
    }
    void TearDown() override {
        if (m_oldState) ::setenv("XDG_STATE_HOME", m_oldState->c_str(), 1);
        else ::unsetenv("XDG_STATE_HOME");
    }
    TempDir m_dir;
    std::optional<std::string> m_oldState;
};

TEST_F(Autosave, StateDirectoryFollowsXdg) {
    EXPECT_EQ(stateDirectory(), m_dir / "state" / "curvedit");
    ::setenv("XDG_STATE_HOME", "relative/is/ignored", 1);
    EXPECT_EQ(stateDirectory().filename(), "curvedit");
    EXPECT_NE(stateDirectory().string().find(".local/state"), std::string::npos);
}

TEST_F(Autosave, RecoveryBesideTheDocumentRoundTripsWithoutTheMetadata) {
    const auto docPath = m_dir / "docs" / "arch.json";
    const auto recovery = recoveryPathFor(docPath);
    EXPECT_EQ(recovery, m_dir / "docs" / ".arch.json.recovery");
    EXPECT_FALSE(findRecovery(docPath));
    ASSERT_TRUE(writeRecovery(sample(1), docPath, recovery).ok());
    // It is an ordinary document too.
    EXPECT_TRUE(loadDocument(recovery).ok());
    const auto found = findRecovery(docPath);
    ASSERT_TRUE(found);
    EXPECT_EQ(found->path, recovery);
    ASSERT_TRUE(found->document);
    EXPECT_EQ(*found->document, docPath);
    EXPECT_GT(found->savedAt, 1'600'000'000);
    RecoveryFile info;
    auto doc = readRecovery(recovery, &info);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    EXPECT_TRUE(doc.value() == sample(1)) << doc->extraJson;
    ASSERT_TRUE(removeRecovery(recovery).ok());
    EXPECT_FALSE(findRecovery(docPath));
    EXPECT_TRUE(removeRecovery(recovery).ok()) << "removing twice is fine";
}

TEST_F(Autosave, ReadOnlyFolderFallsBackToTheStateDirectory) {
    const auto docPath = m_dir / "docs" / "arch.json";
    ASSERT_EQ(::chmod((m_dir / "docs").c_str(), 0555), 0);
    ASSERT_EQ(::chmod(m_dir.path().c_str(), 0777), 0);
    const std::string answer = test::inChild([&] {
        if (::geteuid() == 0 && !test::becomeNobody()) return std::string("cannot drop privileges");
        const auto recovery = recoveryPathFor(docPath);
        if (recovery.parent_path() != m_dir / "state" / "curvedit") return "wrong place: " + recovery.string();
        if (auto r = writeRecovery(sample(2), docPath, recovery); !r.ok()) return r.error().message;
        const auto found = findRecovery(docPath);
        return found && found->path == recovery ? std::string("ok") : std::string("not found");
    });
    EXPECT_EQ(answer, "ok");
}

TEST_F(Autosave, UntitledRecoveriesAreListedNewestFirst) {
    EXPECT_TRUE(findUntitledRecoveries().empty());
    const auto a = untitledRecoveryPath(), b = untitledRecoveryPath();
    EXPECT_NE(a, b);
    ASSERT_TRUE(writeRecovery(sample(1), std::nullopt, a).ok());
    ASSERT_TRUE(writeRecovery(sample(2), std::nullopt, b).ok());
    const auto list = findUntitledRecoveries();
    ASSERT_EQ(list.size(), 2u);
    EXPECT_FALSE(list[0].document);
    EXPECT_GE(list[0].savedAt, list[1].savedAt);
    struct stat st {};
    ASSERT_EQ(::stat((m_dir / "state" / "curvedit").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u);
}

TEST_F(Autosave, TheOfferNamesTheDocumentAndTheTime) {
    const char* oldTz = std::getenv("TZ");
    const std::optional<std::string> savedTz = oldTz ? std::optional<std::string>(oldTz) : std::nullopt;
    ::setenv("TZ", "UTC", 1);
    ::tzset();
    EXPECT_EQ(savedAtText(1700000000), "2023-11-14 22:13:20");
    EXPECT_EQ(savedAtText(0), "an unknown time");
    const RecoveryFile untitled{m_dir / "state" / "untitled-1.recovery", std::nullopt, 1700000000, std::nullopt};
    EXPECT_EQ(describeRecovery(untitled), "unsaved changes to an untitled document from 2023-11-14 22:13:20 in " +
                                              (m_dir / "state" / "untitled-1.recovery").string());
    if (savedTz) ::setenv("TZ", savedTz->c_str(), 1);
    else ::unsetenv("TZ");
    ::tzset();

    const auto docPath = m_dir / "docs" / "arch.json";
    ASSERT_TRUE(writeRecovery(sample(1), docPath, recoveryPathFor(docPath)).ok());
    const auto found = findRecovery(docPath);
    ASSERT_TRUE(found);
    const std::string line = describeRecovery(*found);
    EXPECT_CONTAINS(line, "unsaved changes to " + std::filesystem::weakly_canonical(docPath).string() + " from ");
    EXPECT_CONTAINS(line, " in " + recoveryPathFor(docPath).string());
    EXPECT_EQ(line.find("unknown"), std::string::npos) << line;
}

// A recovery file written as the editor is stopped by a signal says so, and the offer repeats
// it; an autosave left by a crash says nothing of the kind.
TEST_F(Autosave, ARecoveryWrittenOnAStopSignalNamesTheSignal) {
    const auto docPath = m_dir / "docs" / "arch.json";
    ASSERT_TRUE(writeRecovery(sample(1), docPath, recoveryPathFor(docPath)).ok());
    auto found = findRecovery(docPath);
    ASSERT_TRUE(found);
    EXPECT_FALSE(found->stoppedBy);
    EXPECT_EQ(describeRecovery(*found).find("stopped"), std::string::npos);
    ASSERT_TRUE(writeRecovery(sample(2), docPath, recoveryPathFor(docPath), std::string("SIGTERM")).ok());
    found = findRecovery(docPath);
    ASSERT_TRUE(found);
    EXPECT_EQ(found->stoppedBy, std::optional<std::string>("SIGTERM"));
    EXPECT_CONTAINS(describeRecovery(*found), " (kept when curvedit was stopped by SIGTERM) in ");
    RecoveryFile info;
    auto doc = readRecovery(found->path, &info);
    ASSERT_TRUE(doc.ok());
    EXPECT_TRUE(doc.value() == sample(2)) << "the metadata stays out of the document: " << doc->extraJson;
}

TEST_F(Autosave, NotARecoveryFile) {
    const auto docPath = m_dir / "docs" / "plain.json";
    ASSERT_TRUE(saveDocument(sample(1), docPath).ok());
    auto r = readRecovery(docPath);
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "not a recovery file");
}

TEST_F(Autosave, AWriterKilledAtAnyMomentLeavesAReadableRecovery) {
    const auto docPath = m_dir / "docs" / "arch.json";
    const auto recovery = recoveryPathFor(docPath);
    ASSERT_TRUE(writeRecovery(sample(0), docPath, recovery).ok());
    for (int i = 0; i < 20; ++i) {
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            for (int k = 1;; ++k) (void)writeRecovery(sample(k), docPath, recovery);
        }
        std::this_thread::sleep_for(std::chrono::microseconds(500 + 731 * i));
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
        const auto found = findRecovery(docPath);
        ASSERT_TRUE(found) << "kill " << i;
        EXPECT_TRUE(readRecovery(found->path).ok()) << "kill " << i;
    }
}

}  // namespace
}  // namespace curvedit::io
