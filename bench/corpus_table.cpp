// The corpus table (see corpus_table.h).
#include "corpus_table.h"

#include "core/curve.h"
#include "core/flatten.h"
#include "core/flatten_corpus.h"

#include <algorithm>
#include <cstdio>
#include <vector>

namespace curvedit::bench {

using namespace curvedit::core;

void printCorpusTable() {
    std::vector<double> ratios;
    double worstError = 0.0;
    std::printf("%-22s %6s | %9s %8s %7s\n", "curve", "eps", "N_opt", "adaptive", "err/eps");
    for (const CorpusCurve& c : flattenCorpus()) {
        Result<Curve> curve = makeCurve(c.spec);
        if (!curve) {
            std::printf("%-22s: %s\n", c.name.c_str(), curve.error().message.c_str());
            continue;
        }
        const std::vector<BezierSegment> segs = curve->bezierSegments();
        for (double eps : corpusTolerances()) {
            const double nopt = optimalSegmentCount(segs, eps);
            Result<Polyline> poly = flatten(*curve, eps);
            if (!poly) {
                std::printf("%-22s %6g | %s\n", c.name.c_str(), eps, poly.error().message.c_str());
                continue;
            }
            const Deviation dev = measureDeviation(segs, *poly, 20000);
            const double ratio = static_cast<double>(poly->chordCount()) / nopt;
            ratios.push_back(ratio);
            worstError = std::max(worstError, dev.max() / eps);
            std::printf("%-22s %6g | %9.2f %8zu %5.3f %7.4f\n", c.name.c_str(), eps, nopt, poly->chordCount(), ratio,
                        dev.max() / eps);
        }
    }
    std::sort(ratios.begin(), ratios.end());
    if (!ratios.empty())
        std::printf("adaptive: segments/N_opt median %.3f worst %.3f, max err/eps %.4f\n", ratios[ratios.size() / 2],
                    ratios.back(), worstError);
}

}  // namespace curvedit::bench
