// Collects the Google Benchmark results of curvedit-bench and prints the derived figures the
// issue asks for (ratios to the baselines, drag-update scaling) after the runs.
#pragma once
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace curvedit::bench {

/// The console reporter, keeping every run's counters and real time (ns per iteration).
class CollectingReporter : public benchmark::ConsoleReporter {
public:
    void ReportRuns(const std::vector<Run>& runs) override;

    struct Result {
        double realTimeNs = 0.0;
        double cpuTimeNs = 0.0;
        std::map<std::string, double> counters;
        bool fromMedian = false;  ///< the median of repetitions (else the one run)
    };
    const std::map<std::string, Result>& results() const { return m_results; }

private:
    std::map<std::string, Result> m_results;
};

/// Prints flattening speed relative to Wang's baseline, sampling speed relative to naive
/// Cox-de Boor, and the drag-update times with their 1e6 / 1e2 ratio.
void printSummary(const CollectingReporter& reporter);

}  // namespace curvedit::bench
