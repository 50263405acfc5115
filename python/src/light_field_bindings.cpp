// SPDX-License-Identifier: MIT
// lumigraph.SlabGeometry, lumigraph.Slab (samples as a zero-copy numpy view), lumigraph.LightField (open, from_arrays,
// save).
#include "bindings.h"
#include "call_guard.h"
#include "h5py_lock.h"
#include "light_field_handle.h"
#include "py_types.h"

#include "lumigraph/io/container.h"
#include "lumigraph/lightfield/light_field.h"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace lumigraph::python {
namespace {

using Rect4 = std::array<double, 4>;

Rect rect(const Rect4& r) {
    return {r[0], r[1], r[2], r[3]};
}
py::tuple rect_out(const Rect& r) {
    return py::make_tuple(r.x0, r.x1, r.y0, r.y1);
}

/// A 3x4 [R | t] or 4x4 rigid transform (None: identity). Throws lumigraph::Error if it is neither or not rigid.
RigidTransform transform_from(const py::object& value) {
    if (value.is_none()) return RigidTransform::identity();
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a || a.ndim() != 2 || a.shape(1) != 4 || (a.shape(0) != 3 && a.shape(0) != 4))
        fail("world_from_slab: expected a 3x4 [R | t] or 4x4 matrix");
    std::array<double, 12> m{};
    for (int i = 0; i < 12; ++i) m[i] = a.data()[i];
    if (a.shape(0) == 4 && !(a.at(3, 0) == 0 && a.at(3, 1) == 0 && a.at(3, 2) == 0 && a.at(3, 3) == 1))
        fail("world_from_slab: the last row of a 4x4 rigid transform must be 0 0 0 1");
    const RigidTransform t = RigidTransform::from_matrix(m);
    if (!t.is_finite() || t.rotation_error() > 1e-6)
        fail("world_from_slab: the rotation is not orthonormal and right-handed (error {:.3g})", t.rotation_error());
    return t;
}

py::array_t<double> transform_out(const RigidTransform& t) {
    py::array_t<double> out({3, 4});
    const auto m = t.to_matrix();
    std::copy(m.begin(), m.end(), out.mutable_data());
    return out;
}

/// A read-only array viewing the samples of slab `index`, kept alive (with the file mapping) by a capsule that
/// owns a reference to the light field.
py::array samples_view(const std::shared_ptr<const LightField>& lf, int index) {
    const Slab& slab = lf->slab(index);
    const SlabGeometry& g = slab.geometry();
    auto* owner = new std::shared_ptr<const LightField>(lf);
    py::capsule base(owner, [](void* p) { delete static_cast<std::shared_ptr<const LightField>*>(p); });
    const py::ssize_t px = 4;
    py::array view(py::dtype::of<std::uint8_t>(),
                   {py::ssize_t(g.nt), py::ssize_t(g.ns), py::ssize_t(g.nv), py::ssize_t(g.nu), px},
                   {py::ssize_t(g.ns) * g.nv * g.nu * px, py::ssize_t(g.nv) * g.nu * px, py::ssize_t(g.nu) * px, px,
                    py::ssize_t(1)},
                   reinterpret_cast<const std::uint8_t*>(slab.samples()), base);
    view.attr("setflags")(py::arg("write") = false);
    return view;
}

/// Keeps a numpy array alive for a light field that views its memory; the last owner may let go without the GIL.
std::shared_ptr<const void> array_owner(py::object array) {
    return std::shared_ptr<const void>(new py::object(std::move(array)), [](const void* p) {
        const py::gil_scoped_acquire gil;
        delete static_cast<const py::object*>(p);
    });
}

/// One slab of from_arrays: `samples` (nt, ns, nv, nu, 4) uint8, viewed where it is C-contiguous uint8, copied
/// otherwise; `g` completed with the array's counts.
Slab slab_from_array(const py::object& samples, SlabGeometry g, std::size_t index) {
    const std::string source = fmt::format("from_arrays: slab {}", index);
    const auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(samples);
    if (!a || a.ndim() != 5 || a.shape(4) != 4)
        fail("{}: samples must be an array (nt, ns, nv, nu, 4) of uint8", source);
    const int counts[4] = {int(a.shape(1)), int(a.shape(0)), int(a.shape(3)), int(a.shape(2))}; // ns, nt, nu, nv
    int* fields[4] = {&g.ns, &g.nt, &g.nu, &g.nv};
    const char* names[4] = {"ns", "nt", "nu", "nv"};
    for (int i = 0; i < 4; ++i) {
        if (*fields[i] != 0 && *fields[i] != counts[i])
            fail("{}: geometry has {} = {} but the samples have {}", source, names[i], *fields[i], counts[i]);
        *fields[i] = counts[i];
    }
    g.validate(source);
    return Slab::view(g, reinterpret_cast<const Rgba8*>(a.data()), array_owner(a));
}

