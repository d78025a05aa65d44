// Replays every input in tests/io/regressions (crashes the fuzzers found, and hostile inputs
// kept on purpose) through the same property checks the fuzz targets apply. Under the ASan +
// UBSan build a memory error in any of them fails this test as well.
#include "../../fuzz/fuzz_checks.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

namespace curvedit::io {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> inputs(const std::string& kind) {
    std::vector<fs::path> files;
    const fs::path dir = fs::path(CURVEDIT_SOURCE_DIR) / "tests" / "io" / "regressions" / kind;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(Regressions, DocumentInputs) {
    const auto files = inputs("document");
    EXPECT_FALSE(files.empty());
    for (const auto& f : files) EXPECT_EQ(fuzz::checkDocumentInput(test::readText(f)), "") << f;
}

TEST(Regressions, SvgInputs) {
    const auto files = inputs("svg");
    EXPECT_FALSE(files.empty());
    for (const auto& f : files) EXPECT_EQ(fuzz::checkSvgInput(test::readText(f)), "") << f;
}

}  // namespace
}  // namespace curvedit::io
