"""The Python API itself: shapes of single and batched calls, the batch rules, argument errors,
robot-file errors with the CLI's messages, info() against `dynreg info`, generate() against the
checked-in generated code, and the type stubs and docstrings of every name."""
import ast
import os
import re
import subprocess
import threading
import warnings
from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest

import dynreg
from conftest import SOURCE_DIR, load_shipped
from test_robots import ABI

ROBOTS = SOURCE_DIR / "robots"
BAD = SOURCE_DIR / "tests" / "bad-robots"


@pytest.fixture(scope="module")
def puma():
    return load_shipped("puma560")


def args_for(arm, names, batch=None, seed=0):
    """Random arguments of the right lengths: (len,) or (batch, len)."""
    rng = np.random.default_rng(seed)
    length = {"q": arm.dof, "qd": arm.dof, "qdd": arm.dof, "sigma": arm.dof, "sigmad": arm.dof, "v": arm.dof,
              "pi": arm.num_base_parameters, "theta": arm.num_standard_parameters}
    shape = lambda a: (length[a],) if batch is None else (batch, length[a])  # noqa: E731
    return [rng.uniform(-1, 1, shape(a)) for a in names]


def output_shape(arm, fn):
    n, p, N = arm.dof, arm.num_base_parameters, arm.num_standard_parameters
    return {"regressor": (n, p), "regressor_id": (n, p), "regressor_std": (n, N), "base_parameters": (p,),
            "inverse_dynamics": (n,), "regressor_times": (n,), "regressor_transpose_times": (p,),
            "mass_matrix": (n, n), "coriolis_matrix": (n, n), "gravity": (n,), "position": (3,),
            "jacobian": (3, n), "jacobian_dot_times": (3,), "geometric_jacobian": (6, n),
            "nominal_standard_parameters": (N,), "coriolis_transpose_times": (n,),
            "forward_dynamics": (n,), "regressor_id_tangent": (n, p), "nonlinear_effects": (n,)}[fn]


def test_the_issue_attributes(puma):
    assert puma.dof == 6 and puma.name == "puma560"
    assert puma.base_parameter_names == [f"pi{k}" for k in range(1, 37)]
    assert puma.standard_parameter_names[:10] == ["m1", "mx1", "my1", "mz1", "Ixx1", "Ixy1", "Ixz1", "Iyy1", "Iyz1", "Izz1"]
    assert len(puma.standard_parameter_names) == puma.num_standard_parameters == 60
    assert "puma560" in repr(puma)


@pytest.mark.parametrize("fn", list(ABI))
def test_single_and_batched_shapes(puma, fn):
    names = ABI[fn]
    f = getattr(puma, fn)
    out = f(*args_for(puma, names))
    assert out.shape == output_shape(puma, fn) and out.dtype == np.float64 and out.flags.c_contiguous
    if not names:
        return
    for B in [1, 4, 0]:
        batched = args_for(puma, names, batch=B)
        out = f(*batched)
        assert out.shape == (B,) + output_shape(puma, fn)
        # Row b of a batch is the single call on row b.
        for b in range(B):
            np.testing.assert_array_equal(out[b], f(*[a[b] for a in batched]))


