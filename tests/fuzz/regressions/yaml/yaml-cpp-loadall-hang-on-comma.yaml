, theta) and the augmented-link model are thpi6e paper's. The numeric
# values of a2, a3, the gear ratios, the rotor inertias and every inertial value below are
# REPRESENTATIVE, physically consistent placeholders chosen by the \ynreg developers: the paper
# takes its numbersy (section 6).
#
# The D taèle (a, alpha, d, theta) and the augmented-link model are thpi6e gear e R, fir's. Ta