"""Figures for the lecture: DH frames, Euler/Cardan rate singularities, gimbal lock, workspace,
and the frame-by-frame check against MuJoCo.

Every plotting function takes an optional matplotlib ``ax`` (a new figure if None) and returns
the :class:`matplotlib.figure.Figure` it drew on. Figures are sized for slides: fonts of 12 pt
or more, labelled axes with units, titles and legends. Colours follow the lecture's triads:
x red, y green, z blue. Angles are in radians, lengths in metres.

:func:`save_all` writes every figure (PNG and SVG) and the gimbal-lock GIF; it is what
``python -m lab plots`` runs. Titles, labels and legends are in the student's language
(:mod:`lab.locale`, Korean by default), drawn with the Hangul font of :mod:`lab.fonts`. Only this
module and :mod:`lab.fonts` import matplotlib, and ``import lab`` imports neither.
"""

from __future__ import annotations

import contextlib
import functools
import math
import re
from pathlib import Path

import matplotlib as mpl
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.lines import Line2D
from matplotlib.ticker import MaxNLocator

from lab.dh import Chain, format_angle
from lab.fonts import LATIN_FAMILY, fit_fonts, korean_font_added
from lab.locale import say
from lab.rotations import (
    cardan_xyz_rates,
    euler_zxz_rates,
    rot_x,
    rot_y,
    rot_z,
    rotation_angle,
)
from lab.transforms import check_transform

__all__ = [
    "animate_gimbal_lock",
    "dh_parameters",
    "dh_view",
    "draw_frame",
    "illustrative_q",
    "origins_seen_apart",
    "plot_cardan_rates",
    "plot_chain",
    "plot_dh_parameters",
    "plot_euler_rates",
    "plot_frame_errors",
    "plot_gimbal_singular_values",
    "plot_workspace",
    "save_all",
]

#: Font sizes (pt) for slides; nothing is drawn smaller than 12 pt.
FONT = {"text": 13, "title": 15, "label": 14, "tick": 12, "legend": 12}

_RC = {
    "font.size": FONT["text"],
    "axes.titlesize": FONT["title"],
    "axes.labelsize": FONT["label"],
    "xtick.labelsize": FONT["tick"],
    "ytick.labelsize": FONT["tick"],
    "legend.fontsize": FONT["legend"],
    "legend.title_fontsize": FONT["legend"],
    "figure.titlesize": FONT["title"],
    "axes.grid": False,
    "savefig.bbox": "tight",
}

#: The lecture's triad colours.
AXIS_COLOURS = ("tab:red", "tab:green", "tab:blue")
#: The gimbal models' ring colours (outer, middle, inner/body), as in models/gimbal_*.xml.
GIMBAL_COLOURS = ((0.85, 0.3, 0.25), (0.25, 0.6, 0.3), (0.2, 0.4, 0.85))
#: Exact zeros are drawn at this value on log axes (and the axis label says so).
ERROR_FLOOR = 1e-17

_GIMBALS = {
    # which: (angle names, mathtext names, middle-angle range, singular middle angles)
    "zxz": (("ψ", "ϑ", "φ"), (r"\psi", r"\vartheta", r"\varphi"), (0.0, math.pi),
            (0.0, math.pi)),
    "xyz": (("α", "β", "γ"), (r"\alpha", r"\beta", r"\gamma"), (-math.pi / 2, math.pi / 2),
            (-math.pi / 2, math.pi / 2)),
}


# ---------------------------------------------------------------------------------------------
# helpers
# ---------------------------------------------------------------------------------------------


@contextlib.contextmanager
def _slide_style():
    """Set the slide-size style for the block and restore exactly those keys afterwards.

    Not ``plt.rc_context``: that restores *every* rcParam, so when the first figure of a
    Jupyter session is drawn inside it, leaving it also resets ``interactive`` (set while the
    inline backend was being chosen) and inline display stops.
    """
    rc = dict(_RC)
    if korean_font_added():
        rc["font.family"] = list(LATIN_FAMILY)  # fit_fonts gives Hangul texts KOREAN_FAMILY
    saved = {key: mpl.rcParams[key] for key in rc}
    mpl.rcParams.update(rc)
    try:
        yield
    finally:
        mpl.rcParams.update(saved)


def _styled(func):
    """Run a plotting function with the slide-size fonts (without touching global rcParams)."""

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        with _slide_style():
            fig = func(*args, **kwargs)
            fit_fonts(fig)
        return fig

    return wrapper


def _check_which(which) -> str:
    if which not in _GIMBALS:
        raise ValueError(f"which must be 'zxz' (Euler Z-X-Z) or 'xyz' (Cardan X-Y-Z); "
                         f"got {which!r}")
    return which


def _axes_2d(ax, figsize=(9.0, 5.6)):
    if ax is None:
        fig = plt.figure(figsize=figsize, layout="constrained")
        return fig, fig.add_subplot()
    if getattr(ax, "name", None) == "3d":
        raise ValueError("this plot needs a 2-D axes; got a 3-D one")
    return ax.figure, ax


def _axes_3d(ax, figsize=(8.0, 7.0)):
    if ax is None:
        fig = plt.figure(figsize=figsize)
        return fig, fig.add_subplot(projection="3d")
    _require_3d(ax)
    return ax.figure, ax


def _require_3d(ax) -> None:
    if getattr(ax, "name", None) != "3d":
        raise ValueError("this plot needs a 3-D axes: fig.add_subplot(projection='3d')")


def _ticks(ax) -> None:
    ax.tick_params(labelsize=FONT["tick"])


def _label_3d(ax) -> None:
    ax.set_xlabel("x (m)", labelpad=10)
    ax.set_ylabel("y (m)", labelpad=10)
    ax.set_zlabel("z (m)", labelpad=10)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(5))
    _ticks(ax)


def _equal_3d(ax, points, margin: float) -> None:
    """Equal scales on the three axes around ``points`` (k, 3), with ``margin`` (m) to spare."""
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    lo, hi = points.min(axis=0), points.max(axis=0)
    centre = 0.5 * (lo + hi)
    half = 0.5 * float(np.max(hi - lo)) + margin
    for setter, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre, strict=True):
        setter(c - half, c + half)
    ax.set_box_aspect((1, 1, 1))


def _tex(name: str) -> str:
    """A frame name in the lecture's notation: "B3" -> $B_{3}$, "P" -> $P$, "flange" as is."""
    m = re.fullmatch(r"([A-Za-z]+)(\d+)", name)
    if m:
        return f"${m.group(1)}_{{{m.group(2)}}}$"
    return f"${name}$" if re.fullmatch(r"[A-Za-z]", name) else name


def _pi_ticks(ax, lo: float, hi: float, step: float = math.pi / 4) -> None:
    """x ticks at multiples of ``step`` (a fraction of π), labelled 0, π/4, π/2, …"""
    k0, k1 = math.ceil(lo / step - 1e-9), math.floor(hi / step + 1e-9)
    ticks = [k * step for k in range(k0, k1 + 1)]
    labels = []
    for t in ticks:
        frac = t / math.pi
        num, den = round(frac * 4), 4
        g = math.gcd(abs(num), den) or 1
        num, den = num // g, den // g
        if num == 0:
            labels.append("0")
            continue
        sign = "−" if num < 0 else ""
        top = "π" if abs(num) == 1 else f"{abs(num)}π"
        labels.append(f"{sign}{top}" if den == 1 else f"{sign}{top}/{den}")
    ax.set_xticks(ticks, labels)


# ---------------------------------------------------------------------------------------------
# frames and chains
# ---------------------------------------------------------------------------------------------


@_styled
def draw_frame(ax, D, name=None, length: float = 0.1, linewidth: float = 2.5,
               fontsize: float = FONT["text"]):
    """Draw the pose ``D`` (4×4, ʷD_i) on the 3-D axes ``ax`` as an RGB triad, labelled ``name``.

    The arrows are the columns of the rotation block, i.e. the frame's x (red), y (green) and
    z (blue) axes in the plot's frame, ``length`` metres long, from the frame's origin ʷr_wi.
    Returns the Figure.
    """
    _require_3d(ax)
    D = check_transform(D, "D")
    if D.shape != (4, 4):
        raise ValueError(f"D must be one 4×4 pose; got shape {D.shape}")
    if not (isinstance(length, int | float) and math.isfinite(length) and length > 0):
        raise ValueError(f"length must be a positive number of metres; got {length!r}")
    origin = D[:3, 3]
    for k, colour in enumerate(AXIS_COLOURS):
        axis = D[:3, k] * length
        ax.quiver(*origin, *axis, color=colour, linewidth=linewidth, arrow_length_ratio=0.18)
    if name:
        offset = -0.35 * length * D[:3, :3].sum(axis=1) / math.sqrt(3)
        ax.text(*(origin + offset), str(name), fontsize=max(fontsize, 12), ha="center",
                va="center")
    return ax.figure


