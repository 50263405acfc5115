// SPDX-License-Identifier: MIT
#include "lumigraph/lightfield/depth_origin.h"

namespace lumigraph {

const char* depth_origin_name(DepthOrigin origin) {
    switch (origin) {
    case DepthOrigin::ray_traced:
        return "ray-traced";
    case DepthOrigin::estimated:
        return "estimated";
    case DepthOrigin::unknown:
        break;
    }
    return "unknown";
}

std::optional<DepthOrigin> parse_depth_origin(std::string_view name) {
    for (const DepthOrigin o : {DepthOrigin::unknown, DepthOrigin::ray_traced, DepthOrigin::estimated})
        if (name == depth_origin_name(o)) return o;
    return std::nullopt;
}

} // namespace lumigraph
