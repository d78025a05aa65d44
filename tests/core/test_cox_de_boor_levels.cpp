// The Cox-de Boor levels: the triangle at t agrees with the reference recurrence at every order,
// sums to 1, names its 0/0 terms where knots repeat; the graph of every level stays within its
// tolerance of the function in both directions; the knot vector of each family gives its basis.
#include "core/cox_de_boor_levels.h"
#include "core/curve_fixtures.h"

#include <gtest/gtest.h>

#include <random>

namespace curvedit::core {
namespace {

using testing::mustMake;

// A random knot vector of m+1 knots on [0, 10], some of them repeated (up to `maxRepeat` times).
std::vector<double> randomKnots(std::mt19937& rng, std::size_t m, int maxRepeat) {
    std::uniform_real_distribution<double> gap(0.1, 2.0);
    std::uniform_int_distribution<int> repeat(1, maxRepeat);
    std::vector<double> u;
    double x = 0.0;
    while (u.size() < m + 1) {
        const int r = repeat(rng);
        for (int k = 0; k < r && u.size() < m + 1; ++k) u.push_back(x);
        x += gap(rng);
    }
    return u;
}

TEST(CoxDeBoorLevels, EveryRowIsTheReferenceRecurrenceAtItsOrder) {
    std::mt19937 rng(11);
    for (int trial = 0; trial < 300; ++trial) {
        const int order = 1 + trial % 6;
        const std::vector<double> u = randomKnots(rng, 12 + static_cast<std::size_t>(trial % 5), order);
        std::uniform_real_distribution<double> pick(u.front(), u.back());
        const double t = trial % 7 == 0 ? u.back() : pick(rng);
        const auto rows = recurrenceTriangle(u, order, t);
        ASSERT_EQ(rows.size(), static_cast<std::size_t>(order));
        for (int r = 1; r <= order; ++r) {
            const std::vector<double> ref = coxDeBoor(u, r - 1, t);
            std::vector<double> got(ref.size(), 0.0);
            for (const RecurrenceValue& v : rows[static_cast<std::size_t>(r - 1)]) {
                ASSERT_LT(v.index, got.size());
                EXPECT_EQ(v.order, r);
                got[v.index] = v.value;
            }
            for (std::size_t i = 0; i < ref.size(); ++i)
                EXPECT_NEAR(got[i], ref[i], 1e-13) << "N_{" << i << "," << r << "} at t = " << t << ", trial " << trial;
        }
    }
}

TEST(CoxDeBoorLevels, TheLastRowIsTheCurvesBasisAtEveryTInItsDomainEndsIncluded) {
    // Where a knot ends the domain the curve's last span takes t, not the span past it (for a
    // uniform vector that span lies outside the domain; for 0,0,1,1,2 it belongs to a control
    // with no effect).
    std::mt19937 rng(15);
    std::vector<CurveSpec> specs;
    for (int degree : {0, 1, 2, 3, 5}) {
        for (KnotKind kind : {KnotKind::Clamped, KnotKind::Uniform}) {
            CurveSpec s = testing::randomSpec(rng, CurveType::BSpline, 9, degree);
            s.knotKind = kind;
            specs.push_back(s);
            if (kind == KnotKind::Uniform && degree > 0) {
                s.closed = true;
                specs.push_back(s);
            }
        }
    }
    CurveSpec idle = testing::randomSpec(rng, CurveType::BSpline, 3, 1);
    idle.knotKind = KnotKind::Explicit;
    idle.knots = {0, 0, 1, 1, 2};  // domain [0, 1]: P2 has no effect
    specs.push_back(idle);
    CurveSpec idle3 = testing::randomSpec(rng, CurveType::BSpline, 7, 3);
    idle3.knotKind = KnotKind::Explicit;
    idle3.knots = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2};
    specs.push_back(idle3);
    for (const CurveSpec& spec : specs) {
        const Curve c = mustMake(spec);
        const std::vector<double>& u = c.knots();
        std::vector<double> ts{c.domain().t0, c.domain().t1};
        for (double k : u)
            if (k >= c.domain().t0 && k <= c.domain().t1) ts.push_back(k);
        for (double t : ts) {
            const auto rows = recurrenceTriangle(u, c.degree() + 1, t);
            ASSERT_FALSE(rows.empty());
            std::vector<double> last(u.size(), 0.0);
            for (const RecurrenceValue& v : rows.back()) last[v.index] = v.value;
            const std::vector<double> b = c.basis(t);
            for (std::size_t i = 0; i < b.size() && !c.closed(); ++i)
                EXPECT_NEAR(last[i], b[i], 1e-14) << "degree " << spec.degree << ", control " << i << ", t = " << t;
            double sum = 0.0;
            for (const RecurrenceValue& v : rows.back()) sum += v.value;
            EXPECT_NEAR(sum, 1.0, 1e-14) << "degree " << spec.degree << ", t = " << t;
        }
    }
}

TEST(CoxDeBoorLevels, AllLevelsInOnePassAreEachFunctionsOwnGraph) {
    std::mt19937 rng(16);
    for (int trial = 0; trial < 12; ++trial) {
        const int order = 1 + trial % 6;
        const std::vector<double> u = randomKnots(rng, 10, order);
        const double from = u[1] + 0.1, to = u[u.size() - 2];
        std::vector<PlotFrame> frames;
        for (int r = 0; r < order; ++r) frames.push_back({{10.0, 50.0 * r}, {30.0, 40.0}});
        auto all = plotRecurrenceLevels(u, order, from, to, frames, 0.2);
        ASSERT_TRUE(all.ok()) << all.error().message;
        ASSERT_EQ(all->size(), static_cast<std::size_t>(order));
        for (int r = 1; r <= order; ++r) {
            const auto& level = (*all)[static_cast<std::size_t>(r - 1)];
            ASSERT_EQ(level.size(), u.size() - static_cast<std::size_t>(r));
            for (std::size_t i = 0; i < level.size(); ++i) {
                auto one = plotRecurrenceFunction(u, i, r, from, to, frames[static_cast<std::size_t>(r - 1)], 0.2);
                ASSERT_TRUE(one.ok());
                EXPECT_EQ(level[i].points, one->points) << "N_{" << i << "," << r << "}, trial " << trial;
                EXPECT_EQ(level[i].jumps, one->jumps);
            }
        }
    }
    EXPECT_FALSE(plotRecurrenceLevels({0, 1, 2, 3}, 2, 0, 3, std::vector<PlotFrame>(1), 0.2).ok()) << "one frame per order";
}

TEST(CoxDeBoorLevels, EachOrderSumsToOneWhereACurveOfTheTopOrderLives) {
    std::mt19937 rng(12);
    for (int trial = 0; trial < 200; ++trial) {
        const int order = 1 + trial % 7;
        const std::vector<double> u = randomKnots(rng, 2 * static_cast<std::size_t>(order) + 6, order);
        const std::size_t m = u.size() - 1, k = static_cast<std::size_t>(order);
        if (!(u[k - 1] < u[m - k + 1])) continue;
        std::uniform_real_distribution<double> pick(u[k - 1], u[m - k + 1]);
        const double t = pick(rng);
        const auto rows = recurrenceTriangle(u, order, t);
        for (std::size_t r = 0; r < rows.size(); ++r) {
            EXPECT_EQ(rows[r].size(), r + 1) << "order " << r + 1 << " has r functions not zero at t";
            double sum = 0.0;
            for (const RecurrenceValue& v : rows[r]) {
                sum += v.value;
                EXPECT_GE(v.value, -1e-15);
            }
            EXPECT_NEAR(sum, 1.0, 1e-13) << "order " << r + 1 << ", trial " << trial;
        }
    }
}

TEST(CoxDeBoorLevels, AClampedEndsRepeatedKnotsAreTheZeroOverZeroTerms) {
    // 0,0,0,0,1,2,2,2,2 at t = 0.5 (span 3): the lower orders of the first functions have empty
    // supports [u_i, u_{i+r-1}] = [0, 0], and exactly their ramps divide by zero.
    const std::vector<double> u{0, 0, 0, 0, 1, 2, 2, 2, 2};
    const auto rows = recurrenceTriangle(u, 4, 0.5);
    ASSERT_EQ(rows.size(), 4u);
    ASSERT_EQ(rows[0].size(), 1u);
    EXPECT_EQ(rows[0][0].index, 3u);
    int zeros = 0;
    for (std::size_t r = 1; r < 4; ++r) {
        for (const RecurrenceValue& v : rows[r]) {
            const std::size_t i = v.index, q = r + 1;
            EXPECT_EQ(v.left.zeroOverZero, u[i + q - 1] == u[i]) << "N_{" << i << "," << q << "}";
            EXPECT_EQ(v.right.zeroOverZero, u[i + q] == u[i + 1]) << "N_{" << i << "," << q << "}";
            if (v.left.zeroOverZero) {
                EXPECT_EQ(v.left.value(), 0.0);
            }
            zeros += v.left.zeroOverZero + v.right.zeroOverZero;
        }
    }
    EXPECT_EQ(zeros, 3) << "N_{2,2}, N_{1,3} and N_{0,4} each have one";
    // N_{0,4} is left with its right ramp alone: (1 - t)^3 on [0, 1].
    EXPECT_NEAR(rows[3][0].value, 0.125, 1e-15);
    const std::string why = explainRecurrence(u, rows[3][0], 0.5);
    EXPECT_NE(why.find("N_{0,4}(0.5) = (t - u_0)/(u_3 - u_0) N_{0,3} + (u_4 - t)/(u_4 - u_1) N_{1,3}"), std::string::npos) << why;
    EXPECT_NE(why.find("= 0/0 + (1 - 0.5)/(1 - 0) * 0.25\n"), std::string::npos) << why;
    EXPECT_NE(why.find("= 0/0 + 0.5 * 0.25 = 0.125"), std::string::npos) << why;
    EXPECT_NE(why.find("u_3 = u_0 = 0: N_{0,3} has no support"), std::string::npos) << why;
    EXPECT_NE(explainRecurrence(u, rows[0][0], 0.5).find("the box of the span [u_3, u_4) = [0, 1), which holds t"),
              std::string::npos);
    // At the domain's end the last span takes t, closed there: said so, not "holds t".
    const auto end = recurrenceTriangle(u, 4, 2.0);
    ASSERT_EQ(end[0][0].index, 4u);
    EXPECT_NE(explainRecurrence(u, end[0][0], 2.0).find("closed at its right end here"), std::string::npos);
    // t far from 0 keeps its decimals beside exact knots; negative knots in brackets.
    const std::vector<double> far{5000, 5001, 5002, 5003};
    const auto big = recurrenceTriangle(far, 2, 5001.37);
    ASSERT_EQ(big[1].size(), 2u);
    EXPECT_NE(explainRecurrence(far, big[1][1], 5001.37).find("(5001.37 - 5001)/(5002 - 5001)"), std::string::npos)
        << explainRecurrence(far, big[1][1], 5001.37);
    const std::vector<double> negative{-2, -1, 0, 1};
    const auto neg = recurrenceTriangle(negative, 2, -0.5);
    ASSERT_EQ(neg[1].size(), 2u);
    EXPECT_NE(explainRecurrence(negative, neg[1][1], -0.5).find("(-0.5 - (-1))/(0 - (-1))"), std::string::npos)
        << explainRecurrence(negative, neg[1][1], -0.5);
}

// The largest distance from each dense sample of N_{i,r}'s graph to the polyline, and from points
// along each of its chords to the dense graph (a polyline of 20,000 chords a span, far inside
// the tolerance), in plot units.
double twoSidedDeviation(const std::vector<double>& u, std::size_t i, int r, double from, double to, PlotFrame f,
                         const Polyline& p) {
    auto plotted = [&](double t) {
        return Vec2(f.origin.x + f.scale.x * t, f.origin.y + f.scale.y * coxDeBoor(u, r - 1, t)[i]);
    };
    std::vector<std::vector<Vec2>> pieces;
    for (std::size_t s = i; s < i + static_cast<std::size_t>(r); ++s) {
        const double a = std::max(u[s], from), b = std::min(u[s + 1], to);
        if (!(u[s] < u[s + 1]) || !(a < b)) continue;
        std::vector<Vec2> piece;
        constexpr int kSamples = 2000;
        // Just inside the span's ends: a box or a jump takes the span's own value there.
        for (int k = 0; k <= kSamples; ++k) {
            const double x = a + (b - a) * k / kSamples;
            piece.push_back(plotted(std::clamp(x, a + (b - a) * 1e-12, b - (b - a) * 1e-12)));
        }
        pieces.push_back(std::move(piece));
    }
    auto toSegment = [](Vec2 q, Vec2 a, Vec2 b) {
        const Vec2 v = b - a;
        const double l2 = glm::dot(v, v);
        const double s = l2 > 0.0 ? std::clamp(glm::dot(q - a, v) / l2, 0.0, 1.0) : 0.0;
        return glm::length(q - (a + s * v));
    };
    auto isJump = [&](std::size_t c) { return std::find(p.jumps.begin(), p.jumps.end(), c) != p.jumps.end(); };
    double worst = 0.0;
    for (const auto& piece : pieces) {
        for (Vec2 q : piece) {
            double best = 1e300;
            for (std::size_t c = 0; c + 1 < p.points.size(); ++c)
                if (!isJump(c)) best = std::min(best, toSegment(q, p.points[c], p.points[c + 1]));
            worst = std::max(worst, best);
        }
    }
    for (std::size_t c = 0; c + 1 < p.points.size(); ++c) {
        if (isJump(c)) continue;
        for (int k = 0; k <= 16; ++k) {
            const Vec2 q = p.points[c] + (p.points[c + 1] - p.points[c]) * (k / 16.0);
            double best = 1e300;
            for (const auto& piece : pieces)
                for (std::size_t e = 0; e + 1 < piece.size(); ++e) best = std::min(best, toSegment(q, piece[e], piece[e + 1]));
            worst = std::max(worst, best);
        }
    }
    return worst;
}

TEST(CoxDeBoorLevels, EveryLevelsGraphIsWithinItsToleranceInBothDirections) {
    std::mt19937 rng(13);
    const PlotFrame frame{{30.0, 20.0}, {37.0, 160.0}};
    constexpr double kTolerance = 0.2;
    int drawn = 0, empty = 0;
    for (int trial = 0; trial < 24; ++trial) {
        const int order = 1 + trial % 6;
        const std::vector<double> u = randomKnots(rng, 9, order + (trial % 2));
        const double from = u[2], to = u[u.size() - 2];
        for (std::size_t i = 0; i + static_cast<std::size_t>(order) < u.size(); ++i) {
            auto p = plotRecurrenceFunction(u, i, order, from, to, frame, kTolerance);
            ASSERT_TRUE(p.ok()) << p.error().message;
            const double lo = std::max(u[i], from), hi = std::min(u[i + static_cast<std::size_t>(order)], to);
            if (!(lo < hi)) {
                EXPECT_TRUE(p->points.empty()) << "no support inside [from, to]";
                ++empty;
                continue;
            }
            ASSERT_GE(p->points.size(), 2u);
            EXPECT_GE(p->params.front(), from);
            EXPECT_LE(p->params.back(), to);
            ++drawn;
            EXPECT_LE(twoSidedDeviation(u, i, order, from, to, frame, *p), kTolerance * (1.0 + 1e-6))
                << "N_{" << i << "," << order << "}, trial " << trial;
        }
    }
    EXPECT_GT(drawn, 100);
    EXPECT_GT(empty, 5);
}

TEST(CoxDeBoorLevels, ABoxIsOneChordAtOneAndAKnotOfFullMultiplicityIsAJump) {
    const std::vector<double> u{0, 1, 1, 2, 3};
    const PlotFrame unit{};
    auto box = plotRecurrenceFunction(u, 0, 1, 0.0, 3.0, unit, 0.01);
    ASSERT_TRUE(box.ok());
    ASSERT_EQ(box->points.size(), 2u);
    EXPECT_EQ(box->points[0], Vec2(0.0, 1.0));
    EXPECT_EQ(box->points[1], Vec2(1.0, 1.0));
    auto none = plotRecurrenceFunction(u, 1, 1, 0.0, 3.0, unit, 0.01);
    ASSERT_TRUE(none.ok());
    EXPECT_TRUE(none->points.empty()) << "N_{1,1} lives on [1, 1): 0 everywhere";
    // N_{0,2} on 0,1,1: t on [0, 1), then nothing: a ramp that drops at the double knot.
    auto ramp = plotRecurrenceFunction(u, 0, 2, 0.0, 3.0, unit, 0.01);
    ASSERT_TRUE(ramp.ok());
    EXPECT_EQ(ramp->points.front(), Vec2(0.0, 0.0));
    EXPECT_EQ(ramp->points.back(), Vec2(1.0, 1.0));
    // N_{1,2} on 1,1,2: drops from 1 to 0 over [1, 2]; N_{0,3} on 0,1,1,2 is continuous at 1.
    auto n13 = plotRecurrenceFunction(u, 0, 3, 0.0, 3.0, unit, 0.01);
    ASSERT_TRUE(n13.ok());
    EXPECT_TRUE(n13->jumps.empty());
    // A jump inside: N_{0,2} on 0,1,1 has none (one span); 0,1,1,1 at order 3 has a jump at 1.
    auto jump = plotRecurrenceFunction({0, 1, 1, 1, 2}, 0, 3, 0.0, 2.0, unit, 0.01);
    ASSERT_TRUE(jump.ok());
    EXPECT_TRUE(jump->points.size() >= 2 && jump->params.back() == 1.0) << "t^2 on [0, 1) only";
    auto across = plotRecurrenceFunction({0, 1, 1, 1, 2}, 1, 3, 0.0, 2.0, unit, 0.01);
    ASSERT_TRUE(across.ok());
    EXPECT_TRUE(across->jumps.empty()) << "(2 - t)^2 on [1, 2]";
    EXPECT_EQ(across->points.front(), Vec2(1.0, 1.0));
}

TEST(CoxDeBoorLevels, BadArgumentsAreErrors) {
    const std::vector<double> u{0, 1, 2, 3};
    EXPECT_FALSE(plotRecurrenceFunction(u, 1, 3, 0, 3, {}, 0.1).ok());
    EXPECT_FALSE(plotRecurrenceFunction(u, 0, 0, 0, 3, {}, 0.1).ok());
    EXPECT_FALSE(plotRecurrenceFunction(u, 0, 2, 0, 3, {{0, 0}, {0, 1}}, 0.1).ok());
    EXPECT_TRUE(recurrenceTriangle(u, 4, 1.5).empty());
    EXPECT_TRUE(recurrenceTriangle(u, 0, 1.5).empty());
}

TEST(CoxDeBoorLevels, EachFamilysKnotsGiveItsOwnBasisAtTheTopOrder) {
    std::mt19937 rng(14);
    for (CurveType type : {CurveType::BSpline, CurveType::Bezier, CurveType::Polyline, CurveType::Nurbs}) {
        for (int degree : {1, 2, 3, 5}) {
            CurveSpec spec = testing::randomSpec(rng, type, 11, degree);
            const Curve c = mustMake(spec);
            auto rk = recurrenceKnots(c);
            ASSERT_TRUE(rk.ok()) << rk.error().message;
            EXPECT_EQ(rk->order, c.degree() + 1);
            std::uniform_real_distribution<double> pick(c.domain().t0, c.domain().t1);
            for (int k = 0; k < 20; ++k) {
                const double t = k == 0 ? c.domain().t1 : pick(rng);
                const std::vector<double> n = coxDeBoor(rk->knots, rk->order - 1, t);
                ASSERT_GE(n.size(), c.controlCount());
                if (type == CurveType::Nurbs) {
                    // R_i = N_i w_i / sum_j N_j w_j
                    double w = 0.0;
                    for (std::size_t i = 0; i < c.controlCount(); ++i) w += n[i] * spec.weights[i];
                    const std::vector<double> b = c.basis(t);
                    for (std::size_t i = 0; i < b.size(); ++i) EXPECT_NEAR(b[i], n[i] * spec.weights[i] / w, 1e-12);
                    continue;
                }
                const std::vector<double> b = c.basis(t);
                for (std::size_t i = 0; i < b.size(); ++i)
                    EXPECT_NEAR(b[i], n[i], 1e-12) << displayName(type) << " degree " << degree << ", control " << i << ", t " << t;
            }
            if (type == CurveType::Polyline) break;  // one degree only
        }
    }
    CurveSpec hermite = testing::randomSpec(rng, CurveType::Hermite, 4);
    EXPECT_FALSE(recurrenceKnots(mustMake(hermite)).ok());
    CurveSpec closed = testing::randomSpec(rng, CurveType::Bezier, 7, 3, true);
    EXPECT_FALSE(recurrenceKnots(mustMake(closed)).ok());
}

}  // namespace
}  // namespace curvedit::core
