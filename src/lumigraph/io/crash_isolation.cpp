// SPDX-License-Identifier: MIT
// fork()-based isolation of checks that call into libraries which may crash on bad input.
#include "lumigraph/io/crash_isolation.h"

#include "lumigraph/core/error.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <dlfcn.h>
#include <execinfo.h>
#include <fcntl.h>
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

// Child exit codes. 1 is left to sanitizers (their default exit code after a report).
constexpr int exit_passed = 0;
constexpr int exit_failed = 2;
constexpr int exit_library_crash = 3;
constexpr int exit_other_crash = 4;
constexpr int exit_unknown_exception = 5;

// Set in the child only, before the handlers are installed.
const char* g_library = nullptr;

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
                            unsigned time_limit_s) {
    g_library = library;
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
    alarm(time_limit_s);           // SIGALRM's default action ends a hung child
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
    // One marker byte, so the parent can tell the outcome even where waitpid cannot (SIGCHLD ignored).
    const char marker = code == exit_passed ? 'P' : code == exit_failed ? 'F' : 'X';
    write_all(out, &marker, 1);
    write_all(out, message.data(), message.size());
    _exit(code);
}

std::string read_all(int fd) {
    std::string text;
    char buffer[4096];
    for (;;) {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return text;
        text.append(buffer, std::size_t(n));
    }
}

} // namespace

IsolatedResult run_isolated(const std::function<void()>& check, const char* library, unsigned time_limit_s) {
    static const bool unwinder_loaded = [] {
        void* frames[2];
        return backtrace(frames, 2) >= 0; // dlopens libgcc_s once here, not in every child
    }();
    (void)unwinder_loaded;
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0)
        fail("cannot make a pipe for a child process: {}", std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int e = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        fail("cannot fork a child process: {}", std::strerror(e));
    }
    if (pid == 0) {
        ::close(fds[0]);
        run_child(fds[1], check, library, time_limit_s);
    }
    ::close(fds[1]);
    const std::string report = read_all(fds[0]); // EOF when the child ends, however it ends
    ::close(fds[0]);
    int status = 0;
    pid_t waited = 0;
    do waited = ::waitpid(pid, &status, 0);
    while (waited < 0 && errno == EINTR);

    IsolatedResult r;
    const char marker = report.empty() ? '\0' : report[0];
    if (marker == 'P' || marker == 'F' || marker == 'X') r.message = report.substr(1);
    if (marker == 'P' && (waited < 0 || (WIFEXITED(status) && WEXITSTATUS(status) == exit_passed))) {
        r.outcome = IsolatedOutcome::passed;
        return r;
    }
    if (marker == 'F') {
        r.outcome = IsolatedOutcome::failed;
        return r;
    }
    if (waited < 0) {
        r.message = fmt::format("the child process's end is unknown: {}", std::strerror(errno));
        return r; // crashed
    }
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM) {
        r.outcome = IsolatedOutcome::hung;
        r.message = fmt::format("no result after {} s", time_limit_s);
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == exit_library_crash) {
        r.outcome = IsolatedOutcome::library_crashed;
        r.message = fmt::format("fatal signal inside {}", library);
    } else if (WIFSIGNALED(status)) {
        r.message = fmt::format("killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
    } else if (WIFEXITED(status)) {
        const int code = WEXITSTATUS(status);
        r.message = code == exit_other_crash ? std::string("fatal signal outside ") + library
                    : code == exit_unknown_exception
                        ? "unexpected exception: " + r.message
                        : fmt::format("exit status {} (a sanitizer report?)", code);
    }
    return r;
}

} // namespace lumigraph::detail
