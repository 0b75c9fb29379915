"""Exercise 8 (inverse kinematics, lab/grading/checks/test_ex8_ik.py): the checks' case labels
and notes, and the likely mistakes that lab.grading.diagnose_motion names, in English; the same
keys and fields as ``lab/locale/ko/checks_ex8.py``.
"""

MESSAGES = {
    # ---- the checks of rrr_ik_all
    "checks_ex8.solution_j": "{call}: solution {j} of {k}",
    "checks_ex8.exactly": "{call}: exactly the {k} solutions, each once",
    "checks_ex8.reaches": "a row q that puts MuJoCo's site P on p = {p}",
    "checks_ex8.count": "{k} rows, all different, each reaching p",
    "checks_ex8.found": "{distinct} different rows reach p (site P of MuJoCo's model placed at "
                        "each row, {tol}); the geometry has {k} solutions.",
    "checks_ex8.wrong_rows": "{wrong} rows do not put site P on p ({tol}).",
    "checks_ex8.repeated": "{rows} rows for {k} solutions: a solution is repeated (q and "
                           "q + 2π are one configuration).",
    "checks_ex8.rows_shape": "expected an array of rows (k, 3), one configuration per row; "
                             "got shape {shape}.",
    # ---- the likely mistakes
    "checks_ex8.none_found": "no solution returned, but p is reachable: ‖p‖ = {r} lies between "
                             "|l − l3| = {inner} and l + l3 = {outer}",
    "checks_ex8.degrees": "your angles are in degrees: np.arctan2 returns radians, and the "
                          "answer is in radians (no np.degrees)",
    "checks_ex8.atan2_q1": "the arguments of atan2 are swapped in q_1: q_1 = atan2(y, x) "
                           "(then + π for the other shoulder), not atan2(x, y)",
    "checks_ex8.atan2_q3": "the arguments of atan2 are swapped in q_3: q_3 = atan2(sin q_3, "
                           "cos q_3), not atan2(cos q_3, sin q_3)",
    "checks_ex8.one_elbow": "one elbow branch only: every row has the same sign of sin q_3; "
                            "the other elbow (sin q_3 → −sin q_3) reaches p too",
    "checks_ex8.one_shoulder": "one shoulder branch only: the arm turned half a turn "
                               "(q_1 + π) and reaching back over the shoulder reaches p too",
    "checks_ex8.repeated_rows": "a solution is repeated: return each configuration once "
                                "(on the boundary the two elbow solutions are one)",
    # ---- dls_step
    "checks_ex8.dls_lambda": "the damping added to J Jᵀ is λ I, not λ² I: "
                             "Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e",
    "checks_ex8.dls_undamped": "this is the undamped step (the pseudoinverse, λ = 0): add "
                               "λ² I to J Jᵀ",
    "checks_ex8.dls_transpose": "this is Jᵀ e (the Jacobian-transpose step): DLS multiplies "
                                "by (J Jᵀ + λ² I)⁻¹ first",
}
