// The JSON document format: valid documents of every family, unknown keys, versions, and one test
// per kind of bad input of the loading rules (issue 4 section 2): each must fail with one line
// naming the file, the place and what was expected.
#include "io/json_format.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <sys/stat.h>

namespace curvedit::io {
namespace {

using test::TempDir;
using test::writeText;

/// A document around one curve object's text.
std::string withCurve(const std::string& curve) {
    return R"({"format": "curvedit", "version": 1, "curves": [)" + curve + "]}";
}

/// The error of loading text as "doc.json"; fails the test if it loads.
std::string errorOf(const std::string& text, const LoadLimits& limits = {}) {
    auto r = parseDocument(text, "doc.json", limits);
    if (r.ok()) {
        ADD_FAILURE() << "loaded, but should have been refused:\n" << text.substr(0, 400);
        return "";
    }
    const std::string& m = r.error().message;
    EXPECT_EQ(m.find('\n'), std::string::npos) << "not one line: " << m;
    EXPECT_EQ(m.rfind("doc.json", 0), 0u) << "does not start with the file name: " << m;
    return m;
}

const char* kArch = R"({"name": "arch", "type": "bspline", "degree": 3, "knots": "clamped",
                        "points": [[0,0],[100,200],[300,200],[400,0]]})";

// ---------------------------------------------------------------------------------------------
// Valid documents
// ---------------------------------------------------------------------------------------------

TEST(JsonFormat, LoadsTheIssueExample) {
    auto r = parseDocument(withCurve(kArch), "doc.json");
    ASSERT_TRUE(r.ok()) << r.error().message;
    ASSERT_EQ(r->curves.size(), 1u);
    const auto& c = r->curves[0];
    EXPECT_EQ(c.name, "arch");
    EXPECT_EQ(c.spec.type, core::CurveType::BSpline);
    EXPECT_EQ(c.spec.degree, 3);
    EXPECT_EQ(c.spec.knotKind, core::KnotKind::Clamped);
    ASSERT_EQ(c.spec.points.size(), 4u);
    EXPECT_EQ(c.spec.points[2], core::Vec2(300, 200));
    EXPECT_EQ(c.extraJson, "");
    EXPECT_EQ(r->extraJson, "");
}

model::Document everyFamily() {
    using core::CurveType;
    using core::Vec2;
    model::Document d;
    auto add = [&](const std::string& name, core::CurveSpec s) { d.curves.push_back({name, std::move(s), ""}); };
    core::CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {{0, 0}, {10.5, 20}, {-3e-7, 1e15}};
    add("poly", s);
    s = {};
    s.type = CurveType::Hermite;
    s.points = {{0, 0}, {100, 0}};
    s.tangents = {{0, 50}, {0.1, -50}};
    add("hermite \"quoted\" ✓", s);
    s = {};
    s.type = CurveType::Bezier;
    s.degree = 2;
    s.points = {{0, 0}, {1, 2}, {2, 0}, {3, -2}, {4, 0}};
    s.joints = {core::JointMode::Mirrored};
    add("bez", s);
    s = {};
    s.type = CurveType::CatmullRom;
    s.endTangents = core::EndTangents::Zero;
    s.points = {{0, 0}, {1, 1}, {2, 0}};
    s.closed = true;
    add("cr", s);
    s = {};
    s.type = CurveType::BSpline;
    s.degree = 2;
    s.knotKind = core::KnotKind::Explicit;
    s.knots = {0, 0, 0, 0.25, 1.0 / 3.0, 1, 1, 1};
    s.points = {{0, 0}, {1, 1}, {2, 0}, {3, 1}, {4, 0}};
    add("bs", s);
    s = {};
    s.type = CurveType::Nurbs;
    s.degree = 2;
    s.knotKind = core::KnotKind::Clamped;
    s.points = {{1, 0}, {1, 1}, {0, 1}};
    s.weights = {1, std::sqrt(0.5), 1};
    add("quarter", s);
    return d;
}

