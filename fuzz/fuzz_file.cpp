// SPDX-License-Identifier: MIT
// The fuzzers' scratch file: one per process, rewritten for every input.
#include "fuzz_file.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace lumigraph::fuzz {
namespace {

struct ScratchFile {
    std::string path;
    int fd = -1;
    explicit ScratchFile(const char* suffix) {
        const char* dir = std::getenv("TMPDIR");
        path = std::string(dir && *dir ? dir : "/tmp") + "/lumigraph_fuzz_XXXXXX" + suffix;
        fd = ::mkstemps(path.data(), int(std::strlen(suffix)));
        if (fd < 0) {
            std::perror("fuzz: cannot make a scratch file");
            std::abort();
        }
    }
    ~ScratchFile() {
        ::close(fd);
        ::unlink(path.c_str());
    }
};

} // namespace

const std::string& write_scratch_file(const std::uint8_t* data, std::size_t size, const char* suffix) {
    static ScratchFile file(suffix);
    if (::ftruncate(file.fd, 0) != 0 || (size > 0 && ::pwrite(file.fd, data, size, 0) != ssize_t(size))) {
        std::perror("fuzz: cannot write the scratch file");
        std::abort();
    }
    return file.path;
}

} // namespace lumigraph::fuzz
