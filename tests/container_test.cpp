// SPDX-License-Identifier: MIT
// Tests of the HDF5 light field container: exact round trips, info, and a clear error for every kind of bad
// file.
#include "lumigraph/io/container.h"

#include "lumigraph/core/error.h"
#include "support/light_fields.h"
#include "support/temp_folder.h"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sys/wait.h>

namespace lumigraph {
namespace {

namespace fs = std::filesystem;

using test::byte_pattern_light_field;

SlabGeometry odd_geometry() {
    SlabGeometry g;
    g.ns = 3;
    g.nt = 2;
    g.nu = 5;
    g.nv = 7;
    g.st = {-1.5, 2.25, -0.75, 0.5};
    g.uv = {-3, 1.125, -2, 4};
    g.st_z = 1.75;
    const double c = std::cos(0.3), s = std::sin(0.3);
    g.world_from_slab = RigidTransform::from_axes({c, s, 0}, {-s, c, 0}, {0, 0, 1}, {0.5, -2, 3.25});
    return g;
}

void expect_same(const LightField& a, const LightField& b) {
    ASSERT_EQ(a.slab_count(), b.slab_count());
    for (int i = 0; i < a.slab_count(); ++i) {
        const SlabGeometry& g = a.slab(i).geometry();
        EXPECT_EQ(g, b.slab(i).geometry()) << "slab " << i;
        EXPECT_EQ(std::memcmp(a.slab(i).samples(), b.slab(i).samples(), g.sample_bytes()), 0) << "slab " << i;
    }
}

// Runs f and expects a lumigraph::Error whose message contains every one of `parts`.
void expect_error(const std::function<void()>& f, const std::vector<std::string>& parts) {
    try {
        f();
        ADD_FAILURE() << "no error; expected one mentioning " << parts.front();
    } catch (const Error& e) {
        for (const std::string& p : parts)
            EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
                << "message: " << e.what() << "\nmissing: " << p;
    }
}

// ---- HDF5 surgery on existing files, to make bad ones
// ---------------------------------------------------------------

class H5File {
  public:
    explicit H5File(const std::string& path, bool create = false)
        : m_id(create ? H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)
                      : H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT)) {
        EXPECT_GE(m_id, 0) << path;
    }
    ~H5File() { H5Fclose(m_id); }
    hid_t id() const { return m_id; }

