# SPDX-License-Identifier: MIT
# Samples are zero-copy read-only views of the mapped file; numpy-built light fields round-trip through the container.
import gc
import os

import numpy as np
import pytest

import lumigraph


def mapped_ranges(path):
    """(start, end) of every mapping of the file at `path` in this process."""
    real = os.path.realpath(path)
    ranges = []
    with open("/proc/self/maps") as maps:
        for line in maps:
            fields = line.split(maxsplit=5)
            if len(fields) == 6 and fields[5].strip() == real:
                start, end = (int(x, 16) for x in fields[0].split("-"))
                ranges.append((start, end))
    return ranges


def test_samples_view_the_mapped_file_without_a_copy(fruit_path):
    lf = lumigraph.open(fruit_path)
    samples = lf.slabs[0].samples
    assert samples.shape == (8, 8, 64, 64, 4) and samples.dtype == np.uint8
    address = samples.__array_interface__["data"][0]
    ranges = mapped_ranges(fruit_path)
    assert any(start <= address and address + samples.nbytes <= end for start, end in ranges), ranges
    assert lf.slabs[0].samples.__array_interface__["data"][0] == address  # every view, the same memory


def test_samples_refuse_writes(fruit):
    samples = fruit.slabs[0].samples
    assert not samples.flags.writeable
    with pytest.raises(ValueError):
        samples[0, 0, 0, 0, 0] = 1
    with pytest.raises(ValueError):
        samples.setflags(write=True)


def test_samples_keep_the_light_field_alive(fruit_path):
    lf = lumigraph.open(fruit_path)
    samples = lf.slabs[1 - 1].samples
    expected = samples.copy()
    del lf
    gc.collect()
    assert np.array_equal(samples, expected)
    assert mapped_ranges(fruit_path)


def test_samples_are_what_synth_made(fruit):
    again = lumigraph.synth("fruit", st=(8, 8), uv=(64, 64), threads=1)
    assert np.array_equal(again.slabs[0].samples, fruit.slabs[0].samples)
    assert again.slabs[0].geometry == fruit.slabs[0].geometry


def rotation_about_z(angle):
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0, 0.5], [s, c, 0, -0.25], [0, 0, 1, 2.0]])


def test_numpy_light_field_round_trips_through_save_and_open(tmp_path):
    rng = np.random.default_rng(17)
    a = rng.integers(0, 256, size=(3, 4, 5, 6, 4), dtype=np.uint8)  # nt, ns, nv, nu
    b = rng.integers(0, 256, size=(2, 2, 3, 3, 4), dtype=np.uint8)
    ga = lumigraph.SlabGeometry(st=(-2, 2, -1.5, 1.5), uv=(-1, 1, -0.5, 0.5), st_z=1.5,
                                world_from_slab=rotation_about_z(0.3))
    gb = lumigraph.SlabGeometry(st=(-1, 1, -1, 1), uv=(-1, 1, -1, 1), st_z=2.0, ns=2, nt=2, nu=3, nv=3)
    lf = lumigraph.LightField.from_arrays([a, b], [ga, gb])
    assert len(lf) == 2
    assert np.shares_memory(lf.slabs[0].samples, a)  # C-contiguous uint8: used in place
    g = lf.slabs[0].geometry
    assert (g.ns, g.nt, g.nu, g.nv) == (4, 3, 6, 5)
    assert g.st == (-2, 2, -1.5, 1.5) and g.st_z == 1.5
    assert np.allclose(g.world_from_slab, rotation_about_z(0.3))

    path = tmp_path / "numpy.h5"
    lf.save(str(path))
    back = lumigraph.open(str(path))
    assert len(back) == 2
    for original, slab, geometry in zip((a, b), back.slabs, (lf.slabs[0].geometry, lf.slabs[1].geometry)):
        assert np.array_equal(slab.samples, original)
        assert slab.geometry == geometry
    camera = lumigraph.Camera.look_at((0.5, -0.25, 6), (0.5, -0.25, 2), (0, 1, 0), 30, 32, 32)
    assert np.array_equal(back.render(camera, basis="cubic"), lf.render(camera, basis="cubic"))


def test_from_arrays_copies_what_it_cannot_view():
    rng = np.random.default_rng(3)
    wide = rng.integers(0, 256, size=(2, 2, 4, 4, 4)).astype(np.int64)  # not uint8: converted
    lf = lumigraph.LightField.from_arrays(wide, lumigraph.SlabGeometry())
    assert np.array_equal(lf.slabs[0].samples, wide.astype(np.uint8))
    strided = rng.integers(0, 256, size=(2, 2, 4, 8, 4), dtype=np.uint8)[:, :, :, ::2]
    lf = lumigraph.LightField.from_arrays(strided, lumigraph.SlabGeometry())
    assert np.array_equal(lf.slabs[0].samples, strided)
    assert not np.shares_memory(lf.slabs[0].samples, strided)