TEST(JsonFormat, EveryFamilyRoundTripsExactlyAndByteIdentically) {
    const model::Document d = everyFamily();
    auto first = serializeDocument(d);
    ASSERT_TRUE(first.ok()) << first.error().message;
    auto loaded = parseDocument(first.value(), "doc.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message << "\n" << first.value();
    EXPECT_TRUE(loaded.value() == d);  // bitwise: shortest round-trip numbers
    auto second = serializeDocument(loaded.value());
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(first.value(), second.value());
}

TEST(JsonFormat, NegativeZeroIsWrittenAsZeroSoSavesAreStable) {
    model::Document d;
    core::CurveSpec s;
    s.type = core::CurveType::Polyline;
    s.points = {{-0.0, 0}, {1, -0.0}};
    d.curves.push_back({"z", s, ""});
    auto text = serializeDocument(d);
    ASSERT_TRUE(text.ok());
    EXPECT_EQ(text.value().find("-0"), std::string::npos) << text.value();
}

TEST(JsonFormat, UnknownKeysSurviveLoadAndSave) {
    const std::string text = R"({"format": "curvedit", "version": 1, "zz": {"nested": [1, 2.5, "x"]}, "aa": null,
        "curves": [{"name": "a", "type": "polyline", "points": [[0,0],[1,1]], "color": "#ff0000",
                    "weights": [1, 2], "meta": {"locked": true}}]})";
    auto loaded = parseDocument(text, "doc.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    auto saved = serializeDocument(loaded.value());
    ASSERT_TRUE(saved.ok()) << saved.error().message;
    for (const char* piece : {R"("zz": {"nested":[1,2.5,"x"]})", R"("aa": null)", R"("color": "#ff0000")",
                              R"("weights": [1,2])", R"("meta": {"locked":true})"})
        EXPECT_CONTAINS(saved.value(), piece);
    auto again = parseDocument(saved.value(), "doc.json");
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_TRUE(again.value() == loaded.value());
    EXPECT_EQ(serializeDocument(again.value()).value(), saved.value());
}

TEST(JsonFormat, UnknownKeysKeepTheirNumbersDigitForDigitAndTheirOrder) {
    // A double would turn 1.10 into 1.1, 1e2 into 100 and the 23-digit id into 1.2345678901234568e+22.
    const std::string text = R"({"format": "curvedit", "version": 1, "zz": {"scale": 1.10, "id": 12345678901234567890123},
        "aa": [1e2, -0, 0.30000000000000000001, "caf\u00e9"],
        "curves": [{"name": "a", "type": "polyline", "points": [[0,0],[1,1]], "z": 2.50, "b": 7E-1}]})";
    auto loaded = parseDocument(text, "doc.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->extraJson, R"({"zz":{"scale":1.10,"id":12345678901234567890123},"aa":[1e2,-0,0.30000000000000000001,"caf\u00e9"]})");
    EXPECT_EQ(loaded->curves[0].extraJson, R"({"z":2.50,"b":7E-1})");
    auto saved = serializeDocument(loaded.value());
    ASSERT_TRUE(saved.ok()) << saved.error().message;
    EXPECT_CONTAINS(saved.value(), "\n  \"zz\": {\"scale\":1.10,\"id\":12345678901234567890123},\n  \"aa\": [1e2,-0,");
    EXPECT_CONTAINS(saved.value(), "\n      \"z\": 2.50,\n      \"b\": 7E-1\n    }");
    auto again = parseDocument(saved.value(), "doc.json");
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_TRUE(again.value() == loaded.value());
    EXPECT_EQ(serializeDocument(again.value()).value(), saved.value());
}

