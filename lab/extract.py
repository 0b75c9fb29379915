"""MuJoCo model → DH table: the lecture's frame-assignment guide, applied by the computer.

:func:`extract` reads a MuJoCo model of a robot (hinge and slide joints on the path to its end),
places the DH frames B_0 … B_n on its joint axes by the rules of the lecture's section
"DH 규약 적용 가이드: 좌표계 설정 규칙" and returns the DH table (modified convention,
the lecture's) with a base and a tool, and a sentence per parameter saying how it was found.
:func:`chain_from_model` returns just the :class:`lab.dh.Chain`. For every q, ``chain.fk(q)``
is the pose of the end frame (a site or body) that MuJoCo computes when the path's joints are
at q (:meth:`Extraction.qpos`), and frame B_i turns (slides) about joint i's axis.

The model may branch (an arm with a gripper): the chain is the path from the world to the end,
and the joints off that path (the fingers) are *ignored*, held at their ``qpos0``; they cannot
move the end. With no end given, a branching model is refused with the list of possible ends.
URDF files (a path ending in ``.urdf``, or text whose root is ``<robot>``) are compiled by MuJoCo
like MJCF, kinematics only: see :func:`load`.

The rules (modified convention: z_i is the axis of joint i; notebooks/errata.md#e6)
------------------------------------------------------------------------------------
Everything is read at ``qpos = 0`` (not at ``qpos0``: a hinge's ``ref`` ends up in θ_i).

- **Step 1, joint axes.** Joint i's world line L_i is MuJoCo's ``xanchor`` (a point) and
  ``xaxis`` (a unit direction). z_i is that direction, with its sign, so that q_i adds to θ_i
  (d_i) exactly as MuJoCo turns (slides) the joint. Joints are taken in the order MuJoCo applies
  them from the world to the end body (several joints in one body are allowed).
- **Steps 2 and 3, origin and x axis of B_i (i = 1 … n−1)**, from z_i and z_{i+1}:

  * *skew* (neither parallel nor intersecting): O_i is the foot on L_i of their common normal,
    x_i points along it from L_i towards L_{i+1}; a_i > 0 is its length.
  * *intersecting*: O_i is the intersection, x_i = ±(z_i × z_{i+1})/‖z_i × z_{i+1}‖; a_i = 0.
  * *parallel*: the common normal is not unique. O_i is where x_{i−1} meets z_i (so d_i = 0;
    for i = 1, joint 1's anchor), x_i is the perpendicular from O_i to L_{i+1}; a_i is the
    distance of the axes.
  * *coincident* (parallel at distance 0): x_i is free ⊥ z_i ("parallel axes: x direction
    free").

  Free choices are made so that θ offsets come out zero or small: the sign of an intersecting
  x_i makes x_i · x_{i−1} ≥ 0 (so |θ_i| ≤ π/2; on a tie, θ_i = +π/2), a coincident x_i is
  x_{i−1} (θ_i = 0). For x_1 the reference is x_2 when x_2's direction is forced (skew or
  parallel at a distance), else the default direction: the world x axis projected onto the
  plane ⊥ z_1 (the world y axis if z_1 is along x).
- **Step 4, y axis**: y_i = z_i × x_i.
- **Step 5, base and end frames.** B_0 coincides with B_1 at q_1 = 0, so row 1 has
  α_0 = a_0 = 0 and fixed θ_1 = d_1 = 0; the chain's ``base`` is the world pose of B_0. B_n is
  chosen with as many zero parameters as possible: O_n is where x_{n−1} meets z_n and
  x_n = x_{n−1}, so the fixed θ_n = d_n = 0 (for n = 1, x_1 is the default direction). The end
  frame (site or body) is the ``tool``, ⁿD_T = (ᵂD_n)⁻¹ ᵂD_T at q = 0.

Row i then comes from ⁱ⁻¹D_i = (ᵂD_{i−1})⁻¹ ᵂD_i at q = 0: a_{i−1} = D[0,3],
α_{i−1} = atan2(−D[1,2], D[2,2]), θ_i = atan2(−D[0,1], D[0,0]), d_i = −sα D[1,3] + cα D[2,3]
(the lecture's link matrix read backwards); the fixed part of the joint's variable is the one
read there. A link transform that is not of the DH form would be a bug here and raises
``AssertionError``.

Tolerances
----------
With the model's length scale s = max(1 m, the largest distance of a joint anchor or the end
frame from the world origin at q = 0):

- axes are *parallel* when ‖z_i × z_{i+1}‖ < 1e-9 (dimensionless);
- non-parallel axes *intersect* when their distance is below 1e-9 s;
- parallel axes *coincide* when their distance is below 1e-9 s (that distance, taken as 0, is
  a snap: listed and counted in the tolerance);
- *clean numbers*: lengths within 1e-9 s of 0 or of a multiple of 0.1 mm, and angles within
  1e-9 rad of a multiple of π/12, are stored (and print) as that number, so that a table reads
  like the lecture's even for a model with rounded numbers (a URDF's ``rpy="1.57079632679 0 0"``
  would otherwise give ``d_2 = -1.00135e-12``). Snaps larger than 1e-13 are listed in
  :attr:`Extraction.snapped`; the base is not snapped and the tool is computed from the snapped
  table, so the end pose at q = 0 stays exact. :meth:`Extraction.residual` is the largest frame
  error of the snapped table against MuJoCo, and :attr:`Extraction.tolerance` what the snaps can
  cost to first order: 1e-12 plus 2 (Σ|δ length| + 2 n s Σ|δ angle|), as every link spans
  at most 2 s and the tool, fitted at q = 0, undoes each snap once more elsewhere.

Axes that are almost, but not exactly, parallel (angles between about 1e-9 and 1e-6 rad) make
the common normal ill-conditioned (the classic weakness of DH): such a model is extracted, but
its ``fk`` may then agree with MuJoCo only to about 1e-8 instead of 1e-12.
"""

