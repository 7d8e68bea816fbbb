# Unimation Puma 560 with its motors and joint friction: robots/puma560.yaml (Corke's standard-DH
# model, Armstrong, Khatib & Burdick 1986 inertial data) plus a rotor and friction per joint.
#
# Rotors and friction: P. Corke & B. Armstrong-Helouvry, "A search for consensus among model
# parameters reported for the PUMA 560 robot", IEEE ICRA 1994, as tabulated in Corke's Robotics
# Toolbox (mdl_puma560): armature inertia Jm = 200e-6 kg m^2 (joints 1-3), 33e-6 kg m^2
# (joints 4-6); gear ratios G = -62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686. dynreg's
# rotor model needs k > 0 (rotor turning in the joint's sense), so k = |G| is used here: that
# changes only the sign of the rotor-link coupling terms, not the reflected inertia k^2 Jm.
# Friction is published at the motor: viscous B = 1.48e-3, 0.817e-3, 1.38e-3, 71.2e-6, 82.6e-6,
# 36.7e-6 N m s/rad and direction-dependent Coulomb Tc (+, -) = (0.395, 0.435), (0.126, 0.071),
# (0.132, 0.105), (11.2e-3, 16.9e-3), (9.26e-3, 14.5e-3), (3.96e-3, 10.5e-3) N m. dynreg's joint
# friction is symmetric and joint-side, so: f_v = B G^2 and f_c = |G| (Tc+ + Tc-)/2 (DERIVED from
# the published values; the asymmetry is dropped).
name: puma560_rotors
convention: standard_dh
inertial_reference: own_frame
gravity: [0, 0, -9.81]
constants:
  G1: 62.6111
  G2: 107.815
  G3: 53.7063
  G4: 76.0364
  G5: 71.923
  G6: 76.686
joints:
  - {name: q1, type: revolute, a: 0,      alpha: pi/2,  d: 0,       theta: 0,
     rotor: {gear_ratio: G1, inertia: 200e-6},
     friction: {viscous: 1.48e-3*G1^2, coulomb: G1*(0.395 + 0.435)/2},
     inertial: {mass: 0,    com: [0, 0, 0],                inertia: [0, 0.35, 0, 0, 0, 0]}}
  - {name: q2, type: revolute, a: 0.4318, alpha: 0,     d: 0,       theta: 0,
     rotor: {gear_ratio: G2, inertia: 200e-6},
     friction: {viscous: 0.817e-3*G2^2, coulomb: G2*(0.126 + 0.071)/2},
     inertial: {mass: 17.4, com: [-0.3638, 0.006, 0.2275], inertia: [0.13, 0.524, 0.539, 0, 0, 0]}}
  - {name: q3, type: revolute, a: 0.0203, alpha: -pi/2, d: 0.15005, theta: 0,
     rotor: {gear_ratio: G3, inertia: 200e-6},
     friction: {viscous: 1.38e-3*G3^2, coulomb: G3*(0.132 + 0.105)/2},
     inertial: {mass: 4.8,  com: [-0.0203, -0.0141, 0.070], inertia: [0.066, 0.086, 0.0125, 0, 0, 0]}}
  - {name: q4, type: revolute, a: 0,      alpha: pi/2,  d: 0.4318,  theta: 0,
     rotor: {gear_ratio: G4, inertia: 33e-6},
     friction: {viscous: 71.2e-6*G4^2, coulomb: G4*(11.2e-3 + 16.9e-3)/2},
     inertial: {mass: 0.82, com: [0, 0.019, 0],            inertia: [1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0]}}
  - {name: q5, type: revolute, a: 0,      alpha: -pi/2, d: 0,       theta: 0,
     rotor: {gear_ratio: G5, inertia: 33e-6},
     friction: {viscous: 82.6e-6*G5^2, coulomb: G5*(9.26e-3 + 14.5e-3)/2},
     inertial: {mass: 0.34, com: [0, 0, 0],                inertia: [0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0]}}
  - {name: q6, type: revolute, a: 0,      alpha: 0,     d: 0,       theta: 0,
     rotor: {gear_ratio: G6, inertia: 33e-6},
     friction: {viscous: 36.7e-6*G6^2, coulomb: G6*(3.96e-3 + 10.5e-3)/2},
     inertial: {mass: 0.09, com: [0, 0, 0.032],            inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0]}}
