// Uniform sampling throughput: forward differencing per polynomial segment against naive
// per-point Cox-de Boor (the lecture's recurrence for every basis function at every point).
#include "core/curve.h"
#include "core/forward_difference.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

namespace curvedit::bench {
namespace {

using namespace curvedit::core;

// 100 points on a wavy circle, so every family has 100 controls' worth of segments.
std::vector<Vec2> wavyPoints(std::size_t n) {
    std::vector<Vec2> p;
    for (std::size_t k = 0; k < n; ++k) {
        const double a = 0.07 * static_cast<double>(k);
        const double r = 400.0 + 80.0 * std::sin(0.9 * static_cast<double>(k));
        p.push_back({500.0 + r * std::cos(a), 500.0 + r * std::sin(a)});
    }
    return p;
}

CurveSpec specFor(const std::string& kind) {
    CurveSpec s;
    if (kind == "bezier-3") {
        s.type = CurveType::Bezier;
        s.degree = 3;
        s.points = {{0, 0}, {300, 900}, {700, -300}, {1000, 500}};
        return s;
    }
    s.type = kind == "nurbs-3" ? CurveType::Nurbs : CurveType::BSpline;
    s.degree = kind == "bspline-7" ? 7 : 3;
    s.points = wavyPoints(100);
    if (s.type == CurveType::Nurbs)
        for (std::size_t k = 0; k < s.points.size(); ++k) s.weights.push_back(1.0 + 0.5 * std::sin(0.3 * static_cast<double>(k)));
    return s;
}

// Steps per segment: a single Bézier gets as many points as the B-splines have in total.
std::size_t stepsFor(const std::string& kind) { return kind == "bezier-3" ? 32768 : 256; }

void forwardDifferenceBench(benchmark::State& state, const std::string& kind) {
    Result<Curve> c = makeCurve(specFor(kind));
    if (!c) return state.SkipWithError(c.error().message.c_str());
    const std::size_t steps = stepsFor(kind);
    std::vector<Vec2> out(c->segmentCount() * steps + 1);
    for (auto _ : state) {
        if (!sampleCurveInto(*c, steps, out).ok()) return state.SkipWithError("sampling failed");
        benchmark::DoNotOptimize(out.data());
        benchmark::ClobberMemory();
    }
    state.counters["points/s"] = benchmark::Counter(static_cast<double>(out.size()) * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}

// p(t) = sum_i N_i(t) w_i P_i / sum_i N_i(t) w_i with every N_i from coxDeBoor(): what a
// textbook evaluator does per point.
void coxDeBoorBench(benchmark::State& state, const std::string& kind) {
    Result<Curve> c = makeCurve(specFor(kind));
    if (!c) return state.SkipWithError(c.error().message.c_str());
    std::vector<double> knots = c->knots();
    const int degree = c->degree();
    if (knots.empty()) {  // the Bézier as a B-spline on [0^(d+1), 1^(d+1)]
        knots.assign(static_cast<std::size_t>(degree) + 1, 0.0);
        knots.insert(knots.end(), static_cast<std::size_t>(degree) + 1, 1.0);
    }
    const std::vector<Vec2>& pts = c->effectivePoints().empty() ? c->points() : c->effectivePoints();
    const std::vector<double> w = c->effectiveWeights();
    const Interval dom = c->domain();
    const std::size_t points = 2000;
    for (auto _ : state) {
        for (std::size_t j = 0; j < points; ++j) {
            const double t = dom.t0 + dom.length() * static_cast<double>(j) / static_cast<double>(points - 1);
            const std::vector<double> n = coxDeBoor(knots, degree, t);
            Vec2 num(0.0);
            double den = 0.0;
            for (std::size_t i = 0; i < n.size() && i < pts.size(); ++i) {
                const double wi = w.empty() ? 1.0 : w[i];
                num += n[i] * wi * pts[i];
                den += n[i] * wi;
            }
            benchmark::DoNotOptimize(num / den);
        }
    }
    state.counters["points/s"] = benchmark::Counter(static_cast<double>(points) * static_cast<double>(state.iterations()),
                                                    benchmark::Counter::kIsRate);
}

const bool registered = [] {
    for (const char* kind : {"bezier-3", "bspline-3", "bspline-7", "nurbs-3"}) {
        const std::string k = kind;
        benchmark::RegisterBenchmark(("sample/forward-differences/" + k).c_str(),
                                     [k](benchmark::State& st) { forwardDifferenceBench(st, k); })
            ->Unit(benchmark::kMicrosecond)
            ->MinTime(0.3);
        benchmark::RegisterBenchmark(("sample/cox-de-boor/" + k).c_str(),
                                     [k](benchmark::State& st) { coxDeBoorBench(st, k); })
            ->Unit(benchmark::kMicrosecond)
            ->MinTime(0.3);
    }
    return true;
}();

}  // namespace
}  // namespace curvedit::bench
