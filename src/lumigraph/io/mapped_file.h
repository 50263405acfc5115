// SPDX-License-Identifier: MIT
// A read-only, private memory mapping of a whole file, unmapped when the last owner lets go.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace lumigraph::detail {

class MappedFile {
  public:
    /// Maps all of `path` read-only (MAP_PRIVATE). Throws lumigraph::Error naming the file on failure.
    /// The file must not be truncated in place while mapped (readers would get SIGBUS); our writers replace
    /// files by rename, which leaves the mapped inode intact.
    static std::shared_ptr<const MappedFile> open(const std::string& path);

    MappedFile(const MappedFile&) = delete;
    MappedFile& operator=(const MappedFile&) = delete;
    ~MappedFile();

    const std::byte* data() const { return m_data; }
    /// Size in bytes of the file when it was mapped.
    std::size_t size() const { return m_size; }

  private:
    MappedFile(const std::byte* data, std::size_t size) : m_data(data), m_size(size) {}

    const std::byte* m_data = nullptr;
    std::size_t m_size = 0;
};

} // namespace lumigraph::detail
