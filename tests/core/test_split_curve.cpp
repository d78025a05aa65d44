// Splitting at t: the curve is unchanged at 1000 samples (through the documented parameter
// map for unit-segment families), the new joint is where it should be, and the refusals.
#include "core/split_curve.h"

#include "core/knot_insertion.h"
#include "core/shape_test_support.h"

namespace curvedit::core {
namespace {

using namespace curvedit::core::testing;

// Original parameter -> parameter of the curve whose segment k was split at local u.
std::function<double(double)> splitMap(double k, double u) {
    return [k, u](double t) {
        if (t <= k) return t;
        if (t >= k + 1) return t + 1;
        const double s = t - k;
        return s <= u ? k + s / u : k + 1 + (s - u) / (1 - u);
    };
}

std::vector<CurveSpec> bezierCurves(std::mt19937& rng) {
    std::vector<CurveSpec> out;
    for (int d : {1, 2, 3, 5}) {
        out.push_back(randomSpec(rng, CurveType::Bezier, 3 * d + 1, d));  // 3 segments
        out.push_back(randomSpec(rng, CurveType::Bezier, 3 * d, d, true));
        out.push_back(randomSpec(rng, CurveType::Bezier, d + 1, d));  // a single segment
    }
    return out;
}

TEST(SplitCurve, BezierSplitKeepsTheShape) {
    std::mt19937 rng(201);
    for (const CurveSpec& s : bezierCurves(rng)) {
        const Curve c = mustMake(s);
        std::uniform_real_distribution<double> where(c.domain().t0, c.domain().t1);
        for (int trial = 0; trial < 4; ++trial) {
            const double t = where(rng);
            Result<CurveSpec> r = splitCurve(c, t);
            ASSERT_TRUE(r.ok()) << r.error().message;
            const Curve d = mustMake(*r);
            ASSERT_EQ(d.segmentCount(), c.segmentCount() + 1);
            const double k = std::floor(t);
            EXPECT_LT(glm::length(d.point(k + 1) - c.point(t)) / scaleOf(s.points), 1e-13);
            EXPECT_LT(maxRelativeDeviation(c, d, splitMap(k, t - k)), 1e-12)
                << "degree " << s.degree << (s.closed ? " closed" : " open") << " t " << t;
        }
    }
}

TEST(SplitCurve, NewJointModeAndExistingModesKept) {
    std::mt19937 rng(202);
    CurveSpec s = randomSpec(rng, CurveType::Bezier, 7, 3);  // 2 segments, 1 joint
    s.joints = {JointMode::Free};
    const Curve c = mustMake(s);
    Result<CurveSpec> half = splitCurve(c, 1.5);  // u = 1/2: the handles are equal
    ASSERT_TRUE(half.ok());
    EXPECT_EQ(half->joints, (std::vector<JointMode>{JointMode::Free, JointMode::Mirrored}));
    Result<CurveSpec> third = splitCurve(c, 0.25);  // handles in the ratio 1 : 3
    ASSERT_TRUE(third.ok());
    EXPECT_EQ(third->joints, (std::vector<JointMode>{JointMode::Aligned, JointMode::Free}));
}

// A mirrored joint at an end of the split segment loses part of a handle on that side: it is
// G1 now, and its mode says Aligned, which holds (a drag would otherwise throw the other handle
// to mirror the short one). Every mode holds after the split; joints further away keep theirs.
TEST(SplitCurve, AMirroredJointNextToTheSplitBecomesAlignedAndHolds) {
    std::mt19937 rng(206);
    // Joint j's handles (anchor minus the point before it, the point after it minus the anchor).
    const auto handles = [](const CurveSpec& s, std::size_t j) {
        const std::size_t d = static_cast<std::size_t>(s.degree), n = s.points.size();
        const std::size_t a = s.closed && j + 1 == s.joints.size() ? 0 : (j + 1) * d;
        return std::pair{s.points[a] - s.points[(a + n - 1) % n], s.points[(a + 1) % n] - s.points[a]};
    };
    for (bool closed : {false, true}) {
        for (int d : {2, 3, 4}) {
            // A closed quadratic's handles are shared all round: mirroring each joint in turn
            // undoes the first one, so it cannot start with every joint mirrored.
            if (closed && d == 2) continue;
            CurveSpec s = randomSpec(rng, CurveType::Bezier, 4 * d + 1, d, closed);  // 4 segments
            const std::size_t joints = closed ? 4 : 3;
            s.joints.assign(joints, JointMode::Mirrored);
            for (std::size_t j = 0; j < joints; ++j) {
                const std::size_t a = closed && j + 1 == joints ? 0 : (j + 1) * static_cast<std::size_t>(d);
                s.points[(a + 1) % s.points.size()] = s.points[a] + handles(s, j).first;
            }
            const Curve c = mustMake(s);
            const double scale = scaleOf(s.points);
            for (double t : {0.4, 1.3, 3.7}) {
                SCOPED_TRACE(::testing::Message() << "degree " << d << (closed ? " closed" : " open") << " t " << t);
                const std::size_t k = static_cast<std::size_t>(t);
                Result<CurveSpec> r = splitCurve(c, t);
                ASSERT_TRUE(r.ok()) << r.error().message;
                ASSERT_EQ(r->joints.size(), joints + 1);
                EXPECT_LT(maxRelativeDeviation(c, mustMake(*r), splitMap(double(k), t - double(k))), 1e-12);
                // Neighbours of segment k: the joint before it (the seam of a closed curve at
                // k = 0) and the one after it (none after an open curve's last segment).
                std::size_t aligned = 0;
                for (std::size_t j = 0; j < r->joints.size(); ++j) {
                    const auto [in, out] = handles(*r, j);
                    if (r->joints[j] == JointMode::Mirrored) {
                        EXPECT_LT(glm::length(in - out) / scale, 1e-12) << "joint " << j << " mirrored";
                    } else {
                        ASSERT_EQ(r->joints[j], JointMode::Aligned) << "joint " << j;
                        EXPECT_LT(std::abs(cross(in, out)) / (glm::length(in) * glm::length(out)), 1e-12) << "joint " << j;
                        EXPECT_GT(glm::dot(in, out), 0.0) << "joint " << j;
                        if (j != k) ++aligned;
                    }
                }
                const bool hasBefore = k > 0 || closed, hasAfter = closed || k + 1 < 4;
                EXPECT_EQ(aligned, std::size_t(hasBefore) + std::size_t(hasAfter));
                // So close to a joint that a measurement of the handles could not tell them
                // apart: the neighbours are Aligned all the same.
                Result<CurveSpec> near = splitCurve(c, double(k) + 1.0 - 1e-9);
                ASSERT_TRUE(near.ok());
                if (hasBefore) {
                    EXPECT_EQ(near->joints[k > 0 ? k - 1 : joints], JointMode::Aligned) << "before, near";
                }
                if (hasAfter) {
                    EXPECT_EQ(near->joints[k + 1], JointMode::Aligned) << "after, near";
                }
                if (closed) continue;
                // Cut in two (Split at t), the joints beside the cut hold in both parts too.
                auto parts = cutCurve(c, t);
                ASSERT_TRUE(parts.ok()) << parts.error().message;
                for (const CurveSpec* part : {&parts->first, &parts->second})
                    for (std::size_t j = 0; j < part->joints.size(); ++j) {
                        const auto [in, out] = handles(*part, j);
                        if (part->joints[j] == JointMode::Mirrored)
                            EXPECT_LT(glm::length(in - out) / scale, 1e-12) << "cut: joint " << j << " mirrored";
                        else
                            EXPECT_EQ(part->joints[j], JointMode::Aligned) << "cut: joint " << j;
                    }
            }
        }
    }
}

TEST(SplitCurve, BSplineSplitKeepsCurveAndParameter) {
    std::mt19937 rng(203);
    for (CurveType type : {CurveType::BSpline, CurveType::Nurbs})
        for (int p : {1, 2, 3, 4})
            for (bool closed : {false, true}) {
                const Curve c = mustMake(randomSpec(rng, type, 8, p, closed));
                std::uniform_real_distribution<double> where(c.domain().t0, c.domain().t1);
                const double t = where(rng);
                Result<CurveSpec> r = splitCurve(c, t);
                ASSERT_TRUE(r.ok()) << r.error().message;
                const Curve d = mustMake(*r);
                EXPECT_EQ(knotMultiplicity(d.knots(), t), p);
                EXPECT_EQ(d.domain(), c.domain());
                EXPECT_LT(maxRelativeDeviation(c, d), 1e-12) << toString(type) << " p " << p;
                // A joint at t now: the curve passes through a control point there.
                double nearest = 1e300;
                for (Vec2 q : d.points()) nearest = std::min(nearest, glm::length(q - c.point(t)));
                EXPECT_LT(nearest / scaleOf(c.points()), 1e-12);
            }
}

TEST(SplitCurve, PolylineGainsAVertex) {
    std::mt19937 rng(204);
    for (bool closed : {false, true}) {
        const Curve c = mustMake(randomSpec(rng, CurveType::Polyline, 5, 1, closed));
        Result<CurveSpec> r = splitCurve(c, 2.3);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r->points.size(), 6u);
        EXPECT_LT(maxRelativeDeviation(c, mustMake(*r), splitMap(2.0, 0.3)), 1e-12);
    }
}

TEST(SplitCurve, HermiteAndCatmullRomSplitAsBezier) {
    std::mt19937 rng(205);
    for (CurveType type : {CurveType::Hermite, CurveType::CatmullRom})
        for (bool closed : {false, true}) {
            const Curve c = mustMake(randomSpec(rng, type, 5, 3, closed));
            Result<CurveSpec> r = splitCurveAsBezier(c, 1.7);
            ASSERT_TRUE(r.ok()) << r.error().message;
            EXPECT_EQ(r->type, CurveType::Bezier);
            EXPECT_LT(maxRelativeDeviation(c, mustMake(*r), splitMap(1.0, 0.7)), 1e-12)
                << toString(type);
        }
}

TEST(SplitCurve, AtAJointOrAnEndNothingChanges) {
    std::mt19937 rng(206);
    const Curve bez = mustMake(randomSpec(rng, CurveType::Bezier, 7, 3));
    for (double t : {0.0, 1.0, 2.0}) {
        Result<CurveSpec> r = splitCurve(bez, t);
        ASSERT_TRUE(r.ok());
        EXPECT_EQ(r->points, bez.points());
    }
    const Curve clamped = mustMake(randomSpec(rng, CurveType::BSpline, 6, 3));
    Result<CurveSpec> r = splitCurve(clamped, 0.0);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->points, clamped.points());
    EXPECT_EQ(r->knots, clamped.knots());
}

