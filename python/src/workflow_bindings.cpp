// SPDX-License-Identifier: MIT
// The CLI's workflows as functions: synth, truth, import_folder, evaluate, compare, and image files.
#include "bindings.h"
#include "call_guard.h"
#include "h5py_lock.h"
#include "light_field_handle.h"
#include "numpy_image.h"

#include "lumigraph/analysis/held_out_evaluation.h"
#include "lumigraph/analysis/image_metrics.h"
#include "lumigraph/io/container.h"
#include "lumigraph/io/image_file.h"
#include "lumigraph/io/import/light_field_import.h"
#include "lumigraph/io/png_file.h"
#include "lumigraph/synth/synthesize.h"
#include "lumigraph/synth/truth.h"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <cmath>
#include <filesystem>

namespace py = pybind11;

namespace lumigraph::python {
namespace {

int thread_count(int threads) {
    if (threads < 0 || threads > WorkerPool::max_threads)
        fail("threads {} is outside 0..{} (0 = all cores)", threads, WorkerPool::max_threads);
    return WorkerPool::resolve_thread_count(threads);
}

std::unique_ptr<Scene> scene_named(const std::string& name) {
    try {
        return make_scene(name);
    } catch (const Error& e) {
        fail("scene: {}", e.what());
    }
}

Basis basis_named(const std::string& name) {
    const auto b = parse_basis(name);
    if (!b) fail("basis '{}' is not one of: {}", name, basis_names());
    return *b;
}

void check_pair(const std::array<int, 2>& pair, const char* name, int lo, int hi) {
    if (pair[0] < lo || pair[0] > hi || pair[1] < lo || pair[1] > hi)
        fail("{} ({}, {}) is outside {}..{}", name, pair[0], pair[1], lo, hi);
}

/// An image argument: a numpy array (height, width, 4 or 3) of uint8, or a path to a PNG or JPEG file.
Image image_argument(const py::object& value, const char* name) {
    if (py::isinstance<py::str>(value) || py::isinstance(value, py::module_::import("os").attr("PathLike"))) {
        const std::string path = py::str(value).cast<std::string>();
        return without_gil(ErrorKind::os, [&] { return read_image(path); });
    }
    return with_gil(ErrorKind::value, [&] { return array_to_image(value, name); });
}

py::dict report_dict(const HeldOutReport& r) {
    py::list views;
    for (const HeldOutView& v : r.views)
        views.append(py::dict(py::arg("i") = v.i, py::arg("k") = v.k, py::arg("psnr") = v.psnr,
                              py::arg("ssim") = v.ssim, py::arg("baseline_i") = v.baseline_i,
                              py::arg("baseline_k") = v.baseline_k, py::arg("baseline_psnr") = v.baseline_psnr,
                              py::arg("baseline_ssim") = v.baseline_ssim));
    return py::dict(
        py::arg("method") = r.method, py::arg("basis") = basis_name(r.basis),
        py::arg("kept_grid") = py::make_tuple(r.kept_ns, r.kept_nt), py::arg("mean_psnr") = r.mean_psnr,
        py::arg("worst_psnr") = r.worst_psnr, py::arg("mean_ssim") = r.mean_ssim,
        py::arg("baseline_mean_psnr") = r.baseline_mean_psnr, py::arg("baseline_worst_psnr") = r.baseline_worst_psnr,
        py::arg("baseline_mean_ssim") = r.baseline_mean_ssim, py::arg("seconds") = r.seconds, py::arg("views") = views);
}

} // namespace

void bind_workflow(py::module_& m) {
    m.def("scenes", &scene_names, "The procedural scene names synth and truth accept.");

    m.def(
        "synth",
        [](const std::string& scene, std::array<int, 2> st, std::array<int, 2> uv, int slabs, int threads, bool depth) {
            return std::make_shared<LightFieldHandle>(without_gil(ErrorKind::value, [&] {
                check_pair(st, "st", 2, max_st_nodes_per_axis);
                check_pair(uv, "uv", 1, max_uv_samples_per_axis);
                if (slabs < 1 || slabs > max_slabs) fail("slabs {} is outside 1..{}", slabs, max_slabs);
                const auto s = scene_named(scene);
                const auto geometries = box_slab_geometries(slabs, st[0], st[1], uv[0], uv[1]);
                check_total_sample_memory(
                    geometries, fmt::format("st ({}, {}) uv ({}, {}) slabs {}", st[0], st[1], uv[0], uv[1], slabs));
                WorkerPool pool(thread_count(threads));
                return synthesize_light_field(*s, geometries, pool, {}, depth);
            }));
        },
        py::arg("scene"), py::arg("st") = std::array<int, 2>{32, 32}, py::arg("uv") = std::array<int, 2>{256, 256},
        py::arg("slabs") = 1, py::arg("threads") = 0, py::arg("depth") = false,
        R"(Ray-traces a procedural scene into a light field in memory (as `lumigraph synth`; save() writes it).

scene: "fruit", "plane" or "depth" (lumigraph.scenes()). st: ST nodes (ns, nt), each >= 2. uv: UV samples per node
image (nu, nv). slabs: 1..6 slabs around the object (1 = the paper's benchmark slab). threads: 0 = all cores.
depth: also store each sample's ray-traced depth (`synth --depth`; render(depth="stored") uses it).
Releases the GIL; Ctrl-C raises KeyboardInterrupt.)");

    m.def(
        "truth",
        [](const std::string& scene, const Camera& camera, int threads) {
            const Image image = without_gil(ErrorKind::value, [&] {
                const auto s = scene_named(scene);
                WorkerPool pool(thread_count(threads));
                return render_truth(*s, camera, pool);
            });
            return image_to_array(image);
        },
        py::arg("scene"), py::arg("camera"), py::arg("threads") = 0,
        R"(The ray-traced ground truth of a procedural scene for camera (as `lumigraph truth`): an image
(height, width, 4) uint8, row 0 at the top. Releases the GIL; Ctrl-C raises KeyboardInterrupt.)");

    m.def(
        "import_folder",
        [](const std::string& path, const std::string& format, double fov_deg, double distance, int threads) {
            return std::make_shared<LightFieldHandle>(without_gil(ErrorKind::os, [&] {
                ImportOptions options;
                options.format = format;
                options.stanford.fov_deg = fov_deg;
                options.stanford.distance = distance;
                if (format != "auto" && format != "stanford" && format != "hci" && format != "grid")
                    fail("format '{}' is not one of: auto, stanford, hci, grid", format);
                if (!(fov_deg >= min_fov_deg && fov_deg < 180))
                    fail("fov_deg {} is outside [{}, 180)", fov_deg, min_fov_deg);
                if (!std::isfinite(distance))
                    fail("distance {}: expected a finite distance (0 or less = 3x the grid width)", distance);
                WorkerPool pool(thread_count(threads));
                return import_light_field(path, options, pool).light_field;
            }));
        },
        py::arg("path"), py::arg("format") = "auto", py::arg("fov_deg") = StanfordOptions{}.fov_deg,
        py::arg("distance") = StanfordOptions{}.distance, py::arg("threads") = 0,
        R"(Imports a folder of rectified camera-grid images as a one-slab light field (as `lumigraph import`).

path: a Stanford archive, an HCI benchmark scene or a folder with grid.json. format: "auto", "stanford", "hci" or
"grid". fov_deg, distance: stanford only (horizontal field of view; camera plane -> reference plane distance, 0 =
3x the grid width). Releases the GIL; Ctrl-C raises KeyboardInterrupt; a bad folder or file raises OSError.)");

    m.def(
        "evaluate",
        [](const py::object& source, const std::string& method, const std::string& basis, const std::string& format,
           int threads) {
            std::shared_ptr<const LightField> lf;
            std::string name = "light field";
            if (py::isinstance<LightFieldHandle>(source)) {
                lf = source.cast<const LightFieldHandle&>().light_field;
            } else {
                name = py::str(source).cast<std::string>();
                const H5pyLock h5py_lock;
                lf = without_gil(ErrorKind::os, [&] {
                    if (!std::filesystem::is_directory(name))
                        return std::make_shared<const LightField>(read_light_field(name));
                    ImportOptions options;
                    options.format = format;
                    WorkerPool pool(thread_count(threads));
                    return std::make_shared<const LightField>(import_light_field(name, options, pool).light_field);
                });
            }
            const HeldOutReport r = without_gil(ErrorKind::value, [&] {
                const Basis b = basis_named(basis);
                WorkerPool pool(thread_count(threads));
                try {
                    return evaluate_held_out(*lf, method, b, pool);
                } catch (const Interrupted&) {
                    throw;
                } catch (const Error& e) {
                    fail("{}: {}", name, e.what());
                }
            });
            return report_dict(r);
        },
        py::arg("source"), py::arg("method") = "rt", py::arg("basis") = "bilinear", py::arg("format") = "auto",
        py::arg("threads") = 0,
        R"(Quality on held-out views (as `lumigraph evaluate --hold-out odd --json`): keeps the nodes of even row and
column, reconstructs every other node's view with method and basis, scores it against the real image.

source: a LightField, a container path, or a source folder (imported in memory with format).
Returns a dict: method, basis, kept_grid, mean_psnr, worst_psnr, mean_ssim, baseline_mean_psnr (the nearest kept
view, unchanged), baseline_worst_psnr, baseline_mean_ssim, seconds, views (list of dicts per held-out node).
PSNR is in dB, float('inf') for identical images.)");

    m.def(
        "compare",
        [](const py::object& a, const py::object& b) {
            const Image ia = image_argument(a, "a"), ib = image_argument(b, "b");
            const auto [p, s] = without_gil(ErrorKind::value, [&] {
                if (ia.width() != ib.width() || ia.height() != ib.height())
                    fail("a is {}x{} but b is {}x{}: compare needs images of the same size", ia.width(), ia.height(),
                         ib.width(), ib.height());
                return std::pair{psnr(ia, ib), ssim(ia, ib)};
            });
            return py::dict(py::arg("psnr") = p, py::arg("ssim") = s);
        },
        py::arg("a"), py::arg("b"),
        R"(PSNR (dB over RGB, peak 255; float('inf') if identical) and SSIM between two images of the same size, as
`lumigraph compare`. a, b: arrays (height, width, 4 or 3) of uint8, or PNG/JPEG paths. Returns {'psnr', 'ssim'}.)");

    m.def(
        "read_image",
        [](const std::string& path) {
            return image_to_array(without_gil(ErrorKind::os, [&] { return read_image(path); }));
        },
        py::arg("path"), "A PNG or JPEG file as an array (height, width, 4) of uint8, row 0 at the top.");
    m.def(
        "write_png",
        [](const std::string& path, const py::object& image) {
            const Image i = with_gil(ErrorKind::value, [&] { return array_to_image(image, "image"); });
            without_gil(ErrorKind::os, [&] { write_png(path, i); });
        },
        py::arg("path"), py::arg("image"),
        "Writes an array (height, width, 4 or 3) of uint8, row 0 at the top, as an RGBA PNG, atomically.");
}

} // namespace lumigraph::python
