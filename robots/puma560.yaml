# Unimation Puma 560, standard DH, with the kinematic and inertial parameters published by
# P. Corke ("A robotics toolbox for MATLAB", IEEE RAM 1996; model mdl_puma560, after Armstrong,
# Khatib & Burdick 1986). Rigid links only (no rotors): 36 base parameters.
# Inertial data: mass [kg], centre of mass in frame i [m], inertia about the centre of mass in
# frame-i axes [kg m^2]. Corke's link-3 moments (0.066, 0.086, 0.0125) violate the triangle
# inequality; they are kept as published (the generator warns) since only the nominal values
# emitted for convenience depend on them, not the regressor.
name: puma560
convention: standard_dh
inertial_reference: own_frame
gravity: [0, 0, -9.81]
joints:
  - {name: q1, type: revolute, a: 0,      alpha: pi/2,  d: 0,       theta: 0,
     inertial: {mass: 0,    com: [0, 0, 0],                inertia: [0, 0.35, 0, 0, 0, 0]}}
  - {name: q2, type: revolute, a: 0.4318, alpha: 0,     d: 0,       theta: 0,
     inertial: {mass: 17.4, com: [-0.3638, 0.006, 0.2275], inertia: [0.13, 0.524, 0.539, 0, 0, 0]}}
  - {name: q3, type: revolute, a: 0.0203, alpha: -pi/2, d: 0.15005, theta: 0,
     inertial: {mass: 4.8,  com: [-0.0203, -0.0141, 0.070], inertia: [0.066, 0.086, 0.0125, 0, 0, 0]}}
  - {name: q4, type: revolute, a: 0,      alpha: pi/2,  d: 0.4318,  theta: 0,
     inertial: {mass: 0.82, com: [0, 0.019, 0],            inertia: [1.8e-3, 1.3e-3, 1.8e-3, 0, 0, 0]}}
  - {name: q5, type: revolute, a: 0,      alpha: -pi/2, d: 0,       theta: 0,
     inertial: {mass: 0.34, com: [0, 0, 0],                inertia: [0.3e-3, 0.4e-3, 0.3e-3, 0, 0, 0]}}
  - {name: q6, type: revolute, a: 0,      alpha: 0,     d: 0,       theta: 0,
     inertial: {mass: 0.09, com: [0, 0, 0.032],            inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0]}}
