// SPDX-License-Identifier: MIT
// Importers: the real data sets' grids and geometry, the generic grid, and one clear error per malformed
// source.
#include "support/cli_run.h"
#include "support/temp_folder.h"

#include "lumigraph/io/import/hci_import.h"
#include "lumigraph/io/import/light_field_import.h"
#include "lumigraph/io/png_file.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace lumigraph;
namespace fs = std::filesystem;

namespace {

const fs::path shared_data = LUMIGRAPH_SHARED_DATA;

#define REQUIRE_DATA(name)                                                                                             \
    do {                                                                                                               \
        if (!fs::is_directory(shared_data / name))                                                                     \
            GTEST_SKIP() << "real data set " << (shared_data / name) << " is absent (see shared/data/README.md)";      \
    } while (0)

// A fresh folder `path` named after `name` (inside the test's own temporary folder), removed at the end of
// the test.
struct TempDir {
    test::TempFolder folder;
    fs::path path;
    explicit TempDir(const std::string& name) : path(folder / name) { fs::create_directories(path); }
};

Image tiny_image(int w, int h, std::uint8_t seed) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) img.at(x, y) = {std::uint8_t(seed + 10 * x), std::uint8_t(20 * y), 7, 255};
    return img;
}

// A 2x2 Stanford folder of 4x3 PNGs.
void write_stanford(const fs::path& dir) {
    const char* names[] = {"out_00_00_-10.0_20.0_.png", "out_00_01_-10.0_10.0_.png", "out_01_00_-20.0_20.0_.png",
                           "out_01_01_-20.0_10.0_.png"};
    std::uint8_t seed = 0;
    for (const char* n : names) write_png((dir / n).string(), tiny_image(4, 3, seed += 30));
}

// A 2x2 HCI folder of 4x4 PNGs.
void write_hci(const fs::path& dir, const std::string& focal = "100.0") {
    std::ofstream(dir / "parameters.cfg")
        << "[intrinsics]\nfocal_length_mm = " << focal
        << "\nimage_resolution_x_px = 4\nimage_resolution_y_px = 4\nsensor_size_mm = 35.0\n\n[extrinsics]\n"
           "num_cams_x = 2\nnum_cams_y = 2\nbaseline_mm = 30.0\nfocus_distance_m = 8.3\n";
    for (int c = 0; c < 4; ++c)
        write_png((dir / fmt::format("input_Cam{:03}.png", c)).string(), tiny_image(4, 4, std::uint8_t(c)));
}

// Runs import of `dir` to dir/out.h5 and expects exit 1, a message naming `culprit`, and no output file.
void expect_import_fails(const TempDir& dir, const std::string& culprit, const std::string& extra = "") {
    LUMIGRAPH_REQUIRE_CLI();
    const fs::path out = dir.path.parent_path() / (dir.path.filename().string() + ".h5");
    fs::remove(out);
    const auto r = test::run_cli("import '" + dir.path.string() + "' -o '" + out.string() + "' " + extra);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find(culprit), std::string::npos) << "message should name " << culprit << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << "a failed import left " << out;
    // Nothing else (temporary files) left beside it either
    for (const auto& e : fs::directory_iterator(dir.path.parent_path()))
        EXPECT_EQ(e.path().filename().string().find(out.filename().string() + "."), std::string::npos) << e.path();
}

} // namespace

TEST(Import, StanfordNamesParseWithAndWithoutTrailingUnderscore) {
    const auto a = parse_stanford_name("out_03_16_-407.484009_964.418274.jpg");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->row, 3);
    EXPECT_EQ(a->col, 16);
    EXPECT_DOUBLE_EQ(a->y, -407.484009);
    EXPECT_DOUBLE_EQ(a->x, 964.418274);
    EXPECT_TRUE(parse_stanford_name("out_00_01_-10.5_10_.png"));
    EXPECT_FALSE(parse_stanford_name("out_00_01_abc_10.png"));
    EXPECT_FALSE(parse_stanford_name("out_00_01.png"));
}

TEST(Import, LegoKnightsIsA17x17GridOf256x256WithSnappedPositions) {
    REQUIRE_DATA("lego-knights-17x17");
    WorkerPool pool(2);
    const auto imported = import_light_field((shared_data / "lego-knights-17x17").string(), {}, pool);
    const SlabGeometry& g = imported.light_field.slab(0).geometry();
    EXPECT_EQ(imported.grid.format, "stanford");
    EXPECT_EQ(g.ns, 17);
    EXPECT_EQ(g.nt, 17);
    EXPECT_EQ(g.nu, 256);
    EXPECT_EQ(g.nv, 256);
    // s = X (965.1 .. 1103.4), t = -Y (381.9 .. 519.9), about 8.6 units per step
    EXPECT_NEAR(g.st.x0, 965.4, 1.0);
    EXPECT_NEAR(g.st.x1, 1103.8, 1.0);
    EXPECT_NEAR(g.st.y0, 382.8, 1.0);
    EXPECT_NEAR(g.st.y1, 519.4, 1.0);
    EXPECT_NEAR(g.st.width() / 16, 8.65, 0.1);
    EXPECT_LT(imported.grid.max_deviation_s, 0.3);
    EXPECT_LT(imported.grid.max_deviation_t, 0.2);
    EXPECT_GT(imported.grid.max_deviation_s, 0.01); // the gantry is not exact
    // Column 16 (smallest X) is node i = 0, row 0 (largest Y, smallest t) is node k = 0
    for (const GridView& v : imported.grid.views)
        if (v.path.find("out_00_16_") != std::string::npos) {
            EXPECT_EQ(v.i, 0);
            EXPECT_EQ(v.k, 0);
        }
}

