#include "ui/knot_labels.h"

namespace curvedit::ui {

namespace {

struct Span {
    float lo, hi;
};

bool apart(Span a, Span b, float gap) { return a.hi + gap <= b.lo || b.hi + gap <= a.lo; }

}  // namespace

std::vector<std::optional<float>> placeKnotLabels(std::span<const KnotMark> marks, float left, float right,
                                                  float gap) {
    std::vector<Span> taken;
    taken.reserve(2 * marks.size());
    for (const KnotMark& m : marks) taken.push_back({m.x - m.radius, m.x + m.radius});
    std::vector<std::optional<float>> lefts(marks.size());
    for (std::size_t i = 0; i < marks.size(); ++i) {
        const KnotMark& m = marks[i];
        if (!(m.labelWidth > 0.0f)) continue;
        const float after = m.x + m.radius + gap, before = m.x - m.radius - gap - m.labelWidth;
        const float sides[2] = {m.atEnd ? before : after, m.atEnd ? after : before};
        for (const float l : sides) {
            const Span box{l, l + m.labelWidth};
            if (box.lo < left || box.hi > right) continue;
            bool clear = true;
            for (const Span& t : taken) clear = clear && apart(box, t, gap);
            if (!clear) continue;
            lefts[i] = l;
            taken.push_back(box);
            break;
        }
    }
    return lefts;
}

}  // namespace curvedit::ui