from __future__ import annotations

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import mujoco
import numpy as np

from lab.dh import Chain, DHRow, format_angle, format_length, modified_dh_transform
from lab.rotations import rotation_angle
from lab.sim import Sim, load_model, model_name
from lab.transforms import invert

__all__ = ["Extraction", "chain_from_model", "extract", "load"]

#: Axes are parallel when ‖z_i × z_{i+1}‖ is below this.
PARALLEL_EPS = 1e-9
#: Non-parallel axes intersect when their distance is below this times the length scale.
INTERSECT_EPS = 1e-9
#: Parallel axes coincide, and lengths snap to clean numbers (0, multiples of 0.1 mm), below this
#: times the length scale; angles snap to multiples of π/12 within this many radians.
CLEAN = 1e-9
#: Snaps smaller than this (times the length scale for lengths) are float noise, not reported.
SNAP = 1e-13
#: The grid of clean lengths (m): 0.1 mm.
_LENGTH_GRID = 1e-4
#: The check's tolerance before snapping, m and rad.
CHECK_TOL = 1e-12
#: The internal check that every link transform has the DH form (times the length scale).
_DH_FORM_TOL = 1e-7

_HINGE = int(mujoco.mjtJoint.mjJNT_HINGE)
_SLIDE = int(mujoco.mjtJoint.mjJNT_SLIDE)
_FREE = int(mujoco.mjtJoint.mjJNT_FREE)
_BALL = int(mujoco.mjtJoint.mjJNT_BALL)
_JOINT_TYPE_NAMES = {_FREE: "free", _BALL: "ball", _SLIDE: "slide", _HINGE: "hinge"}


