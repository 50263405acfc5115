// SPDX-License-Identifier: MIT
// One temporary folder per use: unique to the process, the running test and the instance, made empty on
// construction and removed with everything in it on destruction.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace lumigraph::test {

class TempFolder {
  public:
    /// <system temp>/lumigraph_<suite>_<test>_<pid>_<n>, `n` counting the folders this process made.
    TempFolder();
    ~TempFolder();
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;

    const std::filesystem::path& path() const { return m_path; }
    /// The path of `name` inside the folder.
    std::filesystem::path operator/(std::string_view name) const { return m_path / name; }
    /// The same, as a string (for command lines).
    std::string file(std::string_view name) const { return (m_path / name).string(); }
    std::string string() const { return m_path.string(); }

  private:
    std::filesystem::path m_path;
};

/// The bytes of file `path` (empty if it cannot be read).
std::string read_bytes(const std::filesystem::path& path);
/// Writes `bytes` to `path` as they are (not atomically: tests make damaged files with it).
void write_bytes(const std::filesystem::path& path, std::string_view bytes);

} // namespace lumigraph::test
