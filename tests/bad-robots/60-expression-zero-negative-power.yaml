name: bad
joints:
  - {name: q1, type: revolute, a: 0^-1, alpha: 0, d: 0, theta: 0}
