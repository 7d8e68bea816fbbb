name: bad
gravty: [0, 0, -9.81]
joints:
  - {name: q1, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0}