def test_functions_with_several_outputs_return_a_tuple_and_take_a_tuple_as_out(puma):
    n = puma.dof
    pi = puma.base_parameters(puma.nominal_standard_parameters())
    q, qd, qdd = args_for(puma, ["q", "qd", "qdd"])
    dq, dqd = puma.inverse_dynamics_derivatives(q, qd, qdd, pi)
    assert dq.shape == dqd.shape == (n, n) and dq.flags.c_contiguous
    Q, QD, QDD = args_for(puma, ["q", "qd", "qdd"], batch=3)
    DQ, DQD = puma.inverse_dynamics_derivatives(Q, QD, QDD, pi)
    assert DQ.shape == DQD.shape == (3, n, n)
    for b in range(3):
        one = puma.inverse_dynamics_derivatives(Q[b], QD[b], QDD[b], pi)
        np.testing.assert_array_equal(DQ[b], one[0])
        np.testing.assert_array_equal(DQD[b], one[1])
    # out=: a tuple of arrays, written into and returned.
    a, b = np.empty((3, n, n)), np.empty((3, n, n))
    got = puma.inverse_dynamics_derivatives(Q, QD, QDD, pi, out=(a, b))
    assert got[0] is a and got[1] is b
    np.testing.assert_array_equal(a, DQ)
    with pytest.raises(ValueError, match="^argument 'out' of inverse_dynamics_derivatives must be a tuple of 2 arrays, got ndarray$"):
        puma.inverse_dynamics_derivatives(Q, QD, QDD, pi, out=a)
    with pytest.raises(ValueError, match=r"^argument 'out\[1\]' must be a writable C-contiguous float64 array of shape \(3, 6, 6\)"):
        puma.inverse_dynamics_derivatives(Q, QD, QDD, pi, out=(a, np.empty((3, n))))
    # With a status: (qdd, dqdd_dq, dqdd_dqd, dqdd_dtau, status).
    tau = puma.inverse_dynamics(Q, QD, QDD, pi)
    qdd_back, A, Ad, At, status = puma.forward_dynamics_derivatives(Q, QD, tau, pi)
    assert (status == 0).all() and status.shape == (3,)
    assert A.shape == Ad.shape == At.shape == (3, n, n)
    np.testing.assert_allclose(qdd_back, QDD, rtol=1e-9, atol=1e-9)
    *_, s = puma.forward_dynamics_derivatives(Q[0], QD[0], tau[0], pi)
    assert isinstance(s, int) and s == 0


def test_a_single_vector_next_to_batches_is_shared_by_every_row(puma):
    Q, QD, QDD = args_for(puma, ["q", "qd", "qdd"], batch=5)
    (pi,) = args_for(puma, ["pi"])
    tau = puma.inverse_dynamics(Q, QD, QDD, pi)
    assert tau.shape == (5, 6)
    for b in range(5):
        np.testing.assert_array_equal(tau[b], puma.inverse_dynamics(Q[b], QD[b], QDD[b], pi))
    np.testing.assert_array_equal(puma.regressor_id(Q, QD[0], QDD[0])[3], puma.regressor_id(Q[3], QD[0], QDD[0]))


def test_stacked_regressor_id_is_the_batch_stacked_for_least_squares(puma):
    Q, QD, QDD = args_for(puma, ["q", "qd", "qdd"], batch=50)
    W = puma.stacked_regressor_id(Q, QD, QDD)
    assert W.shape == (50 * 6, 36)
    np.testing.assert_array_equal(W, np.vstack(list(puma.regressor_id(Q, QD, QDD))))
    pi = puma.base_parameters(puma.nominal_standard_parameters())
    tau = puma.inverse_dynamics(Q, QD, QDD, pi)
    pi_hat = np.linalg.lstsq(W, tau.reshape(-1), rcond=None)[0]
    assert np.abs(pi_hat - pi).max() < 1e-9 * max(1.0, np.abs(pi).max())
    assert puma.stacked_regressor_id(Q[0], QD[0], QDD[0]).shape == (6, 36)


def test_any_real_array_like_is_accepted(puma):
    q, qd, qdd = args_for(puma, ["q", "qd", "qdd"], batch=3)
    ref = puma.regressor_id(q, qd, qdd)
    np.testing.assert_array_equal(puma.regressor_id(q.tolist(), qd.tolist(), qdd.tolist()), ref)  # lists
    np.testing.assert_array_equal(puma.regressor_id(np.asfortranarray(q), qd, qdd), ref)  # not C-contiguous
    big = np.zeros((3, 12))
    big[:, ::2] = q
    np.testing.assert_array_equal(puma.regressor_id(big[:, ::2], qd, qdd), ref)  # strided
    np.testing.assert_array_equal(puma.regressor_id(np.zeros(6, dtype=np.int64), np.zeros(6), np.zeros(6)),
                                  puma.regressor_id(np.zeros(6), np.zeros(6), np.zeros(6)))  # integers