std::vector<py::object> as_list(const py::object& value) {
    std::vector<py::object> out;
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value))
        for (const py::handle item : value) out.push_back(py::reinterpret_borrow<py::object>(item));
    else
        out.push_back(value);
    return out;
}

} // namespace

void bind_light_field(py::module_& m) {
    py::class_<SlabGeometry>(m, "SlabGeometry", R"(The geometry of one two-plane slab, in slab space.

UV plane at z = 0, ST plane at z = st_z > 0; x along s and u, y along t and v. ST nodes sit at the rectangle's
corners and inside (ns x nt of them); UV samples at pixel centres (nu x nv). world_from_slab maps slab space into
world space (a 3x4 [R | t] matrix).)")
        .def(py::init([](Rect4 st, Rect4 uv, double st_z, int ns, int nt, int nu, int nv,
                         const py::object& world_from_slab) {
                 return with_gil(ErrorKind::value, [&] {
                     SlabGeometry g;
                     g.st = rect(st);
                     g.uv = rect(uv);
                     g.st_z = st_z;
                     g.ns = ns, g.nt = nt, g.nu = nu, g.nv = nv;
                     g.world_from_slab = transform_from(world_from_slab);
                     return g;
                 });
             }),
             py::arg("st") = Rect4{-1, 1, -1, 1}, py::arg("uv") = Rect4{-1, 1, -1, 1}, py::arg("st_z") = 1.0,
             py::arg("ns") = 0, py::arg("nt") = 0, py::arg("nu") = 0, py::arg("nv") = 0,
             py::arg("world_from_slab") = py::none(),
             R"(st, uv: rectangles (x0, x1, y0, y1) on the ST and UV planes. st_z: ST plane distance.
ns, nt, nu, nv: node and sample counts (0: taken from the samples array in LightField.from_arrays).
world_from_slab: 3x4 [R | t] or 4x4 rigid transform, default identity.)")
        .def_property_readonly("st", [](const SlabGeometry& g) { return rect_out(g.st); })
        .def_property_readonly("uv", [](const SlabGeometry& g) { return rect_out(g.uv); })
        .def_readonly("st_z", &SlabGeometry::st_z)
        .def_readonly("ns", &SlabGeometry::ns)
        .def_readonly("nt", &SlabGeometry::nt)
        .def_readonly("nu", &SlabGeometry::nu)
        .def_readonly("nv", &SlabGeometry::nv)
        .def_property_readonly("world_from_slab",
                               [](const SlabGeometry& g) { return transform_out(g.world_from_slab); })
        .def("__eq__", [](const SlabGeometry& a, const SlabGeometry& b) { return a == b; })
        .def("__repr__", [](const SlabGeometry& g) {
            return fmt::format("lumigraph.SlabGeometry(st=({}, {}, {}, {}), uv=({}, {}, {}, {}), st_z={}, ns={}, "
                               "nt={}, nu={}, nv={})",
                               g.st.x0, g.st.x1, g.st.y0, g.st.y1, g.uv.x0, g.uv.x1, g.uv.y0, g.uv.y1, g.st_z, g.ns,
                               g.nt, g.nu, g.nv);
        });

    m.def("benchmark_slab_geometry", &benchmark_slab_geometry, py::arg("ns") = 32, py::arg("nt") = 32,
          py::arg("nu") = 256, py::arg("nv") = 256,
          "The benchmark slab of the paper's Table 1: UV [-1,1]^2 at z = 0, ST [-1,1]^2 at z = 1, world = slab space.");

    py::class_<SlabHandle>(m, "Slab", "One slab of a LightField: its geometry and its samples.")
        .def_property_readonly(
            "geometry", [](const SlabHandle& s) { return s.slab().geometry(); }, "The slab's SlabGeometry.")
        .def_property_readonly(
            "samples", [](const SlabHandle& s) { return samples_view(s.light_field, s.index); },
            R"(The samples L[t][s][v][u] as a read-only numpy array (nt, ns, nv, nu, 4) of uint8 RGBA.

No copy: it views the light field's memory (for an opened file, the file's memory mapping), and keeps it alive.
Node image [k, i] has nv rows of nu samples with row 0 at v0 (the bottom of the UV rectangle), unlike rendered
images, whose row 0 is the top.)")
        .def_readonly("index", &SlabHandle::index);

    py::class_<LightFieldHandle, std::shared_ptr<LightFieldHandle>>(m, "LightField",
                                                                    R"(A light field: 1 to 6 two-plane slabs.

Made by lumigraph.open(path), LightField.from_arrays, lumigraph.synth or lumigraph.import_folder. Immutable; safe to
render from several threads at once.)")
        .def_static(
            "from_arrays",
            [](const py::object& samples, const py::object& geometry) {
                const auto arrays = as_list(samples);
                const auto geometries = as_list(geometry);
                return with_gil(ErrorKind::value, [&] {
                    if (arrays.empty() || arrays.size() > std::size_t(max_slabs))
                        fail("from_arrays: {} slabs; a light field has 1..{}", arrays.size(), max_slabs);
                    if (geometries.size() != arrays.size())
                        fail("from_arrays: {} sample arrays but {} geometries", arrays.size(), geometries.size());
                    std::vector<Slab> slabs;
                    for (std::size_t i = 0; i < arrays.size(); ++i) {
                        if (!py::isinstance<SlabGeometry>(geometries[i]))
                            fail("from_arrays: geometry {} is not a lumigraph.SlabGeometry", i);
                        slabs.push_back(slab_from_array(arrays[i], geometries[i].cast<SlabGeometry>(), i));
                    }
                    return std::make_shared<LightFieldHandle>(LightField(std::move(slabs)));
                });
            },
            py::arg("samples"), py::arg("geometry"),
            R"(A light field from numpy arrays.

samples: one array (nt, ns, nv, nu, 4) of uint8 RGBA per slab (a list for several slabs), laid out as
Slab.samples. geometry: one SlabGeometry per slab; its counts may be 0 (taken from the array) or must match.
A C-contiguous uint8 array is used in place (no copy; do not change it afterwards), any other is copied.
Raises ValueError for a wrong shape or an invalid geometry.)")
        .def(
            "save",
            [](const LightFieldHandle& h, const std::string& path) {
                const H5pyLock h5py_lock;
                without_gil(ErrorKind::os, [&] { write_light_field(path, *h.light_field); });
            },
            py::arg("path"),
            "Writes the light field container (HDF5, docs/container.md) to path, atomically. Raises OSError.")
        .def_property_readonly(
            "slabs",
            [](const LightFieldHandle& h) {
                std::vector<SlabHandle> out;
                for (int i = 0; i < h.light_field->slab_count(); ++i) out.push_back({h.light_field, i});
                return out;
            },
            "The slabs (list of Slab), each with .geometry and .samples.")
        .def_property_readonly(
            "depth_origin",
            [](const LightFieldHandle& h) -> py::object {
                if (!h.light_field->has_depth_maps()) return py::none();
                return py::str(depth_origin_name(h.light_field->depth_origin()));
            },
            "Where the depth maps came from: 'ray-traced', 'estimated' or 'unknown' (the container's depth origin); "
            "None without depth maps. render(depth=\"stored\")'s default vote follows it.")
        .def("__len__", [](const LightFieldHandle& h) { return h.light_field->slab_count(); })
        .def_property_readonly(
            "sample_bytes", [](const LightFieldHandle& h) { return h.light_field->sample_bytes(); },
            "Bytes of all slabs' samples in memory.")
        .def("__repr__", [](const LightFieldHandle& h) {
            const SlabGeometry& g = h.light_field->slab(0).geometry();
            return fmt::format("<lumigraph.LightField: {} slab(s), slab 0 {}x{} nodes of {}x{} samples>",
                               h.light_field->slab_count(), g.ns, g.nt, g.nu, g.nv);
        });

    m.def(
        "open",
        [](const std::string& path) {
            const H5pyLock h5py_lock;
            return std::make_shared<LightFieldHandle>(
                without_gil(ErrorKind::os, [&] { return read_light_field(path); }));
        },
        py::arg("path"),
        R"(Opens a light field container (.h5): memory-maps the samples (no copy) after checking the file.

Raises OSError naming the file and the field for a missing, unreadable or invalid file.)");
}

} // namespace lumigraph::python
