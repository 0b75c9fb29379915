"""Figures for velocity kinematics: the RRR's det J over (q2, q3) with its singular curves, and
its manipulability ellipsoids along a path.

Like :mod:`lab.plots` (whose slide style, fonts and helpers these figures share), every
function returns the :class:`matplotlib.figure.Figure` it drew on; texts come from
:mod:`lab.locale` (Korean by default). The numbers come from :mod:`lab.jacobian`:
det J = l l3 sin q3 (l c2 + l3 c23) is zero on the lines sin q3 = 0 (the elbow straight or
folded) and on the curve l c2 + l3 c23 = 0 (the tool point P on the z_0 axis), whatever q1.
:data:`FIGURES` lists what ``python -m lab plots`` writes from here.
"""

from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import Normalize, TwoSlopeNorm

from lab import robots
from lab.dh import Chain
from lab.jacobian import geometric_jacobian, manipulability, rrr_det_jacobian
from lab.locale import say
from lab.plots import FONT, _equal_3d, _label_3d, _pi_math, _styled, _ticks

__all__ = [
    "FIGURES",
    "RRR_PATH",
    "plot_manipulability_ellipsoids",
    "plot_rrr_det_jacobian",
    "rrr_path",
]

#: The RRR's path of :func:`plot_manipulability_ellipsoids`: q(s) = q_a + s (q_b − q_a),
#: s ∈ [0, 1], from a bent elbow to one nearly straight (q3 = 0.06 rad, close to singular).
RRR_PATH = ((-0.6, -1.0, 2.3), (1.2, 0.2, 0.06))


def rrr_path(s, path=RRR_PATH) -> np.ndarray:
    """q(s) = q_a + s (q_b − q_a) for ``s`` (…,), shape (…, 3): a straight line in joint space."""
    s = np.asarray(s, dtype=float)
    q_a, q_b = (np.asarray(q, dtype=float) for q in path)
    return q_a + s[..., None] * (q_b - q_a)


def _pi_axis(axis, lo: float = -math.pi, hi: float = math.pi) -> None:
    """Ticks at multiples of π/2 in [lo, hi], labelled in mathtext (0, π/2, π, …)."""
    ticks = [k * math.pi / 2 for k in range(math.ceil(lo / (math.pi / 2) - 1e-9),
                                           math.floor(hi / (math.pi / 2) + 1e-9) + 1)]
    axis.set_ticks(ticks, [_pi_math(t) for t in ticks])


def _on_axis_curves(l: float, l3: float, m: int = 2001) -> list[np.ndarray]:
    """The curve l cos q2 + l3 cos(q2 + q3) = 0 in [−π, π]², as (q2, q3) pieces (k, 2).

    With l ≥ l3 it is parametrized by φ = q2 + q3: q2 = ±arccos(−(l3/l) cos φ), q3 = φ − q2
    (|l3/l| ≤ 1, so every φ has a solution and each sign is one smooth branch); with l < l3 by
    q2: q3 = ±arccos(−(l/l3) cos q2) − q2. Angles are wrapped into (−π, π], and each branch is
    cut where the wrap jumps, so that no piece crosses the plot."""
    t = np.linspace(-math.pi, math.pi, m)
    pieces = []
    for sign in (1.0, -1.0):
        if l >= l3:
            q2 = sign * np.arccos(-(l3 / l) * np.cos(t))
            q3 = t - q2
        else:
            q2 = t
            q3 = sign * np.arccos(-(l / l3) * np.cos(t)) - t
        q2, q3 = (np.pi - np.mod(np.pi - a, 2 * np.pi) for a in (q2, q3))
        cuts = np.flatnonzero((np.abs(np.diff(q2)) > math.pi) | (np.abs(np.diff(q3)) > math.pi))
        for piece in np.split(np.column_stack([q2, q3]), cuts + 1):
            if len(piece) > 1:
                pieces.append(piece)
    return pieces


