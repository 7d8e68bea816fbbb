"""Shared set-up of the Python tests (run by ctest, see CMakeLists.txt, or by hand with
PYTHONPATH=build/python python3 -m pytest tests/python).

ctest points XDG_CACHE_HOME to a fresh folder of the build tree, seeded with the shipped robots
from the build's own compiled code (fixture "python-cache", see CMakeLists.txt); run by hand, a
temporary folder is used (every robot compiled once per session), never the user's own cache.
"""
import json
import os
import subprocess
import tempfile
from pathlib import Path

import pytest

SOURCE_DIR = Path(os.environ.get("DYNREG_SOURCE_DIR", Path(__file__).resolve().parents[2]))
# The shipped robots: CMake's DYNREG_ROBOTS under ctest; by hand, the folders of generated/ (the
# staleness test keeps them the same).
SHIPPED = (os.environ["DYNREG_ROBOTS"].split(",") if os.environ.get("DYNREG_ROBOTS")
           else sorted(p.name for p in (SOURCE_DIR / "generated").iterdir() if (p / f"{p.name}.h").exists()))

if "DYNREG_TEST_SCRATCH" not in os.environ:  # by hand: keep away from ~/.cache
    _tmp = tempfile.mkdtemp(prefix="dynreg-pytest-")
    os.environ["XDG_CACHE_HOME"] = os.path.join(_tmp, "xdg")
    os.environ["DYNREG_TEST_SCRATCH"] = os.path.join(_tmp, "scratch")

import dynreg  # noqa: E402  (after XDG_CACHE_HOME is settled)

_loaded = {}


def load_shipped(name):
    """robots/<name>.yaml through dynreg.load() into the session's cache, once per process."""
    if name not in _loaded:
        _loaded[name] = dynreg.load(SOURCE_DIR / "robots" / f"{name}.yaml")
    return _loaded[name]


@pytest.fixture(scope="session")
def reference():
    """The C++ results (tests/python/reference.cpp): generated code and numeric oracle."""
    exe = os.environ.get("DYNREG_REFERENCE")
    if not exe:
        pytest.skip("DYNREG_REFERENCE (the dynreg-python-reference executable) is not set; run through ctest")
    out = subprocess.run([exe], check=True, capture_output=True, text=True).stdout
    return json.loads(out)


@pytest.fixture
def scratch(request):
    """A fresh folder of its own for one test (a cache that starts empty, robot copies)."""
    d = Path(os.environ["DYNREG_TEST_SCRATCH"]) / request.node.name.replace("/", "_").replace("[", "-").replace("]", "")
    if d.exists():
        import shutil

        shutil.rmtree(d)
    d.mkdir(parents=True)
    return d
