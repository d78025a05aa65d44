// The Open Recent list on disk: round trip, a missing file, broken ones named in one line, the
// cap, and the private folder it creates.
#include "io/recent_files.h"

#include "io/autosave.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

namespace curvedit::io {
namespace {

using test::TempDir;
using test::writeText;

TEST(RecentFiles, LiveInTheStateDirectory) {
    EXPECT_EQ(recentFilesPath(), stateDirectory() / "recent.json");
}

TEST(RecentFiles, RoundTripNewestFirstInAPrivateFolderItCreates) {
    TempDir dir;
    const auto file = dir / "state/curvedit/recent.json";
    const std::vector<std::string> list = {"/docs/b.json", "/docs/a.json", "/other place/ü.json"};
    ASSERT_TRUE(writeRecentFiles(file, list).ok());
    struct stat st {};
    ASSERT_EQ(::stat(file.parent_path().c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0700u);
    auto back = readRecentFiles(file);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, list);
}

TEST(RecentFiles, AMissingFileIsAnEmptyList) {
    TempDir dir;
    auto list = readRecentFiles(dir / "nothing.json");
    ASSERT_TRUE(list.ok());
    EXPECT_TRUE(list->empty());
}

TEST(RecentFiles, KeepsAtMostEight) {
    TempDir dir;
    std::vector<std::string> many;
    for (int i = 0; i < 12; ++i) many.push_back("/d/" + std::to_string(i) + ".json");
    ASSERT_TRUE(writeRecentFiles(dir / "r.json", many).ok());
    auto back = readRecentFiles(dir / "r.json");
    ASSERT_TRUE(back.ok());
    ASSERT_EQ(back->size(), kMaxRecentFiles);
    EXPECT_EQ(back->front(), "/d/0.json");
    writeText(dir / "long.json", R"({"recent": ["/1","/2","/3","/4","/5","/6","/7","/8","/9"]})");
    auto cut = readRecentFiles(dir / "long.json");
    ASSERT_TRUE(cut.ok());
    EXPECT_EQ(cut->size(), kMaxRecentFiles);
}

TEST(RecentFiles, BrokenFilesAreOneLineNamingTheFileAndTheProblem) {
    TempDir dir;
    const struct {
        const char* text;
        const char* problem;
    } cases[] = {
        {"{\"recent\": [\"/a.json\"", "not JSON"},
        {"[\"/a.json\"]", "expected {\"recent\": [paths]}"},
        {"{\"recent\": \"/a.json\"}", "expected {\"recent\": [paths]}"},
        {"{\"recent\": [\"/a.json\", 3]}", "recent[1] is not a path"},
        {"{\"recent\": [\"\"]}", "recent[0] is not a path"},
    };
    for (const auto& c : cases) {
        const auto file = dir / "recent.json";
        writeText(file, c.text);
        auto list = readRecentFiles(file);
        ASSERT_FALSE(list.ok()) << c.text;
        EXPECT_CONTAINS(list.error().message, file.string());
        EXPECT_CONTAINS(list.error().message, c.problem);
        EXPECT_EQ(list.error().message.find('\n'), std::string::npos);
    }
}

TEST(RecentFiles, AFolderInTheWayIsAnErrorNotACrash) {
    TempDir dir;
    writeText(dir / "blocker", "a file where the folder should be");
    auto status = writeRecentFiles(dir / "blocker/curvedit/recent.json", {"/a.json"});
    ASSERT_FALSE(status.ok());
    EXPECT_CONTAINS(status.error().message, "recent.json");
}

}  // namespace
}  // namespace curvedit::io
