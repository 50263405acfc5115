// SPDX-License-Identifier: MIT
// Kill tests: Ctrl-C (SIGINT) and SIGKILL in the middle of each writing command (synth, truth, render,
// import, and sequences) leave the earlier output intact, no half-written file at the destination, and (after
// SIGINT) no temporary file; SIGINT exits 130 and says so.
#include "support/cli_run.h"
#include "support/temp_folder.h"

#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/image.h"
#include "lumigraph/io/png_file.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

extern char** environ;

using namespace lumigraph;
using namespace lumigraph::test;
namespace fs = std::filesystem;

namespace {

struct Outcome {
    bool signalled = false;
    int code = -1; ///< exit code, or the signal number if signalled
    std::string output;
};

/// Runs the CLI with `args`; `when(pid)` returns once the signal is due (false: give up), then `signal` is sent
/// and `after()` runs. Waits and returns how the process ended and what it printed.
template <class When, class After>
Outcome run_and_signal_when(const std::vector<std::string>& args, int signal, When when, After after) {
    const TempFolder logs;
    const fs::path log = logs / "cli.log";
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    std::vector<std::string> argv_s{LUMIGRAPH_CLI};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    EXPECT_EQ(posix_spawn(&pid, LUMIGRAPH_CLI, &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    EXPECT_TRUE(when(pid)) << "the moment to signal never came";
    ::kill(pid, signal);
    after();
    int status = 0;
    ::waitpid(pid, &status, 0);
    Outcome o;
    o.signalled = WIFSIGNALED(status);
    o.code = o.signalled ? WTERMSIG(status) : WEXITSTATUS(status);
    std::ifstream in(log);
    o.output.assign(std::istreambuf_iterator<char>(in), {});
    return o;
}

/// Whether process `pid` has a handler for SIGINT (its SigCgt mask in /proc): the CLI installs it first thing,
/// so this says the process is up, however slowly a sanitizer or a loaded machine starts it.
bool catches_sigint(pid_t pid) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (SIGINT - 1)) & 1;
    return false;
}

/// The same, `signal` `delay` after the process has started (caught SIGINT; up to 60 s).
Outcome run_and_signal(const std::vector<std::string>& args, int signal, std::chrono::milliseconds delay) {
    return run_and_signal_when(
        args, signal,
        [&](pid_t pid) {
            bool up = false;
            for (int i = 0; i < 6000 && !(up = catches_sigint(pid)); ++i)
                std::this_thread::sleep_for(std::chrono::milliseconds(10));
            std::this_thread::sleep_for(delay);
            return up;
        },
        [] {});
}

int temporaries_in(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".lumigraph-tmp.") != std::string::npos) ++n;
    return n;
}

/// The test's folder, `dir` for short.
struct Folder {
    TempFolder folder;
    fs::path dir = folder.path();
};

// Long enough (several seconds) that the signal lands mid-run.
const std::vector<std::string> slow_synth = {"synth", "--scene", "fruit", "--st", "32x32", "--uv", "256x256", "-o"};

} // namespace

TEST(Interrupt, CtrlCStopsSynthCleanlyAndKeepsTheEarlierFile) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    const fs::path out = f.dir / "fruit.h5";
    write_text_atomically(out.string(), "earlier contents");
    auto args = slow_synth;
    args.push_back(out.string());
    const Outcome o = run_and_signal(args, SIGINT, std::chrono::milliseconds(700));
    EXPECT_FALSE(o.signalled) << o.output;
    EXPECT_EQ(o.code, 130) << o.output;
    EXPECT_NE(o.output.find("lumigraph: interrupted: synthesis stopped after"), std::string::npos) << o.output;
    EXPECT_EQ(read_bytes(out), "earlier contents");
    EXPECT_EQ(temporaries_in(f.dir), 0);
}

TEST(Interrupt, SigkillMidWriteLeavesTheEarlierFileAndTheNextWriteSweepsTheTemporary) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    const fs::path out = f.dir / "fruit.h5";
    write_text_atomically(out.string(), "earlier contents");
    auto args = slow_synth;
    args.push_back(out.string());
    const Outcome o = run_and_signal(args, SIGKILL, std::chrono::milliseconds(700));
    EXPECT_TRUE(o.signalled);
    EXPECT_EQ(read_bytes(out), "earlier contents");
    // The killed writer may have left its temporary; a later complete write of the same file removes it.
    const CliResult r = run_cli("synth --scene plane --st 2x2 --uv 4x4 -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(temporaries_in(f.dir), 0);
    EXPECT_NE(read_bytes(out), "earlier contents");
}

TEST(Interrupt, CtrlCStopsASequenceBetweenFrames) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    const fs::path path = f.dir / "orbit.json";
    ASSERT_EQ(run_cli("path orbit --frames 400 --size 256x256 -o " + path.string()).exit_code, 0);
    const Outcome o =
        run_and_signal({"truth", "--scene", "fruit", "--path", path.string(), "-o", (f.dir / "frames").string()},
                       SIGINT, std::chrono::milliseconds(700));
    EXPECT_EQ(o.code, 130) << o.output;
    // Between frames or inside one (tracing stops at the next row): either way the frames before it are
    // written.
    EXPECT_TRUE(o.output.find("interrupted: stopped before frame") != std::string::npos ||
                o.output.find("interrupted: stopped in frame") != std::string::npos)
        << o.output;
    // Every frame on disk is complete: each one reads back as a PNG of the right size.
    int frames = 0;
    for (const auto& e : fs::directory_iterator(f.dir / "frames")) {
        EXPECT_EQ(e.path().filename().string().find(".lumigraph-tmp."), std::string::npos) << e.path();
        EXPECT_EQ(run_cli("compare " + e.path().string() + " " + e.path().string()).exit_code, 0) << e.path();
        ++frames;
    }
    EXPECT_LT(frames, 400);
}

