name: bad
joints:
  - {name: q1, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0,
     inertial: {mass: 0, com: [0, 0, 0], inertia: [0, 1, 1, 0, 0, 2]}}
