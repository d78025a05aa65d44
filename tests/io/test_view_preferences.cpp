// The view preferences on disk: round trip, a missing file or key, unknown keys, and broken
// files named in one line with the key at fault.
#include "io/view_preferences.h"

#include "io/autosave.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace curvedit::io {
namespace {

using test::TempDir;
using test::writeText;

TEST(ViewPreferences, LiveInTheStateDirectory) { EXPECT_EQ(viewPreferencesPath(), stateDirectory() / "view.json"); }

TEST(ViewPreferences, RoundTripOfTheSetFieldsOnly) {
    TempDir dir;
    const auto file = dir / "state/curvedit/view.json";
    ViewPreferences prefs;
    prefs.hull = true;
    prefs.basisPanel = false;
    prefs.grid = true;
    prefs.inspectorWidth = 287.5;
    ASSERT_TRUE(writeViewPreferences(file, prefs).ok());
    auto back = readViewPreferences(file);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, prefs);
    EXPECT_FALSE(back->controlPolygon) << "unset stays unset: the editor's default";
}

TEST(ViewPreferences, AMissingFileOrKeyLeavesTheDefaultsAndUnknownKeysAreIgnored) {
    TempDir dir;
    auto none = readViewPreferences(dir / "view.json");
    ASSERT_TRUE(none.ok());
    EXPECT_EQ(*none, ViewPreferences{});
    writeText(dir / "view.json", R"({"view": {"grid": false, "later": [1, 2]}, "other": 3})");
    auto some = readViewPreferences(dir / "view.json");
    ASSERT_TRUE(some.ok()) << some.error().message;
    EXPECT_EQ(some->grid, std::optional<bool>(false));
    EXPECT_FALSE(some->hull);
}

TEST(ViewPreferences, ABrokenFileIsNamedWithWhatIsWrong) {
    TempDir dir;
    const auto file = dir / "view.json";
    const std::pair<const char*, const char*> cases[] = {
        {"{not json", "not JSON"},
        {R"({"recent": []})", "expected {\"view\": {...}}"},
        {R"({"view": {"hull": 1}})", "view.hull is not true or false"},
        {R"({"view": {"inspectorWidth": -5}})", "view.inspectorWidth is not a width"},
        {R"({"view": {"inspectorWidth": "wide"}})", "view.inspectorWidth is not a width"},
    };
    for (const auto& [text, problem] : cases) {
        writeText(file, text);
        auto r = readViewPreferences(file);
        ASSERT_FALSE(r.ok()) << text;
        EXPECT_EQ(r.error().message.find(file.string()), 0u) << r.error().message;
        EXPECT_NE(r.error().message.find(problem), std::string::npos) << r.error().message;
    }
}

}  // namespace
}  // namespace curvedit::io
