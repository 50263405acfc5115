// SPDX-License-Identifier: MIT
// Kill tests: Ctrl-C (SIGINT) and SIGKILL in the middle of each writing command leave the earlier output intact,
// no half-written file at the destination, and (after SIGINT) no temporary file; SIGINT exits 130 and says so.
#include "cli_run.h"

#include "lumigraph/core/atomic_file.h"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <thread>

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

/// Runs the CLI with `args`, sends `signal` after `delay`, waits, returns how it ended and what it printed.
Outcome run_and_signal(const std::vector<std::string>& args, int signal, std::chrono::milliseconds delay) {
    const fs::path log = fs::temp_directory_path() / ("lumigraph_interrupt_" + std::to_string(::getpid()) + ".log");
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
    std::this_thread::sleep_for(delay);
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    Outcome o;
    o.signalled = WIFSIGNALED(status);
    o.code = o.signalled ? WTERMSIG(status) : WEXITSTATUS(status);
    std::ifstream in(log);
    o.output.assign(std::istreambuf_iterator<char>(in), {});
    fs::remove(log);
    return o;
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

int temporaries_in(const fs::path& dir) {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp.") != std::string::npos) ++n;
    return n;
}

struct Folder {
    fs::path dir = fs::temp_directory_path() / ("lumigraph_interrupt_test_" + std::to_string(::getpid()));
    Folder() {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Folder() { fs::remove_all(dir); }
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
    EXPECT_EQ(slurp(out), "earlier contents");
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
    EXPECT_EQ(slurp(out), "earlier contents");
    // The killed writer may have left its temporary; a later complete write of the same file removes it.
    const CliResult r = run_cli("synth --scene plane --st 2x2 --uv 4x4 -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(temporaries_in(f.dir), 0);
    EXPECT_NE(slurp(out), "earlier contents");
}

TEST(Interrupt, CtrlCStopsASequenceBetweenFrames) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    const fs::path path = f.dir / "orbit.json";
    ASSERT_EQ(run_cli("path orbit --frames 400 --size 256x256 -o " + path.string()).exit_code, 0);
    const Outcome o = run_and_signal({"truth", "--scene", "fruit", "--path", path.string(), "-o", (f.dir / "frames").string()},
                                     SIGINT, std::chrono::milliseconds(700));
    EXPECT_EQ(o.code, 130) << o.output;
    EXPECT_NE(o.output.find("interrupted: stopped before frame"), std::string::npos) << o.output;
    // Every frame on disk is complete: each one reads back as a PNG of the right size.
    int frames = 0;
    for (const auto& e : fs::directory_iterator(f.dir / "frames")) {
        EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
        EXPECT_EQ(run_cli("compare " + e.path().string() + " " + e.path().string()).exit_code, 0) << e.path();
        ++frames;
    }
    EXPECT_LT(frames, 400);
}
