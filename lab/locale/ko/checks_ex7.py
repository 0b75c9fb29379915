"""Exercise 7 (the Jacobian, lab/grading/checks/test_ex7_jacobian.py): the likely mistakes that
lab.grading.diagnose_motion names, in Korean (the default); the same keys and fields as
``lab/locale/en/checks_ex7.py``.
"""

MESSAGES = {
    "checks_ex7.z_previous": "열 i를 z_{{i-1}}과 o_{{i-1}}로 만들었습니다: 관절 i가 "
                             "z_{{i-1}}을 중심으로 도는 표준 DH의 번호 매기기입니다. 강의의 "
                             "수정 DH에서는 관절 i가 B_i의 z축 z_i를 중심으로 돌므로"
                             "(notebooks/errata.md#e6) 열 i는 "
                             "[z_i × (p − o_i); z_i]입니다",
    "checks_ex7.cross_reversed": "외적의 순서가 거꾸로입니다: (p − o_i) × z_i = −z_i × (p − o_i)"
                                 "이고, 관절 i가 q̇_i = 1로 돌 때 p의 속도는 z_i × (p − o_i)입니다",
    "checks_ex7.end_frame": "자코비안을 마지막 좌표계에서 나타냈습니다(ⁿA_0 J): 행은 B_0에서 본 "
                            "속도여야 하고, ⁰D_i에서 읽은 z_i와 o_i가 바로 B_0의 성분입니다",
    "checks_ex7.angular_first": "각속도 행이 먼저 왔습니다: 이 실습의 순서는 [선속도; 각속도]입니다"
                                "(Modern Robotics는 [ω; v]로 씁니다)",
    "checks_ex7.tool_missing": "P가 아니라 B_3 원점의 자코비안입니다: P는 ³r_3P = (l3, 0, 0)에 "
                               "있습니다(notebooks/errata.md#e9)",
    "checks_ex7.transposed": "행렬이 전치되어 있습니다: 행 k는 속도의 k번째 성분, 열 i는 관절 i"
                             "(∂⁰r_0P/∂q_i)입니다",
}