def _triad_legend(ax, extra=()):
    handles = [Line2D([], [], color=c, lw=3, label=say("plots.axis", axis=a))
               for c, a in zip(AXIS_COLOURS, "xyz", strict=True)]
    ax.legend(handles=[*handles, *extra], loc="upper left", fontsize=FONT["legend"])


@_styled
def plot_chain(chain: Chain, q, ax=None, tool: bool = True, frame_length: float | None = None,
               title: str | None = None):
    """The chain at ``q``: links between consecutive frame origins, a triad for every frame.

    Frames B_0 … B_n come from :meth:`lab.dh.Chain.frames` (ᵂD_i; with the default base these
    are the lecture's ⁰D_i), and, with ``tool=True`` and a chain that has one, the tool frame
    ᵂD_n ⁿD_T labelled ``chain.tool_name`` (the RRR's P). Frames whose origins coincide share
    one label (for the RRR, B_0, B_1 and B_2 all sit at the shoulder). ``frame_length`` is the
    triads' length in metres (default a fifth of the chain's size). Equal axis scales, in m.
    Returns the Figure.
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a lab.dh.Chain; got {type(chain).__name__}")
    q = chain.check_q(q)
    if q.ndim != 1:
        raise ValueError(f"plot_chain takes one configuration q of shape ({chain.n},); "
                         f"got shape {q.shape}")
    fig, ax = _axes_3d(ax)
    frames = chain.frames(q)
    poses = list(zip(chain.frame_names, frames, strict=True))
    if tool and chain.tool is not None:
        poses.append((chain.tool_name, frames[-1] @ chain.tool))
    origins = np.array([D[:3, 3] for _, D in poses])
    size = float(np.max(np.ptp(origins, axis=0)))
    size = size if size > 1e-9 else 1.0
    length = 0.2 * size if frame_length is None else float(frame_length)

    ax.computed_zorder = False  # labels (zorder 10) stay readable on top of the triads
    ax.plot(*origins.T, color="0.3", lw=5, solid_capstyle="round", zorder=0.5)
    ax.scatter(*origins.T, color="black", s=30, depthshade=False)
    # one label per group of coinciding origins
    groups: list[tuple[np.ndarray, list[str], np.ndarray]] = []
    for name, D in poses:
        draw_frame(ax, D, None, length=length)
        for origin, names, _ in groups:
            if np.linalg.norm(origin - D[:3, 3]) < 1e-9 * size:
                names.append(name)
                break
        else:
            groups.append((D[:3, 3], [name], D))
    for origin, names, D in groups:
        offset = -0.8 * length * D[:3, :3].sum(axis=1) / math.sqrt(3)
        ax.text(*(origin + offset), ", ".join(_tex(n) for n in names), fontsize=FONT["label"],
                ha="center", va="center", zorder=10,
                bbox={"boxstyle": "round,pad=0.2", "fc": "white", "ec": "none", "alpha": 0.75})
    _equal_3d(ax, origins, margin=1.3 * length)
    _label_3d(ax)
    ax.view_init(elev=22, azim=-55)
    if title is None:
        unit = (say("plots.unit_rad") if all(r.revolute for r in chain.rows)
                else say("plots.unit_rad_m"))
        values = ", ".join(f"{v:.3g}" for v in q)
        title = say("plots.chain_title", values=values, unit=unit)
    ax.set_title(title, fontsize=FONT["title"])
    _triad_legend(ax, [Line2D([], [], color="0.3", lw=5, label=say("plots.links"))])
    return fig


# ---------------------------------------------------------------------------------------------
# the DH parameters drawn on the robot
# ---------------------------------------------------------------------------------------------

#: Colours of the four DH parameters in :func:`plot_dh_parameters`.
DH_COLOURS = {"a": "tab:orange", "d": "tab:purple", "alpha": "tab:cyan", "theta": "tab:olive"}
#: Parameters with |value| below this (m or rad) count as zero and are not drawn.
DH_ZERO = 1e-12

#: The PUMA 560's configuration (rad) and view in the ``plots`` figure and notebook 04: small
#: non-zero θ_2, θ_3, θ_5, so that their arcs show.
PUMA560_DH_Q = (0.0, -0.3, 0.4, 0.0, 0.5, 0.0)
PUMA560_DH_VIEW: dict = {}  # the view plot_dh_parameters chooses (dh_view)

_LABEL_BOX = {"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.8}


def _unit(v) -> np.ndarray:
    v = np.asarray(v, dtype=float)
    n = float(np.linalg.norm(v))
    return v / n if n > 0 else v


def _group_points(points, tol: float) -> list[list[int]]:
    """Indices of ``points`` grouped by coincidence (within ``tol``), in order of first index."""
    groups: list[list[int]] = []
    for k, p in enumerate(points):
        for g in groups:
            if np.linalg.norm(points[g[0]] - p) <= tol:
                g.append(k)
                break
        else:
            groups.append([k])
    return groups


def _dh_value_label(kind: str, i: int, value: float) -> str:
    """The label of one DH parameter: "$a_{1}$ = 0.4 m", "$\\alpha_{1}$ = −π/2", …"""
    symbol = {"a": "a", "d": "d", "alpha": r"\alpha", "theta": r"\theta"}[kind]
    if kind in ("a", "d"):
        return f"${symbol}_{{{i}}}$ = {value:.4g} m".replace("-", "−")
    return f"${symbol}_{{{i}}}$ = {format_angle(value)}".replace("-", "−") + (
        "" if "π" in format_angle(value) or format_angle(value) == "0" else " rad")


def dh_parameters(chain: Chain, q=None) -> list[dict]:
    """The geometry :func:`plot_dh_parameters` draws, row by row (i = 1 … n), in the world frame.

    ``chain`` in the modified convention (a standard chain is converted with
    :meth:`lab.dh.Chain.to_modified` first). For row i, with the frames ᵂD_{i-1}, ᵂD_i of
    :meth:`lab.dh.Chain.frames` at ``q`` (default 0): ``alpha``, ``a``, ``d``, ``theta`` (the
    values at q: θ_i = θ offset + q_i for a revolute joint, d_i = d offset + q_i for a prismatic
    one); ``o_prev``, ``o`` the origins of B_{i-1} and B_i; ``m``, the foot of the common normal
    on z_i, ``o_prev`` + a_{i-1} x_{i-1} (so the a_{i-1} segment runs from ``o_prev`` to ``m``
    along x_{i-1} and the d_i segment from ``m`` to ``o`` along z_i); ``x_prev``, ``y_prev``,
    ``z_prev``, ``x``, ``z``: the frames' unit axes.
    """
    if chain.convention != "modified":
        chain = chain.to_modified()
    q = np.zeros(chain.n) if q is None else chain.check_q(q)
    F = chain.frames(q)
    rows = []
    for i, (row, qi) in enumerate(zip(chain.rows, q, strict=True), start=1):
        P, D = F[i - 1], F[i]
        theta = row.theta + (qi if row.revolute else 0.0)
        d = row.d + (0.0 if row.revolute else qi)
        rows.append({
            "i": i, "alpha": row.alpha, "a": row.a, "d": float(d), "theta": float(theta),
            "joint": row.joint, "o_prev": P[:3, 3].copy(), "o": D[:3, 3].copy(),
            "m": P[:3, 3] + row.a * P[:3, 0], "x_prev": P[:3, 0].copy(),
            "y_prev": P[:3, 1].copy(), "z_prev": P[:3, 2].copy(), "x": D[:3, 0].copy(),
            "z": D[:3, 2].copy(),
        })
    return rows


@_styled
def plot_dh_parameters(chain: Chain, q=None, ax=None, *, title: str | None = None,
                       axis_length: float | None = None, arc_radius: float | None = None,
                       table: bool = True, elev: float | None = None,
                       azim: float | None = None):
    """The DH parameters drawn on the robot: frames, joint axes, common normals, a, d, α, θ.

    The **modified** (lecture, Craig) convention. A standard chain is first converted with
    :meth:`lab.dh.Chain.to_modified` (the same robot and fk; its frames are the modified ones,
    B_i on joint i's axis), and the title says so. At ``q`` (default 0), with the frames of
    :meth:`lab.dh.Chain.frames` (see :func:`dh_parameters` for the geometry):

    - every joint axis z_i (i = 1 … n) as a long thin dash-dotted blue line through B_i's origin,
      labelled "z_i (joint i)" at its end; every frame B_0 … B_n as a triad (x red, y green,
      z blue) with its x tip labelled (z_i is labelled on its joint axis);
    - a_{i-1} (orange) as a labelled segment along x_{i-1}, the common normal from z_{i-1} to
      z_i, from B_{i-1}'s origin to its foot on z_i; d_i (purple) as a labelled segment along
      z_i from that foot to B_i's origin;
    - α_{i-1} (cyan) as a labelled arc about x_{i-1} from z_{i-1} to z_i (at the foot on z_i),
      θ_i (olive) as a labelled arc about z_i from x_{i-1} (drawn dashed there) to x_i (at B_i's
      origin);
    - parameters that are zero (|value| < 1e-12) are not drawn; with ``table=True`` every value
      is listed in a table beside the axes, its headers in the lecture's notation
      (:data:`DH_TABLE_HEADERS`: α_{i-1}, a_{i-1}, d_i, θ_i as math).

    The view: ``elev`` and ``azim`` (degrees, matplotlib's), or, for each one left None, the
    view :func:`dh_view` chooses, from which the plane of every α and θ arc drawn makes at
    least :data:`DH_MIN_ARC_VIEW_ANGLE` degrees with the view direction (an orthographic
    projection: one view direction for the whole figure). The labels are placed where none
    covers another or the legend (:func:`_place_labels`; a label moved far gets a thin
    leader line to its point). :func:`illustrative_q` gives a configuration that shows every
    joint's motion.

    Frames whose origins coincide (the RRR's B_0 = B_1 = B_2) get one grouped label,
    "B_0 = B_1 = B_2", and their triads are drawn nested (shorter for later frames) so each
    stays visible; axis tips that coincide share one label ("x_0, x_1").

    Each drawn artist has a gid: "a_{i-1}", "d_i", "alpha_{i-1}", "theta_i" on the segments and
    arcs (Line3D) and "label:…" on their Text; "joint_axis_i"; "frames:B0=B1=B2" (a group) or
    "frame:B3" on the frame labels. ``axis_length`` is the half-length of the joint axis lines
    (m, default 0.45 of the chain's size), ``arc_radius`` the arcs' radius (default 0.14 of it).
    Returns the Figure.
    """
    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a lab.dh.Chain; got {type(chain).__name__}")
    converted = chain.convention != "modified"
    mod = chain.to_modified() if converted else chain
    q = np.zeros(mod.n) if q is None else mod.check_q(q)
    if q.ndim != 1:
        raise ValueError(f"plot_dh_parameters takes one configuration q of shape ({mod.n},); "
                         f"got shape {q.shape}")
    rows = dh_parameters(mod, q)
    F = mod.frames(q)
    origins = F[:, :3, 3]
    points = np.vstack([origins, [r["m"] for r in rows]])
    size = float(np.max(np.ptp(points, axis=0)))
    if size < 1e-9:
        size = 0.5
    half = 0.45 * size if axis_length is None else float(axis_length)
    radius = 0.14 * size if arc_radius is None else float(arc_radius)
    triad = 0.22 * size
    tol = 1e-9 * max(size, 1.0)

    if ax is None:
        fig = plt.figure(figsize=(13.0, 8.5))
        ax = fig.add_axes((0.0, 0.0, 0.68 if table else 1.0, 0.92), projection="3d")
    else:
        _require_3d(ax)
        fig = ax.figure
    ax.computed_zorder = False
    labels: list[tuple[np.ndarray, str, dict]] = []

    def put(x, y, z, text, **kw):
        labels.append((np.array([x, y, z], dtype=float), text, kw))

    arc_centres: list[np.ndarray] = []

    def arc_scale(centre) -> float:
        """Arcs around one point get larger radii, so that none hides another."""
        k = sum(np.linalg.norm(c - centre) <= tol for c in arc_centres)
        arc_centres.append(centre)
        return 1.0 + 0.45 * k

    # joint axes z_1 … z_n: long thin lines
    for r in rows:
        i, o, z = r["i"], r["o"], r["z"]
        ends = np.array([o - half * z, o + half * z])
        ax.plot(*ends.T, color="tab:blue", lw=1.4, ls="-.", alpha=0.8, zorder=1,
                gid=f"joint_axis_{i}")
        put(*(o + 1.06 * half * z), say("plots.joint_axis", z=f"$z_{{{i}}}$", i=i),
            color="tab:blue",
                fontsize=FONT["text"], ha="center", va="center", zorder=10,
                gid=f"label:joint_axis_{i}")

    # frames: triads, nested where origins coincide, one grouped label per group
    groups = _group_points(origins, tol)
    tips: list[tuple[np.ndarray, str, str]] = []
    for g in groups:
        for rank, k in enumerate(g):
            length = triad * (1.0 - 0.22 * rank) if len(g) > 1 else triad
            D = F[k]
            for axis, colour in enumerate(AXIS_COLOURS):
                ax.quiver(*D[:3, 3], *(D[:3, axis] * length), color=colour,
                          linewidth=2.6 if axis != 1 else 1.6, arrow_length_ratio=0.15,
                          alpha=1.0 if axis != 1 else 0.6, zorder=3)
            tips.append((D[:3, 3] + 1.12 * length * D[:3, 0], "x", str(k)))
        names = [f"B{k}" for k in g]
        o = origins[g[0]]
        away = _unit(o - points.mean(axis=0))
        if np.linalg.norm(away) < 0.5:
            away = np.array([0.0, 0.0, -1.0])
        offset = -0.35 * triad * _unit(F[g[0]][:3, :3].sum(axis=1)) + 0.15 * triad * away
        text = " = ".join(_tex(n) for n in names)
        put(*(o + offset), text, fontsize=FONT["label"], fontweight="bold", ha="center",
                va="center", zorder=11, bbox=_LABEL_BOX,
                gid=("frames:" if len(g) > 1 else "frame:") + "=".join(names))
    ax.scatter(*origins.T, color="black", s=28, depthshade=False, zorder=4)
    tip_points = np.array([t[0] for t in tips])
    for g in _group_points(tip_points, 0.05 * triad):
        letter = tips[g[0]][1]
        same = [tips[k] for k in g if tips[k][1] == letter]
        label = ", ".join(f"{letter}_{{{t[2]}}}" for t in same)
        colour = AXIS_COLOURS[0] if letter == "x" else AXIS_COLOURS[2]
        put(*tips[g[0]][0], f"${label}$", color=colour, fontsize=FONT["tick"],
                ha="center", va="center", zorder=9, gid=f"tip:{label}")

    # a_{i-1}, d_i segments; α_{i-1}, θ_i arcs
    t = np.linspace(0.0, 1.0, 41)[:, None]
    for r in rows:
        i, m, o, o_prev = r["i"], r["m"], r["o"], r["o_prev"]
        if abs(r["a"]) >= DH_ZERO:
            seg = np.array([o_prev, m])
            ax.plot(*seg.T, color=DH_COLOURS["a"], lw=5, solid_capstyle="round", zorder=5,
                    gid=f"a_{i - 1}")
            side = -0.09 * size * r["z_prev"]
            put(*(0.5 * (o_prev + m) + side), _dh_value_label("a", i - 1, r["a"]),
                    color=DH_COLOURS["a"], fontsize=FONT["label"], ha="center", va="center",
                    zorder=12, bbox=_LABEL_BOX, gid=f"label:a_{i - 1}")
        if abs(r["d"]) >= DH_ZERO:
            seg = np.array([m, o])
            ax.plot(*seg.T, color=DH_COLOURS["d"], lw=5, solid_capstyle="round", zorder=5,
                    gid=f"d_{i}")
            side = 0.09 * size * r["x"]
            put(*(0.5 * (m + o) + side), _dh_value_label("d", i, r["d"]),
                    color=DH_COLOURS["d"], fontsize=FONT["label"], ha="center", va="center",
                    zorder=12, bbox=_LABEL_BOX, gid=f"label:d_{i}")
        if abs(r["alpha"]) >= DH_ZERO:
            # Rot_x(α) turns z_{i-1} into cos α z_{i-1} − sin α y_{i-1} = z_i
            ang = r["alpha"] * t
            rad = radius * arc_scale(m)
            arc = m + rad * (np.cos(ang) * r["z_prev"] - np.sin(ang) * r["y_prev"])
            ax.plot(*arc.T, color=DH_COLOURS["alpha"], lw=3.5, zorder=6, gid=f"alpha_{i - 1}")
            ax.plot(*np.array([m, m + 1.1 * rad * r["z_prev"]]).T, color="tab:blue",
                    lw=1.2, ls=":", zorder=2, gid=f"alpha_ref_{i - 1}")
            _arc_head(ax, arc, DH_COLOURS["alpha"])
            mid = m + (rad + 0.45 * radius) * _unit(arc[20] - m)
            put(*mid, _dh_value_label("alpha", i - 1, r["alpha"]),
                    color=DH_COLOURS["alpha"], fontsize=FONT["label"], ha="center",
                    va="center", zorder=12, bbox=_LABEL_BOX, gid=f"label:alpha_{i - 1}")
        if abs(r["theta"]) >= DH_ZERO:
            # Rot_z(θ) turns x_{i-1} (⊥ z_i) into cos θ x_{i-1} + sin θ (z_i × x_{i-1}) = x_i
            ang = r["theta"] * t
            w = np.cross(r["z"], r["x_prev"])
            rad = 1.2 * radius * arc_scale(o)
            arc = o + rad * (np.cos(ang) * r["x_prev"] + np.sin(ang) * w)
            ax.plot(*arc.T, color=DH_COLOURS["theta"], lw=3.5, zorder=6, gid=f"theta_{i}")
            ax.plot(*np.array([o, o + 1.1 * rad * r["x_prev"]]).T, color="tab:red",
                    lw=1.4, ls="--", zorder=2, gid=f"theta_ref_{i}")
            _arc_head(ax, arc, DH_COLOURS["theta"])
            mid = o + (rad + 0.45 * radius) * _unit(arc[20] - o)
            put(*mid, _dh_value_label("theta", i, r["theta"]),
                    color=DH_COLOURS["theta"], fontsize=FONT["label"], ha="center",
                    va="center", zorder=12, bbox=_LABEL_BOX, gid=f"label:theta_{i}")

    extent = np.vstack([points, *[[r["o"] + half * r["z"], r["o"] - half * r["z"]]
                                  for r in rows]])
    _equal_3d(ax, extent, margin=0.05 * size)
    _label_3d(ax)
    if elev is None or azim is None:
        auto = dh_view(_arc_normals(mod, q), points=points)
        elev = auto[0] if elev is None else elev
        azim = auto[1] if azim is None else azim
    ax.set_proj_type("ortho")  # the view direction is one for the whole figure
    ax.view_init(elev=elev, azim=azim)
    if title is None:
        values = ", ".join(f"{v:.3g}" for v in q)
        unit = (say("plots.unit_rad") if all(r.revolute for r in mod.rows)
                else say("plots.unit_rad_m"))
        source = say("plots.dh_converted") if converted else ""
        title = say("plots.dh_title", source=source, values=values, unit=unit)
    ax.set_title(title, fontsize=FONT["title"])
    x_prev, z_i = r"$x_{i-1}$", "$z_i$"
    handles = [Line2D([], [], color=DH_COLOURS["a"], lw=5,
                      label=say("plots.legend_a", a=r"$a_{i-1}$", x=x_prev)),
               Line2D([], [], color=DH_COLOURS["d"], lw=5,
                      label=say("plots.legend_d", d="$d_i$", z=z_i)),
               Line2D([], [], color=DH_COLOURS["alpha"], lw=3.5,
                      label=say("plots.legend_alpha", alpha=r"$\alpha_{i-1}$", x=x_prev)),
               Line2D([], [], color=DH_COLOURS["theta"], lw=3.5,
                      label=say("plots.legend_theta", theta=r"$\theta_i$", z=z_i)),
               Line2D([], [], color="tab:blue", lw=1.4, ls="-.",
                      label=say("plots.legend_joint_axis", z=z_i))]
    legend = ax.legend(handles=handles, loc="upper left", fontsize=FONT["legend"],
                       framealpha=0.9)
    _place_labels(ax, labels, avoid=[legend])
    if table:
        _dh_table_text(fig, rows, ax)
    return fig


def _place_labels(ax, labels, avoid=()) -> list:
    """Write 3-D labels where no two of them, nor any of the artists ``avoid`` (the legend),
    cover one another in the drawn figure.

    Each label is an annotation of its 3-D point (projected with the axes' final view: the
    figure is drawn once first, which also gives each label's size in pixels). Labels are
    placed in turn (frame names first, then the longer ones), each at the first of a spiral
    of pixel offsets around its point (rings of one label height, 16 directions) where its box
    lies inside the axes and clear of every box placed so far; failing that, where it overlaps
    least. A label moved more than a line away gets a thin leader line to its point.
    Returns the annotations, in the order of ``labels``.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from mpl_toolkits.mplot3d import proj3d

    fig = ax.figure
    canvas = fig.canvas if hasattr(fig.canvas, "get_renderer") else FigureCanvasAgg(fig)
    fit_fonts(fig)  # before this first drawing: the Korean labels need the Korean font
    canvas.draw()
    renderer = canvas.get_renderer()

    def screen(p):
        x, y, _ = proj3d.proj_transform(*p, ax.M)
        return np.asarray(ax.transData.transform((x, y)))

    points = [screen(pos) for pos, _, _ in labels]

    def annotate(k, offset=(0.0, 0.0), leader=False):
        _, text, kw = labels[k]
        kw = {key: v for key, v in kw.items() if key not in ("ha", "va")}
        if leader:
            kw["arrowprops"] = {"arrowstyle": "-", "lw": 0.8, "color": "0.45", "shrinkA": 0,
                                "shrinkB": 2}
        return ax.annotate(text, ax.transData.inverted().transform(points[k]), xytext=offset,
                           textcoords="offset points", ha="center", va="center",
                           annotation_clip=False, **kw)

    texts = [annotate(k) for k in range(len(labels))]
    fit_fonts(fig)
    sizes = []
    for t in texts:
        bb = t.get_window_extent(renderer)
        sizes.append((bb.width / 2 + 2, bb.height / 2 + 1))
    frame = ax.bbox
    taken = [a.get_window_extent(renderer) for a in avoid if a is not None]
    taken = [(b.x0, b.y0, b.x1, b.y1) for b in taken]
    order = sorted(range(len(labels)), key=lambda k: (
        not str(texts[k].get_gid() or "").startswith(("frame", "label:alpha", "label:theta")),
        -len(labels[k][1])))
    px = fig.dpi / 72.0

    def overlap(box):
        area = 0.0
        for o in taken:
            w = min(box[2], o[2]) - max(box[0], o[0])
            h = min(box[3], o[3]) - max(box[1], o[1])
            if w > 0 and h > 0:
                area += w * h
        return area

    for k in order:
        w, h = sizes[k]
        x, y = points[k]
        best, best_cost = (0.0, 0.0), np.inf
        for ring in range(0, 9):
            steps = [(0.0, 0.0)] if ring == 0 else [
                (ring * 2.2 * h * math.cos(a), ring * 2.2 * h * math.sin(a))
                for a in np.linspace(0, 2 * math.pi, 16, endpoint=False)]
            for dx, dy in steps:
                box = (x + dx - w, y + dy - h, x + dx + w, y + dy + h)
                outside = (box[0] < frame.x0 or box[2] > frame.x1 or box[1] < frame.y0
                           or box[3] > frame.y1)
                cost = overlap(box) + (1e6 if outside else 0.0) + 1e-3 * math.hypot(dx, dy)
                if cost < best_cost:
                    best, best_cost = (dx, dy), cost
            if best_cost < 1.0:  # clear (the distance term is below a pixel's worth)
                break
        dx, dy = best
        taken.append((x + dx - w, y + dy - h, x + dx + w, y + dy + h))
        if dx or dy:
            texts[k].remove()
            texts[k] = annotate(k, (dx / px, dy / px), leader=math.hypot(dx, dy) > 2.5 * h)
    fit_fonts(fig)
    return texts


def _view_vector(elev: float, azim: float) -> np.ndarray:
    """The unit vector from the centre of a 3-D axes towards the eye, for matplotlib's
    ``elev`` and ``azim`` (degrees; roll 0): (cos e cos a, cos e sin a, sin e)."""
    e, a = math.radians(elev), math.radians(azim)
    return np.array([math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)])


#: The view :func:`plot_dh_parameters` prefers (degrees), and the smallest angle it accepts
#: between the view direction and the plane of an α or θ arc (seen face-on enough to read).
DH_PREFERRED_VIEW = (24.0, -58.0)
DH_MIN_ARC_VIEW_ANGLE = 33.0


def dh_view(normals, preferred=DH_PREFERRED_VIEW, points=None) -> tuple[float, float]:
    """(elev, azim) in degrees from which every plane with a unit normal in ``normals`` (the
    α and θ arcs' planes) makes at least :data:`DH_MIN_ARC_VIEW_ANGLE` degrees with the view
    direction (``|n · v| ≥ sin 33°``), on a grid of 2° in elevation (−20° … 70°) and 3° in
    azimuth: of those, the one where ``points`` (k, 3; the frame origins and the feet of the
    common normals), seen along the view, lie farthest apart (the smallest distance between two
    distinct ones, in units of their spread), ties going to the view closest to
    ``preferred``; without ``points``, the closest to ``preferred``. If no view sees every arc
    so, the one that makes the smallest such angle largest."""
    normals = np.asarray(normals, dtype=float).reshape(-1, 3)
    want = _view_vector(*preferred)
    elevs = np.arange(-20.0, 70.1, 2.0)
    azims = np.arange(-180.0, 180.0, 3.0)
    e, a = np.meshgrid(np.radians(elevs), np.radians(azims), indexing="ij")
    views = np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], axis=-1)
    if len(normals) == 0:
        return preferred
    score = np.abs(views @ normals.T).min(axis=-1)
    ok = score >= math.sin(math.radians(DH_MIN_ARC_VIEW_ANGLE))
    if not np.any(ok):
        k = np.unravel_index(np.argmax(score), score.shape)
        return float(elevs[k[0]]), float(azims[k[1]])
    merit = views @ want  # in [-1, 1]
    if points is not None and len(points) > 1:
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        keep = [0]
        for k in range(1, len(pts)):  # distinct points only (B_0 = B_1 = B_2 once)
            if np.min(np.linalg.norm(pts[keep] - pts[k], axis=1)) > 1e-9:
                keep.append(k)
        pts = pts[keep]
        if len(pts) > 1:
            spread = float(np.max(np.ptp(pts, axis=0)))
            diffs = np.array([pts[i] - pts[j] for i in range(len(pts)) for j in range(i)])
            along = views @ diffs.T  # (E, A, pairs): each difference's part along the view
            seen = np.sqrt(np.maximum((diffs ** 2).sum(axis=1) - along ** 2, 0.0))
            merit = merit + 4.0 * seen.min(axis=-1) / spread
    k = np.unravel_index(np.argmax(np.where(ok, merit, -np.inf)), merit.shape)
    return float(elevs[k[0]]), float(azims[k[1]])


def _arc_normals(chain: Chain, q) -> np.ndarray:
    """The unit normals of the planes of the α and θ arcs :func:`plot_dh_parameters` draws at
    ``q``: x_{i-1} for each α_{i-1} ≠ 0, z_i for each θ_i ≠ 0 (the modified frames)."""
    rows = dh_parameters(chain, q)
    normals = [r["x_prev"] for r in rows if abs(r["alpha"]) >= DH_ZERO]
    normals += [r["z"] for r in rows if abs(r["theta"]) >= DH_ZERO]
    return np.array(normals).reshape(-1, 3)


def _best_arc_view_sine(normals) -> float:
    """max over :func:`dh_view`'s grid of min |n · v|: how face-on the best view sees every
    arc (the sine of the smallest angle between the view and an arc's plane)."""
    if len(normals) == 0:
        return 1.0
    e, a = np.meshgrid(np.radians(np.arange(-20.0, 70.1, 2.0)),
                       np.radians(np.arange(-180.0, 180.0, 3.0)), indexing="ij")
    views = np.stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)], axis=-1)
    return float(np.abs(views @ np.asarray(normals).T).min(axis=-1).max())


