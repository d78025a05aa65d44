// Comparison and naming helpers of the document value type.
#include "model/document.h"

namespace curvedit::model {

bool sameSpec(const core::CurveSpec& a, const core::CurveSpec& b) {
    return a.type == b.type && a.points == b.points && a.tangents == b.tangents &&
           a.degree == b.degree && a.joints == b.joints && a.knotKind == b.knotKind &&
           a.knots == b.knots && a.weights == b.weights && a.closed == b.closed &&
           a.endTangents == b.endTangents;
}

bool operator==(const CurveEntry& a, const CurveEntry& b) {
    return a.name == b.name && a.extraJson == b.extraJson && sameSpec(a.spec, b.spec);
}

bool operator==(const Document& a, const Document& b) {
    return a.extraJson == b.extraJson && a.curves == b.curves;
}

std::size_t findCurve(const Document& doc, const std::string& name) {
    for (std::size_t i = 0; i < doc.curves.size(); ++i)
        if (doc.curves[i].name == name) return i;
    return doc.curves.size();
}

std::string uniqueCurveName(const Document& doc, const std::string& base) {
    if (findCurve(doc, base) == doc.curves.size()) return base;
    for (std::size_t k = 2;; ++k) {
        std::string candidate = base + " " + std::to_string(k);
        if (findCurve(doc, candidate) == doc.curves.size()) return candidate;
    }
}

}  // namespace curvedit::model
