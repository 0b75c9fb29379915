"""MuJoCo offscreen rendering (lab.render) and ``python -m lab render``.

Oracles: MuJoCo's own renderer, compared with itself under controlled changes. The robot's
render differs from the render of an empty scene (the same floor and light, nothing else) from
the same camera, most of all around the image centre where the camera aims; two configurations
give two pictures; the site frames add pixels. The CLI writes a PNG that PIL reads back.
The joint axes (``joint_axes=True``) change the picture where MuJoCo's own camera
(``mjv_updateScene``'s ``scene.camera``) projects points of each joint's axis (MuJoCo's
``xanchor``/``xaxis``), and nowhere far from them; the axes lie on the DH frames' z_i
(lab.dh.Chain.frames), their labels just beyond their ends; coinciding sites (B0 = B1 = B2, by
Chain.frames) are drawn apart, each triad in its colours where MuJoCo's camera projects it, each
labelled once (one shared label without the triads); an axis inside its site's box sticks out.

These tests do not skip: on a machine without EGL or OSMesa they fail with lab.render's
message saying what to install (the lab's CI machines have EGL).
"""

from __future__ import annotations

import math
import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from lab import render as render_module
from lab import robots
from lab.__main__ import main
from lab.render import free_camera, project, render, save_png

RRR = robots.model_path("rrr")

# models/rrr.xml with its robot (pedestal, sites and bodies) taken out: the floor and the light.
EMPTY = """
<mujoco model="empty">
  <visual><global offwidth="800" offheight="600"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.9 0.9 0.9" rgb2="0.75 0.75 0.75"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8"/>
  </asset>
  <worldbody>
    <light pos="0.5 -0.5 1.5" dir="-0.3 0.3 -1"/>
    <geom name="floor" type="plane" pos="0 0 -0.5" size="1 1 0.01" material="grid"/>
  </worldbody>
</mujoco>
"""


def _diff(a, b) -> float:
    return float(np.abs(a.astype(float) - b.astype(float)).mean())


@pytest.fixture(scope="module")
def camera():
    return free_camera(RRR, robots.RRR_Q)


@pytest.fixture(scope="module")
def rrr_image(camera):
    return render(RRR, q=robots.RRR_Q, camera=camera)


def test_render_returns_an_rgb_image(rrr_image):
    assert rrr_image.shape == (600, 800, 3) and rrr_image.dtype == np.uint8  # 800 px by default
    assert rrr_image.std() > 20
    small = render(RRR, q=robots.RRR_Q, width=320, height=200)
    assert small.shape == (200, 320, 3)


