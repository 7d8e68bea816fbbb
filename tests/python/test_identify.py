"""dynreg.excite, dynreg.simulate and dynreg.identify: the identification chain from Python.

* The same computation as the CLI: files written by Python are byte for byte those of
  `dynreg excite|simulate|identify` with the same settings, and arrays give what their CSV gives.
* Against independent paths: the returned trajectory against its Fourier series evaluated here,
  the robot file's limits, rest at both ends; the estimate against the truth the simulation used,
  within its own standard deviations; the consistent estimate's pseudo-inertias (Wensing et al.
  2017) built here with NumPy.
* Errors: the bad-log corpus (tests/bad-logs) with the CLI's exact messages, bad arrays, warnings.
"""
import ast
import json
import os
import re
import subprocess
import warnings
from pathlib import Path

import numpy as np
import pytest

import dynreg
from conftest import SOURCE_DIR

ROBOT = SOURCE_DIR / "examples" / "identify" / "smart3.yaml"
# Small enough for every build (the CLI test's settings, tests/identify/test_cli.cpp).
SMALL = dict(harmonics=3, base_frequency=0.25, duration=8, evaluations=300, rate=500)
SMALL_CLI = ["--harmonics", "3", "--base-frequency", "0.25", "--duration", "8", "--evaluations", "300", "--rate", "500"]
BAD_LOGS = SOURCE_DIR / "tests" / "bad-logs"


@pytest.fixture(scope="module")
def arm():
    return dynreg.load(ROBOT)


@pytest.fixture(scope="module")
def chain(arm):
    """excite -> simulate (identification and validation runs) -> identify, from arrays."""
    traj = dynreg.excite(arm, **SMALL)
    valid = dynreg.excite(arm, seed=9, **SMALL)
    log = dynreg.simulate(arm, traj, torque_noise=0.2)
    log2 = dynreg.simulate(arm, valid, torque_noise=0.2, seed=3)
    with warnings.catch_warnings():
        warnings.simplefilter("error", dynreg.IdentificationWarning)  # this data excites every parameter
        result = dynreg.identify(arm, log, log2)
    return traj, log, log2, result


def cli(*args, cwd):
    exe = os.environ.get("DYNREG_EXE")
    if not exe:
        pytest.skip("DYNREG_EXE not set (run through ctest)")
    return subprocess.run([exe, *map(str, args)], cwd=cwd, capture_output=True, text=True)


def fourier(traj, t):
    """q, qd, qdd of the series (identify/fourier.hpp's formulas) at times t, evaluated here."""
    w = 2 * np.pi * traj["base_frequency"]
    k = np.arange(1, traj["harmonics"] + 1)
    a, b = traj["a"], traj["b"]
    s, c = np.sin(np.outer(t, k * w)), np.cos(np.outer(t, k * w))
    q = traj["offsets"] + s @ (a / (k * w)).T - c @ (b / (k * w)).T
    qd = c @ a.T + s @ b.T
    qdd = -s @ (a * k * w).T + c @ (b * k * w).T
    return q, qd, qdd


def test_excite_is_the_fourier_series_within_the_limits_from_rest_to_rest(arm, chain):
    traj = chain[0]
    S = int(round(SMALL["duration"] * SMALL["rate"])) + 1
    assert traj["t"].shape == (S,) and traj["q"].shape == (S, 3) and traj["a"].shape == (3, 3)
    np.testing.assert_allclose(traj["t"], np.arange(S) / SMALL["rate"], rtol=0, atol=1e-12)
    for mine, theirs in zip(fourier(traj, traj["t"]), (traj["q"], traj["qd"], traj["qdd"])):
        np.testing.assert_allclose(theirs, mine, rtol=0, atol=1e-10)
    for end in (0, -1):
        np.testing.assert_allclose(traj["qd"][end], 0, atol=1e-10)
        np.testing.assert_allclose(traj["qdd"][end], 0, atol=1e-9)
    limits = dynreg.info(ROBOT)["joint_limits"]
    for j, lim in enumerate(limits):
        lo, hi = lim["position"]
        # Designed on a 200-point grid per period, checked here on the 500 Hz samples: 1 % slack.
        span = hi - lo
        assert lo - 0.01 * span <= traj["q"][:, j].min() and traj["q"][:, j].max() <= hi + 0.01 * span
        assert np.abs(traj["qd"][:, j]).max() <= 1.01 * lim["velocity"]
        assert np.abs(traj["qdd"][:, j]).max() <= 1.01 * lim["acceleration"]
    # The condition number is that of W over the design grid: recomputed here from regressor_id.
    grid = np.arange(200) / 200 / SMALL["base_frequency"]
    W = arm.stacked_regressor_id(*fourier(traj, grid))
    assert np.linalg.cond(W) == pytest.approx(traj["condition_number"], rel=1e-6)


