name: bad
constants: {kr1: -50}
joints:
  - {name: q1, type: revolute, a: 0.5, alpha: 0, d: 0, theta: 0, rotor: {gear_ratio: kr1}}
