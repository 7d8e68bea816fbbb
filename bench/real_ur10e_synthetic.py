"""Synthetic stand-ins for the real UR10e logs that bench/real_ur10e.sh reads, for its smoke run
under ctest (a fresh clone has no ../shared): the same eleven file names and the same format (no
header; t, q1..6, qd1..6, actual currents i1..6, target currents, target moments; 31 columns),
and push_pose_1 with two pushes on joint 2 for bench/real_ur10e_observer.sh,
the same faults as the real ones (stamps every 8-12 ms rounded to 1 ms, rest at both ends, the
last newline missing), simulated with robots/ur10e.yaml plus friction, a 2.805 kg payload on the
flange for the loaded run, and the data's drive gains. The figures it gives are the simulation's,
not the arm's: only the real logs' belong in docs.

usage: python3 real_ur10e_synthetic.py OUT_DIR   (needs the dynreg Python package on PYTHONPATH)
"""
import random
import sys
from pathlib import Path

import numpy as np

import dynreg

GAINS = np.array([10.0000, 10.6956, 8.4566, 9.0029, 9.4800, 10.1232])
REPO = Path(__file__).resolve().parent.parent


def payload_parameters(m, c, inertia):
    """(m, m c, inertia about the frame origin) of a body with COM c and tensor elements
    [Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about it (own_frame reference)."""
    c = np.asarray(c)
    xx, yy, zz, xy, xz, yz = inertia
    return np.array([m, *(m * c), xx + m * (c[1] ** 2 + c[2] ** 2), xy - m * c[0] * c[1], xz - m * c[0] * c[2],
                     yy + m * (c[0] ** 2 + c[2] ** 2), yz - m * c[1] * c[2], zz + m * (c[0] ** 2 + c[1] ** 2)])


def write_real_format(path, log, rng, rest_seconds=1.0, final_newline=True):
    """A simulated log (500 Hz) as the controller writes it: rest before and after, samples every
    10 +- 2 ms, stamps rounded to 1 ms and offset, velocities by central differences."""
    t, q, tau = log["t"], log["q"], log["tau"]
    h = t[1] - t[0]
    pad = int(round(rest_seconds / h))
    q = np.vstack([np.repeat(q[:1], pad, 0), q, np.repeat(q[-1:], pad, 0)])
    tau = np.vstack([np.repeat(tau[:1], pad, 0), tau, np.repeat(tau[-1:], pad, 0)])
    t = np.arange(len(q)) * h
    qd = np.gradient(q, h, axis=0)
    rows, k = [], 0
    while k < len(t):
        i = tau[k] / GAINS
        fields = [round(200.0 + t[k], 3), *q[k], *qd[k], *i, *i, *tau[k]]
        rows.append(",".join(f"{x:.4f}" for x in fields))
        k += rng.choice([4, 5, 6])  # 8, 10 or 12 ms at 500 Hz
    Path(path).write_text("\n".join(rows) + ("\n" if final_newline else ""))


def main():
    out = Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    rng = random.Random(11)
    arm = dynreg.load(REPO / "robots" / "ur10e.yaml")
    theta = np.array(arm.nominal_standard_parameters())
    friction = theta[60:].reshape(6, 3)  # fv, fc, fo per joint (robots/ur10e.yaml declares all three)
    friction[:] = [[2.0, 3.0, 0.5]] * 6
    theta[60:] = friction.ravel()
    loaded_theta = theta.copy()
    loaded_theta[50:60] += payload_parameters(2.805, [0.0, 0.0, 0.05], [0.004, 0.004, 0.003, 0, 0, 0])
    pi, pi_loaded = arm.base_parameters(theta), arm.base_parameters(loaded_theta)
    small = dict(harmonics=3, base_frequency=1 / 6, duration=6, evaluations=30, rate=500)
    runs = [dynreg.excite(arm, seed=s, **small) for s in (1, 2)]
    sim = lambda traj, p, seed: dynreg.simulate(arm, traj, pi=p, torque_noise=0.3, seed=seed)
    write_real_format(out / "ur-20_02_10-20sec_7harm.csv", sim(runs[0], pi, 1), rng, final_newline=False)
    write_real_format(out / "ur-20_02_06-20sec_10harm.csv", sim(runs[1], pi, 2), rng)
    write_real_format(out / "ur-20_02_19_14harm50sec.csv", sim(runs[0], pi, 3), rng)
    write_real_format(out / "ur-20_02_19_14harm50secLoad.csv", sim(runs[0], pi_loaded, 4), rng)
    poses = [[-0.5, -2.1, 1.9, -0.1, -0.2, -2.5], [0.3, -1.2, 0.8, -1.0, 1.5, 0.0], [1.0, -0.6, 0.4, 0.5, -1.0, 1.0],
             [-1.2, -1.8, 2.2, 0.8, 0.6, -0.4], [0.1, -1.0, 1.2, -1.6, 0.3, 2.0]]
    for k, q0 in enumerate(poses):
        S = 2500
        hold = {"t": np.arange(S) / 500.0, "q": np.tile(q0, (S, 1)), "qd": np.zeros((S, 6)), "qdd": np.zeros((S, 6))}
        write_real_format(out / f"ur-20_01_17-p{k + 1}.csv", sim(hold, pi, 10 + k), rng, rest_seconds=0.0)
    # push_pose_1: a held pose pushed twice (an external torque of -40 N m on joint 2 for 0.5 s at
    # 2 s and 4 s, which the drive holds against: tau = tau_model - tau_ext).
    S = 3000
    hold = {"t": np.arange(S) / 500.0, "q": np.tile(poses[0], (S, 1)), "qd": np.zeros((S, 6)), "qdd": np.zeros((S, 6))}
    pushed = sim(hold, pi, 20)
    pushed["tau"] = np.array(pushed["tau"])
    for t0 in (2.0, 4.0):
        pushed["tau"][(pushed["t"] >= t0) & (pushed["t"] < t0 + 0.5), 1] += 40.0
    write_real_format(out / "ur-20_01_22-push_pose_1.csv", pushed, rng, rest_seconds=0.0)


if __name__ == "__main__":
    main()
