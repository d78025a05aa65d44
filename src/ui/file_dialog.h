// An in-window file dialog: a path field, the folder's listing, OK/Cancel, and a message when the
// path cannot be used; saving over an existing file asks first. Made with ImGui alone so that it works headless and looks the same anywhere.
#pragma once
#include "ui/item_locator.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace curvedit::ui {

class FileDialog {
public:
    enum class Mode { Open, Save };

    /// Shows the dialog from the next draw() on. extension (".json", ".svg", ".png") filters the
    /// listing and is appended to a saved name that has none.
    void open(Mode mode, std::string title, std::string extension, const std::filesystem::path& start);
    bool isOpen() const { return m_open; }
    /// Draws the dialog when open. Returns the chosen path once, when the user confirms a usable one.
    std::optional<std::filesystem::path> draw(ItemLocator& locator);
    /// Shows a message in the dialog and keeps it open (e.g. the chosen file failed to load).
    void reopenWithError(std::string message);
    /// A row of choices above the buttons until the next open() (e.g. Export PNG's size):
    /// its label and one radio button per option, recorded as "File dialog/<label> <i>". The
    /// choice is kept from one opening to the next where it is still offered (else the first).
    void setChoices(std::string label, std::vector<std::string> options);
    int choice() const { return m_choice; }
    const std::string& error() const { return m_error; }
    /// The path field's text as it stands.
    const std::string& pathField() const { return m_pathField; }

private:
    struct Entry {
        std::string name;
        bool directory = false;
    };
    void list(const std::filesystem::path& folder);
    std::optional<std::filesystem::path> validate();
    /// The file the path field names: relative to the listed folder, with the extension a saved
    /// name gets.
    std::filesystem::path resolved() const;
    /// "<name> already exists. Replace it?" for the file the dialog asks about.
    std::string replaceQuestion() const { return m_replaceAsked.filename().string() + " already exists. Replace it?"; }

    Mode m_mode = Mode::Open;
    bool m_open = false;
    bool m_popupRequested = false;
    std::string m_title;
    std::string m_extension;
    std::filesystem::path m_folder;
    std::string m_pathField;
    std::string m_error;
    std::vector<Entry> m_entries;
    std::string m_choicesLabel;
    std::vector<std::string> m_choices;
    int m_choice = 0;
    int m_openings = 0;  ///< counts open(): the path field's ImGui id
    /// Save mode: the existing file the dialog asks about replacing, and the one the user said
    /// to replace (a second confirm on the same path).
    std::filesystem::path m_replaceAsked, m_replaceConfirmed;
};

}  // namespace curvedit::ui
