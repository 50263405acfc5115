// SPDX-License-Identifier: MIT
// Compressed light fields (BC1, VQ): exact where the codec represents the field exactly, within a stated bound on
// synthetic data, the same bytes for any thread count, stored and decoded by the container, rendered like raw
// data, and damaged compressed datasets refused with one clear error.
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/sample_error.h"
#include "lumigraph/compress/vq_codec.h"
#include "lumigraph/compress/zstd_index_coding.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/cpu/rt_renderer.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"
#include "support/cli_run.h"
#include "support/light_fields.h"
#include "support/temp_folder.h"
#include "support/views.h"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstring>
#include <filesystem>
#include <random>

namespace lumigraph {
namespace {

namespace fs = std::filesystem;

SlabGeometry geometry(int ns, int nt, int nu, int nv) {
    return benchmark_slab_geometry(ns, nt, nu, nv);
}

/// The fruit scene, small: texture, edges and transparent background for the codecs to get wrong.
const LightField& fruit() {
    static const LightField lf = [] {
        WorkerPool pool(2);
        return synthesize_light_field(*make_scene("fruit"), {geometry(8, 8, 48, 48)}, pool, {});
    }();
    return lf;
}

bool same_samples(const Slab& a, const Slab& b) {
    return a.geometry() == b.geometry() && std::memcmp(a.samples(), b.samples(), a.geometry().sample_bytes()) == 0;
}

bool same_payload(const CompressedSlab& a, const CompressedSlab& b) {
    return a.s3tc_blocks == b.s3tc_blocks && a.codebook == b.codebook && a.indices == b.indices &&
           a.codebook_size == b.codebook_size;
}

/// The 5-6-5 colours BC1 stores exactly, expanded to 8 bits as decoders do.
std::uint8_t expand5(int v) {
    return std::uint8_t((v << 3) | (v >> 2));
}
std::uint8_t expand6(int v) {
    return std::uint8_t((v << 2) | (v >> 4));
}

TEST(Bc1Codec, ExactOnConstantBlocksOfStorableColoursWithPaddedSides) {
    // Node images 10x6: neither side a multiple of 4, so the last blocks are padded.
    const SlabGeometry g = geometry(3, 2, 10, 6);
    Slab slab = Slab::allocate(g);
    std::mt19937 rng(7);
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i) {
            Rgba8* image = slab.mutable_node_image(i, k);
            for (int by = 0; by < 2; ++by)
                for (int bx = 0; bx < 3; ++bx) {
                    const Rgba8 c{expand5(int(rng() % 32)), expand6(int(rng() % 64)), expand5(int(rng() % 32)), 255};
                    for (int l = by * 4; l < std::min(g.nv, by * 4 + 4); ++l)
                        for (int j = bx * 4; j < std::min(g.nu, bx * 4 + 4); ++j) image[l * g.nu + j] = c;
                }
        }
    WorkerPool pool(2);
    const CompressedSlab c = encode_bc1(slab, {}, pool);
    EXPECT_EQ(c.s3tc_blocks.size(), std::size_t(3 * 2 * 2 * 3 * 8));
    EXPECT_TRUE(same_samples(decode_compressed_slab(c, pool, "test"), slab));
}

TEST(Bc1Codec, FruitWithinBoundAndEightToOne) {
    WorkerPool pool(2);
    const Slab& raw = fruit().slab(0);
    const CompressedSlab c = encode_bc1(raw, {}, pool);
    EXPECT_EQ(raw.geometry().sample_bytes(), 8 * c.payload_bytes());
    const SampleError e = sample_error(raw, decode_compressed_slab(c, pool, "test"));
    // Measured 27.0 dB on this field (cluster fit): 48x48 node images of the whole bowl are mostly edges, where
    // BC1's four colours per block lose most (34 dB at 128x128).
    EXPECT_GT(e.rgb_psnr_db(), 25.5);
}

TEST(Bc3Codec, ExactOnConstantBlocksOfStorableColoursAndAnyAlphaWithPaddedSides) {
    // As BC1's case, with a different alpha in every block: BC3 keeps it (two alpha endpoints per block).
    const SlabGeometry g = geometry(3, 2, 10, 6);
    Slab slab = Slab::allocate(g);
    std::mt19937 rng(11);
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i) {
            Rgba8* image = slab.mutable_node_image(i, k);
            for (int by = 0; by < 2; ++by)
                for (int bx = 0; bx < 3; ++bx) {
                    const Rgba8 c{expand5(int(rng() % 32)), expand6(int(rng() % 64)), expand5(int(rng() % 32)),
                                  std::uint8_t(rng())};
                    for (int l = by * 4; l < std::min(g.nv, by * 4 + 4); ++l)
                        for (int j = bx * 4; j < std::min(g.nu, bx * 4 + 4); ++j) image[l * g.nu + j] = c;
                }
        }
    WorkerPool pool(2);
    const CompressedSlab c = encode_bc3(slab, {}, pool);
    EXPECT_EQ(c.codec, Codec::bc3);
    EXPECT_EQ(c.s3tc_blocks.size(), std::size_t(3 * 2 * 2 * 3 * 16));
    EXPECT_TRUE(same_samples(decode_compressed_slab(c, pool, "test"), slab));
    // BC1 drops that alpha.
    EXPECT_FALSE(same_samples(decode_compressed_slab(encode_bc1(slab, {}, pool), pool, "test"), slab));
}

