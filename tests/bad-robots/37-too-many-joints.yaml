name: bad
joints:
  - {name: q1, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q2, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q3, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q4, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q5, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q6, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q7, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q8, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q9, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q10, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q11, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q12, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
  - {name: q13, type: revolute, a: 0.1, alpha: 0, d: 0, theta: 0}
