// SPDX-License-Identifier: MIT
// Crash-safe output files.
#include "lumigraph/core/atomic_file.h"

#include "lumigraph/core/error.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <random>
#include <csignal>
#include <cstdlib>
#include <sstream>
#include <unistd.h>

namespace lumigraph {
namespace {

std::string temporary_path_beside(const std::string& path) {
    std::random_device rd;
    return fmt::format("{}.tmp.{}.{:08x}", path, ::getpid(), rd());
}

/// Removes temporary files beside `target` left by writers that died (killed mid-write): their pid is gone.
void remove_stale_temporaries(const std::filesystem::path& target) {
    namespace fs = std::filesystem;
    const std::string prefix = target.filename().string() + ".tmp.";
    std::error_code ec;
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.rfind(prefix, 0) != 0) continue;
        const long pid = std::strtol(name.c_str() + prefix.size(), nullptr, 10);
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

} // namespace

void check_output_path(const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path target(path);
    if (path.empty()) fail("the output file name is empty");
    if (fs::is_directory(target)) fail("{}: is a folder, expected a file name", path);
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    if (!fs::is_directory(parent)) fail("{}: folder {} does not exist", path, parent.string());
    if (::access(parent.c_str(), W_OK) != 0) fail("{}: folder {} is not writable", path, parent.string());
}

void write_file_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
    namespace fs = std::filesystem;
    check_output_path(path);
    const fs::path target(path);
    const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
    const std::string tmp = temporary_path_beside(path);
    try {
        write(tmp);
        fsync_path(tmp, false);
        if (std::rename(tmp.c_str(), path.c_str()) != 0) fail("{}: cannot rename into place: {}", path, std::strerror(errno));
    } catch (...) {
        std::remove(tmp.c_str());
        throw;
    }
    fsync_path(parent.string(), true);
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

std::string read_text_file(const std::string& path) {
    if (std::filesystem::is_directory(path)) fail("{}: is a folder, expected a file", path);
    std::ifstream in(path, std::ios::binary);
    if (!in) fail("{}: cannot open: {}", path, std::strerror(errno));
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) fail("{}: cannot read", path);
    return s.str();
}

} // namespace lumigraph
