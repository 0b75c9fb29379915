"""MuJoCo offscreen rendering: a picture of a model at q, with its site frames drawn as triads.

``render(model, q)`` returns an (H, W, 3) uint8 RGB image; ``save_png(image, path)`` writes it.
With ``frames=True`` every site is drawn as an RGB triad (x red, y green, z blue), which for the
lab's models shows the DH frames B_0 … B_n and the tool P, exactly what the viewer shows with
"Rendering → Frame → Site".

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

__all__ = ["available_backend", "free_camera", "joint_axis_lines", "render", "save_png",
           "site_group_labels", "site_groups"]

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


def _extent(model, data) -> tuple[np.ndarray, float]:
    """Centre and radius (m) of the box around every non-plane geom and every site at ``data``."""
    import mujoco

    lo, hi = [], []
    planes = model.geom_type == mujoco.mjtGeom.mjGEOM_PLANE
    if np.any(~planes):
        r = model.geom_rbound[~planes][:, None]
        lo.append(data.geom_xpos[~planes] - r)
        hi.append(data.geom_xpos[~planes] + r)
    if model.nsite:
        lo.append(data.site_xpos)
        hi.append(data.site_xpos)
    if not lo:
        return np.array(model.stat.center), float(model.stat.extent)
    lo, hi = np.min(np.vstack(lo), axis=0), np.max(np.vstack(hi), axis=0)
    return 0.5 * (lo + hi), max(0.5 * float(np.linalg.norm(hi - lo)), 1e-3)


def free_camera(model, q=None, azimuth: float = 135.0, elevation: float = -25.0,
                distance: float | None = None, lookat=None):
    """A free ``mujoco.MjvCamera`` that looks at the whole model at ``q``.

    It aims at the centre of the box around the model's geoms (planes excluded) and sites at
    ``q`` (default qpos0), the model's extent in that configuration, from a distance at which
    that box fills MuJoCo's vertical field of view (``model.vis.global_.fovy``); or from
    ``distance`` (m) at ``lookat`` (world coordinates, m) if given.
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
    center, radius = _extent(m, data)
    fovy = np.deg2rad(m.vis.global_.fovy)
    cam = mujoco.MjvCamera()
    mujoco.mjv_defaultFreeCamera(m, cam)
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.azimuth = float(azimuth)
    cam.elevation = float(elevation)
    cam.distance = float(0.9 * radius / np.sin(fovy / 2) if distance is None else distance)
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


def _size(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or not (
            1 <= value <= 8192):
        raise ValueError(f"{name} must be a whole number of pixels in [1, 8192]; got {value!r}")
    return int(value)


def render(model, q=None, width: int = 640, height: int = 480, frames: bool = True,
           camera=None, labels: bool = False, frame_scale: float = 1.0,
           joint_axes: bool = False, joint_axis_length: float | None = None) -> np.ndarray:
    """An offscreen picture of ``model`` at ``q``: an (height, width, 3) uint8 RGB array.

    - ``model``: a path to an MJCF file, MJCF text, an ``MjModel`` or a :class:`lab.sim.Sim`;
    - ``q``: the joint coordinates (qpos, shape (nq,); radians for hinges, metres for slides),
      default the model's reference configuration qpos0;
    - ``frames``: draw every site as an RGB triad (x red, y green, z blue);
    - ``labels``: also write each site's name beside it; sites that coincide (the RRR's B_0,
      B_1 and B_2 at the shoulder) share one label, "B0 = B1 = B2" (:func:`site_groups`);
    - ``joint_axes``: draw each hinge or slide joint's axis as a thin line through its anchor,
      numbered "joint 1" … in the model's joint order (MuJoCo's ``xanchor`` and ``xaxis`` at
      ``q``): hinges yellow, slides magenta (a shorter, thicker line, so that a slide on a
      hinge's line still shows); axes on one line share a label ("joints 3 = 4");
      ``joint_axis_length`` is each line's half-length (m, default 0.45 of the model's radius
      at ``q``);
    - ``frame_scale``: scales the triads' length and width (MuJoCo's ``vis.scale.framelength``
      and ``framewidth``, in units of the model's mean size);
    - ``camera``: None (:func:`free_camera` at ``q``, looking at the whole model), a dict of
      :func:`free_camera` options, a named camera of the model (or its id), or an
      ``MjvCamera``.

    Bad input raises ``ValueError``; no working OpenGL backend raises ``RuntimeError``.
    """
    width, height = _size(width, "width"), _size(height, "height")
    backend = available_backend()
    import mujoco

    from lab.sim import Sim

    sim = model if isinstance(model, Sim) else Sim(model)
    m = sim.model
    data = mujoco.MjData(m)
    if q is not None:
        q = _one_q(sim, q)
        data.qpos[:] = q
    mujoco.mj_forward(m, data)
    cam = _camera(sim, q, camera)
    scale = float(frame_scale)
    if not (np.isfinite(scale) and scale > 0):
        raise ValueError(f"frame_scale must be a positive number; got {frame_scale!r}")
    if joint_axis_length is not None and not (
            isinstance(joint_axis_length, int | float) and not isinstance(joint_axis_length, bool)
            and np.isfinite(joint_axis_length) and joint_axis_length > 0):
        raise ValueError(f"joint_axis_length must be a positive number of metres; "
                         f"got {joint_axis_length!r}")
    bigger = width > m.vis.global_.offwidth or height > m.vis.global_.offheight
    if bigger or scale != 1.0:
        m = copy.copy(m)  # a larger buffer or other triads, without touching the caller's model
        m.vis.global_.offwidth = max(width, m.vis.global_.offwidth)
        m.vis.global_.offheight = max(height, m.vis.global_.offheight)
        m.vis.scale.framelength *= scale
        m.vis.scale.framewidth *= scale

    option = mujoco.MjvOption()
    if frames:
        option.frame = mujoco.mjtFrame.mjFRAME_SITE
    try:
        context = _gl_context_class(backend)(width, height)
        context.make_current()
    except Exception as exc:
        raise RuntimeError(f"cannot create an offscreen OpenGL context with "
                           f"MUJOCO_GL={backend}: {exc}. {INSTALL_HINT}.") from None
    mjr = None
    try:
        scene = mujoco.MjvScene(m, maxgeom=10000)
        mjr = mujoco.MjrContext(m, mujoco.mjtFontScale.mjFONTSCALE_150)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, mjr)
        mujoco.mjv_updateScene(m, data, option, None, cam, mujoco.mjtCatBit.mjCAT_ALL, scene)
        if joint_axes:
            _add_joint_axes(m, data, scene, joint_axis_length)
        if labels:
            _add_site_labels(m, data, scene)
        viewport = mujoco.MjrRect(0, 0, width, height)
        mujoco.mjr_render(viewport, scene, mjr)
        image = np.empty((height, width, 3), dtype=np.uint8)
        mujoco.mjr_readPixels(image, None, viewport, mjr)
    finally:
        if mjr is not None:
            mjr.free()
        context.free()
    return np.ascontiguousarray(image[::-1])  # OpenGL's rows run bottom to top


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


