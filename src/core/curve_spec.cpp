// Names of the enumerations of a curve spec, as shown to users and written to documents, and
// which parts of a spec its basis functions depend on.
#include "core/curve_spec.h"

namespace curvedit::core {

bool sameBasisFunctions(const CurveSpec& a, const CurveSpec& b) {
    // Joint modes only constrain later edits of the points; they do not enter b_i.
    return a.type == b.type && a.points.size() == b.points.size() && a.tangents.size() == b.tangents.size() &&
           a.degree == b.degree && a.knotKind == b.knotKind && a.knots == b.knots && a.weights == b.weights &&
           a.closed == b.closed && a.endTangents == b.endTangents;
}

const char* toString(CurveType t) {
    switch (t) {
        case CurveType::Polyline: return "polyline";
        case CurveType::Hermite: return "hermite";
        case CurveType::Bezier: return "bezier";
        case CurveType::CatmullRom: return "catmull-rom";
        case CurveType::BSpline: return "bspline";
        case CurveType::Nurbs: return "nurbs";
    }
    return "unknown";
}

const char* displayName(CurveType t) {
    switch (t) {
        case CurveType::Polyline: return "polyline";
        case CurveType::Hermite: return "Hermite";
        case CurveType::Bezier: return "B\xC3\xA9zier";
        case CurveType::CatmullRom: return "Catmull-Rom";
        case CurveType::BSpline: return "B-spline";
        case CurveType::Nurbs: return "NURBS";
    }
    return "unknown";
}

const char* toString(JointMode m) {
    switch (m) {
        case JointMode::Free: return "free";
        case JointMode::Aligned: return "aligned";
        case JointMode::Mirrored: return "mirrored";
    }
    return "unknown";
}

const char* toString(EndTangents e) {
    switch (e) {
        case EndTangents::Zero: return "zero";
        case EndTangents::Extrapolate: return "extrapolate";
    }
    return "unknown";
}

const char* toString(KnotKind k) {
    switch (k) {
        case KnotKind::Clamped: return "clamped";
        case KnotKind::Uniform: return "uniform";
        case KnotKind::Explicit: return "explicit";
    }
    return "unknown";
}

}  // namespace curvedit::core
