// SPDX-License-Identifier: MIT
// Inputs the fuzzers found (fuzz/regressions/<target>/) and the crash isolation of the container check: every
// one must end in a lumigraph::Error or a valid result, never a crash.
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/container_isolation.h"
#include "lumigraph/io/crash_isolation.h"
#include "lumigraph/io/image_file.h"
#include "lumigraph/io/import/hci_import.h"
#include "lumigraph/io/import/stanford_import.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <thread>

namespace lumigraph {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const fs::path regressions = fs::path(LUMIGRAPH_SOURCE_DIR) / "fuzz" / "regressions";
const fs::path seeds = fs::path(LUMIGRAPH_SOURCE_DIR) / "fuzz" / "corpus";

std::vector<fs::path> files_in(const fs::path& dir) {
    std::vector<fs::path> files;
    if (fs::is_directory(dir))
        for (const auto& e : fs::directory_iterator(dir))
            if (e.is_regular_file()) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

// Runs f; returns the Error text, empty if f returned normally. Any other exception fails the test.
template <typename F> std::string error_of(F&& f) {
    try {
        f();
        return {};
    } catch (const Error& e) {
        return e.what();
    }
}

TEST(FuzzRegression, ContainersEndInAnErrorOrALightField) {
    for (const fs::path& p : files_in(regressions / "container_fuzzer")) {
        if (p.filename().string().rfind("hdf5_hang_", 0) == 0) continue; // HangsAreRefusedWithinTheSizeBound
        SCOPED_TRACE(p.string());
        const std::string info_error = error_of([&] { read_container_info(p.string()); });
        const std::string read_error = error_of([&] { read_light_field(p.string()); });
        EXPECT_EQ(info_error.empty(), read_error.empty()) << info_error << " / " << read_error;
        // Files named hdf5_crash_* make HDF5 1.10 itself crash or read out of bounds (under ASan, in the
        // fuzzer): whatever HDF5 does with them here, the reader must end in an Error.
        if (p.filename().string().rfind("hdf5_", 0) == 0) {
            EXPECT_FALSE(read_error.empty());
        }
        EXPECT_EQ(read_error.find("lumigraph bug"), std::string::npos) << read_error;
    }
}

// HDF5 1.10 loops for ever on these (hdf5_hang_*): the check's limit, set by the file's size, must be what
// ends it, with the same message, instead of the flat 30 s it used to wait.
TEST(FuzzRegression, HangsAreRefusedWithinTheSizeBound) {
    for (const fs::path& p : files_in(regressions / "container_fuzzer")) {
        if (p.filename().string().rfind("hdf5_hang_", 0) != 0) continue;
        const auto limit = detail::container_check_time_limit(fs::file_size(p));
        const std::string expected =
            p.string() + ": corrupt HDF5 metadata (the HDF5 library hung reading it: no result after " +
            fmt::format("{:.1f}", std::chrono::duration<double>(limit).count()) + " s of CPU time)";
        for (const bool info_only : {true, false}) {
            const auto start = std::chrono::steady_clock::now();
            const std::string error = error_of([&] {
                if (info_only)
                    read_container_info(p.string());
                else
                    read_light_field(p.string());
            });
            const auto took = std::chrono::steady_clock::now() - start;
            EXPECT_EQ(error, expected);
            std::printf("%s: refused in %.2f s (limit %.1f s)\n", p.filename().c_str(),
                        std::chrono::duration<double>(took).count(), std::chrono::duration<double>(limit).count());
            EXPECT_LT(took, detail::isolated_wall_limit(limit) + 2s) << "the kill did not end the wait"; // sanity
        }
    }
}

TEST(FuzzRegression, SeedContainersAreValid) {
    for (const fs::path& p : files_in(seeds / "container_fuzzer")) {
        SCOPED_TRACE(p.string());
        const LightField lf = read_light_field(p.string());
        EXPECT_GE(lf.slab_count(), 1);
        EXPECT_EQ(read_container_info(p.string()).slabs.size(), std::size_t(lf.slab_count()));
    }
}

TEST(FuzzRegression, ImagesAndCamerasEndInAnErrorOrAValue) {
    for (const fs::path& p : files_in(regressions / "image_fuzzer")) {
        SCOPED_TRACE(p.string());
        error_of([&] { read_image(p.string()); });
    }
    for (const fs::path& p : files_in(regressions / "camera_json_fuzzer")) {
        SCOPED_TRACE(p.string());
        error_of([&] { read_camera_file(p.string()); });
        error_of([&] { read_camera_path_file(p.string()); });
    }
}

TEST(FuzzRegression, ImporterMetadataEndsInAnErrorOrAValue) {
    for (const fs::path& p : files_in(regressions / "stanford_name_fuzzer")) {
        SCOPED_TRACE(p.string());
        std::ifstream in(p, std::ios::binary);
        const std::string name((std::istreambuf_iterator<char>(in)), {});
        EXPECT_NO_THROW(parse_stanford_name(name));
    }
    for (const fs::path& p : files_in(regressions / "hci_parameters_fuzzer")) {
        SCOPED_TRACE(p.string());
        error_of([&] { read_hci_parameters(p.string()); });
    }
}

// A coordinate beyond double's range used to escape as std::out_of_range from std::stod.
TEST(FuzzRegression, StanfordNameOutOfRangeIsNotAName) {
    EXPECT_FALSE(parse_stanford_name("out_16_16_-518.74122_9" + std::string(400, '0') + ".jpg"));
    EXPECT_FALSE(parse_stanford_name("out_00_00_1_2" + std::string(300, '0') + ".png")); // longer than NAME_MAX
    const auto n = parse_stanford_name("out_00_01_-382.679993_1095.175903.jpg");
    ASSERT_TRUE(n);
    EXPECT_EQ(n->col, 1);
    EXPECT_DOUBLE_EQ(n->x, 1095.175903);
}

// A few hundred bytes that claim 30000x30000 pixels used to cost 3.5 GB and 20 s before failing.
TEST(FuzzRegression, SizeBombsFailBeforeAllocating) {
    const fs::path dir = regressions / "image_fuzzer";
    const std::string png = error_of([&] { read_image((dir / "png_size_bomb_30000x30000.png").string()); });
    EXPECT_NE(png.find("cannot hold 30000x30000 pixels"), std::string::npos) << png;
    for (const char* name : {"jpeg_size_bomb_30000x30000.jpg", "jpeg_progressive_size_bomb_30000x30000.jpg"}) {
        const auto start = std::chrono::steady_clock::now();
        const std::string jpeg = error_of([&] { read_image((dir / name).string()); });
        // Refused from the header now (the decode budget), before any row is decoded.
        EXPECT_NE(jpeg.find("JPEG of 30000x30000 pixels would take"), std::string::npos) << jpeg;
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5)) << name; // was 20 s
    }
}

