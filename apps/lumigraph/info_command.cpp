// SPDX-License-Identifier: MIT
// `lumigraph info FILE [--json]`: what a light field container holds, read without loading its samples.
#include "commands.h"

#include "lumigraph/core/json_file.h"
#include "lumigraph/io/container.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <string>

namespace lumigraph::cli {
namespace {

struct InfoOptions {
    std::string file;
    bool json = false;
};

std::string bytes_text(std::uint64_t bytes) {
    return fmt::format("{:.1f} MiB ({} bytes)", double(bytes) / (1 << 20), bytes);
}

nlohmann::json info_json(const std::string& file, const ContainerInfo& info) {
    nlohmann::json slabs = nlohmann::json::array();
    for (std::size_t i = 0; i < info.slabs.size(); ++i) {
        const SlabGeometry& g = info.slabs[i];
        const auto m = g.world_from_slab.to_matrix();
        nlohmann::json rows = nlohmann::json::array();
        for (int r = 0; r < 3; ++r) rows.push_back({m[4 * r], m[4 * r + 1], m[4 * r + 2], m[4 * r + 3]});
        slabs.push_back(
            {{"ns", g.ns},
             {"nt", g.nt},
             {"nu", g.nu},
             {"nv", g.nv},
             {"st_extent", {g.st.x0, g.st.x1, g.st.y0, g.st.y1}},
             {"uv_extent", {g.uv.x0, g.uv.x1, g.uv.y0, g.uv.y1}},
             {"st_z", g.st_z},
             {"world_from_slab", rows},
             {"sample_bytes", g.sample_bytes()},
             {"codec", info.slab_codecs[i]},
             {"ratio", double(g.sample_bytes()) / double(std::max<std::uint64_t>(1, info.slab_stored_bytes[i]))},
             {"stored_bytes", info.slab_stored_bytes[i]},
             {"depth", bool(info.slab_has_depth[i])},
             {"depth_origin", info.slab_has_depth[i] ? nlohmann::json(depth_origin_name(info.slab_depth_origins[i]))
                                                     : nlohmann::json(nullptr)}});
    }
    return {{"file", utf8_or_escaped(file)},
            {"schema_version", info.schema_version},
            {"file_bytes", info.file_bytes},
            {"sample_bytes", info.sample_bytes},
            {"ratio", double(info.sample_bytes) / double(std::max<std::uint64_t>(1, info.file_bytes))},
            {"slabs", slabs}};
}

void print_text(const std::string& file, const ContainerInfo& info) {
    fmt::print("{}: lumigraph light field, schema version {}, {} slab{}\n", file, info.schema_version,
               info.slabs.size(), info.slabs.size() == 1 ? "" : "s");
    fmt::print("  on disk:   {}\n  in memory: {}\n", bytes_text(info.file_bytes), bytes_text(info.sample_bytes));
    fmt::print("  ratio:     {:.2f}:1 (samples in memory to file size)\n",
               double(info.sample_bytes) / double(std::max<std::uint64_t>(1, info.file_bytes)));
    for (std::size_t i = 0; i < info.slabs.size(); ++i) {
        const SlabGeometry& g = info.slabs[i];
        const auto m = g.world_from_slab.to_matrix();
        fmt::print("slab {}:\n", i);
        fmt::print("  resolution      ns x nt x nu x nv = {} x {} x {} x {}\n", g.ns, g.nt, g.nu, g.nv);
        fmt::print("  ST extent       s [{}, {}] x t [{}, {}] at z = st_z = {}\n", g.st.x0, g.st.x1, g.st.y0, g.st.y1,
                   g.st_z);
        fmt::print("  UV extent       u [{}, {}] x v [{}, {}] at z = 0\n", g.uv.x0, g.uv.x1, g.uv.y0, g.uv.y1);
        fmt::print("  world_from_slab");
        for (int r = 0; r < 3; ++r)
            fmt::print("{}[{:>10.6g} {:>10.6g} {:>10.6g} | {:>10.6g}]\n", r == 0 ? " " : "                  ", m[4 * r],
                       m[4 * r + 1], m[4 * r + 2], m[4 * r + 3]);
        fmt::print("  samples         {} in memory, {} on disk\n", bytes_text(g.sample_bytes()),
                   bytes_text(info.slab_stored_bytes[i]));
        fmt::print("  codec           {} ({:.2f}:1 on disk)\n", info.slab_codecs[i],
                   double(g.sample_bytes()) / double(std::max<std::uint64_t>(1, info.slab_stored_bytes[i])));
        fmt::print("  depth           {}\n",
                   info.slab_has_depth[i] ? fmt::format("float32 [{}, {}, {}, {}] (slab-space z per sample), {}", g.nt,
                                                        g.ns, g.nv, g.nu, depth_origin_name(info.slab_depth_origins[i]))
                                          : std::string("none"));
    }
}

} // namespace

void add_info_command(CLI::App& app) {
    auto options = std::make_shared<InfoOptions>();
    CLI::App* cmd = app.add_subcommand("info", "describe a light field container (geometry, sizes)");
    cmd->add_option("file", options->file, "light field container (.h5)")->required();
    cmd->add_flag("--json", options->json, "print one JSON object instead of text");
    cmd->callback([options] {
        const ContainerInfo info = read_container_info(options->file);
        if (options->json)
            std::puts(info_json(options->file, info).dump(2).c_str());
        else
            print_text(options->file, info);
    });
}

} // namespace lumigraph::cli