def illustrative_q(chain: Chain, angle: float = 0.35) -> np.ndarray:
    """A configuration for a DH figure that shows the joints' motion and can be seen well:
    each prismatic joint at the middle of its limits (``qlim``; 0.3 m without them: the
    Stanford arm's q_3 > 0 puts its wrist off the shoulder), as many revolute joints as
    possible turned by ±``angle`` rad (so their θ arcs show where θ's offset is 0), the
    others at 0, such that one view sees every α and θ arc at least
    :data:`DH_MIN_ARC_VIEW_ANGLE` degrees off its plane (:func:`dh_view`): most joints turned
    first, and of the choices with that many turned (either sign each; alternating signs
    first), the one whose view
    shows the frame origins least foreshortened (:func:`origins_seen_apart`; the PUMA's
    first choice, q_5 = 0, is seen from behind with its wrist over its shoulder)."""
    import itertools

    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a lab.dh.Chain; got {type(chain).__name__}")
    mod = chain.to_modified() if chain.convention != "modified" else chain
    base = np.zeros(mod.n)
    revolute = []
    for k, row in enumerate(mod.rows):
        if row.revolute:
            revolute.append(k)
        else:
            base[k] = 0.5 * (row.qlim[0] + row.qlim[1]) if row.qlim is not None else 0.3
    need = math.sin(math.radians(DH_MIN_ARC_VIEW_ANGLE))
    best, best_sine = None, -1.0
    for turned in range(len(revolute), -1, -1):
        passing = []
        for which, flips in itertools.product(itertools.combinations(revolute, turned),
                                              itertools.product((1, -1), repeat=turned)):
            q = base.copy()
            for j, (k, flip) in enumerate(zip(which, flips, strict=True)):
                q[k] = flip * (angle if j % 2 == 0 else -angle)
            sine = _best_arc_view_sine(_arc_normals(mod, q))
            if sine >= need:
                passing.append(q)
            if sine > best_sine:
                best, best_sine = q, sine
        if passing:
            seen = [origins_seen_apart(mod, q) for q in passing]
            return passing[int(np.argmax(np.round(seen, 9)))]  # ties: the first
    return best


