// SPDX-License-Identifier: MIT
// The SIGINT hand-over between Python and the library, and the error translation.
#include "call_guard.h"

#include <csignal>
#include <mutex>

namespace lumigraph::python {
namespace {

std::mutex g_scope_mutex;
int g_scopes = 0;                 ///< InterruptScopes alive, on all threads
bool g_installed = false;         ///< our handler is in place
bool g_any_reported = false;      ///< some scope since the first reported the interrupt
struct sigaction g_python_action; ///< what was there before (Python's handler)

extern "C" void on_sigint(int) {
    request_interrupt(); // an atomic store: async-signal-safe
}

} // namespace

InterruptScope::InterruptScope() {
    const std::lock_guard lock(g_scope_mutex);
    if (g_scopes++ > 0) return;
    clear_interrupt();
    g_any_reported = false;
    struct sigaction current = {};
    sigaction(SIGINT, nullptr, &current);
    // A program that ignores SIGINT keeps ignoring it.
    if (current.sa_handler == SIG_IGN) return;
    struct sigaction ours = {};
    ours.sa_handler = on_sigint;
    sigemptyset(&ours.sa_mask);
    sigaction(SIGINT, &ours, &g_python_action);
    g_installed = true;
}

InterruptScope::~InterruptScope() {
    const std::lock_guard lock(g_scope_mutex);
    g_any_reported = g_any_reported || m_reported;
    if (--g_scopes > 0) return;
    if (g_installed) sigaction(SIGINT, &g_python_action, nullptr);
    g_installed = false;
    // A Ctrl-C that arrived after the work's last check: hand it to Python, which raises KeyboardInterrupt.
    if (interrupt_requested() && !g_any_reported) PyErr_SetInterrupt();
    clear_interrupt();
}

void raise_python_error(PyObject* type, const std::string& message) {
    PyErr_SetString(type, message.c_str());
    throw pybind11::error_already_set();
}

std::string one_line(std::string text) {
    for (char& c : text)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
    return text;
}

} // namespace lumigraph::python
