// Scalar Bernstein polynomials: value, derivative and product against the power form, and the
// root isolation against polynomials built from known roots (simple, double, at the ends).
#include "core/bernstein_poly.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace curvedit::core {
namespace {

// prod (u - r_i) in Bernstein form, built from linear factors (-r, 1 - r).
std::vector<double> fromRoots(const std::vector<double>& roots, double scale = 1.0) {
    std::vector<double> f{scale};
    for (double r : roots) {
        const std::vector<double> lin{-r, 1.0 - r};
        f = bernsteinProduct(f, lin);
    }
    return f;
}

double powerForm(const std::vector<double>& roots, double u) {
    double v = 1.0;
    for (double r : roots) v *= u - r;
    return v;
}

TEST(BernsteinPoly, ProductValueAndDerivativeMatchThePowerForm) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> d(-0.5, 1.5);
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> roots(1 + trial % 9);
        for (double& r : roots) r = d(rng);
        const std::vector<double> f = fromRoots(roots);
        const std::vector<double> df = bernsteinDerivative(f);
        for (double u : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0}) {
            EXPECT_NEAR(bernsteinValue(f, u), powerForm(roots, u), 1e-12);
            const double h = 1e-6;
            const double fd = (powerForm(roots, u + h) - powerForm(roots, u - h)) / (2 * h);
            EXPECT_NEAR(bernsteinValue(df, u), fd, 1e-7);
        }
    }
}

TEST(BernsteinPoly, FindsEverySimpleRootInTheUnitInterval) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> d(-0.3, 1.3);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<double> roots(1 + trial % 12);
        for (double& r : roots) r = d(rng);
        std::vector<double> expected;
        for (double r : roots) {
            if (r >= 0.0 && r <= 1.0) expected.push_back(r);
        }
        std::sort(expected.begin(), expected.end());
        // Roots closer than the merge distance are legitimately reported once: skip such draws.
        bool separated = true;
        std::vector<double> all = roots;
        std::sort(all.begin(), all.end());
        for (std::size_t i = 0; i + 1 < all.size(); ++i) separated &= all[i + 1] - all[i] > 1e-6;
        if (!separated) continue;
        const std::vector<double> found = bernsteinRoots(fromRoots(roots, 7.5));
        ASSERT_EQ(found.size(), expected.size()) << "trial " << trial;
        for (std::size_t i = 0; i < found.size(); ++i) EXPECT_NEAR(found[i], expected[i], 1e-9);
    }
}

TEST(BernsteinPoly, DoubleRootsAndRootsAtTheEnds) {
    // A root of multiplicity m is determined to about (1e-14)^(1/m): within 1e-6 for m = 2,
    // 1e-4 for m = 3; every value reported must be that close to a true root.
    const auto one = [](const std::vector<double>& f, double r) {
        const std::vector<double> found = bernsteinRoots(f);
        bool hit = false;
        for (double u : found) hit |= std::abs(u - r) < 1e-4;
        return hit && !found.empty();
    };
    EXPECT_TRUE(one(fromRoots({0.5, 0.5}), 0.5));       // touches zero without a sign change
    EXPECT_TRUE(one(fromRoots({0.0, 0.7}), 0.0));       // at u = 0
    EXPECT_TRUE(one(fromRoots({0.25, 1.0}), 1.0));      // at u = 1
    EXPECT_TRUE(one(fromRoots({0.3, 0.3, 0.3}), 0.3));  // triple root
    for (double u : bernsteinRoots(fromRoots({0.3, 0.3, 0.3}))) EXPECT_NEAR(u, 0.3, 1e-4);
    for (double u : bernsteinRoots(fromRoots({0.5, 0.5}))) EXPECT_NEAR(u, 0.5, 1e-6);
    const std::vector<double> ends = bernsteinRoots(fromRoots({0.0, 1.0}));
    ASSERT_EQ(ends.size(), 2u);
    EXPECT_EQ(ends[0], 0.0);
    EXPECT_EQ(ends[1], 1.0);
}

TEST(BernsteinPoly, NoRootsForPositiveOrZeroOrNonFinitePolynomials) {
    EXPECT_TRUE(bernsteinRoots(std::vector<double>{1.0, 2.0, 0.5, 3.0}).empty());
    EXPECT_TRUE(bernsteinRoots(fromRoots({-0.5, 1.5})).empty());
    EXPECT_TRUE(bernsteinRoots(std::vector<double>{0.0, 0.0, 0.0}).empty());
    EXPECT_TRUE(bernsteinRoots(std::vector<double>{}).empty());
    EXPECT_TRUE(bernsteinRoots(std::vector<double>{1.0, NAN, -1.0}).empty());
    // (u - 0.5)^2 + 1e-3 has a minimum above zero: nothing.
    std::vector<double> f = fromRoots({0.5, 0.5});
    for (double& c : f) c += 1e-3;
    EXPECT_TRUE(bernsteinRoots(f).empty());
}

TEST(BernsteinPoly, ProjectionPolynomialVanishesAtTheFootOfThePerpendicular) {
    // The line from (0,0) to (4,0): the foot of (1, 3) is at u = 1/4.
    BezierSegment s;
    s.points = {{0, 0}, {2, 0}, {4, 0}};
    const std::vector<double> g = projectionPolynomial(homogeneousPolys(s), Vec2(1.0, 3.0));
    const std::vector<double> r = bernsteinRoots(g);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_NEAR(r[0], 0.25, 1e-14);
    // The same with weights (a rational parameterisation of the same line).
    s.weights = {1.0, 3.0, 1.0};
    const std::vector<double> rw = bernsteinRoots(projectionPolynomial(homogeneousPolys(s), Vec2(1.0, 3.0)));
    ASSERT_EQ(rw.size(), 1u);
    EXPECT_NEAR(evaluate(s, rw[0]).x, 1.0, 1e-13);
}

}  // namespace
}  // namespace curvedit::core
