# A 4-axis SCARA (RRPR), standard DH as in Spong, Hutchinson & Vidyasagar, "Robot Modeling and
# Control" (Wiley 2006), table 3.3: alpha2 = pi flips z downwards, so the quill (joint 3, d3 = q3)
# moves down for q3 > 0 and joint 4 turns the tool about the downward axis.
#
# Gravity is along z0, parallel to EVERY joint axis: the revolute joints carry no gravity torque,
# the horizontal first moments only enter through the velocity terms, and many standard
# parameters drop out of the dynamics entirely (all of link 1 except its moment of inertia about
# the vertical axis, every tilting inertia element Ixx, Ixy, Ixz, Iyy, Iyz of every link, the
# vertical first moments mz_i ...).
#
# Every numeric value below (lengths, inertial data, friction) is REPRESENTATIVE, chosen by the
# dynreg developers to be of the right order for a 0.65 m reach, 3 kg payload SCARA; it is not a
# manufacturer's data set. Joint friction (viscous N m s/rad or N s/m, Coulomb N m or N) is
# declared on every joint; joint 4 has viscous friction only.
name: scara
convention: standard_dh
inertial_reference: own_frame
gravity: [0, 0, -9.81]
constants:
  a1: 0.40
  a2: 0.25
  d1: 0.35     # height of the shoulder above the base
  d4: 0.05     # tool flange below the quill's end
joints:
  - {name: q1, type: revolute, a: a1, alpha: 0, d: d1, theta: 0,
     friction: {viscous: 1.2, coulomb: 2.0},
     inertial: {mass: 9.0, com: [-0.20, 0.0, -0.05], inertia: [0.03, 0.15, 0.16, 0, 0.005, 0]}}
  - {name: q2, type: revolute, a: a2, alpha: pi, d: 0, theta: 0,
     friction: {viscous: 0.6, coulomb: 1.1},
     inertial: {mass: 6.0, com: [-0.12, 0.01, 0.04], inertia: [0.02, 0.05, 0.06, 0.001, 0, 0]}}
  - {name: q3, type: prismatic, a: 0, alpha: 0, d: 0, theta: 0,
     friction: {viscous: 8.0, coulomb: 6.0},
     inertial: {mass: 1.5, com: [0, 0, -0.15], inertia: [0.012, 0.012, 0.0004, 0, 0, 0]}}
  - {name: q4, type: revolute, a: 0, alpha: 0, d: d4, theta: 0,
     friction: {viscous: 0.05},
     inertial: {mass: 0.6, com: [0, 0.005, -0.02], inertia: [0.0006, 0.0006, 0.0003, 0, 0, 0]}}