def _add_joint_axes(model, data, scene, half_length) -> None:
    import mujoco

    radius = _extent(model, data)[1]
    width = 0.01 * radius
    if half_length is None:
        half_length = 0.45 * radius
    lines = joint_axis_lines(model, data, half_length)
    tags: list[tuple[np.ndarray, list[int], np.ndarray]] = []  # label place, numbers, colour
    for number, kind, _, axis, start, end in lines:
        rgba = np.array(JOINT_AXIS_RGBA[kind], dtype=np.float32)
        geom = _new_geom(scene)
        if geom is None:
            return
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3),
                            np.eye(3).ravel(), rgba)
        if kind == "slide":  # a shorter, thicker sleeve: visible on a hinge's line too
            anchor = 0.5 * (start + end)
            mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, 1.8 * width,
                                 anchor - 0.7 * (anchor - start), anchor + 0.7 * (end - anchor))
        else:
            mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, width, start, end)
        where = end + 0.04 * radius * axis
        for place, numbers, _ in tags:  # axes on one line (PUMA's z_4, z_6) share a label
            if np.linalg.norm(place - where) <= 1e-9 * max(radius, 1.0):
                numbers.append(number)
                break
        else:
            tags.append((where, [number], rgba))
    for where, numbers, rgba in tags:
        label = _new_geom(scene)
        if label is None:
            return
        mujoco.mjv_initGeom(label, mujoco.mjtGeom.mjGEOM_LABEL, np.zeros(3), where,
                            np.eye(3).ravel(), rgba)
        label.label = (f"joint {numbers[0]}" if len(numbers) == 1
                       else "joints " + " = ".join(map(str, numbers)))


def _add_site_labels(model, data, scene) -> None:
    import mujoco

    groups = site_groups(model, data)
    for g, text in zip(groups, site_group_labels(model, data), strict=True):
        geom = _new_geom(scene)
        if geom is None:
            return
        mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_LABEL, np.zeros(3),
                            data.site_xpos[g[0]].copy(), np.eye(3).ravel(),
                            np.ones(4, dtype=np.float32))
        geom.label = text


def save_png(image, path) -> Path:
    """Write an (H, W, 3) or (H, W, 4) uint8 image (as from :func:`render`) as a PNG; the path."""
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] not in (3, 4) or image.dtype != np.uint8:
        raise ValueError(f"image must be an (H, W, 3) or (H, W, 4) uint8 array; got shape "
                         f"{image.shape}, dtype {image.dtype}")
    from PIL import Image

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(path, format="PNG")
    return path
