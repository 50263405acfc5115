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

// Sanitizer settings for every fuzzer: HDF5 (not instrumented) gets NULL for absurd sizes, as glibc's malloc
// gives it outside the fuzzer; a small quarantine keeps the resident set small, which keeps fork() (the
// container check) cheap.
extern "C" const char* __asan_default_options() {
    return "allocator_may_return_null=1:quarantine_size_mb=16";
}

// HDF5 1.10 leaks a few bytes when H5Fopen fails on a damaged object header (malloc from H5FL_blk_malloc
// under H5C_protect, H5F_open): its bug, not ours, and in read_light_field it happens in the checking child,
// which ends with _exit. HDF5 has no frame pointers, so the fast unwinder sees only the innermost libhdf5
// frame: the suppression has to name the library. Identifiers we forget to close are caught by
// container_fuzzer's identifier count instead.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libhdf5_serial.so\n";
}
