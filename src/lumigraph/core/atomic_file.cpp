// SPDX-License-Identifier: MIT
// Crash-safe output files, and the checks every input and output path goes through.
#include "lumigraph/core/atomic_file.h"

#include "lumigraph/core/error.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <random>
#include <sys/stat.h>
#include <unistd.h>
#include <unordered_set>

namespace lumigraph {
namespace {

namespace fs = std::filesystem;

/// No user names a file this way by accident; the sweep deletes nothing else.
constexpr std::string_view temporary_prefix = ".lumigraph-tmp.";
constexpr std::size_t max_name_bytes = 255;

/// `.lumigraph-tmp.<pid>.<8 hex>.` followed by as much of `name` as fits in 255 bytes.
std::string temporary_name(const std::string& head, const std::string& name) {
    return head + name.substr(0, max_name_bytes > head.size() ? max_name_bytes - head.size() : 0);
}

fs::path parent_of(const fs::path& target) {
    return target.has_parent_path() ? target.parent_path() : fs::path(".");
}

std::string temporary_path_beside(const fs::path& target) {
    std::random_device rd;
    const std::string head = fmt::format("{}{}.{:08x}.", temporary_prefix, ::getpid(), rd());
    return (parent_of(target) / temporary_name(head, target.filename().string())).string();
}

/// Removes temporary files of `target` left by writers that died (killed mid-write): their pid is gone.
void remove_stale_temporaries(const fs::path& target) {
    const std::string base = target.filename().string();
    std::error_code ec;
    for (fs::directory_iterator it(parent_of(target), ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.compare(0, temporary_prefix.size(), temporary_prefix) != 0) continue;
        std::size_t at = temporary_prefix.size();
        const std::size_t pid_begin = at;
        while (at < name.size() && std::isdigit(static_cast<unsigned char>(name[at]))) ++at;
        if (at == pid_begin || at - pid_begin > 10 || at >= name.size() || name[at] != '.') continue;
        const long pid = std::strtol(name.c_str() + pid_begin, nullptr, 10);
        const std::size_t hex_begin = ++at;
        while (at < name.size() && std::isxdigit(static_cast<unsigned char>(name[at]))) ++at;
        if (at - hex_begin != 8 || at >= name.size() || name[at] != '.') continue;
        const std::string head = name.substr(0, at + 1);
        if (name != temporary_name(head, base)) continue;
        if (pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH) fs::remove(it->path(), ec);
    }
}

void fsync_path(const std::string& path, bool directory) {
    const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0) return; // best effort for directories on odd file systems
    const int rc = ::fsync(fd);
    ::close(fd);
    if (rc != 0 && !directory) fail("{}: cannot flush to disk: {}", path, std::strerror(errno));
}

const char* special_kind(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

/// Throws naming the file unless it is (after symbolic links) a regular file. Only stats: opening a FIFO
/// blocks.
void require_regular_file(const std::string& path, struct stat& st) {
    if (path.empty()) fail("the input file name is empty");
    if (::stat(path.c_str(), &st) != 0) fail("{}: cannot open: {}", path, std::strerror(errno));
    if (!S_ISREG(st.st_mode)) fail("{}: is {}, expected a regular file", path, special_kind(st.st_mode));
}

/// Opens a regular file for reading. Not O_NONBLOCK, which would fail on a file under a lease (Samba, NFS
/// servers) rather than wait; the fstat catches a file swapped for something else since the stat.
int open_regular_file(const std::string& path, struct stat& st) {
    require_regular_file(path, st);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail("{}: cannot open: {}", path, std::strerror(errno));
    if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
        ::close(fd);
        fail("{}: changed while opened, expected a regular file", path);
    }
    return fd;
}

} // namespace

void check_output_path(const std::string& path) {
    const fs::path target(path);
    if (path.empty()) fail("the output file name is empty");
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        if (S_ISDIR(st.st_mode)) fail("{}: is a folder, expected a file name", path);
        if (!S_ISREG(st.st_mode))
            fail("{}: exists and is {}, not a regular file: refusing to replace it", path, special_kind(st.st_mode));
    }
    const fs::path parent = parent_of(target);
    if (!fs::is_directory(parent)) fail("{}: folder {} does not exist", path, parent.string());
    if (::access(parent.c_str(), W_OK) != 0) fail("{}: folder {} is not writable", path, parent.string());
}

void check_outputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs) {
    std::unordered_set<std::string> named;
    for (const std::string& out : outputs) {
        if (out.empty()) continue;
        check_output_path(out);
        for (const std::string& in : inputs) {
            std::error_code ec;
            if (!in.empty() && fs::equivalent(in, out, ec))
                fail("{}: is also an input ({}): refusing to overwrite it", out, in);
        }
        if (!named.insert(fs::absolute(out).lexically_normal().string()).second) fail("{}: named as two outputs", out);
    }
}

void write_file_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
    check_output_path(path);
    const fs::path target(path);
    const std::string tmp = temporary_path_beside(target);
    try {
        write(tmp);
        fsync_path(tmp, false);
        if (std::rename(tmp.c_str(), path.c_str()) != 0)
            fail("{}: cannot rename into place: {}", path, std::strerror(errno));
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    fsync_path(parent_of(target).string(), true);
    remove_stale_temporaries(target);
}

void write_text_atomically(const std::string& path, std::string_view bytes) {
    write_file_atomically(path, [&](const std::string& tmp) {
        std::FILE* f = std::fopen(tmp.c_str(), "wb");
        if (!f) fail("{}: cannot create: {}", path, std::strerror(errno));
        const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
        if (std::fclose(f) != 0 || !ok) fail("{}: cannot write: {}", path, std::strerror(errno));
    });
}

void check_input_file(const std::string& path) {
    struct stat st {};
    require_regular_file(path, st);
}

std::string read_file_bytes(const std::string& path, std::size_t max_bytes) {
    struct stat st {};
    const int fd = open_regular_file(path, st);
    if (std::uint64_t(st.st_size) > max_bytes) {
        ::close(fd);
        fail("{}: is {} bytes, more than the {} MiB an input of this kind may have", path, st.st_size, max_bytes >> 20);
    }
    std::string bytes(std::size_t(st.st_size), '\0');
    std::size_t got = 0;
    // A file that grows while read is cut at its size from fstat: never more than the cap.
    while (got < bytes.size()) {
        const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int e = errno;
            ::close(fd);
            fail("{}: cannot read: {}", path, std::strerror(e));
        }
        if (n == 0) break;
        got += std::size_t(n);
    }
    ::close(fd);
    bytes.resize(got);
    return bytes;
}

std::string read_text_file(const std::string& path) {
    return read_file_bytes(path, max_text_input_bytes);
}

} // namespace lumigraph
