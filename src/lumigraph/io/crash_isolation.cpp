// SPDX-License-Identifier: MIT
// fork()-based isolation of checks that call into libraries which may crash on bad input.
#include "lumigraph/io/crash_isolation.h"

#include "lumigraph/core/error.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <dlfcn.h>
#include <execinfo.h>
#include <fcntl.h>
#include <optional>
#include <poll.h>
#include <sys/wait.h>
#include <ucontext.h>
#include <unistd.h>

// AddressSanitizer builds (gcc defines __SANITIZE_ADDRESS__, clang has __has_feature).
#if defined(__SANITIZE_ADDRESS__)
#define LUMIGRAPH_HAS_SANITIZERS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LUMIGRAPH_HAS_SANITIZERS 1
#endif
#endif
#ifdef LUMIGRAPH_HAS_SANITIZERS
#include <sanitizer/common_interface_defs.h>
#endif

namespace lumigraph::detail {
namespace {

using Clock = std::chrono::steady_clock;

// Child exit codes. 1 is left to sanitizers (their default exit code after a report).
constexpr int exit_passed = 0;
constexpr int exit_failed = 2;
constexpr int exit_library_crash = 3;
constexpr int exit_other_crash = 4;
constexpr int exit_unknown_exception = 5;

// Set in the child only, before the handlers are installed.
const char* g_library = nullptr;
int g_report_fd = -1;

// The child's first byte when a sanitizer starts a report: symbolising it can take longer than the check's
// limit, so the parent then waits up to report_time_limit for the child to end instead.
constexpr char marker_sanitizer_report = 'R';
constexpr auto report_time_limit = std::chrono::seconds(60);

// How often the parent reads the child's CPU clock while it waits.
constexpr auto cpu_poll_interval = std::chrono::milliseconds(20);

const void* program_counter(const void* context) {
    const auto* uc = static_cast<const ucontext_t*>(context);
#if defined(__x86_64__)
    return reinterpret_cast<const void*>(uc->uc_mcontext.gregs[REG_RIP]);
#elif defined(__aarch64__)
    return reinterpret_cast<const void*>(uc->uc_mcontext.pc);
#else
    (void)uc;
    return nullptr;
#endif
}

bool in_library(const void* pc) {
    Dl_info info{};
    return pc && dladdr(pc, &info) != 0 && info.dli_fname && std::strstr(info.dli_fname, g_library);
}

// Whether the library is on the current call stack: then the crash happened inside a call into it (in its own
// code or in libc or a sanitizer interceptor it called: HDF5 crashes inside memcpy). Our code gives the
// library no callbacks that could crash. dladdr and backtrace are not formally async-signal-safe, but this
// process has one thread and ends here whatever happens; the unwinder was loaded before the fork.
bool library_on_stack(const void* pc) {
    if (in_library(pc)) return true;
    void* frames[64];
    const int n = backtrace(frames, 64);
    for (int i = 0; i < n; ++i)
        if (in_library(frames[i])) return true;
    return false;
}

extern "C" void on_fatal_signal(int, siginfo_t*, void* context) {
    _exit(library_on_stack(program_counter(context)) ? exit_library_crash : exit_other_crash);
}

#ifdef LUMIGRAPH_HAS_SANITIZERS
// Sanitizer builds: a report (a heap over-read inside HDF5, say) ends the child through this callback. A
// report with the library on the stack is the library's; any other keeps the sanitizers' exit status (1):
// ours.
extern "C" void on_sanitizer_death() {
    if (library_on_stack(nullptr)) _exit(exit_library_crash);
}
#endif

void write_all(int fd, const char* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;
        data += n;
        size -= std::size_t(n);
    }
}

[[noreturn]] void run_child(int out, const std::function<void()>& check, const char* library,
                            std::chrono::milliseconds time_limit) {
    g_library = library;
    g_report_fd = out;
    // The handler runs on its own stack, so a stack overflow (runaway recursion in the library) is classified
    // too.
    static char signal_stack[64 * 1024];
    stack_t alternate{};
    alternate.ss_sp = signal_stack;
    alternate.ss_size = sizeof signal_stack;
    sigaltstack(&alternate, nullptr);
    struct sigaction action {};
    action.sa_sigaction = on_fatal_signal;
    action.sa_flags = SA_SIGINFO | SA_RESETHAND | SA_ONSTACK;
    sigemptyset(&action.sa_mask);
    for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT}) sigaction(s, &action, nullptr);