TEST(JsonFormat, AByteOrderMarkIsSkippedAndTheUnknownKeysStillFound) {
    auto loaded = parseDocument("\xEF\xBB\xBF" + withCurve(R"({"type": "polyline", "points": [[0,0],[1,1]], "z": 1.50})"), "doc.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->curves[0].extraJson, R"({"z":1.50})");
}

TEST(JsonFormatSave, RefusesExtraJsonWithAKeyTwice) {
    // nlohmann would read it (keeping the last); the file we wrote would then not load.
    model::Document d;
    d.extraJson = R"({"a":1,"a":2})";
    auto r = serializeDocument(d);
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "extraJson: the key \"a\" appears twice");
}

TEST(JsonFormat, AKeyKeptAsUnknownYieldsWhenItBecomesKnown) {
    // A polyline kept "weights" verbatim; turned into a NURBS it has real weights: one key only.
    auto loaded = parseDocument(withCurve(R"({"name": "a", "type": "polyline", "points": [[0,0],[1,1],[2,0]], "weights": [9, 9]})"), "d");
    ASSERT_TRUE(loaded.ok());
    model::Document d = loaded.value();
    d.curves[0].spec.type = core::CurveType::Nurbs;
    d.curves[0].spec.degree = 2;
    d.curves[0].spec.weights = {1, 2, 1};
    auto saved = serializeDocument(d);
    ASSERT_TRUE(saved.ok()) << saved.error().message;
    EXPECT_CONTAINS(saved.value(), "\"weights\": [1, 2, 1]");
    EXPECT_EQ(saved.value().find("[9,9]"), std::string::npos);
    EXPECT_TRUE(parseDocument(saved.value(), "d").ok());
}

