// Knot marks for the basis panel's plots (basis_plot_support.h).
#include "ui/basis_plot_support.h"

namespace curvedit::ui::basis_plot {

std::vector<std::pair<double, int>> knotMarks(const std::vector<double>& knots, double from, double to) {
    std::vector<std::pair<double, int>> marks;
    for (double k : knots) {
        if (k < from || k > to) continue;
        if (!marks.empty() && marks.back().first == k) ++marks.back().second;
        else marks.push_back({k, 1});
    }
    return marks;
}

}  // namespace curvedit::ui::basis_plot
