// SPDX-License-Identifier: MIT
// Determinism: the same command gives the same bytes on every run and every thread count, for every writing
// command and every method.
#include "support/cli_run.h"
#include "support/gl.h"
#include "support/temp_folder.h"

#include "lumigraph/lightfield/basis.h"
#include "lumigraph/render/renderer_registry.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace lumigraph;
using namespace lumigraph::test;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> method_names() {
    std::vector<std::string> names;
    for (const MethodSpec& m : renderer_methods()) names.push_back(m.name);
    return names;
}

class EveryMethod : public testing::TestWithParam<std::string> {};

} // namespace

TEST(Determinism, SynthesisGivesTheSameFileForAnyThreadCountAndRun) {
    LUMIGRAPH_REQUIRE_CLI();
    TempFolder f;
    const std::string args = "synth --scene depth --st 5x4 --uv 24x20 --slabs 2";
    ASSERT_EQ(run_cli(args + " --threads 1 -o " + f.file("a.h5")).exit_code, 0);
    ASSERT_EQ(run_cli(args + " --threads 2 -o " + f.file("b.h5")).exit_code, 0);
    ASSERT_EQ(run_cli(args + " --threads 3 -o " + f.file("c.h5")).exit_code, 0);
    EXPECT_EQ(read_bytes(f.file("a.h5")), read_bytes(f.file("b.h5")));
    EXPECT_EQ(read_bytes(f.file("a.h5")), read_bytes(f.file("c.h5")));
}

// One case per method of this build: a method without what it needs here (gl without EGL) skips with the
// reason.
TEST_P(EveryMethod, RendersTheSameBytesForAnyThreadCount) {
    LUMIGRAPH_REQUIRE_CLI();
    const std::string m = GetParam();
    if (m == "gl") LUMIGRAPH_SKIP_WITHOUT_GL();
    TempFolder f;
    ASSERT_EQ(run_cli("synth --scene fruit --st 6x6 --uv 32x32 -o " + f.file("lf.h5")).exit_code, 0);
    const std::string cam = " --eye 0.3,-0.2,2.8 --look-at 0,0,0 --up 0.2,1,0 --size 61x47";
    for (Basis b : all_bases) {
        const std::string basis = basis_name(b);
        const std::string base = "render " + f.file("lf.h5") + " --method " + m + " --basis " + basis + cam;
        ASSERT_EQ(run_cli(base + " --threads 1 -o " + f.file("one.png")).exit_code, 0) << m;
        ASSERT_EQ(run_cli(base + " --threads 2 -o " + f.file("two.png")).exit_code, 0) << m;
        ASSERT_EQ(run_cli(base + " --threads 2 -o " + f.file("again.png")).exit_code, 0) << m;
        EXPECT_EQ(read_bytes(f.file("one.png")), read_bytes(f.file("two.png"))) << m << " " << basis;
        EXPECT_EQ(read_bytes(f.file("two.png")), read_bytes(f.file("again.png"))) << m << " " << basis;
    }
}

INSTANTIATE_TEST_SUITE_P(Determinism, EveryMethod, testing::ValuesIn(method_names()),
                         [](const testing::TestParamInfo<std::string>& p) { return p.param; });

TEST(Determinism, ImportGivesTheSameFileForAnyThreadCount) {
    LUMIGRAPH_REQUIRE_CLI();
    const fs::path lego = fs::path(LUMIGRAPH_SHARED_DATA) / "lego-knights-17x17";
    if (!fs::exists(lego)) GTEST_SKIP() << "no shared data at " << lego;
    TempFolder f;
    ASSERT_EQ(run_cli("import " + lego.string() + " --threads 1 -o " + f.file("a.h5")).exit_code, 0);
    ASSERT_EQ(run_cli("import " + lego.string() + " --threads 2 -o " + f.file("b.h5")).exit_code, 0);
    EXPECT_EQ(read_bytes(f.file("a.h5")), read_bytes(f.file("b.h5")));
}

TEST(Determinism, TruthAndPathsAreTheSameEveryRun) {
    LUMIGRAPH_REQUIRE_CLI();
    TempFolder f;
    for (const char* name : {"p1.json", "p2.json"})
        ASSERT_EQ(run_cli(std::string("path wobble --frames 7 -o ") + f.file(name)).exit_code, 0);
    EXPECT_EQ(read_bytes(f.file("p1.json")), read_bytes(f.file("p2.json")));
    const std::string cam = " --eye 0.3,-0.2,2.8 --look-at 0,0,0 --size 40x30";
    ASSERT_EQ(run_cli("truth --scene fruit --threads 1" + cam + " -o " + f.file("t1.png")).exit_code, 0);
    ASSERT_EQ(run_cli("truth --scene fruit --threads 2" + cam + " -o " + f.file("t2.png")).exit_code, 0);
    EXPECT_EQ(read_bytes(f.file("t1.png")), read_bytes(f.file("t2.png")));
}
