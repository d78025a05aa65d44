// Drag-update time: one control of a cubic B-spline with 1e2, 1e4 or 1e6 points moves; only its
// support is re-flattened (TessellatedCurve::moveControl).
#include "core/curve.h"
#include "core/tessellation.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <string>

namespace curvedit::bench {
namespace {

using namespace curvedit::core;

// n points winding around a ring inside a 1000 x 1000 box, so coordinates (and float32 rounding)
// do not grow with n, and every segment has a similar amount of curvature.
CurveSpec ring(std::size_t n) {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 3;
    for (std::size_t k = 0; k < n; ++k) {
        const double a = 0.05 * static_cast<double>(k);
        const double r = 350.0 + 100.0 * std::sin(0.013 * static_cast<double>(k));
        s.points.push_back({500.0 + r * std::cos(a), 500.0 + r * std::sin(a)});
    }
    return s;
}

void dragBench(benchmark::State& state) {
    const std::size_t n = static_cast<std::size_t>(state.range(0));
    Result<Curve> c = makeCurve(ring(n));
    if (!c) return state.SkipWithError(c.error().message.c_str());
    Result<TessellatedCurve> t = TessellatedCurve::make(std::move(c).value(), 0.1);
    if (!t) return state.SkipWithError(t.error().message.c_str());
    const std::size_t i = n / 2;
    const Vec2 home = t->curve().points()[i];
    std::size_t step = 0, shifts = 0;
    for (auto _ : state) {
        // A small back-and-forth drag, as a mouse does it.
        const double d = 0.7 * std::sin(0.37 * static_cast<double>(step++));
        if (!t->moveControl(i, home + Vec2(d, -0.6 * d)).ok()) return state.SkipWithError("move failed");
        shifts += t->lastChangeShifted() ? 1 : 0;
        benchmark::DoNotOptimize(t->vertices().data());
    }
    state.counters["vertices"] = static_cast<double>(t->vertexCount());
    state.counters["shifts"] = static_cast<double>(shifts);
}

BENCHMARK(dragBench)->Name("drag")->ArgName("points")->Arg(100)->Arg(10000)->Arg(1000000)->Unit(benchmark::kMicrosecond)->MinTime(0.3);

}  // namespace
}  // namespace curvedit::bench
