# Configuration of dynreg-casestudy: the case study of section 6 of the paper.
#   dynreg-casestudy --config examples/casestudy.yaml --out out
# Every key is optional; the values below are the built-in defaults (tests check that they
# agree). Unknown keys are rejected. SI units. Choices the paper does not make are explained in
# docs/casestudy.md.

sampling_time: 0.002        # T_s [s] (paper: 2 ms)
duration: 3.0               # simulated time [s]
substeps: 8                 # RK4 steps per sampling period (halving the step changes f by < 1e-3 N)
max_condition: 100          # cond(J) above this stops the run before J^-1 is formed (2.3-2.5 here)
initial_branch: [0.0, -1.0, 1.8]   # IK seed for x_d(0): elbow up (q2 < 0 raises the elbow)

gains:
  lambda1: 200              # [1/s]   eq. (10)
  lambda2: 0.15             # [1/kg]  eq. (10)
  kD: 400                   # [kg/s]  eq. (33)
  stiffness_estimate: 1.0e5 # k_hat [N/m], used in the check lambda1^2 > 2 lambda2 k_hat (eq. (32))
  allow_unstable_gains: false
  # Gamma of eq. (36) (case (c) only): diag(10, ..., 10, 10/kr3^4), kr3 = 60. A single number
  # means Gamma = number * identity.
  gamma: [10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 7.716049382716049e-07]

plane:                      # the TRUE plane (the controller only knows its orientation)
  normal: [1, 0, 0]
  x0: [0.97, 0, 0]          # [m]; the trajectory below believes it at x = 1.0 m
  stiffness: 1.0e5          # k [N/m]

force_setpoint:
  value: [30, 0, 0]         # f_d after the first sensed contact force [N]
  contact_threshold: 0.0    # a reading with |f| above this is a "non-null" force [N]

trajectory:
  start: [0.9, 0, 0]
  approach: {to: [1.0, 0, 0], v_max: 0.12, duration: 1.5}
  # lapse_from: approach_end (slide at 1.5 + 0.4 = 1.9 s) or force_switch (0.4 s after the
  # first sensed contact force). See docs/casestudy.md.
  slide: {to: [1.0, 0, 0.03], v_max: 0.1, duration: 0.6, lapse: 0.4, lapse_from: approach_end}

payload:                    # part of augmented link 3 (cases (a) true model, (b)/(c) unknown)
  mass: 12.0                # [kg]
  link: 3
  # Centre of mass relative to the origin of frame 2, in frame-3 axes: mounted at the origin of
  # frame 3 (the task point), which is (a3, 0, 0) = (0.80, 0, 0) with the DH table of the paper.
  com: [0.80, 0, 0]
  central_moments: [0.0475, 0.0475, 0.015]   # [kg m^2]; solid cylinder r = 0.05 m, h = 0.2 m, axis z3

monitor:                    # supervision of the measured signals (issue 7)
  enabled: true
  observer_gain: 100        # K_O of the momentum observer [1/s]
  stuck_force: 60           # zero reading while the observer sees more than this along n [N] ...
  stuck_time: 0.02          # ... for this long [s]: force sensor stuck, run stopped
