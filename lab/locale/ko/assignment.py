"""The frame-assignment verdicts (lab.assignment: Verdict.reason, exercise 6's feedback), in
Korean (the default); the same keys and fields as ``lab/locale/en/assignment.py``.

Fields: ``k`` is the frame (and row) number, ``prev`` = k − 1, ``row`` a row number. No particle
whose form depends on the preceding sound (은/는, 이/가, 을/를, 와/과) follows a numbered symbol
such as α_{r} (α_1은 but α_2는): only invariant ones (의, 에, 까지, 보다) do.
"""

MESSAGES = {
    # ---- the diagnosed mistake of the first wrong frame (Verdict.reason)
    "assignment.standard_dh": "표준 DH의 행입니다({k}행): 수정 DH 규약에서 {k}행에는 관절 {k} "
                              "앞 링크의 비틀림 각과 길이(α_{prev}, a_{prev})가 들어가고, "
                              "ⁱ⁻¹D_i = Rot_x(α_{{i-1}}) Trans_x(a_{{i-1}}) Rot_z(θ_i) "
                              "Trans_z(d_i)입니다",
    "assignment.alpha_sign": "α_{r}의 부호가 틀렸습니다({row}행): α_{r}의 정의는 x_{r}에 대해 "
                             "오른손 법칙으로 잰, z_{r}에서 z_{next}까지의 각입니다",
    "assignment.a_sign": "a_{prev}의 부호가 틀렸습니다({k}행): a_{prev}의 값은 z_{prev}에서 "
                         "z_{k}까지 x_{prev} 방향으로 잰 거리입니다",
    "assignment.swapped_a_d": "{k}행에서 a와 d가 바뀌었습니다: a_{prev}의 방향은 x_{prev}(공통 "
                              "수선), d_{k}의 방향은 z_{k}입니다",
    "assignment.theta_offset": "x_{prev}의 방향이 z_{prev}, z_{k}의 공통 수선과 다릅니다: "
                               "θ_{prev}에 {offset}만큼 더해야 합니다({prev}행의 θ 오프셋이 "
                               "빠졌나요?)",
    "assignment.a_off": "a_{prev}의 값이 틀렸습니다({k}행): z_{prev}에서 z_{k}까지 x_{prev} "
                        "방향으로 잰 거리는 {right} m입니다(표의 값은 {given} m)",
    "assignment.d_off": "d_{prev}의 값이 {delta} m만큼 어긋났습니다({prev}행): 원점 O_{prev}의 "
                        "위치는 z_{prev}, z_{k}의 공통 수선과 z_{prev}의 교점이어야 합니다",
    "assignment.not_parallel": "z_{k}의 위치가 관절 {k}의 축 위에 있지 않습니다: 축과 평행하지 "
                               "않고 {angle}° 벌어져 있습니다(α_{prev}의 값을 확인하세요)",
    "assignment.parallel_offset": "z_{k}의 위치가 관절 {k}의 축 위에 있지 않습니다: 축과 "
                                  "평행하지만 {distance} m 떨어져 있습니다(a_{prev} 또는 "
                                  "d_{prev}의 값을 확인하세요)",
    "assignment.not_rigid": "B_{k}의 좌표계가 링크 {k}에 고정되어 함께 움직이지 않습니다: "
                            "x_{k}의 방향이 공통 수선과 다릅니다",
    # ---- grade_table's cases (exercise 6 and hidden robots)
    "assignment.input": "{func}(): 관절 {k}의 축 위의 좌표계 B_{k}",
    "assignment.unusable": "DH 표를 검사할 수 없습니다: {error}",
    "assignment.mistake": "{reason}.",
    "assignment.first_wrong": "처음으로 틀린 좌표계는 B_{k}입니다({before}까지는 맞음; "
                              "위치와 방향의 허용 오차 {tol}).",
    "assignment.row": " 고칠 곳은 {r}행 (α_{prev}, a_{prev}, d_{r}, θ_{r})입니다: 제출한 행은 "
                      "{yours}입니다.",
    "assignment.after": "B_{k}: 처음으로 틀린 좌표계 B_{first}보다 뒤에 있습니다.",
    # ---- a table that cannot be checked (ValueError)
    "assignment.rows.not_sequence": "DH 표는 (alpha_prev, a_prev, d, theta) 행 {n}개의 "
                                    "시퀀스여야 합니다; 받은 값의 형은 {type}입니다",
    "assignment.rows.count": "관절마다 한 행씩 (alpha_prev, a_prev, d, theta) 행 {n}개가 "
                             "있어야 합니다; 받은 행은 {count}개입니다",
    "assignment.rows.row_not_sequence": "{row}행은 숫자 4개 (alpha_prev, a_prev, d, theta)여야 "
                                        "합니다; 받은 값: {value}",
    "assignment.rows.row_length": "{row}행에는 숫자 4개 (alpha_prev, a_prev, d, theta)가 "
                                  "있어야 합니다; 받은 개수: {count}",
    "assignment.rows.not_number": "{row}행 {entry}번째 값은 숫자여야 합니다; 받은 값: {value}",
    "assignment.rows.not_finite": "{row}행 {entry}번째 값은 유한해야 합니다; 받은 값: {value}",
}