    void delete_attribute(const char* object, const char* name) {
        EXPECT_GE(H5Adelete_by_name(m_id, object, name, H5P_DEFAULT), 0) << object << " " << name;
    }
    void set_attribute(const char* object, const char* name, hid_t type, const std::vector<hsize_t>& dims,
                       const void* data) {
        if (H5Aexists_by_name(m_id, object, name, H5P_DEFAULT) > 0) delete_attribute(object, name);
        const hid_t space =
            dims.empty() ? H5Screate(H5S_SCALAR) : H5Screate_simple(int(dims.size()), dims.data(), nullptr);
        const hid_t a = H5Acreate_by_name(m_id, object, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        EXPECT_GE(a, 0);
        EXPECT_GE(H5Awrite(a, type, data), 0);
        H5Aclose(a);
        H5Sclose(space);
    }
    void set_int(const char* object, const char* name, long long v) {
        set_attribute(object, name, H5T_NATIVE_LLONG, {}, &v);
    }
    void set_doubles(const char* object, const char* name, std::vector<double> v, std::vector<hsize_t> dims) {
        set_attribute(object, name, H5T_NATIVE_DOUBLE, dims, v.data());
    }
    void set_string(const char* object, const char* name, const std::string& v) {
        const hid_t t = H5Tcopy(H5T_C_S1);
        H5Tset_size(t, v.size() + 1);
        set_attribute(object, name, t, {}, v.c_str());
        H5Tclose(t);
    }
    // Replaces a slab's samples with a dataset of another type or shape.
    void replace_samples(const char* group, hid_t type, const std::vector<hsize_t>& dims) {
        const hid_t g = H5Gopen2(m_id, group, H5P_DEFAULT);
        EXPECT_GE(H5Ldelete(g, "samples", H5P_DEFAULT), 0);
        const hid_t space = H5Screate_simple(int(dims.size()), dims.data(), nullptr);
        const hid_t d = H5Dcreate2(g, "samples", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        EXPECT_GE(d, 0);
        H5Dclose(d);
        H5Sclose(space);
        H5Gclose(g);
    }

  private:
    hid_t m_id;
};

class ContainerTest : public testing::Test {
  protected:
    void SetUp() override { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

    std::string path(const std::string& name) const { return (m_dir / name).string(); }
    // A valid one-slab file to spoil.
    std::string good_file(const std::string& name = "good.h5") const {
        const std::string p = path(name);
        write_light_field(p, byte_pattern_light_field({odd_geometry()}));
        return p;
    }
    std::vector<std::string> files_in_dir() const {
        std::vector<std::string> names;
        for (const auto& e : fs::directory_iterator(m_dir)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    test::TempFolder m_folder; ///< this test's own, removed at its end
    fs::path m_dir = m_folder.path();
};

// ---- Round trips and info
// -------------------------------------------------------------------------------------------

TEST_F(ContainerTest, RoundTripOneOddSlabExactly) {
    const LightField lf = byte_pattern_light_field({odd_geometry()});
    write_light_field(path("one.h5"), lf);
    expect_same(lf, read_light_field(path("one.h5")));
}

TEST_F(ContainerTest, RoundTripThreeSlabsExactly) {
    std::vector<SlabGeometry> g = box_slab_geometries(3, 4, 3, 9, 6);
    g[1] = odd_geometry();
    const LightField lf = byte_pattern_light_field(g);
    write_light_field(path("three.h5"), lf);
    const LightField back = read_light_field(path("three.h5"));
    expect_same(lf, back);
    EXPECT_FALSE(back.slab(2).geometry().world_from_slab.to_matrix() == RigidTransform::identity().to_matrix());
}

TEST_F(ContainerTest, MappedSlabsOutliveEachOtherAndTheFileName) {
    const LightField lf = byte_pattern_light_field(box_slab_geometries(2, 2, 2, 3, 3));
    write_light_field(path("lf.h5"), lf);
    Slab kept = read_light_field(path("lf.h5")).slab(1);
    fs::remove(path("lf.h5"));
    EXPECT_EQ(std::memcmp(kept.samples(), lf.slab(1).samples(), kept.geometry().sample_bytes()), 0);
}

TEST_F(ContainerTest, OverwritesAnExistingFile) {
    write_light_field(path("lf.h5"), byte_pattern_light_field(box_slab_geometries(2, 2, 2, 3, 3)));
    const LightField lf = byte_pattern_light_field({odd_geometry()});
    write_light_field(path("lf.h5"), lf);
    expect_same(lf, read_light_field(path("lf.h5")));
    EXPECT_EQ(files_in_dir(), std::vector<std::string>{"lf.h5"});
}

TEST_F(ContainerTest, ReadsChunkedCompressedSamplesByBulkRead) {
    const std::string p = good_file();
    const LightField lf = byte_pattern_light_field({odd_geometry()});
    const SlabGeometry g = odd_geometry();
    {
        H5File f(p);
        const hid_t grp = H5Gopen2(f.id(), "/slabs/0", H5P_DEFAULT);
        H5Ldelete(grp, "samples", H5P_DEFAULT);
        const hsize_t dims[5] = {hsize_t(g.nt), hsize_t(g.ns), hsize_t(g.nv), hsize_t(g.nu), 4};
        const hsize_t chunk[5] = {1, 1, hsize_t(g.nv), hsize_t(g.nu), 4};
        const hid_t space = H5Screate_simple(5, dims, nullptr);
        const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
        H5Pset_chunk(dcpl, 5, chunk);
        H5Pset_deflate(dcpl, 6);
        const hid_t d = H5Dcreate2(grp, "samples", H5T_STD_U8LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
        ASSERT_GE(d, 0);
        ASSERT_GE(H5Dwrite(d, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, lf.slab(0).samples()), 0);
        H5Dclose(d);
        H5Pclose(dcpl);
        H5Sclose(space);
        H5Gclose(grp);
    }
    expect_same(lf, read_light_field(p));
}

TEST_F(ContainerTest, InfoReportsGeometryAndSizes) {
    std::vector<SlabGeometry> g = {odd_geometry(), benchmark_slab_geometry(4, 5, 6, 7)};
    write_light_field(path("lf.h5"), byte_pattern_light_field(g));
    const ContainerInfo info = read_container_info(path("lf.h5"));
    EXPECT_EQ(info.schema_version, 1);
    ASSERT_EQ(info.slabs.size(), 2u);
    EXPECT_EQ(info.slabs[0], g[0]);
    EXPECT_EQ(info.slabs[1], g[1]);
    EXPECT_EQ(info.file_bytes, fs::file_size(path("lf.h5")));
    EXPECT_EQ(info.sample_bytes, g[0].sample_bytes() + g[1].sample_bytes());
    EXPECT_EQ(info.slab_stored_bytes, (std::vector<std::uint64_t>{g[0].sample_bytes(), g[1].sample_bytes()}));
}

// ---- Failed writes
// --------------------------------------------------------------------------------------------------

TEST_F(ContainerTest, WriteIntoMissingFolderFailsCleanly) {
    const std::string p = path("no/such/folder/lf.h5");
    expect_error([&] { write_light_field(p, byte_pattern_light_field({odd_geometry()})); }, {p, "does not exist"});
    EXPECT_TRUE(files_in_dir().empty());
}

TEST_F(ContainerTest, FailedWriteLeavesExistingFileAndNoTemporary) {
    const std::string p = good_file("lf.h5");
    const std::string before = [&] {
        std::ifstream in(p, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), {});
    }();
    // The second slab is invalid (no UV samples): the write fails after slab 0 went into the temporary file.
    SlabGeometry bad = odd_geometry();
    bad.nu = 0;
    std::vector<Slab> slabs{byte_pattern_light_field({odd_geometry()}).slab(0), Slab::view(bad, nullptr, nullptr)};
    expect_error([&] { write_light_field(p, LightField(std::move(slabs))); }, {p, "slab 1", "UV samples along u"});
    expect_error([&] { write_light_field(p, LightField()); }, {p, "0 slabs"});
    std::ifstream in(p, std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), before);
    EXPECT_EQ(files_in_dir(), std::vector<std::string>{"lf.h5"});
}

// ---- Bad files: each error names the file and the field
// --------------------------------------------------------------

TEST_F(ContainerTest, MissingFile) {
    expect_error([&] { read_light_field(path("absent.h5")); }, {path("absent.h5"), "no such file"});
}

TEST_F(ContainerTest, Folder) {
    fs::create_directory(path("dir.h5"));
    expect_error([&] { read_light_field(path("dir.h5")); }, {path("dir.h5"), "is a folder"});
}

TEST_F(ContainerTest, EmptyFile) {
    std::ofstream(path("empty.h5")).close();
    expect_error([&] { read_light_field(path("empty.h5")); }, {path("empty.h5"), "empty"});
}

TEST_F(ContainerTest, RandomBytesAreNotHdf5) {
    std::mt19937 rng(7);
    std::ofstream out(path("noise.h5"), std::ios::binary);
    for (int i = 0; i < 10000; ++i) out.put(char(rng()));
    out.close();
    expect_error([&] { read_light_field(path("noise.h5")); }, {path("noise.h5"), "not an HDF5 file"});
}

TEST_F(ContainerTest, Hdf5SignatureFollowedByGarbage) {
    std::ofstream out(path("garbage.h5"), std::ios::binary);
    out.write("\x89HDF\r\n\x1a\n", 8);
    for (int i = 0; i < 3000; ++i) out.put(char(i * 31));
    out.close();
    expect_error([&] { read_light_field(path("garbage.h5")); }, {path("garbage.h5"), "HDF5"});
}

TEST_F(ContainerTest, Hdf5ButNotALightField) {
    { H5File f(path("other.h5"), true); }
    expect_error([&] { read_light_field(path("other.h5")); },
                 {path("other.h5"), "'format'", "not a lumigraph light field"});
    {
        H5File f(path("other.h5"));
        f.set_string("/", "format", "something else");
    }
    expect_error([&] { read_light_field(path("other.h5")); }, {path("other.h5"), "'format'", "'something else'"});
}

TEST_F(ContainerTest, FormatOfWrongType) {
    const std::string p = good_file();
    H5File(p).set_int("/", "format", 1);
    expect_error([&] { read_light_field(p); }, {p, "'format'", "expected a string"});
}

TEST_F(ContainerTest, WrongSchemaVersion) {
    const std::string p = good_file();
    H5File(p).set_int("/", "schema_version", 3);
    expect_error([&] { read_light_field(p); }, {p, "'schema_version'", "found 3, expected 1 or 2"});
}

TEST_F(ContainerTest, WrongSlabCount) {
    const std::string p = good_file();
    for (long long n : {0LL, 7LL, -1LL}) {
        H5File(p).set_int("/", "slab_count", n);
        expect_error([&] { read_light_field(p); }, {p, "'slab_count'", "outside 1..6"});
    }
    H5File(p).set_int("/", "slab_count", 2);
    expect_error([&] { read_light_field(p); }, {p, "'slab_count'", "holds 1 entries"});
}

TEST_F(ContainerTest, MissingSlabGroup) {
    const std::string p = good_file();
    {
        H5File f(p);
        H5Lmove(f.id(), "/slabs/0", f.id(), "/slabs/1", H5P_DEFAULT, H5P_DEFAULT);
    }
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0", "missing"});
}

TEST_F(ContainerTest, MissingAttribute) {
    for (const char* name : {"st_extent", "uv_extent", "st_z", "world_from_slab"}) {
        const std::string p = good_file(std::string(name) + ".h5");
        H5File(p).delete_attribute("/slabs/0", name);
        expect_error([&] { read_light_field(p); }, {p, fmt::format("/slabs/0 attribute '{}'", name), "missing"});
    }
    const std::string p = good_file();
    H5File(p).delete_attribute("/", "slab_count");
    expect_error([&] { read_light_field(p); }, {p, "'slab_count'", "missing"});
}

TEST_F(ContainerTest, AttributeOfWrongShapeOrType) {
    const std::string p = good_file();
    H5File(p).set_doubles("/slabs/0", "st_extent", {0, 1, 0}, {3});
    expect_error([&] { read_light_field(p); }, {p, "'st_extent'", "shape [3], expected [4]"});
    H5File(p).set_doubles("/slabs/0", "st_extent", {0, 1, 0, 1}, {4});
    H5File(p).set_doubles("/slabs/0", "world_from_slab", std::vector<double>(12, 0.0), {4, 3});
    expect_error([&] { read_light_field(p); }, {p, "'world_from_slab'", "shape [4, 3], expected [3, 4]"});
    H5File(p).set_string("/slabs/0", "st_z", "1.0");
    expect_error([&] { read_light_field(p); }, {p, "'st_z'", "expected float64"});
}

TEST_F(ContainerTest, NonFiniteGeometry) {
    const std::string p = good_file();
    H5File(p).set_doubles("/slabs/0", "uv_extent", {-1, NAN, -1, 1}, {4});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0 attribute 'uv_extent'", "not finite"});
    H5File(p).set_doubles("/slabs/0", "uv_extent", {-1, 1, -1, 1}, {4});
    H5File(p).set_doubles("/slabs/0", "st_z", {INFINITY}, {});
    expect_error([&] { read_light_field(p); }, {p, "'st_z'", "finite and > 0"});
    H5File(p).set_doubles("/slabs/0", "st_z", {1.0}, {});
    std::vector<double> m{1, 0, 0, 0, 0, 1, 0, NAN, 0, 0, 1, 0};
    H5File(p).set_doubles("/slabs/0", "world_from_slab", m, {3, 4});
    expect_error([&] { read_light_field(p); }, {p, "'world_from_slab'", "not finite"});
}

TEST_F(ContainerTest, NotARigidTransform) {
    const std::string p = good_file();
    H5File(p).set_doubles("/slabs/0", "world_from_slab", {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0}, {3, 4});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0", "world_from_slab is not a rigid transform"});
}

TEST_F(ContainerTest, ReversedOrEmptyExtent) {
    const std::string p = good_file();
    H5File(p).set_doubles("/slabs/0", "st_extent", {1, -1, -1, 1}, {4});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0 attribute 'st_extent'", "empty or reversed"});
    H5File(p).set_doubles("/slabs/0", "st_extent", {-1, 1, 0, 0}, {4});
    expect_error([&] { read_light_field(p); }, {p, "'st_extent'", "empty or reversed"});
    H5File(p).set_doubles("/slabs/0", "st_extent", {-1, 1, -1, 1}, {4});
    H5File(p).set_doubles("/slabs/0", "st_z", {-1.0}, {});
    expect_error([&] { read_light_field(p); }, {p, "'st_z'", "> 0"});
}

TEST_F(ContainerTest, WrongDatasetShapeOrType) {
    const std::string p = good_file();
    H5File(p).replace_samples("/slabs/0", H5T_STD_U8LE, {2, 3, 7, 5});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "shape [2, 3, 7, 5]"});
    H5File(p).replace_samples("/slabs/0", H5T_STD_U8LE, {2, 3, 7, 5, 3});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "[nt, ns, nv, nu, 4]"});
    H5File(p).replace_samples("/slabs/0", H5T_STD_U8LE, {1, 3, 7, 5, 4});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "nt = 1 is outside 2..4096"});
    H5File(p).replace_samples("/slabs/0", H5T_STD_U8LE, {2, 3, 7, 100000, 4});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "nu = 100000"});
    H5File(p).replace_samples("/slabs/0", H5T_IEEE_F32LE, {2, 3, 7, 5, 4});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "expected uint8"});
    H5File(p).replace_samples("/slabs/0", H5T_STD_I8LE, {2, 3, 7, 5, 4});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "expected uint8"});
}

