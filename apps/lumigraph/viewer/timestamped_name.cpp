// SPDX-License-Identifier: MIT
#include "viewer/timestamped_name.h"

#include <fmt/core.h>

#include <chrono>
#include <ctime>
#include <filesystem>

namespace lumigraph::viewer {

std::string timestamped_name(const std::string& folder, const std::string& prefix, const std::string& extension) {
    const auto now = std::chrono::system_clock::now();
    const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
    const long ms = long(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
    std::tm local{};
    localtime_r(&seconds, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    const std::filesystem::path base = std::filesystem::path(folder) / fmt::format("{}-{}-{:03d}", prefix, stamp, ms);
    std::string name = base.string() + "." + extension;
    for (int n = 2; std::filesystem::exists(name); ++n) name = fmt::format("{}-{}.{}", base.string(), n, extension);
    return name;
}

} // namespace lumigraph::viewer
