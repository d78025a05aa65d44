// JSON values as the text writes them. A document keeps the keys curvedit does not know and
// writes them back; parsing them into numbers and printing them again would change what the
// user wrote (1.10 becomes 1.1, a 23-digit id loses its last digits). These helpers cut a
// well-formed JSON text into its members and elements without reading any value.
#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace curvedit::io {

/// One member of an object: its key decoded (for comparing with names) and both parts as written.
struct JsonMember {
    std::string key;             ///< the key's characters, escapes resolved
    std::string_view keyText;    ///< the key token with its quotes, as written
    std::string_view valueText;  ///< the value's text, as written (no surrounding whitespace)
};

/// The members of the object `text` in the order written. text must be well-formed JSON whose
/// value is an object (surrounding whitespace allowed); the views point into text.
std::vector<JsonMember> objectMembers(std::string_view text);

/// The elements' texts of the array `text` (well-formed JSON, an array), in order.
std::vector<std::string_view> arrayElements(std::string_view text);

/// The value's text with the whitespace outside strings removed; every token stays as written.
std::string compactJson(std::string_view text);

/// A compact object text from (keyText, valueText) pairs, "{}" for none.
std::string objectText(const std::vector<JsonMember>& members);

/// The compact object `objectJson` (well-formed, or "" for none) with `key` set to valueJson
/// (replacing the member of that key where there is one, else last), others kept as written.
std::string withMember(std::string_view objectJson, const std::string& key, std::string_view valueJson);

/// The same without the member `key`; "" when nothing is left.
std::string withoutMember(std::string_view objectJson, const std::string& key);

}  // namespace curvedit::io
