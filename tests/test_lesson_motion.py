"""lab.lesson_motion: the velocity ellipsoid as a MuJoCo geom, renders side by side, the finite
difference of a site's motion.

Oracles: MuJoCo's compiled model (the ellipsoid geom's size and world orientation, geom_size
and geom_xmat): every point centre + scale·J u with ‖u‖ = 1 lies on its surface; MuJoCo's
``mj_jacSite`` for the central difference (to 1e-8: truncation h² plus rounding ε/h); MuJoCo's
own renderer for the grid (each tile is the render of its scene from the same camera). Like
tests/test_render.py these do not skip: without EGL or OSMesa they fail with lab.render's
message.
"""

from __future__ import annotations

import numpy as np
import pytest

from lab import robots
from lab.lesson_motion import (
    MIN_SEMI_AXIS,
    ellipsoid_geom,
    show_side_by_side,
    side_by_side,
    site_velocity_fd,
    with_geoms,
    with_velocity_ellipsoid,
)
from lab.sim import Sim


def _ellipsoid(sim):
    import mujoco

    g = mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_GEOM, "ellipsoid")
    sim.set_q(np.zeros(sim.nq))
    mujoco.mj_kinematics(sim.model, sim.data)
    return (sim.data.geom_xpos[g].copy(), sim.data.geom_xmat[g].reshape(3, 3).copy(),
            sim.model.geom_size[g].copy())


def test_the_ellipsoid_geom_passes_through_every_image_of_a_unit_speed():
    """Oracle: MuJoCo's compiled geom: for a full-rank J, centre + s·J u (‖u‖ = 1) is on the
    surface Σ (y_k / size_k)² = 1 of the ellipsoid in its own frame (y = Rᵀ (x − centre))."""
    rng = np.random.default_rng(3)
    J, centre, scale = rng.normal(size=(3, 3)), np.array([0.1, -0.2, 0.3]), 0.25
    sim = Sim(with_geoms("rrr", ellipsoid_geom(centre, J, scale)))
    pos, R, size = _ellipsoid(sim)
    assert np.abs(pos - centre).max() < 1e-12
    u = rng.normal(size=(3, 200))
    u /= np.linalg.norm(u, axis=0)
    y = R.T @ (scale * J @ u)
    assert np.abs(np.sum((y / size[:, None]) ** 2, axis=0) - 1).max() < 1e-9


def test_a_singular_jacobian_gives_a_flat_disc_and_the_robot_is_unchanged():
    """Oracle: MuJoCo's compiled models: the RRR stretched (q3 = 0) loses the direction along
    the arm: the smallest semi-axis is MIN_SEMI_AXIS, along the arm (x_3 at q = 0 is world
    x); the robot's sites are where the plain model puts them."""
    chain = robots.rrr()
    q = np.zeros(3)
    sim = Sim(with_velocity_ellipsoid("rrr", chain, q, scale=0.5))
    pos, R, size = _ellipsoid(sim)
    assert np.abs(pos - [0.7, 0, 0]).max() < 1e-12
    k = int(np.argmin(size))
    assert size[k] == pytest.approx(MIN_SEMI_AXIS) and abs(abs(R[0, k]) - 1) < 1e-12
    plain = Sim(robots.model_path("rrr"))
    qs = np.random.default_rng(0).uniform(-3, 3, size=(20, 3))
    assert np.abs(sim.site_poses(None, qs) - plain.site_poses(None, qs)).max() < 1e-15


def test_bad_input_names_the_argument():
    with pytest.raises(ValueError, match=r"J: expected a finite \(3, n\)"):
        ellipsoid_geom([0, 0, 0], np.zeros((2, 3)))
    with pytest.raises(ValueError, match="scale: expected a positive number"):
        ellipsoid_geom([0, 0, 0], np.eye(3), scale=0)
    with pytest.raises(ValueError, match="centre: expected 3"):
        ellipsoid_geom([0, 0], np.eye(3))
    with pytest.raises(ValueError, match="model: expected MJCF text"):
        with_geoms("no_such_robot", "<geom/>")
    with pytest.raises(ValueError, match="geoms: expected MJCF <geom"):
        with_geoms("rrr", "<body/>")
    with pytest.raises(ValueError, match="titles: expected 2 titles"):
        side_by_side([("rrr", np.zeros(3)), ("rrr", np.ones(3))], titles=["a"])


