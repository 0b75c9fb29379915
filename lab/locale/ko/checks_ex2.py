"""Exercise 2's checks (lab/grading/checks/test_ex2_euler.py): their notes, case labels and
inputs, in Korean (the default); the same keys and fields as ``lab/locale/en/checks_ex2.py``.
"""

MESSAGES = {
    "checks_ex2.input.from_matrix": "{func}(R = 짐벌을 {label} {angles}에 두었을 때의 K)",
    "checks_ex2.label.angles": "각",
    "checks_ex2.label.singular": "특이점의 각",
    "checks_ex2.label.nearly_singular": "특이점에 가까운 각",
    "checks_ex2.three_angles": "유한한 세 각 {names}, 곧 shape (3,)의 값을 기대했지만 shape "
                               "{shape}인 값을 받았습니다.",
    "checks_ex2.off_r": "반환한 각 {angles}: 이 각을 짐벌에 설정하면 R과 {error}만큼 다른 "
                        "행렬이 나옵니다({tolerance}).",
    "checks_ex2.euler_range": "ϑ = {theta}: ϑ는 [0, π] 안에 있어야 합니다.",
    "checks_ex2.cardan_range": "β = {beta}: β는 [−π/2, π/2] 안에 있어야 합니다.",
    "checks_ex2.three_rates": "세 변화율 {names}, 곧 shape (3,)의 값을 기대했지만 shape "
                              "{shape}인 값을 받았습니다.",
    "checks_ex2.jacobian": "반환한 변화율을 MuJoCo의 물체 좌표계 자코비안으로 옮기면 ω_K = "
                           "{mapped}입니다: 주어진 ω_K는 {omega}입니다(오차 {error}, "
                           "{tolerance}).",
    "checks_ex2.raises": "ValueError 발생",
    "checks_ex2.returns": "변화율 반환",
    "checks_ex2.raised": "{name} 발생",
    "checks_ex2.class.singular": "특이점의 각(예외를 내야 함)",
    "checks_ex2.class.regular": "특이점이 아닌 각(변화율을 반환해야 함)",
    "checks_ex2.euler_exists": "sin ϑ = {value}에서는 변화율이 존재합니다: sin ϑ = 0일 때만"
                               "(|sin ϑ|가 작은 허용 오차보다 작을 때만) 예외를 내세요.",
    "checks_ex2.cardan_exists": "cos β = {value}에서는 변화율이 존재합니다: cos β = 0일 때만"
                                "(|cos β|가 작은 허용 오차보다 작을 때만) 예외를 내세요.",
    "checks_ex2.wrong_error": "특이점에서는 ValueError를 내세요: 낸 예외는 {name}입니다.",
    "checks_ex2.euler_must_raise": "sin ϑ = 0(ϑ = 0 또는 π)에서는 변화율이 한없이 커집니다"
                                   "(1/sin ϑ): |sin ϑ|를 작은 허용 오차와 비교해 ValueError를 "
                                   "내세요(sin π는 0이 아니라 1.2e-16입니다).",
    "checks_ex2.cardan_must_raise": "cos β = 0(β = ±π/2)에서는 변화율이 한없이 커집니다"
                                    "(1/cos β): |cos β|를 작은 허용 오차와 비교해 ValueError를 "
                                    "내세요(cos(π/2)는 0이 아니라 6.1e-17입니다).",
}
