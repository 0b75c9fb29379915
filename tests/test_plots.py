"""The lecture's figures (lab.plots) and the Jacobians behind the gimbal ones (lab.sim).

Oracles, test by test: the files ``python -m lab plots`` writes (exist, non-empty, not blank,
read back with matplotlib / PIL / an XML parser); the data a figure shows against the library
that computes it independently (lab.rotations for the rates, lab.compare for the errors,
lab.dh for the chain); the gimbal's angular Jacobian from MuJoCo's mj_jacSite against the math
(its columns are the three joint axes in the world, built here from lab.rotations, and its
singular values are √(1 ± |cos ϑ|), 1); and the site Jacobian against finite differences of
MuJoCo's own site positions. The DH-parameter figure (plot_dh_parameters): the Agg canvas's
pixel statistics (not blank), the chain's DH table (which labels it must draw, and which zeros
it must not), and the frames of lab.dh.Chain.frames (themselves checked against MuJoCo in
test_compare; here also against the MuJoCo sites of models/puma560.xml) for the 3-D endpoints
of every segment, joint axis and arc.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # conftest also sets MPLBACKEND=Agg
import matplotlib.image as mpimg
import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.text import Text
from PIL import Image

from lab import plots, robots
from lab.__main__ import main
from lab.compare import compare
from lab.fonts import draw_messages
from lab.locale import say, use
from lab.rotations import (
    cardan_xyz_rates,
    euler_zxz_rates,
    matrix_from_cardan_xyz,
    matrix_from_euler_zxz,
    rot_x,
    rot_z,
)
from lab.sim import Sim, gimbal_jacobian_singular_values

MODELS = robots.MODELS_DIR
FIGURES = ["rrr_chain", "rrr_dh_parameters", "puma560_dh_parameters", "euler_zxz_rates",
           "cardan_xyz_rates", "gimbal_zxz_singular_values",
           "gimbal_xyz_singular_values", "rrr_workspace", "rrr_frame_errors",
           "rrr_det_jacobian", "rrr_manipulability"]  # the last two: lab.plots_velocity
UNITS = re.compile(r"\(.+\)|\[.+\]")


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


# ------------------------------------------------------------------ the files save_all writes


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """``python -m lab plots --out DIR`` once (it calls save_all): exit code, folder, paths."""
    out = tmp_path_factory.mktemp("figures")
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        code = main(["plots", "--out", str(out)])
    return code, out, [Path(line) for line in stdout.getvalue().split()]


def test_cli_plots_exits_0_and_prints_every_path(written):
    code, out, paths = written
    assert code == 0
    expected = [out / f"{name}.{fmt}" for name in FIGURES for fmt in ("png", "svg")]
    assert paths == [*expected, out / "gimbal_lock_zxz.gif"]


def test_every_png_is_an_image_that_is_not_blank(written):
    pngs = [p for p in written[2] if p.suffix == ".png"]
    assert len(pngs) == len(FIGURES)
    for path in pngs:
        assert path.is_file() and path.stat().st_size > 10_000, path
        rgb = mpimg.imread(path)[..., :3]
        assert rgb.shape[0] >= 600 and rgb.shape[1] >= 800, (path, rgb.shape)  # slide size
        assert rgb.std() > 0.05, path
        packed = (np.round(rgb * 255).astype(np.int64) * [65536, 256, 1]).sum(axis=-1)
        assert len(np.unique(packed)) > 100, path  # not a few flat colours


def test_every_svg_is_svg_with_drawn_content(written):
    svgs = [p for p in written[2] if p.suffix == ".svg"]
    assert len(svgs) == len(FIGURES)
    for path in svgs:
        assert path.stat().st_size > 10_000, path
        root = ET.parse(path).getroot()
        assert root.tag.endswith("svg"), path
        drawn = [e for e in root.iter() if e.tag.endswith(("path", "use", "image"))]
        assert len(drawn) > 50, path


def test_the_gif_has_many_frames_that_change(written):
    gif = written[2][-1]
    with Image.open(gif) as im:
        assert im.format == "GIF" and im.n_frames == 40
        im.seek(0)
        first = np.asarray(im.convert("RGB"), dtype=float)
        im.seek(im.n_frames - 1)
        last = np.asarray(im.convert("RGB"), dtype=float)
    assert first.std() > 10
    assert np.abs(first - last).mean() > 1.0  # the gimbal moved


def test_save_all_rejects_unknown_formats(tmp_path):
    with pytest.raises(ValueError, match="formats must be some of png, svg, pdf"):
        plots.save_all(tmp_path, formats=("jpg",))


# ------------------------------------------------------------------ readable, labelled figures


def _small_figures():
    rrr = robots.rrr()
    report = compare(rrr, robots.model_path("rrr"),
                     robots.random_q(rrr, 50, np.random.default_rng(1)))
    return {
        "chain": plots.plot_chain(rrr, robots.RRR_Q),
        "euler": plots.plot_euler_rates(),
        "cardan": plots.plot_cardan_rates(),
        "gimbal_zxz": plots.plot_gimbal_singular_values(MODELS / "gimbal_zxz.xml", "zxz", n=31),
        "gimbal_xyz": plots.plot_gimbal_singular_values(None, "xyz", n=31),
        "workspace": plots.plot_workspace(rrr, n=300),
        "errors": plots.plot_frame_errors(report),
    }


def test_plot_functions_return_labelled_figures_with_units_titles_legends():
    for name, fig in _small_figures().items():
        assert isinstance(fig, matplotlib.figure.Figure), name
        fig.canvas.draw()
        main_axes = [ax for ax in fig.axes if ax.get_label() != "<colorbar>"]
        assert main_axes, name
        for ax in main_axes:
            labels = [ax.get_xlabel(), ax.get_ylabel()]
            if ax.name == "3d":
                labels.append(ax.get_zlabel())
            for label in labels:
                assert label.strip() and UNITS.search(label), (name, label)
            assert ax.get_title().strip(), name
        assert main_axes[0].get_legend() is not None, name
        # slide size: every piece of text drawn is at least 12 pt
        texts = [t for t in fig.findobj(Text) if t.get_visible() and t.get_text().strip()]
        small = sorted({(t.get_text(), t.get_fontsize()) for t in texts
                        if t.get_fontsize() < 12})
        assert not small, (name, small[:5])


def test_draw_frame_draws_an_rgb_triad_and_needs_3d_axes():
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    D = np.eye(4)
    D[:3, :3] = rot_z(0.4)
    D[:3, 3] = (0.1, 0.2, 0.3)
    assert plots.draw_frame(ax, D, "$B_1$", length=0.2) is fig
    quivers = ax.collections
    assert len(quivers) == 3
    colours = [tuple(np.round(q.get_color()[0][:3], 3)) for q in quivers]
    expected = [tuple(np.round(matplotlib.colors.to_rgb(c), 3)) for c in plots.AXIS_COLOURS]
    assert colours == expected
    assert [t.get_text() for t in ax.texts] == ["$B_1$"]
    with pytest.raises(ValueError, match="3-D axes"):
        plots.draw_frame(plt.figure().add_subplot(), D)
    with pytest.raises(ValueError, match="D"):
        plots.draw_frame(ax, np.ones((4, 4)))


def test_plot_chain_links_join_the_dh_frame_origins_and_label_every_frame():
    rrr = robots.rrr()
    fig = plots.plot_chain(rrr, robots.RRR_Q)
    ax = fig.axes[0]
    frames = rrr.frames(robots.RRR_Q)
    expected = np.vstack([frames[:, :3, 3], (frames[-1] @ rrr.tool)[:3, 3]])  # B0..B3, P
    links = np.array(ax.lines[0].get_data_3d()).T
    np.testing.assert_allclose(links, expected, atol=1e-15)
    labels = {t.get_text() for t in ax.texts}
    assert labels == {"$B_{0}$, $B_{1}$, $B_{2}$", "$B_{3}$", "$P$"}  # B0..B2 share an origin
    assert len(ax.collections) >= 3 * 5  # a triad per frame
    with pytest.raises(ValueError, match="q has 2 values"):
        plots.plot_chain(rrr, [0.1, 0.2])


# ------------------------------------------------------------------ the numbers the figures show


def _line(ax, gid):
    (line,) = [ln for ln in ax.lines if ln.get_gid() == gid]
    return np.asarray(line.get_xdata(), float), np.asarray(line.get_ydata(), float)


def _marks(ax):
    return sorted(float(ln.get_xdata()[0]) for ln in ax.lines if ln.get_gid() == "singular")


def test_euler_rate_curves_are_lab_rotations_and_scale_like_1_over_sin_theta():
    omega = (0.0, 1.0, 0.0)
    ax = plots.plot_euler_rates(omega, phi=0.5).axes[0]
    theta, psi_dot = _line(ax, "psi_dot")
    assert theta.min() <= 1e-3 and theta.max() >= math.pi - 1e-3  # both singularities
    angles = np.stack([np.zeros_like(theta), theta, np.full_like(theta, 0.5)], axis=-1)
    rates = np.abs(euler_zxz_rates(angles, omega))
    shown = np.where(rates > 0, rates, np.nan)  # a log axis cannot show an exact 0
    for k, gid in enumerate(("psi_dot", "theta_dot", "phi_dot")):
        np.testing.assert_allclose(_line(ax, gid)[1], shown[:, k], rtol=1e-15)
    np.testing.assert_allclose(_line(ax, "norm")[1], np.linalg.norm(rates, axis=-1), rtol=1e-15)
    # ψ̇ = (sφ ω_x + cφ ω_y) / sin ϑ: the product with sin ϑ is one constant, cos 0.5
    ratio = psi_dot * np.sin(theta)
    assert np.ptp(ratio) / ratio.mean() < 1e-9
    assert ratio.mean() == pytest.approx(math.cos(0.5), rel=1e-12)
    # the overlay is c / sin ϑ, matched to the norm at the ϑ closest to the singularity
    _, overlay = _line(ax, "overlay")
    i = np.argmin(np.sin(theta))
    np.testing.assert_allclose(overlay * np.sin(theta), overlay[i] * np.sin(theta[i]),
                               rtol=1e-12)
    assert overlay[i] == pytest.approx(np.linalg.norm(rates[i]), rel=1e-12)
    assert _marks(ax) == [0.0, math.pi]  # both singularities marked (errata entry 4)
    # a grid through the singularities: those two angles are left out, the rest is drawn
    ax = plots.plot_euler_rates(omega, theta=np.linspace(0, math.pi, 11)).axes[0]
    np.testing.assert_allclose(_line(ax, "psi_dot")[0], np.linspace(0, math.pi, 11)[1:-1])


def test_cardan_rate_curves_are_lab_rotations_and_scale_like_1_over_cos_beta():
    omega = (1.0, 0.0, 0.0)
    ax = plots.plot_cardan_rates(omega, gamma=0.5).axes[0]
    beta, alpha_dot = _line(ax, "alpha_dot")
    assert beta.min() <= -math.pi / 2 + 1e-3 and beta.max() >= math.pi / 2 - 1e-3
    angles = np.stack([np.zeros_like(beta), beta, np.full_like(beta, 0.5)], axis=-1)
    rates = np.abs(cardan_xyz_rates(angles, omega))
    shown = np.where(rates > 0, rates, np.nan)  # γ̇ = 0 at β = 0 exactly: not on a log axis
    for k, gid in enumerate(("alpha_dot", "beta_dot", "gamma_dot")):
        np.testing.assert_allclose(_line(ax, gid)[1], shown[:, k], rtol=1e-15)
    ratio = alpha_dot * np.cos(beta)  # α̇ = (cγ ω_x − sγ ω_y) / cos β
    assert np.ptp(ratio) / ratio.mean() < 1e-9
    assert ratio.mean() == pytest.approx(math.cos(0.5), rel=1e-12)
    assert _marks(ax) == [-math.pi / 2, math.pi / 2]


def _joint_axes_zxz(psi, theta, phi):
    """The gimbal's hinge axes in the world, by lab.rotations: I_z, A_z(ψ) e_x, ᴵA_K e_z."""
    return np.column_stack([[0.0, 0.0, 1.0], rot_z(psi)[:, 0],
                            matrix_from_euler_zxz(psi, theta, phi)[:, 2]])


