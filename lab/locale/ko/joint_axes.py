"""The joint-axes table and picture (lab.joint_axes, exercise 6), in Korean (the default); the
same keys and fields as ``lab/locale/en/joint_axes.py``."""

MESSAGES = {
    "joint_axes.title": "{name}: 관절 {n}개 ({kinds}), 관절 축 (기준 좌표계, m)",
    "joint_axes.header": " i  종류  축 위의 점 xanchor (m)          양의 방향 xaxis",
    "joint_axes.figure": "{name}: 관절 축 q1 … q{n}",
}
