"""MuJoCo offscreen rendering: a picture of a model at q, with its site frames drawn as triads.

``render(model, q)`` returns an (H, W, 3) uint8 RGB image; ``save_image(image, path)`` writes
it as a PNG or a JPEG, by the path's suffix (``save_png`` only PNGs);
``render_sequence(model, qs)`` renders many configurations in one OpenGL context.
With ``frames=True`` every site is drawn as an RGB triad (x red, y green, z blue), which for the
lab's models shows the DH frames B_0 … B_n and the tool P, as the viewer does with
"Rendering → Frame → Site", except where it would hide them: frames that coincide (the RRR's
B_0, B_1, B_2 at the shoulder, the gimbal's I, F1, F2, K) are drawn apart, fanned out in the
picture's plane around their common origin with a leader line back to it
(:func:`frame_offsets`), and an axis hidden inside the geom that holds its site is lengthened
(:func:`triad_lengths`); ``labels=True`` names every frame (each fanned triad by its own name),
``joint_axes=True`` draws the joint axes, labelled q1, q2, … at the end of each line;
``background="light"`` gives a white background with dark labels, for slides
(:mod:`lab.notebook` uses it).

Offscreen rendering needs an OpenGL backend without a display: EGL or OSMesa. MuJoCo picks its
backend from the environment variable ``MUJOCO_GL`` *when it is first imported*, so this module
imports MuJoCo only inside its functions, after choosing one:

- ``MUJOCO_GL`` set: that backend is used (and only that one);
- unset: EGL, then OSMesa, each first tried in a subprocess (a broken GL driver can crash the
  process that tries it, so the lab never tries an untested backend in yours); the first that
  works is put into ``MUJOCO_GL`` before MuJoCo is imported (if it has not been already).

If none works, :func:`render` raises ``RuntimeError`` saying what to install; the command line
turns that into exit code 2.
"""

from __future__ import annotations

import copy
import importlib
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

__all__ = ["available_backend", "covering_camera", "frame_offsets", "free_camera",
           "image_format", "joint_axis_labels", "joint_axis_lines", "project", "render",
           "render_sequence", "save_image", "save_png", "site_group_labels", "site_groups",
           "triad_lengths"]

#: Backends tried, in order, when MUJOCO_GL is not set.
CANDIDATES = ("egl", "osmesa")

INSTALL_HINT = (
    "install EGL (apt-get install libegl1 libgl1) or OSMesa (apt-get install libosmesa6) and "
    "set MUJOCO_GL=egl or osmesa"
)

# A complete offscreen render of a one-geom model: what render() does, in a throwaway process.
_PROBE = """
import mujoco
m = mujoco.MjModel.from_xml_string(
    '<mujoco><worldbody><light pos="0 0 1"/><geom size="0.1"/></worldbody></mujoco>')
d = mujoco.MjData(m)
mujoco.mj_forward(m, d)
with mujoco.Renderer(m, 16, 16) as r:
    r.update_scene(d)
    img = r.render()
assert img.shape == (16, 16, 3)
print("ok")
"""

_backend: str | None = None          # the backend chosen in this process, once probed
_failures: dict[str, str] = {}       # backend -> why it did not work


def _probe(backend: str) -> str | None:
    """Try a real offscreen render with MUJOCO_GL=backend in a subprocess; None if it works.

    Otherwise returns the reason (the last line of the subprocess's error output, or how it
    died).
    """
    env = dict(os.environ, MUJOCO_GL=backend)
    try:
        proc = subprocess.run([sys.executable, "-c", _PROBE], env=env, capture_output=True,
                              text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired) as exc:
        return f"{type(exc).__name__}: {exc}"
    if proc.returncode == 0 and proc.stdout.strip().endswith("ok"):
        return None
    if proc.returncode < 0:
        return f"the test process was killed by signal {-proc.returncode}"
    lines = [line for line in proc.stderr.strip().splitlines() if line.strip()]
    return lines[-1] if lines else f"the test process exited with code {proc.returncode}"


def available_backend() -> str:
    """The offscreen OpenGL backend this process renders with ("egl" or "osmesa", or the value
    of ``MUJOCO_GL`` if it is set); probed once per process, in a subprocess.

    Raises ``RuntimeError`` naming what to install when no backend works.
    """
    global _backend
    if _backend is not None:
        return _backend
    requested = os.environ.get("MUJOCO_GL", "").strip().lower()
    candidates = (requested,) if requested else CANDIDATES
    for backend in candidates:
        reason = _failures.get(backend) or _probe(backend)
        if reason is None:
            _backend = backend
            if not requested and "mujoco" not in sys.modules:
                os.environ["MUJOCO_GL"] = backend  # read by MuJoCo when it is imported
            return backend
        _failures[backend] = reason
    tried = "; ".join(f"MUJOCO_GL={b}: {_failures[b]}" for b in candidates)
    where = (f"MUJOCO_GL={requested} is set, and it does not work" if requested
             else "neither EGL nor OSMesa works")
    raise RuntimeError(f"cannot render offscreen: {where} ({tried}). To render, {INSTALL_HINT}.")


def _gl_context_class(backend: str):
    """The GLContext class of ``backend``, whatever MuJoCo chose when it was imported."""
    import mujoco

    if backend in ("egl", "osmesa"):
        return importlib.import_module(f"mujoco.{backend}").GLContext
    return mujoco.GLContext


