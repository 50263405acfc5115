// SPDX-License-Identifier: MIT
// Validation of a method's options against its declaration.
#include "lumigraph/render/method_options.h"

#include "lumigraph/core/error.h"

#include <fmt/ranges.h>

#include <cmath>

namespace lumigraph {

std::optional<std::string> OptionSpec::problem(double value) const {
    if (!std::isfinite(value)) return std::string("is not a finite number");
    if (kind == Kind::flag && value != 0 && value != 1) return std::string("is neither 0 (off) nor 1 (on)");
    if (kind == Kind::integer && value != std::floor(value)) return std::string("is not an integer");
    if (value < min || value > max) return fmt::format("is outside [{}, {}]", min, max);
    return std::nullopt;
}

double MethodOptions::get(std::string_view name) const {
    const auto it = m_values.find(name);
    if (it == m_values.end()) fail("method option '{}' has no value", name);
    return it->second;
}

MethodOptions resolve_method_options(std::string_view method, const std::vector<OptionSpec>& specs,
                                     const MethodOptions& given) {
    MethodOptions out;
    for (const auto& [name, value] : given.values()) {
        const OptionSpec* spec = nullptr;
        for (const OptionSpec& s : specs)
            if (s.name == name) spec = &s;
        if (!spec) {
            std::vector<std::string> names;
            for (const OptionSpec& s : specs) names.push_back(s.name);
            if (names.empty()) fail("method {} has no option '{}' (it takes none)", method, name);
            fail("method {} has no option '{}' (its options: {})", method, name, fmt::join(names, ", "));
        }
        if (const auto p = spec->problem(value)) fail("{} option {} = {} {}", method, name, value, *p);
        out.set(name, value);
    }
    for (const OptionSpec& s : specs)
        if (!out.has(s.name)) out.set(s.name, s.default_value);
    return out;
}

} // namespace lumigraph
