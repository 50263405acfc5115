// SPDX-License-Identifier: MIT
// The camera options every camera-taking subcommand accepts: --camera FILE or --eye/--look-at/--up/--fov/--size.
#pragma once

#include "lumigraph/core/camera.h"

#include <CLI/CLI.hpp>

#include <string>

namespace lumigraph::cli {

struct CameraOptions {
    std::string camera_file;
    std::string eye, look_at, up = "0,1,0";
    double fov_deg = 36.0;
    std::string size;

    /// Adds the options to `cmd`.
    void add_to(CLI::App& cmd);
    /// True if any camera was given.
    bool given() const { return !camera_file.empty() || !eye.empty(); }
    /// The camera the options describe; throws lumigraph::Error naming the bad option.
    Camera resolve() const;
};

} // namespace lumigraph::cli