TEST_F(ContainerTest, SamplesTooBigForMemory) {
    const std::string p = good_file();
    // 4096^2 nodes of 16384^2 samples: 2^54 bytes, rejected before anything is allocated. Late allocation
    // keeps the file small.
    H5File(p).replace_samples("/slabs/0", H5T_STD_U8LE, {4096, 4096, 16384, 16384, 4});
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0", "more than this machine's memory"});
}

TEST_F(ContainerTest, MissingOrMistypedSamples) {
    const std::string p = good_file();
    {
        H5File f(p);
        H5Ldelete(f.id(), "/slabs/0/samples", H5P_DEFAULT);
    }
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "missing"});
    {
        H5File f(p);
        H5Gclose(H5Gcreate2(f.id(), "/slabs/0/samples", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    }
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "open as a dataset"});
}

// HDF5 follows links on open; an external one points into another file, whose offsets mean nothing in this
// one.
TEST_F(ContainerTest, LinkedSamplesOrGroupsAreRefused) {
    const std::string target = good_file("target.h5");
    const std::string p = good_file("linking.h5");
    {
        H5File f(p);
        ASSERT_GE(H5Ldelete(f.id(), "/slabs/0/samples", H5P_DEFAULT), 0);
        ASSERT_GE(H5Lcreate_external(target.c_str(), "/slabs/0/samples", f.id(), "/slabs/0/samples", H5P_DEFAULT,
                                     H5P_DEFAULT),
                  0);
    }
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "an external link"});
    expect_error([&] { read_container_info(p); }, {p, "/slabs/0/samples", "an external link"});
    const std::string q = good_file("soft.h5");
    {
        H5File f(q);
        ASSERT_GE(H5Lmove(f.id(), "/slabs/0", f.id(), "/elsewhere", H5P_DEFAULT, H5P_DEFAULT), 0);
        ASSERT_GE(H5Lcreate_soft("/elsewhere", f.id(), "/slabs/0", H5P_DEFAULT, H5P_DEFAULT), 0);
    }
    expect_error([&] { read_light_field(q); }, {q, "/slabs/0", "a soft link"});
}