TEST(SplitCurve, ClosedSplineComesBackOpenEvenWithoutInsertion) {
    std::mt19937 rng(215);
    // Degree 1 on uniform knots: every knot already has multiplicity p = 1.
    const Curve c = mustMake(randomSpec(rng, CurveType::BSpline, 5, 1, true));
    for (double t : {2.0, c.domain().t0, 2.5}) {
        Result<CurveSpec> r = splitCurve(c, t);
        ASSERT_TRUE(r.ok());
        EXPECT_FALSE(r->closed);
        EXPECT_EQ(r->knotKind, KnotKind::Explicit);
        EXPECT_LT(maxRelativeDeviation(c, mustMake(*r)), 1e-12);
    }
}

TEST(SplitCurveErrors, OutsideTheDomain) {
    std::mt19937 rng(207);
    const Curve c = mustMake(randomSpec(rng, CurveType::Bezier, 7, 3));
    Result<CurveSpec> r = splitCurve(c, 2.5);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("outside the domain"), std::string::npos) << r.error().message;
    EXPECT_FALSE(splitCurve(c, std::nan("")).ok());
    EXPECT_FALSE(splitCurveAsBezier(mustMake(randomSpec(rng, CurveType::Hermite, 3)), -1.0).ok());
}

TEST(SplitCurveErrors, HermiteHasNoExactSplitOfItsOwn) {
    std::mt19937 rng(208);
    Result<CurveSpec> r = splitCurve(mustMake(randomSpec(rng, CurveType::Hermite, 4)), 1.5);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("two tangents"), std::string::npos) << r.error().message;
}

