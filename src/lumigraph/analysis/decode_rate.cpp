// SPDX-License-Identifier: MIT
#include "lumigraph/analysis/decode_rate.h"

#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/compressed_rows.h"
#include "lumigraph/compress/vq_codec.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/parallel/guided_for.h"
#include "lumigraph/render/decoded/decoded_tile_cache.h"
#include "lumigraph/render/decoded/frame_bands.h"
#include "lumigraph/render/tiled/tile_layout.h"
#include "lumigraph/synth/scene.h"
#include "lumigraph/synth/synthesize.h"

#include <algorithm>
#include <chrono>

namespace lumigraph {

std::vector<CodecDecodeRate> measure_decode_rates(WorkerPool& pool, int repeats) {
    const SlabGeometry g = benchmark_slab_geometry(16, 16, 128, 128);
    const LightField lf = synthesize_light_field(*make_scene("fruit"), {g}, pool);
    Bc1Options fast;
    fast.quality = Bc1Quality::range; // the fit changes the bytes, not the decoder's work
    VqOptions vq;
    vq.codebook_size = 1024;
    vq.train_blocks = 1 << 14;
    const std::vector<std::pair<std::string, CompressedSlab>> slabs{{"bc1", encode_bc1(lf.slab(0), fast, pool)},
                                                                    {"bc3", encode_bc3(lf.slab(0), fast, pool)},
                                                                    {"vq", encode_vq(lf.slab(0), vq, pool)}};
    const int rows = default_rows_per_band(g); // the cache's unit of work
    const int bands = (g.nv + rows - 1) / rows;
    std::vector<Rgba8> out(g.sample_count());
    std::vector<CodecDecodeRate> rates;
    for (const auto& [name, slab] : slabs) {
        std::vector<double> seconds;
        for (int r = 0; r < std::max(1, repeats); ++r) {
            const auto start = std::chrono::steady_clock::now();
            guided_for(pool, std::size_t(g.ns) * g.nt * bands, [&](std::size_t item, int) {
                const int band = int(item % std::size_t(bands));
                const std::size_t node = item / std::size_t(bands);
                decode_node_rows(slab, int(node % std::size_t(g.ns)), int(node / std::size_t(g.ns)), band * rows,
                                 std::min(g.nv, (band + 1) * rows), out.data() + node * g.node_pixels());
            });
            seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        std::sort(seconds.begin(), seconds.end());
        rates.push_back({name, double(g.sample_count()) / 1e6 / seconds[seconds.size() / 2]});
    }
    return rates;
}

std::vector<double> rt_new_band_megatexels(const std::vector<SlabGeometry>& slabs, const std::vector<Camera>& cameras,
                                           Basis basis) {
    std::vector<int> rows;
    for (const SlabGeometry& g : slabs) rows.push_back(default_rows_per_band(g));
    const TileLayout layout = TileLayout::row_bands(slabs, rows);
    std::vector<std::uint8_t> seen(layout.tile_count(), 0);
    std::vector<double> out;
    for (const Camera& c : cameras) {
        double texels = 0;
        for (const std::size_t b : rt_frame_bands(slabs, layout, c, basis)) {
            if (seen[b]) continue;
            seen[b] = 1;
            const TileAddress a = layout.locate(b);
            const TileGrid& v = layout.v_grid(a.slab);
            texels += double(v.own_end(a.ty) - v.begin(a.ty)) * slabs[std::size_t(a.slab)].nu;
        }
        out.push_back(texels / 1e6);
    }
    return out;
}

} // namespace lumigraph
