name: bad
joints:
  - {name: q1, type: revolute, a: half, alpha: 0, d: 0, theta: 0}
