// SPDX-License-Identifier: MIT
// Clean stops on Ctrl-C: a flag set by SIGINT/SIGTERM that long-running work polls between blocks.
#pragma once

#include "lumigraph/core/error.h"

#include <string_view>

namespace lumigraph {

/// Thrown when work stopped because an interrupt was requested; the CLI exits with 130.
class Interrupted : public Error {
  public:
    using Error::Error;
};

/// True once SIGINT or SIGTERM arrived (after install_interrupt_handlers) or request_interrupt() was called.
bool interrupt_requested();
void request_interrupt();
void clear_interrupt();
/// Routes SIGINT and SIGTERM to the flag. A second signal ends the process at once.
void install_interrupt_handlers();
/// Throws Interrupted("interrupted: <what>") if an interrupt was requested.
void throw_if_interrupted(std::string_view what);

} // namespace lumigraph
