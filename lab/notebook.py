"""MuJoCo on screen in a notebook: one setup cell, a picture, sliders, an animation.

Every notebook of the lab starts with::

    from lab.notebook import setup
    setup()

which turns on inline figures (``%matplotlib inline``, so ``plt.show()`` shows figures in Jupyter
even when ``MPLBACKEND=Agg``), sets numpy's printing (4 digits, no scientific notation for small
numbers) and loads the Hangul font for figures (:func:`lab.fonts.use_korean_font`). Then:

- :func:`show_render` shows one MuJoCo render (:func:`lab.render.render`) of a model at ``q``;
- :func:`render_slider` shows one slider per joint; the render follows the sliders;
- :func:`show_animation` shows an animated GIF of a model moving through configurations.

Every picture these functions display is marked in the output's metadata with
:data:`RENDER_MARKER`: ``{"kinematics_lab": {"render": "<model name>", "kind": "image"}}``
(``kind`` is ``"image"``, ``"slider"`` or ``"animation"``), so that a test can count the MuJoCo
renders of an executed notebook; :func:`find_renders` finds them, in the cells' outputs and in
the outputs of the slider's Output widget (which an executed notebook keeps in its widget state).

``model`` is MJCF text, a path to an MJCF file, the name of a model that ships with the lab
(``"rrr"``, ``"gimbal_zxz"``, … :func:`lab.robots.model_names`), an ``MjModel`` or a
:class:`lab.sim.Sim`. Bad input raises ``ValueError`` naming the argument.

Where this machine cannot render offscreen (no EGL or OSMesa, e.g. a bare container), the
functions do not stop the notebook: they print, in the student's language, that the picture is
left out and what to install (:func:`lab.render.available_backend`'s reason), and go on; the
slider still calls ``on_change``. The lab's own tests fail when a notebook shows no render.

``import lab.notebook`` is light: MuJoCo, matplotlib, PIL, IPython and ipywidgets are imported
by the functions that need them.
"""

from __future__ import annotations

import io
import math
import os
from pathlib import Path

import numpy as np

__all__ = ["RENDER_MARKER", "Rendered", "SliderPanel", "find_renders", "render_slider", "setup",
           "show_animation", "show_render"]

#: The key of the metadata that marks a displayed MuJoCo render: an output's
#: ``metadata[RENDER_MARKER]`` is ``{"render": <model name>, "kind": "image" | "slider" |
#: "animation"}``.
RENDER_MARKER = "kinematics_lab"

def setup() -> None:
    """The one setup of every notebook (idempotent): inline figures in IPython, numpy printing
    with 4 digits and small numbers as 0, and the Hangul font for figures."""
    ip = _ipython()
    if ip is not None:
        # %matplotlib inline once per kernel; again would reset rcParams the notebook set
        if not getattr(ip, "_kinematics_lab_inline", False):
            ip.run_line_magic("matplotlib", "inline")
            ip._kinematics_lab_inline = True
    np.set_printoptions(precision=4, suppress=True)
    from lab.fonts import use_korean_font

    use_korean_font()


def _ipython():
    try:
        from IPython import get_ipython
    except ImportError:  # pragma: no cover - IPython comes with Jupyter
        return None
    return get_ipython()


class Rendered(np.ndarray):
    """The (H, W, 3) uint8 image :func:`show_render` returns: a numpy array that has already
    been displayed, so that it is not echoed again when it is a cell's last expression (an array
    made from it, a slice or ``image * 1``, is shown as a plain array)."""

    _shown = False

    def _ipython_display_(self):
        if self._shown:
            return
        from IPython.display import display

        display(np.asarray(self))


def _no_picture(exc: RuntimeError) -> None:
    """Say (once per reason) that this machine cannot render, instead of stopping the cell."""
    from lab.locale import say

    reason = str(exc)
    if reason not in _NO_PICTURE_SAID:
        _NO_PICTURE_SAID.add(reason)
        print(say("notebook.no_gl", reason=reason))


_NO_PICTURE_SAID: set[str] = set()


