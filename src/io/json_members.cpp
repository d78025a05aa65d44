// A scanner over well-formed JSON: it only finds where strings and brackets end. The callers
// have checked the text (the loader's syntax pass, or nlohmann's parser), so it needs no
// error handling of its own; on text that is not JSON it stops at the end without reading past it.
#include "io/json_members.h"

#include <nlohmann/json.hpp>

namespace curvedit::io {
namespace {

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

std::size_t skipSpace(std::string_view t, std::size_t i) {
    while (i < t.size() && isSpace(t[i])) ++i;
    return i;
}

// One past the closing quote of the string that opens at i.
std::size_t skipString(std::string_view t, std::size_t i) {
    for (++i; i < t.size(); ++i) {
        if (t[i] == '\\') ++i;
        else if (t[i] == '"') return i + 1;
    }
    return t.size();
}

// One past the value that starts at i.
std::size_t skipValue(std::string_view t, std::size_t i) {
    if (i >= t.size()) return i;
    if (t[i] == '"') return skipString(t, i);
    if (t[i] == '{' || t[i] == '[') {
        int depth = 0;
        while (i < t.size()) {
            const char c = t[i];
            if (c == '"') {
                i = skipString(t, i);
                continue;
            }
            if (c == '{' || c == '[') ++depth;
            else if ((c == '}' || c == ']') && --depth == 0) return i + 1;
            ++i;
        }
        return i;
    }
    while (i < t.size() && !isSpace(t[i]) && t[i] != ',' && t[i] != '}' && t[i] != ']') ++i;
    return i;
}

std::string decodedKey(std::string_view token) {
    if (token.find('\\') == std::string_view::npos) return std::string(token.substr(1, token.size() - 2));
    return nlohmann::json::parse(token).get<std::string>();
}

// Calls item(i) at the start of each entry of the object or array that t holds; item returns
// the index one past its entry.
template <class Item>
void forEachEntry(std::string_view t, Item item) {
    std::size_t i = skipSpace(t, 0);
    if (i >= t.size()) return;
    i = skipSpace(t, i + 1);  // past the opening bracket
    while (i < t.size() && t[i] != '}' && t[i] != ']') {
        i = skipSpace(t, item(i));
        if (i < t.size() && t[i] == ',') i = skipSpace(t, i + 1);
    }
}

}  // namespace

std::vector<JsonMember> objectMembers(std::string_view text) {
    std::vector<JsonMember> out;
    forEachEntry(text, [&](std::size_t i) {
        const std::size_t keyEnd = skipString(text, i);
        std::size_t v = skipSpace(text, keyEnd);
        if (v < text.size() && text[v] == ':') v = skipSpace(text, v + 1);
        const std::size_t valueEnd = skipValue(text, v);
        const std::string_view keyText = text.substr(i, keyEnd - i);
        out.push_back({decodedKey(keyText), keyText, text.substr(v, valueEnd - v)});
        return valueEnd;
    });
    return out;
}

std::vector<std::string_view> arrayElements(std::string_view text) {
    std::vector<std::string_view> out;
    forEachEntry(text, [&](std::size_t i) {
        const std::size_t end = skipValue(text, i);
        out.push_back(text.substr(i, end - i));
        return end;
    });
    return out;
}

std::string compactJson(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        if (text[i] == '"') {
            const std::size_t end = skipString(text, i);
            out.append(text.substr(i, end - i));
            i = end;
        } else {
            if (!isSpace(text[i])) out += text[i];
            ++i;
        }
    }
    return out;
}

std::string objectText(const std::vector<JsonMember>& members) {
    std::string out = "{";
    for (std::size_t i = 0; i < members.size(); ++i) {
        if (i > 0) out += ',';
        out.append(members[i].keyText);
        out += ':';
        out += compactJson(members[i].valueText);
    }
    return out + "}";
}

std::string withMember(std::string_view objectJson, const std::string& key, std::string_view valueJson) {
    std::vector<JsonMember> members = objectJson.empty() ? std::vector<JsonMember>{} : objectMembers(objectJson);
    const std::string keyText = nlohmann::json(key).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    bool replaced = false;
    for (JsonMember& m : members)
        if (m.key == key) m.valueText = valueJson, replaced = true;
    if (!replaced) members.push_back({key, keyText, valueJson});
    return objectText(members);
}

std::string withoutMember(std::string_view objectJson, const std::string& key) {
    if (objectJson.empty()) return {};
    std::vector<JsonMember> members = objectMembers(objectJson);
    std::erase_if(members, [&](const JsonMember& m) { return m.key == key; });
    return members.empty() ? std::string() : objectText(members);
}

}  // namespace curvedit::io
