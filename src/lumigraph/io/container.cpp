// SPDX-License-Identifier: MIT
// The HDF5 light field container: writing, validation, memory-mapped loading (schema: docs/container.md).
#include "lumigraph/io/container.h"

#include "lumigraph/compress/bc1_codec.h"
#include "lumigraph/compress/vq_codec.h"
#include "lumigraph/compress/zstd_index_coding.h"
#include "lumigraph/core/atomic_file.h"
#include "lumigraph/core/error.h"
#include "lumigraph/io/container_isolation.h"
#include "lumigraph/io/hdf5_handle.h"
#include "lumigraph/io/mapped_file.h"
#include "lumigraph/io/sparse_file_mapping.h"
#include "lumigraph/parallel/worker_pool.h"

#include <fmt/ranges.h>
#include <zstd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <limits>
#include <optional>
#include <unistd.h>
#include <vector>

namespace lumigraph {
namespace {

using detail::hdf5_error_text;
using detail::Hdf5Handle;

constexpr const char* format_name = "lumigraph";
constexpr const char* slabs_group = "slabs";
constexpr const char* samples_name = "samples";
// Optional per slab, raw or compressed (schema version 2): float32 [nt, ns, nv, nu], the z each sample sees.
constexpr const char* depth_name = "depth";
constexpr const char* depth_origin_attribute = "origin";
// The compressed form of a slab's samples (schema version 2; docs/container.md).
constexpr const char* bc1_blocks_name = "bc1_blocks";
constexpr const char* bc3_blocks_name = "bc3_blocks";
/// The dataset holding a BC1 or BC3 slab's blocks.
const char* s3tc_blocks_name(Codec codec) {
    return codec == Codec::bc3 ? bc3_blocks_name : bc1_blocks_name;
}
constexpr const char* vq_codebook_name = "vq_codebook";
constexpr const char* vq_indices_name = "vq_indices";
constexpr const char* vq_indices_zstd_name = "vq_indices_zstd";
constexpr std::array<unsigned char, 8> hdf5_signature{0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
// Longest fixed-length string attribute we read; ours are a few bytes.
constexpr std::size_t max_string_bytes = 4096;

std::string slab_path(int i) {
    return fmt::format("/{}/{}", slabs_group, i);
}

// ---- Reading
// -------------------------------------------------------------------------------------------------------

/// One open container being read: the file name for messages and the open HDF5 file.
struct Reader {
    std::string path;
    Hdf5Handle file;
    std::int64_t schema_version = 0;

    [[noreturn]] void hdf5_failed(const std::string& field, const char* what) const {
        fail("{}: {}: cannot {}: {}", path, field, what, hdf5_error_text());
    }
    template <typename T> T checked(T rc, const std::string& field, const char* what) const {
        if (rc < 0) hdf5_failed(field, what);
        return rc;
    }
    Hdf5Handle handle(hid_t id, Hdf5Handle::Closer closer, const std::string& field, const char* what) const {
        if (id < 0) hdf5_failed(field, what);
        return {id, closer};
    }
};

/// HDF5 follows soft and external links on open, an external one into another file whose offsets mean nothing
/// in this one: every group and dataset read must be a hard link, the object itself in this file.
void require_hard_link(const Reader& r, hid_t parent, const char* name, const std::string& field) {
    H5L_info_t link{};
    r.checked(H5Lget_info(parent, name, &link, H5P_DEFAULT), field, "look up");
    if (link.type == H5L_TYPE_HARD) return;
    fail("{}: {}: is {} link, expected the object itself stored in this file", r.path, field,
         link.type == H5L_TYPE_SOFT       ? "a soft"
         : link.type == H5L_TYPE_EXTERNAL ? "an external"
                                          : "a user-defined");
}

std::string attribute_field(const std::string& object, const char* name) {
    return object == "/" ? fmt::format("attribute '{}'", name) : fmt::format("{} attribute '{}'", object, name);
}

const char* type_class_name(H5T_class_t c) {
    switch (c) {
    case H5T_INTEGER:
        return "integer";
    case H5T_FLOAT:
        return "float";
    case H5T_STRING:
        return "string";
    case H5T_COMPOUND:
        return "compound";
    case H5T_ARRAY:
        return "array";
    case H5T_ENUM:
        return "enum";
    case H5T_VLEN:
        return "variable-length sequence";
    default:
        return "other";
    }
}

/// Dimensions of a dataspace: empty for a scalar; fails for a null dataspace or rank above `max_rank`.
std::vector<hsize_t> extent_of(const Reader& r, hid_t space, const std::string& field, int max_rank) {
    const H5S_class_t kind = H5Sget_simple_extent_type(space);
    if (kind == H5S_SCALAR) return {};
    if (kind != H5S_SIMPLE) fail("{}: {}: holds no data (null or unknown dataspace)", r.path, field);
    const int rank = r.checked(H5Sget_simple_extent_ndims(space), field, "read the shape");
    if (rank > max_rank) fail("{}: {}: rank {} is too high, expected at most {}", r.path, field, rank, max_rank);
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    r.checked(H5Sget_simple_extent_dims(space, dims.data(), nullptr), field, "read the shape");
    return dims;
}

std::string shape_text(const std::vector<hsize_t>& dims) {
    return dims.empty() ? std::string("scalar") : fmt::format("[{}]", fmt::join(dims, ", "));
}

struct OpenAttribute {
    Hdf5Handle attribute, type, space;
    H5T_class_t type_class = H5T_NO_CLASS;
    std::vector<hsize_t> dims;
};

OpenAttribute open_attribute(const Reader& r, hid_t object, const std::string& object_path, const char* name) {
    const std::string field = attribute_field(object_path, name);
    if (r.checked(H5Aexists(object, name), field, "look up") == 0) fail("{}: {}: missing", r.path, field);
    OpenAttribute a;
    a.attribute = r.handle(H5Aopen(object, name, H5P_DEFAULT), H5Aclose, field, "open");
    a.type = r.handle(H5Aget_type(a.attribute.get()), H5Tclose, field, "read the type");
    a.space = r.handle(H5Aget_space(a.attribute.get()), H5Sclose, field, "read the shape");
    a.type_class = H5Tget_class(a.type.get());
    a.dims = extent_of(r, a.space.get(), field, 8);
    return a;
}

std::size_t element_count(const std::vector<hsize_t>& dims) {
    std::size_t n = 1;
    for (hsize_t d : dims) n = d > 64 || n * d > 64 ? 65 : n * std::size_t(d); // only small attributes are valid
    return n;
}

void expect_one_value(const Reader& r, const OpenAttribute& a, const std::string& field) {
    if (element_count(a.dims) != 1)
        fail("{}: {}: shape {}, expected a single value", r.path, field, shape_text(a.dims));
}

std::string read_string_attribute(const Reader& r, hid_t object, const std::string& object_path, const char* name) {
    const std::string field = attribute_field(object_path, name);
    OpenAttribute a = open_attribute(r, object, object_path, name);
    if (a.type_class != H5T_STRING)
        fail("{}: {}: {} value, expected a string", r.path, field, type_class_name(a.type_class));
    expect_one_value(r, a, field);
    const htri_t variable = r.checked(H5Tis_variable_str(a.type.get()), field, "read the type");
    if (variable > 0) {
        Hdf5Handle memory = r.handle(H5Tcopy(H5T_C_S1), H5Tclose, field, "make a string type");
        r.checked(H5Tset_size(memory.get(), H5T_VARIABLE), field, "make a string type");
        r.checked(H5Tset_cset(memory.get(), H5Tget_cset(a.type.get())), field, "make a string type");
        char* text = nullptr;
        r.checked(H5Aread(a.attribute.get(), memory.get(), &text), field, "read");
        std::string value = text ? text : "";
        H5free_memory(text);
        return value;
    }
    const std::size_t size = H5Tget_size(a.type.get());
    if (size == 0 || size > max_string_bytes)
        fail("{}: {}: string of {} bytes, expected 1..{}", r.path, field, size, max_string_bytes);
    std::string value(size, '\0');
    r.checked(H5Aread(a.attribute.get(), a.type.get(), value.data()), field, "read");
    value.resize(std::strlen(value.c_str()));                       // null-terminated
    while (!value.empty() && value.back() == ' ') value.pop_back(); // space-padded (MATLAB, Fortran)
    return value;
}

std::int64_t read_int_attribute(const Reader& r, hid_t object, const std::string& object_path, const char* name) {
    const std::string field = attribute_field(object_path, name);
    OpenAttribute a = open_attribute(r, object, object_path, name);
    if (a.type_class != H5T_INTEGER)
        fail("{}: {}: {} value, expected an integer", r.path, field, type_class_name(a.type_class));
    expect_one_value(r, a, field);
    std::int64_t value = 0;
    r.checked(H5Aread(a.attribute.get(), H5T_NATIVE_INT64, &value), field, "read");
    return value;
}

/// Reads a float attribute of exactly `shape` (empty: one value, scalar or [1]) as float64.
std::vector<double> read_float_attribute(const Reader& r, hid_t object, const std::string& object_path,
                                         const char* name, const std::vector<hsize_t>& shape) {
    const std::string field = attribute_field(object_path, name);
    OpenAttribute a = open_attribute(r, object, object_path, name);
    if (a.type_class != H5T_FLOAT)
        fail("{}: {}: {} values, expected float64", r.path, field, type_class_name(a.type_class));
    if (shape.empty())
        expect_one_value(r, a, field);
    else if (a.dims != shape)
        fail("{}: {}: shape {}, expected {}", r.path, field, shape_text(a.dims), shape_text(shape));
    std::vector<double> values(element_count(a.dims));
    r.checked(H5Aread(a.attribute.get(), H5T_NATIVE_DOUBLE, values.data()), field, "read");
    return values;
}

Rect read_extent(const Reader& r, hid_t group, const std::string& group_path, const char* name, const char* axes) {
    const std::string field = attribute_field(group_path, name);
    const std::vector<double> e = read_float_attribute(r, group, group_path, name, {4});
    for (double x : e)
        if (!std::isfinite(x)) fail("{}: {}: [{}] is not finite", r.path, field, fmt::join(e, ", "));
    if (!(e[1] > e[0]) || !(e[3] > e[2]))
        fail("{}: {}: [{}] is empty or reversed, expected {}0 < {}1 and {}0 < {}1", r.path, field, fmt::join(e, ", "),
             axes[0], axes[0], axes[1], axes[1]);
    return {e[0], e[1], e[2], e[3]};
}

/// What we learnt about one slab's samples dataset without reading it.
struct SlabRecord {
    SlabGeometry geometry;
    Hdf5Handle dataset;
    std::optional<std::uint64_t> file_offset; ///< set where the samples are contiguous, uncompressed and in the file
    std::uint64_t stored_bytes = 0;
    // The compressed form (codec set): bc1 blocks in payload[0]; vq codebook in payload[0], indices in payload[1].
    std::optional<Codec> codec;
    Hdf5Handle payload[2];
    VqBlockShape vq_block;
    int codebook_size = 0;
    bool zstd_indices = false;
    std::uint64_t zstd_bytes = 0;
    Hdf5Handle depth;                                ///< the optional depth dataset, validated but unread
    DepthOrigin depth_origin = DepthOrigin::unknown; ///< its "origin" attribute
};

/// Reads an integer array attribute of exactly `n` values.
std::vector<std::int64_t> read_int_array_attribute(const Reader& r, hid_t object, const std::string& object_path,
                                                   const char* name, std::size_t n) {
    const std::string field = attribute_field(object_path, name);
    OpenAttribute a = open_attribute(r, object, object_path, name);
    if (a.type_class != H5T_INTEGER)
        fail("{}: {}: {} values, expected integers", r.path, field, type_class_name(a.type_class));
    if (a.dims.size() != 1 || a.dims[0] != n)
        fail("{}: {}: shape {}, expected [{}]", r.path, field, shape_text(a.dims), n);
    std::vector<std::int64_t> values(n);
    r.checked(H5Aread(a.attribute.get(), H5T_NATIVE_INT64, values.data()), field, "read");
    return values;
}

/// Opens one dataset of the compressed form: a hard link to an unsigned integer dataset of `element_bytes` and at
/// most rank 8; returns its shape.
std::vector<hsize_t> open_payload(const Reader& r, hid_t group, const std::string& field, const char* name,
                                  std::size_t element_bytes, Hdf5Handle& dataset) {
    if (r.checked(H5Lexists(group, name, H5P_DEFAULT), field, "look up") == 0) fail("{}: {}: missing", r.path, field);
    require_hard_link(r, group, name, field);
    dataset = r.handle(H5Dopen2(group, name, H5P_DEFAULT), H5Dclose, field, "open as a dataset");
    Hdf5Handle type = r.handle(H5Dget_type(dataset.get()), H5Tclose, field, "read the type");
    const H5T_class_t type_class = H5Tget_class(type.get());
    if (type_class != H5T_INTEGER || H5Tget_size(type.get()) != element_bytes ||
        H5Tget_sign(type.get()) != H5T_SGN_NONE)
        fail("{}: {}: {} values of {} bytes, expected uint{}", r.path, field, type_class_name(type_class),
             H5Tget_size(type.get()), 8 * element_bytes);
    Hdf5Handle space = r.handle(H5Dget_space(dataset.get()), H5Sclose, field, "read the shape");
    return extent_of(r, space.get(), field, 8);
}

/// A dataset's storage is one our reader handles: contiguous, chunked or compact (not virtual), inside this file
/// (else `external_message`), every filter available. Returns the layout.
H5D_layout_t check_storage_kind(const Reader& r, hid_t dataset, const std::string& field,
                                const char* external_message) {
    Hdf5Handle dcpl = r.handle(H5Dget_create_plist(dataset), H5Pclose, field, "read the storage properties");
    const H5D_layout_t layout = H5Pget_layout(dcpl.get());
    if (layout != H5D_CONTIGUOUS && layout != H5D_CHUNKED && layout != H5D_COMPACT)
        fail("{}: {}: unsupported storage layout (virtual or unknown), expected contiguous", r.path, field);
    if (r.checked(H5Pget_external_count(dcpl.get()), field, "read the storage properties") > 0)
        fail("{}: {}: {}", r.path, field, external_message);
    const int filters = r.checked(H5Pget_nfilters(dcpl.get()), field, "read the filters");
    for (int i = 0; i < filters; ++i) {
        unsigned flags = 0;
        std::size_t n_values = 0;
        char name[64] = {};
        unsigned config = 0;
        const H5Z_filter_t id =
            H5Pget_filter2(dcpl.get(), unsigned(i), &flags, &n_values, nullptr, sizeof name, name, &config);
        if (id < 0) r.hdf5_failed(field, "read the filters");
        if (H5Zfilter_avail(id) <= 0)
            fail("{}: {}: compressed with filter {} '{}', which this HDF5 library lacks", r.path, field, id, name);
    }
    return layout;
}

/// Storage checks of a compressed-form dataset that must hold `bytes`: inside this file, not virtual, filters
/// available, and where contiguous written and within the file. Returns the bytes it occupies on disk.
std::uint64_t check_payload_storage(const Reader& r, hid_t dataset, const std::string& field, std::uint64_t bytes,
                                    std::uint64_t file_bytes) {
    const H5D_layout_t layout =
        check_storage_kind(r, dataset, field, "stored in external files, expected it inside this file");
    const std::uint64_t stored = H5Dget_storage_size(dataset);
    if (layout != H5D_CONTIGUOUS) return stored;
    const haddr_t offset = H5Dget_offset(dataset);
    if (offset == HADDR_UNDEF) fail("{}: {}: never written (no storage allocated)", r.path, field);
    if (stored != bytes) fail("{}: {}: storage holds {} bytes, but its shape needs {}", r.path, field, stored, bytes);
    if (offset > file_bytes || bytes > file_bytes - offset)
        fail("{}: {}: truncated: data occupies bytes {}..{} but the file has only {} bytes", r.path, field, offset,
             offset + bytes, file_bytes);
    return stored;
}

/// The slab's counts from a shape [nt, ns, nv, nu, 4], range-checked before any product is formed.
void set_counts(const Reader& r, const std::string& field, const std::vector<hsize_t>& dims, SlabGeometry& g) {
    if (dims.size() != 5 || dims[4] != 4)
        fail("{}: {}: shape {}, expected [nt, ns, nv, nu, 4]", r.path, field, shape_text(dims));
    const auto check_count = [&](hsize_t n, hsize_t lo, hsize_t hi, const char* name) {
        if (n < lo || n > hi)
            fail("{}: {}: shape {}: {} = {} is outside {}..{}", r.path, field, shape_text(dims), name, n, lo, hi);
        return int(n);
    };
    g.nt = check_count(dims[0], 2, max_st_nodes_per_axis, "nt");
    g.ns = check_count(dims[1], 2, max_st_nodes_per_axis, "ns");
    g.nv = check_count(dims[2], 1, max_uv_samples_per_axis, "nv");
    g.nu = check_count(dims[3], 1, max_uv_samples_per_axis, "nu");
}

/// The compressed form of a slab (attribute `codec` present): every attribute and dataset checked against the
/// geometry, nothing read.
void read_compressed_record(const Reader& r, hid_t group, const std::string& group_path, SlabRecord& slab,
                            std::uint64_t file_bytes) {
    SlabGeometry& g = slab.geometry;
    const std::string codec_field = attribute_field(group_path, "codec");
    if (r.schema_version < 2)
        fail("{}: {}: a compressed slab needs schema version 2, but the file says {}", r.path, codec_field,
             r.schema_version);
    const std::string codec = read_string_attribute(r, group, group_path, "codec");
    if (codec == "bc1")
        slab.codec = Codec::bc1;
    else if (codec == "bc3")
        slab.codec = Codec::bc3;
    else if (codec == "vq")
        slab.codec = Codec::vq;
    else
        fail("{}: {}: '{}', expected 'bc1', 'bc3' or 'vq'", r.path, codec_field, excerpt(codec));
    if (r.checked(H5Lexists(group, samples_name, H5P_DEFAULT), group_path, "look up") > 0)
        fail("{}: {}/{}: present beside codec '{}', expected either raw samples or their compressed form", r.path,
             group_path, samples_name, codec);
    const std::string shape_field = attribute_field(group_path, "samples_shape");
    const std::vector<std::int64_t> shape = read_int_array_attribute(r, group, group_path, "samples_shape", 5);
    std::vector<hsize_t> dims;
    for (std::int64_t n : shape) {
        if (n < 0) fail("{}: {}: [{}] has a negative count", r.path, shape_field, fmt::join(shape, ", "));
        dims.push_back(hsize_t(n));
    }
    set_counts(r, shape_field, dims, g);
    g.validate(fmt::format("{}: {}", r.path, group_path));

    if (*slab.codec != Codec::vq) {
        const char* name = s3tc_blocks_name(*slab.codec);
        const std::string field = group_path + "/" + name;
        const std::vector<hsize_t> got = open_payload(r, group, field, name, 1, slab.payload[0]);
        const std::size_t block_bytes = s3tc_block_bytes(*slab.codec);
        const std::vector<hsize_t> want{hsize_t(g.nt), hsize_t(g.ns), hsize_t(bc1_blocks_along(g.nv)),
                                        hsize_t(bc1_blocks_along(g.nu)), block_bytes};
        if (got != want)
            fail("{}: {}: shape {}, expected {} (samples_shape {}x{}x{}x{}x4 in 4x4 blocks of {} bytes)", r.path, field,
                 shape_text(got), shape_text(want), g.nt, g.ns, g.nv, g.nu, block_bytes);
        slab.stored_bytes =
            check_payload_storage(r, slab.payload[0].get(), field, s3tc_slab_bytes(g, *slab.codec), file_bytes);
        return;
    }
    const std::string block_field = attribute_field(group_path, "vq_block");
    const std::vector<std::int64_t> block = read_int_array_attribute(r, group, group_path, "vq_block", 4);
    for (std::int64_t side : block)
        if (side < 1 || side > max_vq_block_side)
            fail("{}: {}: [{}]: each side must be 1..{}", r.path, block_field, fmt::join(block, ", "),
                 max_vq_block_side);
    slab.vq_block = {int(block[0]), int(block[1]), int(block[2]), int(block[3])};
    const VqBlockShape& b = slab.vq_block;

    const std::string codebook_field = group_path + "/" + vq_codebook_name;
    const std::vector<hsize_t> cb = open_payload(r, group, codebook_field, vq_codebook_name, 1, slab.payload[0]);
    if (cb.size() != 6 || cb[1] != hsize_t(b.bt) || cb[2] != hsize_t(b.bs) || cb[3] != hsize_t(b.bv) ||
        cb[4] != hsize_t(b.bu) || cb[5] != 4)
        fail("{}: {}: shape {}, expected [K, {}, {}, {}, {}, 4] (vq_block)", r.path, codebook_field, shape_text(cb),
             b.bt, b.bs, b.bv, b.bu);
    if (cb[0] < 1 || cb[0] > hsize_t(max_vq_codebook_size))
        fail("{}: {}: {} codewords, expected 1..{}", r.path, codebook_field, cb[0], max_vq_codebook_size);
    slab.codebook_size = int(cb[0]);
    slab.stored_bytes = check_payload_storage(r, slab.payload[0].get(), codebook_field,
                                              std::uint64_t(slab.codebook_size) * b.samples() * 4, file_bytes);

    const std::size_t count = vq_index_count(g, b);
    const bool plain = r.checked(H5Lexists(group, vq_indices_name, H5P_DEFAULT), group_path, "look up") > 0;
    const bool coded = r.checked(H5Lexists(group, vq_indices_zstd_name, H5P_DEFAULT), group_path, "look up") > 0;
    if (plain == coded)
        fail("{}: {}: holds {} of {} and {}, expected exactly one", r.path, group_path, plain ? "both" : "neither",
             vq_indices_name, vq_indices_zstd_name);
    if (plain) {
        const std::string field = group_path + "/" + vq_indices_name;
        const std::vector<hsize_t> got = open_payload(r, group, field, vq_indices_name, 2, slab.payload[1]);
        const std::vector<hsize_t> want{hsize_t(vq_blocks_along(g.nt, b.bt)), hsize_t(vq_blocks_along(g.ns, b.bs)),
                                        hsize_t(vq_blocks_along(g.nv, b.bv)), hsize_t(vq_blocks_along(g.nu, b.bu))};
        if (got != want)
            fail("{}: {}: shape {}, expected {} (samples_shape in vq_block blocks)", r.path, field, shape_text(got),
                 shape_text(want));
        slab.stored_bytes += check_payload_storage(r, slab.payload[1].get(), field, 2 * count, file_bytes);
        return;
    }
    const std::string field = group_path + "/" + vq_indices_zstd_name;
    const std::vector<hsize_t> got = open_payload(r, group, field, vq_indices_zstd_name, 1, slab.payload[1]);
    const std::uint64_t bound = ZSTD_compressBound(2 * count);
    if (got.size() != 1 || got[0] < 1 || got[0] > bound)
        fail("{}: {}: shape {}, expected [n] with n in 1..{} (one zstd frame of {} indices)", r.path, field,
             shape_text(got), bound, count);
    slab.zstd_indices = true;
    slab.zstd_bytes = got[0];
    slab.stored_bytes += check_payload_storage(r, slab.payload[1].get(), field, slab.zstd_bytes, file_bytes);
}

/// The optional depth dataset of a slab whose geometry is known: a hard link to a float dataset of shape
/// [nt, ns, nv, nu] stored in this file, in a version-2 file. Its values are checked when read.
void read_depth_record(const Reader& r, hid_t group, const std::string& group_path, SlabRecord& slab) {
    const std::string field = group_path + "/" + depth_name;
    if (r.checked(H5Lexists(group, depth_name, H5P_DEFAULT), field, "look up") == 0) return;
    if (r.schema_version < 2)
        fail("{}: {}: a depth map needs schema version 2, but the file says {}", r.path, field, r.schema_version);
    require_hard_link(r, group, depth_name, field);
    slab.depth = r.handle(H5Dopen2(group, depth_name, H5P_DEFAULT), H5Dclose, field, "open as a dataset");
    Hdf5Handle type = r.handle(H5Dget_type(slab.depth.get()), H5Tclose, field, "read the type");
    const H5T_class_t type_class = H5Tget_class(type.get());
    if (type_class != H5T_FLOAT)
        fail("{}: {}: {} values, expected float32 (slab-space z per sample)", r.path, field,
             type_class_name(type_class));
    Hdf5Handle space = r.handle(H5Dget_space(slab.depth.get()), H5Sclose, field, "read the shape");
    const std::vector<hsize_t> got = extent_of(r, space.get(), field, 8);
    const SlabGeometry& g = slab.geometry;
    const std::vector<hsize_t> want{hsize_t(g.nt), hsize_t(g.ns), hsize_t(g.nv), hsize_t(g.nu)};
    if (got != want)
        fail("{}: {}: shape {}, expected {} (nt, ns, nv, nu of the samples)", r.path, field, shape_text(got),
             shape_text(want));
    check_storage_kind(r, slab.depth.get(), field, "stored in external files, expected it inside this file");
    if (r.checked(H5Aexists(slab.depth.get(), depth_origin_attribute), attribute_field(field, depth_origin_attribute),
                  "look up") > 0) {
        const std::string name = read_string_attribute(r, slab.depth.get(), field, depth_origin_attribute);
        const std::optional<DepthOrigin> origin = parse_depth_origin(name);
        if (!origin)
            fail("{}: {}: '{}', expected '{}', '{}' or '{}'", r.path, attribute_field(field, depth_origin_attribute),
                 name, depth_origin_name(DepthOrigin::ray_traced), depth_origin_name(DepthOrigin::estimated),
                 depth_origin_name(DepthOrigin::unknown));
        slab.depth_origin = *origin;
    }
}

/// Reads and checks the depth map of `record`, if it has one.
std::shared_ptr<const std::vector<float>> read_depth_values(const Reader& r, const SlabRecord& record, int index) {
    if (!record.depth.valid()) return nullptr;
    const std::string field = slab_path(index) + "/" + depth_name;
    auto depth = std::make_shared<std::vector<float>>(record.geometry.sample_count());
    r.checked(H5Dread(record.depth.get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, depth->data()), field,
              "read");
    validate_depth_values(record.geometry, depth->data(), depth->size(), r.path + ": " + field);
    return depth;
}

void check_dataset_storage(const Reader& r, SlabRecord& slab, const std::string& field, std::uint64_t file_bytes) {
    const hid_t ds = slab.dataset.get();
    const H5D_layout_t layout =
        check_storage_kind(r, ds, field, "samples stored in external files, expected them inside this file");
    slab.stored_bytes = H5Dget_storage_size(ds);
    const std::uint64_t bytes = slab.geometry.sample_bytes();
    if (layout != H5D_CONTIGUOUS) return;
    const haddr_t offset = H5Dget_offset(ds);
    if (offset == HADDR_UNDEF) return; // never written: reads give the fill value
    if (slab.stored_bytes != bytes)
        fail("{}: {}: storage holds {} bytes, but shape {}x{}x{}x{}x4 needs {}", r.path, field, slab.stored_bytes,
             slab.geometry.nt, slab.geometry.ns, slab.geometry.nv, slab.geometry.nu, bytes);
    if (offset > file_bytes || bytes > file_bytes - offset)
        fail("{}: {}: truncated: samples occupy bytes {}..{} but the file has only {} bytes", r.path, field, offset,
             offset + bytes, file_bytes);
    slab.file_offset = offset;
}

SlabRecord read_slab(const Reader& r, int index, std::uint64_t file_bytes) {
    const std::string group_path = slab_path(index);
    SlabRecord slab;
    SlabGeometry& g = slab.geometry;
    Hdf5Handle group =
        r.handle(H5Gopen2(r.file.get(), group_path.c_str(), H5P_DEFAULT), H5Gclose, group_path, "open as a group");
    g.st = read_extent(r, group.get(), group_path, "st_extent", "st");
    g.uv = read_extent(r, group.get(), group_path, "uv_extent", "uv");
    g.st_z = read_float_attribute(r, group.get(), group_path, "st_z", {})[0];
    if (!std::isfinite(g.st_z) || !(g.st_z > 0))
        fail("{}: {}: {} must be finite and > 0", r.path, attribute_field(group_path, "st_z"), g.st_z);
    const std::vector<double> m = read_float_attribute(r, group.get(), group_path, "world_from_slab", {3, 4});
    std::array<double, 12> matrix{};
    for (std::size_t i = 0; i < 12; ++i) {
        if (!std::isfinite(m[i]))
            fail("{}: {}: [{}] is not finite", r.path, attribute_field(group_path, "world_from_slab"),
                 fmt::join(m, ", "));
        matrix[i] = m[i];
    }
    g.world_from_slab = RigidTransform::from_matrix(matrix);

    if (r.checked(H5Aexists(group.get(), "codec"), attribute_field(group_path, "codec"), "look up") > 0) {
        read_compressed_record(r, group.get(), group_path, slab, file_bytes);
        read_depth_record(r, group.get(), group_path, slab);
        return slab;
    }

    // The samples: uint8 [nt, ns, nv, nu, 4].
    const std::string field = group_path + "/" + samples_name;
    if (r.checked(H5Lexists(group.get(), samples_name, H5P_DEFAULT), field, "look up") == 0)
        fail("{}: {}: missing", r.path, field);
    require_hard_link(r, group.get(), samples_name, field);
    slab.dataset = r.handle(H5Dopen2(group.get(), samples_name, H5P_DEFAULT), H5Dclose, field, "open as a dataset");
    Hdf5Handle type = r.handle(H5Dget_type(slab.dataset.get()), H5Tclose, field, "read the type");
    const H5T_class_t type_class = H5Tget_class(type.get());
    if (type_class != H5T_INTEGER || H5Tget_size(type.get()) != 1 || H5Tget_sign(type.get()) != H5T_SGN_NONE)
        fail("{}: {}: {} values of {} bytes, expected uint8", r.path, field, type_class_name(type_class),
             H5Tget_size(type.get()));
    Hdf5Handle space = r.handle(H5Dget_space(slab.dataset.get()), H5Sclose, field, "read the shape");
    // Range-checked before converting to int: every product below then fits in 64 bits.
    set_counts(r, field, extent_of(r, space.get(), field, 32), g);
    g.validate(fmt::format("{}: {}", r.path, group_path));
    check_dataset_storage(r, slab, field, file_bytes);
    read_depth_record(r, group.get(), group_path, slab);
    return slab;
}

/// Checks that `path` is a readable, non-empty regular file that starts like HDF5; returns its size in bytes.
std::uint64_t check_file(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) {
        if (ec && ec != std::errc::no_such_file_or_directory) fail("{}: cannot open: {}", path, ec.message());
        fail("{}: cannot open: no such file", path);
    }
    if (fs::is_directory(status)) fail("{}: is a folder, expected a light field file", path);
    if (!fs::is_regular_file(status)) fail("{}: not a regular file", path);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail("{}: cannot open: {}", path, std::strerror(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    const off_t end = ::lseek(fd, 0, SEEK_END);
    if (end < 0) fail("{}: cannot read: {}", path, std::strerror(errno));
    const auto size = std::uint64_t(end);
    if (size == 0) fail("{}: file is empty, expected an HDF5 light field container", path);
    // HDF5 looks for its signature at 0 and at 512, 1024, 2048, ... (after a user block).
    for (std::uint64_t at = 0; at + hdf5_signature.size() <= size; at = at == 0 ? 512 : at * 2) {
        std::array<unsigned char, 8> head{};
        if (::pread(fd, head.data(), head.size(), off_t(at)) != ssize_t(head.size()))
            fail("{}: cannot read: {}", path, std::strerror(errno));
        if (head == hdf5_signature) return size;
    }
    fail("{}: not an HDF5 file (no HDF5 signature), expected a lumigraph light field container", path);
}

/// Everything read_light_field needs, validated, samples untouched.
struct OpenedContainer {
    Reader reader;
    std::uint64_t file_bytes = 0;
    std::vector<SlabRecord> slabs;
};

void open_container(const std::string& path, OpenedContainer& c) {
    Reader& r = c.reader;
    r.path = path;
    c.file_bytes = check_file(path);
    Hdf5Handle fapl = r.handle(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file", "make access properties");
    H5Pset_file_locking(fapl.get(), false, true); // read-only use; locks fail on some network file systems
    hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
    if (file < 0 && H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_FILE) > 0) {
        // Another HDF5 user in this process (h5py) may hold the file open with locking on: HDF5 shares one open file
        // per process and refuses a second open with other locking flags. Open it as that user did.
        hdf5_error_text(); // clears the stack
        H5Pset_file_locking(fapl.get(), true, true);
        file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
    }
    if (file < 0) {
        const std::string why = hdf5_error_text();
        if (why.find("truncated") != std::string::npos)
            fail("{}: file is truncated (cut short while written or copied): {}", path, why);
        fail("{}: corrupt or truncated HDF5 file ({} bytes), cannot open it: {}", path, c.file_bytes, why);
    }
    r.file = Hdf5Handle(file, H5Fclose);

    // Root: what and which version, then how many slabs.
    const std::string format = [&] {
        if (r.checked(H5Aexists(file, "format"), "attribute 'format'", "look up") == 0)
            fail("{}: attribute 'format': missing: an HDF5 file, but not a lumigraph light field", path);
        return read_string_attribute(r, file, "/", "format");
    }();
    if (format != format_name)
        fail("{}: attribute 'format': '{}', expected '{}': not a lumigraph light field", path, format, format_name);
    const std::int64_t version = read_int_attribute(r, file, "/", "schema_version");
    if (version != container_schema_version && version != container_compressed_schema_version)
        fail("{}: attribute 'schema_version': found {}, expected {} or {} (this build reads schema versions {} (raw) "
             "and {} (compressed slabs))",
             path, version, container_schema_version, container_compressed_schema_version, container_schema_version,
             container_compressed_schema_version);
    r.schema_version = version;
    const std::int64_t count = read_int_attribute(r, file, "/", "slab_count");
    if (count < 1 || count > max_slabs) fail("{}: attribute 'slab_count': {} is outside 1..{}", path, count, max_slabs);

    const std::string slabs_path = std::string("/") + slabs_group;
    if (r.checked(H5Lexists(file, slabs_group, H5P_DEFAULT), slabs_path, "look up") == 0)
        fail("{}: {}: missing group", path, slabs_path);
    require_hard_link(r, file, slabs_group, slabs_path);
    Hdf5Handle slabs = r.handle(H5Gopen2(file, slabs_group, H5P_DEFAULT), H5Gclose, slabs_path, "open as a group");
    H5G_info_t info{};
    r.checked(H5Gget_info(slabs.get(), &info), slabs_path, "list");
    if (info.nlinks != hsize_t(count))
        fail("{}: attribute 'slab_count': {}, but {} holds {} entries", path, count, slabs_path, info.nlinks);
    for (int i = 0; i < int(count); ++i) {
        const std::string name = std::to_string(i);
        if (r.checked(H5Lexists(slabs.get(), name.c_str(), H5P_DEFAULT), slab_path(i), "look up") == 0)
            fail("{}: {}: missing (slab_count = {} needs /{}/0 .. /{}/{})", path, slab_path(i), count, slabs_group,
                 slabs_group, count - 1);
        require_hard_link(r, slabs.get(), name.c_str(), slab_path(i));
        c.slabs.push_back(read_slab(r, i, c.file_bytes));
    }
}

// ---- Writing
// -------------------------------------------------------------------------------------------------------

struct Writer {
    std::string path; ///< the destination, for messages

    [[noreturn]] void hdf5_failed(const std::string& what) const {
        fail("{}: cannot write {}: {}", path, what, hdf5_error_text());
    }
    Hdf5Handle handle(hid_t id, Hdf5Handle::Closer closer, const std::string& what) const {
        if (id < 0) hdf5_failed(what);
        return {id, closer};
    }
    void checked(herr_t rc, const std::string& what) const {
        if (rc < 0) hdf5_failed(what);
    }

    void attribute(hid_t object, const char* name, hid_t file_type, hid_t memory_type, const std::vector<hsize_t>& dims,
                   const void* data) const {
        Hdf5Handle space = dims.empty()
                               ? handle(H5Screate(H5S_SCALAR), H5Sclose, name)
                               : handle(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, name);
        Hdf5Handle a =
            handle(H5Acreate2(object, name, file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, name);
        checked(H5Awrite(a.get(), memory_type, data), name);
    }
    // Fixed length, null-terminated ASCII: a variable-length string would live in the global heap, and
    // HDF5 1.10 crashes reading a damaged global heap.
    void string_attribute(hid_t object, const char* name, const char* value) const {
        Hdf5Handle type = handle(H5Tcopy(H5T_C_S1), H5Tclose, name);
        checked(H5Tset_size(type.get(), std::strlen(value) + 1), name);
        checked(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), name);
        attribute(object, name, type.get(), type.get(), {}, value);
    }
    void int_attribute(hid_t object, const char* name, std::int64_t value) const {
        attribute(object, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {}, &value);
    }
    void float_attribute(hid_t object, const char* name, const std::vector<hsize_t>& dims, const double* values) const {
        attribute(object, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, dims, values);
    }
};

/// The slab's group with its geometry attributes.
Hdf5Handle write_slab_group(const Writer& w, hid_t slabs, int index, const SlabGeometry& g) {
    g.validate(fmt::format("{}: slab {}", w.path, index));
    const std::string name = std::to_string(index);
    Hdf5Handle group =
        w.handle(H5Gcreate2(slabs, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, slab_path(index));
    const double st[4] = {g.st.x0, g.st.x1, g.st.y0, g.st.y1};
    const double uv[4] = {g.uv.x0, g.uv.x1, g.uv.y0, g.uv.y1};
    const std::array<double, 12> m = g.world_from_slab.to_matrix();
    w.float_attribute(group.get(), "st_extent", {4}, st);
    w.float_attribute(group.get(), "uv_extent", {4}, uv);
    w.float_attribute(group.get(), "st_z", {}, &g.st_z);
    w.float_attribute(group.get(), "world_from_slab", {3, 4}, m.data());
    return group;
}

/// One contiguous dataset of `dims` written whole from `data` (unsigned integers of `file_type`).
void write_dataset(const Writer& w, hid_t group, const std::string& group_path, const char* name, hid_t file_type,
                   hid_t memory_type, const std::vector<hsize_t>& dims, const void* data) {
    const std::string what = group_path + "/" + name;
    Hdf5Handle space = w.handle(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, what);
    Hdf5Handle dcpl = w.handle(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, what);
    w.checked(H5Pset_layout(dcpl.get(), H5D_CONTIGUOUS), what);
    w.checked(H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY), what);
    w.checked(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), what);
    w.checked(H5Pset_obj_track_times(dcpl.get(), false), what);
    Hdf5Handle ds =
        w.handle(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose, what);
    w.checked(H5Dwrite(ds.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), what);
    if (!ds.close()) w.hdf5_failed(what);
}

void write_depth(const Writer& w, hid_t group, const std::string& group_path, const SlabGeometry& g,
                 const std::vector<float>* depth, DepthOrigin origin) {
    if (!depth) return;
    if (depth->size() != g.sample_count()) fail("{}: {}: depth map does not match the samples", w.path, group_path);
    write_dataset(w, group, group_path, depth_name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT,
                  {hsize_t(g.nt), hsize_t(g.ns), hsize_t(g.nv), hsize_t(g.nu)}, depth->data());
    if (origin == DepthOrigin::unknown) return;
    const std::string what = group_path + "/" + depth_name;
    Hdf5Handle ds = w.handle(H5Dopen2(group, depth_name, H5P_DEFAULT), H5Dclose, what);
    w.string_attribute(ds.get(), depth_origin_attribute, depth_origin_name(origin));
    if (!ds.close()) w.hdf5_failed(what);
}

void write_compressed_slab(const Writer& w, hid_t slabs, int index, const CompressedSlab& slab) {
    const SlabGeometry& g = slab.geometry;
    Hdf5Handle group = write_slab_group(w, slabs, index, g);
    const std::string group_path = slab_path(index);
    w.string_attribute(group.get(), "codec", codec_name(slab.codec));
    const std::int64_t shape[5] = {g.nt, g.ns, g.nv, g.nu, 4};
    w.attribute(group.get(), "samples_shape", H5T_STD_I64LE, H5T_NATIVE_INT64, {5}, shape);
    if (slab.codec != Codec::vq) {
        if (slab.s3tc_blocks.size() != s3tc_slab_bytes(g, slab.codec))
            fail("{}: slab {}: {} blocks do not match", w.path, index, codec_name(slab.codec));
        write_dataset(w, group.get(), group_path, s3tc_blocks_name(slab.codec), H5T_STD_U8LE, H5T_NATIVE_UINT8,
                      {hsize_t(g.nt), hsize_t(g.ns), hsize_t(bc1_blocks_along(g.nv)), hsize_t(bc1_blocks_along(g.nu)),
                       s3tc_block_bytes(slab.codec)},
                      slab.s3tc_blocks.data());
        write_depth(w, group.get(), group_path, g, slab.depth.get(), slab.depth_origin);
        return;
    }
    const VqBlockShape& b = slab.block;
    const std::int64_t block[4] = {b.bt, b.bs, b.bv, b.bu};
    w.attribute(group.get(), "vq_block", H5T_STD_I64LE, H5T_NATIVE_INT64, {4}, block);
    if (slab.codebook.size() != std::size_t(slab.codebook_size) * b.samples() * 4 ||
        slab.indices.size() != vq_index_count(g, b))
        fail("{}: slab {}: vq codebook or indices do not match", w.path, index);
    write_dataset(w, group.get(), group_path, vq_codebook_name, H5T_STD_U8LE, H5T_NATIVE_UINT8,
                  {hsize_t(slab.codebook_size), hsize_t(b.bt), hsize_t(b.bs), hsize_t(b.bv), hsize_t(b.bu), 4},
                  slab.codebook.data());
    if (slab.zstd_indices) {
        const std::vector<std::uint8_t> coded = zstd_code_indices(slab.indices, 19);
        write_dataset(w, group.get(), group_path, vq_indices_zstd_name, H5T_STD_U8LE, H5T_NATIVE_UINT8,
                      {hsize_t(coded.size())}, coded.data());
    } else {
        write_dataset(w, group.get(), group_path, vq_indices_name, H5T_STD_U16LE, H5T_NATIVE_UINT16,
                      {hsize_t(vq_blocks_along(g.nt, b.bt)), hsize_t(vq_blocks_along(g.ns, b.bs)),
                       hsize_t(vq_blocks_along(g.nv, b.bv)), hsize_t(vq_blocks_along(g.nu, b.bu))},
                      slab.indices.data());
    }
    write_depth(w, group.get(), group_path, g, slab.depth.get(), slab.depth_origin);
}

void write_slab(const Writer& w, hid_t slabs, int index, const Slab& slab) {
    const SlabGeometry& g = slab.geometry();
    g.validate(fmt::format("{}: slab {}", w.path, index));
    if (!slab.samples()) fail("{}: slab {}: has no samples", w.path, index);
    Hdf5Handle group = write_slab_group(w, slabs, index, g);

    // Contiguous, allocated at creation, no fill: the samples are one plain byte range that readers can map.
    const std::string what = slab_path(index) + "/" + samples_name;
    const hsize_t dims[5] = {hsize_t(g.nt), hsize_t(g.ns), hsize_t(g.nv), hsize_t(g.nu), 4};
    Hdf5Handle space = w.handle(H5Screate_simple(5, dims, nullptr), H5Sclose, what);
    Hdf5Handle dcpl = w.handle(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, what);
    w.checked(H5Pset_layout(dcpl.get(), H5D_CONTIGUOUS), what);
    w.checked(H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY), what);
    w.checked(H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER), what);
    w.checked(H5Pset_obj_track_times(dcpl.get(), false), what); // same light field, same bytes
    Hdf5Handle ds =
        w.handle(H5Dcreate2(group.get(), samples_name, H5T_STD_U8LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                 H5Dclose, what);
    w.checked(H5Dwrite(ds.get(), H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, slab.samples()), what);
    if (!ds.close()) w.hdf5_failed(what);
    if (slab.has_depth())
        write_depth(w, group.get(), slab_path(index), g, slab.shared_depth().get(), slab.depth_origin());
}

/// Writes either `light_field` (raw samples, schema version 1) or `compressed` (schema version 2).
void write_container(const std::string& path, const std::string& tmp, const LightField* light_field,
                     const std::vector<CompressedSlab>* compressed) {
    const Writer w{path};
    const int slab_count = light_field ? light_field->slab_count() : int(compressed->size());
    bool any_depth = false;
    for (int i = 0; i < slab_count; ++i)
        any_depth = any_depth || (light_field ? light_field->slab(i).has_depth() : bool((*compressed)[i].depth));
    // One 64 KiB metadata block ahead of the samples: the geometry survives a cut in the samples, so a
    // truncated file reports which slab lost data.
    Hdf5Handle fapl = w.handle(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "the file");
    w.checked(H5Pset_meta_block_size(fapl.get(), 64 * 1024), "the file");
    Hdf5Handle file = w.handle(H5Fcreate(tmp.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl.get()), H5Fclose, "the file");
    w.string_attribute(file.get(), "format", format_name);
    w.int_attribute(file.get(), "schema_version",
                    light_field && !any_depth ? container_schema_version : container_compressed_schema_version);
    w.int_attribute(file.get(), "slab_count", slab_count);
    {
        Hdf5Handle slabs = w.handle(H5Gcreate2(file.get(), slabs_group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                                    H5Gclose, std::string("/") + slabs_group);
        for (int i = 0; i < slab_count; ++i)
            if (light_field)
                write_slab(w, slabs.get(), i, light_field->slab(i));
            else
                write_compressed_slab(w, slabs.get(), i, (*compressed)[std::size_t(i)]);
    }
    if (!file.close()) w.hdf5_failed("the file (flush and close)");
}

} // namespace

void write_light_field(const std::string& path, const LightField& light_field) {
    if (light_field.slab_count() < 1 || light_field.slab_count() > max_slabs)
        fail("{}: light field has {} slabs, expected 1..{}", path, light_field.slab_count(), max_slabs);
    const detail::Hdf5Lock lock;
    write_file_atomically(path, [&](const std::string& tmp) { write_container(path, tmp, &light_field, nullptr); });
}

void write_compressed_light_field(const std::string& path, const std::vector<CompressedSlab>& slabs) {
    if (slabs.size() < 1 || slabs.size() > std::size_t(max_slabs))
        fail("{}: light field has {} slabs, expected 1..{}", path, slabs.size(), max_slabs);
    const detail::Hdf5Lock lock;
    write_file_atomically(path, [&](const std::string& tmp) { write_container(path, tmp, nullptr, &slabs); });
}

namespace {

// Throws unless the child's metadata check passed: HDF5 1.10 crashes on some damaged files, and a crash there
// must end as an Error here.
void check_in_child_or_throw(const std::string& path) {
    check_file(path); // a missing or non-HDF5 file needs no child
    const detail::IsolatedResult r = detail::check_container_in_child(path);
    switch (r.outcome) {
    case detail::IsolatedOutcome::passed:
        return;
    case detail::IsolatedOutcome::failed:
        throw Error(r.message);
    case detail::IsolatedOutcome::library_crashed:
        fail("{}: corrupt HDF5 metadata (the HDF5 library crashed reading it)", path);
    case detail::IsolatedOutcome::hung:
        fail("{}: corrupt HDF5 metadata (the HDF5 library hung reading it: {})", path, r.message);
    case detail::IsolatedOutcome::crashed:
        break;
    }
    fail("{}: cannot validate the file: the checking process crashed ({}); this is a lumigraph bug, please "
         "report it",
         path, r.message);
}

} // namespace

bool StoredLightField::any_compressed() const {
    for (const auto& c : compressed)
        if (c) return true;
    return false;
}

StoredLightField read_stored_light_field(const std::string& path) {
    const detail::Hdf5Lock lock;
    check_in_child_or_throw(path);
    return detail::read_container_slabs_in_process(path);
}

LightField read_light_field(const std::string& path, int threads) {
    return decode_stored_light_field(read_stored_light_field(path), path, threads);
}

namespace {

/// More separate node mappings than this over all of a rank's slabs (each run costs about two mappings, as it splits
/// the reservation around it; vm.max_map_count is 65530 by default, shared with the rest of the process) and the
/// slab that would pass it is read into a compact store instead.
constexpr std::size_t max_mapped_node_ranges = 16384;

/// Owned nodes' byte ranges in the slab's samples, consecutive nodes merged.
detail::ByteRanges owned_node_ranges(const SlabGeometry& g, const std::vector<std::uint8_t>& owned) {
    const std::uint64_t node_bytes = g.node_pixels() * sizeof(Rgba8);
    detail::ByteRanges ranges;
    for (std::size_t n = 0; n < owned.size(); ++n) {
        if (!owned[n]) continue;
        if (!ranges.empty() && ranges.back().second == n * node_bytes)
            ranges.back().second += node_bytes;
        else
            ranges.emplace_back(n * node_bytes, (n + 1) * node_bytes);
    }
    return ranges;
}

/// Reads the owned node images of a contiguous raw slab at file byte `at` into a compact share slab.
Slab read_share_slab(int fd, const std::string& path, int si, const SlabGeometry& g,
                     const std::vector<std::uint8_t>& owned, std::uint64_t file_offset) {
    Slab slab = Slab::share(g, owned);
    const std::size_t node_bytes = g.node_pixels() * sizeof(Rgba8);
    for (int k = 0; k < g.nt; ++k)
        for (int i = 0; i < g.ns; ++i) {
            const std::size_t n = std::size_t(k) * g.ns + std::size_t(i);
            if (!owned[n]) continue;
            auto* dst = reinterpret_cast<char*>(slab.mutable_node_image(i, k));
            const std::uint64_t at = file_offset + n * node_bytes;
            for (std::size_t done = 0; done < node_bytes;) {
                const ssize_t got = ::pread(fd, dst + done, node_bytes - done, off_t(at + done));
                if (got < 0 && errno == EINTR) continue;
                if (got <= 0)
                    fail("{}: {}/{}: cannot read node ({}, {}) at byte {}: {}", path, slab_path(si), samples_name, i, k,
                         at + done, got < 0 ? std::strerror(errno) : "truncated");
                done += std::size_t(got);
            }
        }
    return slab;
}

} // namespace

LightField read_light_field_share(const std::string& path, const std::vector<std::vector<std::uint8_t>>& owned,
                                  int threads, std::uint64_t memory_limit) {
    struct RawSlab {
        SlabGeometry geometry;
        std::optional<std::uint64_t> file_offset;
    };
    std::vector<RawSlab> raw;
    std::optional<LightField> whole; // where some slab is not contiguous raw samples
    {
        const detail::Hdf5Lock lock;
        check_in_child_or_throw(path);
        OpenedContainer c;
        open_container(path, c);
        for (const SlabRecord& r : c.slabs) raw.push_back({r.geometry, r.codec ? std::nullopt : r.file_offset});
    }
    if (owned.size() != raw.size())
        fail("{}: a node share for {} slabs, the file has {}", path, owned.size(), raw.size());
    std::uint64_t share_bytes = 0, decoded_bytes = 0, images = 0;
    for (std::size_t si = 0; si < raw.size(); ++si) {
        const SlabGeometry& g = raw[si].geometry;
        if (owned[si].size() != std::size_t(g.ns) * std::size_t(g.nt))
            fail("{}: slab {}: a node share of {} nodes, the slab has {}", path, si, owned[si].size(),
                 std::size_t(g.ns) * g.nt);
        std::uint64_t held = 1; // the zero image
        for (const std::uint8_t o : owned[si]) held += o ? 1 : 0;
        images += held;
        share_bytes += held * g.node_pixels() * sizeof(Rgba8);
        if (!raw[si].file_offset) decoded_bytes += g.sample_bytes();
    }
    if (memory_limit > 0 && share_bytes + decoded_bytes > memory_limit)
        fail("{}: this share needs {} bytes of samples ({} node images with the zero image{}), more than the memory "
             "limit of {} bytes; use more ranks",
             path, share_bytes + decoded_bytes, images,
             decoded_bytes
                 ? fmt::format(", and {} bytes to decode compressed or chunked slabs whole first", decoded_bytes)
                 : "",
             memory_limit);
    for (const RawSlab& r : raw)
        if (!r.file_offset && !whole) whole = read_light_field(path, threads);
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) fail("{}: cannot open: {}", path, std::strerror(errno));
    std::vector<Slab> slabs;
    std::size_t mapped_ranges = 0; // over the slabs mapped so far
    try {
        for (std::size_t si = 0; si < raw.size(); ++si) {
            const SlabGeometry& g = raw[si].geometry;
            const std::size_t pixels = g.node_pixels();
            if (raw[si].file_offset) {
                const detail::ByteRanges ranges = owned_node_ranges(g, owned[si]);
                // The zero image after the mapped window sits past the slab's samples: the 32-bit gathers must
                // still reach it (else the compact store, whose offsets are the share's alone).
                const std::size_t past_window = 2 * pixels + std::size_t(g.nu) + Slab::share_padding_texels + 4096;
                if (mapped_ranges + ranges.size() > max_mapped_node_ranges ||
                    g.sample_count() + past_window > std::size_t(std::numeric_limits<std::int32_t>::max())) {
                    slabs.push_back(read_share_slab(fd, path, int(si), g, owned[si], *raw[si].file_offset));
                    continue;
                }
                mapped_ranges += ranges.size();
                // The owned node images mapped as a single process maps them (only the pages a view reads become
                // resident); every other node reads the zero image after the window, never the file's pages.
                const std::size_t tail_bytes =
                    (pixels + std::size_t(g.nu) + Slab::share_padding_texels) * sizeof(Rgba8);
                auto mapping =
                    detail::SparseFileMapping::open(path, *raw[si].file_offset, g.sample_bytes(), ranges, tail_bytes);
                const auto* samples = reinterpret_cast<const Rgba8*>(mapping->data());
                const std::size_t zero_texel = mapping->tail_offset() / sizeof(Rgba8);
                slabs.push_back(Slab::share_view(g, owned[si], samples, zero_texel, mapping));
                continue;
            }
            Slab slab = Slab::share(g, owned[si]);
            for (int k = 0; k < g.nt; ++k)
                for (int i = 0; i < g.ns; ++i)
                    if (owned[si][std::size_t(k) * g.ns + std::size_t(i)])
                        std::memcpy(slab.mutable_node_image(i, k), whole->slab(int(si)).node_image(i, k),
                                    pixels * sizeof(Rgba8));
            slabs.push_back(std::move(slab));
        }
    } catch (...) {
        ::close(fd);
        throw;
    }
    ::close(fd);
    return LightField(std::move(slabs));
}

ContainerInfo read_container_info(const std::string& path) {
    const detail::Hdf5Lock lock;
    check_in_child_or_throw(path);
    return detail::read_container_info_in_process(path);
}

namespace detail {

IsolatedResult check_container_in_child(const std::string& path) {
    std::error_code ec; // a file that cannot be sized fails in the child with the usual message
    const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
    return check_container_in_child(path, container_check_time_limit(ec ? 0 : bytes));
}

IsolatedResult check_container_in_child(const std::string& path, std::chrono::milliseconds time_limit) {
    const Hdf5Lock lock; // recursive: callers usually hold it already; the child never takes it again
    // The child gets HDF5 as it is now: drop cached errors so they are not reported twice.
    H5Eclear2(H5E_DEFAULT);
    return run_isolated(
        [&] {
            OpenedContainer c;
            open_container(path, c);
        },
        "libhdf5", time_limit);
}

namespace {

/// Reads the compressed form of `record` (already validated) into memory; the zstd indices are decoded here.
CompressedSlab read_compressed_payload(const Reader& r, const SlabRecord& record, int index) {
    CompressedSlab c;
    c.geometry = record.geometry;
    c.codec = *record.codec;
    const std::string group_path = slab_path(index);
    if (c.codec != Codec::vq) {
        c.s3tc_blocks.resize(s3tc_slab_bytes(c.geometry, c.codec));
        r.checked(
            H5Dread(record.payload[0].get(), H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.s3tc_blocks.data()),
            group_path + "/" + s3tc_blocks_name(c.codec), "read");
        return c;
    }
    c.block = record.vq_block;
    c.codebook_size = record.codebook_size;
    c.codebook.resize(std::size_t(c.codebook_size) * c.block.samples() * 4);
    r.checked(H5Dread(record.payload[0].get(), H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.codebook.data()),
              group_path + "/" + vq_codebook_name, "read");
    const std::size_t count = vq_index_count(c.geometry, c.block);
    if (record.zstd_indices) {
        const std::string field = group_path + "/" + vq_indices_zstd_name;
        std::vector<std::uint8_t> coded(record.zstd_bytes);
        r.checked(H5Dread(record.payload[1].get(), H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, coded.data()),
                  field, "read");
        c.zstd_indices = true;
        c.indices = zstd_decode_indices(coded.data(), coded.size(), count, r.path + ": " + field);
    } else {
        c.indices.resize(count);
        r.checked(H5Dread(record.payload[1].get(), H5T_NATIVE_UINT16, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.indices.data()),
                  group_path + "/" + vq_indices_name, "read");
    }
    return c;
}

} // namespace

} // namespace detail

LightField decode_stored_light_field(StoredLightField parts, const std::string& path, int threads) {
    std::unique_ptr<WorkerPool> pool;
    std::vector<Slab> slabs;
    for (std::size_t i = 0; i < parts.raw.size(); ++i) {
        if (!parts.compressed[i]) {
            slabs.push_back(std::move(parts.raw[i]));
            continue;
        }
        if (!pool) pool = std::make_unique<WorkerPool>(WorkerPool::resolve_thread_count(threads));
        slabs.push_back(
            decode_compressed_slab(std::move(*parts.compressed[i]), *pool, path + ": " + slab_path(int(i))));
        parts.compressed[i].reset();
    }
    return LightField(std::move(slabs));
}

namespace detail {

LightField read_light_field_in_process(const std::string& path) {
    return decode_stored_light_field(read_container_slabs_in_process(path), path, 0);
}

StoredLightField read_container_slabs_in_process(const std::string& path) {
    const detail::Hdf5Lock lock;
    OpenedContainer c;
    open_container(path, c);
    std::shared_ptr<const detail::MappedFile> mapping;
    StoredLightField parts;
    std::vector<Slab>& slabs = parts.raw;
    parts.compressed.resize(c.slabs.size());
    for (std::size_t i = 0; i < c.slabs.size(); ++i) {
        SlabRecord& record = c.slabs[i];
        const SlabGeometry& g = record.geometry;
        std::shared_ptr<const std::vector<float>> depth = read_depth_values(c.reader, record, int(i));
        if (record.codec) {
            parts.compressed[i] = read_compressed_payload(c.reader, record, int(i));
            parts.compressed[i]->depth = std::move(depth);
            parts.compressed[i]->depth_origin = record.depth_origin;
            slabs.emplace_back();
            continue;
        } else if (record.file_offset) {
            if (!mapping) mapping = detail::MappedFile::open(path);
            const std::uint64_t offset = *record.file_offset;
            // The file may have changed since HDF5 looked at it: check against what is mapped.
            if (offset > mapping->size() || g.sample_bytes() > mapping->size() - offset)
                fail("{}: {}/{}: truncated: samples end at byte {} but {} bytes are mapped", path, slab_path(int(i)),
                     samples_name, offset + g.sample_bytes(), mapping->size());
            const auto* samples = reinterpret_cast<const Rgba8*>(mapping->data() + offset);
            slabs.push_back(Slab::view(g, samples, mapping));
        } else {
            // Chunked, compressed or compact (e.g. written by h5py with compression): one bulk read.
            Slab slab = Slab::allocate(g);
            const std::string field = slab_path(int(i)) + "/" + samples_name;
            c.reader.checked(H5Dread(record.dataset.get(), H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                                     slab.mutable_node_image(0, 0)),
                             field, "read the samples");
            slabs.push_back(std::move(slab));
        }
        slabs.back().set_depth(std::move(depth), record.depth_origin,
                               path + ": " + slab_path(int(i)) + "/" + depth_name);
    }
    return parts;
}

ContainerInfo read_container_info_in_process(const std::string& path) {
    const detail::Hdf5Lock lock;
    OpenedContainer c;
    open_container(path, c);
    ContainerInfo info;
    info.schema_version = int(c.reader.schema_version);
    info.file_bytes = c.file_bytes;
    for (const SlabRecord& s : c.slabs) {
        info.slabs.push_back(s.geometry);
        info.slab_stored_bytes.push_back(s.stored_bytes);
        info.slab_codecs.push_back(!s.codec ? "raw" : s.zstd_indices ? "vq+zstd" : codec_name(*s.codec));
        info.slab_has_depth.push_back(s.depth.valid());
        info.slab_depth_origins.push_back(s.depth_origin);
        info.sample_bytes += s.geometry.sample_bytes();
    }
    return info;
}

} // namespace detail

} // namespace lumigraph