def origins_seen_apart(chain: Chain, q) -> float:
    """How little the view :func:`plot_dh_parameters` picks at ``q`` foreshortens the frame
    origins: the smallest, over pairs of distinct origins of the (modified) frames, of their
    distance across the view direction over their distance (1: every pair seen at full
    length; 0: one origin drawn over another)."""
    mod = chain.to_modified() if chain.convention != "modified" else chain
    q = mod.check_q(q)
    rows = dh_parameters(mod, q)
    origins = mod.frames(q)[:, :3, 3]
    view = _view_vector(*dh_view(_arc_normals(mod, q),
                                 points=np.vstack([origins, [r["m"] for r in rows]])))
    ratios = [np.linalg.norm(d - (d @ view) * view) / np.linalg.norm(d)
              for i in range(len(origins)) for j in range(i)
              if np.linalg.norm(d := origins[i] - origins[j]) > 1e-9]
    return float(min(ratios, default=1.0))


def _arc_head(ax, arc, colour) -> None:
    """A small arrowhead at the end of an arc (the sense of the angle)."""
    tangent = arc[-1] - arc[-4]
    ax.quiver(*arc[-4], *tangent, color=colour, linewidth=3.5, arrow_length_ratio=1.0,
              zorder=6)


#: The DH table's column headers, in the lecture's notation (mathtext).
DH_TABLE_HEADERS = ("$i$", r"$\alpha_{i-1}$", "$a_{i-1}$", "$d_i$", r"$\theta_i$")