def _sim(model):
    """A :class:`lab.sim.Sim` of ``model`` (see the module's docstring for what it may be)."""
    from lab.render import available_backend

    try:
        available_backend()  # choose MUJOCO_GL before MuJoCo is imported
    except RuntimeError:
        pass  # no offscreen OpenGL: the model still loads; the picture says so when drawn
    import mujoco

    from lab import robots
    from lab.sim import Sim

    if isinstance(model, Sim):
        return model
    if isinstance(model, mujoco.MjModel | os.PathLike):
        return Sim(model)
    if isinstance(model, str):
        if model.lstrip().startswith("<") or Path(model).is_file():
            return Sim(model)
        stem = model[:-4] if model.endswith(".xml") else model
        if stem in robots.model_names():
            return Sim(robots.model_file(stem))
        raise ValueError(
            f"model: expected MJCF text, a path to an MJCF file, a model name of the lab "
            f"({', '.join(robots.model_names())}), an MjModel or a lab.sim.Sim; got {model!r} "
            f"(no such file or model name)")
    raise ValueError(
        f"model: expected MJCF text, a path, a model name of the lab, an MjModel or a "
        f"lab.sim.Sim; got {type(model).__name__}")


def _size(value, name: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int | np.integer) or not (
            16 <= value <= 4096):
        raise ValueError(f"{name}: expected a whole number of pixels in [16, 4096]; "
                         f"got {value!r}")
    return int(value)


def _flag(value, name: str) -> bool:
    if not isinstance(value, bool | np.bool_):
        raise ValueError(f"{name}: expected True or False; got {value!r}")
    return bool(value)


def _background(value) -> str:
    from lab.render import BACKGROUNDS

    if not isinstance(value, str) or value not in BACKGROUNDS:
        raise ValueError(f"background: expected one of {', '.join(map(repr, BACKGROUNDS))}; "
                         f"got {value!r}")
    return value