TEST(Bc3Codec, FruitWithinBoundFourToOneAndAlphaKept) {
    WorkerPool pool(2);
    const Slab& raw = fruit().slab(0);
    const CompressedSlab c = encode_bc3(raw, {}, pool);
    EXPECT_EQ(raw.geometry().sample_bytes(), 4 * c.payload_bytes());
    const Slab decoded = decode_compressed_slab(c, pool, "test");
    // The colour half of a BC3 block is a BC1 block: the same colour bound as BC1's.
    EXPECT_GT(sample_error(raw, decoded).rgb_psnr_db(), 25.5);
    // Fruit's background is transparent: alpha within a few levels everywhere (BC1 would make it 255 or 0).
    int worst = 0;
    for (std::size_t n = 0; n < raw.geometry().sample_count(); ++n)
        worst = std::max(worst, std::abs(int(raw.samples()[n].a) - int(decoded.samples()[n].a)));
    EXPECT_LE(worst, 8);
}

TEST(Bc3Codec, SameOutputForAnyThreadCount) {
    WorkerPool one(1), three(3);
    EXPECT_TRUE(same_payload(encode_bc3(fruit().slab(0), {}, one), encode_bc3(fruit().slab(0), {}, three)));
}

/// A field tiled with `words` distinct 2x2x2x2 blocks, each block one of them: VQ with enough codewords is exact.
Slab codebook_field(int words, unsigned seed) {
    const SlabGeometry g = geometry(8, 6, 12, 8);
    Slab slab = Slab::allocate(g);
    std::mt19937 rng(seed);
    std::vector<std::array<Rgba8, 16>> codebook(static_cast<std::size_t>(words));
    for (auto& w : codebook)
        for (Rgba8& p : w) p = {std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
    for (int kt = 0; kt < g.nt / 2; ++kt)
        for (int is = 0; is < g.ns / 2; ++is)
            for (int lv = 0; lv < g.nv / 2; ++lv)
                for (int ju = 0; ju < g.nu / 2; ++ju) {
                    const auto& w = codebook[rng() % codebook.size()];
                    for (int a = 0; a < 2; ++a)
                        for (int b = 0; b < 2; ++b)
                            for (int c = 0; c < 2; ++c)
                                for (int d = 0; d < 2; ++d)
                                    slab.mutable_node_image(is * 2 + b, kt * 2 + a)[(lv * 2 + c) * g.nu + ju * 2 + d] =
                                        w[std::size_t(((a * 2 + b) * 2 + c) * 2 + d)];
                }
    return slab;
}

TEST(VqCodec, ExactOnAFieldMadeOfCodebookBlocks) {
    const Slab slab = codebook_field(8, 3);
    WorkerPool pool(2);
    VqOptions o;
    o.codebook_size = 256;
    const CompressedSlab c = encode_vq(slab, o, pool);
    EXPECT_EQ(c.indices.size(), std::size_t(4 * 3 * 4 * 6));
    EXPECT_TRUE(same_samples(decode_compressed_slab(c, pool, "test"), slab));
}

TEST(VqCodec, FruitWithinBound) {
    WorkerPool pool(2);
    const Slab& raw = fruit().slab(0);
    VqOptions o;
    o.codebook_size = 1024;
    const CompressedSlab c = encode_vq(raw, o, pool);
    const SampleError e = sample_error(raw, decode_compressed_slab(c, pool, "test"));
    // Measured 24.9 dB: 1024 codewords for 9216 blocks of this small, detailed field.
    EXPECT_GT(e.rgb_psnr_db(), 23.5);
    EXPECT_LT(e.rgb_mse, sample_error(raw, Slab::allocate(raw.geometry())).rgb_mse / 40);
}

TEST(VqCodec, PaddedBlocksAndOtherShapesDecodeTheirOwnSamples) {
    // 8x6 nodes of 12x8 in 3x3x3x3 blocks: every axis has a partial last block.
    const Slab slab = codebook_field(4, 5);
    WorkerPool pool(2);
    VqOptions o;
    o.block = {3, 3, 3, 3};
    o.codebook_size = 2048; // more codewords than blocks: every distinct block keeps its own
    const CompressedSlab c = encode_vq(slab, o, pool);
    EXPECT_EQ(c.indices.size(), std::size_t(2 * 3 * 3 * 4));
    EXPECT_TRUE(same_samples(decode_compressed_slab(c, pool, "test"), slab));
}

TEST(VqCodec, SameOutputForAnyThreadCount) {
    const Slab& raw = fruit().slab(0);
    VqOptions o;
    o.codebook_size = 512;
    o.train_blocks = 5000; // a seeded sample, not every block
    WorkerPool one(1);
    const CompressedSlab reference = encode_vq(raw, o, one);
    for (int threads : {2, 3, 5}) {
        WorkerPool pool(threads);
        EXPECT_TRUE(same_payload(encode_vq(raw, o, pool), reference)) << threads << " threads";
    }
    o.seed = 2;
    EXPECT_FALSE(same_payload(encode_vq(raw, o, one), reference)) << "the seed picks the training sample";
}

TEST(Bc1Codec, SameOutputForAnyThreadCount) {
    WorkerPool one(1), three(3);
    EXPECT_TRUE(same_payload(encode_bc1(fruit().slab(0), {}, one), encode_bc1(fruit().slab(0), {}, three)));
}

TEST(VqCodec, BadOptionsAreRefused) {
    WorkerPool pool(1);
    for (auto spoil : std::vector<std::function<void(VqOptions&)>>{
             [](VqOptions& o) { o.codebook_size = 1000; }, [](VqOptions& o) { o.codebook_size = 1 << 17; },
             [](VqOptions& o) { o.block.bu = 0; }, [](VqOptions& o) { o.block.bt = 9; },
             [](VqOptions& o) { o.beam = 0; }, [](VqOptions& o) { o.train_blocks = 0; }}) {
        VqOptions o;
        spoil(o);
        EXPECT_THROW(encode_vq(fruit().slab(0), o, pool), Error);
    }
}

TEST(ZstdIndexCoding, RoundTripAndRefusesDamage) {
    std::vector<std::uint16_t> indices(5000);
    std::mt19937 rng(1);
    for (auto& i : indices) i = std::uint16_t(rng() % 300);
    const std::vector<std::uint8_t> coded = zstd_code_indices(indices, 3);
    EXPECT_LT(coded.size(), 2 * indices.size());
    EXPECT_EQ(zstd_decode_indices(coded.data(), coded.size(), indices.size(), "x"), indices);
    EXPECT_THROW(zstd_decode_indices(coded.data(), coded.size(), indices.size() + 1, "x"), Error);
    EXPECT_THROW(zstd_decode_indices(coded.data(), coded.size() / 2, indices.size(), "x"), Error);
    std::vector<std::uint8_t> flipped = coded;
    flipped[0] ^= 0xff; // the magic number
    EXPECT_THROW(zstd_decode_indices(flipped.data(), flipped.size(), indices.size(), "x"), Error);
}

// ---- The container's compressed form
// -------------------------------------------------------------------------------------

class CompressedContainer : public testing::Test {
  protected:
    void SetUp() override { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
    std::string path(const std::string& name) const { return (m_folder.path() / name).string(); }
    std::string write(const std::string& name, const CompressedSlab& slab) const {
        const std::string p = path(name);
        write_compressed_light_field(p, {slab});
        return p;
    }
    // Encoded once for every test of the suite (the encodes dominate its time under ASan).
    static const CompressedSlab& vq(bool zstd) {
        static const CompressedSlab plain = encode_fruit_vq(false), coded = encode_fruit_vq(true);
        return zstd ? coded : plain;
    }
    static const CompressedSlab& bc1() {
        static const CompressedSlab slab = [] {
            WorkerPool pool(2);
            return encode_bc1(fruit().slab(0), {}, pool);
        }();
        return slab;
    }
    static const CompressedSlab& bc3() {
        static const CompressedSlab slab = [] {
            WorkerPool pool(2);
            return encode_bc3(fruit().slab(0), {}, pool);
        }();
        return slab;
    }
    static CompressedSlab encode_fruit_vq(bool zstd) {
        VqOptions o;
        o.codebook_size = 256;
        o.zstd_indices = zstd;
        WorkerPool pool(2);
        return encode_vq(fruit().slab(0), o, pool);
    }
    /// The one-line error read_light_field gives for `p` (empty if none).
    static std::string error_of(const std::string& p) {
        try {
            read_light_field(p);
        } catch (const Error& e) {
            return e.what();
        }
        return {};
    }

    test::TempFolder m_folder;
};

TEST_F(CompressedContainer, RoundTripDecodesWhatTheCodecDecodes) {
    WorkerPool pool(2);
    for (const CompressedSlab* slab : {&bc1(), &bc3(), &vq(false), &vq(true)}) {
        const CompressedSlab& c = *slab;
        const std::string p = write("c.h5", c);
        const LightField lf = read_light_field(p, 2);
        ASSERT_EQ(lf.slab_count(), 1);
        EXPECT_TRUE(same_samples(lf.slab(0), decode_compressed_slab(c, pool, "test"))) << codec_name(c.codec);
        const ContainerInfo info = read_container_info(p);
        EXPECT_EQ(info.schema_version, 2);
        EXPECT_EQ(info.slab_codecs[0], c.codec != Codec::vq ? codec_name(c.codec) : c.zstd_indices ? "vq+zstd" : "vq");
        EXPECT_EQ(info.sample_bytes, fruit().sample_bytes());
        if (!c.zstd_indices) {
            EXPECT_EQ(info.slab_stored_bytes[0], c.payload_bytes());
        }
        EXPECT_LT(info.slab_stored_bytes[0], info.sample_bytes / (c.codec == Codec::bc3 ? 3 : 7));
    }
    // A raw file stays schema version 1, byte for byte what it was.
    const std::string raw = path("raw.h5");
    write_light_field(raw, fruit());
    EXPECT_EQ(read_container_info(raw).schema_version, 1);
    EXPECT_EQ(read_container_info(raw).slab_codecs[0], "raw");
}

TEST_F(CompressedContainer, RendersWithinTheBoundOfTheRawField) {
    WorkerPool pool(2);
    const LightField bc1_lf = read_light_field(write("bc1.h5", bc1()), 2);
    const LightField vq_lf = read_light_field(write("vq.h5", vq(true)), 2);
    for (const Camera& camera : {test::on_axis_view({96, 96}), test::off_axis_view({96, 80})}) {
        Image raw_view, bc1_view, vq_view;
        RtRenderer(fruit(), {}, pool).render(camera, raw_view);
        RtRenderer(bc1_lf, {}, pool).render(camera, bc1_view);
        RtRenderer(vq_lf, {}, pool).render(camera, vq_view);
        // Measured 30.9 / 31.5 dB (bc1) and 26.9 / 27.3 dB (vq, 256 codewords) at these views.
        EXPECT_GT(psnr(bc1_view, raw_view), 29.5);
        EXPECT_GT(psnr(vq_view, raw_view), 25.5);
    }
}

TEST_F(CompressedContainer, CliCompressInfoRenderDecompress) {
    LUMIGRAPH_REQUIRE_CLI();
    const std::string raw = path("raw.h5"), comp = path("vq.h5"), back = path("back.h5");
    write_light_field(raw, fruit());
    test::CliResult r = test::run_cli("compress " + raw + " -o " + comp + " --codec vq --codebook 256 --zstd");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("vq+zstd"), std::string::npos) << r.output;
    r = test::run_cli("info " + comp);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("codec           vq+zstd"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("ratio:"), std::string::npos) << r.output;
    r = test::run_cli("render " + comp + " --eye 0.3,0.2,3 --look-at 0,0,0 --size 40x40 -o " + path("v.png"));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    r = test::run_cli("decompress " + comp + " -o " + back);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(same_samples(read_light_field(back).slab(0), read_light_field(comp).slab(0)));
    EXPECT_EQ(read_container_info(back).schema_version, 1);
    r = test::run_cli("compress " + raw + " -o " + path("x.h5") + " --codec vq --codebook 300");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("codebook size 300"), std::string::npos) << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    r = test::run_cli("compress " + raw + " -o " + path("x.h5") + " --codec jpeg");
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.output.find("--codec 'jpeg'"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("x.h5")));
}