def _dh_table_text(fig, rows, ax) -> None:
    """Every row's values (the zeros too) as a table beside the 3-D axes, its headers in the
    lecture's notation (:data:`DH_TABLE_HEADERS`), the note on units below it."""
    x0 = 0.70 if ax.get_position().x1 < 0.9 else 0.02
    cells = [[str(r["i"]), format_angle(r["alpha"]), f"{r['a']:.4g}", f"{r['d']:.4g}",
              format_angle(r["theta"])] for r in rows]
    cells = [[c.replace("-", "−") for c in row] for row in cells]
    height = 0.045 * (len(rows) + 1)
    tax = fig.add_axes((x0, 0.5, 0.28, height), label="dh_table")
    tax.axis("off")
    table = tax.table(cellText=cells, colLabels=list(DH_TABLE_HEADERS), loc="center",
                      cellLoc="center", bbox=(0.0, 0.0, 1.0, 1.0))
    table.auto_set_font_size(False)
    table.set_fontsize(FONT["text"])
    table.set_gid("dh_table:cells")
    for (r, _), cell in table.get_celld().items():
        cell.set_edgecolor("0.6")
        cell.set_facecolor("0.92" if r == 0 else "0.98")
    fig.text(x0, 0.5 - 0.02, say("plots.dh_table_note"), fontsize=FONT["text"], va="top",
             ha="left", gid="dh_table")


# ---------------------------------------------------------------------------------------------
# angle-rate singularities
# ---------------------------------------------------------------------------------------------


#: Angles this close to a rate singularity (|sin ϑ| or |cos β| below it) are left out of the
#: rate plots, as lab.rotations would refuse them (its default tol).
_SINGULAR_TOL = 1e-9


def _near_singular_grid(lo: float, hi: float, n: int = 121, closest: float = 1e-3):
    """Angles in (lo, hi), dense (geometrically) towards both ends, ``closest`` from them."""
    half = 0.5 * (hi - lo)
    t = np.geomspace(closest, half, n)
    return np.concatenate([lo + t, (hi - t)[-2::-1]])


