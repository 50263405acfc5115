// SPDX-License-Identifier: MIT
// Sparse read-only file windows: one anonymous reservation, the asked-for pages mapped over it from the file.
#include "lumigraph/io/sparse_file_mapping.h"

#include "lumigraph/core/error.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace lumigraph::detail {

namespace {
std::uint64_t round_up(std::uint64_t v, std::uint64_t to) {
    return (v + to - 1) / to * to;
}
} // namespace

std::shared_ptr<const SparseFileMapping> SparseFileMapping::open(const std::string& path, std::uint64_t offset,
                                                                 std::uint64_t bytes, const ByteRanges& ranges,
                                                                 std::size_t tail_bytes) {
    const std::uint64_t page = std::uint64_t(::sysconf(_SC_PAGE_SIZE));
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail("{}: cannot open: {}", path, std::strerror(errno));
    std::shared_ptr<SparseFileMapping> m(new SparseFileMapping());
    try {
        struct stat st {};
        if (::fstat(fd, &st) != 0) fail("{}: cannot stat: {}", path, std::strerror(errno));
        // The file may have changed since HDF5 looked at it: a mapping past its end would fault (SIGBUS) when read.
        if (!S_ISREG(st.st_mode) || offset > std::uint64_t(st.st_size) || bytes > std::uint64_t(st.st_size) - offset)
            fail("{}: truncated: samples end at byte {} but the file has {} bytes", path, offset + bytes,
                 std::uint64_t(st.st_size));
        const std::uint64_t first_page = offset / page * page, lead = offset - first_page;
        m->m_tail_offset = std::size_t(round_up(round_up(lead + bytes, page) - lead, 4));
        m->m_span = std::size_t(round_up(lead + m->m_tail_offset + tail_bytes, page));
        m->m_base = ::mmap(nullptr, m->m_span, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
        if (m->m_base == MAP_FAILED) {
            m->m_base = nullptr;
            fail("{}: cannot reserve {} bytes of address space: {}", path, m->m_span, std::strerror(errno));
        }
        auto* base = static_cast<std::byte*>(m->m_base);
        m->m_data = base + lead;
        for (const auto& [begin, end] : ranges) {
            if (begin >= end || end > bytes) fail("{}: a mapped range {}..{} outside 0..{}", path, begin, end, bytes);
            const std::uint64_t from = (offset + begin) / page * page, to = round_up(offset + end, page);
            void* at = base + (from - first_page);
            const std::size_t length = std::size_t(std::min(to, std::uint64_t(st.st_size)) - from);
            if (::mmap(at, length, PROT_READ, MAP_PRIVATE | MAP_FIXED, fd, off_t(from)) == MAP_FAILED)
                fail("{}: cannot map bytes {}..{} into memory: {}", path, from, from + length, std::strerror(errno));
            ::madvise(at, length, MADV_WILLNEED); // read ahead; renderers touch node images in no particular order
        }
    } catch (...) {
        ::close(fd);
        throw; // m's destructor unmaps what was mapped
    }
    ::close(fd); // the mappings keep the file alive
    return m;
}

SparseFileMapping::~SparseFileMapping() {
    if (m_base) ::munmap(m_base, m_span);
}

} // namespace lumigraph::detail