@pytest.mark.parametrize("theta", [0.0, 0.3, math.pi / 2, 2.0, math.pi])
def test_gimbal_jacr_columns_are_the_joint_axes_in_the_world(theta):
    """mj_jacSite's angular Jacobian of K = the three hinge axes (the math, lab.rotations)."""
    sim = Sim(MODELS / "gimbal_zxz.xml")
    jacp, jacr = sim.site_jacobian("K", [0.3, theta, -0.2])
    assert jacp.shape == jacr.shape == (3, 3)
    np.testing.assert_allclose(jacr, _joint_axes_zxz(0.3, theta, -0.2), atol=1e-15)
    np.testing.assert_allclose(jacp, 0.0, atol=1e-15)  # K sits on all three axes
    # and the Cardan gimbal: I_x, A_x(α) e_y, ᴵA_K e_z
    sim = Sim(MODELS / "gimbal_xyz.xml")
    beta = theta - math.pi / 2
    _, jacr = sim.site_jacobian("K", [0.3, beta, -0.2])
    axes = np.column_stack([[1.0, 0.0, 0.0], rot_x(0.3)[:, 1],
                            matrix_from_cardan_xyz(0.3, beta, -0.2)[:, 2]])
    np.testing.assert_allclose(jacr, axes, atol=1e-15)


