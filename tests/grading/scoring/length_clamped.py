"""Partial credit: rrr_dh_table clamps the link length to 1 m (a limit copied from another robot).

Right for l = 0.4 and 0.7, wrong for l = 1.25 (and the hidden l = 1.3): 2 of the 3 lengths of
test_rrr_dh_table, so exactly 2/3 of its points. Appended to ../solutions/solution.py like the
files of ../wrong/ (its definition wins).
"""

import numpy as np


def rrr_dh_table(l):
    l = min(l, 1.0)
    return np.array([[0.0, 0.0, 0.0, 0.0], [-np.pi / 2, 0.0, 0.0, 0.0], [0.0, l, 0.0, 0.0]])
