// SPDX-License-Identifier: MIT
// Read-only file mappings.
#include "lumigraph/io/mapped_file.h"

#include "lumigraph/core/error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lumigraph::detail {

std::shared_ptr<const MappedFile> MappedFile::open(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail("{}: cannot open: {}", path, std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) != 0) {
        const int e = errno;
        ::close(fd);
        fail("{}: cannot stat: {}", path, std::strerror(e));
    }
    if (!S_ISREG(st.st_mode) || st.st_size <= 0) {
        ::close(fd);
        fail("{}: cannot map: not a non-empty regular file", path);
    }
    const auto size = std::size_t(st.st_size);
    void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    const int e = errno;
    ::close(fd); // the mapping keeps the file alive
    if (p == MAP_FAILED) fail("{}: cannot map into memory: {}", path, std::strerror(e));
    // Start reading ahead; renderers touch node images in no particular order.
    ::madvise(p, size, MADV_WILLNEED);
    return std::shared_ptr<const MappedFile>(new MappedFile(static_cast<const std::byte*>(p), size));
}

MappedFile::~MappedFile() {
    if (m_data) ::munmap(const_cast<std::byte*>(m_data), m_size);
}

} // namespace lumigraph::detail
