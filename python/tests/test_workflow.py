# SPDX-License-Identifier: MIT
# Cameras, synth, truth, compare and evaluate through Python give what the CLI gives.
import json
import math

import numpy as np
import pytest

import lumigraph
from conftest import run_cli


def test_camera_forms_and_json_round_trip(tmp_path):
    c = lumigraph.Camera.look_at(eye=(0.3, 0.2, 3), look_at=(0, 0, 0), up=(0, 1, 0), fov_deg=36, width=64, height=48)
    assert (c.width, c.height) == (64, 48) and c.eye == (0.3, 0.2, 3.0)
    same = lumigraph.Camera(c.eye, c.film_origin, c.film_x, c.film_y, c.width, c.height)
    assert same == c
    assert lumigraph.Camera.from_json(c.to_json()) == c
    assert lumigraph.Camera.from_json(json.dumps(c.to_json())) == c
    look_at_json = {"eye": [0.3, 0.2, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov_deg": 36, "width": 64,
                    "height": 48}
    assert lumigraph.Camera.from_json(look_at_json) == c
    path = tmp_path / "camera.json"
    path.write_text(json.dumps(look_at_json))
    assert lumigraph.Camera.read(str(path)) == c


def test_camera_path_is_the_cli_path(cli, fruit_path, fruit, tmp_path):
    out = tmp_path / "wobble.json"
    run_cli(cli, "path", "wobble", "--frames", 7, "--light-field", fruit_path, "--size", "40x30", "--fov", 30,
            "-o", out)
    from_cli = lumigraph.read_camera_path(str(out))
    ours = lumigraph.camera_path("wobble", frames=7, width=40, height=30, fov_deg=30,
                                 geometry=fruit.slabs[0].geometry)
    assert from_cli == ours
    lumigraph.write_camera_path(str(tmp_path / "again.json"), ours)
    assert lumigraph.read_camera_path(str(tmp_path / "again.json")) == ours


def test_synth_is_the_cli_synth(cli, tmp_path):
    out = tmp_path / "depth.h5"
    run_cli(cli, "synth", "--scene", "depth", "--st", "4x3", "--uv", "16x12", "--slabs", 2, "-o", out)
    ours = lumigraph.synth("depth", st=(4, 3), uv=(16, 12), slabs=2)
    theirs = lumigraph.open(str(out))
    assert len(ours) == len(theirs) == 2
    for a, b in zip(ours.slabs, theirs.slabs):
        assert a.geometry == b.geometry
        assert np.array_equal(a.samples, b.samples)


def test_truth_is_the_cli_truth(cli, view, tmp_path):
    camera_file = tmp_path / "camera.json"
    camera_file.write_text(json.dumps(view.to_json()))
    run_cli(cli, "truth", "--scene", "fruit", "--camera", camera_file, "-o", tmp_path / "truth.png")
    assert np.array_equal(lumigraph.truth("fruit", view), lumigraph.read_image(str(tmp_path / "truth.png")))


def test_compare_is_the_cli_compare(cli, fruit, view, tmp_path):
    rendered = fruit.render(view)
    truth = lumigraph.truth("fruit", view)
    lumigraph.write_png(str(tmp_path / "a.png"), rendered)
    lumigraph.write_png(str(tmp_path / "b.png"), truth)
    _, stdout, _ = run_cli(cli, "compare", tmp_path / "a.png", tmp_path / "b.png", "--json")
    expected = json.loads(stdout)
    scores = lumigraph.compare(rendered, truth)
    assert scores == pytest.approx(expected, rel=1e-12)
    assert lumigraph.compare(str(tmp_path / "a.png"), truth) == scores
    assert lumigraph.compare(rendered, rendered)["psnr"] == math.inf
    assert lumigraph.compare(rendered[..., :3], truth[..., :3]) == scores  # RGB only either way


def test_evaluate_is_the_cli_evaluate(cli, tmp_path):
    lf = lumigraph.synth("depth", st=(5, 5), uv=(24, 24))
    lf.save(str(tmp_path / "depth.h5"))
    _, stdout, _ = run_cli(cli, "evaluate", tmp_path / "depth.h5", "--basis", "linear", "--json")
    expected = json.loads(stdout)
    for source in (lf, str(tmp_path / "depth.h5")):
        report = lumigraph.evaluate(source, basis="linear")
        assert report["kept_grid"] == tuple(expected["kept_grid"])
        assert len(report["views"]) == len(expected["views"]) == 16
        for key in ("mean_psnr", "worst_psnr", "mean_ssim", "baseline_mean_psnr"):
            assert report[key] == pytest.approx(float(expected[key]), rel=1e-12), key  # the CLI writes inf as "inf"
        assert math.isfinite(report["mean_psnr"])


def test_help_explains_every_argument():
    doc = lumigraph.LightField.render.__doc__
    for word in ("camera", "method", "basis", "threads", "background", "out:", "**kwargs: the method options",
                 "row 0 at the top",
                 "KeyboardInterrupt", "ValueError"):
        assert word in doc, word
    for f in (lumigraph.open, lumigraph.synth, lumigraph.import_folder, lumigraph.evaluate, lumigraph.compare,
              lumigraph.truth, lumigraph.Camera.look_at, lumigraph.LightField.from_arrays,
              lumigraph.LightField.render_many, lumigraph.camera_path):
        assert len(f.__doc__) > 100, f.__name__


def test_works_beside_h5py(fruit_path, fruit, tmp_path):
    # One HDF5 library in the process, used by both (Debian's h5py links the same libhdf5_serial.so.103).
    h5py = pytest.importorskip("h5py")
    with h5py.File(fruit_path, "r") as f:
        theirs = f["slabs/0/samples"][...]
        again = lumigraph.open(fruit_path)  # while h5py holds the file open (with file locking on)
        fruit.save(str(tmp_path / "copy.h5"))
        with h5py.File(tmp_path / "copy.h5", "r") as g:
            assert np.array_equal(g["slabs/0/samples"][...], theirs)
    assert np.array_equal(theirs, again.slabs[0].samples)
    with h5py.File(tmp_path / "theirs.h5", "w") as f:  # h5py writes while we read
        f["x"] = np.arange(10)
        assert np.array_equal(lumigraph.open(fruit_path).slabs[0].samples, theirs)
    assert np.array_equal(again.render(lumigraph.benchmark_camera(32, 32)),
                          fruit.render(lumigraph.benchmark_camera(32, 32)))