TEST(JsonFormat, DefaultsForOptionalKeys) {
    auto r = parseDocument(withCurve(R"({"type": "bspline", "points": [[0,0],[1,1],[2,0],[3,1]]},
                                         {"type": "bspline", "closed": true, "points": [[0,0],[1,1],[2,0],[3,1]]})"), "d");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_EQ(r->curves[0].name, "bspline");
    EXPECT_EQ(r->curves[1].name, "bspline 2");
    EXPECT_EQ(r->curves[0].spec.degree, 3);
    EXPECT_EQ(r->curves[0].spec.knotKind, core::KnotKind::Clamped);
    EXPECT_EQ(r->curves[1].spec.knotKind, core::KnotKind::Uniform);
}

TEST(JsonFormat, AcceptsNestingOf64Levels) {
    std::string deep = std::string(61, '[') + std::string(61, ']');  // + root, curves, the curve: 64
    auto r = parseDocument(withCurve(R"({"type": "polyline", "points": [[0,0],[1,1]], "x": )" + deep + "}"), "d");
    EXPECT_TRUE(r.ok()) << r.error().message;
}

TEST(JsonFormat, SavesAndLoadsFiles) {
    TempDir dir;
    const model::Document d = everyFamily();
    ASSERT_TRUE(saveDocument(d, dir / "a.json").ok());
    auto r = loadDocument(dir / "a.json");
    ASSERT_TRUE(r.ok()) << r.error().message;
    EXPECT_TRUE(r.value() == d);
}

// ---------------------------------------------------------------------------------------------
// Refused documents: one test per kind of bad input
// ---------------------------------------------------------------------------------------------

TEST(JsonFormatRefuses, EmptyFile) {
    EXPECT_CONTAINS(errorOf(""), "doc.json: the file is empty");
    EXPECT_CONTAINS(errorOf(" \n\t "), "empty");
}

TEST(JsonFormatRefuses, TruncatedJsonWithLineAndColumn) {
    const std::string m = errorOf("{\"format\": \"curvedit\",\n \"version\": 1,\n \"curves\": [");
    EXPECT_CONTAINS(m, "doc.json:3:");
    EXPECT_CONTAINS(m, "ends too early");
}

TEST(JsonFormatRefuses, SyntaxErrorPointsAtTheOffendingByte) {
    const std::string m = errorOf("{\"format\": \"curvedit\",\n  \"version\": 1,,\n}");
    EXPECT_CONTAINS(m, "doc.json:2:16:");
}

// Hand-edited documents: a missing comma is named where it is missing (the parser only says what
// it did not expect at the next line), and a comma too many where it is.
TEST(JsonFormatRefuses, AMissingOrExtraCommaIsPointedOut) {
    const std::string missing = errorOf("{\"format\": \"curvedit\",\n  \"version\": 1\n  \"curves\": []}");
    EXPECT_CONTAINS(missing, "doc.json:3:3:");
    EXPECT_CONTAINS(missing, "(a ',' missing after line 2, column 14?)");
    const std::string afterArray = errorOf("{\"format\": \"curvedit\", \"version\": 1, \"curves\": [{\"type\": \"polyline\",\n"
                                           "  \"points\": [[0, 0], [1, 1]]\n  \"name\": \"a\"}]}");
    EXPECT_CONTAINS(afterArray, "doc.json:3:3:");
    EXPECT_CONTAINS(afterArray, "(a ',' missing after line 2, column 28?)");
    const std::string extra = errorOf("{\"format\": \"curvedit\", \"version\": 1, \"curves\": [],\n}");
    EXPECT_CONTAINS(extra, "doc.json:2:1:");
    EXPECT_CONTAINS(extra, "(one ',' too many, at line 1, column 50?)");
    EXPECT_CONTAINS(errorOf("{\"format\": \"curvedit\", \"version\": 1, \"curves\": [[1, 2] [3, 4]]}"),
                    "(a ',' missing after line 1, column 54?)");
    // Other slips get no such hint: a doubled comma, a missing colon, a second document.
    EXPECT_EQ(errorOf("{\"format\": \"curvedit\",\n  \"version\": 1,,\n}").find("missing"), std::string::npos);
    EXPECT_EQ(errorOf("{\"format\" \"curvedit\"}").find("missing"), std::string::npos) << errorOf("{\"format\" \"curvedit\"}");
    EXPECT_EQ(errorOf("{\"format\": \"curvedit\"} {}").find("missing"), std::string::npos);
}

TEST(JsonFormatRefuses, NonObjectRoot) {
    EXPECT_CONTAINS(errorOf("[1, 2]"), "the top level is an array of 2 values; expected an object");
    EXPECT_CONTAINS(errorOf("\"curvedit\""), "the top level is the string \"curvedit\"");
}

TEST(JsonFormatRefuses, NotACurveditDocument) {
    EXPECT_CONTAINS(errorOf(R"({"curves": []})"), "doc.json: format: missing; expected \"curvedit\"");
    EXPECT_CONTAINS(errorOf(R"({"format": "svg", "version": 1, "curves": []})"), "format: the string \"svg\"");
}

TEST(JsonFormatRefuses, InvalidUtf8) {
    const std::string m = errorOf(withCurve("{\"name\": \"caf\xe9\", \"type\": \"polyline\", \"points\": [[0,0],[1,1]]}"));
    EXPECT_CONTAINS(m, "doc.json:1:");
    EXPECT_CONTAINS(m, "UTF-8");
    // The invalid byte itself must not be echoed into the message.
    EXPECT_EQ(m.find('\xe9'), std::string::npos);
}

TEST(JsonFormatRefuses, NestingDeeperThan64) {
    std::string deep = std::string(62, '[') + std::string(62, ']');
    const std::string m = errorOf(withCurve(R"({"type": "polyline", "points": [[0,0],[1,1]], "x": )" + deep + "}"));
    EXPECT_CONTAINS(m, "nesting deeper than 64");
    EXPECT_CONTAINS(m, "doc.json:1:");
}

TEST(JsonFormatRefuses, HundredThousandLevelsWithoutOverflowingTheStack) {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_CONTAINS(errorOf(deep), "doc.json:1:65: nesting deeper than 64");
}

TEST(JsonFormatRefuses, NumberOverflow1e999) {
    const std::string m = errorOf("{\"format\": \"curvedit\", \"version\": 1, \"curves\": [\n"
                                  R"({"type": "polyline", "points": [[0,0],[1e999,1]]}]})");
    EXPECT_CONTAINS(m, "doc.json:2:40: the number 1e999 is out of range; expected a finite number");
}

TEST(JsonFormatRefuses, NaNToken) {
    const std::string m = errorOf(withCurve(R"({"type": "polyline", "points": [[0,0],[NaN,1]]})"));
    EXPECT_CONTAINS(m, "NaN and Infinity are not JSON numbers");
    EXPECT_CONTAINS(m, "doc.json:1:");
}

TEST(JsonFormatRefuses, CommentsWithTheirPlace) {
    EXPECT_EQ(errorOf("{\"format\": \"curvedit\",\n  // a note\n  \"version\": 1, \"curves\": []}"),
              "doc.json:2:3: a comment; JSON has no comments (remove it or keep the note in a \"name\")");
    EXPECT_CONTAINS(errorOf("/* header */ {\"format\": \"curvedit\", \"version\": 1, \"curves\": []}"),
                    "doc.json:1:1: a comment");
    // A slash inside a string is no comment.
    EXPECT_TRUE(parseDocument(withCurve(R"({"name": "a // b", "type": "polyline", "points": [[0,0],[1,1]]})"), "doc.json").ok());
}

TEST(JsonFormatRefuses, InfinityTokens) {
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "polyline", "points": [[0,0],[Infinity,1]]})")), "NaN and Infinity");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "polyline", "points": [[0,0],[-Infinity,1]]})")), "NaN and Infinity");
}