@pytest.mark.parametrize(
    "bad, message",
    [
        (np.zeros(5), r"argument 'q' must have shape \(6,\) or \(B, 6\), got \(5,\)"),
        (np.zeros((2, 5)), r"argument 'q' must have shape \(6,\) or \(B, 6\), got \(2, 5\)"),
        (np.zeros((2, 3, 6)), r"argument 'q' must have shape \(6,\) or \(B, 6\), got \(2, 3, 6\)"),
        (np.float64(1.0), r"argument 'q' must have shape \(6,\) or \(B, 6\), got \(\)"),
        (np.zeros(6, dtype=complex), r"argument 'q' must be a real \(float64\) array of shape \(6,\) or \(B, 6\), got dtype complex128"),
        (np.zeros(6, dtype=bool), r"argument 'q' .*got dtype bool"),
        (["a"] * 6, r"argument 'q' .*got dtype <U1"),
        (None, r"argument 'q' .*got dtype object"),
    ],
)
def test_wrong_shapes_and_dtypes_raise_value_error_naming_the_argument(puma, bad, message):
    z = np.zeros(6)
    with pytest.raises(ValueError, match=message):
        puma.regressor_id(bad, z, z)


def test_other_arguments_are_named_too(puma):
    z = np.zeros(6)
    with pytest.raises(ValueError, match=r"argument 'pi' must have shape \(36,\) or \(B, 36\), got \(6,\)"):
        puma.inverse_dynamics(z, z, z, z)
    with pytest.raises(ValueError, match=r"argument 'theta' must have shape \(60,\)"):
        puma.base_parameters(np.zeros(36))
    with pytest.raises(ValueError, match=r"argument 'qdd' has 4 rows but 'q' has 3"):
        puma.regressor_id(np.zeros((3, 6)), z, np.zeros((4, 6)))
    with pytest.raises(TypeError):
        puma.regressor_id(z, z)  # missing argument
    np.testing.assert_array_equal(puma.regressor_id(q=z, qd=z, qdd=z), puma.regressor_id(z, z, z))  # keywords


def bad_robot_cases():
    """tests/bad-robots/NN-*.yaml whose command is the default `generate` (no .args file)."""
    return sorted(p.name for p in BAD.glob("*.yaml") if not p.with_suffix(".args").exists())


def test_bad_robot_files_raise_the_cli_message(scratch, monkeypatch):
    monkeypatch.chdir(BAD)  # the messages name the file as given, like the CLI run in that folder
    cases = bad_robot_cases()
    assert len(cases) > 70
    for name in cases:
        expected = (BAD / name).with_suffix(".expected").read_text().strip()
        with pytest.raises(dynreg.RobotFileError) as e:
            dynreg.load(name, cache_dir=scratch)
        assert str(e.value) == expected, name
        assert isinstance(e.value, dynreg.Error)
    assert list(scratch.iterdir()) == []  # nothing was cached
    for name in cases[:5]:  # info and generate say the same
        expected = (BAD / name).with_suffix(".expected").read_text().strip()
        with pytest.raises(dynreg.RobotFileError, match=re.escape(expected)):
            dynreg.info(name)
        with pytest.raises(dynreg.RobotFileError, match=re.escape(expected)):
            dynreg.generate(name, scratch / "out")
        assert not (scratch / "out").exists()


def test_missing_and_unreadable_robot_files(monkeypatch, scratch):
    monkeypatch.chdir(BAD)
    with pytest.raises(dynreg.RobotFileError, match="^no-such-robot.yaml: cannot open robot file: No such file or directory$"):
        dynreg.load("no-such-robot.yaml", cache_dir=scratch)
    with pytest.raises(dynreg.RobotFileError, match="^" + re.escape((BAD / "77-robot-file-is-a-directory.expected").read_text().strip().split(":")[0])):
        dynreg.load(".", cache_dir=scratch)


