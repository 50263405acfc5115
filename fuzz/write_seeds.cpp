// SPDX-License-Identifier: MIT
// Writes the generated part of the seed corpora (tiny containers, images, cameras) into fuzz/corpus/.
#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/vq_codec.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/parallel/worker_pool.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <hdf5.h>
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
        for (int x = 0; x < w * c.input_components; ++x)
            row[std::size_t(x)] = std::uint8_t(x * 13 + c.next_scanline * 29);
        JSAMPROW p = row.data();
        jpeg_write_scanlines(&c, &p, 1);
    }
    jpeg_finish_compress(&c);
    jpeg_destroy_compress(&c);
    std::fclose(f);
}

enum class Samples { contiguous, chunked_deflate, compact };

// A container written with HDF5's defaults (no 64 KiB metadata block, so a few KiB), the way other tools
// write one: a variable-length 'format' (as h5py writes str) or a fixed one, and samples in the given layout.
void write_small_container(const std::string& path, bool variable_format, Samples layout) {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (file < 0) fail("{}: cannot create", path);
    const auto attribute = [](hid_t object, const char* name, hid_t type, hid_t memory, std::vector<hsize_t> dims,
                              const void* data) {
        const hid_t space =
            dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(int(dims.size()), dims.data(), nullptr);
        const hid_t a = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
        H5Awrite(a, memory, data);
        H5Aclose(a);
        H5Sclose(space);
    };
    const hid_t text = H5Tcopy(H5T_C_S1);
    if (variable_format) {
        H5Tset_size(text, H5T_VARIABLE);
        const char* value = "lumigraph";
        attribute(file, "format", text, text, {}, &value);
    } else {
        H5Tset_size(text, 10);
        attribute(file, "format", text, text, {}, "lumigraph");
    }
    H5Tclose(text);
    const std::int64_t version = 1, count = 1;
    attribute(file, "schema_version", H5T_STD_I64LE, H5T_NATIVE_INT64, {}, &version);
    attribute(file, "slab_count", H5T_STD_I32LE, H5T_NATIVE_INT64, {1}, &count);
    const hid_t group = H5Gcreate2(
        file, "/slabs/0",
        [] {
            const hid_t l = H5Pcreate(H5P_LINK_CREATE);
            H5Pset_create_intermediate_group(l, 1);
            return l;
        }(),
        H5P_DEFAULT, H5P_DEFAULT);
    const double st[4] = {-1, 1, -1, 1}, uv[4] = {-0.5, 0.5, -0.5, 0.5}, st_z = 1;
    const double m[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0};
    attribute(group, "st_extent", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {4}, st);
    attribute(group, "uv_extent", H5T_IEEE_F32LE, H5T_NATIVE_DOUBLE, {4}, uv);
    attribute(group, "st_z", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &st_z);
    attribute(group, "world_from_slab", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3, 4}, m);
    const hsize_t dims[5] = {2, 2, 2, 2, 4};
    std::uint8_t samples[64];
    for (int i = 0; i < 64; ++i) samples[i] = std::uint8_t(i * 37);
    const hid_t space = H5Screate_simple(5, dims, nullptr);
    const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
    if (layout == Samples::chunked_deflate) {
        const hsize_t chunk[5] = {1, 2, 2, 2, 4};
        H5Pset_chunk(dcpl, 5, chunk);
        H5Pset_deflate(dcpl, 6);
    } else if (layout == Samples::compact) {
        H5Pset_layout(dcpl, H5D_COMPACT);
    }
    const hid_t ds = H5Dcreate2(group, "samples", H5T_STD_U8LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
    H5Dwrite(ds, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, samples);
    H5Dclose(ds);
    H5Pclose(dcpl);
    H5Sclose(space);
    H5Gclose(group);
    if (H5Fclose(file) < 0) fail("{}: cannot write", path);
}

} // namespace

int main(int argc, char** argv) {
    const fs::path root = argc > 1 ? argv[1] : "fuzz/corpus";
    try {
        for (const char* d : {"container_fuzzer", "camera_json_fuzzer", "image_fuzzer"})
            fs::create_directories(root / d);
        // Containers: one 2x2x2x2 slab, and two slabs of different shapes around a rotation.
        write_light_field((root / "container_fuzzer/one_slab_2x2x2x2.h5").string(),
                          tiny_light_field({benchmark_slab_geometry(2, 2, 2, 2)}));
        SlabGeometry turned = benchmark_slab_geometry(3, 2, 1, 2);
        const double c = std::cos(0.5), s = std::sin(0.5);
        turned.world_from_slab = RigidTransform::from_axes({c, 0, -s}, {0, 1, 0}, {s, 0, c}, {1, 2, 3});
        write_light_field((root / "container_fuzzer/two_slabs.h5").string(),
                          tiny_light_field({benchmark_slab_geometry(2, 2, 2, 2), turned}));
        write_small_container((root / "container_fuzzer/small_fixed_contiguous.h5").string(), false,
                              Samples::contiguous);
        write_small_container((root / "container_fuzzer/small_vlen_deflate.h5").string(), true,
                              Samples::chunked_deflate);
        write_small_container((root / "container_fuzzer/small_fixed_compact.h5").string(), false, Samples::compact);
        for (const char* name : {"small_fixed_contiguous.h5", "small_vlen_deflate.h5", "small_fixed_compact.h5"})
            read_light_field((root / "container_fuzzer" / name).string()); // each one a valid light field
        // Compressed containers (schema version 2): 3x2 nodes of 6x5 samples (sides padded to the blocks) in bc1, bc3,
        // vq (2x2x2x2, 4 words) and vq with zstd-coded indices.
        {
            WorkerPool pool(1);
            const LightField small = tiny_light_field({benchmark_slab_geometry(3, 2, 6, 5)});
            VqOptions vq;
            vq.codebook_size = 4;
            write_compressed_light_field((root / "container_fuzzer/compressed_bc1.h5").string(),
                                         {encode_bc1(small.slab(0), {}, pool)});
            write_compressed_light_field((root / "container_fuzzer/compressed_bc3.h5").string(),
                                         {encode_bc3(small.slab(0), {}, pool)});
            write_compressed_light_field((root / "container_fuzzer/compressed_vq.h5").string(),
                                         {encode_vq(small.slab(0), vq, pool)});
            vq.zstd_indices = true;
            write_compressed_light_field((root / "container_fuzzer/compressed_vq_zstd.h5").string(),
                                         {encode_vq(small.slab(0), vq, pool)});
            for (const char* name :
                 {"compressed_bc1.h5", "compressed_bc3.h5", "compressed_vq.h5", "compressed_vq_zstd.h5"})
                read_light_field((root / "container_fuzzer" / name).string());
        }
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
