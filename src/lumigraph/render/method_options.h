// SPDX-License-Identifier: MIT
// A method's own options as data: each method declares what it takes (name, range, default); callers pass values by
// name, and the registry validates them against the declaration before the method reads them.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace lumigraph {

/// One option a method declares. Every value is a number: integers and on/off switches (0 or 1) too.
struct OptionSpec {
    enum class Kind { real, integer, flag };
    std::string name; ///< e.g. "pipes" (the CLI offers it as --pipes)
    std::string help;
    Kind kind = Kind::real;
    double default_value = 0;
    double min = 0, max = 0; ///< inclusive range (flags: 0 and 1)

    /// What is wrong with `value` for this option ("is outside [1, 64]", "is not an integer"), or nothing.
    std::optional<std::string> problem(double value) const;
};

/// Values of a method's options by name.
class MethodOptions {
  public:
    void set(std::string_view name, double value) { m_values[std::string(name)] = value; }
    bool has(std::string_view name) const { return m_values.find(name) != m_values.end(); }
    /// The value of `name`; throws lumigraph::Error if it was never set (a method reads only what it declared, and
    /// the registry fills in every default).
    double get(std::string_view name) const;
    int get_int(std::string_view name) const { return int(get(name)); }
    bool get_flag(std::string_view name) const { return get(name) != 0; }
    const std::map<std::string, double, std::less<>>& values() const { return m_values; }

  private:
    std::map<std::string, double, std::less<>> m_values;
};

/// `given` checked against `specs` and completed with their defaults. Throws lumigraph::Error naming `method`, the
/// option and the value if a value names no declared option or fails its spec.
MethodOptions resolve_method_options(std::string_view method, const std::vector<OptionSpec>& specs,
                                     const MethodOptions& given);

} // namespace lumigraph
