// SPDX-License-Identifier: MIT
// JSON input with bounded size, depth and messages.
#include "lumigraph/core/json_file.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"

#include <nlohmann/json.hpp>

namespace lumigraph {

nlohmann::json parse_json_text(std::string_view text, const std::string& source) {
    // A scan without recursion: brackets inside strings do not count.
    int depth = 0;
    bool in_string = false, escaped = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (in_string) {
            if (escaped)
                escaped = false;
            else if (c == '\\')
                escaped = true;
            else if (c == '"')
                in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            if (++depth > max_json_depth)
                fail("{}: not valid JSON: nested deeper than {} levels (at byte {})", source, max_json_depth, i);
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        fail("{}: not valid JSON (at byte {})", source, e.byte);
    } catch (const nlohmann::json::exception&) {
        fail("{}: not valid JSON", source);
    }
}

nlohmann::json read_json_file(const std::string& path) {
    return parse_json_text(read_text_file(path), path);
}

std::string json_excerpt(const nlohmann::json& value) {
    if (value.is_array()) return "an array";
    if (value.is_object()) return "an object";
    std::string s = value.dump(-1, ' ', true, nlohmann::json::error_handler_t::replace);
    if (s.size() > 40) s = s.substr(0, 37) + "...";
    return s;
}

namespace {
/// Length of the valid UTF-8 sequence at the start of `s`, 0 if there is none (RFC 3629: no overlongs,
/// surrogates or code points past U+10FFFF).
std::size_t utf8_sequence_length(std::string_view s) {
    const auto b = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
    const unsigned char c = b(0);
    if (c < 0x80) return 1;
    std::size_t n = 0;
    unsigned lo = 0x80, hi = 0xBF; // the range of the second byte
    if (c >= 0xC2 && c <= 0xDF)
        n = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
        n = 3;
        if (c == 0xE0) lo = 0xA0;
        if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
        n = 4;
        if (c == 0xF0) lo = 0x90;
        if (c == 0xF4) hi = 0x8F;
    } else
        return 0;
    if (s.size() < n || b(1) < lo || b(1) > hi) return 0;
    for (std::size_t i = 2; i < n; ++i)
        if (b(i) < 0x80 || b(i) > 0xBF) return 0;
    return n;
}
} // namespace

std::string utf8_or_escaped(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t n = utf8_sequence_length(text.substr(i));
        if (n == 0) {
            out += fmt::format("\\x{:02X}", static_cast<unsigned char>(text[i]));
            ++i;
        } else {
            out.append(text.substr(i, n));
            i += n;
        }
    }
    return out;
}

} // namespace lumigraph