// HDF5 surgery on a written file.
void rewrite_dataset(const std::string& file, const char* name, hid_t type, const std::vector<hsize_t>& dims,
                     const void* data) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = H5Gopen2(f, "/slabs/0", H5P_DEFAULT);
    if (H5Lexists(g, name, H5P_DEFAULT) > 0) H5Ldelete(g, name, H5P_DEFAULT);
    const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
    const hid_t d = H5Dcreate2(g, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (data) H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    H5Dclose(d);
    H5Sclose(space);
    H5Gclose(g);
    H5Fclose(f);
}

void set_string_attribute(const std::string& file, const char* object, const char* name, const std::string& v) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (H5Aexists_by_name(f, object, name, H5P_DEFAULT) > 0) H5Adelete_by_name(f, object, name, H5P_DEFAULT);
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, v.size() + 1);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t a = H5Acreate_by_name(f, object, name, t, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, v.c_str());
    H5Aclose(a);
    H5Sclose(space);
    H5Tclose(t);
    H5Fclose(f);
}

void set_int_attribute(const std::string& file, const char* object, const char* name,
                       const std::vector<long long>& values) {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (H5Aexists_by_name(f, object, name, H5P_DEFAULT) > 0) H5Adelete_by_name(f, object, name, H5P_DEFAULT);
    const hsize_t n = values.size();
    const hid_t space = values.size() == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
    const hid_t a = H5Acreate_by_name(f, object, name, H5T_NATIVE_LLONG, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_LLONG, values.data());
    H5Aclose(a);
    H5Sclose(space);
    H5Fclose(f);
}