TEST(Import, HciBackgammonIsA9x9GridOf512x512WithMetricGeometry) {
    REQUIRE_DATA("hci-backgammon-9x9");
    WorkerPool pool(2);
    const auto imported = import_light_field((shared_data / "hci-backgammon-9x9").string(), {}, pool);
    const SlabGeometry& g = imported.light_field.slab(0).geometry();
    EXPECT_EQ(imported.grid.format, "hci");
    EXPECT_EQ(g.ns, 9);
    EXPECT_EQ(g.nt, 9);
    EXPECT_EQ(g.nu, 512);
    EXPECT_EQ(g.nv, 512);
    EXPECT_NEAR(g.st_z, 8.3, 1e-6);
    EXPECT_NEAR(g.st.x0, -0.12, 1e-12);
    EXPECT_NEAR(g.st.x1, 0.12, 1e-12);
    EXPECT_NEAR(g.st.y1, 0.12, 1e-12);
    const double half = 0.5 * 8.3000001907 * 35.0 / 100.0; // focus distance * sensor / focal length / 2
    EXPECT_NEAR(g.uv.x1, half, 1e-6);
    EXPECT_NEAR(g.uv.y0, -half, 1e-6);
    EXPECT_EQ(imported.grid.max_deviation_s, 0);
}

TEST(Import, GenericGridPlacesTheFirstImageAtTheTopLeft) {
    TempDir dir("grid");
    for (int n = 0; n < 6; ++n)
        write_png((dir.path / fmt::format("v{}.png", n)).string(), tiny_image(5, 4, std::uint8_t(40 * n)));
    std::ofstream(dir.path / "grid.json") << R"({"columns": 3, "rows": 2, "spacing": [0.5, 0.25],
        "focal_plane_distance": 2.0, "fov_deg": 90, "order": "row_major", "first": "top_left"})";
    WorkerPool pool(2);
    const auto imported = import_light_field(dir.path.string(), {}, pool);
    const Slab& slab = imported.light_field.slab(0);
    const SlabGeometry& g = slab.geometry();
    EXPECT_EQ(imported.grid.format, "grid");
    EXPECT_EQ(g.ns, 3);
    EXPECT_EQ(g.nt, 2);
    EXPECT_DOUBLE_EQ(g.st.x0, -0.5);
    EXPECT_DOUBLE_EQ(g.st.y1, 0.125);
    EXPECT_NEAR(g.uv.x1, 2.0, 1e-12); // tan(45 deg) * 2
    EXPECT_NEAR(g.uv.y1, 1.6, 1e-12); // aspect 4/5
    // v0 (first, top left) -> node (0, 1); v5 (last, bottom right) -> node (2, 0)
    EXPECT_EQ(slab.node_image(0, 1)[0], tiny_image(5, 4, 0).at(0, 0));
    EXPECT_EQ(slab.node_image(2, 0)[0], tiny_image(5, 4, 200).at(0, 0));
}

TEST(ImportErrors, EmptyFolder) {
    TempDir dir("empty");
    expect_import_fails(dir, "empty folder");
    expect_import_fails(dir, dir.path.string(), "--format stanford");
}

TEST(ImportErrors, StanfordMissingView) {
    TempDir dir("missing");
    write_stanford(dir.path);
    fs::remove(dir.path / "out_01_00_-20.0_20.0_.png");
    expect_import_fails(dir, "missing view out_01_00");
}

TEST(ImportErrors, StanfordMixedImageSizes) {
    TempDir dir("sizes");
    write_stanford(dir.path);
    write_png((dir.path / "out_01_01_-20.0_10.0_.png").string(), tiny_image(5, 3, 1));
    expect_import_fails(dir, "out_01_01_-20.0_10.0_.png: image is 5x3");
}

TEST(ImportErrors, StanfordUnparseableName) {
    TempDir dir("name");
    write_stanford(dir.path);
    write_png((dir.path / "out_01_02_x_y.png").string(), tiny_image(4, 3, 1));
    expect_import_fails(dir, "out_01_02_x_y.png: not a Stanford archive name");
}

TEST(ImportErrors, TruncatedImage) {
    TempDir dir("truncated");
    write_stanford(dir.path);
    const fs::path victim = dir.path / "out_00_01_-10.0_10.0_.png";
    fs::resize_file(victim, fs::file_size(victim) / 2);
    expect_import_fails(dir, victim.string());
}

