// LinePass: every pixel of a stroke is shaded by one segment (translucent strokes do not darken
// at joints), round joins and caps, closed loops, per-vertex tints, sub-pixel widths.
#include "support_gl.h"
#include "support_pixels.h"

#include "render/renderer.h"

#include <cmath>
#include <numbers>

namespace curvedit {
namespace {

using namespace testing;
namespace r = render;

const r::Rgba kBlack{0, 0, 0, 1};
const r::Rgba kHalfWhite{1, 1, 1, 0.5f};

class LinePassTest : public RendererTest {
protected:
    // One pixel per document unit, origin at the centre, on black.
    r::View view() const { return r::fullView({0, 0}, 1.0, 160, 120); }

    r::Image drawLines(std::initializer_list<std::pair<std::vector<r::Vertex>, r::LineStyle>> lines) {
        r::OffscreenTarget& t = target(160, 120);
        renderer().beginFrame(view(), kBlack);
        for (const auto& [vertices, style] : lines) renderer().drawLine(vertices, style);
        renderer().endFrame();
        return t.read();
    }
};

std::vector<r::Vertex> subdivided(core::Vec2 a, core::Vec2 b, int pieces) {
    std::vector<r::Vertex> out;
    for (int i = 0; i <= pieces; ++i) {
        const core::Vec2 p = a + (b - a) * (static_cast<double>(i) / pieces);
        out.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(i)});
    }
    return out;
}

int maxRed(const r::Image& image) {
    int m = 0;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) m = std::max<int>(m, image.rgba[i]);
    return m;
}

TEST_F(LinePassTest, ManyShortSegmentsDrawLikeOneLongOne) {
    const core::Vec2 a{-60, -30}, b{55, 40};
    const r::LineStyle style{kHalfWhite, 7.0f, false};
    const r::Image one = drawLines({{subdivided(a, b, 1), style}});
    const r::Image many = drawLines({{subdivided(a, b, 37), style}});
    int worst = 0;
    for (std::size_t i = 0; i < one.rgba.size(); ++i)
        worst = std::max(worst, std::abs(int(one.rgba[i]) - int(many.rgba[i])));
    EXPECT_LE(worst, 1);
    EXPECT_EQ(maxRed(one), 128);  // half white over black, fully covered
}

TEST_F(LinePassTest, TranslucentCircleIsEvenAllRound) {
    std::vector<r::Vertex> circle;
    const int n = 180;
    for (int i = 0; i <= n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        circle.push_back({static_cast<float>(45 * std::cos(a)), static_cast<float>(45 * std::sin(a)),
                          static_cast<float>(i)});
    }
    const r::Image image = drawLines({{circle, {kHalfWhite, 8.0f, true}}});
    // Joints drawn twice would show as 191 (0.5 over 0.5); gaps as less.
    EXPECT_EQ(maxRed(image), 128);
    for (int deg = 0; deg < 360; deg += 3) {
        const double a = deg * std::numbers::pi / 180;
        const auto p = pixelAtWorld(image, view(), {45 * std::cos(a), 45 * std::sin(a)});
        EXPECT_GE(p[0], 124) << "at " << deg << " degrees";
    }
}

TEST_F(LinePassTest, ClosedLoopJoinsItsEndsWithoutASeam) {
    const std::vector<r::Vertex> square{{-40, -30, 0}, {40, -30, 1}, {40, 30, 2}, {-40, 30, 3}};
    std::vector<r::Vertex> repeated = square;
    repeated.push_back(square.front());
    const r::Image open = drawLines({{square, {kHalfWhite, 6.0f, true}}});
    const r::Image again = drawLines({{repeated, {kHalfWhite, 6.0f, true}}});
    EXPECT_EQ(open.rgba, again.rgba);
    EXPECT_EQ(maxRed(open), 128);
    // The closing edge (x = -40) is there, and the corner where the loop starts is not doubled.
    EXPECT_EQ(pixelAtWorld(open, view(), {-40.5, 0})[0], 128);
    EXPECT_EQ(pixelAtWorld(open, view(), {-40.5, -30.5})[0], 128);
    // A round join: the outer corner's diagonal, 1.5 px out, is covered...
    EXPECT_EQ(pixelAtWorld(open, view(), {-41.5, -31.5})[0], 128);
    // ...but the square corner of a miter, 2.5 px out along both axes, is not.
    EXPECT_LT(pixelAtWorld(open, view(), {-42.6, -32.6})[0], 40);
}

TEST_F(LinePassTest, OpenEndsHaveRoundCaps) {
    const r::Image image = drawLines({{subdivided({-30, 0}, {30, 0}, 3), {{1, 1, 1, 1}, 10.0f, false}}});
    // 4 px beyond the end on the axis is inside the cap; 4 px beyond and 4 px aside is not.
    EXPECT_EQ(pixelAtWorld(image, view(), {33.5, 0.5})[0], 255);
    EXPECT_LT(pixelAtWorld(image, view(), {33.5, 4.5})[0], 100);
    EXPECT_EQ(pixelAtWorld(image, view(), {37.5, 0.5})[0], 0);
}

