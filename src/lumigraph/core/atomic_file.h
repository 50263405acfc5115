// SPDX-License-Identifier: MIT
// Crash-safe output: write to a temporary file in the same folder, flush it, then rename it into place. And
// the one place inputs are checked: only regular files are opened, text inputs have a size cap.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace lumigraph {

/// Calls write(tmp_path) to produce the file at a temporary path beside `path`, fsyncs it and renames it onto
/// `path`. If write throws, the temporary file is removed and whatever was at `path` stays untouched. A
/// process killed mid-write leaves its `.lumigraph-tmp.<pid>.<random>.<name>`; the next successful write of
/// `path` removes it (only names of exactly that form whose pid is gone). The temporary name fits in 255
/// bytes for any `path`.
void write_file_atomically(const std::string& path, const std::function<void(const std::string& tmp_path)>& write);

/// Throws lumigraph::Error unless `path` can be written by write_file_atomically: its folder exists and is
/// writable, it is not a folder, and it is not an existing device, FIFO or socket (never replaced by a file).
void check_output_path(const std::string& path);

/// check_output_path for every non-empty output, and refuses an output that is also an input (the same file)
/// or is named twice. Commands call it before any work and any write, so that a refused command writes
/// nothing.
void check_outputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

/// Writes `bytes` to `path` atomically.
void write_text_atomically(const std::string& path, std::string_view bytes);

/// Text inputs (JSON, parameters.cfg) larger than this are refused before they are read.
inline constexpr std::size_t max_text_input_bytes = std::size_t(64) << 20;

/// Throws lumigraph::Error naming the file unless `path` is an existing regular file (after symbolic links):
/// a folder, FIFO, device or socket is refused at once, before anything opens it and blocks or reads forever.
void check_input_file(const std::string& path);

/// The whole content of a regular file of at most `max_bytes` (the error states the cap); throws
/// lumigraph::Error naming the file otherwise. Never opens a FIFO.
std::string read_file_bytes(const std::string& path, std::size_t max_bytes);

/// read_file_bytes(path, max_text_input_bytes).
std::string read_text_file(const std::string& path);

} // namespace lumigraph