def test_gimbal_singular_values_drop_from_rank_3_to_2_at_the_singular_angles():
    zxz, xyz = MODELS / "gimbal_zxz.xml", MODELS / "gimbal_xyz.xml"
    at_zero, at_half = gimbal_jacobian_singular_values(zxz, [0.0, math.pi / 2])
    assert at_zero[-1] < 1e-12 and at_zero[1] > 0.5       # rank 2 at ϑ = 0
    assert np.all(at_half > 0.5)                          # rank 3 at ϑ = π/2
    assert gimbal_jacobian_singular_values(zxz, math.pi)[-1] < 1e-12   # and at ϑ = π
    for beta in (-math.pi / 2, math.pi / 2):
        assert gimbal_jacobian_singular_values(xyz, beta)[-1] < 1e-12
    assert np.all(gimbal_jacobian_singular_values(xyz, 0.0) > 0.5)
    # the closed form: the Gram matrix of the axes has eigenvalues 1 ± |cos ϑ| and 1
    theta = np.linspace(0.0, math.pi, 37)
    c = np.abs(np.cos(theta))
    expected = np.column_stack([np.sqrt(1 + c), np.ones_like(c), np.sqrt(1 - c)])
    np.testing.assert_allclose(gimbal_jacobian_singular_values(zxz, theta), expected,
                               atol=1e-7)  # √ of a rounding-level eigenvalue near ϑ = π/2
    with pytest.raises(ValueError, match="3 joint coordinates"):
        gimbal_jacobian_singular_values(robots.model_path("puma560"), [0.1])


def test_gimbal_plot_shows_the_singular_values_and_marks_the_singular_angles():
    ax = plots.plot_gimbal_singular_values(None, "zxz", n=181).axes[0]
    theta, sigma3 = _line(ax, "sigma3")
    np.testing.assert_allclose(theta, np.linspace(0, math.pi, 181))
    np.testing.assert_allclose(
        np.column_stack([_line(ax, f"sigma{k}")[1] for k in (1, 2, 3)]),
        gimbal_jacobian_singular_values(MODELS / "gimbal_zxz.xml", theta), rtol=0, atol=0)
    assert sigma3[0] < 1e-12 and sigma3[-1] < 1e-12 and sigma3[90] == pytest.approx(1.0)
    assert ax.get_yscale() == "linear" and "y축은 선형" in ax.get_title()  # Korean by default
    with use("en"):
        ax = plots.plot_gimbal_singular_values(None, "zxz", n=31).axes[0]
    assert "linear y" in ax.get_title()
    assert _marks(ax) == [0.0, math.pi]
    with pytest.raises(ValueError, match="which must be 'zxz'"):
        plots.plot_gimbal_singular_values(None, "zyz")


