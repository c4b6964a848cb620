"""Shared set-up of the Python module's tests (run by CTest, label python; python/CMakeLists.txt sets
PYTHONPATH to the build's package and FLYTHROUGH_CLI to the build's flythrough binary)."""
import os
import pathlib
import subprocess
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).parent))

SOURCE = pathlib.Path(os.environ.get("FLYTHROUGH_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
CLI = os.environ.get("FLYTHROUGH_CLI", str(SOURCE / "build/src/app/flythrough"))
# Small frames: llvmpipe draws 320x180 in a few ms, and every property tested holds at any size.
WIDTH, HEIGHT = 320, 180


def run_cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([CLI, *args], capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="session")
def ft():
    import flythrough
    return flythrough


@pytest.fixture(scope="session")
def default_renderer(ft):
    return ft.Renderer(ft.Scene(), WIDTH, HEIGHT)
