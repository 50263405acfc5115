// SPDX-License-Identifier: MIT
// Expecting a lumigraph::Error that names what was wrong.
#pragma once

#include "lumigraph/core/error.h"

#include <gtest/gtest.h>

#include <string>

namespace lumigraph::test {

/// Runs `f` and expects a lumigraph::Error whose message contains `path`.
template <typename F> void expect_error_naming(const std::string& path, F&& f) {
    try {
        f();
        ADD_FAILURE() << "no error for " << path;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

} // namespace lumigraph::test
