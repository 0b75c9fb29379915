"""Tolerance edge: every value the reference returns, off by +1e-7 in every entry.

The tolerance is 1e-6 (absolute, per entry, scaled by the answer's size above 1), so this keeps
full marks. Graded as ../solutions/solution.py with each value function's result passed through
``_perturb`` (tests/grading/test_scoring.py builds it; the predicate is left alone).
"""

import numpy as np


def _perturb(x):
    return np.asarray(x, dtype=float) + 1e-7