@_styled
def plot_rrr_det_jacobian(l: float = robots.RRR_L, l3: float = robots.RRR_L3, n: int = 241,
                          ax=None):
    """det J of the RRR (:func:`lab.jacobian.rrr_det_jacobian`) over (q2, q3) ∈ [−π, π]².

    A diverging colour map on an n × n grid (red > 0, blue < 0, white at 0; the mesh has gid
    ``"detJ"``), and the singular curves where det J = 0: the lines q3 = 0 and q3 = ±π (sin q3
    = 0: the elbow straight or folded, gid ``"singular_elbow"``) and the curve
    l c2 + l3 c23 = 0 (P on the z_0 axis, gid ``"singular_axis"``, one line per piece). The
    lecture's configuration (π/6, −π/4, π/3) is marked. det J does not depend on q1.
    Returns the Figure.
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 3:
        raise ValueError(f"n must be an integer ≥ 3; got {n!r}")
    robots.rrr(l, l3)  # validates the lengths
    if ax is None:
        fig = plt.figure(figsize=(10.0, 7.6), layout="constrained")
        ax = fig.add_subplot()
    else:
        fig = ax.figure
    grid = np.linspace(-math.pi, math.pi, n)
    Q2, Q3 = np.meshgrid(grid, grid)
    det = rrr_det_jacobian(np.stack([np.zeros_like(Q2), Q2, Q3], axis=-1), l, l3)
    top = float(np.max(np.abs(det)))
    mesh = ax.pcolormesh(grid, grid, det, shading="nearest", cmap="RdBu_r",
                         norm=TwoSlopeNorm(0.0, -top, top), rasterized=True)
    mesh.set_gid("detJ")
    det_tex = r"$\det J$"
    cbar = fig.colorbar(mesh, ax=ax, shrink=0.9)
    cbar.set_label(say("plots_velocity.det_colorbar", det=det_tex), fontsize=FONT["label"])
    cbar.ax.tick_params(labelsize=FONT["tick"])
    for k, q3 in enumerate((-math.pi, 0.0, math.pi)):
        label = (say("plots_velocity.singular_elbow", expr=r"$\sin q_3 = 0$") if k == 0
                 else None)
        ax.axhline(q3, color="black", lw=3.5, ls="-", gid="singular_elbow", label=label)
    for k, piece in enumerate(_on_axis_curves(l, l3)):
        label = (say("plots_velocity.singular_axis", expr=r"$l\,c_2 + l_3\,c_{23} = 0$",
                     z0="$z_0$") if k == 0 else None)
        ax.plot(piece[:, 0], piece[:, 1], color="tab:green", lw=3.5, ls="--",
                gid="singular_axis", label=label)
    q = robots.RRR_Q
    ax.plot(q[1], q[2], marker="*", color="gold", markeredgecolor="black", markersize=20,
            ls="", gid="lecture_q",
            label=say("plots_velocity.lecture_q", q=r"$(\pi/6, -\pi/4, \pi/3)$"))
    _pi_axis(ax.xaxis)
    _pi_axis(ax.yaxis)
    ax.set_xlim(-math.pi - 0.05, math.pi + 0.05)
    ax.set_ylim(-math.pi - 0.12, math.pi + 0.12)
    ax.set_xlabel("$q_2$ (rad)")
    ax.set_ylabel("$q_3$ (rad)")
    lengths = f"$l$ = {l:g} m, $l_3$ = {l3:g} m"
    ax.set_title(say("plots_velocity.det_title", det=det_tex, lengths=lengths, q1="$q_1$"),
                 fontsize=FONT["title"])
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2, fontsize=FONT["legend"],
              framealpha=0.95)
    _ticks(ax)
    return fig


def _ellipsoid_lines(centre, J_v, dt: float, m: int = 48):
    """Latitude and longitude lines (each (m, 3)) of the ellipsoid centre + dt·J_v u, ‖u‖ = 1."""
    t = np.linspace(0.0, 2 * math.pi, m)
    lines = []
    for lat in np.linspace(-math.pi / 2, math.pi / 2, 7)[1:-1]:
        u = np.stack([np.cos(lat) * np.cos(t), np.cos(lat) * np.sin(t),
                      np.full_like(t, np.sin(lat))], axis=1)
        lines.append(u)
    for lon in np.linspace(0.0, math.pi, 6, endpoint=False):
        u = np.stack([np.cos(t) * np.cos(lon), np.cos(t) * np.sin(lon), np.sin(t)], axis=1)
        lines.append(u)
    return [centre + dt * u @ J_v.T for u in lines]


@_styled
def plot_manipulability_ellipsoids(chain: Chain | None = None, path=RRR_PATH, n: int = 6,
                                   dt: float = 0.1):
    """The RRR's velocity (manipulability) ellipsoids at P along a path in joint space.

    Along q(s) = :func:`rrr_path` (s ∈ [0, 1]) the left panel draws the path of the tool point
    P, the arm (its frame origins and P, thin) and at ``n`` evenly spaced s the ellipsoid
    {P + dt·J_v q̇ : ‖q̇‖ = 1 rad/s} (J_v the linear rows of
    :func:`lab.jacobian.geometric_jacobian` at P: where P moves in ``dt`` seconds at unit joint
    speed, to first order), as latitude and longitude lines (gid ``"ellipsoid<k>"``), coloured
    by its manipulability w = √det(J_v J_vᵀ). The right panel plots w(s) (gid ``"w"``) with the
    n values marked (gid ``"w_marks"``): as the elbow straightens (q3 → 0) the ellipsoid
    flattens into a disc and w falls towards 0. Returns the Figure.
    """
    chain = robots.rrr() if chain is None else chain
    if not isinstance(chain, Chain) or chain.n != 3 or chain.tool is None:
        raise ValueError("chain must be an RRR-like lab.dh.Chain of 3 joints with a tool point "
                         f"(lab.robots.rrr()); got {chain!r}")
    if isinstance(n, bool) or not isinstance(n, int) or n < 2:
        raise ValueError(f"n must be an integer ≥ 2; got {n!r}")
    if not (isinstance(dt, int | float) and not isinstance(dt, bool) and dt > 0):
        raise ValueError(f"dt must be a positive time in seconds; got {dt!r}")
    fine = np.linspace(0.0, 1.0, 201)
    q_fine = rrr_path(fine, path)
    P_fine = chain.fk(q_fine)[:, :3, 3]
    w_fine = manipulability(geometric_jacobian(chain, q_fine)[:, :3])
    s_marks = np.linspace(0.0, 1.0, n)
    q_marks = rrr_path(s_marks, path)
    J_marks = geometric_jacobian(chain, q_marks)[:, :3]
    w_marks = manipulability(J_marks)

    fig = plt.figure(figsize=(15.0, 7.0))
    ax = fig.add_axes((0.0, 0.03, 0.52, 0.84), projection="3d")
    side = fig.add_axes((0.6, 0.12, 0.37, 0.7))
    cmap, norm = plt.get_cmap("viridis"), Normalize(0.0, float(np.max(w_fine)))
    ax.plot(*P_fine.T, color="black", lw=2.5, gid="path", label=say("plots_velocity.path"))
    frames = chain.frames(q_marks)
    points = [P_fine]
    for k, (q, J, w) in enumerate(zip(q_marks, J_marks, w_marks, strict=True)):
        arm = np.vstack([frames[k, :, :3, 3], chain.fk(q)[None, :3, 3]])
        ax.plot(*arm.T, color="0.45", lw=2, alpha=0.5, marker="o", markersize=3,
                gid=f"arm{k}", label=say("plots_velocity.arm", s=f"{s_marks[k]:.2g}")
                if k == 0 else None)
        colour = cmap(norm(w))
        for j, line in enumerate(_ellipsoid_lines(arm[-1], J, dt)):
            ax.plot(*line.T, color=colour, lw=1.3, gid=f"ellipsoid{k}",
                    label=say("plots_velocity.ellipsoid") if k == 0 and j == 0 else None)
            points.append(line)
        points.append(arm)
    _equal_3d(ax, np.vstack(points), margin=0.02)
    _label_3d(ax)
    ax.view_init(elev=24, azim=-62)
    ax.set_title(say("plots_velocity.ellipsoid_title", dt=f"{dt:g}"), fontsize=FONT["title"])
    ax.legend(loc="upper left", fontsize=FONT["legend"])
    w_tex = r"$w = \sqrt{\det J_v J_v^{\mathsf{T}}}$"
    side.plot(fine, w_fine, color="tab:blue", lw=3, gid="w", label="$w(s)$")
    side.scatter(s_marks, w_marks, c=[cmap(norm(w)) for w in w_marks], s=110, zorder=3,
                 edgecolors="black", gid="w_marks", label=say("plots_velocity.w_marks"))
    side.set_xlabel(say("plots_velocity.w_xlabel"))
    side.set_ylabel(say("plots_velocity.w_ylabel", w="$w$"))
    side.set_title(say("plots_velocity.w_title", w=w_tex), fontsize=FONT["title"])
    side.set_ylim(0.0, 1.15 * float(np.max(w_fine)))
    side.grid(True, alpha=0.3)
    side.legend(loc="upper right", fontsize=FONT["legend"])
    q_end = ", ".join(f"{v:g}" for v in path[1])
    side.annotate(f"$q_3$ → {path[1][2]:g} rad\nq = ({q_end})", xy=(1.0, float(w_fine[-1])),
                  xytext=(0.55, 0.3 * float(np.max(w_fine))), fontsize=FONT["text"],
                  arrowprops={"arrowstyle": "->", "color": "0.3"})
    _ticks(side)
    return fig


#: The figures ``python -m lab plots`` writes from this module: (file name, function).
FIGURES = (
    ("rrr_det_jacobian", plot_rrr_det_jacobian),
    ("rrr_manipulability", plot_manipulability_ellipsoids),
)
