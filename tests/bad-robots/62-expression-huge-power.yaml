name: bad
joints:
  - {name: q1, type: revolute, a: 2^100000, alpha: 0, d: 0, theta: 0}
