// Atomic saving (issue 4 section 3): a save either happens whole or not at all, whatever stops it
// (SIGKILL at a random moment, a full disk, no permission, a vanished folder), and says why.
#include "io/file_io.h"
#include "io/json_format.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <random>
#include <sys/resource.h>
#include <sys/stat.h>
#include <thread>

namespace curvedit::io {
namespace {

using test::readText;
using test::TempDir;
using test::writeText;

/// A document of n points in one polyline; different seeds give different numbers.
model::Document bigDocument(int n, double seed) {
    model::Document d;
    core::CurveSpec s;
    s.type = core::CurveType::Polyline;
    for (int i = 0; i < n; ++i) s.points.push_back({i * 0.1 + seed, seed * 3.0 + i / 7.0});
    d.curves.push_back({"line " + std::to_string(seed), s, ""});
    return d;
}

/// Files in the folder other than the ones named: leftovers of an interrupted save.
std::vector<std::string> strayFiles(const TempDir& dir, const std::vector<std::string>& expected) {
    std::vector<std::string> stray;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        const std::string name = entry.path().filename().string();
        if (std::find(expected.begin(), expected.end(), name) == expected.end()) stray.push_back(name);
    }
    return stray;
}

TEST(AtomicSave, WritesTheContentAndLeavesNoTempFile) {
    TempDir dir;
    ASSERT_TRUE(writeFileAtomically(dir / "a.txt", "hello").ok());
    EXPECT_EQ(readText(dir / "a.txt"), "hello");
    ASSERT_TRUE(writeFileAtomically(dir / "a.txt", "bye").ok());
    EXPECT_EQ(readText(dir / "a.txt"), "bye");
    EXPECT_TRUE(strayFiles(dir, {"a.txt"}).empty());
}

TEST(AtomicSave, KeepsThePermissionsOfTheOldFile) {
    TempDir dir;
    writeText(dir / "a.txt", "old");
    ASSERT_EQ(::chmod((dir / "a.txt").c_str(), 0640), 0);
    ASSERT_TRUE(writeFileAtomically(dir / "a.txt", "new").ok());
    struct stat st {};
    ASSERT_EQ(::stat((dir / "a.txt").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
}

TEST(AtomicSave, ReplacesTheTargetOfASymbolicLinkAndKeepsTheLink) {
    TempDir dir;
    writeText(dir / "real.txt", "old");
    std::filesystem::create_symlink("real.txt", dir / "link.txt");
    ASSERT_TRUE(writeFileAtomically(dir / "link.txt", "new").ok());
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.txt"));
    EXPECT_EQ(readText(dir / "real.txt"), "new");
}

TEST(AtomicSave, FolderGoneSaysWhy) {
    TempDir dir;
    auto r = writeFileAtomically(dir / "gone" / "a.json", "x");
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "cannot save " + (dir / "gone" / "a.json").string() + ": No such file or directory");
    // There was no old file to keep: the message does not promise one.
    EXPECT_CONTAINS(r.error().message, "; nothing was written");
    EXPECT_EQ(r.error().message.find("old file"), std::string::npos) << r.error().message;
}

TEST(AtomicSave, RefusesToReplaceAFolder) {
    TempDir dir;
    std::filesystem::create_directory(dir / "sub");
    auto r = writeFileAtomically(dir / "sub", "x");
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "it is a directory");
}

TEST(AtomicSave, NoPermissionKeepsTheOldFile) {
    TempDir dir;
    writeText(dir / "a.json", "old");
    // Root: a folder only root may write to, tried as "nobody". Others: a folder of their own
    // that they may not write to.
    ASSERT_EQ(::chmod(dir.path().c_str(), ::geteuid() == 0 ? 0755 : 0555), 0);
    const std::string m = test::inChild([&] {
        if (::geteuid() == 0 && !test::becomeNobody()) return std::string("cannot drop privileges");
        auto r = writeFileAtomically(dir / "a.json", "new");
        return r.ok() ? std::string("saved") : r.error().message;
    });
    EXPECT_CONTAINS(m, "Permission denied");
    EXPECT_EQ(readText(dir / "a.json"), "old");
}

TEST(AtomicSave, FullDiskSimulatedWithRlimitFsizeKeepsTheOldFile) {
    TempDir dir;
    const auto path = dir / "doc.json";
    const model::Document oldDoc = bigDocument(10, 1.0);
    ASSERT_TRUE(saveDocument(oldDoc, path).ok());
    const std::string oldText = readText(path);
    const std::string m = test::inChild([&] {
        // Files may not grow past 4 KiB; write() then fails with EFBIG instead of the signal.
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{4096, 4096};
        if (::setrlimit(RLIMIT_FSIZE, &limit) != 0) return std::string("setrlimit failed");
        auto r = saveDocument(bigDocument(5000, 2.0), path);
        return r.ok() ? std::string("saved") : r.error().message;
    });
    EXPECT_CONTAINS(m, "cannot save " + path.string() + ": File too large (writing ");
    EXPECT_CONTAINS(m, "the old file is unchanged");
    EXPECT_EQ(readText(path), oldText);
    EXPECT_TRUE(strayFiles(dir, {"doc.json"}).empty()) << "the temp file was left behind";
}

TEST(AtomicSave, NonFiniteDocumentIsRefusedAndTheOldFileKept) {
    TempDir dir;
    const auto path = dir / "doc.json";
    ASSERT_TRUE(saveDocument(bigDocument(3, 1.0), path).ok());
    const std::string oldText = readText(path);
    model::Document bad = bigDocument(3, 2.0);
    bad.curves[0].spec.points[1].x = std::nan("");
    auto r = saveDocument(bad, path);
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "cannot save " + path.string());
    EXPECT_EQ(readText(path), oldText);
}

