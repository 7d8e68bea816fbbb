# Stanford (Scheinman) arm, RRPRRR, standard DH; joint 3 is the prismatic boom.
#
# Kinematics: Stanford AIM-177 (fig. 2.3), as tabulated in P. Corke's Robotics Toolbox
# (model "Stanford", SI version): d1 = 0.412 m, d2 = 0.154 m, theta3 = -pi/2 with
# a3 = 0.0203 m and d3 = q3 (stroke about 0.3..1.27 m), d6 = 0.263 m.
#
# Inertial data. The link MASSES and the moments of inertia about the centres of mass are the
# published ones (R. P. Paul, "Robot Manipulators: Mathematics, Programming and Control", MIT
# Press 1981, Tables 6.4-6.6, as transcribed in Corke's toolbox). The published centre-of-mass
# offsets are not consistent in SI units (1.054 m and 6.447 m for links 2 and 3 are
# impossible for this arm), so the centres of mass below are REPRESENTATIVE values chosen by the
# dynreg developers (link 1's published offset is kept). Rigid links only: no rotors, no friction.
name: stanford
convention: standard_dh
inertial_reference: own_frame
gravity: [0, 0, -9.81]
joints:
  - {name: q1, type: revolute, a: 0, alpha: -pi/2, d: 0.412, theta: 0,
     inertial: {mass: 9.29, com: [0, 0.0175, -0.1105], inertia: [0.276, 0.255, 0.071, 0, 0, 0]}}
  - {name: q2, type: revolute, a: 0, alpha: pi/2, d: 0.154, theta: 0,
     inertial: {mass: 5.01, com: [0, -0.0105, 0], inertia: [0.108, 0.018, 0.100, 0, 0, 0]}}
  - {name: q3, type: prismatic, a: 0.0203, alpha: 0, d: 0, theta: -pi/2,
     inertial: {mass: 4.25, com: [0, 0, -0.45], inertia: [2.51, 2.51, 0.006, 0, 0, 0]}}
  - {name: q4, type: revolute, a: 0, alpha: -pi/2, d: 0, theta: 0,
     inertial: {mass: 1.08, com: [0, 0.02, -0.01], inertia: [0.002, 0.001, 0.001, 0, 0, 0]}}
  - {name: q5, type: revolute, a: 0, alpha: pi/2, d: 0, theta: 0,
     inertial: {mass: 0.63, com: [0, 0, 0.01], inertia: [0.003, 0.003, 0.0004, 0, 0, 0]}}
  - {name: q6, type: revolute, a: 0, alpha: 0, d: 0.263, theta: 0,
     inertial: {mass: 0.51, com: [0, 0, -0.10], inertia: [0.013, 0.013, 0.0003, 0, 0, 0]}}
