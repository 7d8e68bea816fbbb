name: bad
joints:
  - {name: q1, type: revolute, a: sqrt(-2), alpha: 0, d: 0, theta: 0}