def test_site_jacobian_matches_finite_differences_of_mujoco_site_positions():
    sim = Sim(robots.model_path("rrr"))
    q = np.array([0.4, -0.7, 1.1])
    jacp, jacr = sim.site_jacobian("P", q)
    assert jacp.shape == jacr.shape == (3, 3)
    h = 1e-6
    numeric = np.column_stack([
        (sim.site_poses(["P"], q + h * e)[0, :3, 3] - sim.site_poses(["P"], q - h * e)[0, :3, 3])
        / (2 * h) for e in np.eye(3)])
    np.testing.assert_allclose(jacp, numeric, atol=1e-8)
    # the RRR's joint axes in the world: z_1, z_2, z_3 of the DH frames B1, B2, B3
    frames = robots.rrr().frames(q)
    np.testing.assert_allclose(jacr, frames[1:, :3, 2].T, atol=1e-15)
    with pytest.raises(ValueError, match=r"no site named 'Q'.*B0, B1, B2, B3, P"):
        sim.site_jacobian("Q")
    with pytest.raises(ValueError, match="q has 2 values"):
        sim.site_jacobian("P", [0.1, 0.2])


def test_frame_errors_are_the_compare_errors_and_exact_zeros_still_plot():
    rrr = robots.rrr()
    report = compare(rrr, robots.model_path("rrr"),
                     robots.random_q(rrr, 200, np.random.default_rng(4)))
    pos, rot = plots.frame_errors(report)
    assert pos.shape == rot.shape == (200, 5)
    np.testing.assert_array_equal(pos.max(axis=0), [f.position_error for f in report.frames])
    np.testing.assert_array_equal(rot.max(axis=0), [f.rotation_error for f in report.frames])
    ax = plots.plot_frame_errors(report).axes[0]
    assert ax.get_yscale() == "log" and "1e-17" in ax.get_ylabel()
    assert any(np.allclose(ln.get_ydata(), 1e-12) for ln in ax.lines)  # the tolerance line
    # a report whose errors are all exactly zero: every point sits on the floor, in view
    exact = dataclasses.replace(report, mj=report.dh.copy())
    ax = plots.plot_frame_errors(exact).axes[0]
    points = np.vstack([c.get_offsets() for c in ax.collections if len(c.get_offsets())])
    assert points.shape[0] == 2 * 200 * 5
    assert np.all(points[:, 1] == plots.ERROR_FLOOR)
    lo, hi = ax.get_ylim()
    assert lo < plots.ERROR_FLOOR < 1e-12 < hi


def test_workspace_points_are_tool_positions_within_the_rrr_reach():
    rrr = robots.rrr()
    fig = plots.plot_workspace(rrr, n=500, seed=3)
    top = next(ax for ax in fig.axes if ax.name != "3d" and ax.get_label() != "<colorbar>")
    xy = top.collections[0].get_offsets()
    q = robots.random_q(rrr, 500, np.random.default_rng(3))
    np.testing.assert_allclose(xy, rrr.fk(q)[:, :2, 3], atol=1e-15)
    # B0, B1 and B2 share the origin, so ‖⁰r_0P‖ ≤ l + l_3 = 0.7 m
    assert np.all(np.linalg.norm(rrr.fk(q)[:, :3, 3], axis=-1) <= 0.7 + 1e-12)
    fig = plt.figure()
    ax = fig.add_subplot(projection="3d")
    assert plots.plot_workspace(rrr, n=50, ax=ax) is fig


def test_gimbal_axes_align_at_the_lock():
    (A1, _, AK), local = plots.gimbal_axes("zxz", 0.3, 0.0, -0.2)
    assert local == (2, 0, 2)
    np.testing.assert_allclose(AK[:, 2], A1[:, 2], atol=1e-15)   # φ axis = ψ axis
    (A1, _, AK), local = plots.gimbal_axes("xyz", 0.3, math.pi / 2, -0.2)
    np.testing.assert_allclose(abs(AK[:, 2] @ A1[:, 0]), 1.0, atol=1e-15)


# ------------------------------------------------------------------ the DH parameters drawn


def _dh_cases():
    """(name, chain, q, kwargs): the RRR at the lecture's q, the PUMA 560 as `plots` draws it."""
    return [("rrr", robots.rrr(), np.array(robots.RRR_Q), {}),
            ("puma560", robots.puma560(), np.array(plots.PUMA560_DH_Q), plots.PUMA560_DH_VIEW)]


def _gid_texts(fig):
    return {t.get_gid(): t for t in fig.findobj(Text) if t.get_gid()}


def _gid_line(ax, gid):
    (line,) = [ln for ln in ax.lines if ln.get_gid() == gid]
    return np.array(line.get_data_3d()).T