TEST(AtomicSave, SaveLoadSaveIsByteIdenticalOnDisk) {
    TempDir dir;
    ASSERT_TRUE(saveDocument(bigDocument(100, 0.3), dir / "a.json").ok());
    auto loaded = loadDocument(dir / "a.json");
    ASSERT_TRUE(loaded.ok());
    ASSERT_TRUE(saveDocument(loaded.value(), dir / "b.json").ok());
    EXPECT_EQ(readText(dir / "a.json"), readText(dir / "b.json"));
}

TEST(AtomicSave, SigkillAtOneHundredRandomMomentsNeverLeavesAMix) {
    TempDir dir;
    const auto path = dir / "doc.json";
    // Big enough that a save takes a while, so that many kills land inside one.
    const model::Document oldDoc = bigDocument(4000, 1.0);
    const model::Document newDoc = bigDocument(4000, 2.0);
    ASSERT_TRUE(saveDocument(oldDoc, path).ok());
    const std::string oldText = readText(path);
    const std::string newText = serializeDocument(newDoc).value();

    // How long one save takes here: the kills are spread over about two of them. The child saves
    // the texts serialized beforehand, so that the kills fall into the file work, not into the
    // building of the text in memory (which cannot touch the file).
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE(writeFileAtomically(path, oldText).ok());
    const auto saveMicros = std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start).count();

    std::mt19937 random(20261213);
    std::uniform_int_distribution<long> delay(0, 2 * saveMicros + 200);
    int sawOld = 0, sawNew = 0, killedMidSave = 0;
    for (int i = 0; i < 100; ++i) {
        const pid_t pid = ::fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            // Alternate so the file's content at the kill is either version.
            for (;;) {
                (void)writeFileAtomically(path, newText);
                (void)writeFileAtomically(path, oldText);
            }
        }
        std::this_thread::sleep_for(std::chrono::microseconds(delay(random)));
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status));

        auto loaded = loadDocument(path);
        ASSERT_TRUE(loaded.ok()) << "after kill " << i << ": " << loaded.error().message;
        const std::string text = readText(path);
        ASSERT_TRUE(text == oldText || text == newText) << "after kill " << i << " the file is a mix";
        (text == oldText ? sawOld : sawNew) += 1;
        // A temp file left behind means the kill struck in the middle of a save.
        for (const std::string& stray : strayFiles(dir, {"doc.json"})) {
            ++killedMidSave;
            std::filesystem::remove(dir / stray);
        }
    }
    // The test only means something if kills did land inside saves.
    EXPECT_GT(killedMidSave, 10);
    EXPECT_GT(sawOld + sawNew, 0);
    std::cout << "kills inside a save: " << killedMidSave << ", old seen " << sawOld << ", new seen " << sawNew
              << ", one save " << saveMicros << " us\n";
}

TEST(ReadFile, ReadsWholeFilesAndRefusesLargeOnes) {
    TempDir dir;
    writeText(dir / "a", std::string(5000, 'x'));
    auto r = readFileLimited(dir / "a", 5000);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->size(), 5000u);
    auto big = readFileLimited(dir / "a", 4999);
    ASSERT_FALSE(big.ok());
    EXPECT_CONTAINS(big.error().message, "the file is 4.9 KiB, over the limit of 4.9 KiB");
}

}  // namespace
}  // namespace curvedit::io
