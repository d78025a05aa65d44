// Sample curves and checks shared by the model tests (header only: every test links alone).
#pragma once
#include "core/curve.h"
#include "model/document.h"
#include "model/editor.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace curvedit::model::test {

using core::CurveSpec;
using core::CurveType;
using core::Vec2;

inline CurveSpec polyline() {
    CurveSpec s;
    s.type = CurveType::Polyline;
    s.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    return s;
}

inline CurveSpec hermite() {
    CurveSpec s;
    s.type = CurveType::Hermite;
    s.points = {{0, 0}, {10, 5}, {20, 0}};
    s.tangents = {{5, 5}, {10, 0}, {5, -5}};
    return s;
}

/// Two cubic segments, the inner joint mirrored.
inline CurveSpec bezier() {
    CurveSpec s;
    s.type = CurveType::Bezier;
    s.degree = 3;
    s.points = {{0, 0}, {0, 10}, {10, 10}, {20, 10}, {30, 10}, {30, 0}, {40, 0}};
    s.joints = {core::JointMode::Mirrored};
    return s;
}

inline CurveSpec catmullRom() {
    CurveSpec s;
    s.type = CurveType::CatmullRom;
    s.points = {{0, 0}, {10, 10}, {20, 0}, {30, 10}, {40, 0}};
    return s;
}

inline CurveSpec bspline() {
    CurveSpec s;
    s.type = CurveType::BSpline;
    s.degree = 3;
    s.points = {{0, 0}, {10, 20}, {20, -10}, {30, 20}, {40, 0}, {50, 10}};
    return s;
}

inline CurveSpec nurbs() {
    CurveSpec s = bspline();
    s.type = CurveType::Nurbs;
    s.weights = {1, 2, 0.5, 1, 3, 1};
    return s;
}

inline Document sampleDocument() {
    Document doc;
    doc.curves = {{"poly", polyline(), ""},        {"herm", hermite(), "{\"color\":\"red\"}"},
                  {"bez", bezier(), ""},           {"cr", catmullRom(), ""},
                  {"bsp", bspline(), ""},          {"nrb", nurbs(), ""}};
    doc.extraJson = "{\"author\":\"test\"}";
    return doc;
}

inline Editor sampleEditor() {
    Editor ed;
    auto st = ed.setDocument(sampleDocument());
    EXPECT_TRUE(st.ok()) << (st.ok() ? "" : st.error().message);
    return ed;
}

/// The editor's cached curves are the document's specs, validated.
inline void expectConsistent(const Editor& ed) {
    ASSERT_EQ(ed.document().curves.size(), ed.curveCount());
    for (std::size_t i = 0; i < ed.curveCount(); ++i) {
        EXPECT_TRUE(sameSpec(ed.curve(i).spec(), ed.entry(i).spec)) << "curve " << i;
        EXPECT_TRUE(core::makeCurve(ed.entry(i).spec).ok()) << "curve " << i;
    }
}

/// Runs a command that must succeed and change the document, then checks that undo gives the
/// document before it exactly, and redo the document after it exactly (twice round).
inline void expectExactUndoRedo(Editor& ed, const std::function<core::Status(Editor&)>& command,
                                const std::string& what) {
    SCOPED_TRACE(what);
    const Document before = ed.document();
    const std::size_t undoDepth = ed.history().undoCount();
    const core::Status st = command(ed);
    ASSERT_TRUE(st.ok()) << st.error().message;
    const Document after = ed.document();
    EXPECT_FALSE(after == before) << "the command changed nothing";
    EXPECT_EQ(ed.history().undoCount(), undoDepth + 1) << "one command, one undo step";
    expectConsistent(ed);
    for (int round = 0; round < 2; ++round) {
        ASSERT_TRUE(ed.undo());
        EXPECT_TRUE(ed.document() == before);
        expectConsistent(ed);
        ASSERT_TRUE(ed.redo());
        EXPECT_TRUE(ed.document() == after);
        expectConsistent(ed);
    }
}

/// Runs a command that must be refused, and checks that nothing changed at all.
inline void expectRefused(Editor& ed, const std::function<core::Status(Editor&)>& command,
                          const std::string& what) {
    SCOPED_TRACE(what);
    const Document before = ed.document();
    const Selection selection = ed.selection();
    const std::uint64_t revision = ed.revision();
    const std::size_t undo = ed.history().undoCount(), redo = ed.history().redoCount();
    const core::Status st = command(ed);
    EXPECT_FALSE(st.ok()) << "was accepted";
    if (!st.ok()) {
        EXPECT_FALSE(st.error().message.empty());
    }
    EXPECT_TRUE(ed.document() == before);
    EXPECT_EQ(ed.selection(), selection);
    EXPECT_EQ(ed.revision(), revision);
    EXPECT_EQ(ed.history().undoCount(), undo);
    EXPECT_EQ(ed.history().redoCount(), redo);
}

/// a on [a0, a1] and b on [b0, b1] trace the same points under the linear map of parameters.
inline void expectSameTrace(const core::Curve& a, double a0, double a1, const core::Curve& b, double b0,
                            double b1, double tolerance = 1e-9) {
    for (int i = 0; i <= 64; ++i) {
        const double s = i / 64.0;
        const Vec2 pa = a.point(a0 + s * (a1 - a0)), pb = b.point(b0 + s * (b1 - b0));
        EXPECT_NEAR(glm::length(pa - pb), 0.0, tolerance) << "at s = " << s << " a(" << a0 + s * (a1 - a0) << ")";
    }
}

}  // namespace curvedit::model::test
