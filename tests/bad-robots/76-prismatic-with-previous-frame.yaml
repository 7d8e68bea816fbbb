name: bad
inertial_reference: previous_frame
joints:
  - {name: q1, type: prismatic, a: 0, alpha: 0, d: 0, theta: 0}
