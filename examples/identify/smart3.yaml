# dynreg's second identification benchmark arm: robots/smart3.yaml (same robot, name and
# representative parameters) plus joint limits for `dynreg excite`. The limits are CHOSEN by the
# dynreg developers (moderate values for an excitation run), not COMAU's data.
name: smart3
convention: standard_dh
# The paper's convention: first moments and inertia tensor of link i about the origin of
# frame i-1, in the axes of frame i (reading notes). With "own_frame" they are about frame i.
inertial_reference: previous_frame
gravity: [0, 0, -9.81]          # m/s^2, in frame 0 (g0 = (0, 0, -g))

constants:
  a2: 0.70                      # m (representative)
  a3: 0.80                      # m (representative)
  kr1: 100                      # gear ratios (representative)
  kr2: 100
  kr3: 60

joints:
  - name: q1
    type: revolute
    a: 0
    alpha: -pi/2
    d: 0
    theta: 0
    rotor: {gear_ratio: kr1, inertia: 5.0e-4}
    # Augmented link 1: link 1 and the motor of joint 2.
    inertial: {mass: 40.0, com: [0, 0.08, 0.0], inertia: [1.2, 0.9, 1.1, 0, 0, 0]}
    limits: {position: [-2.5, 2.5], velocity: 1.5, acceleration: 4}
  - name: q2
    type: revolute
    a: a2
    alpha: 0
    d: 0
    theta: 0
    rotor: {gear_ratio: kr2, inertia: 5.0e-4}
    # Augmented link 2: link 2 and the motor of joint 3.
    inertial: {mass: 25.0, com: [-0.35, 0.0, 0.05], inertia: [0.25, 1.3, 1.25, 0.0, 0.02, 0.0]}
    limits: {position: [-1.2, 1.2], velocity: 1.5, acceleration: 4}
  - name: q3
    type: revolute
    a: a3
    alpha: pi/2
    d: 0
    theta: 0
    rotor: {gear_ratio: kr3, inertia: 3.0e-4}
    # Augmented link 3: link 3 and the wrist, without payload (the case study adds it).
    inertial: {mass: 15.0, com: [-0.30, 0.0, 0.02], inertia: [0.08, 0.65, 0.62, 0.0, 0.01, 0.0]}
    limits: {position: [-1.0, 1.5], velocity: 2, acceleration: 6}

# The paper's minimum parameter set pi1..pi16, in the paper's order (reading notes).
# Names: m<i>, mx<i> = m_i*lC_ix, my<i>, mz<i>, Ixx<i>, Ixy<i>, Ixz<i>, Iyy<i>, Iyz<i>, Izz<i>, Im<i>.
base_parameters:
  - pi1: Iyy1 + Iyy2 + Izz3 + a2^2*m3 + kr1^2*Im1
  - pi2: mx2 + a2*m3
  - pi3: Ixx2 - Iyy2 - a2^2*m3
  - pi4: Ixz2 - a2*my3
  - pi5: Izz2 + kr2^2*Im2 + a2^2*m3
  - pi6: Ixx3 - Izz3
  - pi7: my2
  - pi8: Ixy2
  - pi9: Iyz2
  - pi10: mx3
  - pi11: mz3
  - pi12: Ixy3
  - pi13: Ixz3
  - pi14: Iyy3
  - pi15: Iyz3
  - pi16: Im3
