# dynreg's identification benchmark arm: robots/puma560_rotors.yaml (same robot, same name, same
# parameters) plus joint limits for `dynreg excite`. Position limits: Corke's Robotics Toolbox
# (mdl_puma560, qlim). Torque limits: the joint torque limits tabulated there. The velocity and
# acceleration limits are CHOSEN by the dynreg developers as moderate values for an excitation run,
# not manufacturer data.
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
     inertial: {mass: 0,    com: [0, 0, 0],                inertia: [0, 0.35, 0, 0, 0, 0]},
     limits: {position: [-2.7925, 2.7925], velocity: 1.5, acceleration: 4, effort: 97.6}}
  - {name: q2, type: revolute, a: 0.4318, alpha: 0,     d: 0,       theta: 0,
     rotor: {gear_ratio: G2, inertia: 200e-6},
     friction: {viscous: 0.817e-3*G2^2, coulomb: G2*(0.126 + 0.071)/2},
     inertial: {mass: 17.4, com: [-0.3638, 0.006, 0.2275], inertia: [0.13, 0.524, 0.539, 0, 0, 0]},
     limits: {position: [-0.7854, 3.9270], velocity: 1.5, acceleration: 4, effort: 186.4}}
  - {name: q3, type: revolute, a: 0.0203, alpha: -pi/2, d: 0.15005, theta: 0,
     rotor: {gear_ratio: G3, inertia: 200e-6},
     friction: {viscous: 1.38e-3*G3^2, coulomb: G3*(0.132 + 0.105)/2},
     inertial: {mass: 4.8,  com: [-0.0203, -0.0141, 0.070], inertia: [0.066, 0.086, 0.0125, 0, 0, 0]},
     limits: {position: [-3.9270, 0.7854], velocity: 1.5, acceleration: 4, effort: 89.4}}
  - {name: q4, type: revolute, a: 0,      alpha: pi/2,  d: 0.4318,  theta: 0,
     rotor: {gear_ratio: G4, inertia: 33e-6},
     friction: {viscous: 71.2e-6*G4^2, coulomb: G4*(11.2e-3 + 16.9e-3)/2},
     inertial: {mass: 0.82, com: [0, 0.019, 0],            inertia: [1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0]},
     limits: {position: [-1.9199, 2.9671], velocity: 3, acceleration: 8, effort: 24.2}}
  - {name: q5, type: revolute, a: 0,      alpha: -pi/2, d: 0,       theta: 0,
     rotor: {gear_ratio: G5, inertia: 33e-6},
     friction: {viscous: 82.6e-6*G5^2, coulomb: G5*(9.26e-3 + 14.5e-3)/2},
     inertial: {mass: 0.34, com: [0, 0, 0],                inertia: [0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0]},
     limits: {position: [-1.7453, 1.7453], velocity: 3, acceleration: 8, effort: 20.1}}
  - {name: q6, type: revolute, a: 0,      alpha: 0,     d: 0,       theta: 0,
     rotor: {gear_ratio: G6, inertia: 33e-6},
     friction: {viscous: 36.7e-6*G6^2, coulomb: G6*(3.96e-3 + 10.5e-3)/2},
     inertial: {mass: 0.09, com: [0, 0, 0.032],            inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0]},
     limits: {position: [-4.6426, 4.6426], velocity: 3, acceleration: 8, effort: 21.3}}
