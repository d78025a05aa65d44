// SVG import: the y flip, polylines and composite Béziers with joint modes, arcs exact as NURBS
// or as cubics within tolerance, transforms, non-rendered containers, errors, and export->import.
#include "io/svg_export.h"
#include "io/svg_import.h"

#include "core/bounds.h"
#include "core/curve.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <cmath>

namespace curvedit::io {
namespace {

using core::CurveType;
using core::Vec2;

std::string svgWith(const std::string& body, const std::string& viewBox = "0 0 1000 700") {
    return "<?xml version=\"1.0\"?>\n<!-- a comment with <path d=\"M0 0 L9 9\"/> inside -->\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"" + viewBox + "\">\n" + body + "\n</svg>\n";
}

model::Document imported(const std::string& svg, const SvgImportOptions& options = {}) {
    auto r = importSvg(svg, "in.svg", options);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? r.value() : model::Document{};
}

std::string errorOf(const std::string& svg) {
    auto r = importSvg(svg, "in.svg");
    EXPECT_FALSE(r.ok());
    return r.ok() ? "" : r.error().message;
}

TEST(SvgImport, LinesBecomePolylinesWithYFlipped) {
    const auto d = imported(svgWith(R"(<path id="zig" d="M 100 100 L 200 300 H 400"/>)"));
    ASSERT_EQ(d.curves.size(), 1u);
    EXPECT_EQ(d.curves[0].name, "zig");
    EXPECT_EQ(d.curves[0].spec.type, CurveType::Polyline);
    EXPECT_EQ(d.curves[0].spec.points, (std::vector<Vec2>{{100, 600}, {200, 400}, {400, 400}}));
    EXPECT_FALSE(d.curves[0].spec.closed);
}

TEST(SvgImport, FlipUsesTheViewBoxOrigin) {
    const auto d = imported(svgWith(R"(<path d="M 0 -50 L 10 50"/>)", "-20 -100 200 300"));
    // y_doc = (minY + maxY) - y = (-100 + 200) - y
    EXPECT_EQ(d.curves[0].spec.points, (std::vector<Vec2>{{0, 150}, {10, 50}}));
}

TEST(SvgImport, ClosedPolygon) {
    const auto d = imported(svgWith(R"(<path d="M0 0 L100 0 L100 100 Z"/>)"));
    ASSERT_EQ(d.curves.size(), 1u);
    EXPECT_TRUE(d.curves[0].spec.closed);
    EXPECT_EQ(d.curves[0].spec.points.size(), 3u);
}

TEST(SvgImport, CurvesBecomeCompositeBeziersWithJointModes) {
    // Smooth S joint (mirrored), then a corner, then a quadratic (elevated exactly).
    const auto d = imported(svgWith(R"(<path inkscape:label="glyph" id="p1" d="M0 0 C0 100 100 100 100 0 S200 -100 200 0 L300 0 Q350 100 400 0"/>)"));
    ASSERT_EQ(d.curves.size(), 1u);
    const auto& s = d.curves[0].spec;
    EXPECT_EQ(d.curves[0].name, "glyph");
    EXPECT_EQ(s.type, CurveType::Bezier);
    EXPECT_EQ(s.degree, 3);
    ASSERT_EQ(s.points.size(), 13u);
    ASSERT_EQ(s.joints.size(), 3u);
    EXPECT_EQ(s.joints[0], core::JointMode::Mirrored);
    EXPECT_EQ(s.joints[1], core::JointMode::Free);
    EXPECT_EQ(s.joints[2], core::JointMode::Free);
    // The quadratic's elevation: controls at 1/3 and 2/3 towards its middle control (350, 600).
    EXPECT_NEAR(s.points[10].x, 300 + 2.0 / 3.0 * 50, 1e-12);
    EXPECT_NEAR(s.points[10].y, 700 - 2.0 / 3.0 * 100, 1e-12);
}

// A path of quadratics (Q and T, lines among them) stays quadratic: a degree-2 composite
// Bezier, not cubics (the export writes quadratics as Q, and they came back degree 3).
TEST(SvgImport, QuadraticPathsStayQuadratic) {
    const auto d = imported(svgWith(R"(<path d="M0 0 Q50 100 100 0 T200 0 L300 0 Z"/>)"));
    ASSERT_EQ(d.curves.size(), 1u);
    const auto& s = d.curves[0].spec;
    EXPECT_EQ(s.type, CurveType::Bezier);
    EXPECT_EQ(s.degree, 2);
    EXPECT_TRUE(s.closed);
    // Two quadratics (the T reflects the last control: (150, -100) before the flip) and two
    // lines (the L and Z's closing one), degree-elevated: 4 segments, 8 points.
    ASSERT_EQ(s.points.size(), 8u);
    EXPECT_EQ(s.points[3], (Vec2{150, 800})) << "y flipped about 700";
}

TEST(SvgImport, SeveralSubpathsAreSeveralCurves) {
    const auto d = imported(svgWith(R"(<path id="o" d="M0 0 L10 0 L10 10 Z M20 20 C 30 30 40 30 50 20"/>)"));
    ASSERT_EQ(d.curves.size(), 2u);
    EXPECT_EQ(d.curves[0].name, "o");
    EXPECT_EQ(d.curves[1].name, "o 2");
    EXPECT_EQ(d.curves[1].spec.type, CurveType::Bezier);
}

double worstRadiusError(const core::Curve& c, Vec2 centre, double radius) {
    double worst = 0;
    const auto dom = c.domain();
    for (int i = 0; i <= 400; ++i)
        worst = std::max(worst, std::abs(glm::length(c.point(dom.t0 + dom.length() * i / 400.0) - centre) - radius));
    return worst;
}

TEST(SvgImport, ArcsExactlyAsNurbs) {
    // A full circle of radius 100 around (500, 350) as two half arcs.
    const auto d = imported(svgWith(R"(<path d="M400 350 A100 100 0 0 1 600 350 A100 100 0 0 1 400 350 Z"/>)"));
    ASSERT_EQ(d.curves.size(), 1u);
    EXPECT_EQ(d.curves[0].spec.type, CurveType::Nurbs);
    EXPECT_EQ(d.curves[0].spec.degree, 2);
    auto c = core::makeCurve(d.curves[0].spec);
    ASSERT_TRUE(c.ok()) << c.error().message;
    EXPECT_LE(worstRadiusError(c.value(), {500, 350}, 100), 1e-10);
}

TEST(SvgImport, ArcsWithCubicsInOneNurbsOfDegreeThree) {
    const auto d = imported(svgWith(R"(<path d="M0 0 C 10 10 20 10 30 0 A 15 15 0 0 0 60 0"/>)"));
    ASSERT_EQ(d.curves.size(), 1u);
    EXPECT_EQ(d.curves[0].spec.type, CurveType::Nurbs);
    EXPECT_EQ(d.curves[0].spec.degree, 3);
    auto c = core::makeCurve(d.curves[0].spec);
    ASSERT_TRUE(c.ok()) << c.error().message;
    // The arc's half: the curve parameter from 1 to 3 (two quarter pieces) is on the circle.
    for (int i = 0; i <= 50; ++i) {
        const Vec2 p = c->point(1.0 + 2.0 * i / 50.0);
        EXPECT_NEAR(glm::length(p - Vec2(45, 700)), 15.0, 1e-10);
    }
}

TEST(SvgImport, ArcsAsCubicsWithinTolerance) {
    for (const double tolerance : {1.0, 0.01, 1e-5}) {
        SvgImportOptions options;
        options.arcsAsNurbs = false;
        options.tolerance = tolerance;
        const auto d = imported(svgWith(R"(<path d="M400 350 A100 100 0 0 1 600 350 A100 100 0 0 1 400 350 Z"/>)"), options);
        ASSERT_EQ(d.curves.size(), 1u);
        EXPECT_EQ(d.curves[0].spec.type, CurveType::Bezier);
        EXPECT_TRUE(d.curves[0].spec.closed);
        auto c = core::makeCurve(d.curves[0].spec);
        ASSERT_TRUE(c.ok()) << c.error().message;
        const double worst = worstRadiusError(c.value(), {500, 350}, 100);
        EXPECT_LE(worst, tolerance) << tolerance;
        EXPECT_GT(worst, tolerance / 200) << tolerance;
    }
}

TEST(SvgImport, TransformsOfThePathAndItsGroupsApply) {
    const auto d = imported(svgWith(R"~(<g transform="translate(100, 50)"><g transform="scale(2)">
        <path transform="rotate(90)" d="M 0 0 L 10 0"/></g></g><path d="M 1 1 L 2 2"/>)~"));
    ASSERT_EQ(d.curves.size(), 2u);
    const auto& p = d.curves[0].spec.points;
    EXPECT_NEAR(p[0].x, 100, 1e-12);
    EXPECT_NEAR(p[0].y, 700 - 50, 1e-12);
    EXPECT_NEAR(p[1].x, 100, 1e-12);
    EXPECT_NEAR(p[1].y, 700 - 70, 1e-12);
    EXPECT_EQ(d.curves[1].spec.points[0], Vec2(1, 699)) << "the group's transform ends with the group";
}

TEST(SvgImport, SkipsNonRenderedContainersAndEntities) {
    const auto d = imported(svgWith(R"(<defs><path id="hidden" d="M0 0 L1 1"/></defs>
        <clipPath><path d="M0 0 L1 1"/></clipPath><path id="a&amp;b" d="M0&#x20;0 L 5 5"/>)"));
    ASSERT_EQ(d.curves.size(), 1u);
    EXPECT_EQ(d.curves[0].name, "a&b");
}

// The basic shapes are the paths SVG 2 defines them to be: a circle is an exact NURBS circle, a
// rounded rect has elliptical corners, and their transforms apply as to a path.
TEST(SvgImport, BasicShapesAreTheirEquivalentPaths) {
    const auto d = imported(svgWith(R"~(
        <circle id="c" cx="500" cy="350" r="100"/>
        <ellipse cx="200" cy="300" rx="80" ry="40"/>
        <rect x="10" y="20" width="300" height="100"/>
        <rect x="10" y="200" width="300" height="100" rx="20"/>
        <line x1="0" y1="0" x2="50mm" y2="0"/>
        <polyline points="0,0 10,10 20,0"/>
        <polygon points="0 0, 10 0 10 10" transform="translate(100 0)"/>
        <circle r="0"/><rect width="10"/><polyline points="5 5"/>)~"));
    ASSERT_EQ(d.curves.size(), 7u) << "the shapes that draw nothing give no curve";
    auto curve = [&](std::size_t i) {
        auto c = core::makeCurve(d.curves[i].spec);
        EXPECT_TRUE(c.ok()) << d.curves[i].name;
        return c.value();
    };
    // The circle: y flipped about 350, so the same centre.
    EXPECT_EQ(d.curves[0].name, "c");
    EXPECT_EQ(d.curves[0].spec.type, CurveType::Nurbs);
    EXPECT_LE(worstRadiusError(curve(0), {500, 350}, 100), 1e-10);
    EXPECT_EQ(d.curves[0].spec.points.front(), d.curves[0].spec.points.back()) << "all the way round";
    // The ellipse: (x - 200)^2 / 80^2 + (y - 400)^2 / 40^2 = 1 all round.
    EXPECT_EQ(d.curves[1].name, "ellipse 1");
    {
        const core::Curve e = curve(1);
        for (int i = 0; i <= 200; ++i) {
            const Vec2 p = e.point(e.domain().t0 + e.domain().length() * i / 200.0);
            const double q = std::pow((p.x - 200) / 80, 2) + std::pow((p.y - 400) / 40, 2);
            EXPECT_NEAR(q, 1.0, 1e-10) << i;
        }
    }
    // A plain rect: a closed polyline through its corners.
    EXPECT_EQ(d.curves[2].name, "rect 1");
    EXPECT_EQ(d.curves[2].spec.type, CurveType::Polyline);
    EXPECT_TRUE(d.curves[2].spec.closed);
    EXPECT_EQ(d.curves[2].spec.points, (std::vector<Vec2>{{10, 680}, {310, 680}, {310, 580}, {10, 580}}));
    // A rounded one: rx alone stands for ry too; the corner arc is a quarter circle of radius 20.
    EXPECT_EQ(d.curves[3].name, "rect 2");
    {
        const core::Curve r = curve(3);
        const core::BoundingBox box = core::boundingBox(r);
        EXPECT_NEAR(box.min.x, 10, 1e-9);
        EXPECT_NEAR(box.max.x, 310, 1e-9);
        EXPECT_NEAR(box.min.y, 700 - 300, 1e-9);
        EXPECT_NEAR(box.max.y, 700 - 200, 1e-9);
        double nearCorner = 1e9;  // the curve's nearest approach to the sharp corner (10, 500)
        for (int i = 0; i <= 2000; ++i)
            nearCorner = std::min(nearCorner, glm::length(r.point(r.domain().t0 + r.domain().length() * i / 2000.0) - Vec2(10, 500)));
        EXPECT_NEAR(nearCorner, 20.0 * (std::sqrt(2.0) - 1.0), 1e-3) << "a quarter circle of radius 20 at the corner";
    }
    // A line with a length unit, a polyline, a polygon with its transform.
    EXPECT_EQ(d.curves[4].spec.points, (std::vector<Vec2>{{0, 700}, {50 * 96 / 25.4, 700}}));
    EXPECT_EQ(d.curves[5].spec.points, (std::vector<Vec2>{{0, 700}, {10, 690}, {20, 700}}));
    EXPECT_FALSE(d.curves[5].spec.closed);
    EXPECT_EQ(d.curves[6].name, "polygon 1");
    EXPECT_TRUE(d.curves[6].spec.closed);
    EXPECT_EQ(d.curves[6].spec.points.front(), Vec2(100, 700));
}

// SVG 2's rules at the edges: auto and negative radii, corners that use a whole side, elliptical
// corners, an odd count of polyline numbers.
TEST(SvgImport, BasicShapesFollowSvgsRulesAtTheEdges) {
    const auto d = imported(svgWith(R"~(
        <ellipse cx="100" cy="100" rx="auto" ry="30"/>
        <ellipse cx="100" cy="100" rx="-5" ry="30"/>
        <rect x="0" y="0" width="20" height="20" rx="10"/>
        <rect x="0" y="0" width="100" height="40" rx="auto" ry="10"/>
        <rect x="0" y="0" width="100" height="40" rx="30" ry="10"/>
        <rect x="0" y="0" width="100" height="40" rx="-3"/>
        <polyline points="0 0 10 0 10 10 7"/>
        <rect width="auto" height="10"/>)~"));
    ASSERT_EQ(d.curves.size(), 7u) << "width=auto is 0 for a rect: nothing drawn";
    auto curve = [&](std::size_t i) { return core::makeCurve(d.curves[i].spec).value(); };
    auto radiusError = [&](std::size_t i, Vec2 centre, double r) { return worstRadiusError(curve(i), centre, r); };
    EXPECT_LE(radiusError(0, {100, 600}, 30), 1e-10) << "rx=auto: a circle of ry";
    EXPECT_LE(radiusError(1, {100, 600}, 30), 1e-10) << "a negative rx falls back to auto";
    EXPECT_LE(radiusError(2, {10, 690}, 10), 1e-10) << "rx = w/2 on a square: a circle, no sides";
    // No two consecutive equal control points anywhere: no side of no length.
    for (std::size_t i = 0; i + 1 < d.curves[2].spec.points.size(); ++i)
        EXPECT_GT(glm::length(d.curves[2].spec.points[i + 1] - d.curves[2].spec.points[i]), 1e-9) << i;
    // Elliptical corners: the top-left corner's arc from (0, 30) to (30, 40) in SVG terms
    // lies on the ellipse ((x - 30)/30)^2 + ((y - 10)/10)^2 = 1 (here y flipped about 350).
    for (std::size_t k : {3u, 4u}) {
        const double rx = k == 3 ? 10.0 : 30.0;
        const core::Curve r = curve(k);
        int onCorner = 0;
        for (int i = 0; i <= 4000; ++i) {
            const Vec2 p = r.point(r.domain().t0 + r.domain().length() * i / 4000.0);
            const double sx = p.x, sy = 700 - p.y;
            if (sx < rx && sy < 10) {
                ++onCorner;
                EXPECT_NEAR(std::pow((sx - rx) / rx, 2) + std::pow((sy - 10) / 10, 2), 1.0, 1e-9) << k << " at " << sx << ", " << sy;
            }
        }
        EXPECT_GT(onCorner, 10) << k;
    }
    EXPECT_EQ(d.curves[5].spec.type, CurveType::Polyline) << "a negative rx counts as absent: square corners";
    EXPECT_EQ(d.curves[6].spec.points, (std::vector<Vec2>{{0, 700}, {10, 700}, {10, 690}})) << "the lone 7 is dropped";
}

TEST(SvgImport, ABasicShapeWithABadLengthNamesItsAttribute) {
    EXPECT_CONTAINS(errorOf(svgWith("<rect\n width=\"50%\" height=\"10\"/>")),
                    "in.svg:4: rect 'rect 1': width=\"50%\": not a length (percentages are not supported)");
    EXPECT_CONTAINS(errorOf(svgWith("<circle id=\"dot\" r=\"big\"/>")), "circle 'dot': r=\"big\": not a length");
    EXPECT_CONTAINS(errorOf(svgWith("<polygon points=\"0 0 1 x\"/>")), "polygon 'polygon 1': points=\"0 0 1 x\": not a list of numbers");
    EXPECT_CONTAINS(errorOf(svgWith("<rect width=\"1e308in\" height=\"1\"/>")), "rect 'rect 1': width=\"1e308in\": too large");
    EXPECT_CONTAINS(errorOf(svgWith("<circle r=\"\x01" "big\"/>")), "r=\"\\x01big\": not a length") << "control characters quoted";
}

TEST(SvgImport, Errors) {
    EXPECT_CONTAINS(errorOf(svgWith("<path id=\"bad\"\n d=\"M 0 0 L 5\"/>")), "in.svg:4: path 'bad': path data at offset");
    EXPECT_CONTAINS(errorOf("<html></html>"), "in.svg: no <svg> element");
    EXPECT_CONTAINS(errorOf("<svg><path d=\"M0 0 L1 1></svg>"), "in.svg:1: malformed XML: unterminated value of d");
    EXPECT_CONTAINS(errorOf("<svg><!-- never closed"), "malformed XML: unterminated <!--");
    EXPECT_CONTAINS(errorOf(svgWith(R"~(<g transform="wobble(3)"><path d="M0 0 L1 1"/></g>)~")), "not an SVG transform list");
    EXPECT_CONTAINS(errorOf(svgWith(R"~(<path transform="scale(1e300)" d="M0 0 L1e300 1e300"/>)~")), "overflow");
}

TEST(SvgImport, ExportThenImportGivesTheSameCurves) {
    model::Document doc;
    core::CurveSpec s;
    s.type = CurveType::CatmullRom;
    s.points = {{100, 100}, {300, 500}, {600, 200}, {900, 600}};
    doc.curves.push_back({"cr", s, ""});
    s = {};
    s.type = CurveType::Polyline;
    s.points = {{10, 10}, {990, 690}, {10, 690}};
    s.closed = true;
    doc.curves.push_back({"tri", s, ""});
    auto svg = exportSvg(doc);
    ASSERT_TRUE(svg.ok()) << svg.error().message;
    const auto back = imported(svg.value());
    ASSERT_EQ(back.curves.size(), 2u);
    EXPECT_EQ(back.curves[0].name, "cr");
    EXPECT_EQ(back.curves[0].spec.type, CurveType::Bezier);
    EXPECT_EQ(back.curves[1].spec.type, CurveType::Polyline);
    EXPECT_TRUE(back.curves[1].spec.closed);
    EXPECT_EQ(back.curves[1].spec.points, doc.curves[1].spec.points);
    auto original = core::makeCurve(doc.curves[0].spec);
    auto copy = core::makeCurve(back.curves[0].spec);
    ASSERT_TRUE(original.ok() && copy.ok());
    ASSERT_EQ(original->domain(), copy->domain());
    for (int i = 0; i <= 300; ++i) {
        const double t = 3.0 * i / 300.0;
        EXPECT_NEAR(glm::length(original->point(t) - copy->point(t)), 0.0, 1e-9) << t;
    }
}

}  // namespace
}  // namespace curvedit::io