TEST(JsonFormatRefuses, NewerVersion) {
    const std::string m = errorOf(R"({"format": "curvedit", "version": 2, "curves": [{"type": "future"}]})");
    EXPECT_CONTAINS(m, "doc.json: version: the file is of version 2, newer than this curvedit reads (up to 1)");
}

TEST(JsonFormatRefuses, BadVersionValues) {
    EXPECT_CONTAINS(errorOf(R"({"format": "curvedit", "version": "1", "curves": []})"), "version: the string \"1\"; expected 1");
    EXPECT_CONTAINS(errorOf(R"({"format": "curvedit", "version": 1.5, "curves": []})"),
                    "version: the number 1.5 is not a whole number; expected 1");
    EXPECT_CONTAINS(errorOf(R"({"format": "curvedit", "version": 0, "curves": []})"), "version: the number 0; expected 1");
    // JSON has one kind of number: 1.0 is the version 1 (it read "the number 1; expected ... 1 to 1").
    EXPECT_TRUE(parseDocument(R"({"format": "curvedit", "version": 1.0, "curves": []})", "doc.json").ok());
    EXPECT_CONTAINS(errorOf(R"({"format": "curvedit", "curves": []})"), "version: missing");
}

TEST(JsonFormatRefuses, WrongValueTypes) {
    EXPECT_CONTAINS(errorOf(R"({"format": "curvedit", "version": 1, "curves": {}})"), "doc.json: curves: an object; expected an array");
    EXPECT_CONTAINS(errorOf(withCurve("7")), "curves[0]: the number 7; expected a curve object");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"name": 3, "type": "polyline", "points": [[0,0],[1,1]]})")),
                    "curves[0].name: the number 3; expected a string");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "spline", "points": []})")),
                    "curves[0].type: the string \"spline\"; expected \"polyline\" | \"hermite\"");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "polyline", "points": "many"})")),
                    "curves[0].points: the string \"many\"; expected an array of [x, y]");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "polyline", "closed": "yes", "points": [[0,0],[1,1]]})")),
                    "curves[0].closed: the string \"yes\"; expected true or false");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "bspline", "knots": 5, "points": [[0,0],[1,1]]})")),
                    "curves[0].knots: the number 5; expected \"clamped\" | \"uniform\" | an array");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "bspline", "knots": "even", "points": [[0,0],[1,1]]})")),
                    "curves[0].knots: the string \"even\"; expected \"clamped\" | \"uniform\" | an array of knot values");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "bezier", "joints": ["smooth"], "points": [[0,0],[1,1]]})")),
                    "curves[0].joints[0]: the string \"smooth\"; expected \"free\" | \"aligned\" | \"mirrored\"");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "catmull-rom", "endTangents": null, "points": [[0,0],[1,1]]})")),
                    "curves[0].endTangents: null; expected \"zero\" | \"extrapolate\"");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "hermite", "points": [[0,0],[1,1]]})")),
                    "curves[0]: missing \"tangents\"");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "nurbs", "points": [[0,0],[1,1]]})")), "curves[0]: missing \"weights\"");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"points": [[0,0],[1,1]]})")),
                    "curves[0]: missing \"type\"; expected \"polyline\" | \"hermite\" | \"bezier\" | \"catmull-rom\" | "
                    "\"bspline\" | \"nurbs\"");
}

