# A 2-link planar arm moving in the x0-y0 plane (both axes along z0), gravity along -y0.
# Link i: length l_i, mass m_i, centre of mass at lc_i from joint i along the link, moment of
# inertia I_i about the centre of mass (z axis). Standard DH puts frame i at the END of link i,
# so the centre of mass in frame i is (lc_i - l_i, 0, 0).
#   l1 = 1.0, lc1 = 0.5, m1 = 2.0, I1 = 0.2
#   l2 = 0.8, lc2 = 0.4, m2 = 1.5, I2 = 0.1
name: planar2
convention: standard_dh
inertial_reference: own_frame
gravity: [0, -9.81, 0]
joints:
  - name: q1
    type: revolute
    a: 1.0
    alpha: 0
    d: 0
    theta: 0
    inertial: {mass: 2.0, com: [-0.5, 0, 0], inertia: [0.01, 0.2, 0.2, 0, 0, 0]}
  - name: q2
    type: revolute
    a: 0.8
    alpha: 0
    d: 0
    theta: 0
    inertial: {mass: 1.5, com: [-0.4, 0, 0], inertia: [0.005, 0.1, 0.1, 0, 0, 0]}