def _expected_labels(chain, q):
    """Oracle: the DH table itself. The gid and text of every label of a non-zero parameter."""
    from lab.dh import format_angle

    expected, zeros = {}, set()
    for i, (row, qi) in enumerate(zip(chain.rows, q, strict=True), start=1):
        theta = row.theta + (qi if row.revolute else 0.0)
        d = row.d + (0.0 if row.revolute else qi)
        values = {f"a_{i - 1}": (row.a, rf"$a_{{{i - 1}}}$ = {row.a:.4g} m"),
                  f"d_{i}": (d, rf"$d_{{{i}}}$ = {d:.4g} m"),
                  f"alpha_{i - 1}": (row.alpha, rf"$\alpha_{{{i - 1}}}$ = "
                                     f"{format_angle(row.alpha)}"),
                  f"theta_{i}": (theta, rf"$\theta_{{{i}}}$ = {format_angle(theta)}")}
        for key, (value, text) in values.items():
            if abs(value) < 1e-12:
                zeros.add(key)
            else:
                text = text.replace("-", "−")
                if key.startswith("theta") and "π" not in text:
                    text += " rad"
                expected[key] = text
    return expected, zeros


def _expected_frame_groups(chain, q):
    """Oracle: Chain.frames. Frames whose origins coincide, as gids and grouped texts."""
    origins = chain.frames(q)[:, :3, 3]
    groups = []
    for k, o in enumerate(origins):
        for g in groups:
            if np.linalg.norm(origins[g[0]] - o) < 1e-9:
                g.append(k)
                break
        else:
            groups.append([k])
    out = {}
    for g in groups:
        names = [f"B{k}" for k in g]
        gid = ("frames:" if len(g) > 1 else "frame:") + "=".join(names)
        out[gid] = " = ".join(f"$B_{{{k}}}$" for k in g)
    return out


@pytest.mark.parametrize("case", _dh_cases(), ids=lambda c: c[0])
def test_dh_figure_is_not_blank_on_the_agg_canvas(case):
    """Oracle: pixel statistics of the Agg canvas, and the parameter colours being present."""
    _, chain, q, view = case
    fig = plots.plot_dh_parameters(chain, q, **view)
    fig.canvas.draw()
    rgb = np.asarray(fig.canvas.buffer_rgba())[..., :3].astype(float) / 255
    assert rgb.shape[0] >= 600 and rgb.shape[1] >= 800  # slide size at the default dpi
    assert rgb.std() > 0.05
    packed = (np.round(rgb * 255).astype(np.int64) * [65536, 256, 1]).sum(axis=-1)
    assert len(np.unique(packed)) > 200
    for kind in ("a", "alpha"):  # both robots have a non-zero a and α: their colours show
        colour = np.array(matplotlib.colors.to_rgb(plots.DH_COLOURS[kind]))
        assert (np.abs(rgb - colour).max(axis=-1) < 0.02).sum() > 100, kind


@pytest.mark.parametrize("case", _dh_cases(), ids=lambda c: c[0])
def test_dh_figure_draws_every_label_it_promises_and_no_zero_parameter(case):
    """Oracle: the chain's DH table (the labels) and Chain.frames (the grouped frame labels)."""
    _, chain, q, view = case
    fig = plots.plot_dh_parameters(chain, q, **view)
    texts = _gid_texts(fig)
    ax = fig.axes[0]
    expected, zeros = _expected_labels(chain, q)
    for key in expected:
        assert any(ln.get_gid() == key for ln in ax.lines), key  # its segment or arc
    gids = {ln.get_gid() for ln in ax.lines}
    for key in zeros:
        assert f"label:{key}" not in texts and key not in gids, key
    for key in expected:
        assert f"label:{key}" in texts, key
        assert texts[f"label:{key}"].get_text() == expected[key]
    frames = {g: t.get_text() for g, t in texts.items() if g.startswith(("frame:", "frames:"))}
    assert frames == _expected_frame_groups(chain, q)
    for i in range(1, chain.n + 1):
        assert texts[f"label:joint_axis_{i}"].get_text() == f"$z_{{{i}}}$ (관절 {i})"
    assert "dh_table" in texts  # every value, zeros too, in the table
    small = [t.get_text() for t in fig.findobj(Text)
             if t.get_visible() and t.get_text().strip() and t.get_fontsize() < 12]
    assert not small, small[:5]
    assert ax.get_legend() is not None and ax.get_title()


def test_rrr_frames_that_coincide_get_one_grouped_label():
    """Oracle: the lecture (B_0 = B_1 = B_2 at the shoulder), via Chain.frames."""
    fig = plots.plot_dh_parameters(robots.rrr(), robots.RRR_Q)
    texts = _gid_texts(fig)
    assert texts["frames:B0=B1=B2"].get_text() == "$B_{0}$ = $B_{1}$ = $B_{2}$"
    assert texts["frame:B3"].get_text() == "$B_{3}$"
    assert not any(g in texts for g in ("frame:B0", "frame:B1", "frame:B2"))
    # each keeps its own triad: 3 arrows for each of the 4 frames (plus the arcs' heads)
    assert len(fig.axes[0].collections) >= 3 * 4