def _rate_plot(ax, x, rates, names, singular, trig, source, title, sub):
    """Shared drawing of the Euler and Cardan rate figures."""
    fig, ax = _axes_2d(ax)
    mags = np.abs(rates)
    norm = np.linalg.norm(rates, axis=-1)
    ax.set_yscale("log", nonpositive="mask")
    styles = (("tab:purple", "-"), ("tab:orange", "-"), ("tab:cyan", "-"))
    for k, (name, gid) in enumerate(names):
        y = np.where(mags[:, k] > 0, mags[:, k], np.nan)
        label = rf"$|\dot{name}|$"
        if np.all(np.isnan(y)):
            label += say("plots.rate_zero")
        (line,) = ax.plot(x, y, color=styles[k][0], ls=styles[k][1], lw=2.5, label=label)
        line.set_gid(gid)
    (line,) = ax.plot(x, norm, color="black", lw=3, alpha=0.75, label=say("plots.rate_norm"))
    line.set_gid("norm")
    # the lecture's 1/sin ϑ (or 1/cos β) scaling, matched to the norm closest to the singularity
    dist = np.abs(np.sin(x)) if trig == "sin" else np.abs(np.cos(x))
    i = int(np.argmin(dist))
    c = float(norm[i] * dist[i])
    symbol = names[1][0]
    if c > 0:
        (line,) = ax.plot(x, c / dist, color="tab:red", ls="--", lw=2,
                          label=say("plots.rate_overlay", expr=rf"$c\,/\,|\{trig}\,{symbol}|$",
                                    source=source, c=f"$c$ = {c:.3g} rad/s"))
        line.set_gid("overlay")
    for s in singular:
        ax.axvline(s, color="0.4", ls=":", lw=2, gid="singular")
    ax.plot([], [], color="0.4", ls=":", lw=2,
            label=say("plots.singular", expr=rf"$\{trig}\,{symbol} = 0$"))
    _pi_ticks(ax, x.min() - 1e-3, x.max() + 1e-3)
    ax.set_xlim(min(singular) - 0.05, max(singular) + 0.05)
    # the bounded rates set the bottom; a rate crossing zero (a dip) may leave the axes there
    ax.set_ylim(10 ** (math.floor(math.log10(norm.min())) - 1), 10 * norm.max())
    ax.set_xlabel(rf"${symbol}$ (rad)")
    ax.set_ylabel(say("plots.rate_ylabel"))
    ax.set_title(f"{title}\n{sub}", fontsize=FONT["title"])
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(loc="upper center", fontsize=FONT["legend"], ncol=2, framealpha=0.9)
    _ticks(ax)
    return fig


def _omega(omega_body) -> np.ndarray:
    omega = np.asarray(omega_body, dtype=float)
    if omega.shape != (3,) or not np.all(np.isfinite(omega)):
        raise ValueError(f"omega_body must be 3 finite numbers (rad/s); got {omega_body!r}")
    return omega


def _fmt_vec(v) -> str:
    return "(" + ", ".join(f"{x:g}" for x in v) + ")"


@_styled
def plot_euler_rates(omega_body=(0.0, 1.0, 0.0), theta=None, ax=None, psi: float = 0.0,
                     phi: float = 0.5):
    """|ψ̇|, |ϑ̇|, |φ̇| and their norm for a constant body ω as ϑ → 0 (and → π), log scale.

    The rates come from :func:`lab.rotations.euler_zxz_rates` (ω in the body frame K,
    notebooks/errata.md#e4) at (ψ, ϑ, φ) for each ϑ of ``theta`` (default: (0, π), dense near
    both ends). The dashed line is the lecture's 1/sin ϑ, scaled by c to match the norm nearest
    the singularity; dotted lines mark the singular ϑ = 0 and ϑ = π. ψ̇ and φ̇ blow up like
    1/sin ϑ while ϑ̇ stays bounded. Angles of ``theta`` at a singularity (|sin ϑ| < 1e-9) are
    left out; a rate that is exactly 0 has no point on the log axis. Returns the Figure.
    """
    omega = _omega(omega_body)
    theta = _near_singular_grid(0.0, math.pi) if theta is None else np.asarray(theta, float)
    if theta.ndim != 1:
        raise ValueError(f"theta must be a 1-D array of angles (rad); got shape {theta.shape}")
    theta = theta[np.abs(np.sin(theta)) >= _SINGULAR_TOL]  # unbounded there: left out
    if theta.size < 2:
        raise ValueError("theta needs at least 2 angles (rad) away from the singularity")
    angles = np.stack(np.broadcast_arrays(float(psi), theta, float(phi)), axis=-1)
    rates = euler_zxz_rates(angles, omega)
    singular = [s for s in (0.0, math.pi) if theta.min() - 0.5 <= s <= theta.max() + 0.5]
    return _rate_plot(
        ax, theta, rates,
        [(r"\psi", "psi_dot"), (r"\vartheta", "theta_dot"), (r"\varphi", "phi_dot")],
        singular or [0.0], "sin", say("plots.source_lecture"),
        say("plots.euler_title", omega=_fmt_vec(omega)),
        say("plots.rate_sub", params=rf"$\psi$ = {psi:g} rad, $\varphi$ = {phi:g} rad",
            a=r"$\dot\psi$", b=r"$\dot\varphi$", like=r"$1/\sin\vartheta$"),
    )


@_styled
def plot_cardan_rates(omega_body=(1.0, 0.0, 0.0), beta=None, ax=None, alpha: float = 0.0,
                      gamma: float = 0.5):
    """|α̇|, |β̇|, |γ̇| and their norm for a constant body ω as β → ±π/2, log scale.

    From :func:`lab.rotations.cardan_xyz_rates` (derived in the lab: the lecture gives no
    Cardan rate map, notebooks/errata.md#e5) at (α, β, γ) for each β of ``beta`` (default
    (−π/2, π/2), dense near both ends), with the 1/cos β scaling dashed and β = ±π/2 dotted;
    angles with |cos β| < 1e-9 are left out. Returns the Figure.
    """
    omega = _omega(omega_body)
    beta = (_near_singular_grid(-math.pi / 2, math.pi / 2) if beta is None
            else np.asarray(beta, float))
    if beta.ndim != 1:
        raise ValueError(f"beta must be a 1-D array of angles (rad); got shape {beta.shape}")
    beta = beta[np.abs(np.cos(beta)) >= _SINGULAR_TOL]  # unbounded there: left out
    if beta.size < 2:
        raise ValueError("beta needs at least 2 angles (rad) away from the singularity")
    angles = np.stack(np.broadcast_arrays(float(alpha), beta, float(gamma)), axis=-1)
    rates = cardan_xyz_rates(angles, omega)
    singular = [s for s in (-math.pi / 2, math.pi / 2)
                if beta.min() - 0.5 <= s <= beta.max() + 0.5]
    return _rate_plot(
        ax, beta, rates,
        [(r"\alpha", "alpha_dot"), (r"\beta", "beta_dot"), (r"\gamma", "gamma_dot")],
        singular or [math.pi / 2], "cos", say("plots.source_derived"),
        say("plots.cardan_title", omega=_fmt_vec(omega)),
        say("plots.rate_sub", params=rf"$\alpha$ = {alpha:g} rad, $\gamma$ = {gamma:g} rad",
            a=r"$\dot\alpha$", b=r"$\dot\gamma$", like=r"$1/\cos\beta$"),
    )


# ---------------------------------------------------------------------------------------------
# gimbal lock: the rank of the angular Jacobian (MuJoCo)
# ---------------------------------------------------------------------------------------------


@_styled
def plot_gimbal_singular_values(model_path=None, which: str = "zxz", ax=None, n: int = 361,
                                outer: float = 0.3, inner: float = -0.2,
                                closed_form: bool = True):
    """The three singular values of the gimbal's angular Jacobian against the middle angle.

    ``jacr`` of site K comes from MuJoCo's ``mj_jacSite``
    (:func:`lab.sim.gimbal_jacobian_singular_values`) at q = (``outer``, middle, ``inner``),
    for ϑ in [0, π] (``which="zxz"``, default model ``models/gimbal_zxz.xml``) or β in
    [−π/2, π/2] (``"xyz"``, ``models/gimbal_xyz.xml``). The y axis is **linear**: the smallest
    singular value falls to exactly 0 at the singular angles (rank 3 → 2), which a log axis
    could not show. Dashed: the closed form √(1 + |c|), 1, √(1 − |c|), c = cos ϑ (or sin β).
    Returns the Figure.
    """
    from lab.robots import MODELS_DIR
    from lab.sim import gimbal_jacobian_singular_values

    which = _check_which(which)
    names, tex, (lo, hi), singular = _GIMBALS[which]
    if isinstance(n, bool) or not isinstance(n, int) or n < 3:
        raise ValueError(f"n must be an integer ≥ 3; got {n!r}")
    model = MODELS_DIR / f"gimbal_{which}.xml" if model_path is None else model_path
    angles = np.linspace(lo, hi, n)
    sv = gimbal_jacobian_singular_values(model, angles, outer=outer, inner=inner)
    fig, ax = _axes_2d(ax)
    for k, colour in enumerate(("tab:blue", "tab:orange", "tab:red")):
        (line,) = ax.plot(angles, sv[:, k], color=colour, lw=3, label=rf"$\sigma_{k + 1}$")
        line.set_gid(f"sigma{k + 1}")
    if closed_form:
        c = np.abs(np.cos(angles) if which == "zxz" else np.sin(angles))
        trig = r"\cos\vartheta" if which == "zxz" else r"\sin\beta"
        for k, y in enumerate((np.sqrt(1 + c), np.ones_like(c), np.sqrt(1 - c))):
            ax.plot(angles, y, color="black", ls="--", lw=1.3,
                    label=say("plots.closed_form", expr=rf"$\sqrt{{1 \pm |{trig}|}}$")
                    if k == 0 else None)
    middle = tex[1]
    for s in singular:
        ax.axvline(s, color="0.4", ls=":", lw=2, gid="singular")
        ha = "left" if s == min(singular) else "right"
        ax.annotate(say("plots.rank_2", angle=f"${middle}$", value=_pi_math(s)), xy=(s, 0.0),
                    xytext=(s + (0.08 if ha == "left" else -0.08), 0.28),
                    ha=ha, fontsize=FONT["text"],
                    arrowprops={"arrowstyle": "->", "color": "0.3"})
    ax.text(0.5 * (lo + hi), 0.55, say("plots.rank_3"), ha="center", fontsize=FONT["label"])
    _pi_ticks(ax, lo, hi)
    ax.set_xlim(lo - 0.05, hi + 0.05)
    ax.set_ylim(-0.05, 1.65)
    ax.set_xlabel(f"${middle}$ (rad)")
    ax.set_ylabel(say("plots.sv_ylabel", J=r"$J_\omega$"))
    seq = say("plots.seq_zxz") if which == "zxz" else say("plots.seq_xyz")
    q = f"({names[0]}, {names[1]}, {names[2]}) = ({outer:g}, {names[1]}, {inner:g}) rad"
    ax.set_title(say("plots.gimbal_title", seq=seq, q=q), fontsize=FONT["title"])
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower center", fontsize=FONT["legend"], ncol=2, framealpha=0.9)
    _ticks(ax)
    return fig


