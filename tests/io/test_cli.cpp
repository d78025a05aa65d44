// The document subcommands end to end through CLI11, as main() runs them: output, exit codes
// (0 success, 1 bad input with one line on stderr, 2 usage error) and round-trip numbers.
// src/app is compiled into the executable only, so this test compiles the commands itself.
#include "app/cli_document_commands.cpp"

#include "core/curve.h"
#include "io/json_format.h"
#include "io/svg_import.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <sstream>

namespace curvedit::app {
namespace {

using io::test::TempDir;

struct Outcome {
    int code = -1;
    std::string out;
    std::string err;
};

/// Parses args exactly as main() does and returns the exit code and the printed text.
Outcome run(std::vector<std::string> args) {
    args.insert(args.begin(), "curvedit");
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    CLI::App cli{"curvedit", "curvedit"};
    cli.require_subcommand(1);
    std::ostringstream out, err;
    Outcome r;
    addDocumentCommands(cli, r.code, out, err);
    try {
        cli.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::ParseError& e) {
        const int code = cli.exit(e, out, err);
        r.code = code == 0 ? 0 : 2;
    }
    r.out = out.str();
    r.err = err.str();
    return r;
}

const char* kDoc = R"({"format": "curvedit", "version": 1, "curves": [
  {"name": "arch", "type": "bspline", "degree": 3, "knots": "clamped", "points": [[0,0],[100,200],[300,200],[400,0],[500,100]]},
  {"name": "wave", "type": "catmull-rom", "points": [[0,0],[100,100],[200,0],[300,100]]}]})";

class Cli : public ::testing::Test {
protected:
    void SetUp() override { io::test::writeText(m_dir / "doc.json", kDoc); }
    std::string doc() const { return (m_dir / "doc.json").string(); }
    TempDir m_dir;
};

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
    return out;
}

TEST_F(Cli, SampleCountPrintsExactRoundTripPoints) {
    const Outcome r = run({"sample", doc(), "--count", "7"});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 9u);
    EXPECT_EQ(rows[0], "x,y,t");
    auto curve = core::makeCurve(io::parseDocument(kDoc, "d")->curves[0].spec);
    ASSERT_TRUE(curve.ok());
    for (std::size_t i = 1; i < rows.size(); ++i) {
        double x = 0, y = 0, t = 0;
        ASSERT_EQ(std::sscanf(rows[i].c_str(), "%lf,%lf,%lf", &x, &y, &t), 3) << rows[i];
        EXPECT_EQ(t, i == 8 ? curve->domain().t1 : curve->domain().t0 + curve->domain().length() * (static_cast<double>(i - 1) / 7));
        EXPECT_EQ(x, curve->point(t).x) << "not the shortest round-trip form: " << rows[i];
        EXPECT_EQ(y, curve->point(t).y);
    }
    EXPECT_EQ(rows[1], "0,0,0");
    EXPECT_EQ(rows[8], "500,100,2");  // clamped: ends at the last point; t is the knot value
}

TEST_F(Cli, SampleByNameOrIndexAsJson) {
    const Outcome byName = run({"sample", doc(), "--curve", "wave", "--count", "3", "--format", "json"});
    ASSERT_EQ(byName.code, 0) << byName.err;
    const Outcome byIndex = run({"sample", doc(), "--curve", "1", "--count", "3", "--format", "json"});
    EXPECT_EQ(byName.out, byIndex.out);
    EXPECT_NE(byName.out.find("{\"curve\": \"wave\", \"columns\": [\"x\", \"y\", \"t\"], \"vertices\": ["), std::string::npos) << byName.out;
    EXPECT_NE(byName.out.find("[300, 100, 3]"), std::string::npos) << byName.out;  // segments meet at integers
}

TEST_F(Cli, SampleToleranceGivesTheAdaptivePolyline) {
    const Outcome coarse = run({"sample", doc(), "--tolerance", "1"});
    const Outcome fine = run({"sample", doc(), "--tolerance", "0.001"});
    ASSERT_EQ(coarse.code, 0) << coarse.err;
    ASSERT_EQ(fine.code, 0) << fine.err;
    EXPECT_GT(lines(fine.out).size(), lines(coarse.out).size());
    EXPECT_EQ(lines(coarse.out).front(), "x,y,t");
    EXPECT_EQ(lines(coarse.out).back(), "500,100,2");
}

