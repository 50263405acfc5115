// SPDX-License-Identifier: MIT
// Crash-safe output: write to a temporary file in the same folder, flush it, then rename it into place.
#pragma once

#include <functional>
#include <string>
#include <string_view>

namespace lumigraph {

/// Calls write(tmp_path) to produce the file at a temporary path beside `path`, fsyncs it and renames it onto
/// `path`. If write throws, the temporary file is removed and whatever was at `path` stays untouched. A process
/// killed mid-write leaves its `path.tmp.<pid>.<random>`; the next successful write of `path` removes it.
void write_file_atomically(const std::string& path, const std::function<void(const std::string& tmp_path)>& write);

/// Throws lumigraph::Error unless `path` can be written by write_file_atomically (its folder exists, it is not a
/// folder). Call it before long work whose result goes there.
void check_output_path(const std::string& path);

/// Writes `bytes` to `path` atomically.
void write_text_atomically(const std::string& path, std::string_view bytes);

/// The whole content of a file; throws lumigraph::Error naming the file if it cannot be read.
std::string read_text_file(const std::string& path);

} // namespace lumigraph
