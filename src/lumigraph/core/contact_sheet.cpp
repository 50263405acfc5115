// SPDX-License-Identifier: MIT
// Contact sheets.
#include "lumigraph/core/contact_sheet.h"

#include "lumigraph/core/camera.h"
#include "lumigraph/core/error.h"

#include <algorithm>

namespace lumigraph {

Image make_contact_sheet(const std::vector<Image>& images, int columns, int gap, Rgba8 gap_colour) {
    if (images.empty()) fail("contact sheet: no images");
    if (columns < 1) fail("contact sheet: {} columns, expected at least 1", columns);
    if (gap < 0 || gap > 1000) fail("contact sheet: gap {} is outside 0..1000", gap);
    int cell_w = 0, cell_h = 0;
    for (const Image& im : images) {
        cell_w = std::max(cell_w, im.width());
        cell_h = std::max(cell_h, im.height());
    }
    columns = std::min<int>(columns, int(images.size()));
    const int rows = (int(images.size()) + columns - 1) / columns;
    const long long w = (long long)columns * (cell_w + gap) + gap, h = (long long)rows * (cell_h + gap) + gap;
    if (w > max_image_side || h > max_image_side)
        fail("contact sheet: {}x{} exceeds {} pixels a side", w, h, max_image_side);
    Image sheet{int(w), int(h)};
    std::fill(sheet.data(), sheet.data() + std::size_t(w) * h, gap_colour);
    for (std::size_t n = 0; n < images.size(); ++n) {
        const Image& im = images[n];
        // Row 0 of the sheet's layout is its top: images are y up in memory.
        const int cx = gap + int(n % columns) * (cell_w + gap);
        const int cy = int(h) - (gap + int(n / columns) * (cell_h + gap)) - im.height();
        for (int y = 0; y < im.height(); ++y)
            for (int x = 0; x < im.width(); ++x) {
                Rgba8 p = im.at(x, y);
                p.a = 255;
                sheet.at(cx + x, cy + y) = p;
            }
    }
    return sheet;
}

} // namespace lumigraph
