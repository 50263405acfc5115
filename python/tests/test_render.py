# SPDX-License-Identifier: MIT
# Renders through Python are the CLI's renders, pixel for pixel, from any thread.
import json
import threading

import numpy as np
import pytest

import lumigraph
from conftest import run_cli


@pytest.mark.parametrize("method", ["rt", "sw"])
@pytest.mark.parametrize("basis", ["constant", "linear", "bilinear", "cubic"])
def test_render_is_bit_identical_to_the_cli_png(cli, fruit, fruit_path, view, tmp_path, method, basis):
    camera_file = tmp_path / "camera.json"
    camera_file.write_text(json.dumps(view.to_json()))
    png = tmp_path / "view.png"
    run_cli(cli, "render", fruit_path, "--method", method, "--basis", basis, "--camera", camera_file, "-o", png)
    image = fruit.render(view, method=method, basis=basis, threads=2)
    assert image.shape == (80, 96, 4) and image.dtype == np.uint8
    assert image[..., 3].any(), "the view must cover some of the slab"
    assert np.array_equal(image, lumigraph.read_image(str(png)))


@pytest.mark.parametrize("method", ["rt", "sw"])
def test_lens_renders_as_the_cli_flags(cli, fruit, fruit_path, view, tmp_path, method):
    camera_file = tmp_path / "camera.json"
    camera_file.write_text(json.dumps(view.to_json()))
    png = tmp_path / "view.png"
    run_cli(cli, "render", fruit_path, "--method", method, "--camera", camera_file, "--focal-plane", "-0.2",
            "--aperture", "2", "-o", png)
    lens = view.with_lens(focal_plane_z=-0.2, aperture=2)
    assert (lens.focal_plane_z, lens.aperture) == (-0.2, 2.0)
    assert lumigraph.Camera.from_json(lens.to_json()) == lens
    image = fruit.render(lens, method=method)
    assert np.array_equal(image, lumigraph.read_image(str(png)))
    assert not np.array_equal(image, fruit.render(view, method=method))
    with pytest.raises(ValueError, match="aperture"):
        view.with_lens(aperture=0.5)


def test_row_zero_is_the_top_of_the_picture():
    # Every node image is red above v = 0 and blue below (node rows are y up: row 0 at v0, the bottom). Seen from
    # a camera with up +y, the top of the picture (row 0 of the returned array) is red.
    nodes = np.zeros((2, 2, 8, 8, 4), dtype=np.uint8)
    nodes[:, :, 4:] = (255, 0, 0, 255)
    nodes[:, :, :4] = (0, 0, 255, 255)
    lf = lumigraph.LightField.from_arrays(nodes, lumigraph.SlabGeometry())
    image = lf.render(lumigraph.benchmark_camera(16, 16), basis="constant")
    assert (image[:6] == (255, 0, 0, 255)).all()
    assert (image[-6:] == (0, 0, 255, 255)).all()


def test_render_many_matches_the_cli_path(cli, fruit, fruit_path, tmp_path):
    cameras = lumigraph.camera_path("orbit", frames=4, width=48, height=40, geometry=fruit.slabs[0].geometry)
    path_file = tmp_path / "orbit.json"
    lumigraph.write_camera_path(str(path_file), cameras)
    run_cli(cli, "render", fruit_path, "--path", path_file, "-o", tmp_path / "frames")
    frames = fruit.render_many(cameras, threads=2)
    assert len(frames) == 4
    for n, frame in enumerate(frames):
        assert np.array_equal(frame, lumigraph.read_image(str(tmp_path / "frames" / f"frame_{n:04d}.png")))
        assert np.array_equal(frame, fruit.render(cameras[n]))
    assert fruit.render_many([]) == []


def test_method_options_and_background(fruit, view):
    plain = fruit.render(view, method="rt", windows=1)
    gathers = fruit.render(view, method="rt", windows=0)
    assert np.array_equal(plain, gathers)  # windows are an access pattern, not a different result
    half = fruit.render(view, method="sw", sw_scale=0.5)  # the CLI's --sw-scale
    assert half.shape == plain.shape
    # An opaque light field seen from a wide view: the pixels no slab covers get the background.
    opaque = lumigraph.LightField.from_arrays(np.full((2, 2, 4, 4, 4), 255, np.uint8), lumigraph.SlabGeometry())
    wide = lumigraph.Camera.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0), 90, 32, 32)
    image = opaque.render(wide, background=(10, 20, 30, 40))
    uncovered = opaque.render(wide)[..., 3] == 0
    assert uncovered.any() and not uncovered.all()
    assert (image[uncovered] == (10, 20, 30, 40)).all()
    assert (image[~uncovered] == 255).all()


