// Editing a knot vector by hand (the knot ruler): moving one knot keeps the vector valid, and
// multiplicities are what the ruler shows.
//
// A knot u_k may move only between its neighbours, u_{k-1} <= u_k <= u_{k+1}; reaching a
// neighbour raises the multiplicity, which may not pass degree + 1 (and inner knots of
// multiplicity degree + 1 break the curve into pieces, C^-1, which the ruler allows: the lecture's
// discontinuity "at certain points"). The domain [u_p, u_n] must stay non-empty.
#pragma once
#include "core/result.h"

#include <cstddef>
#include <vector>

namespace curvedit::core {

struct KnotRun {
    double value = 0.0;
    std::size_t first = 0;         ///< index of the first knot of the run
    std::size_t multiplicity = 0;  ///< how many equal knots
};

/// The distinct knot values with their multiplicities, in order.
std::vector<KnotRun> knotRuns(const std::vector<double>& knots);

/// The knot vector with knots[index] moved as close to `value` as validity allows (clamped
/// between its neighbours; when joining a neighbour would exceed multiplicity degree + 1 or empty
/// the domain, it stops just short: at the neighbour's value it is refused, so the old value is
/// kept). `pointCount` is n. Errors: index out of range, value not finite.
Result<std::vector<double>> moveKnot(const std::vector<double>& knots, int degree, std::size_t pointCount,
                                     std::size_t index, double value);

}  // namespace curvedit::core