TEST(JsonFormatRefuses, FractionalDegree) {
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "bspline", "degree": 2.7, "points": [[0,0],[1,1],[2,0]]})")),
                    "doc.json: curves[0].degree: the number 2.7 is not a whole number; expected a whole number from 0 to 64");
}

TEST(JsonFormatRefuses, NegativeDegree) {
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "bspline", "degree": -1, "points": [[0,0],[1,1],[2,0]]})")),
                    "curves[0].degree: the number -1 is out of range");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "bezier", "degree": 0, "points": [[0,0],[1,1],[2,0]]})")),
                    "curves[0].degree: the number 0 is out of range; expected a whole number from 1 to 64");
}

TEST(JsonFormatRefuses, HugeDegree) {
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "nurbs", "degree": 1e300, "weights": [1,1], "points": [[0,0],[1,1]]})")),
                    "curves[0].degree: the number 1e+300 is out of range");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "bspline", "degree": "3", "points": [[0,0],[1,1]]})")),
                    "curves[0].degree: the string \"3\"");
}

TEST(JsonFormatRefuses, DegreeTooHighForThePointCount) {
    const std::string m = errorOf(withCurve(R"({"type": "bspline", "degree": 5, "points": [[0,0],[1,1],[2,0]]})"));
    EXPECT_CONTAINS(m, "doc.json: curves[0]");
    EXPECT_CONTAINS(m, "degree 5");
    const std::string b = errorOf(withCurve(R"({"type": "bezier", "degree": 3, "points": [[0,0],[1,1],[2,0],[3,1],[4,4]]})"));
    EXPECT_CONTAINS(b, "doc.json: curves[0]");
}

TEST(JsonFormatRefuses, WrongKnotCount) {
    const std::string m = errorOf(withCurve(R"({"type": "bspline", "degree": 2, "knots": [0,0,0,1,1], "points": [[0,0],[1,1],[2,0]]})"));
    EXPECT_CONTAINS(m, "doc.json: curves[0]");
    EXPECT_CONTAINS(m, "knots");
}

TEST(JsonFormatRefuses, DecreasingKnots) {
    const std::string m = errorOf(withCurve(
        R"({"type": "bspline", "degree": 2, "knots": [0,0,0,3,2,4,4,4], "points": [[0,0],[1,1],[2,0],[3,1],[4,0]]})"));
    EXPECT_CONTAINS(m, "doc.json: curves[0].knots[4]");
}

TEST(JsonFormatRefuses, KnotMultiplicityAboveTheOrder) {
    const std::string m = errorOf(withCurve(
        R"({"type": "bspline", "degree": 1, "knots": [0,0,1,1,1,2], "points": [[0,0],[1,1],[2,0],[3,1]]})"));
    EXPECT_CONTAINS(m, "doc.json: curves[0]");
    EXPECT_CONTAINS(m, "multiplicity");
}

