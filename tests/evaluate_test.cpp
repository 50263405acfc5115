// SPDX-License-Identifier: MIT
// Held-out views of the real data sets: reconstruction beats the nearest kept view; the CLI's JSON report.
#include "support/cli_run.h"

#include "lumigraph/analysis/held_out_evaluation.h"
#include "lumigraph/io/import/light_field_import.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace lumigraph;
namespace fs = std::filesystem;

namespace {

const fs::path shared_data = LUMIGRAPH_SHARED_DATA;

void expect_gain(const std::string& name, double min_gain_db) {
    if (!fs::is_directory(shared_data / name)) GTEST_SKIP() << (shared_data / name) << " is absent";
    WorkerPool pool(2);
    const auto imported = import_light_field((shared_data / name).string(), {}, pool);
    for (Basis basis : {Basis::bilinear, Basis::cubic}) {
        const HeldOutReport r = evaluate_held_out(imported.light_field, "rt", basis, pool);
        const SlabGeometry& g = imported.light_field.slab(0).geometry();
        EXPECT_EQ(r.views.size(), std::size_t(g.ns * g.nt - r.kept_ns * r.kept_nt));
        std::printf("%s %s: mean PSNR %.2f dB (worst %.2f), SSIM %.4f; nearest kept view %.2f dB, SSIM %.4f\n",
                    name.c_str(), basis_name(basis), r.mean_psnr, r.worst_psnr, r.mean_ssim, r.baseline_mean_psnr,
                    r.baseline_mean_ssim);
        EXPECT_GT(r.mean_psnr, r.baseline_mean_psnr + min_gain_db) << basis_name(basis);
        EXPECT_GT(r.worst_psnr, r.baseline_worst_psnr) << basis_name(basis);
        EXPECT_GT(r.mean_ssim, r.baseline_mean_ssim) << basis_name(basis);
    }
}

} // namespace

TEST(HeldOutEvaluation, EvenNodeGridHasTwiceTheSpacing) {
    SlabGeometry g = benchmark_slab_geometry(5, 3, 2, 2);
    Slab full = Slab::allocate(g);
    full.mutable_node_image(4, 2)[0] = {9, 9, 9, 9};
    std::vector<Slab> slabs;
    slabs.push_back(std::move(full));
    const LightField kept = even_node_light_field(LightField(std::move(slabs)));
    const SlabGeometry& k = kept.slab(0).geometry();
    EXPECT_EQ(k.ns, 3);
    EXPECT_EQ(k.nt, 2);
    EXPECT_EQ(k.st, g.st);
    EXPECT_EQ(kept.slab(0).node_image(2, 1)[0], (Rgba8{9, 9, 9, 9}));
}

TEST(HeldOutEvaluation, LegoKnightsReconstructionBeatsTheNearestKeptView) {
    expect_gain("lego-knights-17x17", 2.0);
}

TEST(HeldOutEvaluation, HciBackgammonReconstructionBeatsTheNearestKeptView) {
    expect_gain("hci-backgammon-9x9", 2.0);
}

TEST(HeldOutEvaluation, CliReportsJsonWithOneEntryPerHeldOutView) {
    LUMIGRAPH_REQUIRE_CLI();
    if (!fs::is_directory(shared_data / "lego-knights-17x17")) GTEST_SKIP() << "lego-knights-17x17 is absent";
    const auto r = test::run_cli("evaluate '" + (shared_data / "lego-knights-17x17").string() +
                                 "' --hold-out odd --method rt --basis bilinear --json");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    for (const char* key : {"mean_psnr", "worst_psnr", "mean_ssim", "baseline_mean_psnr", "views"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_EQ(j["views"].size(), 17u * 17u - 9u * 9u);
    EXPECT_GT(j["mean_psnr"].get<double>(), j["baseline_mean_psnr"].get<double>());
    const auto bad = test::run_cli("evaluate '" + (shared_data / "lego-knights-17x17").string() + "' --method nope");
    EXPECT_EQ(bad.exit_code, 1);
    EXPECT_NE(bad.output.find("nope"), std::string::npos) << bad.output;
}
