// SPDX-License-Identifier: MIT
// Output names by local time, for screenshots and recorded paths: FOLDER/PREFIX-YYYYMMDD-HHMMSS-mmm.EXT.
#pragma once

#include <string>

namespace lumigraph::viewer {

/// A name in `folder` not yet taken (a counter is appended if the millisecond's name is).
std::string timestamped_name(const std::string& folder, const std::string& prefix, const std::string& extension);

} // namespace lumigraph::viewer
