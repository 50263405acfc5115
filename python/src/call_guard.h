// SPDX-License-Identifier: MIT
// Runs library work with the GIL released and Ctrl-C routed to the library's interrupt flag, and turns the
// library's errors into Python exceptions with the same one-line message.
#pragma once

#include "lumigraph/core/error.h"
#include "lumigraph/core/interrupt.h"

#include <pybind11/pybind11.h>

#include <new>
#include <string>
#include <utility>

namespace lumigraph::python {

/// Notes which thread is Python's main thread (call once, at import).
void remember_main_thread();

/// What a lumigraph::Error becomes: ValueError for bad arguments, OSError where a file is read or written.
enum class ErrorKind { value, os };

/// While alive (on any thread), SIGINT sets the library's interrupt flag instead of Python's, so that work running
/// without the GIL stops at its next check. Nested and concurrent scopes share one handler; the last to end puts
/// Python's handler back and, unless a call on the main thread reported the Ctrl-C as KeyboardInterrupt, hands it
/// to Python (PyErr_SetInterrupt): it is not lost, and the main thread sees it as it would without us. Make it with
/// the GIL held.
class InterruptScope {
  public:
    InterruptScope();
    ~InterruptScope();
    InterruptScope(const InterruptScope&) = delete;
    InterruptScope& operator=(const InterruptScope&) = delete;
    /// This call reported the interrupt (as KeyboardInterrupt): the last scope need not re-raise it.
    void reported() { m_reported = true; }

  private:
    bool m_reported = false;
    bool m_main_thread = false;
};

/// How many InterruptScopes are alive now, on all threads (tests wait for a call to be under way).
int interrupt_scopes();

/// Sets the Python error for a failure caught while the GIL was released, and throws error_already_set.
[[noreturn]] void raise_python_error(PyObject* type, const std::string& message);

/// One line: control bytes (newlines in user paths) become spaces, as the CLI prints them.
std::string one_line(std::string text);

/// `work()` with the GIL released and Ctrl-C routed to the library; lumigraph::Interrupted becomes
/// KeyboardInterrupt, lumigraph::Error the exception `kind` names, std::bad_alloc MemoryError. `work` must not touch
/// Python objects.
template <typename Work> auto without_gil(ErrorKind kind, Work&& work) -> decltype(work()) {
    PyObject* type = nullptr;
    std::string message;
    {
        InterruptScope interrupts;
        pybind11::gil_scoped_release release;
        try {
            return std::forward<Work>(work)();
        } catch (const Interrupted& e) {
            interrupts.reported();
            type = PyExc_KeyboardInterrupt;
            message = e.what();
        } catch (const Error& e) {
            type = kind == ErrorKind::os ? PyExc_OSError : PyExc_ValueError;
            message = e.what();
        } catch (const std::bad_alloc&) {
            type = PyExc_MemoryError;
            message = "out of memory";
        }
    }
    raise_python_error(type, one_line(std::move(message)));
}

/// The same for work that needs the GIL (it touches Python objects) but may throw lumigraph::Error.
template <typename Work> auto with_gil(ErrorKind kind, Work&& work) -> decltype(work()) {
    try {
        return std::forward<Work>(work)();
    } catch (const Interrupted& e) {
        raise_python_error(PyExc_KeyboardInterrupt, one_line(e.what()));
    } catch (const Error& e) {
        raise_python_error(kind == ErrorKind::os ? PyExc_OSError : PyExc_ValueError, one_line(e.what()));
    }
}

} // namespace lumigraph::python
