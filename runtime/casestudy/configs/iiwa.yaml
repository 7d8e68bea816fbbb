# The paper's task on a redundant 7-DOF arm (issue 11): the KUKA LWR/iiwa (robots/iiwa.yaml) presses
# on a compliant wall with a tool of fixed orientation and slides up it, carrying an unknown
# payload on its last link; cases (a), (b), (c). m = 6 < n = 7: sigma from the generalized
# inverse J+ plus a null-space term keeping the initial posture (runtime/control/redundancy.hpp).
# The task point x is the origin of frame 7 (the flange, d7 = 0.126 m). Keys not written here
# take their defaults from runtime/casestudy/case_config.hpp. Choices: docs/casestudy.md.
robot: iiwa
task: position_orientation
# IK seed: shoulder and elbow bent, wrist bent (away from the singular stretched arm).
initial_branch: [0.0, -0.6, 0.0, 1.4, 0.0, -0.9, 0.0]

gains:
  kD_orientation: 0.2       # [N m s/rad]

# posture (n > m): the defaults of case_config.hpp, k_P = 5 /s towards the initial configuration,
# null-space damping k_N = 20 /s (inertia weighted).

plane:
  normal: [1, 0, 0]
  x0: [0.62, 0, 0]

trajectory:
  start: [0.55, 0.0, 0.42]
  approach: {to: [0.65, 0.0, 0.42], v_max: 0.12, duration: 1.5}
  slide: {to: [0.65, 0.0, 0.45], v_max: 0.1, duration: 0.6, lapse: 0.4}

payload:                    # 3 kg solid cylinder r = 0.05 m, h = 0.15 m, axis z7, centred at x
  mass: 3.0
  com: [0, 0, 0]
  central_moments: [0.0075, 0.0075, 0.00375]
