// SPDX-License-Identifier: MIT
// The CLI's subcommands, one file each; each adds itself to the app and runs from its callback.
#pragma once

#include <CLI/CLI.hpp>

namespace lumigraph::cli {

void add_bench_command(CLI::App& app);
void add_path_command(CLI::App& app);
void add_render_command(CLI::App& app);


} // namespace lumigraph::cli