// ---- The isolation itself: each way a child can end
// ----------------------------------------------------------------

TEST(CrashIsolation, PassedAndFailed) {
    EXPECT_EQ(detail::run_isolated([] {}, "libhdf5", 10s).outcome, detail::IsolatedOutcome::passed);
    const detail::IsolatedResult r = detail::run_isolated([] { fail("a.h5: field: {}", 42); }, "libhdf5", 10s);
    EXPECT_EQ(r.outcome, detail::IsolatedOutcome::failed);
    EXPECT_EQ(r.message, "a.h5: field: 42");
}

TEST(CrashIsolation, CrashInOurCodeIsNotBlamedOnTheLibrary) {
    const detail::IsolatedResult r = detail::run_isolated([] { std::raise(SIGSEGV); }, "libhdf5", 10s);
    EXPECT_EQ(r.outcome, detail::IsolatedOutcome::crashed) << r.message;
    EXPECT_EQ(detail::run_isolated([] { std::abort(); }, "libhdf5", 10s).outcome, detail::IsolatedOutcome::crashed);
}

TEST(CrashIsolation, CrashInsideTheNamedLibraryIsRecognised) {
    // raise() runs inside libc: naming libc as the library must blame the crash on it.
    const detail::IsolatedResult r = detail::run_isolated([] { std::raise(SIGSEGV); }, "libc.so", 10s);
    EXPECT_EQ(r.outcome, detail::IsolatedOutcome::library_crashed) << r.message;
}

int recurse(int depth) {
    volatile char frame[1024];
    frame[0] = char(depth);
    return depth > 1 << 30 ? frame[0] : recurse(depth + 1) + frame[0];
}

