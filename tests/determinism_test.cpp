// SPDX-License-Identifier: MIT
// Determinism: the same command gives the same bytes on every run and every thread count, for every writing command
// and every method.
#include "cli_run.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace lumigraph::test;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

struct Folder {
    fs::path dir = fs::temp_directory_path() / ("lumigraph_determinism_" + std::to_string(::getpid()));
    Folder() {
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    ~Folder() { fs::remove_all(dir); }
    std::string operator/(const char* name) const { return (dir / name).string(); }
};

} // namespace

TEST(Determinism, SynthesisGivesTheSameFileForAnyThreadCountAndRun) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    const std::string args = "synth --scene depth --st 5x4 --uv 24x20 --slabs 2";
    ASSERT_EQ(run_cli(args + " --threads 1 -o " + (f / "a.h5")).exit_code, 0);
    ASSERT_EQ(run_cli(args + " --threads 2 -o " + (f / "b.h5")).exit_code, 0);
    ASSERT_EQ(run_cli(args + " --threads 3 -o " + (f / "c.h5")).exit_code, 0);
    EXPECT_EQ(slurp(f / "a.h5"), slurp(f / "b.h5"));
    EXPECT_EQ(slurp(f / "a.h5"), slurp(f / "c.h5"));
}

TEST(Determinism, EveryMethodRendersTheSameBytesForAnyThreadCount) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    ASSERT_EQ(run_cli("synth --scene fruit --st 6x6 --uv 32x32 -o " + (f / "lf.h5")).exit_code, 0);
    const std::string cam = " --eye 0.3,-0.2,2.8 --look-at 0,0,0 --up 0.2,1,0 --size 61x47";
    std::vector<std::string> methods{"rt", "sw"};
    if (run_cli("gl-info").exit_code == 0) methods.push_back("gl");
    for (const std::string& m : methods)
        for (const char* basis : {"constant", "linear", "bilinear", "cubic"}) {
            const std::string base = "render " + (f / "lf.h5") + " --method " + m + " --basis " + basis + cam;
            ASSERT_EQ(run_cli(base + " --threads 1 -o " + (f / "one.png")).exit_code, 0) << m;
            ASSERT_EQ(run_cli(base + " --threads 2 -o " + (f / "two.png")).exit_code, 0) << m;
            ASSERT_EQ(run_cli(base + " --threads 2 -o " + (f / "again.png")).exit_code, 0) << m;
            EXPECT_EQ(slurp(f / "one.png"), slurp(f / "two.png")) << m << " " << basis;
            EXPECT_EQ(slurp(f / "two.png"), slurp(f / "again.png")) << m << " " << basis;
        }
}

TEST(Determinism, ImportGivesTheSameFileForAnyThreadCount) {
    LUMIGRAPH_REQUIRE_CLI();
    const fs::path lego = fs::path(LUMIGRAPH_SHARED_DATA) / "lego-knights-17x17";
    if (!fs::exists(lego)) GTEST_SKIP() << "no shared data at " << lego;
    Folder f;
    ASSERT_EQ(run_cli("import " + lego.string() + " --threads 1 -o " + (f / "a.h5")).exit_code, 0);
    ASSERT_EQ(run_cli("import " + lego.string() + " --threads 2 -o " + (f / "b.h5")).exit_code, 0);
    EXPECT_EQ(slurp(f / "a.h5"), slurp(f / "b.h5"));
}

TEST(Determinism, TruthAndPathsAreTheSameEveryRun) {
    LUMIGRAPH_REQUIRE_CLI();
    Folder f;
    for (const char* name : {"p1.json", "p2.json"})
        ASSERT_EQ(run_cli(std::string("path wobble --frames 7 -o ") + (f / name)).exit_code, 0);
    EXPECT_EQ(slurp(f / "p1.json"), slurp(f / "p2.json"));
    const std::string cam = " --eye 0.3,-0.2,2.8 --look-at 0,0,0 --size 40x30";
    ASSERT_EQ(run_cli("truth --scene fruit --threads 1" + cam + " -o " + (f / "t1.png")).exit_code, 0);
    ASSERT_EQ(run_cli("truth --scene fruit --threads 2" + cam + " -o " + (f / "t2.png")).exit_code, 0);
    EXPECT_EQ(slurp(f / "t1.png"), slurp(f / "t2.png"));
}