TEST(SplitCurveErrors, CatmullRomHasNoExactSplitOfItsOwn) {
    std::mt19937 rng(209);
    Result<CurveSpec> r = splitCurve(mustMake(randomSpec(rng, CurveType::CatmullRom, 4)), 0.5);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("splitCurveAsBezier"), std::string::npos);
}

// --- Cutting into two curves ---------------------------------------------------------------

// Checks that the two parts trace the curve before and after t, through the given maps from
// each part's parameter to the original's, at 1000 samples each. `jump`: the curve is
// discontinuous at t, so the left part's end is the left limit there, not c.point(t).
void expectParts(const Curve& c, const std::pair<CurveSpec, CurveSpec>& parts,
                 const std::function<double(double)>& leftMap,
                 const std::function<double(double)>& rightMap, const std::string& what,
                 bool jump = false) {
    const Curve left = mustMake(parts.first), right = mustMake(parts.second);
    const double scale = scaleOf(c.points());
    double worst = 0.0;
    for (int i = 0; i < 1000; ++i) {
        const double f = i / 999.0;
        const Interval l = left.domain(), r = right.domain();
        if (!(jump && i == 999)) {
            const double s = l.t0 + f * l.length();
            worst = std::max(worst, glm::length(left.point(s) - c.point(leftMap(s))));
        }
        const double s = r.t0 + f * r.length();
        worst = std::max(worst, glm::length(right.point(s) - c.point(rightMap(s))));
    }
    EXPECT_LT(worst / scale, 1e-12) << what;
    if (!jump) {
        EXPECT_LT(glm::length(left.point(left.domain().t1) - right.point(right.domain().t0)) / scale,
                  1e-13)
            << what;
    }
}