@pytest.mark.parametrize("name", ["rrr", "panda"])
def test_the_central_difference_is_mujocos_jacobian(name):
    """Oracle: MuJoCo's mj_jacSite (linear rows) at random configurations, to 1e-8."""
    sim = Sim(robots.model_path(name))
    site = "P" if name == "rrr" else "flange"
    for q in np.random.default_rng(1).uniform(-2, 2, size=(5, sim.nq)):
        assert np.abs(site_velocity_fd(sim, site, q) - sim.site_jacobian(site, q)[0]).max() < 1e-8
    with pytest.raises(ValueError, match="h: expected a step"):
        site_velocity_fd(sim, site, np.zeros(sim.nq), h=0)


@pytest.mark.timeout(120)
def test_each_tile_is_the_render_of_its_scene_from_one_camera():
    """Oracle: MuJoCo's renderer (lab.render.render with the same covering camera): the grid
    of three scenes, two per row, holds each render in its place (a grey line between); the
    empty fourth place is the background; a title changes the pixels only in its tile's top band."""
    from lab.render import covering_camera, render

    qs = [np.zeros(3), np.array([0.5, -0.4, 1.0]), np.array([-1.0, 0.3, 2.0])]
    scenes = [("rrr", q) for q in qs]
    w, h = 160, 120
    grid = side_by_side(scenes, columns=2, width=w, height=h)
    assert grid.shape == (2 * h, 2 * w, 3)
    sim = Sim(robots.model_path("rrr"))
    cam = covering_camera(sim, np.array(qs))
    for k, q in enumerate(qs):
        r, c = divmod(k, 2)
        tile = grid[r * h:(r + 1) * h, c * w:(c + 1) * w]
        alone = render(sim, q, width=w, height=h, labels=True, background="light", camera=cam)
        assert np.array_equal(tile[1:, 1:], alone[1:, 1:])  # row and column 0: the grey line
    assert (grid[h + 1:, w + 1:] == 255).all()
    titled = side_by_side(scenes, titles=["가", "나", "다"], columns=2, width=w, height=h)
    changed = np.argwhere((titled != grid).any(axis=2))
    assert len(changed) and (changed[:, 0] % h < h // 3).all()


def test_importing_lesson_motion_loads_no_simulator_or_pictures():
    """Oracle: sys.modules after a fresh import in a subprocess (floor 5 imports its heavy
    packages inside the functions that need them)."""
    import subprocess
    import sys

    code = ("import sys, lab.lesson_motion; print(sorted(m for m in ('mujoco', 'matplotlib', "
            "'PIL', 'IPython') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=60, check=True).stdout
    assert out.strip() == "[]"


@pytest.mark.timeout(120)
def test_show_side_by_side_displays_one_marked_png_of_the_grid(monkeypatch):
    """Oracle: what IPython's display receives (patched to record): one PNG marked as a MuJoCo
    render of the first scene's model, kind "image", whose pixels (read back by PIL) are the
    grid side_by_side returns; joint_axes changes the picture (MuJoCo's joint lines)."""
    import io

    import IPython.display
    from PIL import Image

    from lab.notebook import RENDER_MARKER

    shown = []
    monkeypatch.setattr(IPython.display, "display", lambda obj, **kw: shown.append((obj, kw)))
    scenes = [("rrr", np.zeros(3)), ("rrr", np.array([0.4, -0.3, 1.2]))]
    grid = show_side_by_side(scenes, titles=["가", "나"], width=160, height=120, joint_axes=True)
    assert len(shown) == 1
    bundle, kw = shown[0]
    assert kw["metadata"][RENDER_MARKER] == {"render": "rrr", "kind": "image"}
    assert kw["metadata"]["image/png"] == {"width": 320, "height": 120}
    with Image.open(io.BytesIO(bundle["image/png"])) as im:
        assert np.array_equal(np.asarray(im.convert("RGB")), grid)
    plain = side_by_side(scenes, titles=["가", "나"], width=160, height=120)
    assert (plain != grid).any(axis=2).sum() > 50