TEST(JsonFormatRefuses, NonFiniteOrNonNumericKnot) {
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "bspline", "degree": 1, "knots": [0,0,"1",2,2], "points": [[0,0],[1,1],[2,0]]})")),
                    "curves[0].knots[2]: the string \"1\"; expected a finite number");
}

TEST(JsonFormatRefuses, ZeroWeight) {
    const std::string m = errorOf(withCurve(R"({"type": "nurbs", "degree": 2, "weights": [1, 0, 1], "points": [[0,0],[1,1],[2,0]]})"));
    EXPECT_CONTAINS(m, "doc.json: curves[0].weights[1]");
}

TEST(JsonFormatRefuses, NegativeWeight) {
    const std::string m = errorOf(withCurve(R"({"type": "nurbs", "degree": 2, "weights": [1, 1, -2], "points": [[0,0],[1,1],[2,0]]})"));
    EXPECT_CONTAINS(m, "doc.json: curves[0].weights[2]");
}

TEST(JsonFormatRefuses, WrongWeightCount) {
    const std::string m = errorOf(withCurve(R"({"type": "nurbs", "degree": 2, "weights": [1, 1], "points": [[0,0],[1,1],[2,0]]})"));
    EXPECT_CONTAINS(m, "doc.json: curves[0]");
    EXPECT_CONTAINS(m, "weight");
}

// A key twice in one object: the DOM would keep the last, so the first value (a curve's points,
// the whole list of curves) would be dropped without a word and lost on the next save.
TEST(JsonFormatRefuses, AKeyTwiceInOneObject) {
    EXPECT_EQ(errorOf(R"({"format": "curvedit", "version": 1, "curves": [{"type": "polyline",
                          "points": [[0,0],[1,1]]}], "curves": []})"),
              "doc.json: the key \"curves\" appears twice; a key may appear once in an object");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "polyline", "points": [[0,0],[1,1]], "points": [[5,5],[6,6]]})")),
                    "doc.json: curves[0]: the key \"points\" appears twice");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "polyline", "points": [[0,0],[1,1]], "extra": {"k": 1, "k": 2}})")),
                    "doc.json: curves[0].extra: the key \"k\" appears twice");
    // The same key in two objects is fine.
    EXPECT_TRUE(parseDocument(R"({"format": "curvedit", "version": 1, "curves": [{"type": "polyline", "points": [[0,0],[1,1]]},
                                 {"type": "polyline", "points": [[2,2],[3,3]]}]})", "doc.json").ok());
}

TEST(JsonFormatRefuses, PointThatIsNotTwoFiniteNumbers) {
    const auto bad = [](const std::string& point) {
        return errorOf(withCurve(R"({"type": "polyline", "points": [[0,0],[1,1],)" + point + "]}"));
    };
    EXPECT_CONTAINS(bad("[1]"), "curves[0].points[2]: an array of 1 value; expected [x, y], two finite numbers");
    EXPECT_CONTAINS(bad("[1, 2, 3]"), "curves[0].points[2]: an array of 3 values");
    EXPECT_CONTAINS(bad(R"(["1", 2])"), "curves[0].points[2][0]: the string \"1\"; expected a finite number");
    EXPECT_CONTAINS(bad(R"([100, "x"])"), "curves[0].points[2][1]: the string \"x\"; expected a finite number");
    EXPECT_CONTAINS(bad("null"), "curves[0].points[2]: null; expected [x, y]");
    EXPECT_CONTAINS(bad(R"({"x": 1, "y": 2})"), "curves[0].points[2]: an object");
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "hermite", "points": [[0,0],[1,1]], "tangents": [[0,0],[true,1]]})")),
                    "curves[0].tangents[1]");
}

