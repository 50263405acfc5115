// SPDX-License-Identifier: MIT
// The SIGINT hand-over between Python and the library, and the error translation.
#include "call_guard.h"

#include <atomic>
#include <csignal>
#include <mutex>

namespace lumigraph::python {
namespace {

std::mutex g_scope_mutex;
int g_scopes = 0;                 ///< InterruptScopes alive, on all threads
bool g_installed = false;         ///< our handler is in place
bool g_main_reported = false;     ///< a scope on the main thread reported the interrupt
struct sigaction g_python_action; ///< what was there before (Python's handler)

extern "C" void on_sigint(int) {
    request_interrupt(); // an atomic store: async-signal-safe
}

std::atomic<unsigned long> g_main_thread{0}; ///< Python's ident of the main thread, set at import

bool on_main_thread() {
    return PyThread_get_thread_ident() == g_main_thread.load(std::memory_order_relaxed);
}

} // namespace

void remember_main_thread() {
    g_main_thread = pybind11::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
}

InterruptScope::InterruptScope() : m_main_thread(on_main_thread()) {
    const std::lock_guard lock(g_scope_mutex);
    if (g_scopes++ > 0) return;
    clear_interrupt();
    g_main_reported = false;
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
    g_main_reported = g_main_reported || (m_reported && m_main_thread);
    if (--g_scopes > 0) return;
    if (g_installed) sigaction(SIGINT, &g_python_action, nullptr);
    g_installed = false;
    // A Ctrl-C that arrived after the work's last check: hand it to Python, which raises KeyboardInterrupt.
    if (interrupt_requested() && !g_main_reported) PyErr_SetInterrupt();
    clear_interrupt();
}

int interrupt_scopes() {
    const std::lock_guard lock(g_scope_mutex);
    return g_scopes;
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
