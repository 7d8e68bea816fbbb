name: bad
joints:
  - {name: q1, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0,
     inertial: {mass: -2, com: [0, 0, 0], inertia: [1, 1, 1, 0, 0, 0]}}