@dataclass
class Extraction:
    """The outcome of :func:`extract`.

    - ``chain``: the :class:`lab.dh.Chain` (modified convention), with ``base`` (the world pose
      of B_0), ``tool`` (the end frame in B_n) and ``tool_name`` (the end's name);
    - ``explanations``: one dict per row, ``{"alpha": …, "a": …, "d": …, "theta": …}``, a
      sentence each saying how the parameter was found;
    - ``end``, ``end_kind``: the end frame's name and whether it is a ``"site"`` or ``"body"``;
    - ``joints``: the MuJoCo joint names, in chain order (``joint_ids`` their ids);
      ``joint_types``: their MuJoCo types (``"hinge"`` or ``"slide"``); ``bodies``: the bodies
      that carry them;
    - ``model``: the ``MjModel`` it was read from, ``model_name`` its name, ``end_id`` the
      end's site or body id in it (unnamed objects are called ``#id``);
    - ``qpos_adr``: the qpos address of each chain joint (q_i is ``qpos[qpos_adr[i-1]]``);
    - ``ignored``, ``ignored_types``: the joints off the path from the world to the end (a
      gripper's fingers) and their types; they are held at their ``qpos0`` and cannot move the
      end;
    - ``snapped``: a sentence per table value that was snapped to a clean number by more than
      float noise (``"d_2 = -1.00135e-12 → 0"``); ``snap_cost``: the first-order bound on what
      those snaps can move a frame, so that ``tolerance`` = 1e-12 + ``snap_cost``.
    """

    chain: Chain
    explanations: tuple[dict[str, str], ...]
    end: str
    end_kind: str
    joints: tuple[str, ...]
    joint_types: tuple[str, ...]
    bodies: tuple[str, ...]
    model_name: str
    model: mujoco.MjModel = field(repr=False)
    end_id: int = field(repr=False)               # the end's site or body id in ``model``
    qpos_adr: tuple[int, ...] = ()
    joint_ids: tuple[int, ...] = field(default=(), repr=False)
    ignored: tuple[str, ...] = ()
    ignored_types: tuple[str, ...] = ()
    snapped: tuple[str, ...] = ()
    snap_cost: float = 0.0

    @property
    def tolerance(self) -> float:
        """The check's tolerance (m and rad): 1e-12, plus what snapping can cost."""
        return CHECK_TOL + self.snap_cost

    def qpos(self, q) -> np.ndarray:
        """MuJoCo's ``qpos`` for chain configurations ``q`` (n,) or (..., n): the model's
        ``qpos0`` (the ignored joints' values) with the chain's joints set to ``q``."""
        q = self.chain.check_q(q)
        out = np.broadcast_to(self.model.qpos0, (*q.shape[:-1], self.model.nq)).copy()
        out[..., list(self.qpos_adr)] = q
        return out

    def _mujoco(self, q):
        """MuJoCo at each q: end poses (N, 4, 4), the chain joints' xaxis and xanchor (N, n, 3)."""
        q = self.chain.check_q(q)
        flat = self.qpos(q).reshape(-1, self.model.nq)
        data = mujoco.MjData(self.model)
        jids = list(self.joint_ids)
        poses = np.zeros((flat.shape[0], 4, 4))
        poses[:, 3, 3] = 1.0
        axes = np.zeros((flat.shape[0], self.chain.n, 3))
        anchors = np.zeros_like(axes)
        for k, qk in enumerate(flat):
            data.qpos[:] = qk
            mujoco.mj_kinematics(self.model, data)
            poses[k, :3, :3], poses[k, :3, 3] = _pose_parts(data, self.end_kind, self.end_id)
            axes[k], anchors[k] = data.xaxis[jids], data.xanchor[jids]
        return q, poses, axes, anchors

    def end_poses(self, q) -> np.ndarray:
        """MuJoCo's pose of the end frame at each configuration: (4, 4) or (..., 4, 4)."""
        q, poses, _, _ = self._mujoco(q)
        return poses.reshape(*q.shape[:-1], 4, 4)

    def frame_errors(self, q) -> dict[str, float]:
        """The largest errors of the (snapped) table against MuJoCo over ``q`` (n,) or (N, n):
        ``position`` (m) and ``rotation`` (rad) of the end frame, ``axis`` (the angle from z_i
        to joint i's ``xaxis``, rad) and ``line`` (the distance of O_i from joint i's line, m)."""
        q, poses, axes, anchors = self._mujoco(q)
        flat = q.reshape(-1, self.chain.n)
        dh = self.chain.fk(flat)
        F = self.chain.frames(flat)
        z, o = F[:, 1:, :3, 2], F[:, 1:, :3, 3]
        return {
            "position": float(np.max(np.linalg.norm(dh[:, :3, 3] - poses[:, :3, 3], axis=-1))),
            "rotation": float(np.max(rotation_angle(dh[:, :3, :3], poses[:, :3, :3]))),
            "axis": float(np.max(np.linalg.norm(z - axes, axis=-1))),
            "line": float(np.max(np.linalg.norm(np.cross(o - anchors, axes), axis=-1))),
        }

    def residual(self, q) -> float:
        """The largest of :meth:`frame_errors`: the max frame error of the snapped table."""
        return max(self.frame_errors(q).values())

    def errors(self, q) -> tuple[float, float]:
        """The largest position (m) and rotation (rad) error of ``chain.fk`` against MuJoCo's
        end pose over the configurations ``q`` (n,) or (N, n)."""
        dh = self.chain.fk(q)
        mj = self.end_poses(q)
        pos = np.linalg.norm(dh[..., :3, 3] - mj[..., :3, 3], axis=-1)
        rot = rotation_angle(dh[..., :3, :3], mj[..., :3, :3])
        return float(np.max(pos)), float(np.max(rot))

    def format(self) -> str:
        """The table, base and tool and the explanations, as ``python -m lab extract`` prints."""
        n = self.chain.n
        joints = ", ".join(f"{j} ({t})" for j, t in zip(self.joints, self.joint_types,
                                                       strict=True))
        lines = [
            f"model {self.model_name!r}: {n} joint{'s' if n > 1 else ''} {joints}; "
            f"end {self.end_kind} {self.end!r}",
        ]
        if self.ignored:
            qpos0 = self._ignored_qpos0()
            held = ", ".join(f"{j} ({t}) = {v}" for j, t, v in
                             zip(self.ignored, self.ignored_types, qpos0, strict=True))
            lines.append(f"ignored (off the path from the world to the end, held at qpos0): "
                         f"{held}")
        lines += [
            "",
            "DH table (modified convention, the lecture's):",
            self.chain.table(),
            "",
            "base ᵂD_0 (the pose of B_0 in the world frame):",
            _format_matrix(self.chain.base),
            "",
            f"tool (the {self.end_kind} {self.end!r} in B_{n}):",
            _format_matrix(self.chain.tool),
            "",
            "How each parameter was found (frames placed at q = 0 by the lecture's steps):",
        ]
        for i, (row, body, joint, jtype) in enumerate(
                zip(self.explanations, self.bodies, self.joints, self.joint_types, strict=True),
                start=1):
            lines.append(f"row {i}: joint {joint} ({jtype}, body {body})")
            lines.extend(f"  {row[key]}" for key in ("alpha", "a", "d", "theta"))
        if self.snapped:
            lines += ["", f"Snapped to clean numbers (within {CLEAN:.0e}; the check's tolerance "
                          f"grows to {self.tolerance:.2g}):"]
            lines.extend(f"  {text}" for text in self.snapped)
        return "\n".join(lines)

    def _ignored_qpos0(self) -> list[str]:
        """Each ignored joint's qpos0, printed (a tuple for a free or ball joint)."""
        out = []
        path = set(self.joint_ids)
        for j in (j for j in range(self.model.njnt) if j not in path):
            adr = int(self.model.jnt_qposadr[j])
            size = {_FREE: 7, _BALL: 4}.get(int(self.model.jnt_type[j]), 1)
            vals = [f"{v:.6g}" for v in self.model.qpos0[adr:adr + size]]
            out.append(vals[0] if size == 1 else "(" + ", ".join(vals) + ")")
        return out


