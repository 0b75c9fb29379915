"""The answer key of the exercise checks: MuJoCo models and mathematics, never a solution.

Every expected value the checks compare a student's result with comes from here, computed in
the trusted process:

- elementary rotations: :data:`ELEMENTARY_MJCF`, three bodies hinged about x, y and z;
- Euler / Cardan angles: site ``K`` of ``models/gimbal_zxz.xml`` / ``models/gimbal_xyz.xml``
  (qpos = the three angles), and the body-frame angular Jacobian of that site;
- homogeneous transforms: relative poses ʲD_i = (ᵂD_j)⁻¹ ᵂD_i of two MuJoCo sites;
- DH link transforms: a one-row chain → :func:`lab.mjcf.mjcf_from_chain` → site ``B1``;
- the RRR: ``models/rrr.xml`` (l = 0.4, l3 = 0.3) and models generated from
  :func:`lab.robots.rrr` for other lengths, sites ``B0`` … ``B3`` and ``P``.

Scoring: every case is recorded for one student function, with the answer key's value as its
``key`` (:func:`check_value`): a right answer earns credit only when the same function also
gets a case with another answer right, so a function that returns a constant earns nothing; a
property (orthonormality, D · D⁻¹ = I) counts only together with the right value; predicates
are scored with Youden's J (``cases.classify``). The rules are in :mod:`lab.grading.plugin`.

Each model is compiled once per process (``functools.cache``), and every random input is drawn
from a generator seeded per check (:func:`rng`), so grading is deterministic.

Feedback text: every message is a key of :mod:`lab.locale` (area ``checks``), in the language
of ``$LAB_LANG`` (the grader sets it; Korean by default); :data:`TOL_TEXT` follows it too.

Tolerance: :data:`TOL` = 1e-6, absolute (radians, metres, dimensionless matrix entries), scaled
by the size of the expected value when that exceeds 1. MuJoCo and a float64 implementation agree
to about 1e-15; 1e-6 leaves room for a correct submission that returns float32 (its rounding is
about 6e-8 per entry) while every mistake the diagnosis knows is off by 1e-2 or more.
"""

from __future__ import annotations

import math
import zlib
from functools import cache

import numpy as np

from lab.dh import Chain, DHRow
from lab.grading.diagnose import diagnose
from lab.locale import say
from lab.mjcf import mjcf_from_chain
from lab.robots import MODELS_DIR, RRR_L, RRR_L3, rrr
from lab.sim import Sim
from lab.transforms import compose, invert

__all__ = [
    "ELEMENTARY_MJCF",
    "TOL",
    "TOL_TEXT",
    "call_text",
    "check_value",
    "close",
    "dh_link_pose",
    "error",
    "fmt",
    "gimbal_body_jacobian",
    "gimbal_orientation",
    "relative_pose",
    "rng",
    "rrr_poses",
    "rrr_sim",
    "site_poses",
]

#: Absolute tolerance of every comparison (see the module docstring).
TOL = 1e-6


class _Said(str):
    """A message of :mod:`lab.locale` that is text in the language in use wherever it is
    formatted (an f-string, ``str()``, ``%``); as a plain ``str`` it is the English text."""

    def __new__(cls, key: str, **fields):
        self = super().__new__(cls, say(key, lang="en", **fields))
        self._key, self._fields = key, fields
        return self

    def __str__(self) -> str:
        return say(self._key, **self._fields)

    def __format__(self, spec: str) -> str:
        return format(str(self), spec)


#: How the feedback states the tolerance (in the language in use when it is formatted).
TOL_TEXT = _Said("checks.tolerance", tol=f"{TOL:g}")