def _q(sim, q, name: str = "q") -> np.ndarray:
    """One configuration of ``sim`` (shape (nq,)), default its qpos0."""
    if q is None:
        return np.array(sim.model.qpos0, dtype=float)
    try:
        arr = np.asarray(q, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected {sim.nq} numbers (the joint coordinates "
                         f"{', '.join(sim.joint_names)}); got {q!r}") from None
    if arr.shape != (sim.nq,) or not np.all(np.isfinite(arr)):
        got = f"shape {arr.shape}" if arr.shape != (sim.nq,) else "a value that is not finite"
        raise ValueError(f"{name}: expected {sim.nq} finite numbers (the joint coordinates "
                         f"{', '.join(sim.joint_names)}), shape ({sim.nq},); got {got}")
    return arr


def _steady_camera(sim, qs, camera):
    """One camera for every picture of ``qs``: :func:`lab.render.covering_camera` (which sees
    all of them) for None or a dict of :func:`lab.render.free_camera` options (its azimuth,
    elevation, distance, lookat; the rest computed once), else ``camera`` as it is (a named
    camera of the model, its id or an ``MjvCamera``)."""
    from lab.render import covering_camera

    if camera is None:
        return covering_camera(sim, qs)
    if isinstance(camera, dict):
        allowed = {"azimuth", "elevation", "distance", "lookat"}
        if not set(camera) <= allowed:
            raise ValueError(f"camera: expected a dict with keys among {', '.join(sorted(allowed))}"
                             f"; got keys {', '.join(map(str, camera))}")
        return covering_camera(sim, qs, **camera)
    return camera


def _marker(sim, kind: str) -> dict:
    return {RENDER_MARKER: {"render": sim.name, "kind": kind}}


def _png(image) -> bytes:
    from PIL import Image

    buffer = io.BytesIO()
    Image.fromarray(np.asarray(image)).save(buffer, format="PNG")
    return buffer.getvalue()


def _display_png(image, sim, kind: str) -> None:
    from IPython.display import display

    h, w = image.shape[:2]
    display({"image/png": _png(image)}, raw=True,
            metadata={"image/png": {"width": w, "height": h}, **_marker(sim, kind)})


def show_render(model, q=None, *, width: int = 800, height: int = 600, frames: bool = True,
                labels: bool = True, background: str = "light", joint_axes: bool = False,
                camera=None) -> Rendered | None:
    """Render ``model`` at ``q`` (:func:`lab.render.render`; default its reference
    configuration) and display the picture (a PNG marked with :data:`RENDER_MARKER`).

    ``frames``: the site frames as RGB triads; ``labels``: their names (coinciding frames share
    one, "B0 = B1 = B2"); ``joint_axes``: each joint's axis, labelled q1, q2, …;
    ``background``: "light" (for slides) or "dark"; ``camera``: as for
    :func:`lab.render.render`. Returns the image, an (height, width, 3) uint8 array (None,
    with a printed notice, where this machine cannot render offscreen).
    """
    from lab.render import render

    sim = _sim(model)
    q = _q(sim, q)
    width, height = _size(width, "width"), _size(height, "height")
    try:
        image = render(sim, q, width=width, height=height, frames=_flag(frames, "frames"),
                       labels=_flag(labels, "labels"),
                       joint_axes=_flag(joint_axes, "joint_axes"),
                       background=_background(background), camera=camera)
    except RuntimeError as exc:  # no offscreen OpenGL here
        _no_picture(exc)
        return None
    _display_png(image, sim, "image")
    image = image.view(Rendered)
    image._shown = True
    return image


def _joint_ids(sim, joints) -> list[int]:
    import mujoco

    m = sim.model
    kinds = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
    movable = [j for j in range(m.njnt) if int(m.jnt_type[j]) in kinds]
    names = [sim.joint_names[j] for j in movable]
    if joints is None:
        if not movable:
            raise ValueError("model: expected a model with hinge or slide joints; this one has "
                             "none")
        return movable
    if isinstance(joints, str) or not all(isinstance(n, str) for n in joints) or not joints:
        raise ValueError(f"joints: expected a non-empty list of joint names ({', '.join(names)}); "
                         f"got {joints!r}")
    ids = []
    for name in joints:
        if name not in names:
            raise ValueError(f"joints: no hinge or slide joint named {name!r}; this model's: "
                             f"{', '.join(names)}")
        ids.append(movable[names.index(name)])
    return ids


def _slider_range(sim, j) -> tuple[float, float]:
    import mujoco

    from lab.robots import PRISMATIC_SPAN

    m = sim.model
    if m.jnt_limited[j]:
        return float(m.jnt_range[j][0]), float(m.jnt_range[j][1])
    if int(m.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_HINGE):
        return -math.pi, math.pi
    return 0.0, PRISMATIC_SPAN


def render_slider(model, *, joints=None, q0=None, width: int = 800, height: int = 600,
                  labels: bool = True, background: str = "light", camera=None,
                  on_change=None) -> SliderPanel | None:
    """One slider per hinge or slide joint of ``model`` (or per joint named in ``joints``) and
    the render below them, which follows the sliders (displayed at once; returns a
    :class:`SliderPanel`, which a cell ending with the call does not show again).

    Each slider spans the joint's range (``jnt_range``) if the joint is limited, else [-π, π]
    for a hinge and [0, 0.5] m for a slide; it starts at ``q0`` (default qpos0; joints without
    a slider stay at ``q0``). The camera is fixed, computed once to see the model over the
    sliders' ranges (``camera``: None, a dict of :func:`lab.render.free_camera` options whose
    missing ones are computed so, a named camera or an ``MjvCamera``), so the view does not
    jump. The render follows a slider when it is let go (``continuous_update=False``: a
    render takes a few tenths of a second). After each render ``on_change(q)`` is called with
    the configuration (shape (nq,)); what it prints appears below the render. The picture and
    the printout live in an ipywidgets ``Output``: executed without a frontend (nbclient), the
    function renders once with ``q0`` and calls ``on_change(q0)``; an error there is raised
    in the cell. Without ipywidgets (a kernel that lacks it: VS Code, a bare venv) it prints one
    line in the student's language saying so, shows the picture at ``q0`` (marked kind
    ``"image"``) and calls ``on_change(q0)``; it then returns None.
    """
    from IPython.display import display

    sim = _sim(model)
    q0 = _q(sim, q0, "q0")
    width, height = _size(width, "width"), _size(height, "height")
    labels, background = _flag(labels, "labels"), _background(background)
    if on_change is not None and not callable(on_change):
        raise ValueError(f"on_change: expected a function of q or None; got {on_change!r}")
    ids = _joint_ids(sim, joints)
    ranges = [_slider_range(sim, j) for j in ids]
    for j, (lo, hi) in zip(ids, ranges, strict=True):
        adr = int(sim.model.jnt_qposadr[j])
        if not lo - 1e-12 <= q0[adr] <= hi + 1e-12:
            raise ValueError(f"q0: joint {sim.joint_names[j]!r} starts at {q0[adr]:g}, outside "
                             f"its slider's range [{lo:g}, {hi:g}]")
    corners = [q0]
    for j, (lo, hi) in zip(ids, ranges, strict=True):  # each slider's ends and middle
        for end in (lo, 0.5 * (lo + hi), hi):
            q = q0.copy()
            q[int(sim.model.jnt_qposadr[j])] = end
            corners.append(q)
    options = dict(width=width, height=height, labels=labels, background=background)
    try:
        import ipywidgets as widgets
    except ImportError:  # a plain kernel (VS Code, a bare venv): one picture instead
        _static_slider(sim, q0, np.array(corners), camera, options, on_change)
        return None
    sliders = [widgets.FloatSlider(
        value=float(np.clip(q0[int(sim.model.jnt_qposadr[j])], lo, hi)), min=lo, max=hi,
        step=(hi - lo) / 200, description=sim.joint_names[j], readout_format=".3f",
        continuous_update=False, layout=widgets.Layout(width="600px"))
        for j, (lo, hi) in zip(ids, ranges, strict=True)]
    try:
        camera = _steady_camera(sim, np.array(corners), camera)
    except RuntimeError:  # no offscreen OpenGL: each drawing says so, the numbers still follow
        camera = None
    panel = SliderPanel(sim, ids, sliders, q0, camera, options, on_change)
    display(panel.box)
    panel._draw(initial=True)
    for slider in sliders:
        slider.observe(panel._changed, names="value")
    return panel


def _static_slider(sim, q0, corners, camera, options, on_change) -> None:
    """What :func:`render_slider` shows without ipywidgets: one line in the student's language
    saying so, the picture at ``q0`` (from the camera the sliders would have had), then
    ``on_change(q0)``."""
    from lab.locale import say
    from lab.render import render

    print(say("notebook.no_widgets"))
    try:
        camera = _steady_camera(sim, corners, camera)
        image = render(sim, q0, camera=camera, **options)
    except RuntimeError as exc:  # no offscreen OpenGL here either
        _no_picture(exc)
    else:
        _display_png(image, sim, "image")
    if on_change is not None:
        on_change(q0.copy())


class SliderPanel:
    """What :func:`render_slider` returns (already displayed; a cell ending with it shows
    nothing more): ``sliders`` (joint name -> ipywidgets ``FloatSlider``), ``box`` (the
    sliders and the ``output``, an ipywidgets ``Output`` with the render and what
    ``on_change`` printed), ``camera`` (the fixed ``MjvCamera``) and :attr:`q`."""

    def __init__(self, sim, ids, sliders, q0, camera, options, on_change):
        import ipywidgets as widgets

        self.sim, self._ids, self._q0 = sim, list(ids), q0.copy()
        self.sliders = {sim.joint_names[j]: s for j, s in zip(ids, sliders, strict=True)}
        self.camera, self._options, self._on_change = camera, options, on_change
        self.output = widgets.Output()
        self.box = widgets.VBox([*sliders, self.output])

    @property
    def q(self) -> np.ndarray:
        """The configuration the sliders set (shape (nq,); joints without a slider at q0)."""
        q = self._q0.copy()
        for j, slider in zip(self._ids, self.sliders.values(), strict=True):
            q[int(self.sim.model.jnt_qposadr[j])] = slider.value
        return q

    def _ipython_display_(self):
        pass  # shown by render_slider already

    def _changed(self, _change) -> None:
        self._draw(initial=False)

    def _draw(self, initial: bool) -> None:
        """Render at :attr:`q` into the Output, then call on_change(q). An error of the first
        drawing (in the cell that called render_slider) is raised there; later ones are shown
        in the Output (ipywidgets' Output shows and swallows them)."""
        from lab.render import render

        q = self.q
        out = self.output
        if not initial:
            out.clear_output(wait=True)
        failure = None
        with out:
            try:
                try:
                    image = render(self.sim, q, camera=self.camera, **self._options)
                    _display_png(image, self.sim, "slider")
                except RuntimeError as exc:  # no offscreen OpenGL: the numbers still follow
                    _no_picture(exc)
                if self._on_change is not None:
                    self._on_change(q.copy())
            except Exception as exc:
                if not initial:
                    raise
                failure = exc
        if failure is not None:
            raise failure


def _gif(images, fps: float) -> bytes:
    from PIL import Image

    frames = [Image.fromarray(np.asarray(im)) for im in images]
    buffer = io.BytesIO()
    frames[0].save(buffer, format="GIF", save_all=True, append_images=frames[1:], loop=0,
                   duration=max(20, round(1000 / fps)), disposal=2)
    return buffer.getvalue()


def show_animation(model, qs, *, fps: float = 12, width: int = 480, height: int = 360,
                   labels: bool = True, background: str = "light", camera=None) -> None:
    """Render ``model`` at every row of ``qs`` (shape (n, nq)) and display an animated GIF
    (looping forever, ``fps`` frames per second, marked with :data:`RENDER_MARKER`), seen from
    one fixed camera (computed to see every row; ``camera`` as for :func:`render_slider`)."""
    from IPython.display import display

    from lab.render import render_sequence

    sim = _sim(model)
    try:
        qs = np.asarray(qs, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"qs: expected an array of shape (n, {sim.nq}); got {qs!r}") from None
    if qs.ndim != 2 or qs.shape[1] != sim.nq or qs.shape[0] < 1:
        raise ValueError(f"qs: expected shape (n, {sim.nq}) with n >= 1 (one row per frame: "
                         f"{', '.join(sim.joint_names)}); got shape {qs.shape}")
    if not np.all(np.isfinite(qs)):
        raise ValueError("qs: expected finite numbers; got a NaN or an infinity")
    if isinstance(fps, bool) or not isinstance(fps, int | float) or not 0 < fps <= 50:
        raise ValueError(f"fps: expected a number of frames per second in (0, 50]; got {fps!r}")
    width, height = _size(width, "width"), _size(height, "height")
    labels, background = _flag(labels, "labels"), _background(background)
    try:
        camera = _steady_camera(sim, qs, camera)
        images = render_sequence(sim, qs, width=width, height=height, labels=labels,
                                 background=background, camera=camera)
    except RuntimeError as exc:  # no offscreen OpenGL here
        _no_picture(exc)
        return
    display({"image/gif": _gif(images, fps)}, raw=True,
            metadata={"image/gif": {"width": width, "height": height},
                      **_marker(sim, "animation")})


def find_renders(nb) -> list[dict]:
    """The outputs of an executed notebook ``nb`` (nbformat node or dict) marked as MuJoCo
    renders: those of its code cells, and those kept in its widget state (the slider's Output
    widget: nbclient stores what it showed in the notebook's ``metadata.widgets``)."""
    found = []
    for cell in nb.get("cells", []):
        if cell.get("cell_type") == "code":
            found += [o for o in cell.get("outputs", []) if RENDER_MARKER in o.get("metadata", {})]
    state = nb.get("metadata", {}).get("widgets", {}).get(
        "application/vnd.jupyter.widget-state+json", {}).get("state", {})
    for model in state.values():
        for o in model.get("state", {}).get("outputs", []) or []:
            if RENDER_MARKER in o.get("metadata", {}):
                found.append(o)
    return found
