// The example documents in assets/examples: all load, are in the canonical form our writer
// produces (so saving one changes nothing), fit the 1000x700 canvas, and cover what issue 4
// section 8 lists: every curve type, a NURBS circle, a closed B-spline, a glyph with corner and
// smooth joints.
#include "io/json_format.h"

#include "core/curve.h"

#include "io_test_support.h"

#include <gtest/gtest.h>

#include <set>

namespace curvedit::io {
namespace {

namespace fs = std::filesystem;

const fs::path kExamples = fs::path(CURVEDIT_SOURCE_DIR) / "assets" / "examples";

std::map<std::string, model::Document> loadAll() {
    std::map<std::string, model::Document> all;
    for (const auto& entry : fs::directory_iterator(kExamples)) {
        if (entry.path().extension() != ".json") continue;
        auto doc = loadDocument(entry.path());
        EXPECT_TRUE(doc.ok()) << (doc.ok() ? "" : doc.error().message);
        if (doc.ok()) all[entry.path().stem().string()] = doc.value();
    }
    return all;
}

TEST(Examples, LoadAreCanonicalAndFitTheCanvas) {
    const auto all = loadAll();
    ASSERT_GE(all.size(), 8u);
    for (const auto& [name, doc] : all) {
        EXPECT_EQ(serializeDocument(doc).value(), test::readText(kExamples / (name + ".json"))) << name << " is not canonical";
        for (const auto& c : doc.curves) {
            auto curve = core::makeCurve(c.spec);
            ASSERT_TRUE(curve.ok());
            for (int i = 0; i <= 200; ++i) {
                const core::Vec2 p = curve->point(curve->domain().t0 + curve->domain().length() * i / 200.0);
                EXPECT_TRUE(p.x >= 0 && p.x <= 1000 && p.y >= 0 && p.y <= 700) << name << ": " << p.x << ", " << p.y;
            }
        }
    }
}

TEST(Examples, CoverEveryCurveType) {
    std::set<core::CurveType> types;
    for (const auto& [name, doc] : loadAll())
        for (const auto& c : doc.curves) types.insert(c.spec.type);
    EXPECT_EQ(types.size(), 6u);
}

TEST(Examples, NurbsCircleIsACircle) {
    const auto all = loadAll();
    ASSERT_TRUE(all.count("nurbs-circle"));
    auto curve = core::makeCurve(all.at("nurbs-circle").curves[0].spec);
    ASSERT_TRUE(curve.ok());
    for (int i = 0; i <= 400; ++i)
        EXPECT_NEAR(glm::length(curve->point(curve->domain().length() * i / 400.0) - core::Vec2(500, 350)), 250.0, 1e-9);
}

TEST(Examples, ClosedBSplineAndGlyph) {
    const auto all = loadAll();
    ASSERT_TRUE(all.count("bspline-closed") && all.count("glyph"));
    const auto& blob = all.at("bspline-closed").curves[0].spec;
    EXPECT_EQ(blob.type, core::CurveType::BSpline);
    EXPECT_TRUE(blob.closed);
    const auto& glyph = all.at("glyph").curves[0].spec;
    EXPECT_EQ(glyph.type, core::CurveType::Bezier);
    const std::set<core::JointMode> modes(glyph.joints.begin(), glyph.joints.end());
    EXPECT_TRUE(modes.count(core::JointMode::Free)) << "no corner";
    EXPECT_TRUE(modes.count(core::JointMode::Mirrored) || modes.count(core::JointMode::Aligned)) << "no smooth joint";
}

}  // namespace
}  // namespace curvedit::io
