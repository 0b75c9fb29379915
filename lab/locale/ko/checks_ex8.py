"""Exercise 8 (inverse kinematics, lab/grading/checks/test_ex8_ik.py): the checks' case labels
and notes, and the likely mistakes that lab.grading.diagnose_motion names, in Korean (the
default); the same keys and fields as ``lab/locale/en/checks_ex8.py``.
"""

MESSAGES = {
    # ---- the checks of rrr_ik_all
    "checks_ex8.solution_j": "{call}: 해 {k}개 중 {j}번째",
    "checks_ex8.exactly": "{call}: 해 {k}개를 정확히 한 번씩",
    "checks_ex8.reaches": "MuJoCo의 site P를 p = {p}에 놓는 행 q",
    "checks_ex8.count": "서로 다른 행 {k}개, 모두 p에 닿음",
    "checks_ex8.found": "p에 닿는 서로 다른 행이 {distinct}개입니다(행마다 MuJoCo 모델을 놓고 "
                        "site P를 읽음, {tol}). 기하로 따지면 해는 {k}개입니다.",
    "checks_ex8.wrong_rows": "site P를 p에 놓지 못하는 행이 {wrong}개 있습니다({tol}).",
    "checks_ex8.repeated": "해 {k}개에 행이 {rows}개입니다: 같은 해가 되풀이되었습니다"
                           "(q와 q + 2π는 같은 형상입니다).",
    "checks_ex8.rows_shape": "행마다 형상 하나인 (k, 3) 배열을 기대했지만 shape {shape}인 값을 "
                             "받았습니다.",
    # ---- the likely mistakes
    "checks_ex8.none_found": "해를 하나도 돌려주지 않았지만 p에는 닿을 수 있습니다: ‖p‖ = {r}은 "
                             "|l − l3| = {inner}과 l + l3 = {outer} 사이에 있습니다",
    "checks_ex8.degrees": "각을 도(degree) 단위로 돌려주었습니다: np.arctan2는 라디안을 돌려주고 "
                          "답도 라디안입니다(np.degrees를 쓰지 마세요)",
    "checks_ex8.atan2_q1": "q_1에서 atan2의 인자 순서가 바뀌었습니다: q_1 = atan2(y, x)이고"
                           "(다른 어깨 해는 여기에 + π), atan2(x, y)가 아닙니다",
    "checks_ex8.atan2_q3": "q_3에서 atan2의 인자 순서가 바뀌었습니다: q_3 = atan2(sin q_3, "
                           "cos q_3)이고, atan2(cos q_3, sin q_3)가 아닙니다",
    "checks_ex8.one_elbow": "팔꿈치 해를 한쪽만 구했습니다: 모든 행의 sin q_3 부호가 같습니다. "
                            "반대쪽 팔꿈치(sin q_3 → −sin q_3)도 p에 닿습니다",
    "checks_ex8.one_shoulder": "어깨 해를 한쪽만 구했습니다: 허리를 반 바퀴 돌리고(q_1 + π) "
                               "어깨 너머로 뻗은 팔도 p에 닿습니다",
    "checks_ex8.repeated_rows": "같은 해가 되풀이되었습니다: 형상마다 한 번씩 돌려주세요"
                                "(경계에서는 두 팔꿈치 해가 하나입니다)",
    # ---- dls_step
    "checks_ex8.dls_lambda": "λ를 제곱하지 않았습니다: Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e",
    "checks_ex8.dls_undamped": "감쇠가 없는 걸음(의사역행렬, λ = 0)입니다: J Jᵀ에 λ² I를 "
                               "더하세요",
    "checks_ex8.dls_transpose": "Jᵀ e(자코비안 전치 방법)입니다: 감쇠 최소제곱은 먼저 "
                                "(J Jᵀ + λ² I)⁻¹을 곱합니다",
}
