// SPDX-License-Identifier: MIT
// Writes the generated part of the seed corpora (tiny containers, images, cameras) into fuzz/corpus/.
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/png_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <jpeglib.h>

using namespace lumigraph;
namespace fs = std::filesystem;

namespace {

LightField tiny_light_field(const std::vector<SlabGeometry>& geometries) {
    std::vector<Slab> slabs;
    for (const SlabGeometry& g : geometries) {
        Slab slab = Slab::allocate(g);
        auto* bytes = reinterpret_cast<std::uint8_t*>(slab.mutable_node_image(0, 0));
        for (std::size_t b = 0; b < g.sample_bytes(); ++b) bytes[b] = std::uint8_t(b * 37);
        slabs.push_back(std::move(slab));
    }
    return LightField(std::move(slabs));
}

Image gradient(int w, int h) {
    Image image(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            image.data()[std::size_t(y) * w + x] = {std::uint8_t(x * 40), std::uint8_t(y * 40), 128, std::uint8_t(200)};
    return image;
}

void write_jpeg(const std::string& path, int w, int h, bool progressive, bool gray) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) fail("{}: cannot write", path);
    jpeg_compress_struct c;
    jpeg_error_mgr errors;
    c.err = jpeg_std_error(&errors);
    jpeg_create_compress(&c);
    jpeg_stdio_dest(&c, f);
    c.image_width = JDIMENSION(w);
    c.image_height = JDIMENSION(h);
    c.input_components = gray ? 1 : 3;
    c.in_color_space = gray ? JCS_GRAYSCALE : JCS_RGB;
    jpeg_set_defaults(&c);
    jpeg_set_quality(&c, 75, TRUE);
    if (progressive) jpeg_simple_progression(&c);
    jpeg_start_compress(&c, TRUE);
    std::vector<unsigned char> row(std::size_t(w) * 3);
    while (c.next_scanline < c.image_height) {
        for (int x = 0; x < w * c.input_components; ++x) row[std::size_t(x)] = std::uint8_t(x * 13 + c.next_scanline * 29);
        JSAMPROW p = row.data();
        jpeg_write_scanlines(&c, &p, 1);
    }
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    std::fclose(f);
}

} // namespace

int main(int argc, char** argv) {
    const fs::path root = argc > 1 ? argv[1] : "fuzz/corpus";
    try {
        for (const char* d : {"container_fuzzer", "camera_json_fuzzer", "image_fuzzer"}) fs::create_directories(root / d);
        // Containers: one 2x2x2x2 slab, and two slabs of different shapes around a rotation.
        write_light_field((root / "container_fuzzer/one_slab_2x2x2x2.h5").string(),
                          tiny_light_field({benchmark_slab_geometry(2, 2, 2, 2)}));
        SlabGeometry turned = benchmark_slab_geometry(3, 2, 1, 2);
        const double c = std::cos(0.5), s = std::sin(0.5);
        turned.world_from_slab = RigidTransform::from_axes({c, 0, -s}, {0, 1, 0}, {s, 0, c}, {1, 2, 3});
        write_light_field((root / "container_fuzzer/two_slabs.h5").string(),
                          tiny_light_field({benchmark_slab_geometry(2, 2, 2, 2), turned}));
        // Images: PNG and JPEG (baseline, progressive, grey).
        write_png((root / "image_fuzzer/rgba_3x2.png").string(), gradient(3, 2));
        write_jpeg((root / "image_fuzzer/rgb_8x8.jpg").string(), 8, 8, false, false);
        write_jpeg((root / "image_fuzzer/progressive_9x5.jpg").string(), 9, 5, true, false);
        write_jpeg((root / "image_fuzzer/gray_4x4.jpg").string(), 4, 4, false, true);
        // Cameras: the look-at form, the film-plane form and a path of both.
        const nlohmann::json look_at = {{"eye", {0, 0, 3.08}}, {"look_at", {0, 0, 0}}, {"up", {0, 1, 0}},
                                        {"fov_deg", 36},       {"width", 64},          {"height", 48}};
        const Camera film = camera_from_json(look_at, "seed");
        std::ofstream(root / "camera_json_fuzzer/look_at.json") << look_at.dump() << "\n";
        std::ofstream(root / "camera_json_fuzzer/film_plane.json") << camera_to_json(film).dump() << "\n";
        write_camera_path_file((root / "camera_json_fuzzer/path.json").string(),
                               {film, camera_from_json(look_at, "seed")});
        std::ofstream(root / "camera_json_fuzzer/mixed_path.json")
            << nlohmann::json::array({look_at, camera_to_json(film)}).dump() << "\n";
    } catch (const Error& e) {
        std::fprintf(stderr, "write_seeds: %s\n", e.what());
        return 1;
    }
    return 0;
}
