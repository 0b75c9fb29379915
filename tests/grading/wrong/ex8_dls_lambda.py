# ruff: noqa: F821  (the other functions come from solutions/ex78.py)
"""Mistake: dls_step damps with λ instead of λ²: Jᵀ (J Jᵀ + λ I)⁻¹ e; right at λ = 0 (and 1).

Graded as ../solutions/ex78.py with this file appended (tests/grading/test_checks_ex78.py
builds it), so the definition here replaces the solution's; everything else is correct.
"""


def dls_step(J, e, lam):
    J = np.asarray(J, dtype=float)
    return J.T @ np.linalg.solve(J @ J.T + lam * np.eye(len(J)), np.asarray(e, dtype=float))