def _bounds(model, data) -> tuple[np.ndarray, np.ndarray] | None:
    """Corners (m) of the box around every non-plane geom (its own box, MuJoCo's
    ``geom_aabb``) and every site's triad (as far as it reaches, :func:`_site_reach`) at
    ``data``; None if the model has neither."""
    import mujoco

    lo, hi = [], []
    planes = model.geom_type == mujoco.mjtGeom.mjGEOM_PLANE
    if np.any(~planes):  # each geom's box (MuJoCo's geom_aabb, in the geom's frame) in world
        rot = data.geom_xmat[~planes].reshape(-1, 3, 3)
        centre = data.geom_xpos[~planes] + np.einsum("nij,nj->ni", rot,
                                                     model.geom_aabb[~planes, :3])
        half = np.einsum("nij,nj->ni", np.abs(rot), model.geom_aabb[~planes, 3:])
        lo.append(centre - half)
        hi.append(centre + half)
    if model.nsite:
        reach = _site_reach(model, data)[:, None]
        lo.append(data.site_xpos - reach)
        hi.append(data.site_xpos + reach)
    if not lo:
        return None
    return np.min(np.vstack(lo), axis=0), np.max(np.vstack(hi), axis=0)


def _extent(model, data) -> tuple[np.ndarray, float]:
    """Centre and radius (m) of the box around every non-plane geom and every site at ``data``."""
    box = _bounds(model, data)
    if box is None:
        return np.array(model.stat.center), float(model.stat.extent)
    lo, hi = box
    return 0.5 * (lo + hi), max(0.5 * float(np.linalg.norm(hi - lo)), 1e-3)


def covering_camera(model, qs, azimuth: float = 135.0, elevation: float = -25.0,
                    distance: float | None = None, lookat=None):
    """A free camera (as :func:`free_camera`) that sees ``model`` in every configuration of
    ``qs`` (shape (n, nq)): aimed at the centre of the box around all of them, from a distance
    at which that box fills the field of view (or from ``distance`` m, at ``lookat``, if
    given). One camera for a steady view of a motion."""
    available_backend()
    import mujoco

    from lab.sim import Sim

    sim = model if isinstance(model, Sim) else Sim(model)
    qs = sim.check_q(qs)
    if qs.ndim != 2 or len(qs) == 0:
        raise ValueError(f"qs must have shape (n, {sim.nq}) with n >= 1; got shape {qs.shape}")
    m = sim.model
    data = mujoco.MjData(m)
    lo, hi = [], []
    for q in qs:
        data.qpos[:] = q
        mujoco.mj_kinematics(m, data)
        box = _bounds(m, data)
        if box is not None:
            lo.append(box[0])
            hi.append(box[1])
    if not lo:
        return free_camera(sim, qs[0], azimuth, elevation, distance, lookat)
    lo, hi = np.min(lo, axis=0), np.max(hi, axis=0)
    return free_camera(
        sim, qs[0], azimuth, elevation,
        distance=_fit_distance(m, lo, hi, azimuth, elevation) if distance is None else distance,
        lookat=0.5 * (lo + hi) if lookat is None else lookat)


#: The free camera's distance, in units of the distance at which the model's box just fills
#: the picture (a little more: room for the labels).
FILL = 1.12
#: The picture's width / height that :func:`free_camera` frames for (render's default 800×600).
ASPECT = 4 / 3


def _fit_distance(model, lo, hi, azimuth: float, elevation: float) -> float:
    """The distance (m) from the box [lo, hi]'s centre at which a free camera at ``azimuth``
    and ``elevation`` (degrees, MuJoCo's convention) sees all its corners, within MuJoCo's
    vertical field of view (``vis.global_.fovy``) and the horizontal one of an :data:`ASPECT`
    picture, times :data:`FILL`."""
    az, el = np.deg2rad(azimuth), np.deg2rad(elevation)
    forward = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
    up = np.array([-np.sin(el) * np.cos(az), -np.sin(el) * np.sin(az), np.cos(el)])
    right = np.cross(forward, up)
    tan_y = np.tan(np.deg2rad(model.vis.global_.fovy) / 2)
    tan_x = ASPECT * tan_y
    centre = 0.5 * (np.asarray(lo) + np.asarray(hi))
    corners = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])]) - centre
    need = np.maximum(np.abs(corners @ up) / tan_y, np.abs(corners @ right) / tan_x)
    distance = float(np.max(need + corners @ forward))
    return FILL * max(distance, 1e-3)


def free_camera(model, q=None, azimuth: float = 135.0, elevation: float = -25.0,
                distance: float | None = None, lookat=None):
    """A free ``mujoco.MjvCamera`` that looks at the whole model at ``q``.

    It aims at the centre of the box around the model's geoms (planes excluded) and sites
    (with their triads, fanned out where sites coincide) at ``q`` (default qpos0), the model's
    extent in that configuration, from the distance at which that box fills the picture
    (:func:`_fit_distance`: MuJoCo's vertical field of view ``model.vis.global_.fovy``, a
    4:3 picture, times :data:`FILL`); or from ``distance`` (m) at ``lookat`` (world
    coordinates, m) if given.
    ``azimuth`` and ``elevation`` are in degrees (MuJoCo's convention: azimuth about the world
    z axis, elevation negative when looking down). ``model`` is a path, MJCF text, ``MjModel``
    or :class:`lab.sim.Sim`. Pass the same camera to :func:`render` of two models to see both
    from the same place.
    """
    available_backend()  # choose MUJOCO_GL before MuJoCo is imported
    import mujoco

    from lab.sim import Sim

    sim = model if isinstance(model, Sim) else Sim(model)
    m = sim.model
    data = mujoco.MjData(m)
    if q is not None:
        data.qpos[:] = _one_q(sim, q)
    mujoco.mj_kinematics(m, data)
    box = _bounds(m, data)
    if box is None:
        center, radius = _extent(m, data)
        box = (center - radius, center + radius)
    center = 0.5 * (box[0] + box[1])
    cam = mujoco.MjvCamera()
    mujoco.mjv_defaultFreeCamera(m, cam)
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.azimuth = float(azimuth)
    cam.elevation = float(elevation)
    cam.distance = float(_fit_distance(m, *box, azimuth, elevation) if distance is None
                         else distance)
    cam.lookat[:] = center if lookat is None else np.asarray(lookat, dtype=float)
    return cam


