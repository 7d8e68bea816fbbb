"""The compiled cache of dynreg.load(): keyed by the robot file's SHA-256 and the dynreg version,
in the XDG cache folder; a second load does not recompile, an edited file does; two processes
loading the same robot at once both get it; a failed build leaves nothing behind."""
import hashlib
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import dynreg
from conftest import SOURCE_DIR

SMART3 = SOURCE_DIR / "robots" / "smart3.yaml"


def copy_of_smart3(folder, edit=None):
    text = SMART3.read_text()
    if edit:
        text = edit(text)
    path = folder / "arm.yaml"
    path.write_text(text)
    return path


def test_second_load_is_a_cache_hit_and_an_edited_file_recompiles(scratch):
    cache = scratch / "cache"
    robot = copy_of_smart3(scratch)
    first = dynreg.load(robot, cache_dir=cache)
    assert first.compiled_now
    key = hashlib.sha256(robot.read_bytes()).hexdigest() + "-" + dynreg.__version__
    assert Path(first.library_path) == cache / key / "robot.so"
    mtime = os.stat(first.library_path).st_mtime_ns

    second = dynreg.load(robot, cache_dir=cache)
    assert not second.compiled_now
    assert second.library_path == first.library_path and os.stat(second.library_path).st_mtime_ns == mtime
    q = np.array([0.3, -0.5, 1.1])
    theta = first.nominal_standard_parameters()
    np.testing.assert_array_equal(second.gravity(q, second.base_parameters(theta)), first.gravity(q, first.base_parameters(theta)))

    # Heavier link 3 (mass 15 -> 20, see robots/smart3.yaml): a new entry, compiled anew, other numbers.
    text = robot.read_text()
    assert "mass: 15.0" in text
    robot.write_text(text.replace("mass: 15.0", "mass: 20.0", 1))
    edited = dynreg.load(robot, cache_dir=cache)
    assert edited.compiled_now and edited.library_path != first.library_path
    assert not np.array_equal(edited.nominal_standard_parameters(), theta)
    assert sorted(p.name for p in cache.iterdir()) == sorted([key, Path(edited.library_path).parent.name])
    assert sorted(p.name for p in (cache / key).iterdir()) == ["robot.so", "src"]


def test_the_seeded_entries_are_what_the_loader_builds(scratch):
    """ctest seeds the tests' cache with the build's compiled shipped robots (CMakeLists.txt): each
    entry must hold what a load that compiles leaves, the same files with the same bytes."""
    seeded_cache = Path(dynreg.default_cache_dir())
    for name in ["smart3"]:
        robot = SOURCE_DIR / "robots" / f"{name}.yaml"
        key = hashlib.sha256(robot.read_bytes()).hexdigest() + "-" + dynreg.__version__
        if not (seeded_cache / key).is_dir():
            pytest.skip("no seeded cache: run through ctest")
        fresh = dynreg.load(robot, cache_dir=scratch / "cache")
        assert fresh.compiled_now
        fresh_src = Path(fresh.library_path).parent / "src"
        seeded = sorted(p.name for p in (seeded_cache / key).iterdir())
        assert seeded == sorted(p.name for p in Path(fresh.library_path).parent.iterdir()) == ["robot.so", "src"]
        names = sorted(p.name for p in fresh_src.iterdir())
        assert sorted(p.name for p in (seeded_cache / key / "src").iterdir()) == names
        for f in names:
            assert (seeded_cache / key / "src" / f).read_bytes() == (fresh_src / f).read_bytes(), f
        theta = fresh.nominal_standard_parameters()
        q = np.linspace(-0.7, 0.9, fresh.dof)
        old = dynreg.load(robot)  # from the seeded cache
        assert not old.compiled_now
        np.testing.assert_allclose(old.gravity(q, old.base_parameters(theta)), fresh.gravity(q, fresh.base_parameters(theta)),
                                   rtol=1e-13, atol=0)


def test_the_default_cache_is_in_xdg_cache_home(scratch, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(scratch / "xdg"))
    assert dynreg.default_cache_dir() == str(scratch / "xdg" / "dynreg")
    arm = dynreg.load(copy_of_smart3(scratch))
    assert Path(arm.library_path).parent.parent == scratch / "xdg" / "dynreg"
    monkeypatch.delenv("XDG_CACHE_HOME")
    monkeypatch.setenv("HOME", str(scratch / "home"))
    assert dynreg.default_cache_dir() == str(scratch / "home" / ".cache" / "dynreg")


LOADER = """
import sys, numpy as np, dynreg
arm = dynreg.load(sys.argv[1], cache_dir=sys.argv[2])
Y = arm.regressor_id(np.linspace(-1, 1, 3), np.ones(3), np.zeros(3))
print(arm.compiled_now, repr(float(Y.sum())))
"""


def test_two_processes_loading_at_once(scratch):
    """Both processes start before either has a library: both build, one rename wins, both load."""
    cache = scratch / "cache"
    robot = copy_of_smart3(scratch, lambda t: t.replace("mass: 15.0", "mass: 13.0", 1))  # an entry no one has
    procs = [subprocess.Popen([sys.executable, "-c", LOADER, str(robot), str(cache)], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True) for _ in range(2)]
    outs = [p.communicate(timeout=600) for p in procs]
    for p, (out, err) in zip(procs, outs):
        assert p.returncode == 0, err
    results = [out.split() for out, _ in outs]
    assert results[0][1] == results[1][1]  # the same library's numbers
    assert "True" in {r[0] for r in results}
    (entry,) = list(cache.iterdir())
    assert sorted(p.name for p in entry.iterdir()) == ["robot.so", "src"]  # no temporaries left
    again = dynreg.load(robot, cache_dir=cache)
    assert not again.compiled_now


def test_a_failing_compiler_raises_load_error_and_leaves_no_entry(scratch):
    cache = scratch / "cache"
    with pytest.raises(dynreg.LoadError, match="the C\\+\\+ compiler 'false' failed"):
        dynreg.load(copy_of_smart3(scratch), cache_dir=cache, compiler="false")
    assert not cache.exists() or list(cache.iterdir()) == []
    with pytest.raises(dynreg.LoadError, match="cannot run the C\\+\\+ compiler"):
        dynreg.load(copy_of_smart3(scratch), cache_dir=cache, compiler=str(scratch / "no-such-compiler"))
