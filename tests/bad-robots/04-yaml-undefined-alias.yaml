name: bad
joints:
  - *first_joint