def _one_q(sim, q) -> np.ndarray:
    q = sim.check_q(q)
    if q.ndim != 1:
        raise ValueError(f"give one configuration q of shape ({sim.nq},); got shape {q.shape}")
    return q


def _camera(sim, q, camera):
    import mujoco

    model = sim.model
    if camera is None:
        return free_camera(sim, q)
    if isinstance(camera, mujoco.MjvCamera):
        return camera
    if isinstance(camera, dict):
        return free_camera(sim, q, **camera)
    if isinstance(camera, str | int) and not isinstance(camera, bool):
        cam_id = camera if isinstance(camera, int) else mujoco.mj_name2id(
            model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        if not 0 <= cam_id < model.ncam:
            names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_CAMERA, i)
                     for i in range(model.ncam)]
            raise ValueError(f"no camera {camera!r} in this model; cameras: "
                             f"{', '.join(map(str, names)) if names else '(none)'}")
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        cam.fixedcamid = cam_id
        return cam
    raise ValueError(
        f"camera must be None, a camera name or id, a dict of free_camera options or an "
        f"MjvCamera; got {type(camera).__name__}"
    )


#: The backgrounds :func:`render` draws on: MuJoCo's own (black) or a light one for slides.
BACKGROUNDS = ("dark", "light")
def _background(value) -> str:
    if not isinstance(value, str) or value not in BACKGROUNDS:
        raise ValueError(f"background must be one of {', '.join(map(repr, BACKGROUNDS))}; "
                         f"got {value!r}")
    return value


def _size(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or not (
            1 <= value <= 8192):
        raise ValueError(f"{name} must be a whole number of pixels in [1, 8192]; got {value!r}")
    return int(value)


def render(model, q=None, width: int = 800, height: int = 600, frames: bool = True,
           camera=None, labels: bool = False, frame_scale: float = 1.0,
           joint_axes: bool = False, joint_axis_length: float | None = None,
           background: str = "dark") -> np.ndarray:
    """An offscreen picture of ``model`` at ``q``: an (height, width, 3) uint8 RGB array.

    - ``model``: a path to an MJCF file, MJCF text, an ``MjModel`` or a :class:`lab.sim.Sim`;
    - ``q``: the joint coordinates (qpos, shape (nq,); radians for hinges, metres for slides),
      default the model's reference configuration qpos0;
    - ``frames``: draw every site as an RGB triad (x red, y green, z blue); sites that
      coincide (the RRR's B_0, B_1 and B_2 at the shoulder; :func:`site_groups`) are fanned
      out around their origin, shorter, each with a leader line to it (:func:`frame_offsets`);
      an axis hidden in the geom around its site is lengthened (:func:`triad_lengths`);
    - ``labels``: also write each site's name beside its triad (with ``frames=False``, sites
      that coincide share one label, "B0 = B1 = B2");
    - ``joint_axes``: draw each hinge or slide joint's axis as a thin line through its anchor,
      labelled with its joint variable "q1" … (joint i moves q_i, in the model's joint order;
      MuJoCo's ``xanchor`` and ``xaxis`` at ``q``): hinges yellow, slides magenta (a shorter,
      thicker line, so that a slide on a hinge's line still shows); axes on one line share a
      label ("q3 = q4"), written just beyond the line's end, along it; ``joint_axis_length``
      is each line's half-length (m, default 0.45 of
      the model's radius at ``q``). The labels are language-neutral: MuJoCo's font has Latin
      letters only;
    - ``frame_scale``: scales the triads' length and width (MuJoCo's ``vis.scale.framelength``
      and ``framewidth``, in units of the model's mean size);
    - ``camera``: None (:func:`free_camera` at ``q``, looking at the whole model), a dict of
      :func:`free_camera` options, a named camera of the model (or its id), or an
      ``MjvCamera``;
    - ``background``: ``"dark"`` (MuJoCo's black sky) or ``"light"`` (a white backdrop behind
      the model, for slides: :func:`_add_backdrop`); the labels are white on dark and
      near-black (:data:`LABEL_RGB`) on light, each with a thin halo of the other colour.

    Bad input raises ``ValueError``; no working OpenGL backend raises ``RuntimeError``.
    """
    _size(width, "width"), _size(height, "height")
    available_backend()  # choose MUJOCO_GL before MuJoCo is imported
    from lab.sim import Sim

    sim = model if isinstance(model, Sim) else Sim(model)
    if q is not None:
        q = _one_q(sim, q)
    return render_sequence(sim, None if q is None else q[None], width=width, height=height,
                           frames=frames, camera=camera, labels=labels, frame_scale=frame_scale,
                           joint_axes=joint_axes, joint_axis_length=joint_axis_length,
                           background=background)[0]


def render_sequence(model, qs, width: int = 800, height: int = 600, frames: bool = True,
                    camera=None, labels: bool = False, frame_scale: float = 1.0,
                    joint_axes: bool = False, joint_axis_length: float | None = None,
                    background: str = "dark") -> list[np.ndarray]:
    """:func:`render` of every row of ``qs`` (shape (n, nq); None: the one picture at qpos0),
    in one OpenGL context (much faster than n calls of :func:`render`): a list of n images.
    The options are :func:`render`'s; ``camera=None`` aims a :func:`free_camera` at each row
    (pass one camera for a steady view)."""
    width, height = _size(width, "width"), _size(height, "height")
    background = _background(background)
    scale = float(frame_scale)
    if not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"frame_scale must be a positive number; got {frame_scale!r}")
    if joint_axis_length is not None and not (
            isinstance(joint_axis_length, int | float) and not isinstance(joint_axis_length, bool)
            and np.isfinite(joint_axis_length) and joint_axis_length > 0):
        raise ValueError(f"joint_axis_length must be a positive number of metres; "
                         f"got {joint_axis_length!r}")
    backend = available_backend()
    import mujoco

    from lab.sim import Sim

    sim = model if isinstance(model, Sim) else Sim(model)
    m = sim.model
    if qs is None:
        rows = [None]
    else:
        qs = sim.check_q(qs)
        if qs.ndim != 2:
            raise ValueError(f"qs must have shape (n, {sim.nq}); got shape {qs.shape}")
        rows = list(qs)
    bigger = width > m.vis.global_.offwidth or height > m.vis.global_.offheight
    if bigger or scale != 1.0:
        m = copy.copy(m)  # a larger buffer or other triads, without touching the caller's model
        m.vis.global_.offwidth = max(width, m.vis.global_.offwidth)
        m.vis.global_.offheight = max(height, m.vis.global_.offheight)
        m.vis.scale.framelength *= scale
        m.vis.scale.framewidth *= scale
    option = mujoco.MjvOption()  # the triads are the lab's own geoms (_add_frames)
    data = mujoco.MjData(m)
    cameras = [_camera(sim, None if q is None else _one_q(sim, q), camera) for q in rows]
    try:
        context = _gl_context_class(backend)(width, height)
        context.make_current()
    except Exception as exc:
        raise RuntimeError(f"cannot create an offscreen OpenGL context with "
                           f"MUJOCO_GL={backend}: {exc}. {INSTALL_HINT}.") from None
    mjr = None
    images = []
    try:
        scene = mujoco.MjvScene(m, maxgeom=10000)
        mjr = mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, mjr)
        viewport = mujoco.MjrRect(0, 0, width, height)
        for q, cam in zip(rows, cameras, strict=True):
            data.qpos[:] = m.qpos0 if q is None else q
            mujoco.mj_forward(m, data)
            mujoco.mjv_updateScene(m, data, option, None, cam, mujoco.mjtCatBit.mjCAT_ALL, scene)
            avoid = _joint_axis_segments(m, data, joint_axis_length) if joint_axes else ()
            offsets = _frame_offsets(m, data, scene, avoid) if frames else None
            if frames:
                _add_frames(m, data, scene, offsets)
            # the sites' labels first: they keep their place
            texts = _site_labels(m, data, offsets) if labels else []
            if joint_axes:
                texts += _add_joint_axes(m, data, scene, joint_axis_length)
            if background == "light":
                _add_backdrop(m, scene, width / height)
            mujoco.mjr_render(viewport, scene, mjr)
            if texts:
                _draw_texts(scene, mjr, texts, width, height, background)
            image = np.empty((height, width, 3), dtype=np.uint8)
            mujoco.mjr_readPixels(image, None, viewport, mjr)
            images.append(np.ascontiguousarray(image[::-1]))  # OpenGL's rows run bottom to top
    finally:
        if mjr is not None:
            mjr.free()
        context.free()
    return images


