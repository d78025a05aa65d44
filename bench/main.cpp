// curvedit-bench entry point: prints the corpus table, then runs the registered benchmarks.
#include "corpus_table.h"

#include <benchmark/benchmark.h>

int main(int argc, char** argv) {
    curvedit::bench::printCorpusTable();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
