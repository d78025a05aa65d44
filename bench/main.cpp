// curvedit-bench entry point: prints the corpus table, runs the registered benchmarks (flatten,
// sample, drag; pick some with --benchmark_filter=...) and prints the derived summary.
#include "corpus_table.h"
#include "summary.h"

#include <benchmark/benchmark.h>

#include <cstring>

int main(int argc, char** argv) {
    bool table = true;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--no-table") == 0) table = false, argv[i] = argv[argc - 1], --argc, --i;
    if (table) curvedit::bench::printCorpusTable();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    curvedit::bench::CollectingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    curvedit::bench::printSummary(reporter);
    benchmark::Shutdown();
    return 0;
}