@pytest.mark.parametrize("case", _dh_cases(), ids=lambda c: c[0])
def test_dh_segments_axes_and_arcs_sit_on_the_chain_frames(case):
    """Oracle: Chain.frames. a_{i-1} runs from B_{i-1}'s origin along x_{i-1} for |a_{i-1}|,
    d_i ends at B_i's origin along z_i, the joint axis z_i passes through B_i's origin; the
    α arc turns z_{i-1} into z_i, the θ arc x_{i-1} into x_i."""
    _, chain, q, view = case
    fig = plots.plot_dh_parameters(chain, q, **view)
    ax = fig.axes[0]
    F = chain.frames(q)
    gids = {ln.get_gid() for ln in ax.lines}
    for i, row in enumerate(chain.rows, start=1):
        P, D = F[i - 1], F[i]
        foot = P[:3, 3] + row.a * P[:3, 0]  # where the common normal meets z_i
        if f"a_{i - 1}" in gids:
            seg = _gid_line(ax, f"a_{i - 1}")
            np.testing.assert_allclose(seg[0], P[:3, 3], atol=1e-12)
            np.testing.assert_allclose(seg[-1] - seg[0], row.a * P[:3, 0], atol=1e-12)
        if f"d_{i}" in gids:
            seg = _gid_line(ax, f"d_{i}")
            np.testing.assert_allclose(seg[-1], D[:3, 3], atol=1e-12)
            np.testing.assert_allclose(seg[0], foot, atol=1e-12)
            step = seg[-1] - seg[0]
            np.testing.assert_allclose(np.cross(step, D[:3, 2]), 0.0, atol=1e-12)
        # the chain of segments joins the frame origins: foot + d_i z_i = B_i's origin
        np.testing.assert_allclose(foot + (D[:3, 3] - foot) @ D[:3, 2] * D[:3, 2], D[:3, 3],
                                   atol=1e-12)
        axis = _gid_line(ax, f"joint_axis_{i}")
        np.testing.assert_allclose(axis.mean(axis=0), D[:3, 3], atol=1e-12)
        np.testing.assert_allclose(np.cross(axis[-1] - axis[0], D[:3, 2]), 0.0, atol=1e-12)
        if f"alpha_{i - 1}" in gids:
            arc = _gid_line(ax, f"alpha_{i - 1}")
            start, end = (arc[0] - foot), (arc[-1] - foot)
            np.testing.assert_allclose(start / np.linalg.norm(start), P[:3, 2], atol=1e-12)
            np.testing.assert_allclose(end / np.linalg.norm(end), D[:3, 2], atol=1e-12)
        if f"theta_{i}" in gids:
            arc = _gid_line(ax, f"theta_{i}")
            start, end = (arc[0] - D[:3, 3]), (arc[-1] - D[:3, 3])
            np.testing.assert_allclose(start / np.linalg.norm(start), P[:3, 0], atol=1e-12)
            np.testing.assert_allclose(end / np.linalg.norm(end), D[:3, 0], atol=1e-12)


def test_dh_figure_origins_are_mujocos_sites_for_the_puma560():
    """Oracle: MuJoCo, the sites B0 … B6 of models/puma560.xml at the figure's q."""
    chain, q = robots.puma560(), np.array(plots.PUMA560_DH_Q)
    fig = plots.plot_dh_parameters(chain, q)
    ax = fig.axes[0]
    sites = Sim(robots.model_path("puma560")).site_poses(chain.frame_names, q)[:, :3, 3]
    for i in range(1, chain.n + 1):
        axis = _gid_line(ax, f"joint_axis_{i}")
        np.testing.assert_allclose(axis.mean(axis=0), sites[i], atol=1e-9)
    np.testing.assert_allclose(_gid_line(ax, "a_2")[0], sites[2], atol=1e-9)
    np.testing.assert_allclose(_gid_line(ax, "d_3")[-1], sites[3], atol=1e-9)
    np.testing.assert_allclose(_gid_line(ax, "d_4")[-1], sites[4], atol=1e-9)


def test_a_standard_chain_is_drawn_in_its_modified_form():
    """Oracle: Chain.to_modified (same fk, checked in test_convert): the SCARA's standard table
    is drawn as its modified one, and the title says it was converted."""
    scara = robots.scara()
    q = np.array([0.3, -0.5, 0.1, 0.4])
    fig = plots.plot_dh_parameters(scara, q)
    ax = fig.axes[0]
    assert say("plots.dh_converted").strip() in ax.get_title()
    assert say("plots.dh_converted", lang="en") == " (converted from a standard table)"
    modified = scara.to_modified()
    F = modified.frames(q)
    expected, _ = _expected_labels(modified, q)
    texts = _gid_texts(fig)
    assert {k: texts[f"label:{k}"].get_text() for k in expected} == expected
    np.testing.assert_allclose(_gid_line(ax, "d_3")[-1], F[3, :3, 3], atol=1e-12)  # prismatic
    assert texts["label:d_3"].get_text() == "$d_{3}$ = 0.1 m"


def test_plot_dh_parameters_rejects_bad_input():
    with pytest.raises(ValueError, match=r"chain must be a lab\.dh\.Chain"):
        plots.plot_dh_parameters("rrr")
    with pytest.raises(ValueError, match="q has 2 values"):
        plots.plot_dh_parameters(robots.rrr(), [0.1, 0.2])
    with pytest.raises(ValueError, match="3-D axes"):
        plots.plot_dh_parameters(robots.rrr(), ax=plt.figure().add_subplot())


