"""The joint axes of a MuJoCo model, as frame assignment reads them: a table and a picture.

Placing frames on a robot (the lecture's five steps, exercise 6) starts from its joint axes:
for joint i, a point on the axis line (MuJoCo's ``data.xanchor[i]``, world frame, m) and the
axis's positive sense (``data.xaxis[i]``, a unit vector: the sense in which q_i grows, for a
hinge by the right-hand rule). :func:`joint_axes` returns them at a configuration q, in qpos
order of the model's serial chain (:func:`lab.assignment.model_joints`, the grader's reading);
:func:`axes_table` prints them, :func:`plot_joint_axes` draws each axis as an arrow (solid for
a revolute joint, dashed for a prismatic one) labelled q1, q2, … with the links as grey lines
from the origin through the anchors; :func:`show_joint_axes` shows the table, MuJoCo's
rendering with its joint axes (:func:`lab.notebook.show_render`) and the arrows, as exercise 6
does for each robot.

``model``: a gallery name (``"scara"``, ``"stanford"``, ``"puma560"``, … :func:`lab.robots
.model_file`), an MJCF path or an ``MjModel``. The table's words come from :mod:`lab.locale`
(Korean by default). mujoco and matplotlib are imported when called, not with ``lab``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from lab.locale import say

__all__ = ["axes_table", "joint_axes", "plot_joint_axes", "show_joint_axes"]

#: How far the drawn axis line reaches on each side of its anchor, as a share of the model's
#: size (the extent of the origin, the anchors and the last body).
HALF_LENGTH = 0.3


def _model(model):
    import mujoco

    from lab import robots
    from lab.sim import load_model

    if isinstance(model, mujoco.MjModel):
        return model
    if isinstance(model, str) and not model.lstrip().startswith("<") and not Path(model).exists():
        return load_model(robots.model_file(model))
    return load_model(model)


def _name(m, title: str | None) -> str:
    """``title``, else the model's name (MJCF ``<mujoco model="…">``)."""
    if title is not None:
        return title
    return bytes(m.names).split(b"\0")[0].decode() or "model"  # names start with the model's


def _forward(model, q):
    """(MjModel, MjData after mj_forward at q, joint ids, kinds)."""
    import mujoco

    from lab.assignment import model_joints

    m = _model(model)
    ids, kinds = model_joints(m)
    d = mujoco.MjData(m)
    if q is not None:
        q = np.asarray(q, dtype=float).reshape(-1)
        if q.shape != (len(ids),):
            raise ValueError(f"q has {q.size} values; this model has {len(ids)} joints")
        if not np.all(np.isfinite(q)):
            raise ValueError(f"q must be finite; got {q.tolist()}")
        for j, value in zip(ids, q, strict=True):
            d.qpos[m.jnt_qposadr[j]] = value
    mujoco.mj_forward(m, d)
    return m, d, ids, kinds


def joint_axes(model, q=None) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """(anchors, directions, kinds) of the joint axes of ``model`` at ``q`` (default: the
    model's reference configuration, q = 0 for the gallery): anchors (n, 3), a point on each
    axis in the world frame (m, ``data.xanchor``); directions (n, 3), each axis's positive
    sense (unit, ``data.xaxis``); kinds "R" (hinge) or "P" (slide), joint 1 first.
    ``ValueError`` for a q of the wrong length or not finite."""
    _, d, ids, kinds = _forward(model, q)
    return np.array(d.xanchor[ids]), np.array(d.xaxis[ids]), list(kinds)


def axes_table(model, q=None, title: str | None = None) -> str:
    """The joint axes as text: a first line (``title``, default the model's name, the joint
    count and kinds), a header and one row per joint: i, kind, anchor (m), direction, rounded
    to 5 decimals (no −0)."""
    m, d, ids, kinds = _forward(model, q)
    lines = [say("joint_axes.title", name=_name(m, title), n=len(ids), kinds=" ".join(kinds)),
             say("joint_axes.header")]
    for i, (j, kind) in enumerate(zip(ids, kinds, strict=True), start=1):
        anchor = np.round(d.xanchor[j], 5) + 0.0
        axis = np.round(d.xaxis[j], 5) + 0.0
        lines.append(f"{i:2d}  {kind:>3}   {anchor!s:32} {axis}")
    return "\n".join(lines)


def plot_joint_axes(model, q=None, title: str | None = None, ax=None):
    """A 3-D figure of the joint axes of ``model`` at ``q``: each axis a line through its
    anchor (:data:`HALF_LENGTH` of the model's size each way) with an arrow in its positive
    sense, solid for "R", dashed for "P", labelled q1 … qn (labels of axes on one line are moved
    apart along it); the links a grey polyline from the world origin through the anchors to the
    last body; equal axis scales. Returns the figure (``ax``'s, when given)."""
    import matplotlib.pyplot as plt

    m, d, ids, kinds = _forward(model, q)
    anchors, axes = np.array(d.xanchor[ids]), np.array(d.xaxis[ids])
    last_body = d.xpos[m.jnt_bodyid[ids[-1]]]
    points = np.vstack([np.zeros(3), anchors, last_body])
    size = max(np.ptp(points, axis=0).max(), 0.2)
    half = HALF_LENGTH * size
    if ax is None:
        fig = plt.figure(figsize=(7, 6))
        ax = fig.add_subplot(projection="3d")
    ax.plot(*points.T, color="0.6", linewidth=4, solid_capstyle="round", zorder=1)
    ax.scatter(*anchors.T, color="k", s=18)
    colors = [plt.get_cmap("tab10")(k % 10) for k in range(len(ids))]
    used: list[np.ndarray] = []
    for j, (p, u) in enumerate(zip(anchors, axes, strict=True)):
        style = "--" if kinds[j] == "P" else "-"
        ax.plot(*np.array([p - half * u, p + half * u]).T, style, color=colors[j], linewidth=2.5)
        ax.quiver(*(p + 0.6 * half * u), *(0.4 * half * u), color=colors[j], linewidth=2.5,
                  arrow_length_ratio=0.45)
        place = p + 1.15 * half * u
        while any(np.linalg.norm(place - other) < 0.06 * size for other in used):
            place = place + 0.12 * size * u     # on an earlier axis's line: further out
        used.append(place)
        ax.text(*place, f"q{j + 1}", color=colors[j], fontsize=14)
    every = np.vstack([points, anchors + half * axes, anchors - half * axes, *used])
    centre = (every.max(0) + every.min(0)) / 2
    radius = np.ptp(every, axis=0).max() / 2 + 0.02
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre, strict=True):
        setter(c - radius, c + radius)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel(r"$x$ (m)")
    ax.set_ylabel(r"$y$ (m)")
    ax.set_zlabel(r"$z$ (m)")
    if title is not None:
        ax.set_title(title)
    return ax.figure


def show_joint_axes(model, q=None, title: str | None = None) -> None:
    """In a notebook: print :func:`axes_table`, show MuJoCo's rendering of ``model`` at ``q``
    with its joint axes and no frames (:func:`lab.notebook.show_render`), then
    :func:`plot_joint_axes` titled "<title>: 관절 축 q1 … qn" (``title`` default: the model's
    name)."""
    import matplotlib.pyplot as plt

    from lab.notebook import setup, show_render

    setup()
    m = _model(model)
    n = len(joint_axes(m, q)[2])
    print(axes_table(m, q, title))
    show_render(m, q, frames=False, labels=False, joint_axes=True)
    plot_joint_axes(m, q, say("joint_axes.figure", name=_name(m, title), n=n))
    plt.show()
