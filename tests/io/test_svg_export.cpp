// SVG export: exact commands for polynomial curves of degree <= 3, cubics within the stated
// tolerance for the others, the y flip, the picture's box, and the optional layers.
#include "io/svg_export.h"

#include "io/svg_import.h"
#include "io/svg_path.h"

#include "core/nearest.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <random>

#include <cmath>

namespace curvedit::io {
namespace {

using core::CurveType;
using core::Vec2;

model::Document one(core::CurveSpec s, const std::string& name = "c") {
    model::Document d;
    d.curves.push_back({name, std::move(s), ""});
    return d;
}

std::string svgOf(const model::Document& d, const SvgExportOptions& o = {}) {
    auto r = exportSvg(d, o);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return r.ok() ? r.value() : "";
}

/// The d attribute of the path with the given id (plain search: std::regex recurses per
/// character and overflows the stack on long path data under ASan).
std::string pathOf(const std::string& svg, const std::string& id) {
    const auto element = svg.find("id=\"" + id + "\"");
    if (element == std::string::npos) return "";
    const auto start = svg.find(" d=\"", element);
    if (start == std::string::npos) return "";
    return svg.substr(start + 4, svg.find('"', start + 4) - (start + 4));
}

core::Curve curveOf(const core::CurveSpec& s) {
    auto c = core::makeCurve(s);
    EXPECT_TRUE(c.ok());
    return c.value();
}

TEST(SvgExport, PolylineAsLinesWithYFlippedInTheCanvas) {
    core::CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {{0, 0}, {100, 200}, {300.5, 700}};
    const std::string svg = svgOf(one(s));
    EXPECT_CONTAINS(svg, "viewBox=\"0 0 1000 700\"");
    EXPECT_CONTAINS(svg, "width=\"1000\" height=\"700\"");
    EXPECT_EQ(pathOf(svg, "curve-0"), "M0,700 L100,500 L300.5,0");
}

TEST(SvgExport, CubicBezierIsExactWithShortestNumbers) {
    core::CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 3;
    s.points = {{0.1, 0.2}, {1.0 / 3.0, 100}, {200, 100}, {300, 0}};
    EXPECT_EQ(pathOf(svgOf(one(s)), "curve-0"), "M0.1,699.8 C0.3333333333333333,600 200,600 300,700");
}

TEST(SvgExport, ClosedCurvesEndWithZ) {
    core::CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {{0, 0}, {100, 0}, {100, 100}};
    s.closed = true;
    EXPECT_EQ(pathOf(svgOf(one(s)), "curve-0"), "M0,700 L100,700 L100,600 Z") << "Z draws the last line";
}

/// Checks that the exported path data traces the curve: exact (to rounding) for polynomial
/// degree <= 3, else within tolerance, comparing piece by piece at the curve's own parameters.
double worstDeviation(const core::Curve& c, const std::string& d, double ySum) {
    auto paths = parsePathData(d);
    EXPECT_TRUE(paths.ok()) << d;
    if (!paths.ok()) return INFINITY;
    std::vector<Vec2> samples;
    for (const auto& sub : paths.value())
        for (const auto& seg : sub.segments) {
            if (seg.kind == PathSegment::Kind::Arc) {
                for (const core::BezierSegment& piece : arcToRationalQuadratics(seg))
                    for (int i = 0; i <= 10; ++i) {
                        const Vec2 q = core::evaluate(piece, i / 10.0);
                        samples.push_back({q.x, ySum - q.y});
                    }
                continue;
            }
            for (int i = 0; i <= 10; ++i) {
                const double u = i / 10.0, v = 1 - u;
                const auto& p = seg.points;
                Vec2 q = seg.kind == PathSegment::Kind::Line        ? v * p[0] + u * p[1]
                         : seg.kind == PathSegment::Kind::Quadratic ? v * v * p[0] + 2 * v * u * p[1] + u * u * p[2]
                         : v * v * v * p[0] + 3 * v * v * u * p[1] + 3 * v * u * u * p[2] + u * u * u * p[3];
                samples.push_back({q.x, ySum - q.y});
            }
        }
    // Distance from each exported sample to the curve (dense sampling of the curve).
    std::vector<Vec2> dense;
    const auto dom = c.domain();
    for (int i = 0; i <= 20000; ++i) dense.push_back(c.point(dom.t0 + dom.length() * i / 20000.0));
    double worst = 0;
    for (const Vec2 q : samples) {
        double best = INFINITY;
        for (std::size_t k = 0; k + 1 < dense.size(); ++k) {
            const Vec2 a = dense[k], b = dense[k + 1];
            const double t = std::clamp(glm::dot(q - a, b - a) / std::max(glm::dot(b - a, b - a), 1e-300), 0.0, 1.0);
            best = std::min(best, glm::length(q - (a + t * (b - a))));
        }
        worst = std::max(worst, best);
    }
    return worst;
}

TEST(SvgExport, EveryCubicFamilyIsExact) {
    core::CurveSpec hermite;
    hermite.type = CurveType::Hermite;
    hermite.points = {{100, 100}, {400, 300}, {700, 100}};
    hermite.tangents = {{300, 300}, {300, 0}, {300, -300}};
    core::CurveSpec cr;
    cr.type = CurveType::CatmullRom;
    cr.points = {{100, 100}, {300, 500}, {600, 200}, {900, 600}};
    core::CurveSpec bs;
    bs.type = CurveType::BSpline;
    bs.degree = 2;
    bs.points = {{100, 100}, {300, 600}, {500, 100}, {700, 600}, {900, 100}};
    for (const auto& s : {hermite, cr, bs}) {
        const std::string d = pathOf(svgOf(one(s)), "curve-0");
        // Quadratics stay quadratics (Q), cubics are cubics (C).
        const char command = s.degree == 2 && s.type == CurveType::BSpline ? 'Q' : 'C';
        EXPECT_EQ(std::count(d.begin(), d.end(), command), static_cast<long>(curveOf(s).segmentCount())) << d;
        EXPECT_EQ(std::count(d.begin(), d.end(), command == 'Q' ? 'C' : 'Q'), 0) << d;
        EXPECT_LE(worstDeviation(curveOf(s), d, 700), 1e-3) << core::toString(s.type);  // sampling-limited
    }
}

TEST(SvgExport, AQuadraticBezierIsOneQCommand) {
    core::CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 2;
    s.points = {{100, 100}, {250, 400}, {400, 100}};
    EXPECT_EQ(pathOf(svgOf(one(s)), "curve-0"), "M100,600 Q250,300 400,600");
}

core::CurveSpec nurbsCircle() {
    core::CurveSpec circle;
    circle.type = CurveType::Nurbs;
    circle.degree = 2;
    circle.knotKind = core::KnotKind::Explicit;
    circle.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    const double w = std::sqrt(0.5);
    circle.points = {{600, 350}, {600, 450}, {500, 450}, {400, 450}, {400, 350}, {400, 250}, {500, 250}, {600, 250}, {600, 350}};
    circle.weights = {1, w, 1, w, 1, w, 1, w, 1};
    return circle;
}

// The exact circle is four exact SVG arcs, at any tolerance (it was 32 fitted cubics at 0.01).
TEST(SvgExport, NurbsCircleIsFourExactArcs) {
    for (const double tolerance : {1.0, 1e-4}) {
        SvgExportOptions o;
        o.tolerance = tolerance;
        const std::string d = pathOf(svgOf(one(nurbsCircle()), o), "curve-0");
        EXPECT_EQ(std::count(d.begin(), d.end(), 'A'), 4) << d;
        EXPECT_EQ(std::count(d.begin(), d.end(), 'C'), 0) << d;
        auto paths = parsePathData(d);
        ASSERT_TRUE(paths.ok());
        double worst = 0;
        for (const auto& seg : paths.value()[0].segments) {
            ASSERT_EQ(seg.kind, PathSegment::Kind::Arc);
            EXPECT_NEAR(seg.radii.x, 100.0, 1e-9);
            EXPECT_NEAR(seg.radii.y, 100.0, 1e-9);
            for (const core::BezierSegment& piece : arcToRationalQuadratics(seg))
                for (int i = 0; i <= 50; ++i)
                    worst = std::max(worst, std::abs(glm::length(core::evaluate(piece, i / 50.0) - Vec2(500, 350)) - 100));
        }
        EXPECT_LE(worst, 1e-9) << "the arcs are the circle (y flipped about 350 in a 700-high picture)";
        EXPECT_EQ(d.find("0000000"), std::string::npos) << "radii without rounding noise: " << d;
    }
}

// A parabola's arc (shoulder weight 1, whatever the end weights) is one exact Q; a segment whose
// controls lie in order on its chord is one L; both read back as the same points.
TEST(SvgExport, ParabolasAreQAndStraightSegmentsAreL) {
    core::CurveSpec parabola;
    parabola.type = CurveType::Nurbs;
    parabola.degree = 2;
    parabola.points = {{100, 100}, {300, 400}, {500, 100}};
    parabola.weights = {2, 1, 0.5};
    const std::string svg = svgOf(one(parabola));
    EXPECT_EQ(pathOf(svg, "curve-0"), "M100,600 Q300,300 500,600");
    auto back = importSvg(svg, "parabola");
    ASSERT_TRUE(back.ok()) << back.error().message;
    const core::Curve original = curveOf(parabola), imported = curveOf(back->curves.at(0).spec);
    for (int i = 0; i <= 200; ++i) {
        const Vec2 p = original.point(i / 200.0);
        const auto near = core::nearestWithin(imported, p, 1.0);
        ASSERT_TRUE(near.has_value());
        EXPECT_LE(glm::length(near->point - p), 1e-9) << i;
    }
    core::CurveSpec straight;
    straight.type = CurveType::Bezier;
    straight.degree = 3;
    straight.points = {{100, 100}, {200, 150}, {300, 200}, {500, 300}};
    EXPECT_EQ(pathOf(svgOf(one(straight)), "curve-0"), "M100,600 L500,400");
    core::CurveSpec rationalLine = straight;
    rationalLine.type = CurveType::Nurbs;
    rationalLine.weights = {1, 5, 0.2, 1};
    EXPECT_EQ(pathOf(svgOf(one(rationalLine)), "curve-0"), "M100,600 L500,400") << "8 flat C before";
    // Controls on the line but out of order turn back along it: not one L.
    straight.points = {{100, 100}, {600, 350}, {300, 200}, {500, 300}};
    EXPECT_EQ(pathOf(svgOf(one(straight)), "curve-0").find('L'), std::string::npos);
}

// Elliptic arcs of any axes and turn, read back by the SVG import: the same curve, to rounding.
// Hyperbolic segments (weight above 1) have no SVG form and stay fitted cubics.
TEST(SvgExport, EllipticArcsImportBackAsTheSameCurve) {
    // Shoulder weights over the whole range written as arcs, [0.01, 0.999] (near 0 the ellipse
    // is thin, near 1 large around a short arc: where a solve for its axes had lost digits).
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(100, 900), weight(0.0101, 0.9989);
    for (int trial = 0; trial < 300; ++trial) {
        core::CurveSpec s;
        s.type = CurveType::Nurbs;
        s.degree = 2;
        for (int i = 0; i < 5; ++i) s.points.push_back({coord(rng), coord(rng)});
        // Shoulder weights w1 / sqrt(w0 w2) below 1 on both segments: arcs of ellipses.
        const double middle = 0.5 + weight(rng);
        s.weights = {1.0, std::sqrt(middle) * weight(rng), middle, std::sqrt(middle) * weight(rng), 1.0};
        s.knotKind = core::KnotKind::Explicit;
        s.knots = {0, 0, 0, 1, 1, 2, 2, 2};  // two conic segments meeting at points[2]
        const core::Curve original = curveOf(s);
        const std::string svg = svgOf(one(s));
        const std::string d = pathOf(svg, "curve-0");
        EXPECT_EQ(std::count(d.begin(), d.end(), 'A'), 2) << d;
        auto back = importSvg(svg, "round trip");
        ASSERT_TRUE(back.ok()) << back.error().message;
        ASSERT_EQ(back->curves.size(), 1u);
        const core::Curve imported = curveOf(back->curves[0].spec);
        double worst = 0.0;
        for (int i = 0; i <= 400; ++i) {
            const Vec2 p = original.point(2.0 * i / 400.0);
            const auto near = core::nearestWithin(imported, p, 1.0);
            ASSERT_TRUE(near.has_value()) << "trial " << trial << " sample " << i;
            worst = std::max(worst, glm::length(near->point - p));
        }
        EXPECT_LE(worst, 1e-8) << "trial " << trial << ": " << d;
    }
    // Beyond the range: fitted cubics within the tolerance.
    for (const double w : {0.9995, 0.005}) {
        core::CurveSpec s;
        s.type = CurveType::Nurbs;
        s.degree = 2;
        s.points = {{100, 100}, {300, 100}, {300, 300}};
        s.weights = {1, w, 1};
        const std::string d = pathOf(svgOf(one(s)), "curve-0");
        EXPECT_EQ(std::count(d.begin(), d.end(), 'A'), 0) << d;
        EXPECT_LE(worstDeviation(curveOf(s), d, 700), 0.01 + 1e-3) << w;
    }
    // A hyperbola's arc: cubics within the tolerance.
    core::CurveSpec h;
    h.type = CurveType::Nurbs;
    h.degree = 2;
    h.points = {{100, 100}, {500, 600}, {900, 100}};
    h.weights = {1, 3, 1};
    const std::string d = pathOf(svgOf(one(h)), "curve-0");
    EXPECT_EQ(std::count(d.begin(), d.end(), 'A'), 0) << d;
    EXPECT_GT(std::count(d.begin(), d.end(), 'C'), 0) << d;
    EXPECT_LE(worstDeviation(curveOf(h), d, 700), 0.01 + 1e-3);
}

TEST(SvgExport, HighDegreeBezierWithinTolerance) {
    core::CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 6;
    s.points = {{100, 100}, {200, 600}, {300, 0}, {500, 700}, {700, 0}, {800, 600}, {900, 100}};
    const auto segments = svgSegments(curveOf(s), 0.01);
    ASSERT_TRUE(segments.ok());
    const core::Curve c = curveOf(s);
    for (const auto& piece : segments.value()) {
        EXPECT_EQ(piece.degree(), 3);
        for (int i = 0; i <= 40; ++i) {
            const double u = i / 40.0;
            EXPECT_LE(glm::length(core::evaluate(piece, u) - c.point(piece.t0 + u * (piece.t1 - piece.t0))), 0.01);
        }
    }
    EXPECT_FALSE(svgSegments(c, 0.0).ok());
    EXPECT_FALSE(svgSegments(c, NAN).ok());
}

TEST(SvgExport, StronglyRationalAndHighDegreeFitsHoldEverywhere) {
    // Weights from 0.05 to 20 and a degree-7 spline: the fit is proven, so dense samples between
    // the 16 that used to decide must also stay within tolerance, with the fewest pieces that do.
    std::mt19937 rng(41);
    std::uniform_real_distribution<double> coord(0, 1000), logw(std::log(0.05), std::log(20.0));
    for (int trial = 0; trial < 12; ++trial) {
        core::CurveSpec s;
        s.type = trial % 2 ? CurveType::Nurbs : CurveType::BSpline;
        s.degree = trial % 2 ? 3 : 7;
        for (int i = 0; i < 10; ++i) s.points.push_back({coord(rng), coord(rng)});
        if (s.type == CurveType::Nurbs)
            for (int i = 0; i < 10; ++i) s.weights.push_back(std::exp(logw(rng)));
        const core::Curve c = curveOf(s);
        for (const double tolerance : {0.5, 0.01}) {
            const auto segments = svgSegments(c, tolerance);
            ASSERT_TRUE(segments.ok()) << segments.error().message;
            double worst = 0.0;
            for (const auto& piece : segments.value()) {
                for (int i = 0; i <= 400; ++i) {
                    const double u = i / 400.0;
                    worst = std::max(worst, glm::length(core::evaluate(piece, u) - c.point(piece.t0 + u * (piece.t1 - piece.t0))));
                }
            }
            EXPECT_LE(worst, tolerance) << "trial " << trial << " tolerance " << tolerance;
            EXPECT_GT(worst, 0.05 * tolerance) << "the fits use the room they have (trial " << trial << ")";
        }
    }
}

// A document far from the canvas, or a speck in it, gets a picture of its own box with a 5%
// margin, and lines of a 500th of it: the page was 10 million units wide with a 20,000-unit
// stroke for a curve 400 wide at 1e7, and a curve 0.003 wide was one dot on a 1000x700 page.
TEST(SvgExport, AFarOrTinyDocumentGetsAPictureOfItsOwnSize) {
    core::CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {{1e7, 1e7}, {1e7 + 400, 1e7 + 200}};
    const std::string far = svgOf(one(s));
    EXPECT_CONTAINS(far, "viewBox=\"9999980 9999980 440 240\"");
    EXPECT_CONTAINS(far, "stroke-width=\"0.88\"");
    s.points = {{0.001, 0.001}, {0.004, 0.0025}};
    const std::string tiny = svgOf(one(s));
    EXPECT_CONTAINS(tiny, " 0.0033 0.0018\">");  // viewBox from 0.00085 (to rounding), in document units
    EXPECT_CONTAINS(tiny, "width=\"1000\" height=\"545.4545454545455\"") << "shown 1000 px across";
    EXPECT_CONTAINS(tiny, "stroke-width=\"6.6e-06\"");
    // No curves at all: the canvas, as before.
    EXPECT_CONTAINS(svgOf(model::Document{}), "viewBox=\"0 0 1000 700\"");
}

TEST(SvgExport, PictureGrowsBeyondTheCanvasAndLayersAreOptional) {
    core::CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {{-100, -50}, {1200, 300}};
    const std::string plain = svgOf(one(s, "a<b>&\"c\""));
    EXPECT_CONTAINS(plain, "viewBox=\"-100 -50 1300 750\"");
    EXPECT_EQ(pathOf(plain, "curve-0"), "M-100,700 L1200,350");  // y = (-50 + 700) - y
    EXPECT_CONTAINS(plain, "inkscape:label=\"a&lt;b&gt;&amp;&quot;c&quot;\"");
    EXPECT_EQ(plain.find("control-polygons"), std::string::npos);
    EXPECT_EQ(plain.find("<circle"), std::string::npos);
    SvgExportOptions o;
    o.controlPolygons = true;
    o.controlPoints = true;
    const std::string layered = svgOf(one(s), o);
    EXPECT_CONTAINS(layered, "<g id=\"control-polygons\" class=\"curvedit-helper\" inkscape:groupmode=\"layer\"");
    EXPECT_CONTAINS(layered, "<circle cx=\"-100\" cy=\"700\"");
}

TEST(SvgExport, RefusesInvalidCurves) {
    core::CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {{0, 0}};
    auto r = exportSvg(one(s, "lonely"));
    ASSERT_FALSE(r.ok());
    EXPECT_CONTAINS(r.error().message, "curves[0] (lonely): ");
}

}  // namespace
}  // namespace curvedit::io