def test_cli_plots_writes_the_dh_parameter_figures(written):
    """Oracle: the files themselves (PIL reads them; not blank)."""
    code, out, paths = written
    assert code == 0
    for name in ("rrr_dh_parameters", "puma560_dh_parameters"):
        assert out / f"{name}.png" in paths and out / f"{name}.svg" in paths
        with Image.open(out / f"{name}.png") as im:
            rgb = np.asarray(im.convert("RGB"), dtype=float)
        assert rgb.std() > 10 and rgb.shape[1] >= 1200


# ------------------------------------------------------------------ Hangul in the figures


def test_the_notebooks_figures_are_korean_and_miss_no_glyph():
    """Oracle: matplotlib's missing-glyph warning while drawing each figure the notebooks use
    (grep notebooks/*.ipynb: plot_chain, plot_euler_rates, plot_cardan_rates,
    plot_gimbal_singular_values, plot_dh_parameters, plot_workspace, plot_frame_errors), in
    the default language (Korean: Hangul in the title) and in English (none), also on an
    ``ax`` made before the plotting call, with matplotlib's default font."""
    hangul = re.compile("[\uac00-\ud7af]")
    rrr = robots.rrr()
    figures = dict(_small_figures())
    figures["dh"] = plots.plot_dh_parameters(rrr, robots.RRR_Q)
    for name, fig in figures.items():
        titles = " ".join(ax.get_title() for ax in fig.axes)
        assert hangul.search(titles), (name, titles)
        warned = draw_messages(fig)
        assert not warned, (name, warned)  # no missing glyph, nor any other complaint
    _, ax = plt.subplots()  # made with the default font, before the call
    fig = plots.plot_euler_rates(ax=ax)
    assert not draw_messages(fig)
    with use("en"):
        english = plots.plot_euler_rates()
    assert not hangul.search(english.axes[0].get_title())
    assert "Euler rates" in english.axes[0].get_title()


def _view_cases():
    """The three robots of issue 18's figures: the RRR at the lecture's q, the PUMA 560 as
    `plots` draws it, the Stanford arm with its prismatic q_3 > 0 (lab.plots.illustrative_q)."""
    stanford = robots.stanford_arm()
    q = plots.illustrative_q(stanford)
    assert q[2] > 0.3  # the wrist off the shoulder: mid-stroke of [0.30, 1.27] m
    return [("rrr", robots.rrr(), np.array(robots.RRR_Q)),
            ("puma560", robots.puma560(), np.array(plots.PUMA560_DH_Q)),
            ("stanford", stanford, q)]


@pytest.fixture(scope="module", params=_view_cases(), ids=lambda c: c[0])
def dh_figure(request):
    _, chain, q = request.param
    fig = plots.plot_dh_parameters(chain, q)
    fig.canvas.draw()
    yield chain, q, fig
    plt.close(fig)


def test_every_arc_is_seen_face_on_enough(dh_figure):
    """Oracle: geometry of the drawn figure. The view direction from the 3-D axes' elev and
    azim, v = (cos e cos a, cos e sin a, sin e) (matplotlib's convention; the projection is
    orthographic, so one v for all); each drawn α/θ arc's plane from its own points (the
    normal: the smallest singular vector of the centred points, with the arc's centre, the
    foot of the common normal or B_i's origin, from Chain.frames). Every plane makes ≥ 30°
    with v: |n · v| ≥ sin 30°."""
    chain, q, fig = dh_figure
    ax = fig.axes[0]
    assert ax.name == "3d" and np.isinf(ax._focal_length)  # set_proj_type("ortho")
    e, a = np.radians(ax.elev), np.radians(ax.azim)
    v = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    mod = chain.to_modified() if chain.convention != "modified" else chain
    F = mod.frames(q)
    arcs = [ln for ln in ax.lines if str(ln.get_gid()).startswith(("alpha_", "theta_"))
            and "_ref_" not in str(ln.get_gid())]
    expected = sum(abs(r.alpha) > 1e-12 for r in mod.rows) + sum(
        abs(r.theta + (qi if r.revolute else 0.0)) > 1e-12 for r, qi in zip(mod.rows, q,
                                                                           strict=True))
    assert len(arcs) == expected and expected >= 3
    for line in arcs:
        pts = np.array(line.get_data_3d()).T
        kind, i = line.get_gid().split("_")
        i = int(i)
        centre = (F[i][:3, 3] + mod.rows[i].a * F[i][:3, 0] if kind == "alpha"
                  else F[i][:3, 3])
        _, _, vt = np.linalg.svd(np.vstack([pts - centre]))
        normal = vt[-1]
        angle = np.degrees(np.arcsin(min(1.0, abs(float(normal @ v)))))
        assert angle >= 30.0, (line.get_gid(), angle)


def _boxes(fig):
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    canvas = FigureCanvasAgg(fig)  # (the autouse fixture closed the figure's pyplot canvas)
    canvas.draw()
    renderer = canvas.get_renderer()
    ax = fig.axes[0]
    labels = [t for t in ax.texts if t.get_visible() and t.get_text().strip()]
    # the text's own box (an Annotation's extent would add its leader line)
    return labels, [Text.get_window_extent(t, renderer) for t in labels], renderer