#: Three independent bodies, each on one hinge through the origin, about x, y and z; the
#: site on each body has ᵂA = A_x(q0), A_y(q1), A_z(q2), the lecture's active matrices.
ELEMENTARY_MJCF = """
<mujoco model="elementary_rotations">
  <compiler angle="radian"/>
  <worldbody>
    <body name="about_x"><joint name="x" type="hinge" axis="1 0 0"/>
      <geom type="sphere" size="0.01"/><site name="X"/></body>
    <body name="about_y"><joint name="y" type="hinge" axis="0 1 0"/>
      <geom type="sphere" size="0.01"/><site name="Y"/></body>
    <body name="about_z"><joint name="z" type="hinge" axis="0 0 1"/>
      <geom type="sphere" size="0.01"/><site name="Z"/></body>
  </worldbody>
</mujoco>
"""


def rng(name: str) -> np.random.Generator:
    """A generator seeded by ``name`` (a check's name): the same inputs on every run."""
    return np.random.default_rng(zlib.crc32(name.encode()))


# ---------------------------------------------------------------------------------------------
# comparing and printing
# ---------------------------------------------------------------------------------------------


def error(got, expected) -> float:
    """Largest entry of |got − expected|, scaled by max(1, max |expected|); inf if shapes differ."""
    got = np.asarray(got, dtype=float)
    expected = np.asarray(expected, dtype=float)
    if got.shape != expected.shape:
        return math.inf
    if got.size == 0:
        return 0.0
    if not np.all(np.isfinite(got)):
        return math.inf
    return float(np.max(np.abs(got - expected)) / max(1.0, float(np.max(np.abs(expected)))))


def close(got, expected, tol: float = TOL) -> bool:
    """``got`` has the shape of ``expected`` and agrees within ``tol`` (see :func:`error`)."""
    return error(got, expected) <= tol


def fmt(value) -> str:
    """A number or an array as compact text for the feedback: ``[0.5, -1.5708, 0]``."""
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 0:
        return "0" if abs(float(arr)) < 1e-12 else f"{float(arr):.6g}"
    return "[" + ", ".join(fmt(v) for v in arr) + "]"


# ---------------------------------------------------------------------------------------------
# MuJoCo models, compiled once per process
# ---------------------------------------------------------------------------------------------


@cache
def _sim(key: str) -> Sim:
    if key == "elementary":
        return Sim(ELEMENTARY_MJCF)
    return Sim(MODELS_DIR / f"{key}.xml")


def site_poses(model: str, names, q) -> np.ndarray:
    """Poses ᵂD of the sites ``names`` of ``models/<model>.xml`` at q (N, nq): (N, k, 4, 4).

    ``model`` ``"elementary"`` is :data:`ELEMENTARY_MJCF`.
    """
    return _sim(model).site_poses(list(names), np.atleast_2d(np.asarray(q, dtype=float)))


def gimbal_orientation(which: str, q) -> np.ndarray:
    """ᴵA_K of the gimbal ``which`` (``"zxz"`` or ``"xyz"``) at q (N, 3): (N, 3, 3).

    Site ``I`` is the world frame, so the site ``K``'s orientation in ``I`` is
    ᴵA_I⁻¹ ᵂA_K; it is computed as such, to rely on nothing but the sites.
    """
    D = site_poses(f"gimbal_{which}", ["I", "K"], q)
    return compose(invert(D[:, 0]), D[:, 1])[:, :3, :3]


def gimbal_body_jacobian(which: str, q) -> np.ndarray:
    """J_K(q), (3, 3): the body-frame angular velocity of site K per unit angle rate.

    ``mj_jacSite`` gives jacr, whose columns are the hinge axes in the world frame (ω_W = jacr q̇);
    the body frame's ω_K = ᵂA_Kᵀ ω_W, so J_K = ᵂA_Kᵀ jacr.
    """
    sim = _sim(f"gimbal_{which}")
    _, jacr = sim.site_jacobian("K", q=np.asarray(q, dtype=float))
    A_WK = sim.site_poses(["K"])[0, :3, :3]
    return A_WK.T @ jacr


def relative_pose(model: str, site_j: str, site_i: str, q) -> np.ndarray:
    """ʲD_i = (ᵂD_j)⁻¹ ᵂD_i of two sites of ``models/<model>.xml`` at one q: (4, 4)."""
    D = site_poses(model, [site_j, site_i], q)[0]
    return compose(invert(D[0]), D[1])


