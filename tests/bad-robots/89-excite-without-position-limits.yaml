name: bad
joints:
  - {name: q1, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0, limits: {velocity: 2, acceleration: 5}}
