// SPDX-License-Identifier: MIT
// `mpirun -np N lumigraph render ... --distributed`: 1 to 4 ranks give images bit-identical to the single-process
// render for rt, sw and gl and every basis, paths included (frame n composited while frame n + 1 renders); a light
// field larger than a per-rank --memory-limit renders across ranks; a bad file on one rank ends every rank with one
// line naming that rank. Skipped, with the reason, where the build has no MPI or no mpirun.
#include "support/cli_run.h"
#include "support/gl.h"
#include "support/temp_folder.h"

#include "lumigraph/io/png_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

using namespace lumigraph;
using namespace lumigraph::test;
namespace fs = std::filesystem;

namespace {

#ifndef LUMIGRAPH_MPIEXEC
#define LUMIGRAPH_MPIEXEC ""
#endif

#define LUMIGRAPH_SKIP_WITHOUT_MPI()                                                                                   \
    do {                                                                                                               \
        if (const std::string why = mpi_missing(); !why.empty()) GTEST_SKIP() << why;                                  \
    } while (0)

std::string mpi_missing() {
#ifndef LUMIGRAPH_WITH_MPI
    return "built without MPI (LUMIGRAPH_WITH_MPI off or no MPI found; Debian: libopenmpi-dev openmpi-bin)";
#else
    if (std::string(LUMIGRAPH_MPIEXEC).empty() || !fs::exists(LUMIGRAPH_MPIEXEC))
        return "no mpirun found at configure time";
    return "";
#endif
}

/// mpirun for `ranks` local ranks; as root (CI) OpenMPI needs to be told it may, and shared memory is all it needs.
std::string mpirun(int ranks) {
    return std::string("env OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl=self,vader '") +
           LUMIGRAPH_MPIEXEC + "' --oversubscribe --bind-to none -np " + std::to_string(ranks) + " ";
}

struct Fixture {
    TempFolder folder;
    fs::path dir = folder.path();
    fs::path lf = dir / "fruit.h5";
    fs::path box = dir / "box.h5";
    fs::path path = dir / "wobble.json";
    Fixture() {
        CliResult r = run_cli("synth --scene fruit --st 6x5 --uv 24x24 --threads 2 -o " + lf.string());
        EXPECT_EQ(r.exit_code, 0) << r.output;
        r = run_cli("synth --scene fruit --slabs 2 --st 4x4 --uv 16x16 --threads 2 -o " + box.string());
        EXPECT_EQ(r.exit_code, 0) << r.output;
        r = run_cli("path wobble --frames 2 --size 40x32 --light-field " + lf.string() + " -o " + path.string());
        EXPECT_EQ(r.exit_code, 0) << r.output;
    }
};

bool same_pixels(const fs::path& a, const fs::path& b) {
    const Image x = read_png(a.string()), y = read_png(b.string());
    return x.width() == y.width() && x.height() == y.height() &&
           std::equal(x.data(), x.data() + std::size_t(x.width()) * x.height(), y.data(),
                      [](Rgba8 p, Rgba8 q) { return pack_rgba(p) == pack_rgba(q); });
}

/// Renders `args` (a camera path into a folder) once alone and once on each rank count; every frame must match.
/// `distributed_args` go to the distributed renders only.
void expect_bit_identical(const Fixture& f, const fs::path& file, const std::string& args,
                          const std::vector<int>& rank_counts, const std::string& distributed_args = "") {
    const fs::path single = f.dir / "single";
    fs::remove_all(single);
    CliResult r = run_cli("render " + file.string() + " " + args + " --threads 1 --path " + f.path.string() + " -o " +
                          single.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const int ranks : rank_counts) {
        const fs::path out = f.dir / ("ranks" + std::to_string(ranks));
        fs::remove_all(out);
        r = run_cli("render " + file.string() + " " + args + " --threads 1 --distributed " + distributed_args +
                        " --path " + f.path.string() + " -o " + out.string(),
                    "timeout 120 " + mpirun(ranks));
        ASSERT_EQ(r.exit_code, 0) << args << " on " << ranks << " ranks: " << r.output;
        EXPECT_NE(r.output.find("on " + std::to_string(ranks) + " ranks"), std::string::npos) << r.output;
        for (const char* frame : {"frame_0000.png", "frame_0001.png"})
            EXPECT_TRUE(same_pixels(single / frame, out / frame)) << args << " on " << ranks << " ranks, " << frame;
    }
}

/// Every basis and every rank count 1..4 once (an mpirun costs about a second here; node_share_test checks every
/// basis on every share count in one process).
void expect_each_basis_on_its_rank_count(const Fixture& f, const std::string& method) {
    int ranks = 1;
    for (const char* basis : {"constant", "linear", "bilinear", "cubic"})
        expect_bit_identical(f, f.lf, method + " --basis " + basis, {ranks++});
}

} // namespace

TEST(DistributedRender, RtOneToFourRanksAreBitIdentical) {
    LUMIGRAPH_SKIP_WITHOUT_MPI();
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    expect_each_basis_on_its_rank_count(f, "--method rt");
    expect_bit_identical(f, f.box, "--method rt --basis bilinear", {3});
}

TEST(DistributedRender, SwOneToFourRanksAreBitIdentical) {
    LUMIGRAPH_SKIP_WITHOUT_MPI();
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    expect_each_basis_on_its_rank_count(f, "--method sw");
    expect_bit_identical(f, f.box, "--method sw --basis cubic", {2});
}

