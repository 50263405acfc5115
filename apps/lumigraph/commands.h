// SPDX-License-Identifier: MIT
// The CLI's subcommands, one file each; each adds itself to the app and runs from its callback.
#pragma once

#include <CLI/CLI.hpp>

namespace lumigraph::cli {

/// `lumigraph info FILE [--json]`: a container's schema version, slab geometry and sizes.
void add_info_command(CLI::App& app);

} // namespace lumigraph::cli