TEST(CutCurve, SplinePartsKeepTheirParameter) {
    std::mt19937 rng(210);
    const auto same = [](double t) { return t; };
    for (CurveType type : {CurveType::BSpline, CurveType::Nurbs})
        for (int p : {0, 1, 2, 3, 5})
            for (KnotKind kind : {KnotKind::Clamped, KnotKind::Uniform, KnotKind::Explicit}) {
                CurveSpec s = randomSpec(rng, type, 9, p);
                s.knotKind = kind;
                if (kind == KnotKind::Explicit) s.knots = randomKnots(rng, 9, p);
                const Curve c = mustMake(s);
                std::uniform_real_distribution<double> where(c.domain().t0, c.domain().t1);
                // A random t and an existing inner knot.
                const double knot = c.knots()[c.knots().size() / 2];
                for (double t : {where(rng), knot}) {
                    if (t <= c.domain().t0 || t >= c.domain().t1) continue;
                    Result<std::pair<CurveSpec, CurveSpec>> r = cutCurve(c, t);
                    ASSERT_TRUE(r.ok()) << r.error().message;
                    EXPECT_EQ(mustMake(r->first).domain(), (Interval{c.domain().t0, t}));
                    EXPECT_EQ(mustMake(r->second).domain(), (Interval{t, c.domain().t1}));
                    // Degree 0 jumps at its knots.
                    const bool jump = knotMultiplicity(c.knots(), t) > p;
                    expectParts(c, *r, same, same,
                                std::string(toString(type)) + " p " + std::to_string(p) + " " +
                                    toString(kind) + " t " + std::to_string(t),
                                jump);
                }
            }
}

