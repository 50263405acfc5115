# SPDX-License-Identifier: MIT
# Shared fixtures: the CLI built beside the module, and small light fields made once per session.
import os
import subprocess

import pytest

import lumigraph


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("LUMIGRAPH_CLI", "")
    if not path or not os.access(path, os.X_OK):
        pytest.skip("LUMIGRAPH_CLI is not set to the built lumigraph executable (ctest sets it)")
    return path


def run_cli(cli, *args, check=True):
    """Runs the CLI; returns (exit code, stdout, stderr)."""
    p = subprocess.run([cli, *map(str, args)], capture_output=True, text=True, timeout=120)
    if check and p.returncode != 0:
        raise AssertionError(f"lumigraph {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


@pytest.fixture(scope="session")
def fruit_path(tmp_path_factory):
    """The fruit scene, 8x8 nodes of 64x64 samples, written by the Python module."""
    path = tmp_path_factory.mktemp("lf") / "fruit.h5"
    lumigraph.synth("fruit", st=(8, 8), uv=(64, 64), threads=2).save(str(path))
    return str(path)


@pytest.fixture(scope="session")
def fruit(fruit_path):
    return lumigraph.open(fruit_path)


@pytest.fixture(scope="session")
def view():
    """An off-axis view of the fruit light field."""
    return lumigraph.Camera.look_at((0.3, 0.2, 3.0), (0, 0, 0), (0, 1, 0), 36, 96, 80)
