// SPDX-License-Identifier: MIT
// The window as drawn (frame, overlay and panel): the back buffer read before the swap, for Ctrl+S and
// `view --window-shot`.
#pragma once

#include "lumigraph/core/image.h"

namespace lumigraph::viewer {

/// The current context's back buffer, `width` x `height` from the bottom-left, opaque.
Image read_back_buffer(int width, int height);

} // namespace lumigraph::viewer
