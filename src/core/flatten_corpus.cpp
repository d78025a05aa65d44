// The reference curves of the tessellation issue (see flatten_corpus.h).
#include "core/flatten_corpus.h"

#include <cmath>
#include <numbers>

namespace curvedit::core {
namespace {

CurveSpec bezier(std::vector<Vec2> points) {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = static_cast<int>(points.size()) - 1;
    s.points = std::move(points);
    return s;
}

CurveSpec bspline(int degree, std::vector<Vec2> points) {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = degree;
    s.knotKind = KnotKind::Clamped;
    s.points = std::move(points);
    return s;
}

}  // namespace

std::vector<CorpusCurve> flattenCorpus() {
    std::vector<CorpusCurve> c;
    c.push_back({"s-curve", bezier({{0, 0}, {800, 0}, {200, 600}, {1000, 600}})});

    const double h = std::numbers::sqrt2 / 2.0;
    CurveSpec quarter;
    quarter.type = CurveType::Nurbs;
    quarter.degree = 2;
    quarter.points = {{1000, 0}, {1000, 1000}, {0, 1000}};
    quarter.weights = {1.0, h, 1.0};
    c.push_back({"nurbs-quarter-circle", quarter});

    c.push_back({"cubic-loop", bezier({{0, 0}, {1300, 800}, {-300, 800}, {1000, 0}})});
    c.push_back({"tall-arch", bezier({{0, 0}, {0, 4000}, {1000, 4000}, {1000, 0}})});
    // (0,0) (1000,1000) (0,1000) (1000,0) has an exact cusp at u = 1/2; moving the third point
    // 5 units right leaves a turn of about 180 degrees within a few units.
    c.push_back({"near-cusp", bezier({{0, 0}, {1000, 1000}, {5, 1000}, {1000, 0}})});

    c.push_back({"bspline-3", bspline(3, {{0, 0}, {100, 400}, {250, -100}, {400, 300}, {500, 600}, {600, 100},
                                          {750, -200}, {850, 400}, {1000, 200}})});
    c.push_back({"bspline-7", bspline(7, {{0, 0}, {60, 500}, {130, -300}, {200, 400}, {270, -100}, {340, 600},
                                          {420, 0}, {500, 500}, {580, -200}, {660, 300}, {740, -300},
                                          {810, 500}, {880, 0}, {940, 400}, {1000, 100}})});

    CurveSpec cr;
    cr.type = CurveType::CatmullRom;
    for (int k = 0; k < 50; ++k) {
        const double x = 1000.0 * k / 49.0;
        cr.points.push_back({x, 200.0 * std::sin(0.35 * k) + 60.0 * std::cos(1.3 * k)});
    }
    c.push_back({"catmull-rom-50", cr});

    CurveSpec circle;
    circle.type = CurveType::Nurbs;
    circle.degree = 2;
    circle.points = {{1000, 500}, {1000, 1000}, {500, 1000}, {0, 1000}, {0, 500},
                     {0, 0},      {500, 0},     {1000, 0},   {1000, 500}};
    circle.weights = {1, h, 1, h, 1, h, 1, h, 1};
    circle.knotKind = KnotKind::Explicit;
    circle.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
    c.push_back({"nurbs-circle", circle});
    return c;
}

std::vector<double> corpusTolerances() { return {1.0, 0.25, 0.1, 0.01}; }

}  // namespace curvedit::core
