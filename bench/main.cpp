// curvedit-bench entry point: prints the corpus table, runs the registered benchmarks (flatten,
// sample, drag; pick some with --benchmark_filter=...) and prints the derived summary.
#include "corpus_table.h"
#include "summary.h"

#include <benchmark/benchmark.h>

#include <cstring>
#include <vector>

int main(int argc, char** argv) {
    bool table = true;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--no-table") == 0) table = false, argv[i] = argv[argc - 1], --argc, --i;
    if (table) curvedit::bench::printCorpusTable();
    // Repetitions of different benchmarks interleaved (the flattening ratios compare medians of
    // runs spread over the same stretch of time), unless the command line says otherwise.
    std::vector<char*> args(argv, argv + argc);
    bool interleaving = false;
    for (int i = 1; i < argc; ++i) interleaving = interleaving || std::strstr(argv[i], "random_interleaving");
    char interleave[] = "--benchmark_enable_random_interleaving=true";
    if (!interleaving) args.insert(args.begin() + 1, interleave);
    argc = static_cast<int>(args.size());
    argv = args.data();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    curvedit::bench::CollectingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    curvedit::bench::printSummary(reporter);
    benchmark::Shutdown();
    return 0;
}