def test_the_estimate_is_the_truth_within_its_standard_deviations(arm, chain):
    _, _, _, r = chain
    pi_true = arm.base_parameters(arm.nominal_standard_parameters())  # what simulate used
    assert r["base_parameter_names"] == arm.base_parameter_names
    for key in ["base_parameters", "std_dev", "relative_std_dev_percent", "ols_base_parameters", "consistent_base_parameters"]:
        assert r[key].shape == (arm.num_base_parameters,) and r[key].dtype == np.float64, key
    assert r["consistent_standard_parameters"].shape == (arm.num_standard_parameters,)
    assert (np.abs(r["base_parameters"] - pi_true) < 5 * r["std_dev"]).all()
    np.testing.assert_allclose(np.sqrt(np.diag(r["covariance"])), r["std_dev"], rtol=1e-12)
    np.testing.assert_allclose(r["relative_std_dev_percent"], 100 * r["std_dev"] / np.abs(r["base_parameters"]), rtol=1e-12)
    # The regression it solved: W pi^ fits y to the noise left after filtering, and WLS on it by
    # NumPy (rows weighted by the per-joint noise) gives the same estimate.
    reg = r["regression"]
    rows = np.asarray(reg["joint_of_row"])
    w = 1 / r["noise_std_dev_per_joint"][rows]
    pi_np = np.linalg.lstsq(reg["W"] * w[:, None], reg["y"] * w, rcond=None)[0]
    np.testing.assert_allclose(pi_np, r["base_parameters"], rtol=1e-6, atol=1e-9 * np.abs(pi_true).max())
    assert r["condition_number"] == pytest.approx(np.linalg.cond(reg["W"]), rel=1e-9)
    # Validation: torque RMS per joint near the filtered noise floor, far below the torques.
    assert r["rms_validation"].shape == (3,) and (r["rms_validation"] < 0.2).all()
    assert r["warnings"] == [] and r["badly_excited_parameters"] == []


def pseudo_inertia(theta10):
    """J = [[S, h], [h^T, m]], S = tr(I)/2 1 - I (Wensing, Kim & Slotine 2017); order m, mx, my,
    mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz (README: Standard parameter order)."""
    m, mx, my, mz, xx, xy, xz, yy, yz, zz = theta10
    I = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    J = np.zeros((4, 4))
    J[:3, :3] = np.trace(I) / 2 * np.eye(3) - I
    J[:3, 3] = J[3, :3] = [mx, my, mz]
    J[3, 3] = m
    return J


def test_the_consistent_estimate_is_physically_valid_and_maps_near_pi_hat(arm, chain):
    r = chain[3]
    theta = r["consistent_standard_parameters"]
    for i in range(arm.dof):
        J = pseudo_inertia(theta[10 * i: 10 * i + 10])
        assert np.linalg.eigvalsh(J).min() >= -1e-12 * np.abs(J).max(), i
    assert (theta[10 * arm.dof:] >= 0).all()  # rotor inertias
    np.testing.assert_allclose(arm.base_parameters(theta), r["consistent_base_parameters"], rtol=1e-12, atol=1e-14)
    d = r["consistent_base_parameters"] - r["base_parameters"]
    assert np.sqrt(d @ np.linalg.solve(r["covariance"], d)) == pytest.approx(r["consistent_distance_sigma"], rel=1e-6, abs=1e-9)


