# The paper's case study (section 6): the first three joints of a COMAU SMART-3 6.12R pressing on
# a compliant plane, cases (a), (b), (c). dynreg-casestudy uses this file (compiled in) when
# --config is absent. Every key that is not written here takes its default from
# runtime/casestudy/case_config.hpp, the one place where defaults live; those defaults are the
# paper's values (and ours where it gives none: docs/casestudy.md).
#   dynreg-casestudy --config runtime/casestudy/configs/smart3.yaml --out out
robot: smart3
task: position
# IK seed for x_d(0) = (0.9, 0, 0): elbow up (q2 < 0 raises the elbow with this DH table).
initial_branch: [0.0, -1.0, 1.8]
