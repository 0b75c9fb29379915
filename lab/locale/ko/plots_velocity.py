"""lab.plots_velocity: the titles, labels and legends of the velocity-kinematics figures (Korean).

Mathematics comes in as fields (``{det}`` = "$\\det J$"); units stay SI symbols (m, rad, s).
"""

MESSAGES = {
    # det J of the RRR over (q2, q3)
    "plots_velocity.det_title": "RRR 자코비안(Jacobian)의 행렬식 {det}\n({lengths}; {q1}에는 "
                                "무관)",
    "plots_velocity.det_colorbar": "{det} (m³)",
    "plots_velocity.singular_elbow": "특이점: {expr} (팔꿈치가 펴지거나 접힘)",
    "plots_velocity.singular_axis": "특이점: {expr} (P가 {z0} 축 위)",
    "plots_velocity.lecture_q": "강의의 형상 {q}",
    # manipulability ellipsoids along a path
    "plots_velocity.ellipsoid_title": "경로를 따라 본 조작성 타원체(manipulability ellipsoid)\n"
                                      "P + Δt·J q̇,  ‖q̇‖ = 1 rad/s,  Δt = {dt} s",
    "plots_velocity.path": "P의 경로",
    "plots_velocity.ellipsoid": "속도 타원체",
    "plots_velocity.arm": "팔 (s = {s})",
    "plots_velocity.w_title": "경로를 따른 조작성 {w}",
    "plots_velocity.w_xlabel": "경로 매개변수 s ($0 \\to 1$)",
    "plots_velocity.w_ylabel": "조작성 {w} (m$^3$/rad$^3$)",
    "plots_velocity.w_marks": "타원체를 그린 곳",
}
