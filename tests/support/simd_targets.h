// SPDX-License-Identifier: MIT
// Running a test body once per Highway target compiled in and supported by this CPU.
#pragma once

#include <functional>
#include <string>

namespace lumigraph::test {

/// Runs body(target name) once per target with dynamic dispatch forced to it (a SCOPED_TRACE names it); restores the
/// normal choice afterwards.
void for_each_simd_target(const std::function<void(const std::string&)>& body);

} // namespace lumigraph::test