TEST_F(ContainerTest, TruncatedFiles) {
    const std::string good = good_file();
    const auto size = fs::file_size(good);
    const SlabGeometry g = odd_geometry();
    for (std::uintmax_t cut : {std::uintmax_t(8), std::uintmax_t(40), std::uintmax_t(100), std::uintmax_t(800),
                               size - g.sample_bytes() / 2, size - 1}) {
        const std::string p = path(fmt::format("cut_{}.h5", cut));
        fs::copy_file(good, p);
        fs::resize_file(p, cut);
        expect_error([&] { read_light_field(p); }, {p});
        try {
            read_light_field(p);
        } catch (const Error& e) {
            const std::string m = e.what();
            EXPECT_TRUE(m.find("truncated") != std::string::npos || m.find("corrupt") != std::string::npos) << m;
        }
    }
}

// A file cut short whose superblock was patched to match: HDF5 opens it, our own size check must catch it.
TEST_F(ContainerTest, TruncatedSamplesBehindAConsistentSuperblock) {
    const std::string p = path("lf.h5");
    write_light_field(p, byte_pattern_light_field({benchmark_slab_geometry(2, 2, 64, 64)}));
    haddr_t offset = HADDR_UNDEF;
    {
        H5File f(p);
        const hid_t d = H5Dopen2(f.id(), "/slabs/0/samples", H5P_DEFAULT);
        offset = H5Dget_offset(d);
        H5Dclose(d);
    }
    ASSERT_NE(offset, HADDR_UNDEF);
    const std::uint64_t cut = offset + 1000;
    ASSERT_LT(cut, fs::file_size(p));
    fs::resize_file(p, cut);
    // Version 0 superblock: the end-of-file address is the 8 little-endian bytes at offset 40.
    std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
    char head[9] = {};
    f.read(head, 9);
    ASSERT_EQ(head[8], 0) << "expected a version 0 superblock";
    f.seekp(40);
    for (int i = 0; i < 8; ++i) f.put(char((cut >> (8 * i)) & 0xff));
    f.close();
    expect_error([&] { read_light_field(p); }, {p, "/slabs/0/samples", "truncated", std::to_string(cut)});
}

