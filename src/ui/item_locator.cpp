// Records widget rects by label path so that tests can aim the mouse at them.
#include "ui/item_locator.h"

namespace curvedit::ui {

void ItemLocator::beginFrame() {
    // Only what the latest frame drew counts: a closed menu's items must not be found.
    m_items.clear();
}

void ItemLocator::recordLastItem(std::string_view path) {
    record(path, {ImGui::GetItemRectMin(), ImGui::GetItemRectMax()});
}

void ItemLocator::record(std::string_view path, ItemRect rect) {
    m_items.insert_or_assign(std::string(path), rect);
}

std::optional<ItemRect> ItemLocator::find(std::string_view path) const {
    if (auto it = m_items.find(path); it != m_items.end()) return it->second;
    return std::nullopt;
}

std::vector<std::string> ItemLocator::pathsUnder(std::string_view prefix) const {
    std::vector<std::string> out;
    for (auto it = m_items.lower_bound(prefix); it != m_items.end() && it->first.starts_with(prefix); ++it)
        out.push_back(it->first);
    return out;
}

}  // namespace curvedit::ui