#: The backdrop of ``render(..., background="light")`` where nothing else is drawn (RGBA).
LIGHT_BACKGROUND = (1.0, 1.0, 1.0, 1.0)
#: The labels' colours (RGB, 0-1) on each background, and their halos'.
LABEL_RGB = {"dark": (1.0, 1.0, 1.0), "light": (0.05, 0.05, 0.12)}
HALO_RGB = {"dark": (0.0, 0.0, 0.0), "light": (1.0, 1.0, 1.0)}


def _add_backdrop(model, scene, aspect: float) -> None:
    """The light background: a large white box behind everything, across the camera's view
    at half MuJoCo's far clipping distance (``vis.map.zfar`` model extents), glowing
    (``emission`` 1: white whatever the lights and shadows). Being geometry, the model's edges
    blend into it as into the dark sky (antialiasing) and its shadows do not fall on it."""
    import mujoco

    geom = _new_geom(scene)
    if geom is None:
        return
    cam = mujoco.mjv_averageCamera(scene.camera[0], scene.camera[1])
    forward, up = np.array(cam.forward, dtype=float), np.array(cam.up, dtype=float)
    right = np.cross(forward, up)
    distance = 0.5 * float(model.vis.map.zfar * model.stat.extent)
    half = 2.0 * distance * np.tan(np.deg2rad(model.vis.global_.fovy) / 2) * max(aspect, 1.0)
    centre = np.array(cam.pos, dtype=float) + distance * forward
    mat = np.column_stack([right, up, forward])
    mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_BOX, np.array([half, half, 1e-3 * half]),
                        centre, mat.ravel(), np.array(LIGHT_BACKGROUND, dtype=np.float32))
    geom.emission, geom.specular, geom.shininess, geom.reflectance = 1.0, 0.0, 0.0, 0.0
    geom.castshadow = 0
    geom.category = int(mujoco.mjtCatBit.mjCAT_DECOR)


def project(scene, points, width: int, height: int) -> np.ndarray:
    """Pixel (column, row from the top) of world points (m) in a ``width`` × ``height`` picture
    of ``scene`` (after ``mjv_updateScene``): MuJoCo's mono camera, the average of the scene's
    two eyes (``mjv_averageCamera``), with its frustum. Points behind the camera get NaN."""
    import mujoco

    cam = mujoco.mjv_averageCamera(scene.camera[0], scene.camera[1])
    forward, up = np.array(cam.forward), np.array(cam.up)
    right = np.cross(forward, up)
    half_h = 0.5 * (cam.frustum_top - cam.frustum_bottom)
    centre_y = 0.5 * (cam.frustum_top + cam.frustum_bottom)
    half_w = half_h * width / height
    out = []
    for p in np.atleast_2d(np.asarray(points, dtype=float)):
        rel = p - np.array(cam.pos)
        depth = rel @ forward
        if depth <= 0:
            out.append((np.nan, np.nan))
            continue
        x = (rel @ right) * cam.frustum_near / depth
        y = (rel @ up) * cam.frustum_near / depth
        u = (x - cam.frustum_center) / half_w
        v = (y - centre_y) / half_h
        out.append(((u + 1) / 2 * width, (1 - v) / 2 * height))
    return np.array(out)