def _pi_math(x: float) -> str:
    """A multiple of π/2 in mathtext ("$-\\pi/2$"): its minus sign is then a math glyph, which
    a Korean text's font (NanumGothic, no U+2212) need not have."""
    k = round(x / (math.pi / 2))
    tex = {0: "0", 1: r"\pi/2", -1: r"-\pi/2", 2: r"\pi", -2: r"-\pi"}.get(k)
    return f"${tex}$" if tex is not None else f"${x:.3g}$"


# ---------------------------------------------------------------------------------------------
# workspace and the check against MuJoCo
# ---------------------------------------------------------------------------------------------


@_styled
def plot_workspace(chain: Chain, n: int = 4000, seed: int = 0, ax=None, top_view: bool = True):
    """Where the tool point (or, without a tool, the origin of B_n) goes for ``n`` random q.

    Configurations from :func:`lab.robots.random_q` (revolute joints uniform in [−π, π),
    prismatic ones inside their limits), positions from :meth:`lab.dh.Chain.fk`. A 3-D scatter
    coloured by height; with ``ax=None`` and ``top_view=True`` a top view (x-y) beside it.
    Returns the Figure.
    """
    from lab.robots import random_q

    if not isinstance(chain, Chain):
        raise ValueError(f"chain must be a lab.dh.Chain; got {type(chain).__name__}")
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise ValueError(f"n must be a positive integer; got {n!r}")
    q = random_q(chain, n, np.random.default_rng(seed))
    points = chain.fk(q)[:, :3, 3]
    base = chain.frames(np.zeros(chain.n))[0, :3, 3]
    point = chain.tool_name if chain.tool is not None else f"B{chain.n}"
    cax = None
    if ax is None and top_view:
        fig = plt.figure(figsize=(15.0, 6.8))
        ax = fig.add_axes((0.0, 0.04, 0.48, 0.86), projection="3d")
        top = fig.add_axes((0.55, 0.11, 0.33, 0.74))
        cax = fig.add_axes((0.91, 0.15, 0.015, 0.66), label="<colorbar>")
    elif ax is None:
        fig = plt.figure(figsize=(8.5, 7.0))
        ax, top = fig.add_subplot(projection="3d"), None
    else:
        _require_3d(ax)
        fig, top = ax.figure, None
    z = points[:, 2]
    sc = ax.scatter(*points.T, c=z, cmap="viridis", s=4, alpha=0.6, depthshade=False,
                    rasterized=True)
    ax.scatter(*base, color="black", marker="*", s=250, depthshade=False,
               label=say("plots.base", b=_tex("B0")))
    _equal_3d(ax, np.vstack([points, base]), margin=0.02)
    _label_3d(ax)
    ax.view_init(elev=22, azim=-55)
    ax.set_title(say("plots.workspace_title", point=_tex(point), n=n), fontsize=FONT["title"])
    ax.legend(loc="upper left", fontsize=FONT["legend"])
    cbar = (fig.colorbar(sc, cax=cax) if cax is not None
            else fig.colorbar(sc, ax=ax, shrink=0.7, pad=0.12))
    cbar.set_label("z (m)", fontsize=FONT["label"])
    cbar.ax.tick_params(labelsize=FONT["tick"])
    if top is not None:
        top.scatter(points[:, 0], points[:, 1], c=z, cmap="viridis", s=4, alpha=0.6,
                    rasterized=True)
        top.scatter(base[0], base[1], color="black", marker="*", s=250,
                    label=say("plots.base_top"))
        top.set_aspect("equal")
        top.set_xlabel("x (m)")
        top.set_ylabel("y (m)")
        top.set_title(say("plots.top_view"), fontsize=FONT["title"])
        top.grid(True, alpha=0.3)
        top.legend(loc="upper right", fontsize=FONT["legend"])
        _ticks(top)
    return fig


def frame_errors(report) -> tuple[np.ndarray, np.ndarray]:
    """Per-configuration errors of a :class:`lab.compare.Report`: (position m, rotation rad),
    each of shape (N, k), from ``report.dh`` and ``report.mj`` (the same formulas as compare).
    """
    dh, mj = np.asarray(report.dh), np.asarray(report.mj)
    pos = np.linalg.norm(dh[..., :3, 3] - mj[..., :3, 3], axis=-1)
    rot = rotation_angle(dh[..., :3, :3], mj[..., :3, :3])
    return pos.reshape(-1, dh.shape[-3]), rot.reshape(-1, dh.shape[-3])


@_styled
def plot_frame_errors(report, ax=None, floor: float = ERROR_FLOOR):
    """Per-frame errors of the DH chain against MuJoCo, over all configurations of ``report``.

    For each frame (B_0 … B_n, tool) a box plot and the points (jittered) of the position
    errors (m) and the rotation errors (rad, :func:`lab.rotations.rotation_angle`) of every
    configuration, on a log scale; exact zeros are drawn at ``floor`` (1e-17, the axis label
    says so), and the dashed line is the tolerance (``report.tol``, 1e-12). Returns the Figure.
    """
    pos, rot = frame_errors(report)
    names = [f.frame for f in report.frames]
    fig, ax = _axes_2d(ax, figsize=(10.0, 5.8))
    ax.set_yscale("log")
    rng = np.random.default_rng(0)
    handles = []
    series = ((pos, -0.2, "tab:blue", say("plots.position_error")),
              (rot, 0.2, "tab:orange", say("plots.rotation_error")))
    for errors, shift, colour, label in series:
        data = np.maximum(errors, floor)
        positions = np.arange(len(names)) + shift
        ax.boxplot([data[:, k] for k in range(len(names))], positions=positions, widths=0.3,
                   showfliers=False, patch_artist=True, manage_ticks=False,
                   boxprops={"facecolor": colour, "alpha": 0.35, "edgecolor": colour},
                   medianprops={"color": "black", "lw": 2},
                   whiskerprops={"color": colour}, capprops={"color": colour})
        for k in range(len(names)):
            jitter = rng.uniform(-0.1, 0.1, data.shape[0])
            ax.scatter(positions[k] + jitter, data[:, k], s=5, color=colour, alpha=0.25,
                       rasterized=True)
        handles.append(Line2D([], [], color=colour, marker="o", ls="", markersize=8,
                              label=label))
    handles.append(ax.axhline(report.tol, color="tab:red", ls="--", lw=2.5,
                              label=say("plots.tolerance", tol=f"{report.tol:g}")))
    handles.append(ax.axhline(floor, color="0.5", ls=":", lw=1.5,
                              label=say("plots.exact_zero", floor=f"{floor:g}")))
    worst = max(float(np.max(pos, initial=0.0)), float(np.max(rot, initial=0.0)))
    ax.set_ylim(floor / 5, max(worst, report.tol) * 50)
    ax.set_xticks(range(len(names)), [_tex(nm) for nm in names])
    ax.set_xlim(-0.6, len(names) - 0.4)
    ax.set_xlabel(say("plots.errors_xlabel", b="$B_i$"))
    ax.set_ylabel(say("plots.errors_ylabel", floor=f"{floor:g}"))
    n = pos.shape[0]
    model = f" {report.model_name!r}" if report.model_name else ""
    ax.set_title(say("plots.errors_title", model=model, n=n, worst=f"{worst:.2g}"),
                 fontsize=FONT["title"])
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(handles=handles, loc="upper left", fontsize=FONT["legend"], ncol=2,
              framealpha=0.9)
    _ticks(ax)
    return fig