def chain_from_model(model_or_path, end: str | None = None, *, kind: str | None = None) -> Chain:
    """The DH chain of a MuJoCo model from the world to ``end``; see :func:`extract`."""
    return extract(model_or_path, end, kind=kind).chain


def extract(model_or_path, end: str | None = None, *, kind: str | None = None) -> Extraction:
    """Extract the modified DH table of a MuJoCo model's path to ``end`` by the lecture's rules.

    ``model_or_path`` is an ``MjModel``, a path to an MJCF or URDF file, MJCF or URDF text, an
    ``MjSpec`` or a :class:`lab.sim.Sim` (see :func:`load`). ``end`` names the end frame: a site
    (tried first) or a body; ``kind`` (``"site"`` or ``"body"``) restricts the look-up to one of
    them. With ``end=None`` the model's jointed bodies must form one serial chain and the end is
    its last body with a joint; a model that branches is refused with the possible ends.

    The joints on the path from the world to ``end`` must be hinges or slides; they are the
    chain's, in the order MuJoCo applies them, and ``chain.fk(q)`` is MuJoCo's end pose at
    ``qpos = extraction.qpos(q)``. Joints off the path (a gripper's fingers, a free object) are
    listed in ``ignored`` and held at their ``qpos0``. Raises ``ValueError`` for a ball or free
    joint on the path, a branching model with ``end=None``, no joints on the path, an unknown
    end, or a model that does not load.
    """
    model = model_or_path.model if isinstance(model_or_path, Sim) else load(model_or_path)
    if kind not in (None, "site", "body"):
        raise ValueError(f"kind must be None, 'site' or 'body'; got {kind!r}")
    if end is None:
        end_body = _last_body_of_serial_chain(model)
        end_kind, end_name, end_id = "body", _name(model, "body", end_body), end_body
    else:
        end_kind, end_id = _end_index(model, end, kind)
        end_name = end
        end_body = int(model.site_bodyid[end_id]) if end_kind == "site" else end_id
    joints = _path_joints(model, end_body, f"{end_kind} {end_name!r}")
    return _extract(model, joints, end_kind, end_id, end_name)


def load(source) -> mujoco.MjModel:
    """An ``MjModel`` as :func:`lab.sim.load_model` reads it, and URDF for kinematics.

    A URDF (a path ending in ``.urdf`` or text whose root element is ``<robot>``) is compiled by
    MuJoCo (``MjModel.from_xml_string``) after two changes that extraction needs:

    - ``<visual>`` and ``<collision>`` are dropped (only the kinematics is read, so meshes need
      not exist), and massless links get a tiny mass (``boundmass``, ``boundinertia``);
    - ``<mujoco><compiler fusestatic="false"/></mujoco>`` is added: MuJoCo otherwise fuses the
      links attached by fixed joints into their parents (its default for URDF), which removes a
      fixed end link such as ``tool0`` or ``ee_link``.

    Settings the URDF's own ``<mujoco><compiler …/>`` gives are kept.
    """
    text = None
    if isinstance(source, os.PathLike) or (
            isinstance(source, str) and not source.lstrip().startswith("<")):
        path = Path(source)
        if path.suffix.lower() == ".urdf":
            if not path.is_file():
                raise ValueError(f"model file {str(path)!r} does not exist")
            text = path.read_text(encoding="utf-8", errors="replace")
            what = f"URDF file {str(path)!r}"
    elif isinstance(source, str) and _root_tag(source) == "robot":
        text, what = source, "the URDF text"
    if text is None:
        return load_model(source)
    try:
        robot = ET.fromstring(text)
    except ET.ParseError as exc:
        raise ValueError(f"{what} does not parse as XML: {exc}") from None
    for link in robot.iter("link"):
        for child in [c for c in link if c.tag in ("visual", "collision")]:
            link.remove(child)
    ext = robot.find("mujoco")
    if ext is None:
        ext = ET.Element("mujoco")
        robot.insert(0, ext)
    compiler = ext.find("compiler")
    if compiler is None:
        compiler = ET.SubElement(ext, "compiler")
    for key, value in (("fusestatic", "false"), ("discardvisual", "true"),
                       ("boundmass", "1e-6"), ("boundinertia", "1e-9")):
        compiler.attrib.setdefault(key, value)
    try:
        return mujoco.MjModel.from_xml_string(ET.tostring(robot, encoding="unicode"))
    except Exception as exc:
        raise ValueError(f"{what} does not compile in MuJoCo: {exc}") from None


def _root_tag(text: str) -> str | None:
    """The root element's tag of XML text, without parsing all of it (None if unclear)."""
    import re

    m = re.search(r"<\s*([A-Za-z_][\w.-]*)", re.sub(r"<\?.*?\?>|<!--.*?-->", "", text,
                                                    flags=re.S))
    return m.group(1) if m else None


# ---------------------------------------------------------------------------------- the model
_OBJ = {"joint": mujoco.mjtObj.mjOBJ_JOINT, "body": mujoco.mjtObj.mjOBJ_BODY,
        "site": mujoco.mjtObj.mjOBJ_SITE}


