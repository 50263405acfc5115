// SPDX-License-Identifier: MIT
// Values the subcommands share.
#include "option_values.h"

#include "lumigraph/core/error.h"
#include "lumigraph/parallel/worker_pool.h"
#include "lumigraph/render/decoded/decoded_tile_cache.h"
#include "lumigraph/render/renderer_registry.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace lumigraph::cli {

const MethodSpec& method_option(const std::string& name) {
    for (const MethodSpec& m : renderer_methods())
        if (m.name == name) return m;
    fail("--method '{}' is not one of: {}", name, renderer_method_names());
}

DepthSource depth_source_option(const std::string& text, const LightField& light_field, const std::string& file) {
    if (text == "plane") return DepthSource::plane;
    if (text != "stored") fail("--depth '{}' is not one of: plane, stored", text);
    if (light_field.has_depth_maps()) return DepthSource::stored;
    fail("--depth stored: {} has no depth maps (make them with `synth --depth` or `lumigraph depth`)", file);
}

std::string depth_vote_help(const char* when) {
    return fmt::format("{}: nodes within this many ST spacings vote on each ray's surface (1..{}; 0 = from the depth "
                       "maps' origin: {} for ray-traced ones, which it places silhouettes closer from, else {}, which "
                       "is faster; docs/depth.md)",
                       when, max_depth_vote_radius, ray_traced_depth_vote_radius, default_depth_vote_radius);
}

int depth_vote_option(int radius) {
    RenderOptions options;
    options.depth_vote_radius = radius;
    check_render_options(options);
    return radius;
}

Basis basis_option(const std::string& text, const char* option) {
    const auto basis = parse_basis(text);
    if (!basis) fail("{} '{}' is not one of: {}", option, text, basis_names());
    return *basis;
}

CountPair count_pair_option(const std::string& text, const char* option, int lo, int hi, const char* example) {
    CountPair p;
    char x = 0, extra = 0;
    if (std::sscanf(text.c_str(), "%d%c%d%c", &p.a, &x, &p.b, &extra) != 3 || x != 'x')
        fail("{} '{}': expected two numbers AxB, e.g. {}", option, text, example);
    if (p.a < lo || p.a > hi || p.b < lo || p.b > hi)
        fail("{} {}: each number must be in {}..{}", option, text, lo, hi);
    return p;
}

void DecodeFlags::add_to(CLI::App& cmd) {
    cmd.add_option("--decode", mode,
                   "compressed containers, rt and sw: 'tiles' decodes only the row bands each frame reads (a cache "
                   "under --decode-budget), 'whole' decodes every slab at load")
        ->capture_default_str();
    cmd.add_option("--decode-budget", budget_mib,
                   fmt::format("MiB of decoded bands the tile cache keeps between frames (default {:g})",
                               default_decode_budget_mib));
}

std::size_t DecodeFlags::budget_bytes() const {
    const double mib = budget_mib == 0 ? default_decode_budget_mib : budget_mib;
    if (!(mib > 0) || !std::isfinite(mib) || mib > 1 << 30)
        fail("--decode-budget {} is not a positive number of MiB", budget_mib);
    return std::size_t(mib * (1 << 20));
}

std::uint64_t memory_limit_option(const std::string& text) {
    if (text.empty()) return 0;
    std::size_t digits = 0;
    while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
    const std::string suffix = text.substr(digits);
    const int shift = suffix.empty() ? 0 : suffix == "K" ? 10 : suffix == "M" ? 20 : suffix == "G" ? 30 : -1;
    if (digits == 0 || digits > 12 || shift < 0)
        fail("--memory-limit {}: expected a number of bytes, optionally with K, M or G (e.g. 512M)", text);
    const std::uint64_t value = std::stoull(text.substr(0, digits));
    if (value > (std::uint64_t(1) << 50) >> shift) fail("--memory-limit {}: more than 1 PiB", text);
    const std::uint64_t bytes = value << shift;
    if (bytes == 0) fail("--memory-limit {}: must be more than 0 bytes", text);
    return bytes;
}

int threads_option(int requested) {
    if (requested < 0 || requested > WorkerPool::max_threads)
        fail("--threads {} is outside 0..{} (0 = all hardware threads)", requested, WorkerPool::max_threads);
    return WorkerPool::resolve_thread_count(requested);
}

MethodFlags::MethodFlags(const std::vector<MethodSpec>& methods) {
    for (const MethodSpec& m : methods)
        for (const OptionSpec& o : m.options) {
            Flag& f = m_flags[o.name];
            if (f.methods.empty()) f.spec = o;
            f.methods.push_back(m.name);
        }
}

void MethodFlags::add_to(CLI::App& cmd) {
    for (auto& [name, f] : m_flags) {
        f.value = f.spec.default_value;
        f.option = cmd.add_option("--" + name, f.value, f.spec.help)->capture_default_str();
        // The value is held as a double; the help names the kind the method declared.
        using K = OptionSpec::Kind;
        f.option->type_name(f.spec.kind == K::integer ? "INT" : f.spec.kind == K::flag ? "0|1" : "FLOAT");
    }
}

MethodOptions MethodFlags::values_for(const MethodSpec& method, bool skip_foreign) const {
    MethodOptions values;
    for (const auto& [name, f] : m_flags) {
        if (!f.option || f.option->count() == 0) continue;
        if (std::find(f.methods.begin(), f.methods.end(), method.name) == f.methods.end()) {
            if (skip_foreign) continue;
            fail("--{} is an option of method {}, not of {}", name, fmt::join(f.methods, ", "), method.name);
        }
        for (const OptionSpec& o : method.options)
            if (o.name == name)
                if (const auto p = o.problem(f.value)) fail("--{} {} {}", name, f.value, *p);
        values.set(name, f.value);
    }
    return values;
}

} // namespace lumigraph::cli
