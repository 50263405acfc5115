// SPDX-License-Identifier: MIT
// LightField.render and LightField.render_many: numpy images from any registered method, without the GIL.
#include "bindings.h"
#include "call_guard.h"
#include "light_field_handle.h"
#include "numpy_image.h"

#include "lumigraph/core/interrupt.h"
#include "lumigraph/render/renderer_registry.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <ctime>

namespace py = pybind11;

namespace lumigraph::python {
namespace {

/// What a render call asks for, checked with the GIL held (the method options come as Python keywords).
struct RenderRequest {
    std::string method;
    RenderOptions options;
    int threads = 1;
};

RenderRequest render_request(const std::string& method, const std::string& basis, int threads,
                             const std::array<int, 4>& background, const std::string& depth, int depth_vote,
                             const py::kwargs& method_options) {
    return with_gil(ErrorKind::value, [&] {
        RenderRequest r;
        r.method = renderer_method(method).name; // names the known methods if there is none
        const auto b = parse_basis(basis);
        if (!b) fail("basis '{}' is not one of: {}", basis, basis_names());
        r.options.basis = *b;
        if (depth != "plane" && depth != "stored") fail("depth '{}' is not one of: plane, stored", depth);
        r.options.depth = depth == "stored" ? DepthSource::stored : DepthSource::plane;
        if (depth_vote < 0 || depth_vote > max_depth_vote_radius)
            fail("depth_vote {}: the depth vote's radius must be 1 .. {} node spacings, or 0 (from the depth maps' "
                 "origin)",
                 depth_vote, max_depth_vote_radius);
        r.options.depth_vote_radius = depth_vote;
        if (threads < 0 || threads > WorkerPool::max_threads)
            fail("threads {} is outside 0..{} (0 = all cores)", threads, WorkerPool::max_threads);
        r.threads = WorkerPool::resolve_thread_count(threads);
        for (int c : background)
            if (c < 0 || c > 255) fail("background ({}) must hold 0..255", fmt::join(background, ", "));
        r.options.background = {std::uint8_t(background[0]), std::uint8_t(background[1]), std::uint8_t(background[2]),
                                std::uint8_t(background[3])};
        // Python keywords cannot hold '-': cache_mb is the option cache-mb (the CLI's --cache-mb).
        for (const auto& [key, value] : method_options) {
            std::string name = key.cast<std::string>();
            std::replace(name.begin(), name.end(), '_', '-');
            if (!py::isinstance<py::int_>(value) && !py::isinstance<py::float_>(value))
                fail("method option {}: expected a number, got {}", name,
                     py::str(value.get_type()).cast<std::string>());
            r.options.method.set(name, value.cast<double>());
        }
        return r;
    });
}

/// Runs `work(renderer)` on a cached renderer of the request without the GIL; the renderer goes back to the cache
/// only if the work completed.
template <typename Work> void with_renderer(const LightFieldHandle& h, const RenderRequest& r, Work&& work) {
    without_gil(ErrorKind::value, [&] {
        std::unique_ptr<CachedRenderer> cached = h.renderers->acquire(r.method, r.options, r.threads);
        work(*cached);
        h.renderers->release(std::move(cached));
    });
}

py::array_t<std::uint8_t> new_image_array(const Camera& c) {
    return py::array_t<std::uint8_t>({py::ssize_t(c.height), py::ssize_t(c.width), py::ssize_t(4)});
}

/// `out` if it is a writable C-contiguous (height, width, 4) uint8 array for camera `c`; ValueError otherwise.
py::array_t<std::uint8_t> output_array(const py::object& out, const Camera& c) {
    return with_gil(ErrorKind::value, [&] {
        const bool fits = py::isinstance<py::array_t<std::uint8_t>>(out) && [&] {
            const auto a = py::reinterpret_borrow<py::array>(out);
            return a.ndim() == 3 && a.shape(0) == c.height && a.shape(1) == c.width && a.shape(2) == 4 &&
                   (a.flags() & py::array::c_style) && a.writeable();
        }();
        if (!fits)
            fail("out: expected a writable C-contiguous uint8 array of shape ({}, {}, 4) for a {}x{} camera", c.height,
                 c.width, c.width, c.height);
        return py::reinterpret_borrow<py::array_t<std::uint8_t>>(out);
    });
}

double wall_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

constexpr const char* render_doc = R"(Reconstructs the view of camera; returns a numpy array (height, width, 4) of uint8
RGBA, row 0 at the top (as images are in numpy and PNG files; the same pixels `lumigraph render` writes).

camera: a lumigraph.Camera (world space).
method: the reconstruction method, "rt" (ray tracing), "sw" (shear-warp) or "gl" (OpenGL) where built;
    lumigraph.methods() lists them with their options.
basis: the ST basis, "constant", "linear", "bilinear" or "cubic".
threads: worker threads, 0 = all cores.
background: RGBA of pixels that no slab covers.
out: an array (height, width, 4) of uint8, C-contiguous and writable, to render into and return instead of a new
    one (saves the allocation when rendering many frames).
depth: "plane" (each node looks up the UV plane, or the camera's lens) or "stored" (the light field's depth maps
    focus each ray on its surface: the CLI's --depth stored; every method; no lens).
depth_vote: with depth="stored", the nodes within this many ST spacings vote on each ray's surface (1..8; the default
    0 takes 4 for ray-traced depth maps, which it places silhouettes closer from, else 2, which is faster: the CLI's
    --depth-vote).
**kwargs: the method options, the method's own options by name, with '_' for '-' (rt, sw: windows=0|1; sw: sw_scale=S;
    gl: pipes=N, tiles=N, cache_mb=M, max_textures=N), as the CLI's flags.

The GIL is released while rendering: other Python threads may render from the same light field at once. Ctrl-C
raises KeyboardInterrupt; a bad method, basis or option raises ValueError.)";

} // namespace