def _name(model, kind: str, i: int) -> str:
    return mujoco.mj_id2name(model, _OBJ[kind], i) or f"#{i}"


def _label(model, kind: str, i: int) -> str:
    """A name for messages: ``'q1'``, or ``#3 (unnamed)``."""
    name = mujoco.mj_id2name(model, _OBJ[kind], i)
    return repr(name) if name else f"#{i} (unnamed)"


def _end_index(model, end, kind) -> tuple[str, int]:
    """(``"site"`` or ``"body"``, its id) of the end frame named ``end``."""
    if not isinstance(end, str):
        raise ValueError(f"end must be a site or body name (a string); got {end!r}")
    if kind in (None, "site"):
        i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, end)
        if i >= 0:
            return "site", i
    if kind in (None, "body"):
        i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, end)
        if i >= 0:
            return "body", i
    bodies = ", ".join(_name(model, "body", i) for i in range(model.nbody))
    sites = ", ".join(_name(model, "site", i) for i in range(model.nsite)) or "(none)"
    what = "site or body" if kind is None else kind
    raise ValueError(f"no {what} named {end!r} in model {model_name(model)!r}; valid body names: "
                     f"{bodies}; valid site names: {sites}")


def _pose_parts(data, kind: str, i: int) -> tuple[np.ndarray, np.ndarray]:
    if kind == "site":
        return data.site_xmat[i].reshape(3, 3), data.site_xpos[i]
    return data.xmat[i].reshape(3, 3), data.xpos[i]


def _jointed_parent(model, b: int) -> int:
    """The nearest ancestor of body ``b`` that carries a joint (0, the world, if none)."""
    p = int(model.body_parentid[b])
    while p != 0 and model.body_jntnum[p] == 0:
        p = int(model.body_parentid[p])
    return p


def _last_body_of_serial_chain(model) -> int:
    """The last jointed body, after checking that the jointed bodies form one serial chain;
    if they branch, ``ValueError`` names the branch and the possible ends."""
    jointed = [b for b in range(1, model.nbody) if model.body_jntnum[b] > 0]
    if not jointed:
        raise ValueError(f"model {model_name(model)!r} has no hinge or slide joints")
    children: dict[int, list[int]] = {}
    for b in jointed:
        children.setdefault(_jointed_parent(model, b), []).append(b)
    branch = next((p for p in sorted(children) if len(children[p]) > 1), None)
    if branch is not None:
        first, other = children[branch][:2]
        where = "the world" if branch == 0 else f"body {_label(model, 'body', branch)}"
        raise ValueError(
            f"model {model_name(model)!r} is not a serial chain: joint "
            f"{_label(model, 'joint', int(model.body_jntadr[other]))} (body "
            f"{_label(model, 'body', other)}) branches off {where}, beside joint "
            f"{_label(model, 'joint', int(model.body_jntadr[first]))} (body "
            f"{_label(model, 'body', first)}); give the end (--site or --body): "
            f"{_possible_ends(model, children)}"
        )
    b = children[0][0]
    while b in children:
        b = children[b][0]
    return b


def _possible_ends(model, children: dict[int, list[int]]) -> str:
    """The ends a branching model offers: the last jointed body before each branch, the last
    jointed body of each branch and the sites beyond it."""
    leaves = [b for kids in children.values() for b in kids if b not in children]
    forks = [p for p in sorted(children) if p != 0 and len(children[p]) > 1]

    def last_jointed(b: int) -> int:
        while b != 0 and model.body_jntnum[b] == 0:
            b = int(model.body_parentid[b])
        return b

    sites = [i for i in range(model.nsite) if last_jointed(int(model.site_bodyid[i])) in leaves]
    parts = []
    if forks:
        parts.append("up to the branch, body " + ", ".join(_label(model, "body", b)
                                                            for b in forks))
    parts.append("to the end of a branch, body " + ", ".join(_label(model, "body", b)
                                                             for b in sorted(leaves)))
    if sites:
        parts.append("or a site there, " + ", ".join(_label(model, "site", i) for i in sites))
    return "possible ends are " + "; ".join(parts)


def _path_joints(model, end_body: int, end_text: str) -> list[int]:
    """The joint ids from the world to ``end_body``, in the order MuJoCo applies them; each
    must be a hinge or a slide."""
    path = []
    b = end_body
    while b != 0:
        path.append(b)
        b = int(model.body_parentid[b])
    joints = [j for b in reversed(path)
              for j in range(model.body_jntadr[b], model.body_jntadr[b] + model.body_jntnum[b])]
    for j in joints:
        jtype = int(model.jnt_type[j])
        if jtype not in (_HINGE, _SLIDE):
            raise ValueError(
                f"joint {_label(model, 'joint', j)} (body "
                f"{_label(model, 'body', int(model.jnt_bodyid[j]))}) is a "
                f"{_JOINT_TYPE_NAMES.get(jtype, str(jtype))} joint on the path from the world to "
                f"{end_text}; a DH table has only hinge (revolute) and slide (prismatic) joints"
            )
    if not joints:
        raise ValueError(
            f"no hinge or slide joints on the path from the world to {end_text} in model "
            f"{model_name(model)!r}"
        )
    return joints


