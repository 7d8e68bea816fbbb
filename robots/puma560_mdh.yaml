# Unimation Puma 560 in MODIFIED DH (Craig / Khalil-Kleinfinger): the same physical robot, with
# the same joint variables q and the same zero configuration, as robots/puma560.yaml (P. Corke's
# standard-DH model with the Armstrong, Khatib & Burdick 1986 inertial data, see that file).
#
# Kinematics. The standard chain prod_i Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i) regroups, since
# Tx(a) and Rx(alpha) commute, as prod_i Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i) followed
# by Tx(a_6) Rx(alpha_6) (here the identity). So joint i's modified-DH entry takes a_{i-1},
# alpha_{i-1} from joint i-1's standard entry (0 for joint 1) and keeps d_i, theta_i; the
# modified-DH frame i, on link i with z_i along joint i, is the standard frame i-1 moved by
# Rz(q_i) Tz(d_i). (Craig's own Puma table differs in the signs of alpha and in the joint-angle
# conventions; this one is chosen to be the same robot as puma560.yaml.)
#
# Inertial data: Corke's values re-expressed in the modified-DH link frames. The standard frame i
# is the modified frame i moved by Tx(a_i) Rx(alpha_i) (a_i, alpha_i of standard joint i), so a
# centre of mass c (standard frame i) becomes Rx(alpha_i) c + (a_i, 0, 0) and the inertia about it
# Rx(alpha_i) I Rx(alpha_i)^T (for the alphas of +-pi/2 here: a swap of the y and z moments).
name: puma560_mdh
convention: modified_dh
inertial_reference: own_frame
gravity: [0, 0, -9.81]
joints:
  - {name: q1, type: revolute, a: 0,      alpha: 0,     d: 0,       theta: 0,
     inertial: {mass: 0,    com: [0, 0, 0],                 inertia: [0, 0, 0.35, 0, 0, 0]}}
  - {name: q2, type: revolute, a: 0,      alpha: pi/2,  d: 0,       theta: 0,
     inertial: {mass: 17.4, com: [0.068, 0.006, 0.2275],    inertia: [0.13, 0.524, 0.539, 0, 0, 0]}}
  - {name: q3, type: revolute, a: 0.4318, alpha: 0,     d: 0.15005, theta: 0,
     inertial: {mass: 4.8,  com: [0, 0.070, 0.0141],        inertia: [0.066, 0.0125, 0.086, 0, 0, 0]}}
  - {name: q4, type: revolute, a: 0.0203, alpha: -pi/2, d: 0.4318,  theta: 0,
     inertial: {mass: 0.82, com: [0, 0, 0.019],             inertia: [1.8e-3, 1.8e-3, 1.3e-3, 0, 0, 0]}}
  - {name: q5, type: revolute, a: 0,      alpha: pi/2,  d: 0,       theta: 0,
     inertial: {mass: 0.34, com: [0, 0, 0],                 inertia: [0.3e-3, 0.3e-3, 0.4e-3, 0, 0, 0]}}
  - {name: q6, type: revolute, a: 0,      alpha: -pi/2, d: 0,       theta: 0,
     inertial: {mass: 0.09, com: [0, 0, 0.032],             inertia: [0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0]}}
