"""Korean: the exercise checks' feedback (lab/grading/checks: answers.py and test_ex*.py)."""

MESSAGES = {
    # -- answers.py: 값을 비교하는 모든 사례
    "checks.tolerance": "허용 오차 {tol} (성분별 절대 오차)",
    "checks.max_error": "최대 오차 {err} > {tol}.",
    "checks.shape": "크기가 {shape}입니다. 기대한 크기는 {expected}입니다.",
    "checks.not_finite": "유한한 값이 아닙니다.",
    "checks.versus": "{a} 대 {b}",
    # -- 연습 1: 기본 회전, is_rotation_matrix
    "checks.ex1.shapes": "3×3 행렬이어야 하는데 크기가 {a}와 {b}입니다.",
    "checks.ex1.not_rotation": "AᵀA − I가 최대 {gram}, det A = {det}입니다: 회전 행렬은 "
                               "AᵀA = I이고 det A = +1이어야 합니다 ({tol}).",
    "checks.ex1.property_only": "AᵀA = I와 det A = +1은 성립하지만 A가 MuJoCo의 {func}와 "
                                "다릅니다: 성질은 행렬 자체가 맞을 때에만 점수가 됩니다.",
    "checks.ex1.inverse": "A(−x)는 역회전인 A(x)ᵀ와 같아야 합니다 ({tol}).",
    "checks.ex1.inverse_only": "A(−x) = A(x)ᵀ는 성립하지만 행렬이 MuJoCo의 것과 다릅니다: "
                               "성질은 행렬 자체가 맞을 때에만 점수가 됩니다.",
    "checks.ex1.one_bool": "True나 False 하나를 돌려주세요 (예: np.isclose가 아니라 "
                           "np.allclose).",
    "checks.ex1.rotation_rule": "회전 행렬은 정규직교(RᵀR = I, 허용 오차 약 1e-9)이고 "
                                "det R = +1입니다.",
    "checks.ex1.class_rotations": "회전 행렬",
    "checks.ex1.class_others": "그 밖의 행렬",
    "checks.ex1.matrix.identity": "단위 행렬",
    "checks.ex1.matrix.site": "MuJoCo site의 자세",
    "checks.ex1.matrix.half_turn": "반 바퀴 회전, diag(1, −1, −1)",
    "checks.ex1.matrix.off_1e-12": "1e-12만큼 어긋난 회전 행렬 (허용 오차 이내)",
    "checks.ex1.matrix.scaled": "1.001배 한 회전 행렬",
    "checks.ex1.matrix.reflection": "반사, diag(1, 1, −1) (det −1)",
    "checks.ex1.matrix.minus": "회전 행렬 R의 −R (det −1)",
    "checks.ex1.matrix.bumped": "성분 하나를 0.01 바꾼 회전 행렬",
    "checks.ex1.matrix.shear": "전단 행렬",
    "checks.ex1.matrix.zero": "영행렬",
    "checks.ex1.matrix.off_1e-4": "1e-4만큼 어긋난 회전 행렬",
    "checks.ex1.matrix.cyclic": "순환 치환 (det +1)",
    "checks.ex1.matrix.swap": "x와 y를 맞바꾼 치환 (det −1)",
    # -- 연습 3: 동차 변환 행렬
    "checks.ex3.inverse_is": "^{j} D_{i}의 역행렬은 ^{i} D_{j}, 즉 {i}에서 본 {j}의 "
                             "자세입니다",
    "checks.ex3.identity": "D · D⁻¹는 I여야 합니다 ({tol}).",
    "checks.ex3.identity_only": "D · D⁻¹ = I는 성립하지만 D⁻¹이 MuJoCo의 자세와 다릅니다: "
                                "성질은 값 자체가 맞을 때에만 점수가 됩니다.",
    "checks.ex3.product": "D = ^{j} D_{i}일 때 D · invert_homogeneous(D)",
    # -- 연습 5: RRR
    "checks.ex5.table_as_chain": "제출한 표를 DH 체인으로 만든 것, q = {q}, l = {l}",
    "checks.ex5.not_a_table": "제출한 표가 유한한 수로 된 3×4 표가 아닙니다.",
    "checks.ex5.table_frames": "제출한 표로 만든 좌표계가 {frame}부터 MuJoCo 모델과 "
                               "다릅니다 ({tol}).",
    "checks.ex5.frames_before": "{frame} 앞의 좌표계는 일치합니다. ⁰D_{k}를 보입니다",
    "checks.ex5.your_D3": "제출한 ⁰D_3",
    "checks.ex5.frames_shape": "제출한 좌표계의 크기가 (4, 4, 4)가 아니라 {shape}입니다.",
    "checks.ex5.tool_rule": "³r_3P = (l3, 0, 0)일 때 ⁰r_0P는 ⁰D_3 ³Z_P여야 합니다 ({tol}).",
    "checks.ex5.tool_only": "점은 제출한 ⁰D_3과 맞지만 둘 다 MuJoCo 모델의 것과 다릅니다: "
                            "일관성은 점 자체가 맞을 때에만 점수가 됩니다.",
}