def _draw_texts(scene, mjr, texts, width: int, height: int, background: str) -> None:
    """Write each (world point, text) beside the point's pixel, in the background's label
    colour over a one-pixel halo (readable on the robot as on the sky)."""
    import mujoco

    font = mujoco.mjtFont.mjFONT_NORMAL
    places = project(scene, [t[0] for t in texts], width, height)
    colour, halo = LABEL_RGB[background], HALO_RGB[background]
    char_width, char_height = np.asarray(mjr.charWidth), int(mjr.charHeight)
    taken: list[tuple[int, int, int, int]] = []  # pixel boxes of the labels written
    for (col, row), (point, text, *along) in zip(places, texts, strict=True):
        if not np.isfinite(col):
            continue
        w = int(sum(char_width[ord(c)] if ord(c) < len(char_width) else char_height
                    for c in text))
        ahead = (project(scene, [np.asarray(point) + 1e-3 * np.asarray(along[0])], width,
                         height)[0] - (col, row)) if along else None
        if ahead is not None and np.all(np.isfinite(ahead)) and np.linalg.norm(ahead) > 1e-9:
            # a line's label: centred just beyond the line's end, where the line points
            u = ahead / np.linalg.norm(ahead)
            reach = min(0.5 * w / max(abs(u[0]), 1e-9), 0.5 * char_height / max(abs(u[1]), 1e-9))
            centre = np.array([col, row]) + (reach + 4) * u
            left = round(float(centre[0]) - 0.5 * w)
            base = round(float(centre[1]) + 0.5 * char_height)
        else:
            # beside the point, to its right, or to its left where the right edge would cut it
            left = col + 6 if col + 6 + w <= width - 2 else col - 6 - w
            base = row - 4
        left = min(max(left, 2), max(width - 2 - w, 2))
        base = min(max(base, char_height + 2), height - 4)  # pixel row of the baseline
        # not over a label already written: moved up or down by a line if need be
        for shift in (0, -1, 1, -2, 2):
            b = base + shift * (char_height + 1)
            box = (left, b - char_height, left + w, b)
            if char_height + 2 <= b <= height - 4 and not any(
                    box[0] < o[2] and o[0] < box[2] and box[1] < o[3] and o[1] < box[3]
                    for o in taken):
                base = b
                break
        taken.append((left, base - char_height, left + w, base))
        x, y = left / width, 1 - base / height  # mjr_text: relative, y up
        for dx, dy in ((-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (1, 1), (-1, 1), (1, -1)):
            mujoco.mjr_text(font, text, mjr, x + dx / width, y + dy / height, *halo)
        mujoco.mjr_text(font, text, mjr, x, y, *colour)


#: Colours (RGBA) of the joint axes ``render(..., joint_axes=True)`` draws.
JOINT_AXIS_RGBA = {"hinge": (1.0, 0.8, 0.0, 1.0), "slide": (0.9, 0.1, 0.9, 1.0)}


def site_groups(model, data, tol: float = 1e-9) -> list[list[int]]:
    """The model's sites grouped by where they are in ``data`` (within ``tol`` m): lists of site
    ids, in id order; a group of several is a set of coinciding frames (B_0 = B_1 = B_2)."""
    groups: list[list[int]] = []
    for k in range(model.nsite):
        for g in groups:
            if np.linalg.norm(data.site_xpos[g[0]] - data.site_xpos[k]) <= tol:
                g.append(k)
                break
        else:
            groups.append([k])
    return groups


def site_group_labels(model, data, tol: float = 1e-9) -> list[str]:
    """One label per :func:`site_groups` group: the names joined by " = " ("B0 = B1 = B2")."""
    import mujoco

    def name(k):
        return mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_SITE, k) or f"site {k}"

    return [" = ".join(name(k) for k in g) for g in site_groups(model, data, tol)]


#: Coinciding frames (B0 = B1 = B2) are drawn apart: each triad, FAN_SCALE times as long and
#: thick, is moved FAN_RADIUS of its lengths from the frames' common origin, in the picture's
#: plane, evenly around it (turned to where the picture has the most room: away from the
#: other sites and geoms), with a thin leader line (:data:`LEADER_RGBA`) back to the true
#: origin, a small dark ball.
FAN_SCALE, FAN_RADIUS = 0.7, 1.3
LEADER_RGBA = (0.15, 0.15, 0.2, 1.0)
#: The triads' colours (RGBA): x red, y green, z blue, as MuJoCo draws its frames.
TRIAD_RGBA = ((0.9, 0.0, 0.0, 1.0), (0.0, 0.9, 0.0, 1.0), (0.0, 0.0, 0.9, 1.0))
#: A triad's axis hidden inside the geometry around its origin is lengthened to stick out of it
#: by this factor of the distance to the geometry's surface, but to at most MAX_STRETCH times the
#: model's triad length (a long link that holds the origin is left to hide a short axis).
STICK_OUT, MAX_STRETCH = 1.6, 3.0


