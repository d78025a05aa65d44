// Knot runs and validity-preserving knot moves for the knot ruler.
#include "core/knot_edit.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace curvedit::core {
namespace {

bool valid(const std::vector<double>& k, int p, std::size_t n) {
    std::size_t run = 1;
    for (std::size_t i = 1; i < k.size(); ++i) {
        if (k[i] < k[i - 1]) return false;
        run = k[i] == k[i - 1] ? run + 1 : 1;
        if (run > static_cast<std::size_t>(p) + 1) return false;
    }
    return k[static_cast<std::size_t>(p)] < k[n];
}

}  // namespace

std::vector<KnotRun> knotRuns(const std::vector<double>& knots) {
    std::vector<KnotRun> runs;
    for (std::size_t i = 0; i < knots.size(); ++i) {
        if (!runs.empty() && runs.back().value == knots[i]) ++runs.back().multiplicity;
        else runs.push_back({knots[i], i, 1});
    }
    return runs;
}

Result<std::vector<double>> moveKnot(const std::vector<double>& knots, int degree, std::size_t n,
                                     std::size_t index, double value) {
    if (index >= knots.size())
        return makeError("knots[" + std::to_string(index) + "] does not exist: there are " +
                         std::to_string(knots.size()) + " knots");
    if (!std::isfinite(value)) return makeError("a knot must be a finite number");
    const double lo = index > 0 ? knots[index - 1] : -INFINITY;
    const double hi = index + 1 < knots.size() ? knots[index + 1] : INFINITY;
    std::vector<double> out = knots;
    out[index] = std::clamp(value, lo, hi);
    if (valid(out, degree, n)) return out;
    // Joining a neighbour would break a rule: stop a small visible gap short of it, on the side
    // the knot came from (a 1-ulp gap would look like a joined knot on the ruler).
    const double span = std::isfinite(hi - lo) ? hi - lo : 1.0;
    const double gap = 1e-6 * std::max(1.0, span);
    out[index] = out[index] == lo ? std::min(lo + gap, hi) : std::max(hi - gap, lo);
    if (valid(out, degree, n)) return out;
    return knots;
}

}  // namespace curvedit::core
