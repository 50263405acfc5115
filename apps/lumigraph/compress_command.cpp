// SPDX-License-Identifier: MIT
// `lumigraph compress IN -o OUT --codec vq|bc1|bc3 [codec options]` and `lumigraph decompress IN -o OUT`.
#include "commands.h"
#include "option_values.h"

#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/sample_error.h"
#include "lumigraph/compress/vq_codec.h"
#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container.h"
#include "lumigraph/parallel/worker_pool.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace lumigraph::cli {
namespace {

struct CompressOptions {
    std::string input, output, codec, bc1_quality = "cluster", vq_block = "2x2x2x2";
    int codebook = 16384, refine = 2, beam = 4, split_iterations = 6;
    std::size_t train_blocks = 1 << 17;
    std::uint64_t seed = 1;
    bool zstd = false;
    int threads = 0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Bc1Quality bc1_quality_option(const std::string& text) {
    if (text == "range") return Bc1Quality::range;
    if (text == "cluster") return Bc1Quality::cluster;
    if (text == "iterative") return Bc1Quality::iterative;
    fail("--bc1-quality '{}': expected range, cluster or iterative", excerpt(text));
}

VqBlockShape vq_block_option(const std::string& text) {
    VqBlockShape b;
    char x1 = 0, x2 = 0, x3 = 0, tail = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c%d%c%d%c", &b.bt, &x1, &b.bs, &x2, &b.bv, &x3, &b.bu, &tail) != 7 ||
        x1 != 'x' || x2 != 'x' || x3 != 'x')
        fail("--vq-block '{}': expected BTxBSxBVxBU, e.g. 2x2x2x2", excerpt(text));
    return b;
}

void run_compress(const CompressOptions& o) {
    const bool vq = o.codec == "vq";
    if (!vq && o.codec != "bc1" && o.codec != "bc3") fail("--codec '{}': expected vq, bc1 or bc3", excerpt(o.codec));
    Bc1Options bc1;
    VqOptions vq_options;
    if (vq) {
        vq_options.block = vq_block_option(o.vq_block);
        vq_options.codebook_size = o.codebook;
        vq_options.train_blocks = o.train_blocks;
        vq_options.refine_iterations = o.refine;
        vq_options.split_iterations = o.split_iterations;
        vq_options.beam = o.beam;
        vq_options.seed = o.seed;
        vq_options.zstd_indices = o.zstd;
        validate_vq_options(vq_options, "compress --codec vq");
    } else {
        bc1.quality = bc1_quality_option(o.bc1_quality);
    }
    check_outputs({o.output}, {o.input});
    WorkerPool pool(threads_option(o.threads));
    const LightField raw = read_light_field(o.input, pool.thread_count());

    std::vector<CompressedSlab> slabs;
    const auto encode_start = std::chrono::steady_clock::now();
    for (const Slab& slab : raw.slabs())
        slabs.push_back(vq                 ? encode_vq(slab, vq_options, pool)
                        : o.codec == "bc3" ? encode_bc3(slab, bc1, pool)
                                           : encode_bc1(slab, bc1, pool));
    const double encode_s = seconds_since(encode_start);
    write_compressed_light_field(o.output, slabs);

    // What the renderers will see: decode again and compare with the input's samples.
    const auto decode_start = std::chrono::steady_clock::now();
    std::vector<Slab> decoded;
    for (std::size_t i = 0; i < slabs.size(); ++i) decoded.push_back(decode_compressed_slab(slabs[i], pool, o.output));
    const double decode_s = seconds_since(decode_start);
    const ContainerInfo info = read_container_info(o.output);
    std::uint64_t stored = 0;
    for (std::uint64_t b : info.slab_stored_bytes) stored += b;
    const double texels = double(raw.sample_bytes() / sizeof(Rgba8));
    fmt::print("compressed {} -> {} with {} ({} threads): encode {:.2f} s, decode {:.3f} s ({:.1f} Mtexel/s)\n",
               o.input, o.output, info.slab_codecs.front(), pool.thread_count(), encode_s, decode_s,
               texels / decode_s / 1e6);
    fmt::print("  samples {} bytes raw, {} bytes compressed ({:.2f}:1; file {} bytes, {:.2f}:1)\n", raw.sample_bytes(),
               stored, double(raw.sample_bytes()) / double(stored), info.file_bytes,
               double(raw.sample_bytes()) / double(info.file_bytes));
    for (std::size_t i = 0; i < decoded.size(); ++i) {
        const SampleError e = sample_error(raw.slab(int(i)), decoded[i]);
        fmt::print("  slab {}: samples PSNR {:.2f} dB (RGB), largest channel error {}\n", i, e.rgb_psnr_db(),
                   e.max_difference);
    }
}

void run_decompress(const std::string& input, const std::string& output, int threads) {
    check_outputs({output}, {input});
    const LightField lf = read_light_field(input, threads_option(threads));
    write_light_field(output, lf);
    fmt::print("decompressed {} -> {} ({} bytes of samples)\n", input, output, lf.sample_bytes());
}

} // namespace

void add_compress_command(CLI::App& app) {
    auto o = std::make_shared<CompressOptions>();
    CLI::App* cmd = app.add_subcommand("compress", "compress a light field's samples (BC1 or vector quantisation)");
    cmd->add_option("input", o->input, "light field container (.h5)")->required();
    cmd->add_option("-o,--output", o->output, "compressed container to write")->required();
    cmd->add_option("--codec", o->codec,
                    "bc1 (S3TC DXT1, 8:1), bc3 (S3TC DXT5, 4:1, alpha kept) or vq (4D blocks, a trained codebook)")
        ->required();
    cmd->add_option("--bc1-quality", o->bc1_quality, "bc1, bc3: libsquish colour fit: range, cluster or iterative")
        ->capture_default_str();
    cmd->add_option("--vq-block", o->vq_block, "vq: block BTxBSxBVxBU (ST nodes along t, s; UV samples along v, u)")
        ->capture_default_str();
    cmd->add_option("--codebook", o->codebook, "vq: codewords, a power of two 2..65536")->capture_default_str();
    cmd->add_option("--train-blocks", o->train_blocks, "vq: blocks sampled to train the codebook")
        ->capture_default_str();
    cmd->add_option("--split-iterations", o->split_iterations, "vq: 2-means iterations per tree node")
        ->capture_default_str();
    cmd->add_option("--refine", o->refine, "vq: Lloyd iterations on the finished codebook")->capture_default_str();
    cmd->add_option("--beam", o->beam, "vq: tree nodes kept per level when searching (1..64)")->capture_default_str();
    cmd->add_option("--seed", o->seed, "vq: seed of the training sample")->capture_default_str();
    cmd->add_flag("--zstd", o->zstd, "vq: store the indices zstd-coded");
    cmd->add_option("--threads", o->threads, "worker threads (0 = all hardware threads)")->capture_default_str();
    cmd->callback([o] { run_compress(*o); });
}

void add_decompress_command(CLI::App& app) {
    auto input = std::make_shared<std::string>();
    auto output = std::make_shared<std::string>();
    auto threads = std::make_shared<int>(0);
    CLI::App* cmd = app.add_subcommand("decompress", "write a compressed light field's decoded samples as raw RGBA8");
    cmd->add_option("input", *input, "compressed container (.h5)")->required();
    cmd->add_option("-o,--output", *output, "raw container to write")->required();
    cmd->add_option("--threads", *threads, "worker threads (0 = all hardware threads)")->capture_default_str();
    cmd->callback([input, output, threads] { run_decompress(*input, *output, *threads); });
}

} // namespace lumigraph::cli