def _geom_exit(model, data, g: int, origin, direction, width: float) -> float | None:
    """How far (m) the ray from ``origin`` along ``direction`` runs inside geom ``g``'s box
    (MuJoCo's ``geom_aabb`` in the geom's frame), if that geom hides an axis ``width`` thick
    there: ``origin`` in the central half of the box (a link holding a site at its end does
    not count) and the box wider than the axis across the ray; else None."""
    rot = data.geom_xmat[g].reshape(3, 3)
    centre = data.geom_xpos[g] + rot @ model.geom_aabb[g, :3]
    half = model.geom_aabb[g, 3:]
    p = rot.T @ (np.asarray(origin) - centre)
    if np.any(np.abs(p) > 0.5 * half + 1e-12):
        return None
    d = rot.T @ np.asarray(direction)
    across = half[np.argsort(np.abs(d))[:2]]  # the two sides most across the ray
    if across.max() < 2.0 * width:
        return None
    exits = [(np.copysign(h, dk) - pk) / dk for h, pk, dk in zip(half, p, d, strict=True)
             if abs(dk) > 1e-12]
    return float(min(exits)) if exits else None


def triad_lengths(model, data) -> np.ndarray:
    """The length (m) of each site triad's x, y and z axis, shape (nsite, 3), as
    ``render(..., frames=True)`` draws them: the model's triad length (``vis.scale.framelength``
    model mean sizes), and longer for an axis that would be hidden inside an opaque geom
    holding the site near its centre (ex1's hinge boxes; :func:`_geom_exit`):
    :data:`STICK_OUT` times the way out of it, at most :data:`MAX_STRETCH` triad lengths."""
    import mujoco

    base = float(model.vis.scale.framelength * model.stat.meansize)
    width = float(model.vis.scale.framewidth * model.stat.meansize)
    lengths = np.full((model.nsite, 3), base)
    solid = [g for g in range(model.ngeom)
             if model.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE and model.geom_rgba[g, 3] > 0.5]
    for k in range(model.nsite):
        axes = data.site_xmat[k].reshape(3, 3)
        for a in range(3):
            exits = [e for g in solid
                     if (e := _geom_exit(model, data, g, data.site_xpos[k], axes[:, a], width))
                     is not None]
            inside = max((e for e in exits if STICK_OUT * e <= MAX_STRETCH * base), default=0.0)
            lengths[k, a] = max(base, STICK_OUT * inside)
    return lengths


def _fanned(model, data) -> np.ndarray:
    """Whether each site's triad is drawn apart (it coincides with another site)."""
    fanned = np.zeros(model.nsite, dtype=bool)
    for g in site_groups(model, data):
        fanned[g] = len(g) > 1
    return fanned


def _drawn_lengths(model, data) -> np.ndarray:
    """:func:`triad_lengths` times :data:`FAN_SCALE` for the triads drawn apart."""
    lengths = triad_lengths(model, data)
    lengths[_fanned(model, data)] *= FAN_SCALE
    return lengths


def _fan_radii(model, data, lengths) -> np.ndarray:
    """How far (m) each site's triad is drawn from its true origin: 0 alone, else
    :data:`FAN_RADIUS` times its group's longest drawn axis."""
    radii = np.zeros(model.nsite)
    for g in site_groups(model, data):
        if len(g) > 1:
            radii[g] = FAN_RADIUS * float(lengths[g].max())
    return radii


def _site_reach(model, data) -> np.ndarray:
    """How far (m) from each site its drawing reaches: its triad, moved out if fanned."""
    if not model.nsite:
        return np.zeros(0)
    lengths = _drawn_lengths(model, data)
    return _fan_radii(model, data, lengths) + lengths.max(axis=1)


def frame_offsets(model, data, right, up, avoid=()) -> np.ndarray:
    """Where (world offset from the site, m; shape (nsite, 3)) ``render`` draws each site's
    triad, seen with the picture's ``right`` and ``up`` unit vectors: 0 for a site alone;
    the sites of a group that coincide (:func:`site_groups`) evenly around their origin in the
    picture's plane, :data:`FAN_RADIUS` drawn triad lengths from it, the fan turned (in 15°
    steps) to keep its triads :data:`AXIS_CLEARANCE` fan radii off the world segments
    ``avoid`` ((start, end) pairs: the joint axes' lines, where they are drawn,
    :func:`_joint_axis_segments`) as far as it can, and then farthest, on the picture, from
    the other sites and the geoms' centres."""
    import mujoco

    lengths = _drawn_lengths(model, data) if model.nsite else np.zeros((0, 3))
    radii = _fan_radii(model, data, lengths)
    offsets = np.zeros((model.nsite, 3))
    right, up = np.asarray(right, dtype=float), np.asarray(up, dtype=float)
    plane = np.array([right, up])
    solid = [g for g in range(model.ngeom) if model.geom_type[g] != mujoco.mjtGeom.mjGEOM_PLANE
             and model.geom_rgba[g, 3] > 0]
    for g in site_groups(model, data):
        if len(g) < 2:
            continue
        origin = data.site_xpos[g[0]]
        others = [data.site_xpos[k] for k in range(model.nsite) if k not in g]
        others += [data.geom_xpos[j] for j in solid]
        near = (np.array(others) - origin) @ plane.T if others else np.zeros((0, 2))
        lines = [((np.asarray(a) - origin) @ plane.T, (np.asarray(b) - origin) @ plane.T)
                 for a, b in avoid]
        best, best_clear, best_room = 0.0, -np.inf, -np.inf
        for start in np.deg2rad(np.arange(0.0, 360.0, 15.0)):
            angles = start + 2 * np.pi * np.arange(len(g)) / len(g)
            tips = radii[g[0]] * np.column_stack([np.cos(angles), np.sin(angles)])
            room = (np.min(np.linalg.norm(tips[:, None] - near[None], axis=-1))
                    if len(near) else 0.0)
            # first clear of the drawn axes (AXIS_CLEARANCE fan radii), then the most room
            clear = min([AXIS_CLEARANCE * radii[g[0]]]
                        + [_segment_distance(tips, a, b) for a, b in lines])
            if clear > best_clear + 1e-9 or (clear > best_clear - 1e-9
                                             and room > best_room + 1e-9):
                best, best_clear, best_room = start, clear, room
        for j, k in enumerate(g):
            angle = best + 2 * np.pi * j / len(g)
            offsets[k] = radii[k] * (np.cos(angle) * right + np.sin(angle) * up)
    return offsets