# ---------------------------------------------------------------------------------- geometry
def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def _perp(v: np.ndarray, z: np.ndarray) -> np.ndarray:
    """The unit component of ``v`` perpendicular to the unit ``z``."""
    return _unit(v - (v @ z) * z)


def _default_x(z: np.ndarray) -> tuple[np.ndarray, str]:
    """The default x direction ⊥ z: the world x axis projected, or world y if z is along x."""
    for axis, name in ((np.array([1.0, 0.0, 0.0]), "x"), (np.array([0.0, 1.0, 0.0]), "y")):
        v = axis - (axis @ z) * z
        if np.linalg.norm(v) > 1e-3:
            return _unit(v), f"the world {name} axis projected onto the plane ⊥ z_1"
    raise AssertionError("unreachable: z cannot be along both world x and y")


def _signed(c: np.ndarray, ref: np.ndarray, tie: np.ndarray) -> np.ndarray:
    """±c, the sign making ±c · ref ≥ 0; on a tie (c ⊥ ref), the one making ±c · tie > 0."""
    dot = c @ ref
    if abs(dot) < 1e-9:
        dot = c @ tie
    return c if dot >= 0 else -c


def _fmt_point(p: np.ndarray, tol: float) -> str:
    return "(" + ", ".join(format_length(0.0 if abs(v) < tol else float(v)) for v in p) + ")"


def _snap_length(x: float, tol: float) -> float:
    """A clean length: 0 or a multiple of 0.1 mm within ``tol``; else the 12-digit decimal
    within a few ulps (0.4, not 0.4 + 1e-16)."""
    if abs(x) < tol:
        return 0.0
    grid = float(f"{round(x / _LENGTH_GRID) * _LENGTH_GRID:.4f}")
    if abs(grid - x) < tol:
        return grid
    short = float(f"{x:.12g}")
    return short if abs(short - x) <= 4e-16 * max(1.0, abs(x)) else float(x)


def _snap_angle(x: float) -> float:
    """A clean angle: a multiple of π/12 within ``CLEAN`` (π, not −π), else ``x``."""
    k = round(x / (math.pi / 12))
    if abs(x - k * math.pi / 12) < CLEAN:
        k = 12 if k == -12 else k
        return k * math.pi / 12 if k else 0.0
    return float(x)


@dataclass
class _Pair:
    """How the axes of joints k and k+1 relate (0-based k), and how x_k was chosen."""

    kind: str                      # "skew", "intersecting", "parallel" or "coincident"
    x: np.ndarray | None = None    # x_k (forced, or once chosen)
    t: float = 0.0                 # the foot of the common normal on L_k: p_k + t z_k
    reason: str = ""               # how a free x_k was chosen
    sign: str = ""                 # "−" when x_k = −(z_k × z_{k+1})/‖·‖ (intersecting axes)
    gap: float = 0.0               # coincident axes: their distance, taken as 0

    @property
    def forced(self) -> bool:
        return self.kind in ("skew", "parallel")


def _classify(p1, z1, p2, z2, eps_len: float, coincide_len: float) -> _Pair:
    w = p2 - p1
    c = np.cross(z1, z2)
    s = float(np.linalg.norm(c))
    if s < PARALLEL_EPS:
        w_perp = w - (w @ z1) * z1
        if np.linalg.norm(w_perp) < coincide_len:
            return _Pair("coincident", gap=float(np.linalg.norm(w_perp)))
        return _Pair("parallel", x=_unit(w_perp))
    c_hat = c / s
    dist = float(w @ c_hat)
    t = float(np.cross(w, z2) @ c) / (s * s)
    if abs(dist) < eps_len:
        return _Pair("intersecting", x=c_hat, t=t)
    return _Pair("skew", x=c_hat if dist > 0 else -c_hat, t=t)


