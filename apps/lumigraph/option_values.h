// SPDX-License-Identifier: MIT
// Values the subcommands share, parsed once: a basis, a WxH pair, and every method's own options as flags.
#pragma once

#include "lumigraph/lightfield/basis.h"
#include "lumigraph/lightfield/light_field.h"
#include "lumigraph/render/method_spec.h"
#include "lumigraph/render/renderer.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace lumigraph::cli {

/// The basis `text` names; throws lumigraph::Error naming `option` and listing the bases otherwise.
Basis basis_option(const std::string& text, const char* option = "--basis");
/// `--depth plane|stored`; with `stored`, `light_field` (read from `file`) must hold depth maps.
DepthSource depth_source_option(const std::string& text, const LightField& light_field, const std::string& file);
/// The help of a subcommand's --depth-vote (RenderOptions::depth_vote_radius), which applies `when` ("--depth stored").
std::string depth_vote_help(const char* when);
/// `radius` if it is a vote's radius (check_render_options), else throws lumigraph::Error naming --depth-vote.
int depth_vote_option(int radius);

/// The method `name` (--method); throws lumigraph::Error naming --method and listing the methods otherwise.
const MethodSpec& method_option(const std::string& name);

/// "AxB" (a size WxH, node counts NSxNT) with both numbers in lo..hi; throws lumigraph::Error naming `option`.
struct CountPair {
    int a = 0, b = 0;
};
CountPair count_pair_option(const std::string& text, const char* option, int lo, int hi, const char* example);

/// --memory-limit BYTES (a whole number, or with a K, M or G suffix: KiB, MiB, GiB); 0 for "" (no limit). Throws
/// lumigraph::Error naming --memory-limit if it is not a positive size.
std::uint64_t memory_limit_option(const std::string& text);

/// The pool size for --threads `requested` (0 = all hardware threads); the error names --threads.
int threads_option(int requested);

/// --decode whole|tiles and --decode-budget MiB: how a compressed container's samples reach rt and sw
/// (render/decoded/renderable_light_field.h).
struct DecodeFlags {
    std::string mode = "tiles";
    double budget_mib = 0; ///< 0: default_decode_budget_mib
    void add_to(CLI::App& cmd);
    /// The budget in bytes; throws lumigraph::Error naming --decode-budget if it is not positive and finite.
    std::size_t budget_bytes() const;
};

/// The methods' own options as command-line flags: each option once (--pipes, --sw-scale, ...), whichever methods
/// declare it, so a method added to the registry brings its flags with it.
class MethodFlags {
  public:
    /// The options of every method in `methods`.
    explicit MethodFlags(const std::vector<MethodSpec>& methods);
    void add_to(CLI::App& cmd);
    /// The values given for `method`; throws lumigraph::Error naming the flag if one fails its spec, or if one given
    /// does not belong to the method unless `skip_foreign` (a command that runs several methods).
    MethodOptions values_for(const MethodSpec& method, bool skip_foreign = false) const;

  private:
    struct Flag {
        OptionSpec spec;
        std::vector<std::string> methods;
        double value = 0;
        CLI::Option* option = nullptr;
    };
    std::map<std::string, Flag> m_flags;
};

} // namespace lumigraph::cli
