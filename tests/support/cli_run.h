// SPDX-License-Identifier: MIT
// Run the lumigraph CLI, capturing its exit code and combined output; skip if it was not built.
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

/// Runs `command` through the shell, capturing its stdout and exit code.
inline CliResult run_command(const std::string& command) {
    CliResult r;
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) r.output.append(buffer, n);
    const int status = ::pclose(pipe);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

/// Runs `prefix LUMIGRAPH_CLI args redirect` through the shell (a prefix such as `timeout 60 ` bounds it).
inline CliResult run_cli(const std::string& args, const std::string& prefix = "",
                         const std::string& redirect = " 2>&1") {
    return run_command(prefix + "'" + LUMIGRAPH_CLI + "' " + args + redirect);
}

inline bool cli_built() {
    return std::filesystem::exists(LUMIGRAPH_CLI);
}

} // namespace lumigraph::test

/// Every test target depends on the CLI (tests/CMakeLists.txt), so a missing CLI is a failure, not a skip.
#define LUMIGRAPH_REQUIRE_CLI()                                                                                        \
    do {                                                                                                               \
        ASSERT_TRUE(::lumigraph::test::cli_built()) << "lumigraph CLI not built at " << LUMIGRAPH_CLI;                 \
    } while (0)
