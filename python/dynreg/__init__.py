"""dynreg from Python: generate, load and evaluate any robot with NumPy, in batches.

    import dynreg, numpy as np
    arm = dynreg.load("robots/puma560.yaml")   # generates, compiles (cached by SHA-256), loads
    Y = arm.regressor_id(q, qd, qdd)           # (n, p); or (B, n) inputs -> (B, n, p)
    W = arm.stacked_regressor_id(Q, QD, QDD)   # (B*n, p) for least squares
    tau = arm.inverse_dynamics(q, qd, qdd, pi)
    pi = arm.base_parameters(theta)

    traj = dynreg.excite(arm)                  # identification, as `dynreg excite|simulate|identify`
    log = dynreg.simulate(arm, traj, torque_noise=0.1)
    result = dynreg.identify(arm, log)         # result.json's content, vectors as arrays
    payload = dynreg.identify_payload(arm, loaded_log, unloaded_log)  # payload.json's content
    res = dynreg.observe(arm, log, calibrate=[free1, free2])  # the momentum observer: r, detections

Every function of the generated C ABI is a method of Robot; see help(dynreg.Robot).
"""
from ._dynreg import (
    DataError,
    Error,
    IdentificationWarning,
    LoadError,
    Robot,
    RobotFileError,
    RobotFileWarning,
    __version__,
    default_cache_dir,
    excite,
    generate,
    identify,
    identify_payload,
    info,
    load,
    observe,
    simulate,
)

__all__ = [
    "DataError",
    "Error",
    "IdentificationWarning",
    "LoadError",
    "Robot",
    "RobotFileError",
    "RobotFileWarning",
    "__version__",
    "default_cache_dir",
    "excite",
    "generate",
    "identify",
    "identify_payload",
    "info",
    "load",
    "observe",
    "simulate",
]
