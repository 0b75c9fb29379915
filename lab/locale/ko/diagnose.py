"""The grader's "Likely mistake: …" findings (lab.grading.diagnose), in Korean (the default).

Templates for :meth:`str.format` (literal braces doubled: ``α_{{i-1}}``); the same keys and
fields as ``lab/locale/en/diagnose.py``. A finding is one part (``diagnose.one``) or two
(``diagnose.two``: 첫째, …. 둘째, ….); each part is a whole Korean clause that can end a sentence.
Particles after a field are invariant ones (에, 의) unless the field's values all end alike.
"""

MESSAGES = {
    # ---- the entry point and how parts become a sentence
    "diagnose.not_numbers": "함수가 숫자 배열이 아닌 값을 반환했습니다.",
    "diagnose.not_finite": "결과에 NaN이나 inf가 있습니다: 0으로 나누는 곳이 없는지, "
                           "arccos/arcsin에 [−1, 1]을 살짝 벗어난 값이 들어가지 않는지 "
                           "보세요(np.clip으로 잘라 주세요).",
    "diagnose.one": "{part}.",
    "diagnose.two": "실수가 두 가지입니다. 첫째, {first}. 둘째, {second}.",
    # ---- the lecture's active elementary matrices, as the feedback quotes them
    "diagnose.active.x": "A_x(α)는 2행 3열이 −sin α입니다",
    "diagnose.active.y": "A_y(β)는 1행 3열이 +sin β, 3행 1열이 −sin β입니다",
    "diagnose.active.z": "A_z(γ)는 1행 2열이 −sin γ입니다",
    # ---- units (the {angles} are one of the diagnose.angles.* phrases)
    "diagnose.angles.all": "각",
    "diagnose.angles.dh": "α와 θ",
    "diagnose.angles.joints": "관절 각 q",
    "diagnose.unit.radians": "{angles}에 np.radians(또는 math.radians)를 적용해 도(degree) "
                             "값처럼 다뤘습니다: 입력은 이미 라디안입니다",
    "diagnose.unit.degrees": "{angles}에 np.degrees를 적용해 도 단위 값을 cos/sin에 넣었습니다: "
                             "np.cos와 math.cos는 라디안을 받고, 입력도 라디안입니다",
    # ---- rotation matrices: one elementary matrix or a product of three
    "diagnose.rot.axis": "{right}축이 아니라 {wrong}축을 기준으로 회전했습니다: 강의의 {active}",
    "diagnose.rot.sequence": "강의의 {right_seq} 순서(ᴵA_K = {right}) 대신 {seq} 순서"
                             "({seq_product})를 썼습니다",
    "diagnose.rot.reverse": "회전을 역순({reversed})으로 곱했습니다: 움직이는 축을 중심으로 "
                            "한 회전은 적용하는 순서대로 왼쪽에서 오른쪽으로 곱하므로 "
                            "ᴵA_K = {right}입니다",
    "diagnose.rot.passive_all": "기본 회전 행렬이 전치된 수동(passive) 행렬입니다: 강의의 "
                                "능동(active) 행렬 A_x, A_y, A_z로 곱을 만드세요({active})",
    "diagnose.rot.passive_one": "곱 안의 A_{axis}가 전치되어 있습니다(능동 대신 수동 행렬이니 "
                                "rot_{axis}를 확인하세요): 강의의 {active}",
    "diagnose.rot.radians_one": "A_{axis}가 각을 도(degree) 값처럼 다룹니다(np.radians 적용, "
                                "rot_{axis}를 확인하세요): 각은 이미 라디안입니다",
    "diagnose.rot.degrees_one": "A_{axis}가 도 단위 값을 cos/sin에 넣습니다(np.degrees 적용, "
                                "rot_{axis}를 확인하세요): 각은 라디안입니다",
    "diagnose.rot.transpose": "행렬이 기대한 행렬의 전치입니다: 능동과 수동(active vs passive) "
                              "회전 행렬을 혼동했습니다. 강의의 {active}",
    "diagnose.euler.transpose": "행렬이 ᴵA_K의 전치, 곧 강의 자료에 인쇄된 ᴷA_I입니다"
                                "(notebooks/errata.md#e3): 열이 I에서 본 K의 축인 ᴵA_K = "
                                "A_z(ψ) A_x(ϑ) A_z(φ)를 반환하세요",
    "diagnose.cardan.transpose": "행렬이 ᴵA_K의 전치, 곧 강의의 수동(passive) 형태인 ᴷA_I입니다"
                                 "(notebooks/errata.md#e5): ᴵA_K = A_x(α) A_y(β) A_z(γ)를 "
                                 "반환하세요",
    # ---- angles from a matrix (Euler Z-X-Z and Cardan X-Y-Z)
    "diagnose.from_matrix.shape": "세 각 {names}를 shape (3,)으로 반환하세요; 반환한 값의 shape는 "
                                  "{shape}입니다",
    "diagnose.from_matrix.degrees": "각을 도(degree)로 반환했습니다: 라디안으로 반환하세요",
    "diagnose.from_matrix.sequence": "각이 {seq} 순서({seq_product})의 각입니다: 강의의 순서는 "
                                     "{right_seq}, ᴵA_K = {right}입니다",
    "diagnose.euler.from_matrix.range": "각이 R을 재현하지만 ϑ가 [0, π] 밖에 있습니다"
                                        "(ϑ = {theta}): sin ϑ ≥ 0인 해 ϑ = atan2(√(R13² + "
                                        "R23²), R33)를 택하고, 그 ϑ로 ψ, φ를 구하세요.",
    "diagnose.euler.from_matrix.transposed": "각이 R이 아니라 Rᵀ를 재현합니다: 전치 행렬(강의 "
                                             "자료에 인쇄된 ᴷA_I, notebooks/errata.md#e3)에서 "
                                             "각을 읽었습니다. 셋째 열이 (sψ sϑ, −cψ sϑ, cϑ)인 "
                                             "ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ)에서 읽으세요",
    "diagnose.euler.from_matrix.reversed": "각을 (φ, ϑ, ψ) 역순으로 반환했습니다: (ψ, ϑ, φ) "
                                           "순서로 반환하세요",
    "diagnose.euler.from_matrix.singular": "R이 특이점에 있습니다(sin ϑ = 0, 짐벌 잠김): {kind}만 "
                                           "정해지고, 0이 되는 성분 R13, R23, R31, R32의 "
                                           "atan2는 임의의 각을 줍니다. sin ϑ ≈ 0을 == 0이 "
                                           "아니라 허용 오차로 검출해 φ = 0으로 두고 "
                                           "ψ = atan2(R21, R11)로 구하세요.",
    "diagnose.cardan.from_matrix.range": "각이 R을 재현하지만 β가 [−π/2, π/2] 밖에 있습니다"
                                         "(β = {beta}): cos β ≥ 0인 해 β = atan2(R13, "
                                         "√(R11² + R12²))를 택하고, 그 β로 α, γ를 구하세요.",
    "diagnose.cardan.from_matrix.transposed": "각이 R이 아니라 Rᵀ를 재현합니다: 전치 행렬(강의의 "
                                              "수동 형태 ᴷA_I, notebooks/errata.md#e5)에서 각을 "
                                              "읽었습니다. 셋째 열이 (sβ, −sα cβ, cα cβ)인 "
                                              "ᴵA_K = A_x(α) A_y(β) A_z(γ)에서 읽으세요",
    "diagnose.cardan.from_matrix.reversed": "각을 (γ, β, α) 역순으로 반환했습니다: (α, β, γ) "
                                            "순서로 반환하세요",
    "diagnose.cardan.from_matrix.zxz": "Z-X-Z 오일러 각의 공식을 썼습니다: 반환한 각은 "
                                       "A_z(α) A_x(β) A_z(γ) = R을 만족하는 오일러 각입니다. "
                                       "카르단 각은 ᴵA_K = A_x(α) A_y(β) A_z(γ)의 각이고, 이 "
                                       "행렬의 첫째 행은 (cβ cγ, −cβ sγ, sβ), 셋째 열은 "
                                       "(sβ, −sα cβ, cα cβ)입니다",
    "diagnose.cardan.from_matrix.singular": "R이 특이점에 있습니다(cos β = 0, 짐벌 잠김): {kind}만 "
                                            "정해지고, 0이 되는 성분 R11, R12, R23, R33의 "
                                            "atan2는 임의의 각을 줍니다. cos β ≈ 0을 == 0이 "
                                            "아니라 허용 오차로 검출해 γ = 0으로 두고 "
                                            "α = atan2(R32, R22)로 구하세요.",
    # ---- angle rates from ω_K
    "diagnose.rates.radians": "각에 np.radians를 적용해 도(degree) 값처럼 다뤘습니다: 입력은 이미 "
                              "라디안입니다.",
    "diagnose.rates.degrees": "각에 np.degrees를 적용해 도 단위 값을 cos/sin에 넣었습니다: 입력은 "
                              "라디안입니다.",
    "diagnose.euler.rates.reversed": "변화율을 (φ̇, ϑ̇, ψ̇) 역순으로 반환했습니다. 이것은 강의 "
                                     "행렬의 행 순서입니다(notebooks/errata.md#e4): 각의 순서 "
                                     "(ψ̇, ϑ̇, φ̇)대로 반환하세요.",
    "diagnose.euler.rates.world": "관성 좌표계 I에서 표현한 ω에 대한 변화율을 구했습니다: "
                                  "ω_body는 물체 좌표계 K에서 표현한 각속도입니다"
                                  "(notebooks/errata.md#e4).",
    "diagnose.euler.rates.transposed": "강의의 변화율 행렬을 전치해서 썼습니다.",
    "diagnose.euler.rates.transposed_reversed": "강의의 변화율 행렬을 전치해서 썼고, "
                                                "결과도 (φ̇, ϑ̇, ψ̇) 역순으로 반환했습니다.",
    "diagnose.cardan.rates.reversed": "변화율을 (γ̇, β̇, α̇) 역순으로 반환했습니다: 각의 순서 "
                                      "(α̇, β̇, γ̇)대로 반환하세요.",
    "diagnose.cardan.rates.world": "관성 좌표계 I에서 표현한 ω에 대한 변화율을 구했습니다: "
                                   "ω_body는 물체 좌표계 K에서 표현한 각속도이고, ω_K = "
                                   "ᴵA_Kᵀ ω_I입니다.",
    "diagnose.cardan.rates.zxz": "Z-X-Z 오일러 각의 변화율 공식을 썼습니다: 카르단 X-Y-Z 각의 "
                                 "변화율은 α̇ = (cγ ω_x − sγ ω_y)/cβ, β̇ = sγ ω_x + cγ ω_y, "
                                 "γ̇ = ω_z − sβ α̇이며, 특이점은 sin β = 0이 아니라 cos β = 0입니다.",
    "diagnose.cardan.rates.transposed": "변화율 행렬 (α̇, β̇, γ̇) = M(β, γ) ω_K의 M을 전치해서 "
                                        "썼습니다.",
    # ---- is_rotation_matrix
    "diagnose.is_rotation.not_orthonormal": "정규직교가 아닌 행렬을 회전 행렬로 받아들였습니다"
                                            "(max |RᵀR − I| = {gram}): RᵀR = I를 작은 허용 "
                                            "오차(예: 1e-9)로 검사하세요.",
    "diagnose.is_rotation.reflection": "det R = −1인 정규직교 행렬, 곧 반사를 받아들였습니다: "
                                       "회전 행렬은 det R = +1이어야 합니다.",
    "diagnose.is_rotation.rejected": "회전 행렬을 거부했습니다(max |RᵀR − I| = {gram}, det R = "
                                     "{det}): 부동소수점 회전 행렬은 반올림 오차 안에서만 "
                                     "정규직교이므로 ==로 비교하지 말고 허용 오차(예: "
                                     "np.allclose나 1e-9)로 비교하세요.",
    # ---- homogeneous transforms
    "diagnose.homogeneous.transposed": "행렬이 기대한 행렬의 전치입니다: ʲr_ji는 마지막 열에, "
                                       "[0 0 0 1]은 마지막 행에 들어갑니다.",
    "diagnose.homogeneous.bottom": "마지막 행은 [0 0 0 1]이어야 합니다; 제출한 행렬은 {row}입니다.",
    "diagnose.homogeneous.block_transposed": "회전 블록이 A의 전치입니다: D = [[A, r], "
                                             "[0 0 0 1]]입니다.",
    "diagnose.invert.whole": "4×4 행렬 전체를 전치했습니다: 전치하는 것은 회전 블록뿐이고, "
                             "역행렬의 병진은 −Aᵀ r이며, 마지막 행은 [0 0 0 1] 그대로입니다.",
    "diagnose.invert.unrotated": "역행렬의 병진은 −r이 아니라 −Aᵀ r입니다: 원점의 위치도 다른 "
                                 "좌표계로 회전해 옮겨야 합니다.",
    "diagnose.invert.not_transposed": "역행렬의 병진은 −A r이 아니라 −Aᵀ r입니다.",
    "diagnose.invert.sign": "역행렬의 병진은 −Aᵀ r입니다: 음의 부호가 빠졌습니다.",
    "diagnose.invert.only_negated": "역행렬의 회전 블록은 Aᵀ(A⁻¹ = Aᵀ), 병진은 −Aᵀ r입니다: r의 "
                                    "부호만 바꿨습니다.",
    "diagnose.invert.kept_a": "역행렬의 회전 블록은 Aᵀ입니다(A⁻¹ = Aᵀ): A를 그대로 두었습니다.",
    # ---- DH link transforms, the RRR's table, frames and tool point
    "diagnose.dh.standard": "이것은 표준 DH 행렬입니다(Spong: Rot_z(θ) Trans_z(d) Trans_x(a) "
                            "Rot_x(α), 곱의 순서가 반대): 강의의 링크 변환은 수정 DH(Craig) "
                            "행렬 Rot_x(α_{{i-1}}) Trans_x(a_{{i-1}}) Rot_z(θ_i) Trans_z(d_i)"
                            "입니다",
    "diagnose.dh.swapped": "a와 d를 바꿔 넣었습니다: a_{{i-1}}은 x_{{i-1}}을 따라 잰 거리(마지막 "
                           "열의 1행), d_i는 z_i를 따라 잰 오프셋입니다",
    "diagnose.dh.alpha_sign": "α의 부호가 뒤집혔습니다(Rot_x가 강의 행렬의 전치입니다): "
                              "Rot_x(α) = [[1, 0, 0], [0, cos α, −sin α], [0, sin α, cos α]]"
                              "이므로 링크 변환의 (2, 3) 성분은 −sin α_{{i-1}}입니다",
    "diagnose.dh.theta_sign": "θ의 부호가 뒤집혔습니다(Rot_z가 강의 행렬의 전치입니다): "
                              "Rot_z(θ)는 1행 2열이 −sin θ입니다",
    "diagnose.dh.transposed": "행렬이 링크 변환의 전치입니다: 병진은 마지막 열에 들어갑니다.",
    "diagnose.table.rows": "(α_{{i-1}}, a_{{i-1}}, d_i, θ_i 오프셋)",
    "diagnose.table.alpha_sign": "α_1의 부호가 뒤집혔습니다: B_2는 B_1을 x_1에 대해 α_1 = −π/2만큼 "
                                 "돌린 좌표계이므로, 강의 DH 표의 2행은 −π/2로 시작합니다.",
    "diagnose.table.swapped": "a와 d가 바뀌었습니다: 열은 {rows}이고, l은 x_2를 따라 잰 거리 "
                              "a_2입니다(3행 2열).",
    "diagnose.table.degrees": "α를 도(degree)로 적었습니다: DH 표는 라디안입니다(−90이 아니라 "
                              "−π/2).",
    "diagnose.table.shifted": "행이 하나씩 밀렸습니다. 표준 DH의 번호 매기기(i행에 α_i, "
                              "a_i)입니다: 강의의 수정 DH 표는 i행에 {rows}를 두며, 관절 1의 행 "
                              "[0, 0, 0, 0]으로 시작합니다.",
    "diagnose.table.standard_order": "열이 표준 DH의 순서 (θ, d, a, α)입니다: 강의 DH 표의 행은 "
                                     "{rows}입니다.",
    "diagnose.rrr.standard": "모든 링크에 표준 DH 행렬을 썼습니다(Spong: Rot_z(θ) Trans_z(d) "
                             "Trans_x(a) Rot_x(α), 곱의 순서가 반대): 강의의 링크 변환은 수정 "
                             "DH(Craig) 행렬 Rot_x(α_{{i-1}}) Trans_x(a_{{i-1}}) Rot_z(θ_i) "
                             "Trans_z(d_i)입니다",
    "diagnose.rrr.alpha_sign": "α_1의 부호가 뒤집혔습니다: 강의 DH 표에서 α_1 = −π/2입니다(2행)",
    "diagnose.rrr.swapped": "3행에서 a와 d를 바꿔 넣었습니다: l은 d_3이 아니라 x_2를 따라 잰 "
                            "a_2입니다",
    "diagnose.rrr.theta_sign": "관절 각의 부호가 반대로 들어갑니다(Rot_z가 강의 행렬의 전치입니다: "
                               "Rot_z(θ)는 1행 2열이 −sin θ입니다)",
    "diagnose.rrr.links": "링크 변환 ⁱ⁻¹D_i를 그대로 반환했습니다: 좌표계는 그것들을 차례로 곱한 "
                          "⁰D_i = ⁰D_1 ¹D_2 … ⁱ⁻¹D_i입니다(⁰D_0 = I)",
    "diagnose.rrr.reverse": "링크 변환을 역순(¹D_2 ⁰D_1 …)으로 곱했습니다: 연쇄는 왼쪽에서 "
                            "오른쪽으로 곱하며, ⁰D_i = ⁰D_{{i-1}} ⁱ⁻¹D_i입니다",
    "diagnose.rrr.three_frames": "좌표계 네 개, ⁰D_0(단위 행렬), ⁰D_1, ⁰D_2, ⁰D_3을 shape "
                                 "(4, 4, 4)로 반환하세요; 세 개만 반환했습니다.",
    "diagnose.tool.missing": "공구 오프셋이 빠졌습니다: 반환한 ⁰r_03은 B_3의 원점으로, q_3이 "
                             "바뀌어도 움직이지 않습니다(notebooks/errata.md#e9). P는 B_3에서 "
                             "³r_3P = (l3, 0, 0)에 있으므로 ⁰r_0P = ⁰r_03 + ⁰A_3 ³r_3P입니다",
    "diagnose.tool.along_z": "공구 오프셋 ³r_3P = (l3, 0, 0)은 z_3이 아니라 x_3 방향입니다",
    "diagnose.tool.along_y": "공구 오프셋 ³r_3P = (l3, 0, 0)은 y_3이 아니라 x_3 방향입니다",
    "diagnose.tool.unrotated": "공구 오프셋을 B_0으로 회전해 옮겨야 합니다: ⁰r_0P = ⁰r_03 + "
                               "³r_3P가 아니라 ⁰r_03 + ⁰A_3 ³r_3P입니다",
    "diagnose.tool.swapped": "l과 l3을 바꿔 넣었습니다: l = a_2는 관절 2와 3 사이의 링크, l3은 "
                             "x_3 방향의 공구 오프셋입니다",
    # ---- generic findings (what is wrong with a rotation or a homogeneous transform)
    "diagnose.sign.one": "{row}행 {column}열 성분의 부호가 틀렸습니다",
    "diagnose.sign.many": "(행, 열) {cells} 성분의 부호가 틀렸습니다",
    "diagnose.what.matrix": "행렬",
    "diagnose.what.block": "회전 블록",
    "diagnose.what.block_frame": "회전 블록(좌표계 {frame})",
    "diagnose.generic.transpose": "{what}이 기대한 것의 전치입니다: 능동과 수동(active vs "
                                  "passive) 회전 행렬을 혼동했습니다({active})",
    "diagnose.generic.not_orthonormal": "{what}이 정규직교가 아니므로(max |RᵀR − I| = {gram}) "
                                        "회전 행렬이 아닙니다; {signs}",
    "diagnose.generic.not_orthonormal_check": "{what}이 정규직교가 아니므로(max |RᵀR − I| = "
                                              "{gram}) 회전 행렬이 아닙니다: 각 성분과 sin의 "
                                              "부호를 강의의 식과 대조해 보세요",
    "diagnose.generic.reflection": "{what}의 행렬식이 −1입니다: 정규직교이지만 회전이 아니라 "
                                   "반사입니다(회전 행렬은 정규직교이고 det = +1); {signs}",
    "diagnose.generic.reflection_check": "{what}의 행렬식이 −1입니다: 정규직교이지만 회전이 "
                                         "아니라 반사입니다(회전 행렬은 정규직교이고 det = +1). "
                                         "sin의 부호를 강의의 식과 대조해 보세요",
    "diagnose.generic.other_rotation": "{what}이 회전 행렬이기는 하지만 기대한 회전이 아닙니다; "
                                       "{signs}",
    "diagnose.generic.shape": "결과의 shape가 {got}입니다; 기대한 shape는 {expected}입니다.",
    "diagnose.generic.bottom": "마지막 행은 [0 0 0 1]이어야 합니다; 제출한 값은 {row}입니다.",
    "diagnose.generic.bottom_frame": "마지막 행은 [0 0 0 1]이어야 합니다(좌표계 {frame}); 제출한 "
                                     "값은 {row}입니다.",
    # ---- exercise 6: the first wrong frame and lab.assignment's reason
    "diagnose.frame": "좌표계 B_{frame}: {reason}.",
}