def _frame_offsets(model, data, scene, avoid=()) -> np.ndarray:
    import mujoco

    cam = mujoco.mjv_averageCamera(scene.camera[0], scene.camera[1])
    forward, up = np.array(cam.forward, dtype=float), np.array(cam.up, dtype=float)
    return frame_offsets(model, data, np.cross(forward, up), up, avoid)


def _segment_distance(points, a, b) -> float:
    """The least distance from the 2-D ``points`` (n, 2) to the segment from ``a`` to ``b``."""
    u = b - a
    t = np.clip((points - a) @ u / max(float(u @ u), 1e-300), 0.0, 1.0)
    return float(np.min(np.linalg.norm(points - a - t[:, None] * u, axis=-1)))


#: How far beyond each end (in units of its length) a joint axis's line is kept clear of a
#: fan of coinciding triads: its label is written there.
AXIS_LABEL_ROOM = 0.2
#: How far (fan radii, in the picture's plane) :func:`frame_offsets` keeps a fanned triad's
#: origin from a drawn joint axis where it can: that first, then the most room.
AXIS_CLEARANCE = 0.4


def _joint_axis_segments(model, data, half_length) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each line of :func:`joint_axis_lines` as a (start, end) world segment, longer by
    :data:`AXIS_LABEL_ROOM` at both ends, for :func:`frame_offsets` to keep the fanned
    triads off the drawn axes and their labels."""
    return [(start - AXIS_LABEL_ROOM * (end - start), end + AXIS_LABEL_ROOM * (end - start))
            for *_, start, end in joint_axis_lines(model, data, half_length)]


def _add_frames(model, data, scene, offsets) -> None:
    """Each site's triad as three cylinders (MuJoCo's own frame drawing: x red, y green, z
    blue, ``vis.scale.framewidth`` mean sizes thick), of :func:`triad_lengths`, at the site
    moved by ``offsets``; a moved triad gets a leader line to the true origin, marked by a
    small dark ball."""
    import mujoco

    base_width = float(model.vis.scale.framewidth * model.stat.meansize)
    lengths = _drawn_lengths(model, data)
    fanned = _fanned(model, data)
    marked: list[np.ndarray] = []
    for k in range(model.nsite):
        origin = data.site_xpos[k]
        drawn = origin + offsets[k]
        axes = data.site_xmat[k].reshape(3, 3)
        width = base_width * (FAN_SCALE if fanned[k] else 1.0)
        for a in range(3):
            geom = _new_geom(scene)
            if geom is None:
                return
            mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_CYLINDER, np.zeros(3), np.zeros(3),
                                np.eye(3).ravel(), np.array(TRIAD_RGBA[a], dtype=np.float32))
            mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CYLINDER, width, drawn,
                                 drawn + lengths[k, a] * axes[:, a])
            geom.category = int(mujoco.mjtCatBit.mjCAT_DECOR)
        if not np.any(offsets[k]):
            continue
        rgba = np.array(LEADER_RGBA, dtype=np.float32)
        geom = _new_geom(scene)
        if geom is None:
            return
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3),
                            np.eye(3).ravel(), rgba)
        mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, 0.35 * width, origin, drawn)
        geom.category = int(mujoco.mjtCatBit.mjCAT_DECOR)
        if not any(np.linalg.norm(origin - o) <= 1e-9 for o in marked):
            marked.append(origin)
            geom = _new_geom(scene)
            if geom is None:
                return
            mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_SPHERE, np.full(3, 1.2 * width),
                                origin, np.eye(3).ravel(), rgba)
            geom.category = int(mujoco.mjtCatBit.mjCAT_DECOR)


def joint_axis_lines(model, data, half_length: float | None = None):
    """The lines ``render(..., joint_axes=True)`` draws: (number, joint type, anchor, axis, from,
    to) for each hinge and slide joint, numbered from 1 in the model's joint order, from
    MuJoCo's ``data.xanchor`` and ``data.xaxis`` (world frame, m)."""
    import mujoco

    if half_length is None:
        half_length = 0.45 * _extent(model, data)[1]
    kinds = {int(mujoco.mjtJoint.mjJNT_HINGE): "hinge", int(mujoco.mjtJoint.mjJNT_SLIDE): "slide"}
    lines, number = [], 0
    for j in range(model.njnt):
        kind = kinds.get(int(model.jnt_type[j]))
        if kind is None:
            continue  # free and ball joints have no single axis
        number += 1
        anchor, axis = data.xanchor[j].copy(), data.xaxis[j].copy()
        lines.append((number, kind, anchor, axis, anchor - half_length * axis,
                      anchor + half_length * axis))
    return lines


def _new_geom(scene):
    if scene.ngeom >= scene.maxgeom:
        return None
    geom = scene.geoms[scene.ngeom]
    scene.ngeom += 1
    return geom