TEST(DistributedRender, GlOneToFourRanksAreBitIdentical) {
    LUMIGRAPH_SKIP_WITHOUT_MPI();
    LUMIGRAPH_SKIP_WITHOUT_GL();
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    expect_each_basis_on_its_rank_count(f, "--method gl --pipes 2");
}

TEST(DistributedRender, MoreRanksThanFilmRowsStillAddUp) {
    // 4 ranks, 3 rows: one rank's band is empty, the others' one row each (rt's sums are the film's; sw's intermediate
    // has its own rows, more of them).
    const Fixture f;
    for (const char* method : {"rt", "sw"}) {
        const std::string view = std::string(" --method ") + method + " --size 24x3 --eye 0.2,0.1,3 --look-at 0,0,0";
        const fs::path single = f.dir / "single.png", ranks = f.dir / "ranks.png";
        CliResult r = run_cli("render " + f.lf.string() + view + " --threads 1 -o " + single.string());
        ASSERT_EQ(r.exit_code, 0) << r.output;
        r = run_cli("render " + f.lf.string() + view + " --threads 1 --distributed -o " + ranks.string(),
                    "timeout 120 " + mpirun(4));
        ASSERT_EQ(r.exit_code, 0) << method << ": " << r.output;
        EXPECT_TRUE(same_pixels(single, ranks)) << method;
    }
}

TEST(DistributedRender, BadFileOnOneRankEndsEveryRankWithOneLine) {
    LUMIGRAPH_SKIP_WITHOUT_MPI();
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    const fs::path bad = f.dir / "bad.h5";
    std::ofstream(bad) << "not an HDF5 file";
    const fs::path out = f.dir / "view.png";
    // Rank 1 is given the bad file, the others the good one.
    const std::string script = "f=" + f.lf.string() + "; [ \"$OMPI_COMM_WORLD_RANK\" = 1 ] && f=" + bad.string() +
                               "; exec '" + LUMIGRAPH_CLI + "' render \"$f\" --distributed --size 32x32 --eye 0,0,3 " +
                               "--look-at 0,0,0 -o " + out.string();
    std::ofstream(f.dir / "rank.sh") << script << "\n";
    const CliResult r = run_command("timeout 120 " + mpirun(3) + "sh " + (f.dir / "rank.sh").string() + " 2>&1");
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.exit_code, 124) << "timed out: a rank hung\n" << r.output; // timeout's code
    const std::string line = "lumigraph: rank 1: " + bad.string();
    EXPECT_NE(r.output.find(line), std::string::npos) << r.output;
    std::size_t lines = 0;
    for (std::size_t at = r.output.find("lumigraph:"); at != std::string::npos;
         at = r.output.find("lumigraph:", at + 1))
        ++lines;
    EXPECT_EQ(lines, 1u) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(DistributedRender, LightFieldAboveTheMemoryLimitRendersAcrossRanks) {
    LUMIGRAPH_SKIP_WITHOUT_MPI();
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    // 6x5 node images of 24x24 samples: 69120 bytes. A limit of 32 KiB: one process (or 2 ranks, 15 images and
    // the zero image each) cannot hold it, 4 ranks (8 images and the zero image at most) can.
    const std::string limit = " --memory-limit 32K";
    const fs::path out = f.dir / "one.png";
    CliResult r =
        run_cli("render " + f.lf.string() + limit + " --size 32x32 --eye 0,0,3 --look-at 0,0,0 -o " + out.string());
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("lumigraph: " + f.lf.string() +
                            ": the light field's samples need 69120 bytes, more than the memory limit of "
                            "32768 bytes"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out));
    r = run_cli("render " + f.lf.string() + limit + " --distributed --size 32x32 --eye 0,0,3 --look-at 0,0,0 -o " +
                    out.string(),
                "timeout 120 " + mpirun(2));
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("lumigraph: rank 0: " + f.lf.string() + ": this share needs 36864 bytes"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out));
    // The single process renders it without the limit; the ranks under it, bit for bit the same.
    expect_bit_identical(f, f.lf, "--method rt --basis bilinear", {4}, limit);
}

TEST(DistributedRender, BenchMpiReportsEveryPartOfAFrame) {
    LUMIGRAPH_SKIP_WITHOUT_MPI();
    LUMIGRAPH_REQUIRE_CLI();
    Fixture f;
    const CliResult r = run_cli("bench mpi --light-field " + f.lf.string() + " --size 32 --frames 3 --threads 1",
                                "timeout 120 " + mpirun(2));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    for (const char* part :
         {"rt bilinear 32^2 on 2 ranks x 1 thread: ", "render ", "composite ", "gather ", "rank 0 holds ",
          "compositing alone, 1024^2 rt sums (8 MB and 1 MB of coverage, 8 MB reduced) across 2 ranks"})
        EXPECT_NE(r.output.find(part), std::string::npos) << part << " missing in:\n" << r.output;
}

TEST(DistributedRender, BenchMpiSynthesizesItsDefaultLightField) {
    LUMIGRAPH_SKIP_WITHOUT_MPI();
    LUMIGRAPH_REQUIRE_CLI();
    // Without --light-field rank 0 synthesizes the paper's plane (32x32x256x256, about 10 s here): it aborted once.
    const CliResult r = run_cli("bench mpi --size 16 --frames 1 --threads 0", "timeout 300 " + mpirun(1));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("rank 0 holds 100.0% of the samples"), std::string::npos) << r.output;
}
