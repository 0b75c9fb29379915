"""lab.plots: the titles, axis labels, legends and notes of the lecture's figures (Korean).

Mathematics comes in as fields (``{a}`` = "$a_{i-1}$"), so the templates need no escaped
braces; units stay SI symbols (m, rad, rad/s).
"""

MESSAGES = {
    # frames and chains
    "plots.axis": "{axis}축",
    "plots.links": "링크",
    "plots.unit_rad": "rad",
    "plots.unit_rad_m": "rad, m",
    "plots.chain_title": "형상 q = ({values}) {unit}에서의 DH 좌표계",
    # the DH parameters drawn on the robot
    "plots.joint_axis": "{z} (관절 {i})",
    "plots.dh_title": "형상 q = ({values}) {unit}에서의 수정 DH 파라미터{source}",
    "plots.dh_converted": " (표준 DH 표에서 변환)",
    "plots.legend_a": "{x} 방향의 {a}",
    "plots.legend_d": "{z} 방향의 {d}",
    "plots.legend_alpha": "{x}축을 중심으로 한 회전 {alpha}",
    "plots.legend_theta": "{z}축을 중심으로 한 회전 {theta}",
    "plots.legend_joint_axis": "관절 축 {z}",
    "plots.dh_table_note": "길이는 m, 각도는 rad;\n값이 0인 파라미터는 그리지 않습니다",
    # angle-rate singularities
    "plots.rate_zero": " (= 0, 로그 축에는 없음)",
    "plots.rate_norm": "변화율의 크기(노름)",
    "plots.rate_overlay": "{expr} ({source}), {c}",
    "plots.source_lecture": "강의",
    "plots.source_derived": "실습에서 유도, 정오표 5",  # errata.md#e5
    "plots.singular": "특이점: {expr}",
    "plots.rate_ylabel": "|각도 변화율| (rad/s)",
    "plots.euler_title": "Z-X-Z 오일러 각의 변화율: 물체 좌표계의 일정한 $\\omega$ = {omega} rad/s",
    "plots.cardan_title": "X-Y-Z 카르단 각의 변화율: 물체 좌표계의 일정한 $\\omega$ = "
                          "{omega} rad/s",
    "plots.rate_sub": "{params}: {a}와 {b}가 {like}처럼 커집니다",
    # gimbal lock: the rank of the angular Jacobian
    "plots.closed_form": "닫힌 식 {expr}, 1",
    "plots.rank_2": "랭크 2\n({angle} = {value})",
    "plots.rank_3": "랭크 3",
    "plots.sv_ylabel": "{J}의 특이값 (무차원)",
    "plots.seq_zxz": "Z-X-Z 오일러",
    "plots.seq_xyz": "X-Y-Z 카르단",
    "plots.gimbal_title": "{seq} 짐벌: K의 각속도 자코비안의 특이값\n"
                          "MuJoCo mj_jacSite, q = {q}; y축은 선형",
    # workspace and the check against MuJoCo
    "plots.base": "기준 좌표계 {b}",
    "plots.base_top": "기준 좌표계",
    "plots.workspace_title": "{point}의 작업 공간: 무작위 형상 {n}개",
    "plots.top_view": "위에서 본 모습 (x-y 평면)",
    "plots.position_error": "위치 오차 (m)",
    "plots.rotation_error": "자세 오차 (rad)",
    "plots.tolerance": "허용 오차 {tol} (m 또는 rad)",
    "plots.exact_zero": "오차 0 ({floor}에 그림)",
    "plots.errors_xlabel": "좌표계 (DH 좌표계 {b}와 공구 점)",
    "plots.errors_ylabel": "오차 (m 또는 rad; 0은 {floor}에 그림)",
    "plots.errors_title": "DH 사슬 대 MuJoCo 모델{model}: 좌표계마다의 오차\n"
                          "형상 {n}개; 최대 {worst} m 또는 rad",
    # the gimbal-lock animation
    "plots.gimbal_axis": "{name} 축",
    "plots.body_x": "물체의 {x}",
    "plots.unit_vectors": "{axis} (단위 벡터)",
    "plots.lock_head": "{seq} 짐벌: {middle} = {value} rad",
    "plots.lock_tail": "짐벌 잠김(gimbal lock): {a} 축과 {b} 축이 일치",
    "plots.angle_tail": "{a} 축과 {b} 축 사이의 각: {angle}°",
}
