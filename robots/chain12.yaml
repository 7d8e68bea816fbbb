# A 12-DOF serial chain for the scaling claims of the recursive derivation: revolute and
# prismatic joints mixed (joints 4 and 9 prismatic), twists alpha in {0, +pi/2, -pi/2}, link
# lengths and offsets of a mobile-manipulator-sized arm. Not a real robot: every value below is
# REPRESENTATIVE, chosen by the dynreg developers so that no parameter vanishes by accident
# (centres of mass off the axes, small products of inertia). Standard DH, own-frame inertials.
name: chain12
convention: standard_dh
inertial_reference: own_frame
gravity: [0, 0, -9.81]
joints:
  - {name: q1, type: revolute, a: 0, alpha: pi/2, d: 0.30, theta: 0,
     inertial: {mass: 6.0, com: [0.01, -0.10, 0.02], inertia: [0.050, 0.040, 0.045, 0.001, 0.0, 0.002]}}
  - {name: q2, type: revolute, a: 0.35, alpha: 0, d: 0, theta: 0,
     inertial: {mass: 5.0, com: [-0.17, 0.01, 0.03], inertia: [0.010, 0.060, 0.060, 0.0, 0.001, 0.0]}}
  - {name: q3, type: revolute, a: 0.05, alpha: -pi/2, d: 0.02, theta: 0,
     inertial: {mass: 3.5, com: [0.02, 0.03, -0.01], inertia: [0.020, 0.018, 0.012, 0.0005, 0.0, 0.001]}}
  - {name: q4, type: prismatic, a: 0, alpha: pi/2, d: 0.10, theta: 0,
     inertial: {mass: 2.5, com: [0.0, 0.02, -0.15], inertia: [0.030, 0.030, 0.004, 0.0, 0.0005, 0.0]}}
  - {name: q5, type: revolute, a: 0.02, alpha: -pi/2, d: 0.25, theta: 0,
     inertial: {mass: 2.0, com: [0.01, 0.02, -0.03], inertia: [0.008, 0.006, 0.005, 0.0002, 0.0, 0.0004]}}
  - {name: q6, type: revolute, a: 0.30, alpha: 0, d: 0, theta: 0,
     inertial: {mass: 1.8, com: [-0.14, 0.0, 0.02], inertia: [0.004, 0.020, 0.020, 0.0, 0.0003, 0.0]}}
  - {name: q7, type: revolute, a: 0, alpha: pi/2, d: 0.04, theta: 0,
     inertial: {mass: 1.5, com: [0.0, -0.03, 0.01], inertia: [0.006, 0.005, 0.004, 0.0001, 0.0, 0.0002]}}
  - {name: q8, type: revolute, a: 0, alpha: -pi/2, d: 0.22, theta: 0,
     inertial: {mass: 1.2, com: [0.01, 0.0, -0.05], inertia: [0.005, 0.005, 0.002, 0.0, 0.0002, 0.0001]}}
  - {name: q9, type: prismatic, a: 0.03, alpha: 0, d: 0.05, theta: pi/2,
     inertial: {mass: 1.0, com: [0.0, 0.01, -0.08], inertia: [0.006, 0.006, 0.001, 0.0001, 0.0, 0.0]}}
  - {name: q10, type: revolute, a: 0, alpha: pi/2, d: 0.12, theta: 0,
     inertial: {mass: 0.8, com: [0.0, -0.02, 0.01], inertia: [0.002, 0.002, 0.001, 0.0, 0.0, 0.0001]}}
  - {name: q11, type: revolute, a: 0.08, alpha: -pi/2, d: 0, theta: 0,
     inertial: {mass: 0.6, com: [-0.03, 0.0, 0.01], inertia: [0.001, 0.002, 0.002, 0.0, 0.0001, 0.0]}}
  - {name: q12, type: revolute, a: 0, alpha: 0, d: 0.09, theta: 0,
     inertial: {mass: 0.4, com: [0.0, 0.01, -0.02], inertia: [0.0008, 0.0008, 0.0006, 0.0, 0.0, 0.00005]}}
