// SPDX-License-Identifier: MIT
// Measures the forked metadata check (check_container_in_child) on given containers beside its time limit, to
// size that limit. Usage: check_time [--write DIR] [--heap-mib N] [--runs N] FILE...
// --write DIR first writes sound contiguous containers of 1, 16 and 256 MiB there (rechunk them with h5repack
// for the chunked case); --heap-mib makes the caller big, since fork's cost grows with it.
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/container_isolation.h"
#include "lumigraph/io/hdf5_handle.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

using namespace lumigraph;
namespace fs = std::filesystem;

namespace {

void write_sound(const fs::path& dir) {
    fs::create_directories(dir);
    for (const int n : {8, 16, 32}) { // nodes n x n of (8n)^2 samples: 1, 16, 256 MiB
        Slab slab = Slab::allocate(benchmark_slab_geometry(n, n, 8 * n, 8 * n));
        auto* bytes = reinterpret_cast<std::uint8_t*>(slab.mutable_node_image(0, 0));
        for (std::size_t b = 0; b < slab.geometry().sample_bytes(); ++b) bytes[b] = std::uint8_t(b * 37);
        std::vector<Slab> slabs;
        slabs.push_back(std::move(slab));
        const fs::path path = dir / ("sound_" + std::to_string(n) + ".h5");
        write_light_field(path.string(), LightField(std::move(slabs)));
        std::printf("wrote %s\n", path.c_str());
    }
}

} // namespace

int main(int argc, char** argv) {
    int runs = 21;
    long limit_ms = 0;
    std::vector<char> heap;
    std::vector<std::string> files;
    try {
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (a == "--write" && i + 1 < argc)
                write_sound(argv[++i]);
            else if (a == "--runs" && i + 1 < argc)
                runs = std::max(1, std::atoi(argv[++i]));
            else if (a == "--limit-ms" && i + 1 < argc)
                limit_ms = std::atol(argv[++i]);
            else if (a == "--heap-mib" && i + 1 < argc) {
                heap.assign(std::size_t(std::atol(argv[++i])) << 20,
                            1); // resident: fork copies its page tables
            } else
                files.push_back(a);
        }
    } catch (const Error& e) {
        std::fprintf(stderr, "check_time: %s\n", e.what());
        return 1;
    }
    const detail::Hdf5Lock lock;
    for (const std::string& f : files) {
        std::vector<double> ms;
        detail::IsolatedResult r;
        int hung = 0;
        for (int i = 0; i < runs; ++i) {
            const auto start = std::chrono::steady_clock::now();
            r = limit_ms > 0 ? detail::check_container_in_child(f, std::chrono::milliseconds(limit_ms))
                             : detail::check_container_in_child(f);
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
            hung += r.outcome == detail::IsolatedOutcome::hung;
        }
        std::sort(ms.begin(), ms.end());
        const auto bytes = fs::file_size(f);
        std::printf("%s: %ju bytes, limit %lld ms, check median %.1f ms, max %.1f ms (%d runs, heap %zu MiB), "
                    "%d hung, last: %d %s\n",
                    f.c_str(), bytes,
                    limit_ms > 0 ? limit_ms : (long long)detail::container_check_time_limit(bytes).count(),
                    ms[ms.size() / 2], ms.back(), runs, heap.size() >> 20, hung, int(r.outcome), r.message.c_str());
    }
    return 0;
}
