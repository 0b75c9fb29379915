"""Mistake: the matrix the lecture prints, ᴷA_I = (A_z(ψ) A_x(ϑ) A_z(φ))ᵀ (errata entry 3).

Graded as ../solutions/solution.py with this file appended (tests/grading/test_checks.py
builds it), so the definitions here replace the solution's; everything else is correct.
"""

import numpy as np


def matrix_from_euler_zxz(psi, theta, phi):
    cps, sps = np.cos(psi), np.sin(psi)
    cth, sth = np.cos(theta), np.sin(theta)
    cph, sph = np.cos(phi), np.sin(phi)
    return np.array([
        [cps * cph - sps * cth * sph, sps * cph + cps * cth * sph, sth * sph],
        [-cps * sph - sps * cth * cph, -sps * sph + cps * cth * cph, sth * cph],
        [sps * sth, -cps * sth, cth],
    ])
