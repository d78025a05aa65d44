// The undo history: each user action is one Edit, a list of curve changes that can be applied
// forwards (redo) and backwards (undo) exactly. Unlimited depth, memory permitting.
#pragma once
#include "core/curve.h"
#include "model/document.h"
#include "model/selection.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace curvedit::model {

/// A curve's identity for the whole session, stable while other curves come and go (and across
/// undo of its deletion), so that a renderer can key its caches on it.
using CurveId = std::uint64_t;

/// One change to the document. Replace/Insert/Remove keep whole validated curves; a move of a
/// few controls keeps only those, so a drag on a huge curve costs little history.
struct CurveOp {
    enum class Kind { Replace, Insert, Remove, MoveControls };
    /// A validated curve with its document entry data (the spec lives inside the Curve).
    struct Snapshot {
        std::string name;
        std::string extraJson;
        core::Curve curve;
    };

    Kind kind = Kind::Replace;
    std::size_t index = 0;            ///< position in Document::curves
    std::optional<Snapshot> before;   ///< Replace, Remove
    std::optional<Snapshot> after;    ///< Replace, Insert
    CurveId id = 0;                   ///< Insert, Remove: the identity the curve keeps
    std::vector<std::size_t> controls;  ///< MoveControls: core control indices
    std::vector<core::Vec2> from, to;   ///< MoveControls: values before and after
};

/// One undo step.
struct Edit {
    std::string label;          ///< for "Undo <label>", e.g. "Move 3 points"
    std::vector<CurveOp> ops;   ///< applied in order by redo, in reverse by undo
    Selection selectionBefore;
    Selection selectionAfter;
    std::uint64_t serial = 0;   ///< unique per edit of a session (set by History::push)
};

/// Two stacks. The document state is named by the serial of the newest applied edit (0: the
/// state the history started from), which is what dirty tracking and autosave compare.
class History {
public:
    /// Adds a new edit (already applied by the caller) and forgets what could be redone.
    void push(Edit edit);
    bool canUndo() const { return !m_undo.empty(); }
    bool canRedo() const { return !m_redo.empty(); }
    /// The edit undo() would take back, or nullptr.
    const Edit* nextUndo() const { return m_undo.empty() ? nullptr : &m_undo.back(); }
    const Edit* nextRedo() const { return m_redo.empty() ? nullptr : &m_redo.back(); }
    /// Moves the newest edit to the redo stack and returns it (caller applies it backwards).
    const Edit* popUndo();
    /// Moves the next redo edit back onto the undo stack and returns it (caller re-applies it).
    const Edit* popRedo();
    std::size_t undoCount() const { return m_undo.size(); }
    std::size_t redoCount() const { return m_redo.size(); }
    /// Serial of the state the document is in.
    std::uint64_t state() const { return m_undo.empty() ? m_base : m_undo.back().serial; }
    /// Forgets everything; the present becomes a new state (never equal to an earlier one).
    void clear();

private:
    std::vector<Edit> m_undo;
    std::vector<Edit> m_redo;
    std::uint64_t m_nextSerial = 1;
    std::uint64_t m_base = 0;  // state with an empty undo stack
};

}  // namespace curvedit::model