@cache
def rrr_sim(l: float = RRR_L, l3: float = RRR_L3) -> Sim:
    """The lecture's RRR with link length ``l`` and tool offset ``l3`` (m), as a MuJoCo model.

    The lecture's numbers are ``models/rrr.xml`` itself; other lengths are generated from the
    DH table :func:`lab.robots.rrr` by :func:`lab.mjcf.mjcf_from_chain`.
    """
    if (l, l3) == (RRR_L, RRR_L3):
        return _sim("rrr")
    return Sim(mjcf_from_chain(rrr(l=l, l3=l3), name="rrr_generated"))


def rrr_poses(q, l: float = RRR_L, l3: float = RRR_L3) -> np.ndarray:
    """ᵂD of B0, B1, B2, B3 and P at the configurations q (N, 3): (N, 5, 4, 4).

    They are expressed relative to site B0, ⁰D_i = (ᵂD_B0)⁻¹ ᵂD_i, so that nothing but the sites
    is relied on (in these models B0 is the world frame anyway).
    """
    D = rrr_sim(l, l3).site_poses(["B0", "B1", "B2", "B3", "P"],
                                  np.atleast_2d(np.asarray(q, dtype=float)))
    return compose(invert(D[:, :1]), D)


@cache
def _dh_link_sim(alpha: float, a: float, d: float) -> Sim:
    chain = Chain([DHRow(alpha=alpha, a=a, d=d)], convention="modified")
    return Sim(mjcf_from_chain(chain, name="dh_link"))


def dh_link_pose(alpha: float, a: float, d: float, theta: float) -> np.ndarray:
    """⁰D_1 of a one-row modified DH chain (α_0, a_0, d_1, θ_1) in MuJoCo: (4, 4).

    The model has one hinge about z_1 (qpos = θ_1); ⁰D_1 = (ᵂD_B0)⁻¹ ᵂD_B1 of its sites.
    """
    D = _dh_link_sim(float(alpha), float(a), float(d)).site_poses(["B0", "B1"], [theta])
    return compose(invert(D[0]), D[1])


# ---------------------------------------------------------------------------------------------
# recording a case
# ---------------------------------------------------------------------------------------------


def call_text(func: str, *args) -> str:
    """``func(arg, …)`` with the arguments as :func:`fmt` prints them."""
    return f"{func}({', '.join(fmt(a) for a in args)})"


def check_value(cases, func: str, args: tuple, got, expected, *, frame=None,
                note: str | None = None, tol: float = TOL, shown=None) -> bool:
    """Record one case: the student's ``func(*args)`` = ``got`` against ``expected``.

    A value case of ``func`` (``cases.check(…, func=func, key=expected, tol=tol)``): it earns
    credit only when ``func`` also gets a case with another expected value right, so a constant
    earns nothing (see :mod:`lab.grading.plugin`). On failure the case carries the largest
    error, the tolerance, the likely mistake (:func:`lab.grading.diagnose.diagnose`) and
    ``note``. ``shown`` = (expected, got) replaces the values the feedback prints (a part of
    them, say). Returns whether it passed.
    """
    err = error(got, expected)
    ok = err <= tol
    detail = None
    if not ok:
        shape = np.shape(got)
        detail = (say("checks.max_error", err=f"{err:.3g}", tol=TOL_TEXT) if math.isfinite(err)
                  else say("checks.shape", shape=shape, expected=np.shape(expected))
                  if shape != np.shape(expected) else say("checks.not_finite"))
        if note:
            note = str(note)
            detail = f"{note[0].upper()}{note[1:]}. {detail}"
    show_expected, show_got = (expected, got) if shown is None else shown
    cases.check(ok, input=call_text(func, *args),
                expected=np.asarray(show_expected, dtype=float), got=show_got, frame=frame,
                mistake=None if ok else diagnose(func, args, got, expected), note=detail,
                func=func, key=expected, tol=tol)
    return ok
