// SPDX-License-Identifier: MIT
// Clean stops on Ctrl-C.
#include "lumigraph/core/interrupt.h"

#include <atomic>
#include <csignal>
#include <unistd.h>

namespace lumigraph {
namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_signal(int signal) {
    if (g_interrupted.exchange(true)) {
        // Second signal: the user insists. Leave without unwinding (outputs are only ever renamed when complete).
        ::_exit(128 + signal);
    }
}

} // namespace

bool interrupt_requested() {
    return g_interrupted.load(std::memory_order_relaxed);
}
void request_interrupt() {
    g_interrupted.store(true);
}
void clear_interrupt() {
    g_interrupted.store(false);
}

void install_interrupt_handlers() {
    struct sigaction action = {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

void throw_if_interrupted(std::string_view what) {
    if (interrupt_requested()) throw Interrupted(fmt::format("interrupted: {}", what));
}

} // namespace lumigraph
