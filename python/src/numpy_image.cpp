// SPDX-License-Identifier: MIT
#include "numpy_image.h"

#include "lumigraph/core/error.h"

#include <cstring>

namespace py = pybind11;

namespace lumigraph::python {

void copy_image_flipped(const Image& image, std::uint8_t* out) {
    const std::size_t row_bytes = std::size_t(image.width()) * sizeof(Rgba8);
    for (int r = 0; r < image.height(); ++r)
        std::memcpy(out + std::size_t(r) * row_bytes, image.row(image.height() - 1 - r), row_bytes);
}

py::array_t<std::uint8_t> image_to_array(const Image& image) {
    py::array_t<std::uint8_t> out({py::ssize_t(image.height()), py::ssize_t(image.width()), py::ssize_t(4)});
    copy_image_flipped(image, out.mutable_data());
    return out;
}

Image array_to_image(const py::handle& array, const std::string& what) {
    const auto a = py::array::ensure(array);
    if (!a || a.dtype().kind() != 'u' || a.dtype().itemsize() != 1 || a.ndim() != 3 ||
        (a.shape(2) != 3 && a.shape(2) != 4) || a.shape(0) < 1 || a.shape(1) < 1)
        fail("{}: expected an image array (height, width, 4) or (height, width, 3) of uint8", what);
    if (a.shape(0) > 32768 || a.shape(1) > 32768)
        fail("{}: {}x{} is larger than 32768 pixels a side", what, a.shape(1), a.shape(0));
    const int h = int(a.shape(0)), w = int(a.shape(1)), c = int(a.shape(2));
    const auto pixels = a.unchecked<std::uint8_t, 3>();
    Image image(w, h);
    for (int y = 0; y < h; ++y) {
        Rgba8* row = image.row(h - 1 - y);
        for (int x = 0; x < w; ++x)
            row[x] = {pixels(y, x, 0), pixels(y, x, 1), pixels(y, x, 2), c == 4 ? pixels(y, x, 3) : std::uint8_t(255)};
    }
    return image;
}

} // namespace lumigraph::python
