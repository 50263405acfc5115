// SPDX-License-Identifier: MIT
// The CLI's subcommands, one file each; each adds itself to the app and runs from its callback.
#pragma once

#include <CLI/CLI.hpp>

namespace lumigraph::cli {


} // namespace lumigraph::cli