def test_info_is_what_dynreg_info_prints():
    info = dynreg.info(ROBOTS / "puma560.yaml")
    assert (info["name"], info["dof"], info["num_standard_parameters"], info["num_base_parameters"]) == ("puma560", 6, 60, 36)
    assert info["declared"] is False and info["decision"] == "modular"
    P = info["P"]
    assert len(P) == 36 and all(len(row) == 60 for row in P)
    assert all(isinstance(e, Fraction) for row in P for e in row)
    assert info["P_float"].shape == (36, 60)
    assert set(info["operation_counts"]) >= set(ABI)
    exe = os.environ.get("DYNREG_EXE")
    if not exe:
        pytest.skip("DYNREG_EXE not set (run through ctest)")
    out = subprocess.run([exe, "info", str(ROBOTS / "puma560.yaml")], check=True, capture_output=True, text=True).stdout
    printed = dict(re.findall(r"^\s+(pi\d+) = (.*)$", out, re.M))
    assert printed == dict(zip(info["base_parameter_names"], info["base_parameter_definitions"]))
    for fn, ops in info["operation_counts"].items():
        a, b = ops["before"], ops["after"]
        line = f"  {fn:<28} {a['mul']:>7} {a['add']:>7} {a['calls']:>6} ->{b['mul']:>7} {b['add']:>7} {b['calls']:>6}"
        assert line in out.splitlines(), fn
    # Each definition is row i of P written out: the text and the matrix agree.
    names = info["standard_parameter_names"]
    for row, text in zip(P, info["base_parameter_definitions"]):
        terms = [n for n, e in zip(names, row) if e != 0]
        assert [t for t in re.findall(r"[A-Za-z]+\d+", text)] == terms


@pytest.mark.parametrize("robot", ["robots/ur5.urdf", "robots/scara.yaml", "examples/identify/smart3.yaml"])
def test_info_limits_snaps_and_functions_not_emitted_are_what_dynreg_info_prints(robot):
    info = dynreg.info(SOURCE_DIR / robot)
    exe = os.environ.get("DYNREG_EXE")
    if not exe:
        pytest.skip("DYNREG_EXE not set (run through ctest)")
    out = subprocess.run([exe, "info", str(SOURCE_DIR / robot)], check=True, capture_output=True, text=True).stdout
    printed = dict(re.findall(r"^not emitted: \w+?_(task_\w+) \((.*)\)$", out, re.M))
    assert printed == info["not_emitted"]
    lines = out.splitlines()
    assert len(info["joint_limits"]) == info["dof"]
    for j, lim in enumerate(info["joint_limits"]):
        if all(lim[k] is None for k in ["position", "velocity", "acceleration", "effort"]):
            assert not any(re.match(rf"^\s+{j + 1} {re.escape(lim['name'])}:", x) for x in lines)
            continue
        shortest = lambda x: repr(x)[:-2] if repr(x).endswith(".0") else repr(x)  # noqa: E731  (as fmt's {})
        text = ""
        if lim["position"] is not None:
            text += "  position [{}, {}]".format(*map(shortest, lim["position"]))
        for k in ["velocity", "acceleration", "effort"]:
            if lim[k] is not None:
                text += f"  {k} {shortest(lim[k])}"
        assert f"  {j + 1:>2} {lim['name']}:{text}" in lines, j
    for snap in info["snaps"]:
        assert f"  {snap}" in lines
    assert (info["chain"] is None) == ("chain: " not in out)


def test_info_of_a_declared_set_and_of_an_irrational_robot(scratch):
    smart3 = dynreg.info(ROBOTS / "smart3.yaml")
    assert smart3["declared"] is True and smart3["base_parameter_names"][0] == "pi1"
    assert "m1" in smart3["unidentifiable"]
    # alpha = pi/3 puts sqrt(3) into P: such entries are exact expressions (str), decided exactly.
    robot = scratch / "slanted.yaml"
    row = "{type: revolute, a: 0.2, alpha: pi/3, d: 0.1, theta: %s}"
    robot.write_text("name: slanted\njoints:\n  - " + row % "0" + "\n  - " + row % "0.25" + "\n")
    slanted = dynreg.info(robot)
    assert slanted["decision"] == "rational"
    assert any(isinstance(e, str) and "sqrt(3)" in e for row in slanted["P"] for e in row)
    for row, frow in zip(slanted["P"], slanted["P_float"]):
        for e, f in zip(row, frow):
            value = float(e) if isinstance(e, Fraction) else eval(e.replace("^", "**").replace("sqrt(3)", "3**0.5"))
            assert value == pytest.approx(f, rel=1e-12, abs=1e-15), e


@pytest.mark.parametrize("robot", ["smart3", "scara"])
def test_generate_writes_the_checked_in_code(robot, scratch):
    written = dynreg.generate(ROBOTS / f"{robot}.yaml", scratch / "out")
    assert sorted(Path(p).name for p in written) == sorted([f"{robot}.h", f"{robot}.cpp", f"{robot}.hpp"])
    for p in written:
        assert Path(p).read_bytes() == (SOURCE_DIR / "generated" / robot / Path(p).name).read_bytes()


