// Where each labelled widget was drawn this frame, by a path of labels such as "Spline/B-spline".
// The test driver finds menu items and fields through it and then clicks them like a person.
#pragma once
#include <imgui.h>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace curvedit::ui {

struct ItemRect {
    ImVec2 min;
    ImVec2 max;
    ImVec2 center() const { return {(min.x + max.x) * 0.5f, (min.y + max.y) * 0.5f}; }
};

class ItemLocator {
public:
    /// Forgets the previous frame's items (call before building the UI).
    void beginFrame();
    /// Records the last submitted ImGui item under path (ImGui::GetItemRect*).
    void recordLastItem(std::string_view path);
    void record(std::string_view path, ItemRect rect);
    /// The rect of path in the frame built most recently (so far), if it was drawn.
    std::optional<ItemRect> find(std::string_view path) const;
    /// The paths recorded so far that start with prefix, in order of their labels.
    std::vector<std::string> pathsUnder(std::string_view prefix) const;

private:
    std::map<std::string, ItemRect, std::less<>> m_items;
};

}  // namespace curvedit::ui
