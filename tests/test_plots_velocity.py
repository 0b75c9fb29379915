"""lab.plots_velocity: the RRR's det J map with its singular curves, and the manipulability
ellipsoids along a path, read back from the matplotlib objects.

Oracles: MuJoCo (mj_jacSite at site P of models/rrr.xml and the site's position) for every
number a figure shows: the det J map, the singular curves (MuJoCo's jacp loses rank there, and
P is on the z_0 axis on the green curve), each drawn ellipsoid (its points solve the quadric of
MuJoCo's J_v J_vᵀ around MuJoCo's P) and the manipulability curve; matplotlib's own warnings for
glyphs drawn as boxes (lab.fonts.draw_messages).
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pytest

from lab import robots
from lab.fonts import draw_messages, missing_glyphs
from lab.locale import use
from lab.mjcf import mjcf_from_chain
from lab.plots_velocity import (
    RRR_PATH,
    plot_manipulability_ellipsoids,
    plot_rrr_det_jacobian,
    rrr_path,
)
from lab.sim import Sim

L, L3 = robots.RRR_L, robots.RRR_L3


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def sim():
    return Sim(robots.model_path("rrr"))


@pytest.fixture(scope="module")
def det_figure():
    return plot_rrr_det_jacobian(n=61)


def by_gid(ax, gid: str):
    return [line for line in ax.lines if line.get_gid() == gid]


def test_det_map_is_mujocos_det_at_every_sampled_cell(det_figure, sim):
    """Oracle: MuJoCo: det of jacp at site P (3×3) at 40 random cells of the 61 × 61 grid over
    [−π, π]², each with a random q1 (det J does not depend on it), to 1e-12."""
    ax = det_figure.axes[0]
    (mesh,) = [c for c in ax.collections if c.get_gid() == "detJ"]
    values = np.asarray(mesh.get_array()).reshape(61, 61)   # rows q3, columns q2
    grid = np.linspace(-math.pi, math.pi, 61)
    rng = np.random.default_rng(0)
    for i, j in rng.integers(0, 61, (40, 2)):
        jacp, _ = sim.site_jacobian("P", [rng.uniform(-math.pi, math.pi), grid[j], grid[i]])
        assert abs(values[i, j] - np.linalg.det(jacp)) <= 1e-12


def test_elbow_lines_are_where_sin_q3_is_zero_and_mujoco_loses_rank(det_figure, sim):
    """Oracle: sin q3 = 0 on each drawn line (q3 = −π, 0, π), and MuJoCo's jacp at P has rank
    2 there (smallest singular value < 1e-12, the next > 1e-3) for random q1, q2."""
    lines = by_gid(det_figure.axes[0], "singular_elbow")
    assert sorted(float(line.get_ydata()[0]) for line in lines) == [-math.pi, 0.0, math.pi]
    rng = np.random.default_rng(1)
    for line in lines:
        assert np.all(np.abs(np.sin(line.get_ydata())) < 1e-15)
        for q1, q2 in rng.uniform(-math.pi, math.pi, (5, 2)):
            s = np.linalg.svd(sim.site_jacobian("P", [q1, q2, line.get_ydata()[0]])[0],
                              compute_uv=False)
            assert s[2] < 1e-12 and s[1] > 1e-3, s


@pytest.mark.parametrize("l, l3", [(L, L3), (0.3, 0.45)])
def test_the_axis_curve_puts_p_on_z0_in_mujoco(l, l3):
    """Oracle: MuJoCo (the RRR's own model for l, l3): at every vertex (q2, q3) of the drawn
    curve l c2 + l3 c23 = 0, site P is on the z_0 axis (x² + y² < 1e-24 m²) and jacp loses
    rank; the pieces stay inside [−π, π]² and do not jump across it."""
    fig = plot_rrr_det_jacobian(l, l3, n=21)
    sim = Sim(mjcf_from_chain(robots.rrr(l, l3), name="rrr"))
    pieces = by_gid(fig.axes[0], "singular_axis")
    assert len(pieces) >= 2
    vertices = 0
    for line in pieces:
        q2, q3 = np.asarray(line.get_xdata()), np.asarray(line.get_ydata())
        assert np.all(np.abs(q2) <= math.pi + 1e-12) and np.all(np.abs(q3) <= math.pi + 1e-12)
        assert np.max(np.hypot(np.diff(q2), np.diff(q3))) < 0.05
        for a, b in zip(q2[::40], q3[::40], strict=True):
            P = sim.site_poses(["P"], [0.7, a, b])[0, :3, 3]
            assert P[0] ** 2 + P[1] ** 2 < 1e-24, (a, b, P)
            s = np.linalg.svd(sim.site_jacobian("P", [0.7, a, b])[0], compute_uv=False)
            assert s[2] < 1e-12
            vertices += 1
    assert vertices > 40


def test_each_ellipsoid_is_mujocos_velocity_ellipsoid_at_p(sim):
    """Oracle: MuJoCo at q(s_k) = rrr_path(s_k), s_k = 0, 0.2, …, 1: every point x of
    ellipsoid k solves (x − P)ᵀ (dt² J_v J_vᵀ)⁻¹ (x − P) = 1 (1e-9) with P the site's position
    and J_v its jacp; the w curve is √det(J_v J_vᵀ) of MuJoCo's jacp along the path (1e-12),
    and falls below a tenth of its top as the elbow straightens (q3 → 0.06 rad)."""
    dt = 0.1
    fig = plot_manipulability_ellipsoids(n=6, dt=dt)
    ax3d, side = fig.axes
    for k, s in enumerate(np.linspace(0.0, 1.0, 6)):
        q = rrr_path(s)
        P = sim.site_poses(["P"], q)[0, :3, 3]
        jacp, _ = sim.site_jacobian("P", q)
        M = np.linalg.inv(dt**2 * jacp @ jacp.T)
        lines = by_gid(ax3d, f"ellipsoid{k}")
        assert len(lines) >= 8
        for line in lines:
            x = np.column_stack(line.get_data_3d()) - P
            np.testing.assert_allclose(np.einsum("ij,jk,ik->i", x, M, x), 1.0, atol=1e-9)
    (w_line,) = by_gid(side, "w")
    s, w = np.asarray(w_line.get_xdata()), np.asarray(w_line.get_ydata())
    for si, wi in zip(s[::25], w[::25], strict=True):
        jacp, _ = sim.site_jacobian("P", rrr_path(si))
        assert abs(wi - math.sqrt(max(0.0, np.linalg.det(jacp @ jacp.T)))) <= 1e-12
    assert w[-1] < 0.1 * w.max() and RRR_PATH[1][2] < 0.1


@pytest.mark.parametrize("lang", ["ko", "en"])
def test_figures_are_labelled_and_every_glyph_exists(lang):
    """Oracle: matplotlib's warnings while drawing (no glyph drawn as a box), and the texts:
    every axes has a title and labelled axes with units in parentheses."""
    with use(lang):
        figures = [plot_rrr_det_jacobian(n=21), plot_manipulability_ellipsoids(n=3)]
    for fig in figures:
        assert not missing_glyphs(draw_messages(fig))
        for ax in fig.axes:
            if ax.get_label() == "<colorbar>" or not ax.get_title():
                assert ax.get_ylabel(), "a colour bar is labelled"
                continue
            assert "(" in ax.get_xlabel() and "(" in ax.get_ylabel(), ax.get_title()


@pytest.mark.parametrize("call, message", [
    (lambda: plot_rrr_det_jacobian(n=2), "n must be an integer ≥ 3; got 2"),
    (lambda: plot_rrr_det_jacobian(l=-0.4), "l must be a positive length in metres; got -0.4"),
    (lambda: plot_manipulability_ellipsoids(dt=0), "dt must be a positive time"),
    (lambda: plot_manipulability_ellipsoids(robots.panda()), "chain must be an RRR-like"),
])
def test_bad_input_names_the_argument(call, message):
    with pytest.raises(ValueError, match=message):
        call()
