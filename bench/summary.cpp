// Derived figures of curvedit-bench (see summary.h).
#include "summary.h"

#include <cstdio>

namespace curvedit::bench {

void CollectingReporter::ReportRuns(const std::vector<Run>& runs) {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
        // A repeated benchmark counts by its median (its runs are interleaved with the others'
        // by main, so that a slow spell of the machine does not fall on one method only).
        const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
        if (r.run_type != Run::RT_Iteration && !median) continue;
        // Names as registered, without the "/min_time:..." and "/repeats:..." the library appends.
        std::string name = r.run_name.function_name;
        if (!r.run_name.args.empty()) name += "/" + r.run_name.args;
        Result& out = m_results[name];
        if (!median && out.fromMedian) continue;
        out.fromMedian = median;
        const double toNs = r.time_unit == benchmark::kNanosecond    ? 1.0
                            : r.time_unit == benchmark::kMicrosecond ? 1e3
                            : r.time_unit == benchmark::kMillisecond ? 1e6
                                                                     : 1e9;
        out.realTimeNs = r.GetAdjustedRealTime() * toNs;
        out.cpuTimeNs = r.GetAdjustedCPUTime() * toNs;
        for (const auto& [name, counter] : r.counters) out.counters[name] = counter.value;
    }
}

namespace {

const CollectingReporter::Result* find(const CollectingReporter& rep, const std::string& name) {
    auto it = rep.results().find(name);
    return it == rep.results().end() ? nullptr : &it->second;
}

double counter(const CollectingReporter::Result* r, const char* name) {
    if (!r) return 0.0;
    auto it = r->counters.find(name);
    return it == r->counters.end() ? 0.0 : it->second;
}

}  // namespace

void printSummary(const CollectingReporter& rep) {
    std::printf("\nFlattening throughput on the corpus (all 9 curves per iteration), ratio to Wang:\n");
    std::printf("%6s | %-12s %12s %14s %9s\n", "eps", "method", "curves/s", "segments/s", "vs wang");
    for (const char* eps : {"1", "0.25", "0.1", "0.01"}) {
        const double wang = counter(find(rep, std::string("flatten/wang/eps:") + eps), "curves/s");
        for (const char* m : {"adaptive", "wang", "subdivision"}) {
            const auto* r = find(rep, std::string("flatten/") + m + "/eps:" + eps);
            if (!r) continue;
            const double c = counter(r, "curves/s");
            std::printf("%6s | %-12s %12.0f %14.0f %9.2f\n", eps, m, c, counter(r, "segments/s"), wang > 0 ? c / wang : 0.0);
        }
    }

    std::printf("\nSpeed vs Wang measured in pairs (each iteration runs both methods on the corpus, one\n"
                "after the other; median over iterations of Wang's time / the adaptive method's time):\n");
    for (const char* eps : {"1", "0.25", "0.1", "0.01"}) {
        const auto* r = find(rep, std::string("flatten/paired/eps:") + eps);
        if (r) std::printf("%6s | %9.2f\n", eps, counter(r, "speed vs wang"));
    }

    std::printf("\nSampling throughput (points/s, one core), ratio to naive per-point Cox-de Boor:\n");
    std::printf("%-16s %14s %14s %10s\n", "curve", "sampled", "cox-de-boor", "ratio");
    for (const char* c : {"bezier-3", "bspline-3", "bspline-7", "nurbs-3"}) {
        const double fd = counter(find(rep, std::string("sample/forward-differences/") + c), "points/s");
        const double cdb = counter(find(rep, std::string("sample/cox-de-boor/") + c), "points/s");
        if (fd <= 0.0) continue;
        std::printf("%-16s %14.3e %14.3e %10.0f\n", c, fd, cdb, cdb > 0 ? fd / cdb : 0.0);
    }

    std::printf("\nDrag update (move one control of a cubic B-spline, re-flatten its support), CPU time\n"
                "(wall time in brackets; rates above are per CPU second too):\n");
    double base = 0.0;
    for (const char* n : {"100", "10000", "1000000"}) {
        const auto* r = find(rep, std::string("drag/points:") + n);
        if (!r) continue;
        if (base == 0.0) base = r->cpuTimeNs;
        std::printf("%9s points: %9.2f us per update (x%.2f of 100 points) [wall %.2f us]\n", n, r->cpuTimeNs / 1e3,
                    base > 0 ? r->cpuTimeNs / base : 0.0, r->realTimeNs / 1e3);
    }
}

}  // namespace curvedit::bench
