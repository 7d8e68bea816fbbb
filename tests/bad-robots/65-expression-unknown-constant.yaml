name: bad
constants: {a2: 0.5}
joints:
  - {name: q1, type: revolute, a: a22, alpha: 0, d: 0, theta: 0}