def test_two_threads_rendering_at_once_give_the_images_of_one(fruit):
    cameras = lumigraph.camera_path("wobble", frames=6, width=64, height=48, geometry=fruit.slabs[0].geometry)
    expected = [fruit.render(c, threads=1) for c in cameras]
    results = {}
    start = threading.Barrier(3)

    def work(name, method):
        start.wait()
        results[name] = [fruit.render(c, method=method, threads=2) for c in cameras for _ in range(3)]

    # Two threads with the same configuration (each gets its own renderer) and one with another method.
    threads = [threading.Thread(target=work, args=(n, "rt")) for n in ("a", "b")]
    threads.append(threading.Thread(target=work, args=("sw", "sw")))
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for name in ("a", "b"):
        assert all(np.array_equal(img, expected[i // 3]) for i, img in enumerate(results[name]))
    sw_alone = [fruit.render(c, method="sw") for c in cameras]
    assert all(np.array_equal(img, sw_alone[i // 3]) for i, img in enumerate(results["sw"]))


def test_methods_lists_the_options(fruit):
    methods = lumigraph.methods()
    assert "rt" in methods and "sw" in methods
    assert "windows" in methods["rt"]["options"]
    assert "sw_scale" in methods["sw"]["options"]


def test_gl_render_is_the_cli_gl_render(cli, fruit, fruit_path, view, tmp_path):
    if "gl" not in lumigraph.methods():
        pytest.skip("this build has no gl method (LUMIGRAPH_WITH_GL=OFF)")
    try:
        image = fruit.render(view, method="gl", pipes=2)
    except ValueError as e:
        if "EGL" in str(e):
            pytest.skip(f"no EGL context: {e}")
        raise
    camera_file = tmp_path / "camera.json"
    camera_file.write_text(json.dumps(view.to_json()))
    run_cli(cli, "render", fruit_path, "--method", "gl", "--pipes", 2, "--camera", camera_file, "-o", tmp_path / "gl.png")
    assert np.array_equal(image, lumigraph.read_image(str(tmp_path / "gl.png")))


def test_render_into_out(fruit, view):
    out = np.zeros((80, 96, 4), np.uint8)
    assert fruit.render(view, out=out) is out
    assert np.array_equal(out, fruit.render(view))
    for bad in (np.zeros((80, 96, 3), np.uint8), np.zeros((96, 80, 4), np.uint8), np.zeros((80, 96, 4), np.int16),
                np.zeros((80, 192, 4), np.uint8)[:, ::2]):
        with pytest.raises(ValueError, match="out: expected a writable C-contiguous uint8 array of shape \\(80, 96, 4\\)"):
            fruit.render(view, out=bad)


@pytest.mark.parametrize("method", ["rt", "sw", "gl"])
def test_depth_maps_render_as_the_cli_flag(cli, view, tmp_path, method):
    if method not in lumigraph.methods():
        pytest.skip(f"this build has no {method} method")
    path = tmp_path / "fruit_depth.h5"
    lumigraph.synth("fruit", st=(6, 6), uv=(48, 48), threads=2, depth=True).save(str(path))
    lf = lumigraph.open(str(path))
    camera_file = tmp_path / "camera.json"
    camera_file.write_text(json.dumps(view.to_json()))
    png = tmp_path / "view.png"
    try:
        image = lf.render(view, method=method, depth="stored", threads=2)
    except ValueError as e:
        if "EGL" in str(e):
            pytest.skip(f"no EGL context: {e}")
        raise
    run_cli(cli, "render", path, "--method", method, "--depth", "stored", "--camera", camera_file, "-o", png)
    assert np.array_equal(image, lumigraph.read_image(str(png)))
    assert not np.array_equal(image, lf.render(view, method=method, threads=2))
    # The vote's radius, as --depth-vote: ray-traced maps take 4 by default; 2 is another image at the silhouettes,
    # the same as the CLI's.
    assert lf.depth_origin == "ray-traced"
    assert np.array_equal(image, lf.render(view, method=method, depth="stored", depth_vote=4, threads=2))
    narrow = lf.render(view, method=method, depth="stored", depth_vote=2, threads=2)
    assert not np.array_equal(narrow, image)
    run_cli(cli, "render", path, "--method", method, "--depth", "stored", "--depth-vote", "2", "--camera", camera_file,
            "-o", png)
    assert np.array_equal(narrow, lumigraph.read_image(str(png)))
    with pytest.raises(ValueError, match="depth 'nowhere'"):
        lf.render(view, depth="nowhere")
    with pytest.raises(ValueError, match="depth_vote 9: the depth vote's radius must be 1 .. 8 node spacings, or 0"):
        lf.render(view, depth="stored", depth_vote=9)


def test_depth_stored_without_depth_maps_is_a_value_error(fruit, view):
    with pytest.raises(ValueError, match="no depth maps"):
        fruit.render(view, depth="stored")