#ifdef LUMIGRAPH_HAS_SANITIZERS
    __sanitizer_set_death_callback(on_sanitizer_death);
#endif
    std::signal(SIGINT, SIG_IGN);  // Ctrl-C is the parent's business; the child finishes its few ms of work
    std::signal(SIGALRM, SIG_DFL); // the parent's handler (libFuzzer's timeout, say) must not run here
    // The parent kills the child at the limit; this alarm, a second after the wall-clock one, ends it should the
    // parent be gone.
    alarm(unsigned(std::chrono::ceil<std::chrono::seconds>(isolated_wall_limit(time_limit)).count()) + 1);
    int code = exit_passed;
    std::string message;
    try {
        check();
    } catch (const Error& e) {
        code = exit_failed;
        message = e.what();
    } catch (const std::exception& e) {
        code = exit_unknown_exception;
        message = e.what();
    } catch (...) {
        code = exit_unknown_exception;
    }
    // One marker byte, so the parent can tell the outcome even where waitpid cannot (SIGCHLD ignored), and
    // the message's length, so it knows the report is whole before the child has finished exiting.
    const char marker = code == exit_passed ? 'P' : code == exit_failed ? 'F' : 'X';
    const std::uint64_t length = message.size();
    write_all(out, &marker, 1);
    write_all(out, reinterpret_cast<const char*>(&length), sizeof length);
    write_all(out, message.data(), message.size());
    _exit(code);
}

constexpr std::size_t report_header = 1 + sizeof(std::uint64_t);

bool report_complete(const std::string& report) {
    if (!report.empty() && report[0] == marker_sanitizer_report) return false; // until the pipe closes
    if (report.size() < report_header) return false;
    std::uint64_t length = 0;
    std::memcpy(&length, report.data() + 1, sizeof length);
    return report.size() - report_header >= length;
}

enum class Wait { reported, pipe_closed, deadline, cpu_limit, poll_failed };

// CPU time the process behind `clock` has used (its clock_getcpuclockid), or zero if it cannot be read.
std::chrono::nanoseconds cpu_time(clockid_t clock) {
    timespec t{};
    if (::clock_gettime(clock, &t) != 0) return {};
    return std::chrono::seconds(t.tv_sec) + std::chrono::nanoseconds(t.tv_nsec);
}

// Reads the child's report until it is whole, the pipe closes (the child ended without one), the wall-clock
// deadline, or the child's CPU time passes cpu_limit (no CPU limit while a sanitizer symbolises a report).
Wait read_report(int fd, Clock::time_point deadline, const std::optional<clockid_t>& child_clock,
                 std::chrono::milliseconds cpu_limit, std::string& report) {
    char buffer[4096];
    bool reporting = false;
    while (!report_complete(report)) {
        if (!reporting && child_clock && cpu_time(*child_clock) > cpu_limit) return Wait::cpu_limit;
        auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
        if (left <= 0) return Wait::deadline;
        if (!reporting && child_clock) left = std::min<long long>(left, cpu_poll_interval.count());
        pollfd p{fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, int(std::min<long long>(left, 1 << 30)));
        if (ready < 0 && errno != EINTR) return Wait::poll_failed;
        if (ready <= 0) continue;
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return Wait::pipe_closed;
        report.append(buffer, std::size_t(n));
        if (!reporting && report[0] == marker_sanitizer_report) {
            reporting = true;
            deadline = Clock::now() + report_time_limit;
        }
    }
    return Wait::reported;
}

