"""The joint-axes table and picture (lab.joint_axes, exercise 6), in English (``--lang en``);
the same keys and fields as ``lab/locale/ko/joint_axes.py``."""

MESSAGES = {
    "joint_axes.title": "{name}: {n} joints ({kinds}), joint axes (world frame, m)",
    "joint_axes.header": " i  kind  point on the axis xanchor (m)  positive sense xaxis",
    "joint_axes.figure": "{name}: joint axes q1 … q{n}",
}
