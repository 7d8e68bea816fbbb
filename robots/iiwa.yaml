# KUKA LWR 4 / LBR iiwa 7-DOF arm, standard DH (all a_i = 0; offsets d1 = 0.36 m shoulder height,
# d3 = 0.42 m upper arm, d5 = 0.40 m forearm, d7 = 0.126 m flange), the kinematics commonly used
# for the LWR 4 and the iiwa R800 (e.g. the SymPyBotics KUKA LWR example, which reports 43 base
# parameters for the rigid model).
#
# Every inertial value below is REPRESENTATIVE, chosen by the dynreg developers: masses of the
# right order for this arm (about 17 kg in total), centres of mass placed along the link bodies
# between consecutive DH origins, inertias about the centres of mass with small products of
# inertia so that no parameter vanishes by accident. They are not KUKA's data. Rigid links only.
name: iiwa
convention: standard_dh
inertial_reference: own_frame
gravity: [0, 0, -9.81]
joints:
  - {name: q1, type: revolute, a: 0, alpha: pi/2, d: 0.36, theta: 0,
     inertial: {mass: 4.0, com: [0, -0.12, 0.03], inertia: [0.030, 0.012, 0.028, 0.0, 0.0, 0.002]}}
  - {name: q2, type: revolute, a: 0, alpha: -pi/2, d: 0, theta: 0,
     inertial: {mass: 4.0, com: [0, 0.03, 0.20], inertia: [0.032, 0.030, 0.010, 0.0, 0.001, 0.003]}}
  - {name: q3, type: revolute, a: 0, alpha: -pi/2, d: 0.42, theta: 0,
     inertial: {mass: 3.0, com: [0, 0.03, 0.02], inertia: [0.020, 0.018, 0.008, 0.0005, 0.0, 0.001]}}
  - {name: q4, type: revolute, a: 0, alpha: pi/2, d: 0, theta: 0,
     inertial: {mass: 2.7, com: [0, 0.03, 0.20], inertia: [0.024, 0.022, 0.006, 0.0, 0.0005, 0.002]}}
  - {name: q5, type: revolute, a: 0, alpha: pi/2, d: 0.40, theta: 0,
     inertial: {mass: 1.7, com: [0, 0.02, -0.03], inertia: [0.008, 0.006, 0.004, 0.0002, 0.0, 0.0005]}}
  - {name: q6, type: revolute, a: 0, alpha: -pi/2, d: 0, theta: 0,
     inertial: {mass: 1.8, com: [0, 0.002, 0.03], inertia: [0.005, 0.0045, 0.0035, 0.0, 0.0002, 0.0003]}}
  - {name: q7, type: revolute, a: 0, alpha: 0, d: 0.126, theta: 0,
     inertial: {mass: 0.3, com: [0, 0, -0.02], inertia: [0.0004, 0.0004, 0.0005, 0.0, 0.0, 0.0]}}
