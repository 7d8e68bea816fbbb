# The robot of the bad-log corpus: examples/consumer/planar2.yaml with friction on joint 1, joint
# limits and drive data (so that logs of motor currents can be read).
name: arm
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
    friction: {viscous: 0.5, coulomb: 1.0}
    inertial: {mass: 2.0, com: [-0.5, 0, 0], inertia: [0.01, 0.2, 0.2, 0, 0, 0]}
    limits: {position: [-1.5, 1.5], velocity: 2, acceleration: 5, effort: 60}
    drive: {gear_ratio: 50, torque_constant: 0.1}
  - name: q2
    type: revolute
    a: 0.8
    alpha: 0
    d: 0
    theta: 0
    inertial: {mass: 1.5, com: [-0.4, 0, 0], inertia: [0.005, 0.1, 0.1, 0, 0, 0]}
    limits: {position: [-2, 2], velocity: 2, acceleration: 5}
    drive: {gear_ratio: 50, torque_constant: 0.1}
