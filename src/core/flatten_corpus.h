// The reference curves of the tessellation issue, on which flattening quality is measured by the
// tests and by curvedit-bench. Each is about 1000 document units wide.
#pragma once
#include "core/curve_spec.h"

#include <string>
#include <vector>

namespace curvedit::core {

struct CorpusCurve {
    std::string name;  ///< short identifier, e.g. "s-curve"
    CurveSpec spec;    ///< valid: makeCurve(spec) succeeds
};

/// S-curve with an inflection, NURBS quarter circle, cubic with a loop, tall arch, near-cusp
/// cubic, degree-3 and degree-7 B-splines, Catmull-Rom through 50 points, full NURBS circle.
std::vector<CorpusCurve> flattenCorpus();

/// The tolerances of the issue: 1, 0.25, 0.1 and 0.01 document units.
std::vector<double> corpusTolerances();

}  // namespace curvedit::core