pid_t wait_for(pid_t pid, int& status) {
    pid_t waited = 0;
    do waited = ::waitpid(pid, &status, 0);
    while (waited < 0 && errno == EINTR);
    return waited;
}

} // namespace

IsolatedResult run_isolated(const std::function<void()>& check, const char* library,
                            std::chrono::milliseconds time_limit) {
    static const bool unwinder_loaded = [] {
        void* frames[2];
        return backtrace(frames, 2) >= 0; // dlopens libgcc_s once here, not in every child
    }();
    (void)unwinder_loaded;
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) fail("cannot make a pipe for a child process: {}", std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int e = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        fail("cannot fork a child process: {}", std::strerror(e));
    }
    if (pid == 0) {
        ::close(fds[0]);
        run_child(fds[1], check, library, time_limit);
    }
    ::close(fds[1]);
    std::string report;
    // The limit is the child's CPU time, so a loaded machine, which delays the child, does not make a sound check
    // look hung; the wall clock only backs it up (a child blocked without using CPU).
    std::optional<clockid_t> child_clock;
    if (clockid_t c{}; ::clock_getcpuclockid(pid, &c) == 0) child_clock = c;
    const auto wall_limit = isolated_wall_limit(time_limit);
    const Wait wait =
        read_report(fds[0], Clock::now() + (child_clock ? wall_limit : time_limit), child_clock, time_limit, report);
    const int poll_error = errno;
    ::close(fds[0]);
    if (wait == Wait::deadline || wait == Wait::cpu_limit || wait == Wait::poll_failed) ::kill(pid, SIGKILL);
    int status = 0;
    const pid_t waited = wait_for(pid, status); // reaps the killed child too: no zombie is left
    if (wait == Wait::poll_failed) fail("cannot wait for a child process: {}", std::strerror(poll_error));

    IsolatedResult r;
    const char marker = report_complete(report) ? report[0] : '\0';
    if (marker == 'P' || marker == 'F' || marker == 'X') r.message = report.substr(report_header);
    if (marker == 'P' && (waited < 0 || (WIFEXITED(status) && WEXITSTATUS(status) == exit_passed))) {
        r.outcome = IsolatedOutcome::passed;
        return r;
    }
    if (marker == 'F') {
        r.outcome = IsolatedOutcome::failed;
        return r;
    }
    if (wait == Wait::cpu_limit) {
        r.outcome = IsolatedOutcome::hung;
        r.message =
            fmt::format("no result after {:.1f} s of CPU time", std::chrono::duration<double>(time_limit).count());
        return r;
    }
    if (wait == Wait::deadline || (waited > 0 && WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)) {
        r.outcome = IsolatedOutcome::hung;
        r.message = fmt::format("no result after {:.1f} s",
                                std::chrono::duration<double>(child_clock ? wall_limit : time_limit).count());
        return r;
    }
    if (waited < 0) {
        r.message = fmt::format("the child process's end is unknown: {}", std::strerror(errno));
        return r; // crashed
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == exit_library_crash) {
        r.outcome = IsolatedOutcome::library_crashed;
        r.message = fmt::format("fatal signal inside {}", library);
    } else if (WIFSIGNALED(status)) {
        r.message = fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
    } else if (WIFEXITED(status)) {
        const int code = WEXITSTATUS(status);
        r.message = code == exit_other_crash         ? std::string("fatal signal outside ") + library
                    : code == exit_unknown_exception ? "unexpected exception: " + r.message
                                                     : fmt::format("exit status {} (a sanitizer report?)", code);
    }
    return r;
}

} // namespace lumigraph::detail

#ifdef LUMIGRAPH_HAS_SANITIZERS
// Called by ASan as it starts a report, before it symbolises the stack. In the child only: tells the parent,
// and moves the child's own alarm past the time the parent now waits.
extern "C" void __asan_on_error() {
    using namespace lumigraph::detail;
    if (g_report_fd < 0) return;
    alarm(unsigned(report_time_limit.count()) + 1);
    write_all(g_report_fd, &marker_sanitizer_report, 1);
}
#endif