def test_the_robot_is_in_the_picture_against_an_empty_scene(rrr_image, camera):
    empty = render(EMPTY, camera=camera)
    assert empty.shape == rrr_image.shape
    assert _diff(rrr_image, empty) > 2.0  # the arm, its triads and its shadow
    h, w = rrr_image.shape[:2]
    centre = (slice(h // 4, 3 * h // 4), slice(w // 4, 3 * w // 4))
    changed = np.any(rrr_image[centre] != empty[centre], axis=-1)
    assert _diff(rrr_image[centre], empty[centre]) > 8.0
    assert changed.mean() > 0.05  # the robot covers a good part of the centre


def test_two_configurations_give_two_pictures(rrr_image, camera):
    other = render(RRR, q=[-1.0, 0.4, -0.8], camera=camera)
    assert _diff(rrr_image, other) > 1.0
    again = render(RRR, q=robots.RRR_Q, camera=camera)
    np.testing.assert_array_equal(again, rrr_image)  # deterministic


def test_site_frames_are_drawn(rrr_image, camera):
    bare = render(RRR, q=robots.RRR_Q, camera=camera, frames=False)
    changed = np.any(bare != rrr_image, axis=-1)
    assert changed.mean() > 0.005
    # the triads are red, green and blue: where they appear, one channel dominates
    pixels = rrr_image[changed].astype(int)
    dominant = pixels.max(axis=1) - np.sort(pixels, axis=1)[:, 1] > 60
    assert dominant.mean() > 0.3


def test_bad_input_is_a_value_error():
    with pytest.raises(ValueError, match="q has 2 values"):
        render(RRR, q=[0.1, 0.2])
    with pytest.raises(ValueError, match="width must be"):
        render(RRR, width=0)
    with pytest.raises(ValueError, match="no camera 'top'"):
        render(RRR, camera="top")
    with pytest.raises(ValueError, match="image must be"):
        save_png(np.zeros((4, 4)), "x.png")


def test_cli_render_writes_a_png(tmp_path, capsys):
    out = tmp_path / "X.png"
    assert main(["render", "--out", str(out)]) == 0
    assert capsys.readouterr().out.strip() == str(out)
    with Image.open(out) as im:
        assert im.format == "PNG" and im.size == (640, 480)
        assert np.asarray(im).std() > 20
    assert main(["render", "--model", str(robots.MODELS_DIR / "gimbal_zxz.xml"),
                 "--q", "0.3", "0", "-0.2", "--width", "320", "--height", "240",
                 "--out", str(tmp_path / "g.png")]) == 0
    with Image.open(tmp_path / "g.png") as im:
        assert im.size == (320, 240)


def test_cli_render_bad_q_exits_2_with_the_message(tmp_path, capsys):
    assert main(["render", "--q", "0.1", "0.2", "--out", str(tmp_path / "x.png")]) == 2
    assert "error: q has 2 values; this model has 3 joint coordinates" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()
    assert main(["render", "--q", "0", "nan", "0"]) == 2
    assert "q must be finite" in capsys.readouterr().err


def test_python_m_lab_render_picks_a_backend_itself(tmp_path):
    """A fresh interpreter without MUJOCO_GL: lab.render probes EGL/OSMesa, then renders."""
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    out = tmp_path / "rrr.png"
    proc = subprocess.run([sys.executable, "-m", "lab", "render", "--out", str(out)],
                          capture_output=True, text=True, timeout=120, env=env)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == str(out)
    with Image.open(out) as im:
        assert im.size == (640, 480)


def test_no_backend_is_a_runtime_error_that_says_what_to_install(monkeypatch, capsys):
    """Simulated: every probe fails (as on a machine with neither EGL nor OSMesa)."""
    monkeypatch.delenv("MUJOCO_GL", raising=False)
    monkeypatch.setattr(render_module, "_backend", None)
    monkeypatch.setattr(render_module, "_failures", {})
    monkeypatch.setattr(render_module, "_probe", lambda backend: f"no {backend} here")
    with pytest.raises(RuntimeError) as info:
        render(RRR)
    message = str(info.value)
    assert "MUJOCO_GL=egl: no egl here" in message and "MUJOCO_GL=osmesa: no osmesa here" in message
    assert ("install EGL (apt-get install libegl1 libgl1) or OSMesa (apt-get install "
            "libosmesa6) and set MUJOCO_GL=egl or osmesa") in message
    assert main(["render"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: cannot render offscreen") and "libosmesa6" in err


def test_a_requested_backend_that_does_not_work_is_not_replaced(monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "osmesa")
    monkeypatch.setattr(render_module, "_backend", None)
    monkeypatch.setattr(render_module, "_failures", {})
    tried = []
    monkeypatch.setattr(render_module, "_probe", lambda b: tried.append(b) or "missing")
    with pytest.raises(RuntimeError, match="MUJOCO_GL=osmesa is set, and it does not work"):
        render_module.available_backend()
    assert tried == ["osmesa"]


def test_free_camera_looks_at_the_model(camera):
    assert camera.distance > 0 and math.isfinite(camera.distance)
    frames = robots.rrr().frames(robots.RRR_Q)
    # the arm (B0 … P) lies within one camera distance of the point looked at
    assert np.all(np.linalg.norm(frames[:, :3, 3] - camera.lookat, axis=-1) < camera.distance)


# ------------------------------------------------------------------ joint axes and labels


def _project(model_path, q, camera, points, width=800, height=600):
    """Pixel (column, row) of world points at ``q``: :func:`lab.render.project` on the scene
    mjv_updateScene builds (the OpenGL cameras' pose and frustum; mjr_render draws a mono
    picture from their average). Held to MuJoCo's own pixels by
    test_projection_oracle_finds_the_robot_where_mujoco_draws_it."""
    import mujoco

    from lab.sim import Sim

    m = Sim(model_path).model
    d = mujoco.MjData(m)
    d.qpos[:] = q
    mujoco.mj_forward(m, d)
    scene = mujoco.MjvScene(m, maxgeom=1000)
    mujoco.mjv_updateScene(m, d, mujoco.MjvOption(), None, camera,
                           mujoco.mjtCatBit.mjCAT_ALL, scene)
    return project(scene, np.atleast_2d(points), width, height)


def _mujoco_data(model_path, q):
    import mujoco

    from lab.sim import Sim

    m = Sim(model_path).model
    d = mujoco.MjData(m)
    d.qpos[:] = q
    mujoco.mj_forward(m, d)
    return m, d


def test_projection_oracle_finds_the_robot_where_mujoco_draws_it(rrr_image, camera):
    """The oracle's own check: every site projects onto the robot (pixels that differ from the
    empty scene, within 2 px), and MuJoCo's mjv_select, asked about the pixel P projects to,
    hits the robot at P (within the link's radius, 0.025 m)."""
    empty = render(EMPTY, camera=camera)
    robot = np.any(rrr_image != empty, axis=-1)
    _, d = _mujoco_data(RRR, robots.RRR_Q)
    for name in ("B0", "B1", "B2", "B3", "P"):
        (col, row), = _project(RRR, robots.RRR_Q, camera, d.site(name).xpos)
        r, c = round(row), round(col)
        assert robot[r - 2:r + 3, c - 2:c + 3].all(), name
    import mujoco

    m, d = _mujoco_data(RRR, robots.RRR_Q)
    option = mujoco.MjvOption()
    scene = mujoco.MjvScene(m, maxgeom=1000)
    mujoco.mjv_updateScene(m, d, option, None, camera, mujoco.mjtCatBit.mjCAT_ALL, scene)
    (col, row), = _project(RRR, robots.RRR_Q, camera, d.site("P").xpos)
    point, ids = np.zeros(3), [np.zeros(1, np.int32) for _ in range(3)]
    geom = mujoco.mjv_select(m, d, option, 800 / 600, col / 800, 1 - row / 600, scene, point,
                             *ids)
    assert geom >= 0 and np.linalg.norm(point - d.site("P").xpos) < 0.03


def test_joint_axis_lines_are_on_the_dh_z_axes():
    """Oracle: Chain.frames. MuJoCo's joint i axis passes through B_i's origin along z_i."""
    from lab.render import joint_axis_lines

    chain = robots.rrr()
    m, d = _mujoco_data(RRR, robots.RRR_Q)
    F = chain.frames(robots.RRR_Q)
    lines = joint_axis_lines(m, d, half_length=0.2)
    assert [n for n, *_ in lines] == [1, 2, 3] and {k for _, k, *_ in lines} == {"hinge"}
    for number, _, anchor, axis, start, end in lines:
        z, o = F[number, :3, 2], F[number, :3, 3]
        assert abs(abs(axis @ z) - 1.0) < 1e-12
        np.testing.assert_allclose(np.cross(anchor - o, z), 0.0, atol=1e-12)
        np.testing.assert_allclose(0.5 * (start + end), anchor, atol=1e-15)
        assert abs(np.linalg.norm(end - start) - 0.4) < 1e-12


def test_joint_axes_are_drawn_where_mujoco_projects_each_axis(camera):
    """Oracle: a render without the axes (pixel difference), located by MuJoCo's camera; the
    lines cast shadows, which only darken pixels."""
    from lab.render import joint_axis_lines

    plain = render(RRR, q=robots.RRR_Q, camera=camera, frames=False)
    axes = render(RRR, q=robots.RRR_Q, camera=camera, frames=False, joint_axes=True,
                  joint_axis_length=0.2)
    changed = np.any(plain != axes, axis=-1)
    assert 0.002 < changed.mean() < 0.2
    m, d = _mujoco_data(RRR, robots.RRR_Q)
    near = np.zeros_like(changed)
    for _, _, anchor, axis, _, _ in joint_axis_lines(m, d, half_length=0.2):
        # points of the axis outside the joint's own cylinder geom (half height 0.05 m): a
        # link may hide one side, not both
        shown = []
        for s in (-0.15, 0.15):
            (col, row), = _project(RRR, robots.RRR_Q, camera, anchor + s * axis)
            r, c = round(row), round(col)
            shown.append(changed[max(r - 3, 0):r + 4, max(c - 3, 0):c + 4].any())
        assert any(shown), anchor
        # mark a generous band around the whole projected line
        ends = _project(RRR, robots.RRR_Q, camera, [anchor - 0.25 * axis, anchor + 0.3 * axis])
        for t in np.linspace(0, 1, 200):
            c, r = (1 - t) * ends[0] + t * ends[1]
            near[max(int(r) - 30, 0):int(r) + 30, max(int(c) - 40, 0):int(c) + 60] = True
    # far from every axis and its label nothing changes but the lines' shadows (on the floor,
    # on the base): such pixels only get darker
    far = changed & ~near
    assert np.all(axes[far].astype(int) <= plain[far].astype(int)), "a change that is no shadow"


def test_coinciding_sites_share_one_grouped_label():
    """Oracle: Chain.frames (which origins coincide) for the names; MuJoCo's own site list."""
    from lab.render import site_group_labels

    m, d = _mujoco_data(RRR, robots.RRR_Q)
    assert site_group_labels(m, d) == ["B0 = B1 = B2", "B3", "P"]
    F = robots.rrr().frames(robots.RRR_Q)
    assert np.allclose(F[0, :3, 3], F[1, :3, 3]) and np.allclose(F[1, :3, 3], F[2, :3, 3])
    m, d = _mujoco_data(robots.model_path("puma560"), np.zeros(6))
    labels = site_group_labels(m, d)
    assert "B0 = B1 = B2" in labels and "B4 = B5 = B6" in labels


def test_labels_draw_text_at_the_sites(camera):
    """Oracle: a render without labels (pixel difference) near the projected sites."""
    plain = render(RRR, q=robots.RRR_Q, camera=camera, frames=False)
    labelled = render(RRR, q=robots.RRR_Q, camera=camera, frames=False, labels=True)
    changed = np.any(plain != labelled, axis=-1)
    _, d = _mujoco_data(RRR, robots.RRR_Q)
    for name in ("B0", "B3", "P"):
        (col, row), = _project(RRR, robots.RRR_Q, camera, d.site(name).xpos)
        r, c = round(row), round(col)
        assert changed[max(r - 25, 0):r + 25, max(c - 10, 0):c + 90].any(), name


def test_joint_axis_length_must_be_positive():
    with pytest.raises(ValueError, match="joint_axis_length must be a positive number"):
        render(RRR, joint_axes=True, joint_axis_length=-1.0)


def test_cli_render_joint_axes_changes_the_picture(tmp_path):
    """Oracle: the same render without --joint-axes (PIL reads both PNGs back)."""
    plain, axes = tmp_path / "plain.png", tmp_path / "axes.png"
    assert main(["render", "--out", str(plain)]) == 0
    assert main(["render", "--joint-axes", "--labels", "--out", str(axes)]) == 0
    with Image.open(plain) as a, Image.open(axes) as b:
        assert _diff(np.asarray(a), np.asarray(b)) > 0.2


def test_a_slide_joint_axis_is_drawn_in_magenta():
    """Oracle: render without axes; the SCARA's joint 3 is its one slide (lab.robots.scara)."""
    from lab.render import JOINT_AXIS_RGBA

    scara = robots.model_path("scara")
    cam = free_camera(scara)
    plain = render(scara, camera=cam, frames=False).astype(int)
    axes = render(scara, camera=cam, frames=False, joint_axes=True).astype(int)
    changed = np.any(plain != axes, axis=-1)
    magenta = (axes[..., 0] > 120) & (axes[..., 2] > 120) & (axes[..., 1] < 80)
    assert (magenta & changed).sum() > 20
    assert JOINT_AXIS_RGBA["slide"] != JOINT_AXIS_RGBA["hinge"]


# ------------------------------------------------- backgrounds, label colours, all the models

SMALL = {"width": 160, "height": 120}


def test_light_background_whitens_only_the_empty_sky(camera):
    """Oracle: MuJoCo's dark render of the same scene (compositing: the model drawn over a
    white backdrop instead of the black sky). The sky, black there, is white; nothing gets
    darker; besides the sky only the model's antialiased edge pixels change (they blend with
    white instead of black); the sky is a good part of the picture."""
    dark = render(RRR, q=robots.RRR_Q, camera=camera, frames=False, **SMALL).astype(int)
    light = render(RRR, q=robots.RRR_Q, camera=camera, frames=False, background="light",
                   **SMALL).astype(int)
    sky = np.all(dark == 0, axis=-1)
    assert 0.3 < sky.mean() < 0.9
    assert np.all(light[0] == 255)  # the top row is sky
    assert np.all(light[sky] == 255, axis=-1).mean() > 0.99
    assert np.all(light >= dark)
    changed = np.any(dark != light, axis=-1)
    assert (changed & ~sky).mean() < 0.03


def _label_pixels(background, camera):
    plain = render(RRR, q=robots.RRR_Q, camera=camera, frames=False, background=background,
                   **SMALL)
    labelled = render(RRR, q=robots.RRR_Q, camera=camera, frames=False, labels=True,
                      background=background, **SMALL)
    return labelled[np.any(plain != labelled, axis=-1)].astype(int)


def test_labels_are_near_black_on_light_and_white_on_dark(camera):
    """Oracle: the same render without labels; the changed pixels are the text and its halo:
    on light many are near-black (the text) and none dark-grey-on-white is needed; on dark many
    are near-white."""
    on_light = _label_pixels("light", camera)
    on_dark = _label_pixels("dark", camera)
    assert len(on_light) > 50 and len(on_dark) > 50
    assert (on_light.max(axis=1) < 70).sum() > 30  # LABEL_RGB["light"] ≈ (13, 13, 31)
    assert (on_dark.min(axis=1) > 200).sum() > 30


@pytest.mark.parametrize("name", robots.model_names())
def test_every_distinct_frame_has_one_label_and_coinciding_ones_share_it(name):
    """Oracle: MuJoCo's site positions at qpos0 and at a second configuration. Each site is
    named in exactly one label; two sites share a label exactly when MuJoCo puts them at one
    point (1e-9 m); the label is written at that point."""
    from lab.render import _site_labels

    m, _ = _mujoco_data(robots.model_file(name), 0.0)
    for q in (m.qpos0, m.qpos0 + 0.3):
        _, d = _mujoco_data(robots.model_file(name), q)
        texts = _site_labels(m, d)
        names = [[n for n in text.split(" = ")] for _, text in texts]
        flat = [n for group in names for n in group]
        assert sorted(flat) == sorted(d.site(k).name for k in range(m.nsite))
        for (where, _), group in zip(texts, names, strict=True):
            for n in group:
                assert np.linalg.norm(d.site(n).xpos - where) <= 1e-9
        for a, ga in enumerate(names):
            for gb in names[a + 1:]:
                assert np.linalg.norm(d.site(ga[0]).xpos - d.site(gb[0]).xpos) > 1e-9
        _fanned_frames_are_apart_and_labelled_each(m, d)


def _fanned_frames_are_apart_and_labelled_each(m, d):
    """With the triads fanned out (frame_offsets, seen along world y): a site alone stays at
    its place with its label; the sites of a coinciding group get one label each, at their own
    triad, moved the same distance in the picture's plane (⊥ the view), all apart."""
    from lab.render import _site_labels, frame_offsets, site_groups

    right, up = np.array([1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0])
    offsets = frame_offsets(m, d, right, up)
    labels = _site_labels(m, d, offsets)
    assert sorted(t for _, t in labels) == sorted(d.site(k).name for k in range(m.nsite))
    where = {t: p for p, t in labels}
    for g in site_groups(m, d):
        if len(g) == 1:
            assert not np.any(offsets[g[0]])
        norms = np.linalg.norm(offsets[g], axis=1)
        if len(g) > 1:
            # at least most of a triad's length (framelength × meansize) off the origin
            assert np.all(norms > 0.7 * m.vis.scale.framelength * m.stat.meansize)
            assert np.ptp(norms) < 1e-12
            assert np.all(np.abs(offsets[g, 1]) < 1e-12)  # in the picture's plane (x-z)
            gaps = [np.linalg.norm(offsets[a] - offsets[b]) for a in g for b in g if a < b]
            assert min(gaps) > 0.5 * norms[0]
        for k in g:
            np.testing.assert_allclose(where[d.site(k).name], d.site(k).xpos + offsets[k],
                                       atol=1e-12)


def test_coinciding_triads_are_drawn_apart_in_their_colours(camera):
    """Oracle: MuJoCo's camera (lab.render.project, held to mjv_select above) and a render
    without the frames: at the RRR's lecture q, B0 = B1 = B2 (Chain.frames); the picture shows
    each of their three triads apart, every axis in its colour (red x, green y, blue z
    dominant) near the projection of its middle, the fanned origins ≥ 25 px apart."""
    import mujoco

    from lab.render import _drawn_lengths, frame_offsets

    F = robots.rrr().frames(robots.RRR_Q)
    assert np.allclose(F[0, :3, 3], F[2, :3, 3], atol=1e-12)
    image = render(RRR, q=robots.RRR_Q, camera=camera).astype(int)
    m, d = _mujoco_data(RRR, robots.RRR_Q)
    scene = mujoco.MjvScene(m, maxgeom=1000)
    mujoco.mjv_updateScene(m, d, mujoco.MjvOption(), None, camera,
                           mujoco.mjtCatBit.mjCAT_ALL, scene)
    cam = mujoco.mjv_averageCamera(scene.camera[0], scene.camera[1])
    offsets = frame_offsets(m, d, np.cross(cam.forward, cam.up), cam.up)
    lengths = _drawn_lengths(m, d)
    origins = []
    for name in ("B0", "B1", "B2"):
        k = d.site(name).id
        drawn = d.site_xpos[k] + offsets[k]
        origins.append(project(scene, drawn, 800, 600)[0])
        axes = d.site_xmat[k].reshape(3, 3)
        for a in range(3):
            (col, row), = project(scene, drawn + 0.6 * lengths[k, a] * axes[:, a], 800, 600)
            r, c = round(row), round(col)
            patch = image[r - 2:r + 3, c - 2:c + 3].reshape(-1, 3)
            others = np.delete(patch, a, axis=1).max(axis=1)
            assert np.any(patch[:, a] > others + 60), (name, "xyz"[a])
    gaps = [np.linalg.norm(origins[i] - origins[j]) for i in range(3) for j in range(i)]
    assert min(gaps) > 25


def test_an_axis_hidden_in_its_box_is_lengthened_to_stick_out():
    """Oracle: the box's size in the MJCF (half sizes 0.15, 0.08, 0.02 m around the site): each
    triad axis of a site inside the box reaches beyond the box's face; the RRR's sites,
    on joint cylinders thinner than the triads are long, keep MuJoCo's length
    (framelength × meansize)."""
    from lab.render import triad_lengths

    box = """<mujoco><worldbody><body><joint axis="1 0 0"/><site name="S"/>
      <geom type="box" size="0.15 0.08 0.02"/></body></worldbody></mujoco>"""
    m, d = _mujoco_data(box, [0.4])
    lengths = triad_lengths(m, d)[0]
    assert np.all(lengths > np.array([0.15, 0.08, 0.02]) * 1.2)
    assert np.all(lengths >= m.vis.scale.framelength * m.stat.meansize)
    m, d = _mujoco_data(RRR, robots.RRR_Q)
    np.testing.assert_allclose(triad_lengths(m, d), m.vis.scale.framelength * m.stat.meansize,
                               rtol=1e-12)


def test_joint_axis_labels_sit_beyond_the_end_of_their_line(camera):
    """Oracle: MuJoCo's camera (lab.render.project) and a render without the axes: the label
    of each joint's axis (its near-black text on the light background) lies just beyond the
    projected end of its line, along the line's direction in the picture."""
    import mujoco

    from lab.render import joint_axis_lines

    kw = dict(q=robots.RRR_Q, camera=camera, frames=False, background="light")
    plain = render(RRR, **kw).astype(int)
    axes = render(RRR, joint_axes=True, joint_axis_length=0.2, **kw).astype(int)
    text = np.argwhere(np.any(plain != axes, axis=-1) & (axes.max(axis=-1) < 70))
    m, d = _mujoco_data(RRR, robots.RRR_Q)
    scene = mujoco.MjvScene(m, maxgeom=1000)
    mujoco.mjv_updateScene(m, d, mujoco.MjvOption(), None, camera,
                           mujoco.mjtCatBit.mjCAT_ALL, scene)
    for _, _, _, _, start, end in joint_axis_lines(m, d, half_length=0.2):
        a, b = project(scene, [start, end], 800, 600)
        u = (b - a) / np.linalg.norm(b - a)
        near = text[np.linalg.norm(text[:, ::-1] - b, axis=1) < 40][:, ::-1]  # (col, row)
        assert len(near) > 10
        centre = near.mean(axis=0) - b
        assert centre @ u > 3 and abs(centre[0] * u[1] - centre[1] * u[0]) < 12


def test_joint_axis_labels_are_the_joint_variables():
    """Oracle: the lecture's notation q_i for joint i, and geometry: the RRR's three axes are
    apart; the Z-X-Z gimbal at ϑ = 0 has its first and third axes on one line (gimbal lock),
    the PUMA at q = 0 its z_4 and z_6."""
    from lab.render import joint_axis_labels

    def texts(name, q):
        m, d = _mujoco_data(robots.model_file(name), q)
        return [t for _, t in joint_axis_labels(m, d)]

    assert texts("rrr", robots.RRR_Q) == ["q1", "q2", "q3"]
    assert texts("gimbal_zxz", [0.3, 0.0, -0.2]) == ["q1 = q3", "q2"]
    assert texts("gimbal_zxz", [0.3, 0.4, -0.2]) == ["q1", "q2", "q3"]
    assert "q4 = q6" in texts("puma560", np.zeros(6))


def test_render_sequence_is_render_of_each_row(camera):
    """Oracle: render() of each configuration alone, pixel for pixel."""
    from lab.render import render_sequence

    qs = np.array([robots.RRR_Q, [0.0, 0.0, 0.0], [1.0, -0.3, 0.5]])
    many = render_sequence(RRR, qs, camera=camera, labels=True, background="light", **SMALL)
    assert len(many) == 3
    for q, image in zip(qs, many, strict=True):
        assert np.array_equal(image, render(RRR, q=q, camera=camera, labels=True,
                                            background="light", **SMALL))
    with pytest.raises(ValueError, match=r"qs must have shape \(n, 3\)"):
        render_sequence(RRR, np.zeros(3))


def test_covering_camera_sees_every_configuration():
    """Oracle: lab.render.project (MuJoCo's own camera, checked above against mjv_select):
    every site of every configuration lies inside the picture."""
    import mujoco

    from lab.render import covering_camera

    qs = np.array([[q1, -0.8, 1.2] for q1 in np.linspace(-math.pi, math.pi, 7)])
    cam = covering_camera(RRR, qs)
    m, _ = _mujoco_data(RRR, qs[0])
    for q in qs:
        _, d = _mujoco_data(RRR, q)
        scene = mujoco.MjvScene(m, maxgeom=1000)
        mujoco.mjv_updateScene(m, d, mujoco.MjvOption(), None, cam,
                               mujoco.mjtCatBit.mjCAT_ALL, scene)
        px = project(scene, d.site_xpos, 160, 120)
        assert np.all((px[:, 0] > 0) & (px[:, 0] < 160) & (px[:, 1] > 0) & (px[:, 1] < 120))


def test_bad_background_is_a_value_error():
    with pytest.raises(ValueError, match="background must be one of 'dark', 'light'; got 'white'"):
        render(RRR, background="white")


# ------------------------------------------------------------------------ writing pictures


def test_save_image_chooses_the_format_by_the_suffix(tmp_path, rrr_image):
    """Oracle: PIL reads each file back: its format, its size, its pixels (exactly for PNG,
    within JPEG's loss, mean |difference| < 4 of 255, for JPEG)."""
    from lab.render import save_image

    for name, fmt in (("a.png", "PNG"), ("b.jpg", "JPEG"), ("c.JPEG", "JPEG")):
        path = save_image(rrr_image, tmp_path / name)
        with Image.open(path) as im:
            assert im.format == fmt and im.size == (800, 600)
            back = np.asarray(im.convert("RGB"))
        if fmt == "PNG":
            assert np.array_equal(back, rrr_image)
        else:
            assert _diff(back, rrr_image) < 4.0
    for bad in ("d.gif", "e.svg", "noext"):
        with pytest.raises(ValueError) as info:
            save_image(rrr_image, tmp_path / bad)
        message = str(info.value)
        assert bad in message and ".png, .jpg, .jpeg" in message
        assert not (tmp_path / bad).exists()


def test_save_png_writes_only_pngs(tmp_path, rrr_image):
    path = save_png(rrr_image, tmp_path / "a.png")
    with Image.open(path) as im:
        assert im.format == "PNG"
    with pytest.raises(ValueError, match=r"save_png writes PNG files: .* does not end in \.png"):
        save_png(rrr_image, tmp_path / "a.jpg")


def test_cli_render_out_jpg_is_a_real_jpeg_and_gif_is_refused(tmp_path, capsys):
    """Oracle: PIL's format detection (from the bytes, not the name)."""
    out = tmp_path / "x.jpg"
    assert main(["render", "--out", str(out), "--width", "160", "--height", "120"]) == 0
    assert capsys.readouterr().out.strip() == str(out)
    with Image.open(out) as im:
        assert im.format == "JPEG" and im.size == (160, 120)
    gif = tmp_path / "x.gif"
    assert main(["render", "--out", str(gif)]) == 2
    err = capsys.readouterr().err
    assert "error: --out:" in err and "'.gif'" in err and ".png, .jpg, .jpeg" in err
    assert not gif.exists()


def test_cli_render_background_light(tmp_path, capsys):
    """Oracle: PIL reads the PNG back; the top row (sky) is white on light, black on dark."""
    rows = {}
    for bg in ("light", "dark"):
        out = tmp_path / f"{bg}.png"
        assert main(["render", "--background", bg, "--labels", "--out", str(out),
                     "--width", "160", "--height", "120"]) == 0
        with Image.open(out) as im:
            rows[bg] = np.asarray(im.convert("RGB"))[0]
    assert np.all(rows["light"] == 255) and np.all(rows["dark"] == 0)
    with pytest.raises(SystemExit) as info:
        main(["render", "--background", "grey"])
    assert info.value.code == 2
    assert "invalid choice: 'grey'" in capsys.readouterr().err


def test_cli_render_help_names_the_formats_and_backgrounds(capsys):
    with pytest.raises(SystemExit):
        main(["render", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "JPEG" in text and "--background {dark,light}" in text and "q1, q2" in text


@pytest.mark.parametrize("name", ["rrr", "puma560"])
def test_fanned_triads_keep_off_the_drawn_joint_axes(name):
    """Oracle: geometry of MuJoCo's joint axes (xanchor, xaxis: joint_axis_lines) seen along
    the default camera's view (its right and up vectors): with ``joint_axes=True`` each
    triad fanned out of a coinciding group (the RRR's and the PUMA's shoulder at q = 0, where
    axes q1 and q2 pass through the fan's centre) is drawn at least a quarter of the fan's
    radius, in the picture's plane, from every axis's line and the room beyond its end where
    its label goes; without the axes the fan may lie on them (the PUMA's does)."""
    from lab.render import (
        _drawn_lengths,
        _fan_radii,
        _joint_axis_segments,
        _segment_distance,
        frame_offsets,
        site_groups,
    )

    m, d = _mujoco_data(robots.model_path(name), 0.0)  # q = 0
    cam = free_camera(m, d.qpos.copy())
    el, az = np.deg2rad(cam.elevation), np.deg2rad(cam.azimuth)
    up = np.array([-np.sin(el) * np.cos(az), -np.sin(el) * np.sin(az), np.cos(el)])
    forward = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    right = np.cross(forward, up)
    plane = np.array([right, up])
    radii = _fan_radii(m, d, _drawn_lengths(m, d))
    segments = _joint_axis_segments(m, d, None)

    def least_gap(offsets):
        fanned = [k for g in site_groups(m, d) if len(g) > 1 for k in g]
        assert fanned
        return min(_segment_distance((plane @ (d.site_xpos[k] + offsets[k]))[None],
                                     plane @ a, plane @ b) / radii[k]
                   for k in fanned for a, b in segments)

    assert least_gap(frame_offsets(m, d, right, up, segments)) >= 0.25
    if name == "puma560":
        assert least_gap(frame_offsets(m, d, right, up)) < 0.05
