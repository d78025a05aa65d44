// Flattening throughput of the adaptive method and both baselines on the corpus.
#include "core/curve.h"
#include "core/flatten.h"
#include "core/flatten_baselines.h"
#include "core/flatten_corpus.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <span>
#include <string>
#include <vector>

namespace curvedit::bench {
namespace {

using namespace curvedit::core;

const std::vector<std::vector<BezierSegment>>& corpusSegments() {
    static const std::vector<std::vector<BezierSegment>> segs = [] {
        std::vector<std::vector<BezierSegment>> out;
        for (const CorpusCurve& c : flattenCorpus()) {
            Result<Curve> curve = makeCurve(c.spec);
            if (curve) out.push_back(curve->bezierSegments());
        }
        return out;
    }();
    return segs;
}

using Method = Result<Polyline> (*)(std::span<const BezierSegment>, double);

Result<Polyline> adaptive(std::span<const BezierSegment> s, double eps) { return flatten(s, eps); }

void flattenCorpusBench(benchmark::State& state, Method method, double eps) {
    const auto& corpus = corpusSegments();
    std::size_t chords = 0, curves = 0;
    for (auto _ : state) {
        for (const auto& segs : corpus) {
            Result<Polyline> p = method(segs, eps);
            if (!p) {
                state.SkipWithError(p.error().message.c_str());
                return;
            }
            chords += p->chordCount();
            benchmark::DoNotOptimize(p->points.data());
        }
        curves += corpus.size();
    }
    state.counters["curves/s"] = benchmark::Counter(static_cast<double>(curves), benchmark::Counter::kIsRate);
    state.counters["segments/s"] = benchmark::Counter(static_cast<double>(chords), benchmark::Counter::kIsRate);
}

// The speed ratio measured in pairs: each iteration flattens the corpus with the adaptive method
// and then with Wang's, so that a slow spell of the machine (this VM's rates swing by a third
// between runs) falls on both alike. Reports the median over iterations of
// (Wang's time / the adaptive method's time): above 1, the adaptive method is faster.
void pairedRatioBench(benchmark::State& state, double eps) {
    using Clock = std::chrono::steady_clock;
    const auto& corpus = corpusSegments();
    std::vector<double> ratios;
    auto pass = [&](Method method) {
        const auto start = Clock::now();
        for (const auto& segs : corpus) {
            Result<Polyline> p = method(segs, eps);
            benchmark::DoNotOptimize(p);
        }
        return std::chrono::duration<double>(Clock::now() - start).count();
    };
    for (auto _ : state) {
        const double adaptiveTime = pass(&adaptive);
        const double wangTime = pass(&flattenWang);
        ratios.push_back(wangTime / adaptiveTime);
    }
    std::sort(ratios.begin(), ratios.end());
    state.counters["speed vs wang"] = ratios.empty() ? 0.0 : ratios[ratios.size() / 2];
}

const bool registered = [] {
    const std::pair<const char*, Method> methods[] = {
        {"adaptive", &adaptive}, {"wang", &flattenWang}, {"subdivision", &flattenSubdivision}};
    for (const char* eps : {"1", "0.25", "0.1", "0.01"}) {
        for (const auto& [name, method] : methods) {
            const double e = std::stod(eps);
            const Method m = method;
            benchmark::RegisterBenchmark((std::string("flatten/") + name + "/eps:" + eps).c_str(),
                                         [m, e](benchmark::State& st) { flattenCorpusBench(st, m, e); })
                ->Unit(benchmark::kMicrosecond)
                ->MinTime(0.05)
                ->Repetitions(15)
                ->ReportAggregatesOnly(true);
        }
    }
    for (const char* eps : {"1", "0.25", "0.1", "0.01"}) {
        const double e = std::stod(eps);
        benchmark::RegisterBenchmark((std::string("flatten/paired/eps:") + eps).c_str(),
                                     [e](benchmark::State& st) { pairedRatioBench(st, e); })
            ->Unit(benchmark::kMicrosecond)
            ->MinTime(0.5);
    }
    return true;
}();

}  // namespace
}  // namespace curvedit::bench