def test_load_and_generate_warn_what_the_cli_warns(scratch):
    """The Puma 560's file has two inertias that break the triangle inequality: the CLI prints
    both as warnings; load() and generate() warn them as RobotFileWarning, info() lists them."""
    expected = dynreg.info(ROBOTS / "puma560.yaml")["warnings"]
    assert len(expected) == 2 and all(": warning: " in w for w in expected)
    for call in (lambda: dynreg.load(ROBOTS / "puma560.yaml"), lambda: dynreg.generate(ROBOTS / "puma560.yaml", scratch / "out")):
        with pytest.warns(dynreg.RobotFileWarning) as caught:
            call()
        assert [str(w.message) for w in caught if w.category is dynreg.RobotFileWarning] == expected
    with warnings.catch_warnings():
        warnings.simplefilter("error", dynreg.RobotFileWarning)
        dynreg.load(ROBOTS / "smart3.yaml")  # a file without warnings warns nothing


def test_generate_into_a_file_raises_os_error(scratch):
    target = scratch / "a-file"
    target.write_text("x")
    with pytest.raises(OSError, match="output path exists and is not a directory"):
        dynreg.generate(ROBOTS / "smart3.yaml", target)
    assert target.read_text() == "x"


def test_threads_evaluate_at_once(puma):
    """The batch loop runs without the GIL: threads may evaluate concurrently, results unchanged."""
    Q, QD, QDD = args_for(puma, ["q", "qd", "qdd"], batch=2000)
    ref = puma.regressor_id(Q, QD, QDD)
    results = [None] * 4

    def work(k):
        results[k] = puma.regressor_id(Q, QD, QDD)

    threads = [threading.Thread(target=work, args=(k,)) for k in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        np.testing.assert_array_equal(r, ref)


# --- stubs and docstrings --------------------------------------------------------------------

STUB = Path(dynreg.__file__).parent / "_dynreg.pyi"


def stub_names():
    tree = ast.parse(STUB.read_text())
    top, robot = set(), set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            top.add(node.name)
        if isinstance(node, ast.ClassDef) and node.name == "Robot":
            robot = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        if isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
    return top, robot


def test_the_stubs_list_every_name_and_method():
    top, robot = stub_names()
    public = {n for n in dynreg.__all__}
    assert public <= top
    members = {m for m in dir(dynreg.Robot) if not m.startswith("_")}
    assert members == robot


def test_every_function_has_a_docstring_starting_with_its_signature():
    for name in dynreg.__all__:
        obj = getattr(dynreg, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 20, name
    for name in ["load", "info", "generate", "default_cache_dir", "excite", "simulate", "identify"]:
        assert getattr(dynreg, name).__doc__.startswith(name + "("), name
    for m in dir(dynreg.Robot):
        if m.startswith("_"):
            continue
        doc = getattr(dynreg.Robot, m).__doc__
        assert doc and len(doc) > 20, m
        if callable(getattr(dynreg.Robot, m)):
            assert doc.startswith(m + "(self"), m
            assert "(B, " in doc, m
    assert dynreg.__doc__ and "load" in dynreg.__doc__


def test_out_writes_into_the_given_array(puma):
    Q, QD, QDD = args_for(puma, ["q", "qd", "qdd"], batch=7)
    Y = np.full((7, 6, 36), np.nan)
    assert puma.regressor_id(Q, QD, QDD, out=Y) is Y
    np.testing.assert_array_equal(Y, puma.regressor_id(Q, QD, QDD))
    x = np.empty(3)
    assert puma.position(Q[0], out=x) is x
    np.testing.assert_array_equal(x, puma.position(Q[0]))
    for bad, got in [(np.empty((7, 6, 35)), r"got float64 \(7, 6, 35\)"), (np.empty((6, 36)), r"got float64 \(6, 36\)"),
                     (np.empty((7, 6, 36), dtype=np.float32), "got float32"),
                     (np.empty((7, 36, 6)).transpose(0, 2, 1), r"got float64 \(7, 6, 36\), not C-contiguous"),
                     ([0.0] * 3, "got list")]:
        with pytest.raises(ValueError, match=r"argument 'out' must be a writable C-contiguous float64 array of shape \(7, 6, 36\), " + got):
            puma.regressor_id(Q, QD, QDD, out=bad)
    frozen = np.empty((7, 6, 36))
    frozen.flags.writeable = False
    with pytest.raises(ValueError, match=r"argument 'out' .* got float64 \(7, 6, 36\), read-only$"):
        puma.regressor_id(Q, QD, QDD, out=frozen)


def test_a_urdf_robot_loads_and_equals_its_dh_file():
    """dynreg.load() takes URDF too; robots/puma560.urdf is the Puma 560 of robots/puma560.yaml."""
    urdf = dynreg.load(ROBOTS / "puma560.urdf")
    dh = load_shipped("puma560")
    assert urdf.dof == 6
    Q, QD, QDD = args_for(dh, ["q", "qd", "qdd"], batch=20, seed=3)
    tau_urdf = urdf.inverse_dynamics(Q, QD, QDD, urdf.base_parameters(urdf.nominal_standard_parameters()))
    tau_dh = dh.inverse_dynamics(Q, QD, QDD, dh.base_parameters(dh.nominal_standard_parameters()))
    np.testing.assert_allclose(tau_urdf, tau_dh, rtol=1e-9, atol=1e-9 * np.abs(tau_dh).max())


TREE = """<robot name="tree">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
  <link name="link1"><inertial><origin xyz="0.1 0 0"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.5 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
  <link name="link2"><inertial><origin xyz="0.2 0 0"/><mass value="1"/>
    <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.006"/></inertial></link>
  <joint name="jf" type="revolute"><parent link="link1"/><child link="finger"/><origin xyz="0 0.2 0"/>
    <axis xyz="1 0 0"/><limit lower="-1" upper="1" velocity="2" effort="10"/></joint>
  <link name="finger"><inertial><origin xyz="0 0.05 0"/><mass value="0.5"/>
    <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
</robot>
"""


def test_a_chain_of_a_urdf_tree_is_picked_with_base_and_tip(scratch, monkeypatch):
    """load/info/generate(base=, tip=) are the CLI's --base/--tip: the same messages, the same code,
    one cache entry per chain."""
    monkeypatch.chdir(scratch)
    Path("tree.urdf").write_text(TREE)
    with pytest.raises(dynreg.RobotFileError) as e:
        dynreg.load("tree.urdf", cache_dir=scratch / "cache")
    assert str(e.value) == "tree.urdf:2: several chains start at link 'base' (their last links: 'link2', 'finger'); pick one with --tip LINK"
    arm = dynreg.load("tree.urdf", tip="link2", cache_dir=scratch / "cache")
    finger = dynreg.load("tree.urdf", tip="finger", cache_dir=scratch / "cache")
    assert arm.chain == ("base", "link2") and dynreg.load(ROBOTS / "puma560.yaml").chain is None
    assert arm.library_path != finger.library_path and len(os.listdir(scratch / "cache")) == 2
    assert dynreg.load("tree.urdf", tip="link2", cache_dir=scratch / "cache").compiled_now is False
    info = dynreg.info("tree.urdf", tip="link2")
    assert info["chain"] == ("base", "link2") and [j["name"] for j in info["joint_limits"]] == ["j1", "j2"]
    assert info["base_parameter_names"] == arm.base_parameter_names
    # Each chain merges the other branch into link1: the finger (0.5 kg) or link2 (1 kg).
    assert arm.nominal_standard_parameters()[0] == pytest.approx(2.5)
    assert finger.nominal_standard_parameters()[0] == pytest.approx(3.0)
    # The same code as `dynreg generate --tip link2`.
    written = dynreg.generate("tree.urdf", scratch / "py", tip="link2")
    exe = os.environ.get("DYNREG_EXE")
    if exe:
        subprocess.run([exe, "generate", "tree.urdf", "-o", str(scratch / "cli"), "--tip", "link2"], check=True, capture_output=True)
        for f in written:
            assert Path(f).read_bytes() == (scratch / "cli" / Path(f).name).read_bytes()
    with pytest.raises(dynreg.RobotFileError, match="a robot file is one chain already"):
        dynreg.load(ROBOTS / "puma560.yaml", tip="link6")
