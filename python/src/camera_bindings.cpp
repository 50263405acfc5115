// SPDX-License-Identifier: MIT
// lumigraph.Camera (look-at and film-plane forms, JSON) and camera paths.
#include "bindings.h"
#include "call_guard.h"
#include "py_types.h"

#include "lumigraph/core/camera.h"
#include "lumigraph/core/camera_json.h"
#include "lumigraph/lightfield/camera_paths.h"
#include "lumigraph/lightfield/light_field.h"

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace lumigraph::python {
namespace {

Camera checked(const Camera& c) {
    return with_gil(ErrorKind::value, [&] {
        c.validate("camera");
        return c;
    });
}

nlohmann::json parse_json_argument(const py::object& value, const char* what) {
    const std::string text = py::isinstance<py::str>(value)
                                 ? value.cast<std::string>()
                                 : py::module_::import("json").attr("dumps")(value).cast<std::string>();
    return with_gil(ErrorKind::value, [&] {
        try {
            return nlohmann::json::parse(text);
        } catch (const nlohmann::json::exception& e) {
            fail("{}: not valid JSON ({})", what, e.what());
        }
    });
}

py::object json_to_python(const nlohmann::json& j) {
    return py::module_::import("json").attr("loads")(j.dump());
}

} // namespace

void bind_camera(py::module_& m) {
    py::class_<Camera>(m, "Camera", R"(A pinhole camera in the paper's film-plane form, world space.

Pixel (x, y), with y up, has its centre at film_origin + (x+0.5) film_x + (y+0.5) film_y; its ray starts at eye.
Images rendered from it are numpy arrays (height, width, 4) with row 0 at the top (y = height-1).)")
        .def(py::init([](Vec3In eye, Vec3In film_origin, Vec3In film_x, Vec3In film_y, int width, int height) {
                 return checked(Camera{vec3(eye), vec3(film_origin), vec3(film_x), vec3(film_y), width, height});
             }),
             py::arg("eye"), py::arg("film_origin"), py::arg("film_x"), py::arg("film_y"), py::arg("width"),
             py::arg("height"),
             R"(The film-plane form (off-axis and sheared views).

eye: (x, y, z) centre of projection. film_origin: lower-left corner of the film. film_x, film_y: one pixel's step
along the film's x and y (up) axes. width, height: image size in pixels (1..32768).
Raises ValueError if the camera is degenerate.)")
        .def_static(
            "look_at",
            [](Vec3In eye, Vec3In look_at, Vec3In up, double fov_deg, int width, int height, double focal_plane_z,
               double aperture) {
                return with_gil(ErrorKind::value, [&] {
                    if (!(fov_deg >= min_fov_deg && fov_deg < 180))
                        fail("fov_deg {} is outside [{}, 180)", fov_deg, min_fov_deg);
                    Camera c = Camera::look_at(vec3(eye), vec3(look_at), vec3(up), fov_deg, width, height);
                    c.focal_plane_z = focal_plane_z;
                    c.aperture = aperture;
                    return checked(c);
                });
            },
            py::arg("eye"), py::arg("look_at"), py::arg("up") = Vec3In{0, 1, 0}, py::arg("fov_deg") = 36.0,
            py::arg("width") = 512, py::arg("height") = 512, py::arg("focal_plane_z") = 0.0, py::arg("aperture") = 0.0,
            R"(A camera at eye looking at look_at (world space), as the CLI's --eye/--look-at/--up/--fov/--size.

up: the up vector (default (0, 1, 0)). fov_deg: vertical field of view in degrees, [0.001, 180). The film plane
lies at the look-at distance. focal_plane_z, aperture: the lens (see with_lens). Raises ValueError if the camera is
degenerate.)")
        .def_static(
            "from_json",
            [](const py::object& value) {
                const nlohmann::json j = parse_json_argument(value, "camera JSON");
                return with_gil(ErrorKind::value, [&] { return camera_from_json(j, "camera JSON"); });
            },
            py::arg("json"),
            R"(A camera from JSON text or a dict: {"eye","look_at","up","fov_deg","width","height"} or the film-plane
form {"eye","film_origin","film_x","film_y","width","height"} (the CLI's --camera file format).)")
        .def_static(
            "read",
            [](const std::string& path) { return without_gil(ErrorKind::os, [&] { return read_camera_file(path); }); },
            py::arg("path"), "A camera from a JSON file (the CLI's --camera FILE).")
        .def(
            "to_json", [](const Camera& c) { return json_to_python(camera_to_json(c)); },
            "The film-plane form as a dict, which round-trips exactly through from_json.")
        .def_property_readonly("eye", [](const Camera& c) { return vec3_out(c.eye); })
        .def_property_readonly("film_origin", [](const Camera& c) { return vec3_out(c.film_origin); })
        .def_property_readonly("film_x", [](const Camera& c) { return vec3_out(c.film_x); })
        .def_property_readonly("film_y", [](const Camera& c) { return vec3_out(c.film_y); })
        .def(
            "with_lens",
            [](const Camera& c, double focal_plane_z, double aperture) {
                Camera l = c;
                l.focal_plane_z = focal_plane_z;
                l.aperture = aperture;
                return checked(l);
            },
            py::arg("focal_plane_z") = 0.0, py::arg("aperture") = 0.0,
            R"(This camera with a lens (the CLI's --focal-plane and --aperture; JSON keys focal_plane_z, aperture).

focal_plane_z: each slab's nodes look up the UV plane through the ray's point on the plane z = focal_plane_z of that
slab's space (0: the UV plane, the plain lookup). aperture: the ST basis widened this many node spacings, still a
partition of unity (0: the basis as it is; else 1..16). Every method renders it. Raises ValueError out of range.)")
        .def_readonly("focal_plane_z", &Camera::focal_plane_z)
        .def_readonly("aperture", &Camera::aperture)
        .def_readonly("width", &Camera::width)
        .def_readonly("height", &Camera::height)
        .def("__eq__", [](const Camera& a, const Camera& b) { return camera_to_json(a) == camera_to_json(b); })
        .def("__repr__",
             [](const Camera& c) { return "lumigraph.Camera.from_json('" + camera_to_json(c).dump() + "')"; });

    m.def(
        "benchmark_camera", [](int width, int height) { return checked(benchmark_camera(width, height)); },
        py::arg("width") = 512, py::arg("height") = 512,
        "The paper's benchmark view (Table 1): on the axis at z = 1/tan(18 deg), looking down -z, 36 degrees.");

    m.def(
        "read_camera_path",
        [](const std::string& path) { return without_gil(ErrorKind::os, [&] { return read_camera_path_file(path); }); },
        py::arg("path"), "The cameras of a path file (a JSON list of cameras, as `lumigraph path` writes).");
    m.def(
        "write_camera_path",
        [](const std::string& path, const std::vector<Camera>& cameras) {
            without_gil(ErrorKind::os, [&] { write_camera_path_file(path, cameras); });
        },
        py::arg("path"), py::arg("cameras"), "Writes cameras as a path file (film-plane form), atomically.");
    m.def(
        "camera_path",
        [](const std::string& kind, int frames, int width, int height, double fov_deg, const SlabGeometry* geometry) {
            return with_gil(ErrorKind::value, [&] {
                const auto k = parse_path_kind(kind);
                if (!k) fail("path kind '{}' is not one of: orbit, wobble", kind);
                if (frames < 1 || frames > max_path_frames) fail("frames {} is outside 1..{}", frames, max_path_frames);
                if (width < 1 || width > max_image_side || height < 1 || height > max_image_side)
                    fail("size {}x{} is outside 1..{}", width, height, max_image_side);
                if (!(fov_deg >= min_fov_deg && fov_deg < 180))
                    fail("fov_deg {} is outside [{}, 180)", fov_deg, min_fov_deg);
                const SlabGeometry slab = geometry ? *geometry : benchmark_slab_geometry(32, 32, 256, 256);
                return make_camera_path(*k, slab, frames, width, height, fov_deg);
            });
        },
        py::arg("kind"), py::arg("frames") = 60, py::arg("width") = 512, py::arg("height") = 512,
        py::arg("fov_deg") = 36.0, py::arg("geometry") = nullptr,
        R"(A deterministic camera path (list of Camera) inside a slab's viewing region, as `lumigraph path`.

kind: "orbit" (a circle) or "wobble" (smooth irregular motion). frames: cameras in the path. width, height, fov_deg:
of every camera. geometry: the SlabGeometry to frame (e.g. lf.slabs[0].geometry); default the benchmark slab.)");
}

} // namespace lumigraph::python