void bind_render(py::module_& m) {
    py::class_<LightFieldHandle, std::shared_ptr<LightFieldHandle>> cls =
        py::reinterpret_borrow<py::class_<LightFieldHandle, std::shared_ptr<LightFieldHandle>>>(m.attr("LightField"));
    cls.def(
        "render",
        [](const LightFieldHandle& h, const Camera& camera, const std::string& method, const std::string& basis,
           int threads, const std::array<int, 4>& background, const py::object& out, const std::string& depth,
           int depth_vote, const py::kwargs& method_options) {
            const RenderRequest r =
                render_request(method, basis, threads, background, depth, depth_vote, method_options);
            py::array_t<std::uint8_t> image = out.is_none() ? new_image_array(camera) : output_array(out, camera);
            std::uint8_t* pixels = image.mutable_data();
            with_renderer(h, r, [&](CachedRenderer& c) {
                c.renderer->render(camera, c.image);
                throw_if_interrupted("render stopped");
                copy_image_flipped(c.image, pixels);
            });
            return image;
        },
        py::arg("camera"), py::arg("method") = "rt", py::arg("basis") = "bilinear", py::arg("threads") = 0,
        py::arg("background") = std::array<int, 4>{0, 0, 0, 0}, py::arg("out") = py::none(), py::arg("depth") = "plane",
        py::arg("depth_vote") = auto_depth_vote_radius, render_doc);

    cls.def(
        "render_many",
        [](const LightFieldHandle& h, const std::vector<Camera>& cameras, const std::string& method,
           const std::string& basis, int threads, const std::array<int, 4>& background, const std::string& depth,
           int depth_vote, const py::kwargs& method_options) {
            const RenderRequest r =
                render_request(method, basis, threads, background, depth, depth_vote, method_options);
            std::vector<py::array_t<std::uint8_t>> out;
            std::vector<std::uint8_t*> pixels;
            for (const Camera& c : cameras) {
                out.push_back(new_image_array(c));
                pixels.push_back(out.back().mutable_data());
            }
            if (cameras.empty()) return out;
            with_renderer(h, r, [&](CachedRenderer& c) {
                c.renderer->render_sequence(cameras, [&](std::size_t n, const Image& frame, const FrameStats&) {
                    throw_if_interrupted(fmt::format("render_many stopped after {} of {} frames", n, cameras.size()));
                    copy_image_flipped(frame, pixels[n]);
                });
            });
            return out;
        },
        py::arg("cameras"), py::arg("method") = "rt", py::arg("basis") = "bilinear", py::arg("threads") = 0,
        py::arg("background") = std::array<int, 4>{0, 0, 0, 0}, py::arg("depth") = "plane",
        py::arg("depth_vote") = auto_depth_vote_radius,
        R"(Renders a sequence of cameras (e.g. lumigraph.camera_path(...)); returns a list of images as render() does.

Arguments as for render(). Methods that overlap frames (gl's pipes) render the next frame while this one is
copied out. Ctrl-C stops between frames with KeyboardInterrupt.)");

    // The baseline of the overhead measurement (examples/python/render_overhead.py): the same renders through the C++
    // API alone, timed in C++ around each Renderer::render call.
    m.def(
        "_cpp_render_seconds",
        [](const LightFieldHandle& h, const Camera& camera, int frames, const std::string& method,
           const std::string& basis, int threads, bool thread_cpu, bool copy_out) {
            const RenderRequest r =
                render_request(method, basis, threads, {0, 0, 0, 0}, "plane", auto_depth_vote_radius, py::kwargs());
            std::vector<double> seconds;
            std::vector<std::uint8_t> copy(copy_out ? std::size_t(camera.width) * camera.height * 4 : 0);
            with_renderer(h, r, [&](CachedRenderer& c) {
                for (int n = 0; n < frames; ++n) {
                    const double start = thread_cpu ? thread_cpu_seconds() : wall_seconds();
                    c.renderer->render(camera, c.image);
                    if (copy_out) copy_image_flipped(c.image, copy.data());
                    seconds.push_back((thread_cpu ? thread_cpu_seconds() : wall_seconds()) - start);
                }
            });
            return seconds;
        },
        py::arg("light_field"), py::arg("camera"), py::arg("frames"), py::arg("method") = "rt",
        py::arg("basis") = "bilinear", py::arg("threads") = 0, py::arg("thread_cpu") = false,
        py::arg("copy_out") = false,
        "Seconds of each of `frames` renders through the C++ Renderer API alone (no numpy image), on the same "
        "cached renderer render() uses: the baseline for the binding's overhead. Wall time, or with thread_cpu the "
        "calling thread's CPU time (time.thread_time in Python; all of a frame's work with threads=1). copy_out: also "
        "copy each frame out flipped, as render() does, into a buffer of its own.");

    m.def(
        "methods",
        [] {
            py::dict out;
            for (const MethodSpec& spec : renderer_methods()) {
                py::dict options;
                for (const OptionSpec& o : spec.options) {
                    std::string name = o.name;
                    std::replace(name.begin(), name.end(), '-', '_');
                    options[py::str(name)] = py::dict(py::arg("help") = o.help, py::arg("default") = o.default_value,
                                                      py::arg("min") = o.min, py::arg("max") = o.max);
                }
                out[py::str(spec.name)] = py::dict(py::arg("summary") = spec.summary, py::arg("options") = options);
            }
            return out;
        },
        "The reconstruction methods of this build: {name: {'summary', 'options': {keyword: {help, default, min, "
        "max}}}}.");
}

} // namespace lumigraph::python
