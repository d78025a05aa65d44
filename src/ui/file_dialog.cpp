// The ImGui file dialog: browsing folders, typing a path, and refusing paths that cannot work.
#include "ui/file_dialog.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <system_error>

namespace curvedit::ui {

namespace fs = std::filesystem;

void FileDialog::open(Mode mode, std::string title, std::string extension, const fs::path& start) {
    m_mode = mode;
    m_title = std::move(title);
    m_extension = std::move(extension);
    m_error.clear();
    m_replaceAsked.clear();
    m_replaceConfirmed.clear();
    m_choicesLabel.clear();
    m_choices.clear();
    std::error_code ec;
    fs::path folder = start;
    if (!fs::is_directory(folder, ec)) {
        m_pathField = start.filename().string();
        folder = start.parent_path();
    } else {
        m_pathField.clear();
    }
    if (folder.empty() || !fs::is_directory(folder, ec)) folder = fs::current_path(ec);
    list(folder);
    m_pathField = (m_folder / m_pathField).string();
    m_open = true;
    m_popupRequested = true;
    ++m_openings;
}

void FileDialog::reopenWithError(std::string message) {
    m_error = std::move(message);
    m_open = true;
    m_popupRequested = true;
}

void FileDialog::setChoices(std::string label, std::vector<std::string> options) {
    m_choicesLabel = std::move(label);
    m_choices = std::move(options);
    if (m_choice < 0 || m_choice >= static_cast<int>(m_choices.size())) m_choice = 0;
}

void FileDialog::list(const fs::path& folder) {
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(folder, ec);
    m_folder = ec ? folder : canonical;
    m_entries.clear();
    for (fs::directory_iterator it(m_folder, fs::directory_options::skip_permission_denied, ec), end;
         !ec && it != end; it.increment(ec)) {
        std::error_code typeError;
        bool directory = it->is_directory(typeError);
        std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;  // hidden files clutter the list
        if (!directory && !m_extension.empty() && it->path().extension() != m_extension) continue;
        m_entries.push_back({name, directory});
    }
    if (ec) m_error = "cannot list " + m_folder.string() + ": " + ec.message();
    std::sort(m_entries.begin(), m_entries.end(), [](const Entry& a, const Entry& b) {
        if (a.directory != b.directory) return a.directory;  // folders first, as file managers do
        return a.name < b.name;
    });
}

fs::path FileDialog::resolved() const {
    std::error_code ec;
    fs::path path = m_pathField;
    if (path.is_relative()) path = m_folder / path;
    if (m_mode == Mode::Save && !m_extension.empty() && path.extension().empty() && !fs::is_directory(path, ec))
        path += m_extension;
    return path;
}

std::optional<fs::path> FileDialog::validate() {
    std::error_code ec;
    if (m_pathField.empty()) {
        m_error = "Type a file name or choose a file.";
        return std::nullopt;
    }
    fs::path path = resolved();
    if (fs::is_directory(path, ec)) {
        // Confirming a folder opens it, as in every desktop file dialog.
        list(path);
        m_pathField = m_folder.string() + "/";
        return std::nullopt;
    }
    if (m_mode == Mode::Open) {
        if (!fs::exists(path, ec)) {
            // In the words the loader would use (its strerror).
            m_error = path.string() + ": " + std::make_error_code(std::errc::no_such_file_or_directory).message();
            return std::nullopt;
        }
        if (!fs::is_regular_file(path, ec)) {
            m_error = path.string() + ": is not a regular file";
            return std::nullopt;
        }
    } else {
        fs::path parent = path.parent_path();
        if (!fs::is_directory(parent, ec)) {
            m_error = "cannot save " + path.string() + ": the folder " + parent.string() + " does not exist";
            return std::nullopt;
        }
        // Another file is not replaced on one click: the first confirm asks, a second one on the
        // same path replaces it.
        if (fs::exists(path, ec) && m_replaceConfirmed != path) {
            m_replaceAsked = path;
            return std::nullopt;
        }
    }
    return path;
}

std::optional<fs::path> FileDialog::draw(ItemLocator& locator) {
    if (!m_open) return std::nullopt;
    const std::string popupId = m_title + "###file-dialog";
    if (m_popupRequested) {
        ImGui::OpenPopup(popupId.c_str());
        m_popupRequested = false;
    }
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(viewport->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(560, 420), ImGuiCond_Appearing);
    std::optional<fs::path> chosen;
    if (!ImGui::BeginPopupModal(popupId.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        m_open = false;
        return std::nullopt;
    }
    ImGui::TextDisabled("%s", m_folder.string().c_str());
    if (ImGui::Button("Up")) {
        list(m_folder.parent_path());
        m_pathField = m_folder.string() + "/";  // the field follows, as it does into a folder
    }
    locator.recordLastItem("File dialog/Up");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1);
    // A field of its own for each opening: ImGui keeps a text field's cursor and selection for
    // its next activation, and those of the dialog before (the same widget otherwise) made
    // typed text land inside the new path instead of replacing it.
    ImGui::PushID(m_openings);
    bool enter = ImGui::InputText("##path", &m_pathField, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::PopID();
    locator.recordLastItem("File dialog/Path");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere(-1);

    // The buttons' row, and above it the question or the error, wrapped to the dialog's width
    // (a parse error ran out of it at any size): as many lines as it takes.
    const float wrap = ImGui::GetContentRegionAvail().x;
    auto noticeHeight = [&](const std::string& text) {
        return text.empty() ? 0.0f
                            : ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap).y + ImGui::GetStyle().ItemSpacing.y;
    };
    const float choicesHeight = m_choices.empty() ? 0.0f : ImGui::GetFrameHeightWithSpacing();
    const float footer = ImGui::GetFrameHeightWithSpacing() + choicesHeight +
                         std::max(noticeHeight(m_error), noticeHeight(m_replaceAsked.empty() ? std::string() : replaceQuestion()));
    if (ImGui::BeginChild("listing", ImVec2(0, -footer), true)) {
        // Copy: clicking a folder re-lists m_entries while we iterate.
        std::vector<Entry> entries = m_entries;
        for (const Entry& e : entries) {
            std::string label = e.directory ? e.name + "/" : e.name;
            bool selected = !e.directory && fs::path(m_pathField).filename() == e.name;
            if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
                if (e.directory) {
                    list(m_folder / e.name);
                    m_pathField = m_folder.string() + "/";
                    m_error.clear();
                } else {
                    m_pathField = (m_folder / e.name).string();
                    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) enter = true;
                }
            }
            locator.recordLastItem("File dialog/" + label);
        }
    }
    ImGui::EndChild();
    // The question stands only while the field names the file it is about.
    const bool asking = !m_replaceAsked.empty() && resolved() == m_replaceAsked;
    if (!asking) m_replaceAsked.clear();
    ImGui::PushTextWrapPos(0.0f);
    if (asking) {
        ImGui::TextColored(ImVec4(0.95f, 0.75f, 0.35f, 1.0f), "%s", replaceQuestion().c_str());
    } else if (!m_error.empty()) {
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", m_error.c_str());
        locator.recordLastItem("File dialog/Error");
    }
    ImGui::PopTextWrapPos();
    if (!m_choices.empty()) {
        ImGui::AlignTextToFramePadding();
        ImGui::TextUnformatted(m_choicesLabel.c_str());
        for (std::size_t i = 0; i < m_choices.size(); ++i) {
            ImGui::SameLine();
            ImGui::RadioButton((m_choices[i] + "##choice" + std::to_string(i)).c_str(), &m_choice, static_cast<int>(i));
            locator.recordLastItem("File dialog/" + m_choicesLabel + " " + std::to_string(i));
        }
    }
    bool confirm = ImGui::Button(m_mode == Mode::Open ? "Open" : asking ? "Replace" : "Save", ImVec2(100, 0)) || enter;
    locator.recordLastItem("File dialog/OK");
    ImGui::SameLine();
    bool cancel = ImGui::Button("Cancel", ImVec2(100, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
    locator.recordLastItem("File dialog/Cancel");
    if (confirm) {
        m_error.clear();
        if (asking) m_replaceConfirmed = m_replaceAsked;
        chosen = validate();
    }
    if (chosen || cancel) {
        m_open = false;
        ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
    return chosen;
}

}  // namespace curvedit::ui
