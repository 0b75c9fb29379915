"""Helpers for the velocity and inverse-kinematics notebooks (06, 07): MuJoCo pictures with
an extra ellipsoid, several renders side by side, and a finite difference of a site's motion.

Floor 5 (presentation, beside :mod:`lab.notebook` and :mod:`lab.lesson`): MuJoCo, PIL and
IPython are imported inside the functions that need them, so ``import lab.lesson_motion``
stays light. The functions print nothing of their own; titles are the caller's (Korean in the
notebooks).

- :func:`ellipsoid_geom` / :func:`with_geoms` / :func:`with_velocity_ellipsoid`: the
  manipulability ellipsoid {p + scale·J_v u : ‖u‖ ≤ 1} of a point as a MuJoCo ``ellipsoid``
  geom in the model's text, so that MuJoCo draws it in the render (``lab.render`` draws only
  the model's own geoms and the site frames);
- :func:`side_by_side`: several renders in one picture (a grid), titled, from one camera;
  :func:`show_side_by_side` displays it marked as a MuJoCo render (:data:`RENDER_MARKER`);
- :func:`site_velocity_fd`: the central difference (r(q + h e_j) − r(q − h e_j)) / 2h of a
  site's position for every joint j, MuJoCo's own motion of the site, an oracle for the
  Jacobian's linear rows independent of ``mj_jacSite``.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

__all__ = ["ELLIPSOID_RGBA", "MIN_SEMI_AXIS", "ellipsoid_geom", "show_side_by_side",
           "side_by_side", "site_velocity_fd", "with_geoms", "with_velocity_ellipsoid"]

#: The ellipsoid's colour (RGBA): translucent green, so the arm and the frames show through.
ELLIPSOID_RGBA = (0.15, 0.75, 0.3, 0.4)
#: The least semi-axis (m) drawn: MuJoCo needs positive sizes, and a singular J has σ = 0
#: (the ellipsoid is then a flat disc this thick).
MIN_SEMI_AXIS = 2e-3


def _vector(value, name: str, size: int = 3) -> np.ndarray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: expected {size} numbers; got {value!r}") from None
    if arr.shape != (size,) or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: expected {size} finite numbers, shape ({size},); got shape "
                         f"{arr.shape}" if arr.shape != (size,) else
                         f"{name}: expected finite numbers; got {arr}")
    return arr


def _quat_wxyz(R: np.ndarray) -> np.ndarray:
    """The unit quaternion (w, x, y, z) of a rotation matrix (MuJoCo's ``mju_mat2Quat``)."""
    import mujoco

    quat = np.zeros(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(R, dtype=float).ravel())
    return quat


def ellipsoid_geom(centre, J, scale: float = 1.0, rgba=ELLIPSOID_RGBA,
                   name: str = "ellipsoid") -> str:
    """An MJCF ``<geom type="ellipsoid">`` (text) of {centre + scale·J u : ‖u‖ ≤ 1}.

    ``J`` is the (3, n) linear part of a Jacobian (n ≥ 1): with its singular value
    decomposition J = U Σ Vᵀ the ellipsoid's semi-axes are scale·σ_k along the columns u_k of
    U (at least :data:`MIN_SEMI_AXIS`), its orientation U made proper (det +1). The geom is
    for the picture only: no contact (contype = conaffinity = 0); in the world body it
    adds no mass to the arm."""
    centre = _vector(centre, "centre")
    J = np.asarray(J, dtype=float)
    if J.ndim != 2 or J.shape[0] != 3 or J.shape[1] < 1 or not np.all(np.isfinite(J)):
        raise ValueError(f"J: expected a finite (3, n) array (the linear rows of a Jacobian); "
                         f"got shape {J.shape}")
    if not (isinstance(scale, int | float) and not isinstance(scale, bool)
            and math.isfinite(scale) and scale > 0):
        raise ValueError(f"scale: expected a positive number (m per unit of ‖q̇‖); got {scale!r}")
    U, sigma, _ = np.linalg.svd(J)
    sigma = np.concatenate([sigma, np.zeros(3 - len(sigma))])
    if np.linalg.det(U) < 0:
        U[:, 2] *= -1  # a proper rotation; the ellipsoid is symmetric
    size = np.maximum(scale * sigma, MIN_SEMI_AXIS)
    rgba = _vector(rgba, "rgba", 4)
    fmt = " ".join
    return (f'<geom name="{name}" type="ellipsoid" pos="{fmt(f"{x:.17g}" for x in centre)}" '
            f'quat="{fmt(f"{x:.17g}" for x in _quat_wxyz(U))}" '
            f'size="{fmt(f"{x:.17g}" for x in size)}" rgba="{fmt(f"{x:g}" for x in rgba)}" '
            f'contype="0" conaffinity="0"/>')


def _model_text(model) -> str:
    """MJCF text of ``model``: MJCF text itself, a path to an MJCF file, or the name of a model
    that ships with the lab (:func:`lab.robots.model_names`)."""
    from lab import robots

    if isinstance(model, Path) or (isinstance(model, str) and not model.lstrip().startswith("<")):
        path = Path(model)
        if not path.is_file():
            stem = str(model)[:-4] if str(model).endswith(".xml") else str(model)
            if stem not in robots.model_names():
                raise ValueError(f"model: expected MJCF text, a path to an MJCF file or a model "
                                 f"name of the lab ({', '.join(robots.model_names())}); got "
                                 f"{model!r}")
            path = robots.model_file(stem)
        return path.read_text(encoding="utf-8")
    if isinstance(model, str):
        return model
    raise ValueError(f"model: expected MJCF text, a path or a model name; got "
                     f"{type(model).__name__}")


def with_geoms(model, *geoms: str) -> str:
    """MJCF text of ``model`` (text, a path, or a lab model name) with the ``geoms`` (MJCF
    elements, text) added to its ``<worldbody>``, fixed in the world. The model's file
    references (meshes, textures from files) are not rebased: for the lab's models, which
    have none."""
    text = _model_text(model)
    ends = [m.start() for m in re.finditer(r"</worldbody\s*>", text)]
    if len(ends) != 1:
        raise ValueError(f"model: expected one <worldbody> element; found {len(ends)}")
    for geom in geoms:
        if not (isinstance(geom, str) and geom.lstrip().startswith("<geom")):
            raise ValueError(f"geoms: expected MJCF <geom .../> elements (text); got {geom!r}")
    return text[:ends[0]] + "".join(f"    {g}\n" for g in geoms) + "  " + text[ends[0]:]


def with_velocity_ellipsoid(model, chain, q, scale: float = 1.0, point="end") -> str:
    """MJCF text of ``model`` (the MuJoCo model of ``chain``) with the velocity ellipsoid of
    ``point`` at ``q`` (:func:`ellipsoid_geom` of ``chain.frames``' point and the linear rows
    of :func:`lab.jacobian.geometric_jacobian`): where unit joint speeds ‖q̇‖ = 1 can move the
    point in ``scale`` seconds. The chain has no base here, so B_0 is MuJoCo's world."""
    from lab.jacobian import geometric_jacobian

    q = np.asarray(q, dtype=float)
    if q.ndim != 1:
        raise ValueError(f"q: expected one configuration of shape ({chain.n},); got shape "
                         f"{q.shape}")
    J = geometric_jacobian(chain, q, point=point)
    if isinstance(point, str) and point not in ("end", chain.tool_name):
        centre = chain.frames(q)[int(point[1:]), :3, 3]
    elif isinstance(point, str):
        centre = chain.fk(q)[:3, 3]
    else:
        centre = (chain.frames(q)[-1] @ np.r_[_vector(point, "point"), 1.0])[:3]
    return with_geoms(model, ellipsoid_geom(centre, J[:3], scale))


def _font(size: int):
    from PIL import ImageFont

    from lab.fonts import korean_font_path

    return ImageFont.truetype(str(korean_font_path()), size)


def side_by_side(scenes, titles=None, columns: int | None = None, width: int = 800,
                 height: int = 600, labels: bool = True, background: str = "light",
                 camera=None, joint_axes: bool = False) -> np.ndarray:
    """One picture of several MuJoCo renders in a grid: ``scenes`` is a list of ``(model, q)``
    (a model as :func:`lab.notebook.show_render` takes it, a lab model name included, and
    one configuration), drawn in that
    order, row by row, ``columns`` per row (default: 2 for 2 or 4 scenes, else up to 3), each
    ``width`` × ``height`` px with its title (``titles``: one string per scene, Hangul
    allowed) written at its top left, a thin grey line between two pictures; ``labels``,
    ``background`` and ``joint_axes`` as for :func:`lab.render.render`. One camera for
    all (:func:`lab.render.covering_camera` of the first model over every q; ``camera``: a
    dict of its options), so the pictures compare. Scenes of one and the same model are
    drawn in one OpenGL context. Returns the (rows·height, columns·width, 3) uint8 image."""
    from lab.notebook import _sim  # a model as the notebook functions take it
    from lab.render import covering_camera, render, render_sequence

    scenes = list(scenes)
    if not scenes:
        raise ValueError("scenes: expected at least one (model, q) pair; got none")
    if titles is not None and len(titles) != len(scenes):
        raise ValueError(f"titles: expected {len(scenes)} titles (one per scene); got "
                         f"{len(titles)}")
    if columns is None:
        columns = 2 if len(scenes) in (2, 4) else min(3, len(scenes))
    if isinstance(columns, bool) or not isinstance(columns, int) or columns < 1:
        raise ValueError(f"columns: expected a whole number >= 1; got {columns!r}")
    models = [m for m, _ in scenes]
    same = all(m is models[0] or (isinstance(m, str) and m == models[0]) for m in models)
    sims = [_sim(models[0])] * len(scenes) if same else [_sim(m) for m in models]
    qs = np.array([sim.check_q(q) for sim, (_, q) in zip(sims, scenes, strict=True)])
    if qs.ndim != 2:
        raise ValueError("scenes: each q must be one configuration (a 1-D array)")
    cam = covering_camera(sims[0], qs, **(camera or {}))
    options = dict(width=width, height=height, labels=labels, background=background,
                   camera=cam, joint_axes=bool(joint_axes))
    if same:
        images = render_sequence(sims[0], qs, **options)
    else:
        images = [render(sim, q, **options) for sim, q in zip(sims, qs, strict=True)]
    rows = math.ceil(len(images) / columns)
    fill = 255 if background == "light" else 0
    grid = np.full((rows * height, columns * width, 3), fill, dtype=np.uint8)
    for k, image in enumerate(images):
        r, c = divmod(k, columns)
        grid[r * height:(r + 1) * height, c * width:(c + 1) * width] = image
    from PIL import Image, ImageDraw

    picture = Image.fromarray(grid)
    draw = ImageDraw.Draw(picture)
    for c in range(1, columns):  # a thin grey line between two pictures
        draw.line([(c * width, 0), (c * width, rows * height)], fill=(160, 160, 160))
    for r in range(1, rows):
        draw.line([(0, r * height), (columns * width, r * height)], fill=(160, 160, 160))
    if titles is not None:
        font = _font(max(14, height // 18))
        ink = (20, 20, 30) if background == "light" else (255, 255, 255)
        for k, title in enumerate(titles):
            r, c = divmod(k, columns)
            draw.text((c * width + 14, r * height + 10), str(title), font=font, fill=ink)
    grid = np.asarray(picture)
    return grid


def show_side_by_side(scenes, titles=None, **options) -> np.ndarray | None:
    """Display :func:`side_by_side` (a PNG marked as a MuJoCo render, like
    :func:`lab.notebook.show_render`) and return the image; where this machine cannot render
    offscreen, print :mod:`lab.notebook`'s notice instead and return None."""
    from lab.notebook import _display_png, _no_picture, _sim

    try:
        image = side_by_side(scenes, titles, **options)
    except RuntimeError as exc:  # no offscreen OpenGL here
        _no_picture(exc)
        return None
    _display_png(image, _sim(next(iter(scenes))[0]), "image")
    return image


def site_velocity_fd(sim, site: str, q, h: float = 1e-6) -> np.ndarray:
    """The (3, nq) central difference of ``site``'s position in MuJoCo (``sim``, a
    :class:`lab.sim.Sim`): column j is (r(q + h e_j) − r(q − h e_j)) / (2h), which equals the
    Jacobian's linear column j up to O(h²) (truncation) plus O(ε/h) (rounding): about 1e-10
    for h = 1e-6 and lengths of order 1 m."""
    q = sim.check_q(q)
    if q.ndim != 1:
        raise ValueError(f"q: expected one configuration of shape ({sim.nq},); got shape "
                         f"{q.shape}")
    if not (isinstance(h, int | float) and not isinstance(h, bool) and 0 < h < 1):
        raise ValueError(f"h: expected a step in (0, 1) (rad or m); got {h!r}")
    steps = h * np.eye(sim.nq)
    plus = sim.site_poses([site], q + steps)[:, 0, :3, 3]
    minus = sim.site_poses([site], q - steps)[:, 0, :3, 3]
    return ((plus - minus) / (2 * h)).T
