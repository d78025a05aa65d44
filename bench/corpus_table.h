// The corpus table of curvedit-bench: segments / N_opt and max error / eps per method and curve.
#pragma once

namespace curvedit::bench {

/// Flattens every corpus curve at every corpus tolerance with the adaptive method and both
/// baselines, measures each polyline against dense samples and prints the table with a summary.
void printCorpusTable();

}  // namespace curvedit::bench
