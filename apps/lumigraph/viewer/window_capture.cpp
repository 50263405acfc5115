// SPDX-License-Identifier: MIT
#include "viewer/window_capture.h"

#include <epoxy/gl.h>

namespace lumigraph::viewer {

Image read_back_buffer(int width, int height) {
    Image image(width, height);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.data());
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) image.at(x, y).a = 255;
    return image;
}

} // namespace lumigraph::viewer
