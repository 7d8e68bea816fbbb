name: bad
joints:
  - q1
