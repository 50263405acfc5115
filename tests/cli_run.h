// SPDX-License-Identifier: MIT
// Test helper: run the lumigraph CLI, capturing its exit code and combined output; skip if it was not built.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace lumigraph::test {

struct CliResult {
    int exit_code = -1;
    std::string output; ///< stdout and stderr together
};

/// Runs `LUMIGRAPH_CLI args 2>&1` through the shell.
inline CliResult run_cli(const std::string& args) {
    CliResult r;
    std::FILE* pipe = ::popen((std::string("'") + LUMIGRAPH_CLI + "' " + args + " 2>&1").c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    const int status = ::pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

inline bool cli_built() { return std::filesystem::exists(LUMIGRAPH_CLI); }

} // namespace lumigraph::test

/// Skips the test (with the reason) when the CLI has not been built, e.g. before the container code is merged.
#define LUMIGRAPH_REQUIRE_CLI()                                                                                \
    do {                                                                                                       \
        if (!::lumigraph::test::cli_built()) GTEST_SKIP() << "lumigraph CLI not built at " << LUMIGRAPH_CLI;   \
    } while (0)
