// SPDX-License-Identifier: MIT
#include "lumigraph/core/available_memory.h"

#include <algorithm>
#include <fstream>
#include <optional>
#include <string>

namespace lumigraph {
namespace {

/// The first number in `path`; nullopt where it cannot be read or holds none ("max": no limit).
std::optional<std::uint64_t> number_in(const std::string& path) {
    std::ifstream in(path);
    std::uint64_t n = 0;
    if (in >> n) return n;
    return std::nullopt;
}

/// MemAvailable in bytes.
std::optional<std::uint64_t> mem_available() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::uint64_t kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit)
        if (key == "MemAvailable:") return kib * 1024;
    return std::nullopt;
}

/// The room left under this process's memory cgroup's limit, where it has one.
std::optional<std::uint64_t> cgroup_room() {
    std::ifstream in("/proc/self/cgroup");
    std::string line;
    while (std::getline(in, line)) {
        // "0::/path" (v2) or "N:memory:/path" (v1); inside a cgroup namespace the path may be "/" and the files at
        // the mount's root.
        const std::size_t a = line.find(':'), b = line.find(':', a + 1);
        if (a == std::string::npos || b == std::string::npos) continue;
        const std::string controllers = line.substr(a + 1, b - a - 1), path = line.substr(b + 1);
        std::optional<std::uint64_t> limit, usage;
        if (controllers.empty()) {
            for (const std::string& root : {"/sys/fs/cgroup" + path, std::string("/sys/fs/cgroup")}) {
                limit = number_in(root + "/memory.max");
                usage = number_in(root + "/memory.current");
                if (limit && usage) break;
            }
        } else if (controllers == "memory" || controllers.find("memory,") == 0 ||
                   controllers.find(",memory") != std::string::npos) {
            for (const std::string& root : {"/sys/fs/cgroup/memory" + path, std::string("/sys/fs/cgroup/memory")}) {
                limit = number_in(root + "/memory.limit_in_bytes");
                usage = number_in(root + "/memory.usage_in_bytes");
                if (limit && usage) break;
            }
        }
        if (limit && usage) return *limit > *usage ? *limit - *usage : 0;
    }
    return std::nullopt;
}

} // namespace

std::uint64_t available_memory_bytes() {
    const std::optional<std::uint64_t> available = mem_available(), room = cgroup_room();
    if (available && room) return std::min(*available, *room);
    if (available) return *available;
    return room.value_or(0);
}

} // namespace lumigraph