TEST(CrashIsolation, StackOverflowIsClassifiedToo) {
    const detail::IsolatedResult r = detail::run_isolated([] { recurse(0); }, "libhdf5", 10s);
    EXPECT_EQ(r.outcome, detail::IsolatedOutcome::crashed) << r.message;
    EXPECT_NE(r.message.find("fatal signal outside libhdf5"), std::string::npos) << r.message;
}

// Killed by the parent at the limit (SIGKILL, so even a child that blocks SIGALRM) and reaped: no zombie.
TEST(CrashIsolation, HungChildIsKilledAndReaped) {
    for (const bool block_alarm : {false, true}) {
        const auto start = std::chrono::steady_clock::now();
        const detail::IsolatedResult r = detail::run_isolated(
            [&] {
                if (block_alarm) {
                    sigset_t alarm_only;
                    sigemptyset(&alarm_only);
                    sigaddset(&alarm_only, SIGALRM);
                    sigprocmask(SIG_BLOCK, &alarm_only, nullptr);
                }
                std::this_thread::sleep_for(30s);
            },
            "libhdf5", 300ms);
        // Sleeping uses no CPU time: the wall-clock backstop ends it.
        EXPECT_EQ(r.outcome, detail::IsolatedOutcome::hung) << r.message;
        EXPECT_EQ(r.message, "no result after 2.4 s");
        EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
        EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1); // ECHILD: no child left, dead or alive
    }
}

// The limit is CPU time: a child that computes for ever is killed once it has used it, and one that the machine
// delays past the limit without using it (a loaded machine, here a sleep) is not hung.
TEST(CrashIsolation, TheLimitIsTheChildsCpuTime) {
    const auto start = std::chrono::steady_clock::now();
    detail::IsolatedResult r = detail::run_isolated(
        [] {
            volatile std::uint64_t spin = 0;
            for (;;) spin = spin + 1;
        },
        "libhdf5", 300ms);
    EXPECT_EQ(r.outcome, detail::IsolatedOutcome::hung) << r.message;
    EXPECT_EQ(r.message, "no result after 0.3 s of CPU time");
    EXPECT_LT(std::chrono::steady_clock::now() - start, detail::isolated_wall_limit(300ms) + 2s);
    EXPECT_EQ(::waitpid(-1, nullptr, WNOHANG), -1);

    r = detail::run_isolated([] { std::this_thread::sleep_for(900ms); }, "libhdf5", 300ms);
    EXPECT_EQ(r.outcome, detail::IsolatedOutcome::passed) << r.message;
}

#if defined(__SANITIZE_ADDRESS__)
extern "C" void __asan_on_error(); // crash_isolation.cpp's: ASan calls it as a report starts

// Symbolising a report can take longer than the limit: once the child says a report started, the parent waits
// for its end (and the child's own alarm, limit + 1 s, moves too), so a bug of ours is a crash, not a hang.
TEST(CrashIsolation, SanitizerReportIsACrashNotAHang) {
    const detail::IsolatedResult r = detail::run_isolated(
        [] {
            __asan_on_error();
            std::this_thread::sleep_for(3s); // a slow report
            std::abort();
        },
        "libhdf5", 1s);
    EXPECT_EQ(r.outcome, detail::IsolatedOutcome::crashed) << r.message;
    EXPECT_EQ(r.message, "fatal signal outside libhdf5");
}
#endif

// The limit grows with the file: a base for any file plus a share per MiB.
TEST(CrashIsolation, ContainerCheckLimitGrowsWithTheFile) {
    EXPECT_EQ(detail::container_check_time_limit(0), 2000ms);
    EXPECT_EQ(detail::container_check_time_limit(12596), 2001ms);
    EXPECT_EQ(detail::container_check_time_limit(std::uint64_t(256) << 20), 2000ms + 256 * 100ms);
}

TEST(CrashIsolation, WorksWhileOtherThreadsRun) {
    std::atomic<bool> stop{false};
    std::vector<std::thread> busy;
    for (int i = 0; i < 2; ++i)
        busy.emplace_back([&] {
            while (!stop) { // malloc traffic: the child must not inherit a locked allocator
                std::vector<int> v(1000);
                v[0] = int(v.size());
            }
        });
    for (int i = 0; i < 10; ++i)
        EXPECT_TRUE(
            read_container_info((seeds / "container_fuzzer" / "small_fixed_contiguous.h5").string()).slabs.size() == 1);
    stop = true;
    for (std::thread& t : busy) t.join();
}

} // namespace
} // namespace lumigraph