TEST(CutCurve, BezierAndPolylineParts) {
    std::mt19937 rng(211);
    for (int d : {1, 2, 3, 4}) {
        CurveSpec s = randomSpec(rng, CurveType::Bezier, 3 * d + 1, d);  // 3 segments
        s.joints = {JointMode::Aligned, JointMode::Mirrored};
        const Curve c = mustMake(s);
        for (double t : {1.25, 1.0, 0.5, 2.75}) {
            const double k = std::floor(t), u = t - k;
            Result<std::pair<CurveSpec, CurveSpec>> r = cutCurve(c, t);
            ASSERT_TRUE(r.ok()) << r.error().message;
            const auto leftMap = [k, u](double s) { return s < k ? s : k + (s - k) * (u > 0 ? u : 1); };
            const auto rightMap = [k, u](double s) { return s < 1 ? k + u + s * (1 - u) : k + s; };
            const auto rightAtJoint = [k](double s) { return k + s; };
            expectParts(c, *r, leftMap, u > 0 ? std::function<double(double)>(rightMap) : rightAtJoint,
                        "degree " + std::to_string(d) + " t " + std::to_string(t));
        }
        Result<std::pair<CurveSpec, CurveSpec>> mid = cutCurve(c, 1.5);
        ASSERT_TRUE(mid.ok());
        EXPECT_EQ(mid->first.joints, std::vector<JointMode>{JointMode::Aligned});
        // Joint 1 ends the cut segment: its handle there is shortened, so it is aligned now.
        EXPECT_EQ(mid->second.joints, std::vector<JointMode>{JointMode::Aligned});
        Result<std::pair<CurveSpec, CurveSpec>> atJoint = cutCurve(c, 1.0);
        ASSERT_TRUE(atJoint.ok());
        EXPECT_TRUE(atJoint->first.joints.empty());
        EXPECT_EQ(atJoint->second.joints, std::vector<JointMode>{JointMode::Mirrored});
    }
    const Curve line = mustMake(randomSpec(rng, CurveType::Polyline, 5, 1));
    Result<std::pair<CurveSpec, CurveSpec>> r = cutCurve(line, 2.5);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->first.points.size(), 4u);
    EXPECT_EQ(r->second.points.size(), 3u);
    expectParts(line, *r, [](double s) { return s < 2 ? s : 2 + (s - 2) * 0.5; },
                [](double s) { return s < 1 ? 2.5 + s * 0.5 : 2 + s; }, "polyline");
}

TEST(CutCurve, HermiteAndCatmullRomAreCutAsBezier) {
    std::mt19937 rng(212);
    for (CurveType type : {CurveType::Hermite, CurveType::CatmullRom}) {
        const Curve c = mustMake(randomSpec(rng, type, 5));
        Result<std::pair<CurveSpec, CurveSpec>> r = cutCurve(c, 2.4);
        ASSERT_TRUE(r.ok()) << r.error().message;
        EXPECT_EQ(r->first.type, CurveType::Bezier);
        expectParts(c, *r, [](double s) { return s < 2 ? s : 2 + (s - 2) * 0.4; },
                    [](double s) { return s < 1 ? 2.4 + s * 0.6 : 2 + s; }, toString(type));
    }
}

TEST(CutCurveErrors, ClosedCurvesHaveOneSide) {
    std::mt19937 rng(213);
    Result<std::pair<CurveSpec, CurveSpec>> r =
        cutCurve(mustMake(randomSpec(rng, CurveType::Bezier, 6, 3, true)), 0.5);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("closed"), std::string::npos);
}

TEST(CutCurveErrors, AtTheEndsNothingIsLeft) {
    std::mt19937 rng(214);
    const Curve c = mustMake(randomSpec(rng, CurveType::BSpline, 6, 3));
    EXPECT_FALSE(cutCurve(c, c.domain().t0).ok());
    Result<std::pair<CurveSpec, CurveSpec>> r = cutCurve(c, c.domain().t1);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("leaves nothing"), std::string::npos);
    EXPECT_FALSE(cutCurve(c, 99.0).ok());
}

}  // namespace
}  // namespace curvedit::core