TEST_F(CompressedContainer, DamagedCompressedFormsAreRefusedWithOneClearError) {
    const SlabGeometry& g = fruit().slab(0).geometry();
    const hsize_t bt = hsize_t(g.nt / 2), bs = hsize_t(g.ns / 2), bv = hsize_t(g.nv / 2), bu = hsize_t(g.nu / 2);
    struct Case {
        std::string name;
        std::function<std::string()> make; ///< writes a damaged file, returns its path
        std::vector<std::string> expected; ///< parts of the message
    };
    const std::vector<Case> cases{
        {"index past the codebook",
         [&] {
             const std::string p = write("index.h5", vq(false));
             std::vector<std::uint16_t> indices(bt * bs * bv * bu, 3);
             indices[17] = 256;
             rewrite_dataset(p, "vq_indices", H5T_NATIVE_UINT16, {bt, bs, bv, bu}, indices.data());
             return p;
         },
         {"vq indices", "value 256 at block 17", "past the codebook (256 codewords)"}},
        {"indices of the wrong shape",
         [&] {
             const std::string p = write("shape.h5", vq(false));
             std::vector<std::uint16_t> indices(bt * bs * bv * (bu - 1), 0);
             rewrite_dataset(p, "vq_indices", H5T_NATIVE_UINT16, {bt, bs, bv, bu - 1}, indices.data());
             return p;
         },
         {"/slabs/0/vq_indices", "shape [4, 4, 24, 23], expected [4, 4, 24, 24]"}},
        {"indices as int32",
         [&] {
             const std::string p = write("type.h5", vq(false));
             std::vector<std::int32_t> indices(bt * bs * bv * bu, 0);
             rewrite_dataset(p, "vq_indices", H5T_NATIVE_INT32, {bt, bs, bv, bu}, indices.data());
             return p;
         },
         {"/slabs/0/vq_indices", "expected uint16"}},
        {"corrupt zstd frame",
         [&] {
             const std::string p = write("zstd.h5", vq(true));
             std::vector<std::uint8_t> junk(100, 0x5a);
             rewrite_dataset(p, "vq_indices_zstd", H5T_NATIVE_UINT8, {100}, junk.data());
             return p;
         },
         {"/slabs/0/vq_indices_zstd", "not a zstd frame"}},
        {"zstd frame of the wrong count",
         [&] {
             const std::string p = write("count.h5", vq(true));
             const std::vector<std::uint8_t> coded = zstd_code_indices(std::vector<std::uint16_t>(10, 1), 3);
             rewrite_dataset(p, "vq_indices_zstd", H5T_NATIVE_UINT8, {coded.size()}, coded.data());
             return p;
         },
         {"/slabs/0/vq_indices_zstd", "zstd frame holds 20 bytes, expected 18432"}},
        {"both index forms",
         [&] {
             const std::string p = write("both.h5", vq(true));
             std::vector<std::uint16_t> indices(bt * bs * bv * bu, 0);
             rewrite_dataset(p, "vq_indices", H5T_NATIVE_UINT16, {bt, bs, bv, bu}, indices.data());
             return p;
         },
         {"/slabs/0", "holds both of vq_indices and vq_indices_zstd"}},
        {"codebook of another block shape",
         [&] {
             const std::string p = write("block.h5", vq(false));
             set_int_attribute(p, "/slabs/0", "vq_block", {2, 2, 2, 4});
             return p;
         },
         {"/slabs/0/vq_codebook", "expected [K, 2, 2, 2, 4, 4]"}},
        {"block side out of range",
         [&] {
             const std::string p = write("side.h5", vq(false));
             set_int_attribute(p, "/slabs/0", "vq_block", {2, 2, 2, 0});
             return p;
         },
         {"'vq_block'", "each side must be 1..8"}},
        {"unknown codec",
         [&] {
             const std::string p = write("codec.h5", bc1());
             set_string_attribute(p, "/slabs/0", "codec", "bc7");
             return p;
         },
         {"'codec'", "'bc7', expected 'bc1', 'bc3' or 'vq'"}},
        {"bc3 blocks of bc1's size",
         [&] {
             const std::string p = write("bc3.h5", bc3());
             std::vector<std::uint8_t> blocks(8 * 8 * 12 * 12 * 8, 0);
             rewrite_dataset(p, "bc3_blocks", H5T_NATIVE_UINT8, {8, 8, 12, 12, 8}, blocks.data());
             return p;
         },
         {"/slabs/0/bc3_blocks", "expected [8, 8, 12, 12, 16]", "blocks of 16 bytes"}},
        {"codebook cut to fewer words than the indices use",
         [&] {
             const std::string p = write("short_codebook.h5", vq(false));
             std::vector<std::uint8_t> words(16 * 16 * 4, 0);
             rewrite_dataset(p, "vq_codebook", H5T_NATIVE_UINT8, {16, 2, 2, 2, 2, 4}, words.data());
             return p;
         },
         {"vq indices", "past the codebook (16 codewords)"}},
        {"bc1 blocks of the wrong shape",
         [&] {
             const std::string p = write("bc1.h5", bc1());
             std::vector<std::uint8_t> blocks(8 * 8 * 12 * 11 * 8, 0);
             rewrite_dataset(p, "bc1_blocks", H5T_NATIVE_UINT8, {8, 8, 12, 11, 8}, blocks.data());
             return p;
         },
         {"/slabs/0/bc1_blocks", "expected [8, 8, 12, 12, 8]"}},
        {"samples_shape out of range",
         [&] {
             const std::string p = write("samples_shape.h5", bc1());
             set_int_attribute(p, "/slabs/0", "samples_shape", {8, 8, 48, 0, 4});
             return p;
         },
         {"'samples_shape'", "nu = 0 is outside 1..16384"}},
        {"compressed slab in a version 1 file",
         [&] {
             const std::string p = write("version.h5", bc1());
             set_int_attribute(p, "/", "schema_version", {1});
             return p;
         },
         {"'codec'", "needs schema version 2"}},
        {"truncated",
         [&] {
             const std::string p = write("cut.h5", vq(false));
             fs::resize_file(p, fs::file_size(p) - 1000);
             return p;
         },
         {"truncated"}},
        {"raw samples beside the compressed form",
         [&] {
             const std::string p = write("two.h5", bc1());
             rewrite_dataset(p, "samples", H5T_NATIVE_UINT8, {8, 8, 48, 48, 4}, nullptr);
             return p;
         },
         {"/slabs/0/samples", "present beside codec 'bc1'"}},
    };
    for (const Case& c : cases) {
        const std::string p = c.make();
        const std::string message = error_of(p);
        ASSERT_FALSE(message.empty()) << c.name << ": no error";
        EXPECT_NE(message.find(p), std::string::npos) << c.name << ": " << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << c.name << ": " << message;
        for (const std::string& part : c.expected)
            EXPECT_NE(message.find(part), std::string::npos) << c.name << ": " << message << "\nmissing: " << part;
    }
}

} // namespace
} // namespace lumigraph
