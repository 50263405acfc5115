# SPDX-License-Identifier: MIT
# Bad input raises ValueError or OSError with the CLI's one-line message.
import numpy as np
import pytest

import lumigraph
from conftest import run_cli


def cli_message(cli, *args):
    code, _, stderr = run_cli(cli, *args, check=False)
    assert code == 1
    assert stderr.startswith("lumigraph: ") and stderr.count("\n") == 1
    return stderr[len("lumigraph: "):].rstrip("\n")


def test_missing_file_is_an_os_error_with_the_cli_message(cli, tmp_path):
    missing = tmp_path / "missing.h5"
    with pytest.raises(OSError) as error:
        lumigraph.open(str(missing))
    assert str(error.value) == cli_message(cli, "render", missing, "--eye", "0,0,3", "--look-at", "0,0,0",
                                           "--size", "8x8", "-o", tmp_path / "x.png")


def test_corrupt_file_is_an_os_error_with_the_cli_message(cli, tmp_path):
    bad = tmp_path / "bad\nname.h5"  # a newline in the name: the message stays one line
    bad.write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 100)
    with pytest.raises(OSError) as error:
        lumigraph.open(str(bad))
    message = str(error.value)
    assert "\n" not in message and "bad name.h5" in message
    assert message == cli_message(cli, "info", bad)


def test_bad_render_arguments_are_value_errors(cli, fruit, fruit_path, view, tmp_path):
    with pytest.raises(ValueError, match="method 'nope' is not one of: rt, sw"):
        fruit.render(view, method="nope")
    with pytest.raises(ValueError, match="basis 'quartic' is not one of: constant, linear, bilinear, cubic"):
        fruit.render(view, basis="quartic")
    # The CLI names its flag (--windows 2), Python the method's option (rt option windows = 2); the problem is the same.
    with pytest.raises(ValueError, match="^rt option windows = 2 is neither 0 \\(off\\) nor 1 \\(on\\)$"):
        fruit.render(view, method="rt", windows=2)
    assert cli_message(cli, "render", fruit_path, "--windows", "2", "--eye", "0,0,3", "--look-at", "0,0,0",
                       "--size", "8x8", "-o", tmp_path / "x.png") == "--windows 2 is neither 0 (off) nor 1 (on)"
    with pytest.raises(ValueError, match="pipes"):
        fruit.render(view, method="rt", pipes=2)  # a gl option
    with pytest.raises(ValueError, match="threads -1"):
        fruit.render(view, threads=-1)
    with pytest.raises(TypeError):
        fruit.render("not a camera")


def test_bad_cameras_are_value_errors():
    with pytest.raises(ValueError, match="eye and look_at coincide"):
        lumigraph.Camera.look_at((1, 1, 1), (1, 1, 1), (0, 1, 0), 36, 8, 8)
    with pytest.raises(ValueError, match="fov_deg 180"):
        lumigraph.Camera.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0), 180, 8, 8)
    with pytest.raises(ValueError, match="size"):
        lumigraph.Camera.look_at((0, 0, 3), (0, 0, 0), (0, 1, 0), 36, 0, 8)
    with pytest.raises(ValueError, match="not valid JSON"):
        lumigraph.Camera.from_json("{")
    with pytest.raises(ValueError, match="fov_deg"):
        lumigraph.Camera.from_json({"eye": [0, 0, 3], "look_at": [0, 0, 0], "up": [0, 1, 0], "width": 8, "height": 8})


def test_bad_arrays_and_names_are_value_errors(tmp_path):
    with pytest.raises(ValueError, match="samples must be an array"):
        lumigraph.LightField.from_arrays(np.zeros((2, 2, 4, 4), np.uint8), lumigraph.SlabGeometry())
    with pytest.raises(ValueError, match="ST nodes along s"):
        lumigraph.LightField.from_arrays(np.zeros((2, 1, 4, 4, 4), np.uint8), lumigraph.SlabGeometry())
    with pytest.raises(ValueError, match="geometry has nu = 5 but the samples have 4"):
        lumigraph.LightField.from_arrays(np.zeros((2, 2, 4, 4, 4), np.uint8), lumigraph.SlabGeometry(nu=5))
    with pytest.raises(ValueError, match="world_from_slab"):
        lumigraph.SlabGeometry(world_from_slab=np.ones((3, 4)))
    with pytest.raises(ValueError, match="scene: .*fruit"):
        lumigraph.synth("nothing", st=(2, 2), uv=(2, 2))
    with pytest.raises(ValueError, match="st \\(1, 2\\) is outside 2..4096"):
        lumigraph.synth("plane", st=(1, 2), uv=(2, 2))
    with pytest.raises(ValueError, match="compare needs images of the same size"):
        lumigraph.compare(np.zeros((4, 4, 4), np.uint8), np.zeros((4, 5, 4), np.uint8))
    with pytest.raises(OSError, match="missing.png"):
        lumigraph.compare(str(tmp_path / "missing.png"), np.zeros((4, 4, 4), np.uint8))
    with pytest.raises(OSError):
        lumigraph.import_folder(str(tmp_path / "no-such-folder"))
    with pytest.raises(OSError):
        lumigraph.LightField.from_arrays(np.zeros((2, 2, 4, 4, 4), np.uint8), lumigraph.SlabGeometry()).save(
            str(tmp_path / "no-such-folder" / "x.h5"))