def joint_axis_labels(model, data, half_length: float | None = None
                      ) -> list[tuple[np.ndarray, str]]:
    """The labels ``render(..., joint_axes=True)`` writes: (world point, text), one per place,
    at the end of each joint's line (:func:`joint_axis_lines`; the text is written just beyond
    it, centred on the line's direction in the picture). The text is the joint
    variable, "q1" for the first hinge or slide joint …; axes whose labels fall on one place
    (one line: PUMA's z_4 and z_6 at q_5 = 0, the Z-X-Z gimbal's z axes at ϑ = 0) share one,
    "q4 = q6". Language-neutral: MuJoCo's font has no Hangul."""
    radius = _extent(model, data)[1]
    if half_length is None:
        half_length = 0.45 * radius
    tags: list[tuple[np.ndarray, list[int]]] = []
    for number, *_, end in joint_axis_lines(model, data, half_length):
        where = end
        for place, numbers in tags:
            if np.linalg.norm(place - where) <= 1e-9 * max(radius, 1.0):
                numbers.append(number)
                break
        else:
            tags.append((where, [number]))
    return [(where, "q" + " = q".join(map(str, numbers))) for where, numbers in tags]


def _joint_axis_texts(model, data, half_length) -> list[tuple[np.ndarray, str, np.ndarray]]:
    """:func:`joint_axis_labels` with each label's axis direction: (point, text, axis), so
    that :func:`_draw_texts` writes it just beyond its line's end."""
    radius = _extent(model, data)[1]
    if half_length is None:
        half_length = 0.45 * radius
    ends = [(end, axis) for _, _, _, axis, _, end in joint_axis_lines(model, data, half_length)]
    texts = []
    for where, text in joint_axis_labels(model, data, half_length):
        axis = min(ends, key=lambda e: float(np.linalg.norm(e[0] - where)))[1]
        texts.append((where, text, axis))
    return texts


def _add_joint_axes(model, data, scene, half_length) -> list[tuple[np.ndarray, str]]:
    """Add each joint's axis line to ``scene``; the (world point, text) of their labels."""
    import mujoco

    radius = _extent(model, data)[1]
    width = 0.01 * radius
    if half_length is None:
        half_length = 0.45 * radius
    for _, kind, _, _, start, end in joint_axis_lines(model, data, half_length):
        rgba = np.array(JOINT_AXIS_RGBA[kind], dtype=np.float32)
        geom = _new_geom(scene)
        if geom is None:
            break
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3),
                            np.eye(3).ravel(), rgba)
        if kind == "slide":  # a shorter, thicker sleeve: visible on a hinge's line too
            anchor = 0.5 * (start + end)
            mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, 1.8 * width,
                                 anchor - 0.7 * (anchor - start), anchor + 0.7 * (end - anchor))
        else:
            mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, width, start, end)
    return _joint_axis_texts(model, data, half_length)


def _site_labels(model, data, offsets=None) -> list[tuple[np.ndarray, str]]:
    """(world point, text) of the sites' labels. Without ``offsets``: one per group of
    coinciding sites, "B0 = B1 = B2" at the group's place; with the triads' ``offsets``
    (:func:`frame_offsets`): a coinciding site whose triad is drawn apart gets its own name at
    its triad's drawn origin, the others their group's label."""
    import mujoco

    labels = []
    for g, text in zip(site_groups(model, data), site_group_labels(model, data), strict=True):
        if offsets is None or len(g) == 1 or not np.any(offsets[g]):
            labels.append((data.site_xpos[g[0]].copy(), text))
            continue
        for k in g:
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_SITE, k) or f"site {k}"
            labels.append((data.site_xpos[k] + offsets[k], name))
    return labels


#: The picture formats :func:`save_image` writes, by file suffix (lower case).
IMAGE_FORMATS = {".png": "PNG", ".jpg": "JPEG", ".jpeg": "JPEG"}
#: JPEG quality of :func:`save_image` (PIL's scale, 1-95).
JPEG_QUALITY = 92


def _checked_image(image) -> np.ndarray:
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] not in (3, 4) or image.dtype != np.uint8:
        raise ValueError(f"image must be an (H, W, 3) or (H, W, 4) uint8 array; got shape "
                         f"{image.shape}, dtype {image.dtype}")
    return image


def image_format(path) -> str:
    """The format :func:`save_image` writes to ``path``, by its suffix: "PNG" or "JPEG";
    ValueError naming the path, its suffix and the accepted ones otherwise."""
    suffix = Path(path).suffix
    try:
        return IMAGE_FORMATS[suffix.lower()]
    except KeyError:
        raise ValueError(
            f"cannot write a picture to {str(path)!r}: its suffix {suffix or '(none)'!r} is not "
            f"one of {', '.join(IMAGE_FORMATS)} (PNG or JPEG)") from None


def save_image(image, path) -> Path:
    """Write an (H, W, 3) or (H, W, 4) uint8 image (as from :func:`render`) in the format of
    ``path``'s suffix: .png a PNG, .jpg or .jpeg a JPEG (quality :data:`JPEG_QUALITY`; an alpha
    channel is dropped); any other suffix raises ValueError (:func:`image_format`). Returns
    the path."""
    image = _checked_image(image)
    fmt = image_format(path)
    from PIL import Image

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    picture = Image.fromarray(image)
    if fmt == "JPEG":
        picture.convert("RGB").save(path, format="JPEG", quality=JPEG_QUALITY)
    else:
        picture.save(path, format="PNG")
    return path


def save_png(image, path) -> Path:
    """Write an (H, W, 3) or (H, W, 4) uint8 image (as from :func:`render`) as a PNG; the path.

    The file is always a PNG, so ``path`` must end in .png (any other suffix raises
    ValueError: a .jpg of PNG bytes is no JPEG); :func:`save_image` chooses by the suffix."""
    image = _checked_image(image)
    if Path(path).suffix.lower() != ".png":
        raise ValueError(f"save_png writes PNG files: {str(path)!r} does not end in .png "
                         f"(save_image writes .png, .jpg and .jpeg by the suffix)")
    return save_image(image, path)