TEST_F(Cli, BadInputExitsOneWithOneLine) {
    const Outcome missing = run({"sample", doc(), "--curve", "nope", "--count", "3"});
    EXPECT_EQ(missing.code, 1);
    EXPECT_EQ(missing.err, "curvedit sample: " + doc() + ": no curve named or numbered \"nope\" (the curves: 0 \"arch\", 1 \"wave\")\n");
    io::test::writeText(m_dir / "bad.json", R"({"format": "curvedit", "version": 1, "curves": [{"type": "bspline", "degree": 2.7, "points": []}]})");
    for (const char* command : {"sample", "check", "export"}) {
        std::vector<std::string> args = {command, (m_dir / "bad.json").string()};
        if (std::string(command) == "sample") args.insert(args.end(), {"--count", "2"});
        if (std::string(command) == "export") args.insert(args.end(), {"-o", (m_dir / "x.svg").string()});
        const Outcome r = run(args);
        EXPECT_EQ(r.code, 1) << command;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find("bad.json: curves[0].degree: the number 2.7 is not a whole number"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(m_dir / "x.svg"));
    EXPECT_EQ(run({"check", (m_dir / "none.json").string()}).code, 1);
}

TEST_F(Cli, ToleranceErrorsPrintTheShortestNumber) {
    // Coordinates up to 500 need a tolerance of at least 5e-7: 1e-12 is refused by the flattener,
    // and its message must show the number in shortest round-trip form (not "0.000000"; to_chars
    // writes 0.0001 as "1e-04", one character shorter).
    const Outcome tiny = run({"sample", doc(), "--tolerance", "1e-12"});
    EXPECT_EQ(tiny.code, 1);
    EXPECT_EQ(tiny.err, "curvedit sample: " + doc() + ": curve \"arch\": tolerance 1e-12 is below what double precision "
                        "can prove at coordinates up to 500 (needs >= 1e-9 of them)\n");
    io::test::writeText(m_dir / "far.json", R"({"format": "curvedit", "version": 1, "curves": [
      {"name": "far", "type": "polyline", "points": [[0,0],[1234567.5,0]]}]})");
    const Outcome far = run({"sample", (m_dir / "far.json").string(), "--tolerance", "0.0001"});
    EXPECT_EQ(far.code, 1);
    EXPECT_NE(far.err.find("tolerance 1e-04 is below what double precision can prove at coordinates up to 1234567.5"),
              std::string::npos) << far.err;
}

TEST_F(Cli, UsageErrorsExitTwo) {
    EXPECT_EQ(run({"sample", doc()}).code, 2);  // neither --count nor --tolerance
    EXPECT_EQ(run({"sample", doc(), "--count", "3", "--tolerance", "1"}).code, 2);
    EXPECT_EQ(run({"sample", doc(), "--count", "0"}).code, 2);
    EXPECT_EQ(run({"sample", doc(), "--count", "x"}).code, 2);
    EXPECT_EQ(run({"sample", doc(), "--tolerance", "-1"}).code, 2);
    EXPECT_EQ(run({"sample", doc(), "--count", "3", "--format", "xml"}).code, 2);
    EXPECT_EQ(run({"export", doc()}).code, 2);  // -o missing
    EXPECT_EQ(run({"check"}).code, 2);
    EXPECT_EQ(run({"check", doc(), "--bogus"}).code, 2);
}

TEST_F(Cli, HelpForEachCommand) {
    for (const char* command : {"sample", "export", "import", "check"}) {
        const Outcome r = run({command, "--help"});
        EXPECT_EQ(r.code, 0) << command;
        EXPECT_NE(r.out.find("Usage:"), std::string::npos) << r.out;
    }
}