TEST(JsonFormatRefuses, MoreThanAMillionPointsInTotal) {
    // Two curves of 500,001 points: each is fine alone, together they pass the limit.
    std::string points = "[0,0]";
    points.reserve(3'500'000);
    for (int i = 1; i < 500'001; ++i) points += ",[1,2]";
    const std::string curve = R"({"type": "polyline", "points": [)" + points + "]}";
    EXPECT_TRUE(parseDocument(withCurve(curve), "doc.json").ok());
    EXPECT_CONTAINS(errorOf(withCurve(curve + "," + curve)),
                    "doc.json: curves[1].points: the document holds more than 1000000 points in total");
}

TEST(JsonFormatRefuses, AValueFloodBeforeBuildingTheTree) {
    LoadLimits small;
    small.maxTotalPoints = 10;
    std::string many = "[0";
    for (int i = 0; i < 5000; ++i) many += ",0";
    EXPECT_CONTAINS(errorOf(withCurve(R"({"type": "polyline", "points": [[0,0],[1,1]], "x": )" + many + "]}"), small),
                    "JSON values");
}

TEST(JsonFormatRefuses, FileOver256MiB) {
    TempDir dir;
    const auto path = dir / "big.json";
    writeText(path, withCurve(kArch));
    // Sparse: takes no disk space and no time, but stat says 256 MiB + 1.
    ASSERT_EQ(::truncate(path.c_str(), 256 * 1024 * 1024 + 1), 0);
    auto r = loadDocument(path);
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, path.string() + ": the file is 256.0 MiB, over the limit of 256.0 MiB");
}

TEST(JsonFormatRefuses, Directory) {
    TempDir dir;
    auto r = loadDocument(dir.path());
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, dir.path().string() + ": is a directory, not a file");
}

TEST(JsonFormatRefuses, MissingFile) {
    TempDir dir;
    auto r = loadDocument(dir / "nothing.json");
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, (dir / "nothing.json").string() + ": No such file or directory");
}

TEST(JsonFormatRefuses, UnreadableFile) {
    TempDir dir;
    const auto path = dir / "secret.json";
    writeText(path, withCurve(kArch));
    ASSERT_EQ(::chmod(path.c_str(), 0), 0);
    ASSERT_EQ(::chmod(dir.path().c_str(), 0755), 0);
    // Root reads anything: try as an ordinary user, in a child process.
    const std::string m = test::inChild([&] {
        if (::geteuid() == 0 && !test::becomeNobody()) return std::string("cannot drop privileges");
        auto r = loadDocument(path);
        return r.ok() ? std::string("loaded") : r.error().message;
    });
    EXPECT_EQ(m, path.string() + ": Permission denied");
}

TEST(JsonFormatRefuses, FifoWithoutHanging) {
    TempDir dir;
    const auto path = dir / "pipe.json";
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
    auto r = loadDocument(path);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().message, path.string() + ": is not a regular file");
}

// ---------------------------------------------------------------------------------------------
// Refused saves
// ---------------------------------------------------------------------------------------------

TEST(JsonFormatSave, RefusesNonFiniteNumbersAndNamesThePlace) {
    model::Document d = everyFamily();
    d.curves[4].spec.points[3].y = std::numeric_limits<double>::quiet_NaN();
    auto r = serializeDocument(d);
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "curves[4]");
    d = everyFamily();
    d.curves[1].spec.tangents[1].x = std::numeric_limits<double>::infinity();
    ASSERT_FALSE(serializeDocument(d).ok());
}

TEST(JsonFormatSave, RefusesBrokenExtraJson) {
    model::Document d = everyFamily();
    d.extraJson = "{\"a\": ";
    auto r = serializeDocument(d);
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "extraJson: not valid JSON");
    d.extraJson = "[1]";
    EXPECT_FALSE(serializeDocument(d).ok());
}

}  // namespace
}  // namespace curvedit::io