// ---- The CLI
// ----------------------------------------------------------------------------------------------------------

struct CliResult {
    int exit_code = -1;
    std::string out, err;
};

CliResult run_cli(const std::string& args, const fs::path& dir) {
    const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
    const int status = std::system(fmt::format("'{}' {} >'{}' 2>'{}'", LUMIGRAPH_CLI, args, out, err).c_str());
    const auto slurp = [](const std::string& p) {
        std::ifstream in(p);
        return std::string(std::istreambuf_iterator<char>(in), {});
    };
    CliResult r;
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    fs::remove(out);
    fs::remove(err);
    return r;
}

void expect_one_line_error(const CliResult& r, const std::string& file) {
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("lumigraph: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(ContainerTest, CliInfoOnMissingFile) {
    expect_one_line_error(run_cli("info " + path("absent.h5"), m_dir), path("absent.h5"));
}

TEST_F(ContainerTest, CliInfoOnCorruptFile) {
    const std::string p = good_file();
    fs::resize_file(p, fs::file_size(p) - 1);
    expect_one_line_error(run_cli("info " + p, m_dir), p);
}

TEST_F(ContainerTest, CliInfoJson) {
    const std::vector<SlabGeometry> g = {odd_geometry(), benchmark_slab_geometry(4, 5, 6, 7)};
    const std::string p = path("lf.h5");
    write_light_field(p, byte_pattern_light_field(g));
    const CliResult r = run_cli("info --json " + p, m_dir);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["file"], p);
    EXPECT_EQ(j["schema_version"], 1);
    EXPECT_EQ(j["file_bytes"], fs::file_size(p));
    EXPECT_EQ(j["sample_bytes"], g[0].sample_bytes() + g[1].sample_bytes());
    ASSERT_EQ(j["slabs"].size(), 2u);
    const nlohmann::json& s = j["slabs"][0];
    EXPECT_EQ(s["ns"], 3);
    EXPECT_EQ(s["nt"], 2);
    EXPECT_EQ(s["nu"], 5);
    EXPECT_EQ(s["nv"], 7);
    EXPECT_EQ(s["st_extent"], (std::vector<double>{-1.5, 2.25, -0.75, 0.5}));
    EXPECT_EQ(s["uv_extent"], (std::vector<double>{-3, 1.125, -2, 4}));
    EXPECT_EQ(s["st_z"], 1.75);
    const auto m = g[0].world_from_slab.to_matrix();
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 4; ++col) EXPECT_EQ(s["world_from_slab"][row][col], m[4 * row + col]);
    const CliResult text = run_cli("info " + p, m_dir);
    EXPECT_EQ(text.exit_code, 0);
    EXPECT_NE(text.out.find("3 x 2 x 5 x 7"), std::string::npos) << text.out;
}

} // namespace
} // namespace lumigraph