def _extract(model, joints: list[int], end_kind: str, end_id: int, end_name: str) -> Extraction:
    n = len(joints)
    adr = [int(model.jnt_qposadr[j]) for j in joints]
    data = mujoco.MjData(model)
    data.qpos[:] = model.qpos0                             # the ignored joints (off the path)
    data.qpos[adr] = 0.0
    mujoco.mj_kinematics(model, data)
    p = np.array(data.xanchor[joints], dtype=float)
    z = np.array([_unit(u) for u in data.xaxis[joints]])
    R_end, r_end = (np.array(v, dtype=float) for v in _pose_parts(data, end_kind, end_id))
    D_end = np.eye(4)
    D_end[:3, :3], D_end[:3, 3] = R_end, r_end

    scale = max(1.0, float(np.max(np.linalg.norm(p, axis=1))), float(np.linalg.norm(r_end)))
    eps_len, snap_len, noise_len = INTERSECT_EPS * scale, CLEAN * scale, SNAP * scale

    # Steps 2 and 3: how consecutive axes relate; the forced x directions.
    pairs = [_classify(p[k], z[k], p[k + 1], z[k + 1], eps_len, snap_len) for k in range(n - 1)]
    # The free x directions, in order (each may refer to the one before).
    x = [np.zeros(3)] * n
    for k, pair in enumerate(pairs):
        # ``tie`` breaks a tie x ⊥ ref towards θ = +π/2 (the next θ when ref is x_2).
        if k > 0:
            ref, ref_why = x[k - 1], (f"x_{k + 1} · x_{k} ≥ 0 and θ_{k + 1} small", f"x_{k}")
            tie = np.cross(z[k], ref)
        elif n > 2 and pairs[1].forced:
            ref, ref_why = pairs[1].x, ("x_1 · x_2 ≥ 0 and θ_2 small", "x_2")
            tie = -np.cross(z[1], ref)
        else:
            ref, why = _default_x(z[0])
            ref_why = (f"x_1 has a positive component along {why}", why)
            tie = np.cross(z[0], ref)
        if pair.kind == "intersecting":
            c_hat = pair.x
            pair.x = _signed(c_hat, ref, tie)
            pair.sign = "" if pair.x @ c_hat > 0 else "−"
            pair.reason = f"sign chosen so that {ref_why[0]}"
        elif pair.kind == "coincident":
            pair.x = _perp(ref, z[k])
            pair.reason = f"taken as {ref_why[1]}"
        x[k] = _perp(pair.x, z[k])
    # The origins: feet of common normals, else where x_{k-1} meets z_k (step 2; step 5 for O_n).
    O = [np.zeros(3)] * n
    for k in range(n):
        if k < n - 1 and pairs[k].kind in ("skew", "intersecting"):
            O[k] = p[k] + pairs[k].t * z[k]
        elif k == 0:
            O[k] = p[0].copy()
        else:
            O[k] = p[k] + ((O[k - 1] - p[k]) @ z[k]) * z[k]
    # Step 5, the end frame B_n: x_n = x_{n-1} (for n = 1, the default direction).
    x[n - 1] = _perp(x[n - 2], z[n - 1]) if n > 1 else _default_x(z[0])[0]

    F = np.zeros((n, 4, 4))
    for k in range(n):
        F[k, :3, 0], F[k, :3, 1], F[k, :3, 2], F[k, :3, 3] = x[k], np.cross(z[k], x[k]), z[k], O[k]
        F[k, 3, 3] = 1.0

    params = [(0.0, 0.0, 0.0, 0.0)]                       # B_0 = B_1 at q_1 = 0 (step 5)
    snapped: list[str] = []
    cost = 0.0
    for k in range(1, n):
        D = invert(F[k - 1]) @ F[k]
        a = float(D[0, 3])
        alpha = math.atan2(-D[1, 2], D[2, 2])
        theta = math.atan2(-D[0, 1], D[0, 0])
        d = -math.sin(alpha) * D[1, 3] + math.cos(alpha) * D[2, 3]
        misfit = float(np.max(np.abs(modified_dh_transform(alpha, a, d, theta) - D)))
        if misfit > _DH_FORM_TOL * scale:
            raise AssertionError(
                f"internal error: link transform {k + 1} is not of the DH form (misfit "
                f"{misfit:.3g}); please report this model"
            )
        clean = (_snap_angle(alpha), _snap_length(a, snap_len), _snap_length(d, snap_len),
                 _snap_angle(theta))
        for name, raw, value, is_angle in zip(
                (f"α_{k}", f"a_{k}", f"d_{k + 1}", f"θ_{k + 1}"), (alpha, a, d, theta), clean,
                (True, False, False, True), strict=True):
            delta = abs(math.remainder(raw - value, 2 * math.pi)) if is_angle else abs(raw - value)
            cost += 2 * (2 * n * scale * delta if is_angle else delta)   # and the tool's
            if delta > (SNAP if is_angle else noise_len):
                shown = format_angle(value) if is_angle else format_length(value)
                snapped.append(f"{name} = {float(raw)!r} → {shown} (by {delta:.3g}"
                               f"{' rad' if is_angle else ' m'})")
        gap = pairs[k - 1].gap        # coincident axes a little apart: a snap of their distance
        cost += 2 * gap
        if gap > noise_len:
            snapped.append(f"z_{k} ∥ z_{k + 1} at {gap!r} m → the same line (by {gap:.3g} m)")
        params.append(clean)

    types = [int(model.jnt_type[j]) for j in joints]
    rows = []
    for (alpha, a, d, theta), j, jtype in zip(params, joints, types, strict=True):
        qlim = None
        lo, hi = (float(v) for v in model.jnt_range[j])
        if model.jnt_limited[j] and lo < hi:
            qlim = (lo, hi)
        rows.append(DHRow(alpha=alpha, a=a, d=d, theta=theta,
                          joint="revolute" if jtype == _HINGE else "prismatic", qlim=qlim))
    base = F[0] + 0.0                                     # no −0 entries
    chain = Chain(rows, convention="modified", base=base, tool=np.eye(4), tool_name=end_name)
    # The tool from the chain's own B_n at q = 0, so that snapping costs nothing there.
    tool = invert(chain.frames(np.zeros(n))[-1]) @ D_end + 0.0
    chain = Chain(rows, convention="modified", base=base, tool=tool, tool_name=end_name)

    explanations = _explain(rows, pairs, O, snap_len, eps_len)
    path = set(joints)
    ignored = [j for j in range(model.njnt) if j not in path]
    return Extraction(
        chain=chain,
        explanations=tuple(explanations),
        end=end_name,
        end_kind=end_kind,
        joints=tuple(_name(model, "joint", j) for j in joints),
        joint_types=tuple(_JOINT_TYPE_NAMES[t] for t in types),
        bodies=tuple(_name(model, "body", int(model.jnt_bodyid[j])) for j in joints),
        model_name=model_name(model),
        model=model,
        end_id=end_id,
        qpos_adr=tuple(adr),
        joint_ids=tuple(joints),
        ignored=tuple(_name(model, "joint", j) for j in ignored),
        ignored_types=tuple(_JOINT_TYPE_NAMES.get(int(model.jnt_type[j]), "?") for j in ignored),
        snapped=tuple(snapped),
        snap_cost=float(cost),
    )