TEST(ImportErrors, UnreadableImage) {
    TempDir dir("garbage");
    write_stanford(dir.path);
    std::ofstream(dir.path / "out_01_01_-20.0_10.0_.png") << "this is not an image";
    expect_import_fails(dir, "out_01_01_-20.0_10.0_.png");
}

TEST(ImportErrors, HciBadCfgValue) {
    TempDir dir("cfg");
    write_hci(dir.path, "abc");
    expect_import_fails(dir, "parameters.cfg: [intrinsics] focal_length_mm = 'abc': not a number");
}

TEST(ImportErrors, HciMissingView) {
    TempDir dir("hcimissing");
    write_hci(dir.path);
    fs::remove(dir.path / "input_Cam002.png");
    expect_import_fails(dir, "input_Cam002.png: missing view");
}

TEST(ImportErrors, HciImageSizeDiffersFromCfg) {
    TempDir dir("hcisize");
    write_hci(dir.path);
    write_png((dir.path / "input_Cam000.png").string(), tiny_image(3, 4, 1));
    expect_import_fails(dir, "input_Cam000.png: image is 3x4");
}

TEST(ImportErrors, GridJsonBadField) {
    TempDir dir("json");
    write_png((dir.path / "a.png").string(), tiny_image(4, 4, 1));
    std::ofstream(dir.path / "grid.json") << R"({"columns": 2, "rows": 2, "spacing": [1, 1],
        "focal_plane_distance": -1, "fov_deg": 40})";
    expect_import_fails(dir, "grid.json: focal_plane_distance = -1");
}

TEST(ImportErrors, GridJsonMissingViews) {
    TempDir dir("jsonmissing");
    write_png((dir.path / "a.png").string(), tiny_image(4, 4, 1));
    std::ofstream(dir.path / "grid.json") << R"({"columns": 2, "rows": 2, "spacing": [1, 1],
        "focal_plane_distance": 1, "fov_deg": 40})";
    expect_import_fails(dir, "1 images for a 2x2 grid (expected 4): missing views");
}

// A 2x2 grid folder of identical 16x16 views with grid.json = {columns, rows, spacing, fov_deg} + `keys`.
void write_grid(const TempDir& dir, const std::string& keys) {
    for (int n = 0; n < 4; ++n) write_png((dir.path / fmt::format("v{}.png", n)).string(), tiny_image(16, 16, 9));
    std::ofstream(dir.path / "grid.json")
        << R"({"columns": 2, "rows": 2, "spacing": [0.1, 0.1], "fov_deg": 40, )" << keys << "}";
}

TEST(ImportErrors, GridJsonUnrectifiedFields) {
    const std::pair<const char*, const char*> cases[] = {
        {R"("rectified": "no", "focal_plane_distance": 1)", R"(grid.json: rectified = "no": expected true or false)"},
        {R"("rectified": 0, "focal_plane_distance": 1)", "grid.json: rectified = 0: expected true or false"},
        {R"("rectified": false, "focus_distance": 0)", "grid.json: focus_distance = 0: expected a positive number"},
        {R"("rectified": false, "focus_distance": -2)", "grid.json: focus_distance = -2: expected a positive number"},
        {R"("rectified": false, "focus_distance": "far")", "grid.json: focus_distance = \"far\": expected a positive"},
        {R"("focal_plane_distance": 1, "focus_distance": 1)", "grid.json: focus_distance: only used with"},
        {R"("rectified": false, "focal_plane_distance": 1)", "grid.json: focal_plane_distance: not used with"},
        // The cameras 0.1 apart shift by more than the 16 px images at D = 0.01: no view in common
        {R"("rectified": false, "focus_distance": 0.01)", "grid.json: focus_distance = 0.01: no part of the"},
        // Identical views: no disparity to choose a plane from
        {R"("rectified": false)", "grid.json: focus_distance: absent, and the views show no disparity"},
    };
    int n = 0;
    for (const auto& [keys, message] : cases) {
        TempDir dir(fmt::format("unrectified{}", n++));
        write_grid(dir, keys);
        expect_import_fails(dir, message);
    }
}

TEST(ImportErrors, FailedImportLeavesAnExistingOutputUntouched) {
    LUMIGRAPH_REQUIRE_CLI();
    TempDir dir("keep");
    write_stanford(dir.path);
    fs::resize_file(dir.path / "out_00_01_-10.0_10.0_.png", 20);
    const fs::path out = dir.path / "existing.h5";
    std::ofstream(out) << "precious";
    const auto r = test::run_cli("import '" + dir.path.string() + "' -o '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 1) << r.output;
    std::ifstream in(out);
    std::string content;
    std::getline(in, content);
    EXPECT_EQ(content, "precious");
}

TEST(ImportErrors, SucceedsOnTheWellFormedSynthetics) {
    LUMIGRAPH_REQUIRE_CLI();
    TempDir dir("good");
    write_stanford(dir.path);
    const fs::path out = dir.path.parent_path() / (dir.path.filename().string() + ".h5");
    const auto r = test::run_cli("import '" + dir.path.string() + "' -o '" + out.string() + "'");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
    fs::remove(out);
}