def test_the_files_are_those_of_the_cli(arm, scratch):
    """Each step's output= file is byte for byte what the CLI writes from the same input."""
    py, c = scratch / "python", scratch / "cli"
    py.mkdir(), c.mkdir()
    traj = dynreg.excite(arm, output=py / "traj.csv", **SMALL)
    assert cli("excite", ROBOT, "-o", c / "traj.csv", *SMALL_CLI, cwd=c).returncode == 0
    assert (py / "traj.csv").read_bytes() == (c / "traj.csv").read_bytes()
    log = dynreg.simulate(arm, py / "traj.csv", torque_noise=0.2, output=py / "log.csv")
    assert cli("simulate", ROBOT, "--trajectory", c / "traj.csv", "-o", c / "log.csv", "--torque-noise", "0.2", cwd=c).returncode == 0
    assert (py / "log.csv").read_bytes() == (c / "log.csv").read_bytes()
    # From the CSV path or from the arrays (the CSV has 17 digits): the same simulation.
    from_arrays = dynreg.simulate(arm, traj, torque_noise=0.2)
    for k in ["t", "q", "tau"]:
        np.testing.assert_array_equal(from_arrays[k], log[k])
    r = dynreg.identify(arm, str(py / "log.csv"), output=py / "result.json")
    run = cli("identify", ROBOT, "--data", py / "log.csv", "-o", c / "result.json", cwd=c)
    assert run.returncode == 0, run.stderr
    assert (py / "result.json").read_text() == (c / "result.json").read_text()
    assert (py / "result.yaml").read_text() == (c / "result.yaml").read_text()
    assert (py / "result.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    stored = json.loads((py / "result.json").read_text())
    assert set(stored) <= set(r)
    np.testing.assert_array_equal(r["base_parameters"], stored["base_parameters"])
    assert r["data_file"] == str(py / "log.csv") and r["validation_file"] is None
    # The arrays identify exactly as their CSV does.
    a = dynreg.identify(arm, log)
    np.testing.assert_array_equal(a["base_parameters"], r["base_parameters"])
    assert a["data_file"] == "data"
    # The identified robot file loads, and its nominal parameters are the consistent estimate.
    again = dynreg.load(py / "result.yaml")
    np.testing.assert_allclose(again.nominal_standard_parameters(), r["consistent_standard_parameters"], rtol=1e-9, atol=1e-12)


def bad_log_cases():
    return sorted(p.stem for p in BAD_LOGS.glob("*.expected"))


@pytest.mark.parametrize("case", bad_log_cases())
def test_the_bad_log_corpus_gives_the_cli_messages(case, monkeypatch, scratch):
    monkeypatch.chdir(BAD_LOGS)  # the corpus' messages name the files relative to it
    arm = dynreg.load("arm.yaml")
    args = (BAD_LOGS / f"{case}.args").read_text() if (BAD_LOGS / f"{case}.args").exists() else ""
    columns = re.search(r"--columns (\S+)", args)
    expected = (BAD_LOGS / f"{case}.expected").read_text().strip()
    kwargs = dict(columns=columns.group(1) if columns else None, output=scratch / "result.json")
    if rows := re.search(r"--rows (\S+)", args):
        kwargs["rows"] = rows.group(1)
    if gains := re.search(r"--drive-gains (\S+)", args):
        kwargs["drive_gains"] = [float(g) for g in gains.group(1).split(",")]
    if "--skip-bad-rows" in args:
        kwargs["skip_bad_rows"] = True
    if cutoff := re.search(r"--cutoff (\S+)", args):
        kwargs["cutoff_hz"] = float(cutoff.group(1))
    if "exit: 0" in args:  # a warning, not an error: the estimates and the files are still made
        with pytest.warns(dynreg.IdentificationWarning) as caught:
            r = dynreg.identify(arm, f"{case}.csv", **kwargs)
        assert [str(w.message) for w in caught] == [expected]
        assert r["badly_excited_parameters"] and sorted(os.listdir(scratch)) == ["result.json", "result.png", "result.yaml"]
    elif "exit: 2" in args:  # the CLI's usage errors: ValueError, the same message
        with pytest.raises(ValueError) as e:
            dynreg.identify(arm, f"{case}.csv", **kwargs)
        # Python names the keyword (rows=, drive_gains=) where the CLI names the option.
        assert "dynreg: " + str(e.value) == expected.replace("--rows", "rows").replace("--drive-gains", "drive_gains")
        assert os.listdir(scratch) == []
    else:
        with pytest.raises(dynreg.DataError) as e:
            dynreg.identify(arm, f"{case}.csv", **kwargs)
        assert str(e.value) == expected
        assert isinstance(e.value, ValueError) and os.listdir(scratch) == []


def test_a_jittered_log_with_a_gap_is_resampled_split_and_identified(arm, chain):
    """The samples of the regular log at irregular times (steps h and 2h in turn) with 60 samples
    missing in the middle: the values are the true ones at their times, as a jittering controller
    logs them. Resampled (cubic Lagrange) and split at the gap, it identifies what the regular log
    does, within a few standard deviations."""
    _, log, log2, regular = chain
    S = len(log["t"])
    keep = np.sort(np.concatenate([np.arange(0, S, 3), np.arange(1, S, 3)]))  # steps h, 2h, h, 2h, ...
    middle = len(keep) // 2
    keep = np.concatenate([keep[:middle], keep[middle + 60:]])  # a gap of about 90 steps
    jittered = {k: log[k][keep] for k in ["t", "q", "tau"]}
    with warnings.catch_warnings():
        warnings.simplefilter("error", dynreg.IdentificationWarning)
        r = dynreg.identify(arm, jittered, log2)
    h = log["t"][1] - log["t"][0]
    assert r["resampling"]["resampled"] is True
    assert r["resampling"]["method"] == "cubic Lagrange (4 nearest samples)"
    assert r["resampling"]["original_max_step"] > 50 * h  # the gap, as read
    assert len(r["gaps"]) == 1 and len(r["segments"]) == 2
    assert all(seg["equations"] > 0 for seg in r["segments"])
    assert r["velocities"] == "differentiated"
    assert r["validation_log"]["resampling"]["resampled"] is False
    sd = np.hypot(r["std_dev"], regular["std_dev"])
    assert np.all(np.abs(r["base_parameters"] - regular["base_parameters"]) < 4 * sd)


def test_bad_arrays_raise_value_error_naming_the_key(arm, chain):
    log = chain[1]
    t, q, tau = log["t"], log["q"], log["tau"]
    q_nan = q.copy()
    q_nan[12, 1] = np.nan
    t_back = t.copy()
    t_back[30] = t_back[29]
    cases = [
        ({"t": t, "q": q}, r"^data has no 'tau' \(joint torques\)$"),
        ({"t": t, "q": q, "i": tau}, r"^data has no 'tau' \(joint torques\)$"),  # currents need drive data
        ({"t": t, "q": q[:, :2], "tau": tau}, rf"^data\['q'\] must have shape \({len(t)}, 3\), got \({len(t)}, 2\)$"),
        ({"t": t, "q": q_nan, "tau": tau}, r"^data\['q'\]\[12, 1\] is nan: every value must be finite$"),
        ({"t": t, "q": q.astype(complex), "tau": tau}, r"^data\['q'\] must be a real \(float64\) array"),
        ({"t": t_back, "q": q, "tau": tau}, r"^data\['t'\]\[30\]: time does not increase: t = "),
        ({"t": t[:1], "q": q[:1], "tau": tau[:1]}, r"^data\['t'\] has 1 samples: too few$"),
    ]
    for data, message in cases:
        with pytest.raises(ValueError, match=message):
            dynreg.identify(arm, data)
    with pytest.raises(dynreg.DataError, match=r"^data: too few samples: 40 samples give 0 equations"):
        dynreg.identify(arm, {"t": t[:40], "q": q[:40], "tau": tau[:40]})
    with pytest.raises(ValueError, match=r"^validate\['tau'\] must have shape"):
        dynreg.identify(arm, log, {"t": t, "q": q, "tau": tau[:-1]})
    with pytest.raises(ValueError, match="columns= applies to CSV logs"):
        dynreg.identify(arm, log, columns={"q1": "pos_0"})
    with pytest.raises(TypeError, match="data must be a CSV file's path or a mapping of arrays"):
        dynreg.identify(arm, 42)
    for columns in [["q1"], {1: 2}]:
        with pytest.raises(TypeError, match="columns must be a mapping of str to str"):
            dynreg.identify(arm, "log.csv", columns=columns)
    with pytest.raises(ValueError, match="give output= too"):
        dynreg.identify(arm, log, plot="x.png")
    with pytest.raises(ValueError, match="cutoff_hz must be a positive number"):
        dynreg.identify(arm, log, cutoff_hz=-1)
    with pytest.raises(ValueError, match=r"^trajectory\['qdd'\] must have shape"):
        dynreg.simulate(arm, {"t": t, "q": q, "qd": q, "qdd": q[:, :1]})
    with pytest.raises(ValueError, match=r"^torque_noise must have shape \(3,\)"):
        dynreg.simulate(arm, chain[0], torque_noise=[0.1, 0.2])
    with pytest.raises(ValueError, match=r"^pi must have shape \(16,\)"):
        dynreg.simulate(arm, chain[0], pi=np.zeros(3))
    for noise in [float("nan"), float("inf"), -0.1, [0.1, np.inf, 0.1]]:
        with pytest.raises(ValueError, match="torque_noise must be finite and nonnegative|torque_noise\\[1\\] is inf"):
            dynreg.simulate(arm, chain[0], torque_noise=noise)
    with pytest.raises(TypeError, match="argument 'torque_noise' must be a real number, got bool"):
        dynreg.simulate(arm, chain[0], torque_noise=True)
    for bits in [18.0, "18", True]:
        with pytest.raises(TypeError, match="encoder_bits must be an integer"):
            dynreg.simulate(arm, chain[0], encoder_bits=bits)
    with pytest.raises(ValueError, match="encoder_bits must be in 1..62"):
        dynreg.simulate(arm, chain[0], encoder_bits=2**70)
    # One sigma as a NumPy scalar or a 0-d array is one sigma for every joint, as a float is.
    a = dynreg.simulate(arm, chain[0], torque_noise=np.float32(0.25))
    b = dynreg.simulate(arm, chain[0], torque_noise=np.array(0.25))
    c = dynreg.simulate(arm, chain[0], torque_noise=[0.25] * 3)
    np.testing.assert_array_equal(a["tau"], c["tau"])
    np.testing.assert_array_equal(b["tau"], c["tau"])


def test_excite_settings_and_limits(arm, scratch):
    with pytest.raises(ValueError, match=r"^harmonics must be at least 2"):
        dynreg.excite(arm, harmonics=1)
    with pytest.raises(ValueError, match=r"^duration 7 is not a whole number of periods of the base frequency \(1/F = 10 s\)"):
        dynreg.excite(arm, duration=7)
    with pytest.raises(ValueError, match="base_frequency must be a positive number"):
        dynreg.excite(arm, base_frequency=0)
    with pytest.raises(ValueError, match=r"^harmonics must be below 100 \(half the 200 samples a period of the design grid"):
        dynreg.excite(arm, harmonics=100000)
    with pytest.raises(ValueError, match=r"^duration 10 s at rate 1000000000000 Hz gives more than 100000000 samples"):
        dynreg.excite(arm, rate=1e12)
    with pytest.raises(ValueError, match=r"gives more than 100000000 samples"):
        dynreg.excite(arm, base_frequency=1e-300)
    with pytest.raises(TypeError, match="argument 'duration' must be a real number, got str"):
        dynreg.excite(arm, duration="8")
    with pytest.raises(ValueError, match=r"^method must be slsqp \(gradient-based, the default\) or cobyla \(derivative-free\), got 'bfgs'$"):
        dynreg.excite(arm, method="bfgs")
    # A robot file without limits: the CLI's message, at the joint.
    with pytest.raises(dynreg.RobotFileError, match=r"smart3\.yaml:\d+:\d+: joint 1 needs limits for dynreg excite"):
        dynreg.excite(dynreg.load(SOURCE_DIR / "robots" / "smart3.yaml"))
    # An unwritable output: OSError, after the computation.
    (scratch / "dir.csv").mkdir()
    with pytest.raises(OSError):
        dynreg.excite(arm, output=scratch / "dir.csv", **SMALL)


def test_an_identification_that_cannot_write_leaves_nothing(arm, chain, scratch):
    (scratch / "result.png").mkdir()  # a directory where the plot goes
    with pytest.raises(OSError):
        dynreg.identify(arm, chain[1], output=scratch / "result.json")
    assert os.listdir(scratch) == ["result.png"]
    with pytest.raises(ValueError, match="would overwrite"):
        dynreg.identify(arm, chain[1], output=scratch / "r.json", robot_out=ROBOT)


def test_outputs_go_into_folders_made_for_them_as_the_cli_makes_them(arm, chain, scratch):
    """identify(output=a/b/result.json, plot=plots/fit.png) makes both folders; a plot that cannot
    be written (a folder in its place) leaves no folder made for the call."""
    dynreg.identify(arm, chain[1], output=scratch / "a" / "b" / "result.json", plot=scratch / "plots" / "fit.png")
    assert sorted(os.listdir(scratch / "a" / "b")) == ["result.json", "result.yaml"]
    assert os.listdir(scratch / "plots") == ["fit.png"]
    (scratch / "blocked").mkdir()
    (scratch / "blocked" / "fit.png").mkdir()
    with pytest.raises(OSError):
        dynreg.identify(arm, chain[1], output=scratch / "c" / "d" / "result.json", plot=scratch / "blocked" / "fit.png")
    assert not (scratch / "c").exists()


def test_the_stub_defaults_are_the_bindings():
    """The stubs' defaults against each function's docstring signature (printed from the C++
    settings structs, where every default of the CLI is defined)."""
    stub = ast.parse((Path(dynreg.__file__).parent / "_dynreg.pyi").read_text())
    for name in ["excite", "simulate", "identify", "identify_payload"]:
        node = next(n for n in stub.body if isinstance(n, ast.FunctionDef) and n.name == name)
        args = node.args
        stub_defaults = {a.arg: ast.literal_eval(d) for a, d in zip(args.kwonlyargs, args.kw_defaults) if d is not None}
        stub_defaults.update({a.arg: ast.literal_eval(d) for a, d in zip(args.args[::-1], args.defaults[::-1])})
        sig = getattr(dynreg, name).__doc__.splitlines()[0]
        call = ast.parse(sig.split(" -> ")[0].replace("*, ", ""), mode="eval").body
        doc_defaults = {kw.arg: ast.literal_eval(kw.value) for kw in call.keywords}
        assert stub_defaults == doc_defaults, name


def test_the_robot_file_is_read_once_at_load(arm, chain, scratch, monkeypatch):
    """excite/identify use the description the library was generated from: editing the file or
    changing directory after load() changes nothing (a relative path given as bytes)."""
    (scratch / "arm.yaml").write_bytes(ROBOT.read_bytes())
    (scratch / "out").mkdir()
    monkeypatch.chdir(scratch)
    mine = dynreg.load(b"arm.yaml")
    assert mine.file == "arm.yaml" and mine.chain is None
    (scratch / "arm.yaml").write_text((SOURCE_DIR / "robots" / "scara.yaml").read_text())  # another robot now
    monkeypatch.chdir(SOURCE_DIR)
    r = dynreg.identify(mine, chain[1], output=scratch / "out" / "result.json")
    np.testing.assert_array_equal(r["base_parameters"], dynreg.identify(arm, chain[1])["base_parameters"])
    identified = (scratch / "out" / "result.yaml").read_text()
    assert "name: smart3" in identified and identified.count("inertial:") == 3
    traj = dynreg.excite(mine, output=os.fsencode(scratch / "traj.csv"), **SMALL)
    assert (scratch / "traj.csv").exists() and traj["q"].shape == (4001, 3)


def test_a_urdf_robot_identifies_into_a_robot_file(arm, chain, scratch, monkeypatch):
    """identify(output=) on a URDF writes the robot file `dynreg convert` would, with the estimate."""
    from test_api import TREE

    monkeypatch.chdir(scratch)
    Path("tree.urdf").write_text(TREE)
    two = dynreg.load("tree.urdf", tip="link2")
    assert two.chain == ("base", "link2") == tuple(dynreg.info("tree.urdf", tip="link2")["chain"])
    with pytest.raises(dynreg.RobotFileError, match="URDF has no acceleration limit: convert it to a robot file"):
        dynreg.excite(two)
    rng = np.random.default_rng(1)
    t = np.arange(3000) / 500
    q = np.stack([0.8 * np.sin(1.3 * t + 0.1 * j) * np.cos(0.4 * (j + 1) * t) for j in range(2)], axis=1)
    qd = np.gradient(q, t, axis=0)
    qdd = np.gradient(qd, t, axis=0)
    pi = two.base_parameters(two.nominal_standard_parameters())
    tau = two.inverse_dynamics(q, qd, qdd, pi) + rng.normal(0, 1e-3, q.shape)
    r = dynreg.identify(two, {"t": t, "q": q, "qd": qd, "qdd": qdd, "tau": tau}, output="result.json")
    again = dynreg.load("result.yaml")
    assert again.dof == 2 and again.base_parameter_names == two.base_parameter_names
    np.testing.assert_allclose(again.nominal_standard_parameters(), r["consistent_standard_parameters"], rtol=1e-9, atol=1e-12)


def test_the_warning_points_at_the_callers_line(monkeypatch):
    monkeypatch.chdir(BAD_LOGS)
    arm = dynreg.load("arm.yaml")
    with pytest.warns(dynreg.IdentificationWarning) as caught:
        dynreg.identify(arm, "10-poorly-excited.csv"); line = __import__("inspect").currentframe().f_lineno  # noqa: E702
    assert caught[0].filename == __file__ and caught[0].lineno == line


def test_motor_currents_in_arrays_are_torques_through_the_drive_data(monkeypatch):
    """With drive data in the robot file, 'i' (motor currents) stands for 'tau', as i1..in in a CSV:
    tests/bad-logs/arm.yaml has gear ratio 50 and torque constant 0.1 N m/A on both joints."""
    monkeypatch.chdir(BAD_LOGS)
    arm = dynreg.load("arm.yaml")
    traj = dynreg.excite(arm, **SMALL)
    log = dynreg.simulate(arm, traj, torque_noise=0.01)
    by_torque = dynreg.identify(arm, log)
    by_current = dynreg.identify(arm, {"t": log["t"], "q": log["q"], "i": log["tau"] / (50 * 0.1)})
    np.testing.assert_allclose(by_current["base_parameters"], by_torque["base_parameters"], rtol=1e-9, atol=1e-12)


def payload_parameters(m, c, inertia, o):
    """The ten parameters (m, m r, inertia about the reference point o; r = c - o) of a body with
    its COM at c and inertia tensor elements [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about it."""
    r = np.asarray(c) - np.asarray(o)
    xx, yy, zz, xy, xz, yz = inertia
    return np.array([m, *(m * r),
                     xx + m * (r[1] ** 2 + r[2] ** 2), xy - m * r[0] * r[1], xz - m * r[0] * r[2],
                     yy + m * (r[0] ** 2 + r[2] ** 2), yz - m * r[1] * r[2], zz + m * (r[0] ** 2 + r[1] ** 2)])


def test_a_simulated_payload_is_recovered_within_three_sigma(arm):
    """The identification run again by the arm holding a payload (its ten parameters added to the
    last link's, simulate(pi=...)): identify_payload with the unloaded run gives them back within
    3 sigma, with the CLI's keys; a known mass is kept as given. At 1 kHz: at 500 Hz the
    estimate of Ixx is 3.1 sigma off (the differentiated accelerations' bias, not noise)."""
    traj = dynreg.excite(arm, **{**SMALL, "rate": 1000})
    log = dynreg.simulate(arm, traj, torque_noise=0.2)
    m, c, inertia = 8.0, [0.10, 0.05, -0.02], [0.05, 0.06, 0.04, 0.005, -0.003, 0.002]
    # examples/identify/smart3.yaml: reference point frame 2's origin, at -a3 = -0.80 along x3.
    phi = payload_parameters(m, c, inertia, [-0.80, 0.0, 0.0])
    theta = np.array(arm.nominal_standard_parameters())
    theta[20:30] += phi
    loaded = dynreg.simulate(arm, traj, pi=arm.base_parameters(theta), torque_noise=0.2, seed=5)
    r = dynreg.identify_payload(arm, loaded, log)
    for key in ["mass", "com", "inertia", "std_dev", "rms_loaded_without_payload", "rms_loaded_with_payload", "consistent"]:
        assert key in r, key
    assert set(r["inertia"]) == {"xx", "yy", "zz", "xy", "xz", "yz"}
    assert r["parameter_names"] == ["m", "mx", "my", "mz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"]
    assert r["unidentifiable"] == []
    sd = np.array(r["std_dev"])
    assert np.all(np.abs(np.array(r["parameters"]) - phi) < 3 * sd)
    assert abs(r["mass"] - m) < 3 * r["mass_std_dev"]
    assert np.all(np.abs(np.array(r["com"]) - c) < 3 * np.array(r["com_std_dev"]))
    assert np.all(np.array(r["rms_loaded_with_payload"]) < 0.3)
    # Drive gains from the pair, the logs as motor currents of gains g, read with gains 1.1 g.
    g = np.array([50.0, 80.0, 40.0])
    currents = lambda lg: {"t": lg["t"], "q": lg["q"], "i": lg["tau"] / g}
    r = dynreg.identify(arm, currents(log), loaded=currents(loaded), payload_mass=m, drive_gains=1.1 * g)
    assert np.all(np.abs(np.array(r["drive_gains"]) - g) < 3 * np.array(r["drive_gains_std_dev"]))
    assert r["drive_gain_calibration"]["payload_mass"] == m
    with pytest.raises(ValueError):
        dynreg.identify(arm, log, loaded=loaded)
    fixed = dynreg.identify_payload(arm, loaded, log, mass=m)
    assert fixed["mass"] == m and fixed["mass_fixed"] is True and fixed["std_dev"][0] == 0
    with pytest.raises(ValueError):
        dynreg.identify_payload(arm, loaded, log, mass=-1)


def _observed_log(arm, phase, pulse=0.0, seed=0):
    """A jittered log of arrays from the generated inverse dynamics (tested against the oracle),
    minus an external torque pulse on joint 2 from 1.0 s to 1.3 s: B qdd + ... = tau + tau_ext."""
    rng = np.random.default_rng(seed)
    t = np.round(np.arange(0, 3.0, 0.004) + rng.uniform(-0.0015, 0.0015, 750) * (np.arange(750) > 0), 3)
    w = 1.2 + 0.5 * np.arange(arm.dof)
    q = -0.5 + 0.4 * np.arange(arm.dof) + 0.3 * np.sin(np.outer(t, w) + phase)
    qd = 0.3 * w * np.cos(np.outer(t, w) + phase)
    qdd = -0.3 * w * w * np.sin(np.outer(t, w) + phase)
    pi = arm.base_parameters(arm.nominal_standard_parameters())
    tau = arm.inverse_dynamics(q, qd, qdd, np.tile(pi, (len(t), 1))) + rng.normal(0, 0.2, (len(t), arm.dof))
    tau[(t >= 1.0) & (t < 1.3), 1] -= pulse
    return {"t": t, "q": q, "qd": qd, "tau": tau}


def test_observe_detects_a_pulse_and_returns_the_cli_keys(arm, scratch):
    free = [_observed_log(arm, 0.0, seed=1), _observed_log(arm, 1.0, seed=2)]
    pushed = _observed_log(arm, 0.5, pulse=40.0, seed=3)
    res = dynreg.observe(arm, pushed, calibrate=free, gain=30, output=scratch / "residual.csv")
    assert res["r"].shape == (750, arm.dof) and res["t"].shape == (750,) and res["collision"].shape == (750,)
    assert len(res["detections"]) == 1, res["detections"]
    d = res["detections"][0]
    assert 1.0 <= d["start"] < 1.1 and 1.25 < d["end"] < 1.5 and 2 in d["joints"]
    assert not res["collision"][res["t"] < 1.0].any()
    # The same keys as the file, and the residual as the CSV holds it.
    on_disk = json.loads((scratch / "residual.json").read_text())
    assert set(res) - {"t", "r", "collision"} == set(on_disk)
    csv = np.loadtxt(scratch / "residual.csv", delimiter=",", skiprows=1)
    np.testing.assert_allclose(csv[:, 1:-1], res["r"], rtol=1e-8, atol=1e-8)
    with pytest.raises(ValueError, match="gain: 2 values for 3 joints"):
        dynreg.observe(arm, pushed, gain=[1.0, 2.0])
    with pytest.raises(dynreg.DataError, match="> 1"):
        dynreg.observe(arm, pushed, gain=400)
