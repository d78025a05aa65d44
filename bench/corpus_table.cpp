// The corpus table (see corpus_table.h).
#include "corpus_table.h"

#include "core/curve.h"
#include "core/flatten.h"
#include "core/flatten_baselines.h"
#include "core/flatten_corpus.h"
#include "core/tessellation.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <vector>

namespace curvedit::bench {

using namespace curvedit::core;

namespace {

struct Method {
    const char* name;
    Result<Polyline> (*run)(const Curve&, double);
    std::vector<double> ratios;
    double worstError = 0.0;
};

Result<Polyline> adaptive(const Curve& c, double eps) { return flatten(c, eps); }
Result<Polyline> wang(const Curve& c, double eps) { return flattenWang(c, eps); }
Result<Polyline> subdivision(const Curve& c, double eps) { return flattenSubdivision(c, eps); }

}  // namespace

void printCorpusTable() {
    std::vector<double> tessRatios;
    std::array<Method, 3> methods{{{"adaptive", adaptive, {}, 0.0},
                                   {"wang", wang, {}, 0.0},
                                   {"subdivision", subdivision, {}, 0.0}}};
    std::printf("Corpus: segments / N_opt (N_opt = integral sqrt(|kappa|/(8 eps)) ds) and max error / eps\n"
                "against 20,000 dense samples in double, both directions.\n\n");
    std::printf("%-21s %5s %8s |", "curve", "eps", "N_opt");
    for (const Method& m : methods) std::printf(" %11s %5s %5s |", m.name, "ratio", "err");
    std::printf("\n");
    for (const CorpusCurve& c : flattenCorpus()) {
        Result<Curve> curve = makeCurve(c.spec);
        if (!curve) {
            std::printf("%-21s: %s\n", c.name.c_str(), curve.error().message.c_str());
            continue;
        }
        const std::vector<BezierSegment> segs = curve->bezierSegments();
        for (double eps : corpusTolerances()) {
            const double nopt = optimalSegmentCount(segs, eps);
            // The renderer's per-segment blocks (tessellation.h) pay a vertex at every joint.
            Result<TessellatedCurve> tess = TessellatedCurve::make(*curve, eps);
            if (tess) tessRatios.push_back(static_cast<double>(tess->vertexCount() - tess->segmentCount()) / nopt);
            std::printf("%-21s %5g %8.2f |", c.name.c_str(), eps, nopt);
            for (Method& m : methods) {
                Result<Polyline> poly = m.run(*curve, eps);
                if (!poly) {
                    std::printf(" %s |", poly.error().message.c_str());
                    continue;
                }
                const double err = measureDeviation(segs, *poly, 20000).max() / eps;
                const double ratio = static_cast<double>(poly->chordCount()) / nopt;
                m.ratios.push_back(ratio);
                m.worstError = std::max(m.worstError, err);
                std::printf(" %11zu %5.3f %5.3f |", poly->chordCount(), ratio, err);
            }
            std::printf("\n");
        }
    }
    std::printf("\n");
    for (Method& m : methods) {
        std::sort(m.ratios.begin(), m.ratios.end());
        if (m.ratios.empty()) continue;
        std::printf("%-11s segments/N_opt: median %.3f, worst %.3f; max error/eps %.4f\n", m.name,
                    m.ratios[m.ratios.size() / 2], m.ratios.back(), m.worstError);
    }
    std::sort(tessRatios.begin(), tessRatios.end());
    if (!tessRatios.empty())
        std::printf("renderer blocks (TessellatedCurve, one block per segment, float32 budget) segments/N_opt: "
                    "median %.3f, worst %.3f\n", tessRatios[tessRatios.size() / 2], tessRatios.back());
    std::printf("\n");
}

}  // namespace curvedit::bench