TEST_F(LinePassTest, PerVertexTintIsInterpolatedAlongTheLine) {
    const auto line = subdivided({-60, 0}, {60, 0}, 2);
    r::VertexBuffer vertices;
    vertices.assign(line);
    r::ColourBuffer tint;
    const std::vector<r::Rgba8> colours{{255, 0, 0, 255}, {128, 0, 128, 255}, {0, 0, 255, 255}};
    tint.assign(colours);
    r::OffscreenTarget& t = target(160, 120);
    renderer().beginFrame(view(), kBlack);
    renderer().drawLine(vertices, {0, line.size()}, {{1, 1, 1, 1}, 5.0f, false}, &tint);
    renderer().endFrame();
    const r::Image image = t.read();
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {-59.5, 0.5}), {253, 0, 2, 255}, 2));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {0.5, 0.5}), {128, 0, 128, 255}, 2));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {30.5, 0.5}), {63, 0, 191, 255}, 2));
    EXPECT_TRUE(pixelNear(pixelAtWorld(image, view(), {59.5, 0.5}), {2, 0, 253, 255}, 2));
}

// Break vertices put many polylines in one draw (the basis panel's thousands of graphs): the
// same pixels as one draw per polyline, in the same order, with round caps at every break.
TEST_F(LinePassTest, BreakVerticesDrawLikeSeparatePolylines) {
    const std::vector<r::Vertex> first = {{-60, -30, 0}, {-10, 20, 1}, {20, -25, 2}};
    const std::vector<r::Vertex> second = {{-40, 35, 0}, {0, -40, 1}, {50, 30, 2}, {55, -30, 3}};
    const r::Rgba8 red{255, 40, 40, 255}, blue{60, 90, 255, 255};
    const r::LineStyle style{{1, 1, 1, 0.6f}, 6.0f, false};
    r::OffscreenTarget& t = target(160, 120);
    auto drawn = [&](const std::vector<std::pair<std::vector<r::Vertex>, std::vector<r::Rgba8>>>& lines) {
        renderer().beginFrame(view(), kBlack);
        for (const auto& [line, tints] : lines) {
            r::VertexBuffer vertices;
            r::ColourBuffer colours;
            vertices.assign(line);
            colours.assign(tints);
            renderer().drawLine(vertices, {0, line.size()}, style, &colours);
        }
        renderer().endFrame();
        return t.read();
    };
    std::vector<r::Vertex> both = first;
    both.push_back(r::breakAfter(first.back()));
    both.insert(both.end(), second.begin(), second.end());
    std::vector<r::Rgba8> tints(first.size(), red);
    tints.push_back(red);
    tints.insert(tints.end(), second.size(), blue);
    ASSERT_TRUE(r::isBreak(both[3]));
    const r::Image apart = drawn({{first, std::vector<r::Rgba8>(first.size(), red)},
                                  {second, std::vector<r::Rgba8>(second.size(), blue)}});
    const r::Image together = drawn({{both, tints}});
    EXPECT_EQ(together.rgba, apart.rgba);
    // Not vacuous: the break's two sides are not joined (the gap between the ends stays black).
    EXPECT_EQ(pixelAtWorld(together, view(), {-10.5, 4.5})[0], 0);
    EXPECT_GT(pixelAtWorld(together, view(), {-35.5, -5.5})[0], 100);
}

TEST_F(LinePassTest, RunsOfRepeatsLikeCoresBlockPaddingAreJoinedAcross) {
    // core's tessellation repeats the last vertex of each segment's block to fill its slack.
    std::vector<r::Vertex> plain, padded;
    for (int i = 0; i <= 12; ++i) {
        const double a = 0.25 * i;
        const r::Vertex v{static_cast<float>(50 * std::cos(a) - 20), static_cast<float>(40 * std::sin(a) - 10),
                          static_cast<float>(i)};
        plain.push_back(v);
        for (int repeat = 0; repeat <= i % 6; ++repeat) padded.push_back(v);
    }
    const r::LineStyle style{kHalfWhite, 6.0f, false};
    const r::Image a = drawLines({{plain, style}});
    const r::Image b = drawLines({{padded, style}});
    EXPECT_EQ(maxRed(b), 128);
    int worst = 0;
    for (std::size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, std::abs(int(a.rgba[i]) - int(b.rgba[i])));
    EXPECT_LE(worst, 1);
}

TEST_F(LinePassTest, HairlinesFadeInsteadOfVanishing) {
    const r::Image image = drawLines({{subdivided({-60, 0.5}, {60, 0.5}, 1), {{1, 1, 1, 1}, 0.5f, false}}});
    // A half-pixel-wide line through pixel centres: one row at half strength.
    EXPECT_EQ(pixelAtWorld(image, view(), {0.5, 0.5})[0], 128);
    EXPECT_EQ(pixelAtWorld(image, view(), {0.5, 1.5})[0], 0);
}

TEST_F(LinePassTest, RepeatedVerticesDoNotBreakTheLine) {
    std::vector<r::Vertex> line{{-50, 0, 0}, {0, 0, 1}, {0, 0, 2}, {50, 20, 3}};
    const r::Image image = drawLines({{line, {{1, 1, 1, 1}, 4.0f, false}}});
    EXPECT_EQ(pixelAtWorld(image, view(), {0.5, 0.5})[0], 255);
    EXPECT_EQ(pixelAtWorld(image, view(), {-25.5, 0.5})[0], 255);
    EXPECT_EQ(pixelAtWorld(image, view(), {25, 10})[0], 255);
    // Translucent: the repeat is joined across, not capped twice (which would show as 191).
    EXPECT_EQ(maxRed(drawLines({{line, {kHalfWhite, 4.0f, false}}})), 128);
}

}  // namespace
}  // namespace curvedit
