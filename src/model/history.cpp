// Undo and redo stacks with a serial number per edit (for dirty tracking and autosave).
#include "model/history.h"

namespace curvedit::model {

void History::push(Edit edit) {
    edit.serial = m_nextSerial++;
    m_undo.push_back(std::move(edit));
    m_redo.clear();
}

const Edit* History::popUndo() {
    if (m_undo.empty()) return nullptr;
    m_redo.push_back(std::move(m_undo.back()));
    m_undo.pop_back();
    return &m_redo.back();
}

const Edit* History::popRedo() {
    if (m_redo.empty()) return nullptr;
    m_undo.push_back(std::move(m_redo.back()));
    m_redo.pop_back();
    return &m_undo.back();
}

void History::clear() {
    m_undo.clear();
    m_redo.clear();
    m_base = m_nextSerial++;
}

}  // namespace curvedit::model
