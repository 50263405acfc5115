// SPDX-License-Identifier: MIT
// The exception type for bad input and I/O failures, and invariant checks that print both values.
#pragma once

#include <fmt/format.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace lumigraph {

/// Bad input or a failed operation. The message names the file or option, the field, the value and what was expected.
class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

/// At most `max` bytes of user text for an error message (cut with "..."): messages never echo unbounded
/// input.
inline std::string excerpt(std::string_view text, std::size_t max = 60) {
    return text.size() <= max ? std::string(text) : std::string(text.substr(0, max - 3)) + "...";
}

template <typename... Args> [[noreturn]] void fail(fmt::format_string<Args...> f, Args&&... args) {
    throw Error(fmt::format(f, std::forward<Args>(args)...));
}

namespace detail {
[[noreturn]] void check_failed(const char* file, int line, const std::string& what);
}

} // namespace lumigraph

#define LUMIGRAPH_CHECK(cond)                                                                                          \
    do {                                                                                                               \
        if (!(cond)) ::lumigraph::detail::check_failed(__FILE__, __LINE__, "CHECK(" #cond ")");                        \
    } while (0)
#define LUMIGRAPH_CHECK_OP(a, op, b)                                                                                   \
    do {                                                                                                               \
        const auto& lg_a_ = (a);                                                                                       \
        const auto& lg_b_ = (b);                                                                                       \
        if (!(lg_a_ op lg_b_))                                                                                         \
            ::lumigraph::detail::check_failed(__FILE__, __LINE__,                                                      \
                                              fmt::format("CHECK({} " #op " {}): {} vs {}", #a, #b, lg_a_, lg_b_));    \
    } while (0)
#define LUMIGRAPH_CHECK_EQ(a, b) LUMIGRAPH_CHECK_OP(a, ==, b)
#define LUMIGRAPH_CHECK_LE(a, b) LUMIGRAPH_CHECK_OP(a, <=, b)
#define LUMIGRAPH_CHECK_LT(a, b) LUMIGRAPH_CHECK_OP(a, <, b)