def test_no_two_labels_overlap_in_the_drawn_figure(dh_figure):
    """Oracle: matplotlib's renderer: the window extent (pixels) of every label's text in
    the 3-D axes as drawn; no two overlap, none overlaps the legend, every one lies in the
    figure (leader lines may cross other labels)."""
    _, _, fig = dh_figure
    labels, boxes, renderer = _boxes(fig)
    assert len(labels) >= 10
    legend = fig.axes[0].get_legend().get_window_extent(renderer)
    W, H = fig.canvas.get_width_height()  # the Agg canvas _boxes drew
    for k, (t, b) in enumerate(zip(labels, boxes, strict=True)):
        assert not b.overlaps(legend), t.get_text()
        assert 0 <= b.x0 and b.x1 <= W and 0 <= b.y0 and b.y1 <= H, t.get_text()
        for t2, b2 in zip(labels[k + 1:], boxes[k + 1:], strict=True):
            assert not b.overlaps(b2), (t.get_text(), t2.get_text())


def test_the_table_headers_are_the_lectures_symbols_in_math(dh_figure):
    """Oracle: the lecture's notation α_{i-1}, a_{i-1}, d_i, θ_i, written as mathtext (no raw
    "α_{i-1}" in the figure): the header cells of the drawn table."""
    chain, _, fig = dh_figure
    tables = [t for a in fig.axes for t in a.tables]
    assert len(tables) == 1
    cells = tables[0].get_celld()
    headers = [cells[0, c].get_text().get_text() for c in range(5)]
    assert headers == ["$i$", r"$\alpha_{i-1}$", "$a_{i-1}$", "$d_i$", r"$\theta_i$"]
    assert len({r for r, _ in cells}) == chain.n + 1  # a row per joint under the headers
    raw = [t.get_text() for t in fig.findobj(Text) if "_{" in t.get_text()
           and "$" not in t.get_text()]
    assert not raw, raw


def test_the_view_is_the_callers_when_given():
    """Oracle: the elev/azim passed (backward compatible); dh_view's own rule on three
    orthogonal arc normals: the view it picks keeps each ≥ 33° off the arc planes."""
    fig = plots.plot_dh_parameters(robots.rrr(), robots.RRR_Q, elev=20.0, azim=-40.0)
    assert (fig.axes[0].elev, fig.axes[0].azim) == (20.0, -40.0)
    plt.close(fig)
    elev, azim = plots.dh_view(np.eye(3))
    e, a = np.radians(elev), np.radians(azim)
    v = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    assert np.all(np.abs(np.eye(3) @ v) >= np.sin(np.radians(33.0)) - 1e-12)


@pytest.mark.parametrize("chain", [robots.stanford_arm(), robots.scara(), robots.puma560()],
                         ids=["stanford", "scara", "puma560"])
def test_illustrative_q_turns_joints_and_extends_slides_and_has_a_good_view(chain):
    """Oracle: the chain's own limits (qlim) and dh_view's rule: prismatic joints at the
    middle of their limits (the Stanford arm's q_3 = (0.3048 + 1.27)/2 m > 0), revolute ones
    at 0 or ±0.35 rad with at least half of them turned, and a view exists from which every
    α/θ arc of the figure at that q is ≥ 33° off its plane."""
    q = plots.illustrative_q(chain)
    mod = chain.to_modified() if chain.convention != "modified" else chain
    turned = 0
    for qi, row in zip(q, mod.rows, strict=True):
        if row.revolute:
            assert qi in (0.0, 0.35, -0.35)
            turned += qi != 0.0
        else:
            assert qi == pytest.approx(0.5 * (row.qlim[0] + row.qlim[1]), abs=1e-15) and qi > 0
    assert turned >= sum(r.revolute for r in mod.rows) / 2
    fig = plots.plot_dh_parameters(chain, q)
    e, a = np.radians(fig.axes[0].elev), np.radians(fig.axes[0].azim)
    v = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    rows = plots.dh_parameters(mod, q)
    normals = [r["x_prev"] for r in rows if abs(r["alpha"]) > 1e-12]
    normals += [r["z"] for r in rows if abs(r["theta"]) > 1e-12]
    assert min(abs(n @ v) for n in normals) >= np.sin(np.radians(33.0)) - 1e-12


@pytest.mark.parametrize("chain", [robots.stanford_arm(), robots.scara(), robots.puma560()],
                         ids=["stanford", "scara", "puma560"])
def test_illustrative_q_is_seen_with_its_frame_origins_apart(chain):
    """Oracle: geometry of the drawn figure: the frame origins (Chain.frames at
    illustrative_q) and the view direction from the 3-D axes' elev and azim (matplotlib's
    orthographic v = (cos e cos a, cos e sin a, sin e)): every pair of distinct origins is
    seen at ≥ 0.6 of its length across the view, so no origin is drawn near another one
    that is far from it (the PUMA's wrist over its shoulder, as from azim −114° at q_5 = 0,
    is 0.38)."""
    q = plots.illustrative_q(chain)
    fig = plots.plot_dh_parameters(chain, q)
    e, a = np.radians(fig.axes[0].elev), np.radians(fig.axes[0].azim)
    plt.close(fig)
    v = np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])
    mod = chain.to_modified() if chain.convention != "modified" else chain
    origins = mod.frames(q)[:, :3, 3]
    pairs = [origins[i] - origins[j] for i in range(len(origins)) for j in range(i)]
    ratios = [np.linalg.norm(d - (d @ v) * v) / np.linalg.norm(d) for d in pairs
              if np.linalg.norm(d) > 1e-9]
    assert min(ratios) >= 0.6
    assert plots.origins_seen_apart(chain, q) == pytest.approx(min(ratios), abs=1e-12)
