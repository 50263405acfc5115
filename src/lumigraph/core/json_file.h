// SPDX-License-Identifier: MIT
// The one reader of a user's JSON files (cameras, paths, grid.json): regular files only, size-capped,
// nesting-capped.
#pragma once

#include <nlohmann/json_fwd.hpp>

#include <string>
#include <string_view>

namespace lumigraph {

/// Deeper nesting is refused before parsing: nlohmann's dump() and equality recurse once per level.
inline constexpr int max_json_depth = 64;

/// Parses `text` (read from `source`); throws lumigraph::Error naming `source` if it is not JSON or nests
/// deeper than max_json_depth. The message never quotes the input.
nlohmann::json parse_json_text(std::string_view text, const std::string& source);

/// parse_json_text(read_text_file(path), path).
nlohmann::json read_json_file(const std::string& path);

/// A short, single-line, valid UTF-8 rendering of a value for an error message: scalars up to 40 characters,
/// "an array"/"an object" otherwise.
std::string json_excerpt(const nlohmann::json& value);

/// `text` (a file name, say) as valid UTF-8 for a JSON string: valid sequences are kept, every other byte
/// becomes the four characters `\xNN`. nlohmann's dump() throws on invalid UTF-8; names on disk need not be
/// UTF-8.
std::string utf8_or_escaped(std::string_view text);

} // namespace lumigraph
