# The paper's task on a 6-DOF arm (issue 11): the Unimation Puma 560 (robots/puma560.yaml) presses
# on a compliant wall with a tool of fixed orientation and slides up it, carrying an unknown
# payload on its last link; cases (a) known, (b) not compensated, (c) adaptive law (36).
# The task is m = 6: the position of the task point x (the origin of frame 6, the wrist centre:
# d6 = 0 in Corke's table) and the orientation of link 6, held at its orientation at the start.
# Keys not written here take their defaults from runtime/casestudy/case_config.hpp (the paper's
# gains, sampling, set point and timing). Choices: docs/casestudy.md.
robot: puma560
task: position_orientation
# IK seed: Corke's nominal pose qn = (0, pi/4, pi, 0, pi/4, 0), elbow up, wrist away from q5 = 0.
initial_branch: [0.0, 0.7854, 3.1416, 0.0, 0.7854, 0.0]

gains:
  kD_orientation: 0.05      # [N m s/rad]: k_D,o over the rotational task inertia (1.6e-3 to 5.9e-3 kg m^2)
                            # is 8-31 /s, the range of k_D/B_x of the SMART-3 (8-20 /s)

plane:                      # the TRUE wall, 3 cm before where the trajectory believes it
  normal: [1, 0, 0]
  x0: [0.57, 0, 0]

trajectory:                 # the SMART-3's motion, moved into the Puma's workspace
  start: [0.50, -0.15, 0.0]
  approach: {to: [0.60, -0.15, 0.0], v_max: 0.12, duration: 1.5}
  slide: {to: [0.60, -0.15, 0.03], v_max: 0.1, duration: 0.6, lapse: 0.4}

payload:                    # 2 kg solid cylinder r = 0.04 m, h = 0.1 m, axis z6, centred at x
  mass: 2.0
  com: [0, 0, 0]
  central_moments: [0.002467, 0.002467, 0.0016]