TEST_F(Cli, ExportThenImport) {
    const std::string svg = (m_dir / "out.svg").string(), json = (m_dir / "back.json").string();
    const Outcome e = run({"export", doc(), "-o", svg, "--tolerance", "0.001", "--control-polygons", "--control-points"});
    ASSERT_EQ(e.code, 0) << e.err;
    const std::string text = io::test::readText(svg);
    EXPECT_NE(text.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
    EXPECT_NE(text.find("control-polygons"), std::string::npos);
    const Outcome i = run({"import", svg, "-o", json});
    ASSERT_EQ(i.code, 0) << i.err;
    auto back = io::loadDocument(json);
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_EQ(back->curves.size(), 2u);
    EXPECT_EQ(back->curves[0].name, "arch");
    EXPECT_EQ(back->curves[0].spec.type, core::CurveType::Bezier);
    const Outcome notSvg = run({"import", doc(), "-o", json});
    EXPECT_EQ(notSvg.code, 1);
    EXPECT_NE(notSvg.err.find("no <svg> element"), std::string::npos) << notSvg.err;
}

TEST_F(Cli, CheckDescribesEveryCurve) {
    const Outcome r = run({"check", doc()});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_GE(rows.size(), 6u) << r.out;
    EXPECT_EQ(rows[0], doc() + ": valid curvedit document, 2 curves");
    EXPECT_EQ(rows[1], "curve 0 \"arch\": bspline, degree 3, domain [0, 2], 2 segments");
    EXPECT_EQ(rows[2].rfind("  joint t=1 C2", 0), 0u) << rows[2];
    EXPECT_EQ(rows[3], "  inside its control hull: yes");
    EXPECT_EQ(rows[4], "curve 1 \"wave\": catmull-rom, degree 3, domain [0, 3], 3 segments");
    EXPECT_NE(r.out.find("  joint t=2 C1"), std::string::npos) << r.out;
}

// A name is printed quoted and escaped: a line break or NUL in it would split the report, and a
// right-to-left override would reorder the terminal line after it.
TEST_F(Cli, CheckEscapesControlAndBidiCharactersInNames) {
    io::test::writeText(m_dir / "names.json", "{\"format\": \"curvedit\", \"version\": 1, \"curves\": [{\"name\": "
                                              "\"B\u00f6gen\\n2\\u0000 \u202e!\", \"type\": \"polyline\", "
                                              "\"points\": [[0,0],[1,1]]}]}");
    const Outcome r = run({"check", (m_dir / "names.json").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_GE(rows.size(), 2u) << r.out;
    EXPECT_EQ(rows[1], "curve 0 \"B\u00f6gen\\n2\\u0000 \\u202e!\": polyline, degree 1, domain [0, 1], 1 segment");
}

TEST_F(Cli, CheckNamesJointsByTheirExactKnot) {
    // Six significant digits would print 0.123457 and merge knots that differ past them.
    io::test::writeText(m_dir / "knots.json", R"({"format": "curvedit", "version": 1, "curves": [
      {"name": "k", "type": "bspline", "degree": 3, "knots": [0,0,0,0,0.1234567891,0.1234567892,1,1,1,1],
       "points": [[0,0],[100,200],[200,250],[300,200],[400,100],[500,0]]}]})");
    const Outcome r = run({"check", (m_dir / "knots.json").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("  joint t=0.1234567891 "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("  joint t=0.1234567892 "), std::string::npos) << r.out;
}

TEST_F(Cli, CheckNamesPointsThatHaveNoEffect) {
    io::test::writeText(m_dir / "idle.json", R"({"format": "curvedit", "version": 1, "curves": [
      {"name": "k", "type": "bspline", "degree": 3, "knots": [0,0,0,0,1,1,1,1,2,2,2],
       "points": [[0,0],[100,200],[200,250],[300,200],[400,100],[500,0],[600,50]]}]})");
    const Outcome r = run({"check", (m_dir / "idle.json").string()});
    ASSERT_EQ(r.code, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_GE(rows.size(), 3u) << r.out;
    EXPECT_EQ(rows[1], "curve 0 \"k\": bspline, degree 3, domain [0, 1], 1 segment");
    EXPECT_EQ(rows[2], "  P4-P6 have no effect: their basis functions are zero on the whole domain [0, 1]");
}

TEST_F(Cli, CheckReportsJointsWhoseHandlesDoNotObeyTheirModeAndStillSucceeds) {
    // Joint 1 (at (20, 10)) says mirrored; its handles are 10 and 13 long: 5 units off.
    io::test::writeText(m_dir / "loose.json", R"({"format": "curvedit", "version": 1, "curves": [
      {"name": "s", "type": "bezier", "degree": 3, "joints": ["mirrored"],
       "points": [[0,0],[5,10],[10,10],[20,10],[33,14],[40,-5],[50,0]]}]})");
    const Outcome r = run({"check", (m_dir / "loose.json").string()});
    ASSERT_EQ(r.code, 0) << r.err << "a document that states a mode its handles miss is still valid";
    EXPECT_NE(r.out.find("  joint 1 misses its mode (mirrored) by 5 units: kept as written"), std::string::npos) << r.out;
    EXPECT_EQ(run({"check", doc()}).out.find("misses its mode"), std::string::npos) << "nothing said where joints hold";
}

}  // namespace
}  // namespace curvedit::app