# ---------------------------------------------------------------------------------- the words
def _explain(rows, pairs, O, snap_len: float, eps_len: float) -> list[dict[str, str]]:
    """A sentence per parameter of every row: which rule of the lecture gave it."""
    n = len(rows)
    out = []
    for i, row in enumerate(rows, start=1):
        alpha, a = format_angle(row.alpha), format_length(row.a)
        d, theta = format_length(row.d), format_angle(row.theta)
        if row.revolute:
            theta_v = f"q_{i}" if theta == "0" else f"q_{i} + {theta}"
            d_v = d
        else:
            d_v = f"q_{i}" if d == "0" else f"q_{i} + {d}"
            theta_v = theta
        if i == 1:
            same = "B_0 coincides with B_1 at q_1 = 0 (step 5)"
            text = {
                "alpha": f"α_0 = 0: {same}",
                "a": f"a_0 = 0: {same}",
                "d": f"d_1 = {d_v}: {same}",
                "theta": f"θ_1 = {theta_v}: {same}",
            }
            if n == 1:
                text["theta"] += (", and B_1 is also the end frame: x_1 is the world x axis "
                                  "projected onto the plane ⊥ z_1 (or world y)")
            out.append(text)
            continue
        h, pair = i - 1, pairs[i - 2]                     # the pair (z_{i-1}, z_i)
        if pair.kind == "skew":
            a_text = (f"a_{h} = {a}: z_{h} and z_{i} are skew; x_{h} runs along their common "
                      f"normal from z_{h} towards z_{i}, O_{h} is its foot on z_{h} and a_{h} its "
                      f"length (steps 2/3, common normal)")
            alpha_text = f"α_{h} = {alpha}: the angle from z_{h} to z_{i} about x_{h}"
        elif pair.kind == "intersecting":
            where = _fmt_point(O[i - 2], snap_len)
            near = "" if row.a == 0 else f" (to within {eps_len:.0e} m)"
            a_text = (f"a_{h} = {a}: z_{h} and z_{i} intersect at {where}{near}, which is O_{h}; "
                      f"x_{h} = {pair.sign}(z_{h} × z_{i})/‖z_{h} × z_{i}‖, {pair.reason} "
                      f"(steps 2/3, intersecting axes)")
            alpha_text = f"α_{h} = {alpha}: the angle from z_{h} to z_{i} about x_{h}"
        else:
            same_way = "the same way as" if abs(row.alpha) < 1 else "opposite to"
            alpha_text = f"α_{h} = {alpha}: z_{i} ∥ z_{h} and points {same_way} it"
            if pair.kind == "parallel":
                a_text = (f"a_{h} = {a}: z_{h} ∥ z_{i}, a_{h} is their distance; the common "
                          f"normal is not unique, so O_{h} is chosen so that d_{h} = 0 and x_{h} "
                          f"is the perpendicular from O_{h} to z_{i} (step 3, parallel axes)")
            else:
                a_text = (f"a_{h} = 0: z_{h} and z_{i} are the same line; x_{h} ⊥ z_{h} is free, "
                          f"{pair.reason} (step 3, parallel axes: x direction free)")
        if i == n:
            d_text = (f"d_{i} = {d_v}: O_{i} is where x_{h} meets z_{i} (step 5: B_{n} with as "
                      f"many zero parameters as possible)")
            theta_text = f"θ_{i} = {theta_v}: x_{i} = x_{h} (step 5)"
        else:
            nxt = pairs[i - 1]
            if nxt.kind in ("skew", "intersecting"):
                foot = ("the foot of the common normal of" if nxt.kind == "skew"
                        else "the intersection of")
                d_text = (f"d_{i} = {d_v}: along z_{i} from where x_{h} meets it to O_{i}, "
                          f"{foot} z_{i} and z_{i + 1} (step 2)")
            else:
                d_text = (f"d_{i} = {d_v}: z_{i} ∥ z_{i + 1}, so O_{i} is chosen where x_{h} "
                          f"meets z_{i} (step 2, parallel axes)")
            theta_text = f"θ_{i} = {theta_v}: the angle from x_{h} to x_{i} about z_{i}"
        out.append({"alpha": alpha_text, "a": a_text, "d": d_text, "theta": theta_text})
    return out


def _format_matrix(D: np.ndarray) -> str:
    """A 4×4 transform, one row a line, entries rounded to 6 significant digits (and within
    1e-9 of 0 printed as 0)."""
    cells = [["0" if abs(v) < CLEAN else f"{v:.6g}" for v in row] for row in D]
    width = max(len(c) for row in cells for c in row)
    return "\n".join("  [" + "  ".join(c.rjust(width) for c in row) + "]" for row in cells)
