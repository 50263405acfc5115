// SPDX-License-Identifier: MIT
// Runs a check in a forked child process, so that a crash inside a third-party library cannot take the caller
// down.
#pragma once

#include <chrono>
#include <functional>
#include <string>

namespace lumigraph::detail {

/// How an isolated check ended.
enum class IsolatedOutcome {
    passed,          ///< the check returned normally
    failed,          ///< the check threw lumigraph::Error; `message` holds its text
    library_crashed, ///< a fatal signal with the program counter inside the named library
    crashed,         ///< any other abnormal end: a signal elsewhere, a sanitizer report, an unexpected exit status
    hung,            ///< no result within the time limit; killed with SIGKILL and reaped
};

struct IsolatedResult {
    IsolatedOutcome outcome = IsolatedOutcome::crashed;
    std::string message; ///< the Error text for `failed`; what happened otherwise (signal, exit status)
};

/// The wall-clock time run_isolated waits for a child that has not used up its CPU time: a backstop for a child
/// blocked without computing, far enough past the CPU limit that a loaded machine does not reach it first.
constexpr std::chrono::milliseconds isolated_wall_limit(std::chrono::milliseconds cpu_limit) {
    return 8 * cpu_limit;
}

/// Runs `check` in a child made with fork() and waits for it until the child has used `time_limit` of CPU time
/// (its clock_getcpuclockid; the wall clock where that cannot be read), or isolated_wall_limit(time_limit) of
/// wall-clock time: then the child is killed (SIGKILL) and reaped. The child never returns: it ends with _exit (no
/// atexit handlers, no destructors, no stdio flush), after reporting through a pipe. `library` is a substring of the
/// shared object's file name (e.g. "libhdf5") used to tell crashes inside that library from crashes in our code. The
/// caller must make sure no other thread holds a lock that `check` needs (the child has only the calling thread); see
/// docs/container.md for the HDF5 reasoning. Throws lumigraph::Error only if fork, pipe or poll fail.
IsolatedResult run_isolated(const std::function<void()>& check, const char* library,
                            std::chrono::milliseconds time_limit);

} // namespace lumigraph::detail