TEST(Interrupt, CtrlCStopsASingleTruthFrameAndWritesNothing) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    const fs::path out = f.dir / "truth.png";
    write_text_atomically(out.string(), "earlier contents");
    // About two seconds of tracing on two cores: the signal lands mid-frame.
    const Outcome o = run_and_signal({"truth", "--scene", "fruit", "--eye", "0,0,3", "--look-at", "0,0,0", "--fov",
                                      "40", "--size", "3000x3000", "-o", out.string()},
                                     SIGINT, std::chrono::milliseconds(400));
    EXPECT_EQ(o.code, 130) << o.output;
    EXPECT_NE(o.output.find("interrupted: tracing of a 3000x3000 frame stopped; nothing written"), std::string::npos)
        << o.output;
    EXPECT_EQ(read_bytes(out), "earlier contents");
    EXPECT_EQ(temporaries_in(f.dir), 0);
}

TEST(Interrupt, SigkillWhileARenderIsWrittenKeepsTheEarlierImage) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    const fs::path lf = f.dir / "plane.h5", out = f.dir / "render.png";
    ASSERT_EQ(run_cli("synth --scene plane --st 4x4 --uv 64x64 -o " + lf.string()).exit_code, 0);
    write_text_atomically(out.string(), "earlier contents");
    // A 36-Mpixel frame: rendered in a fraction of a second, then seconds of PNG encoding, where the kill
    // lands.
    const Outcome o = run_and_signal({"render", lf.string(), "--method", "rt", "--eye", "0,0,3", "--look-at", "0,0,0",
                                      "--fov", "40", "--size", "6000x6000", "-o", out.string()},
                                     SIGKILL, std::chrono::milliseconds(1200));
    EXPECT_TRUE(o.signalled) << o.output;
    EXPECT_EQ(read_bytes(out), "earlier contents");
    const CliResult r = run_cli("render " + lf.string() +
                                " --method rt --eye 0,0,3 --look-at 0,0,0 --fov 40 --size 64x64 -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(temporaries_in(f.dir), 0) << "the next write sweeps what the killed one left";
    EXPECT_NE(read_bytes(out), "earlier contents");
}

namespace {

/// An HCI-layout folder of 3x3 views, 16x16 pixels, whose view 4 is a named pipe: the importer blocks on it until the
/// test has opened its writing end, which tells the test that the import is under way.
fs::path hci_folder(const fs::path& root) {
    const fs::path dir = root / "hci";
    fs::create_directories(dir);
    std::ofstream(dir / "parameters.cfg")
        << "[intrinsics]\nfocal_length_mm = 100.0\nimage_resolution_x_px = 16\nimage_resolution_y_px = 16\n"
           "sensor_size_mm = 35.0\n\n[extrinsics]\nnum_cams_x = 3\nnum_cams_y = 3\nbaseline_mm = 30.0\n"
           "focus_distance_m = 8.3\n";
    Image img(16, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) img.at(x, y) = {std::uint8_t(16 * x), std::uint8_t(16 * y), 128, 255};
    for (int c = 0; c < 9; ++c) write_png((dir / ("input_Cam00" + std::to_string(c) + ".png")).string(), img);
    return dir;
}

/// A write lease on a file: a process that opens it blocks in open() until release() (or the kernel's
/// lease-break-time, 45 s by default). It holds an import in the middle without a FIFO, which inputs refuse.
class Lease {
  public:
    explicit Lease(const fs::path& file) : m_fd(::open(file.c_str(), O_RDONLY)) {
        std::signal(SIGIO, SIG_IGN); // a lease break is announced with SIGIO, which would end this test
        EXPECT_EQ(::fcntl(m_fd, F_SETLEASE, F_WRLCK), 0) << file << ": " << std::strerror(errno);
    }
    ~Lease() { release(); }
    /// Waits (up to 20 s) until another process is blocked opening the file.
    bool wait_for_opener() const {
        for (int i = 0; i < 2000; ++i) {
            if (::fcntl(m_fd, F_GETLEASE) != F_WRLCK) return true;
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
        return false;
    }
    void release() {
        if (m_fd < 0) return;
        ::fcntl(m_fd, F_SETLEASE, F_UNLCK);
        ::close(m_fd);
        m_fd = -1;
    }

  private:
    int m_fd;
};

} // namespace

TEST(Interrupt, CtrlCStopsAnImportCleanlyAndSigkillKeepsTheEarlierFile) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    const fs::path dir = hci_folder(f.dir), held = dir / "input_Cam004.png", out = f.dir / "imported.h5";
    for (int signal : {SIGINT, SIGKILL}) {
        write_text_atomically(out.string(), "earlier contents");
        Lease lease(held);
        const Outcome o = run_and_signal_when(
            {"import", dir.string(), "-o", out.string(), "--threads", "1"}, signal,
            [&](pid_t) { return lease.wait_for_opener(); },
            [&] {
                // Give the signal time to land, then let the blocked open go on.
                std::this_thread::sleep_for(std::chrono::milliseconds(100));
                lease.release();
            });
        if (signal == SIGINT) {
            EXPECT_EQ(o.code, 130) << o.output;
            EXPECT_NE(o.output.find("interrupted: import stopped after"), std::string::npos) << o.output;
            EXPECT_NE(o.output.find("nothing written"), std::string::npos) << o.output;
        } else {
            EXPECT_TRUE(o.signalled) << o.output;
        }
        EXPECT_EQ(read_bytes(out), "earlier contents");
        EXPECT_EQ(temporaries_in(f.dir), 0);
    }
}