# ---------------------------------------------------------------------------------------------
# the gimbal-lock animation
# ---------------------------------------------------------------------------------------------


def _circle(normal_index: int, radius: float, m: int = 80) -> np.ndarray:
    """A circle (3, m) of ``radius`` in the coordinate plane normal to axis ``normal_index``."""
    t = np.linspace(0, 2 * math.pi, m)
    pts = np.zeros((3, m))
    a, b = [i for i in range(3) if i != normal_index]
    pts[a], pts[b] = radius * np.cos(t), radius * np.sin(t)
    return pts


def gimbal_axes(which: str, outer: float, middle: float, inner: float):
    """The gimbal's frames at (outer, middle, inner): rotations ᴵA_F1, ᴵA_F2, ᴵA_K (from
    :mod:`lab.rotations`) and the local index (0 x, 1 y, 2 z) of each hinge's axis.

    Z-X-Z: ᴵA_F1 = A_z(ψ), ᴵA_F2 = A_z(ψ) A_x(ϑ), ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ), hinges z, x, z.
    X-Y-Z: ᴵA_F1 = A_x(α), ᴵA_F2 = A_x(α) A_y(β), ᴵA_K = ... A_z(γ), hinges x, y, z.
    """
    which = _check_which(which)
    if which == "zxz":
        first, second, axes = rot_z(outer), rot_x(middle), (2, 0, 2)
    else:
        first, second, axes = rot_x(outer), rot_y(middle), (0, 1, 2)
    A_F1 = first
    A_F2 = A_F1 @ second
    A_K = A_F2 @ rot_z(inner)
    return (A_F1, A_F2, A_K), axes


def animate_gimbal_lock(path, which: str = "zxz", frames: int = 40, outer: float = 0.3,
                        inner: float = -0.2, fps: int = 8):
    """A GIF of the gimbal as its middle angle goes to the singular value; returns the path.

    Z-X-Z: ϑ from π/2 to 0; Cardan X-Y-Z: β from 0 to π/2, with the outer and inner angles
    fixed. Each hinge axis is drawn through the centre with its ring (outer red, middle green,
    the body K blue, as in ``models/gimbal_*.xml``) and the body's x axis (its nose) in black;
    the title gives the angle between the first and the third axis, which closes to 0°:
    gimbal lock, the two hinges turn about one axis. Frames from :func:`gimbal_axes`
    (:mod:`lab.rotations`). Written with matplotlib's PillowWriter.
    """
    from matplotlib.animation import PillowWriter

    which = _check_which(which)
    if isinstance(frames, bool) or not isinstance(frames, int) or frames < 2:
        raise ValueError(f"frames must be an integer ≥ 2; got {frames!r}")
    tex = _GIMBALS[which][1]
    start, end = (math.pi / 2, 0.0) if which == "zxz" else (0.0, math.pi / 2)
    # slowing down towards the lock
    middles = start + (end - start) * np.sin(0.5 * math.pi * np.linspace(0.0, 1.0, frames))
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    seq = say("plots.seq_zxz") if which == "zxz" else say("plots.seq_xyz")
    radii, half, widths = (1.0, 0.8, 0.55), (1.25, 1.05, 0.8), (8, 4, 3)
    with _slide_style():
        fig = plt.figure(figsize=(6.4, 6.4))
        ax = fig.add_subplot(projection="3d")
        writer = PillowWriter(fps=fps)
        with writer.saving(fig, str(path), dpi=90):
            for middle in middles:
                ax.cla()
                rotations, local = gimbal_axes(which, outer, float(middle), inner)
                axes = []
                for A, k, r, h, lw, colour, name in zip(rotations, local, radii, half, widths,
                                                         GIMBAL_COLOURS, tex, strict=True):
                    u = A[:, k]
                    axes.append(u)
                    ax.plot(*np.outer(u, [-h, h]), color=colour, lw=lw,
                            label=say("plots.gimbal_axis", name=f"${name}$"),
                            solid_capstyle="butt")
                    ax.plot(*(A @ _circle(k, r)), color=colour, lw=2, alpha=0.6)
                nose = rotations[2][:, 0] * 0.5
                ax.quiver(0, 0, 0, *nose, color="black", lw=2.5, arrow_length_ratio=0.2,
                          label=say("plots.body_x", x="$x_K$"))
                angle = math.degrees(math.acos(min(1.0, abs(float(axes[0] @ axes[2])))))
                _equal_3d(ax, np.array([[-1.0, -1.0, -1.0], [1.0, 1.0, 1.0]]), margin=0.0)
                for axis, label in zip((ax.xaxis, ax.yaxis, ax.zaxis), "xyz", strict=True):
                    axis.set_ticks([-1.0, 0.0, 1.0])
                    axis.set_label_text(say("plots.unit_vectors", axis=f"$I_{label}$"))
                _ticks(ax)
                ax.view_init(elev=20, azim=-60)
                head = say("plots.lock_head", seq=seq, middle=f"${tex[1]}$",
                           value=f"{middle:.2f}")
                tail = (say("plots.lock_tail", a=f"${tex[0]}$", b=f"${tex[2]}$")
                        if abs(middle - end) < 1e-12 else
                        say("plots.angle_tail", a=f"${tex[0]}$", b=f"${tex[2]}$",
                            angle=f"{angle:.0f}"))
                ax.set_title(f"{head}\n{tail}", fontsize=FONT["title"])
                ax.legend(loc="upper left", fontsize=FONT["legend"])
                fit_fonts(fig)
                writer.grab_frame()
        plt.close(fig)
    return path


# ---------------------------------------------------------------------------------------------
# every figure at once
# ---------------------------------------------------------------------------------------------

FORMATS = ("png", "svg", "pdf")


def save_all(out_dir, formats=("png", "svg")) -> list[Path]:
    """Write every figure of this module into ``out_dir``; returns the paths written.

    The RRR at the lecture's q = (π/6, −π/4, π/3) with B_0 … B_3 and P; the DH parameters drawn
    on the RRR (at that q) and on the PUMA 560 (d ≠ 0 and skew axes, at :data:`PUMA560_DH_Q`),
    by :func:`plot_dh_parameters`; the Euler Z-X-Z and
    Cardan X-Y-Z rates; both gimbals' singular values; the RRR's workspace; the RRR's frame
    errors against MuJoCo over 2000 random configurations, its det J over (q2, q3) and its
    manipulability ellipsoids (:mod:`lab.plots_velocity`) (one figure per format each), and
    the Z-X-Z gimbal-lock GIF.
    """
    from lab import robots
    from lab.compare import compare
    from lab.plots_velocity import FIGURES as VELOCITY_FIGURES

    if isinstance(formats, str):
        formats = (formats,)
    formats = tuple(formats)
    bad = [f for f in formats if f not in FORMATS]
    if bad or not formats:
        raise ValueError(f"formats must be some of {', '.join(FORMATS)}; got {formats!r}")
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    rrr = robots.rrr()

    def frame_errors_figure():
        q = robots.random_q(rrr, 2000, np.random.default_rng(0))
        return plot_frame_errors(compare(rrr, robots.model_path("rrr"), q))

    figures = [
        ("rrr_chain", lambda: plot_chain(rrr, robots.RRR_Q)),
        ("rrr_dh_parameters", lambda: plot_dh_parameters(rrr, robots.RRR_Q)),
        ("puma560_dh_parameters",
         lambda: plot_dh_parameters(robots.puma560(), PUMA560_DH_Q, **PUMA560_DH_VIEW)),
        ("euler_zxz_rates", plot_euler_rates),
        ("cardan_xyz_rates", plot_cardan_rates),
        ("gimbal_zxz_singular_values", lambda: plot_gimbal_singular_values(None, "zxz")),
        ("gimbal_xyz_singular_values", lambda: plot_gimbal_singular_values(None, "xyz")),
        ("rrr_workspace", lambda: plot_workspace(rrr)),
        ("rrr_frame_errors", frame_errors_figure),
    ]
    figures += list(VELOCITY_FIGURES)  # the RRR's det J and manipulability (lab.plots_velocity)
    paths = []
    for name, make in figures:
        fig = make()
        try:
            for fmt in formats:
                path = out / f"{name}.{fmt}"
                with _slide_style():
                    fig.savefig(path, dpi=150 if fmt == "png" else None)
                paths.append(path)
        finally:
            plt.close(fig)
    paths.append(animate_gimbal_lock(out / "gimbal_lock_zxz.gif", "zxz"))
    return paths

