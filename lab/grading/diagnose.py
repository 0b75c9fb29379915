"""Name the likely mistake behind a wrong result, by testing mistake models on the same inputs.

``diagnose(func, args, got, expected)`` recomputes, with the lab's own functions
(:mod:`lab.rotations`, :mod:`lab.transforms`, :mod:`lab.dh`, :mod:`lab.robots`), what the graded
function ``func`` would return at ``args`` under each common mistake, and returns a sentence a
student can act on for the first (simplest) one that reproduces ``got``:

- a transposed matrix (active vs passive elementary rotations, the lecture's printed ᴷA_I);
- degrees instead of radians (the inputs converted with ``np.radians``, or degrees fed to cos/sin);
- rotations multiplied in the reverse order, or the wrong Euler/Cardan sequence (Z-Y-Z, X-Y-Z,
  Z-Y-X, …);
- the standard (Spong) DH matrix where the modified (lecture) one is asked, a and d swapped, the
  sign of α (or θ) flipped;
- the RRR's tool offset missing, link transforms not chained, the product in the reverse order;
- the Cardan angles read off with the Z-X-Z formulas, Cardan rates for ω in the inertial frame,
  in the reverse order;
- and, when no model fits, generic findings: the wrong shape, a non-orthonormal rotation
  (RᵀR ≠ I), a wrong bottom row of a homogeneous transform.

A model is only reported if it matches ``got`` (within :data:`MATCH_TOL`) *and* differs from
``expected``, so a mistake that is invisible at these inputs is never named. Models are tried
in order of the number of mistakes they combine (at most two), so the simplest explanation wins.
``diagnose`` never raises: a model that cannot be evaluated is skipped, and ``None`` means "no
known mistake fits".

``expected`` is the value the check compares with: the correct result, except for
``euler_zxz_from_matrix`` and ``cardan_xyz_from_matrix``, where it is the matrix R that the
student's angles must reproduce, and ``is_rotation_matrix``, where it is the correct truth value.

Language: every sentence comes from :mod:`lab.locale` (area ``diagnose``: ``lab/locale/ko/
diagnose.py``, ``lab/locale/en/diagnose.py``), in the language in use when ``diagnose`` is
called (Korean unless ``LAB_LANG=en`` or ``lab.locale.use("en")``). A finding is one clause
(``diagnose.one``) or two (``diagnose.two``), each a whole clause of its language.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator
from functools import cache

import numpy as np

from lab.dh import Chain, DHRow, modified_dh_transform, standard_dh_transform
from lab.locale import current
from lab.locale import say as _say
from lab.robots import rrr
from lab.rotations import (
    euler_zxz_rate_matrix,
    matrix_from_cardan_xyz,
    matrix_from_euler_zxz,
    omega_from_cardan_xyz_rates,
    omega_from_euler_zxz_rates,
    rot_x,
    rot_y,
    rot_z,
)
from lab.transforms import homogeneous

__all__ = ["MATCH_TOL", "diagnose"]

#: A mistake model explains ``got`` if they agree within this (absolute, scaled by the size of
#: the value when above 1): loose enough for float32 student code, far below any real mistake.
MATCH_TOL = 1e-5

_ELEMENTARY = {"X": rot_x, "Y": rot_y, "Z": rot_z}
# Most often confused first: the sequence a failed case names is the first that fits.
_SEQUENCES = ("ZXZ", "ZYZ", "XYZ", "ZYX", "XZX", "XYX", "YXY", "YZY", "XZY", "YXZ", "YZX", "ZXY")


def say(key: str, /, **fields) -> str:
    """:func:`lab.locale.say`, the template always formatted (a doubled brace is one brace,
    with fields or without)."""
    return _say(key, **fields) if fields else _say(key).format()


def _cap(text: str) -> str:
    """``text`` as the start of a sentence: capitalised in English, as it is in Korean."""
    return text[:1].upper() + text[1:] if current() == "en" else text


def _active(axis: str) -> str:
    """The lecture's active matrix about ``axis``, as the feedback quotes it."""
    return say({"X": "diagnose.active.x", "Y": "diagnose.active.y",
                "Z": "diagnose.active.z"}[axis])


# How a unit mistake maps the angle arguments, and the key of what it says.
_UNITS = (
    (None, None),
    (np.radians, "diagnose.unit.radians"),
    (np.degrees, "diagnose.unit.degrees"),
)


# ---------------------------------------------------------------------------------------------
# the entry point
# ---------------------------------------------------------------------------------------------


def diagnose(func: str, args: tuple, got, expected) -> str | None:
    """The likely mistake behind ``got`` (the student's ``func(*args)``) as a sentence, or None.

    ``expected`` is the value the check compared ``got`` with (see the module docstring).
    """
    try:
        got = np.asarray(got, dtype=float)
        expected = np.asarray(expected, dtype=float)
    except (TypeError, ValueError):
        return say("diagnose.not_numbers")
    if not np.all(np.isfinite(got)):
        return say("diagnose.not_finite")
    handler = _HANDLERS.get(func)
    try:
        message = handler(tuple(args), got, expected) if handler is not None else None
        if message is None and func not in _NO_GENERIC:
            message = _generic(got, expected)
    except Exception:
        return None
    return message


# ---------------------------------------------------------------------------------------------
# matching models
# ---------------------------------------------------------------------------------------------


def _close(a, b, tol: float = MATCH_TOL) -> bool:
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.shape != b.shape:
        return False
    if not b.size:
        return True
    magnitude = np.abs(b).max()
    return bool(np.abs(a - b).max() <= tol * (magnitude if magnitude > 1.0 else 1.0))


def _first_match(got: np.ndarray, expected: np.ndarray,
                 candidates: Iterable[tuple[str, Callable[[], np.ndarray]]]) -> str | None:
    """The message of the first candidate whose value matches ``got`` but not ``expected``."""
    for message, model in candidates:
        try:
            value = np.asarray(model(), dtype=float)
        except Exception:
            continue
        if _close(got, value) and not _close(expected, value):
            return message
    return None


def _sentence(parts: list[str]) -> str:
    """One finding (a clause) or two as a sentence of the language in use."""
    if len(parts) == 1:
        return say("diagnose.one", part=_cap(parts[0]))
    return say("diagnose.two", first=parts[0], second="; ".join(parts[1:]))


def _combinations(options: list[list[tuple[int, str | None, object]]], max_cost: int = 2):
    """Every combination of one option per axis, cheapest first: (cost, parts, choices).

    ``options`` holds, per axis of variation, (cost, message or None, value); the first option
    of each axis must be the correct one (cost 0), every other one costs at least 1. Only
    combinations that change at most ``max_cost`` axes are built; among equally cheap ones,
    earlier axes and earlier options come first.
    """
    changes = [[(axis, k)] for axis, opts in enumerate(options) for k in range(1, len(opts))]
    if max_cost >= 2:
        changes += [[first, (axis, k)] for first, in list(changes)
                    for axis in range(first[0] + 1, len(options))
                    for k in range(1, len(options[axis]))]
    combos = []
    for picks in changes:
        cost = sum(options[axis][k][0] for axis, k in picks)
        if cost <= max_cost:
            combos.append((cost, picks))
    combos.sort(key=lambda c: (c[0], c[1]))
    for cost, picks in combos:
        chosen = dict(picks)
        choice = [opts[chosen.get(axis, 0)] for axis, opts in enumerate(options)]
        yield cost, [m for _, m, _ in choice if m], [v for _, _, v in choice]


def _unit_options(angles_key: str = "diagnose.angles.all") -> list[tuple[int, str | None, object]]:
    """The unit mistakes of ``angles_key``'s angles (a ``diagnose.angles.*`` phrase)."""
    angles = say(angles_key)
    return [(0, None, None)] + [
        (1, say(key, angles=angles), conv) for conv, key in _UNITS[1:]
    ]


def _convert(conv, value):
    return value if conv is None else conv(value)


# ---------------------------------------------------------------------------------------------
# rotations: one elementary matrix, or a product of three
# ---------------------------------------------------------------------------------------------


def _axes_text(axes: str, names: tuple[str, ...]) -> str:
    return " ".join(f"A_{a.lower()}({n})" for a, n in zip(axes, names, strict=True))


def _dashed(axes: str) -> str:
    return "-".join(axes)


def _rotation_candidates(axes: str, angles: tuple[float, ...], names: tuple[str, ...],
                         transpose_message: str) -> Iterator[tuple[str, Callable]]:
    """Mistake models of ᴵA_K = A_{axes[0]}(angles[0]) A_{axes[1]}(angles[1]) … (active)."""
    single = len(axes) == 1
    sequences = ("X", "Y", "Z") if single else _SEQUENCES
    right = _axes_text(axes, names)
    seq_options = [(0, None, axes)]
    for s in sequences:
        if s == axes:
            continue
        if single:
            text = say("diagnose.rot.axis", wrong=s.lower(), right=axes.lower(),
                       active=_active(axes))
        else:
            text = say("diagnose.rot.sequence", seq=_dashed(s), seq_product=_axes_text(s, names),
                       right_seq=_dashed(axes), right=right)
        seq_options.append((1, text, s))
    order_options = [(0, None, False)]
    if not single:
        order_options.append((1, say("diagnose.rot.reverse",
                                     reversed=_axes_text(axes[::-1], names[::-1]), right=right),
                              True))
    n = len(axes)
    # Transposed (passive) or degree-taking elementary matrices, all of them or those about one
    # axis (a slip in the student's rot_y shows up in every product that uses it).
    passive_options = [(0, None, "")]
    unit_options = [(0, None, (None, ""))]
    every = [(1, message, (conv, "XYZ")) for _, message, conv in _unit_options()[1:]]
    if single:
        unit_options += every
    else:
        passive_options.append((1, say("diagnose.rot.passive_all", active=_active("Z")), "XYZ"))
        for axis in sorted(set(axes)) + sorted(set("XYZ") - set(axes)):
            passive_options.append((1, say("diagnose.rot.passive_one", axis=axis.lower(),
                                           active=_active(axis)), axis))
        unit_options += every
        for axis in sorted(set(axes)):
            a = axis.lower()
            unit_options += [
                (1, say("diagnose.rot.radians_one", axis=a), (np.radians, axis)),
                (1, say("diagnose.rot.degrees_one", axis=a), (np.degrees, axis)),
            ]
    transpose_options = [(0, None, False), (1, transpose_message, True)]

    # The whole transpose first: where it coincides with another model (at special angles),
    # it is the likelier mistake (the lecture prints the transposed matrices).
    cache: dict[tuple, np.ndarray] = {}

    def elementary(axis: str, k: int, unit) -> np.ndarray:
        key = (axis, k, unit)
        if key not in cache:
            cache[key] = _ELEMENTARY[axis](_convert(unit, angles[k]))
        return cache[key]

    for _, parts, (whole_t, seq, reverse, passive, (unit, unit_axes)) in _combinations(
            [transpose_options, seq_options, order_options, passive_options, unit_options]):

        def model(seq=seq, reverse=reverse, passive=passive, unit=unit, unit_axes=unit_axes,
                  whole_t=whole_t):
            factors = []
            for k in range(n):
                A = elementary(seq[k], k, unit if seq[k] in unit_axes else None)
                factors.append(A.T if seq[k] in passive else A)
            if reverse:
                factors.reverse()
            M = factors[0]
            for A in factors[1:]:
                M = M @ A
            return M.T if whole_t else M

        yield _sentence(parts), model


def _transpose_single(axis: str) -> str:
    return say("diagnose.rot.transpose", active=_active(axis))


def _rot(axis: str):
    def handler(args, got, expected):
        (angle,) = args
        return _first_match(got, expected, _rotation_candidates(
            axis, (float(angle),), ("α" if axis == "X" else "β" if axis == "Y" else "γ",),
            _transpose_single(axis)))
    return handler


def _euler_matrix(args, got, expected):
    angles = tuple(float(a) for a in args)
    return _first_match(got, expected, _rotation_candidates(
        "ZXZ", angles, ("ψ", "ϑ", "φ"), say("diagnose.euler.transpose")))


def _cardan_matrix(args, got, expected):
    angles = tuple(float(a) for a in args)
    return _first_match(got, expected, _rotation_candidates(
        "XYZ", angles, ("α", "β", "γ"), say("diagnose.cardan.transpose")))


def _product(axes: str, angles) -> np.ndarray:
    M = np.eye(3)
    for axis, angle in zip(axes, angles, strict=True):
        M = M @ _ELEMENTARY[axis](angle)
    return M


def _from_matrix(got, R, *, axes: str, names: tuple[str, str, str], transposed: str,
                 reversed_: str, in_range: Callable[[float], bool],
                 range_message: Callable[[float], str], specific: list,
                 singular: Callable[[], str | None]) -> str | None:
    """Mistake models of an angles-from-matrix function: ``got`` are the student's angles, ``R``
    the matrix that they must reproduce as ``axes``'s product (the lecture's sequence)."""
    if got.shape != (3,):
        return say("diagnose.from_matrix.shape", names=f"({', '.join(names)})", shape=got.shape)
    if _close(_product(axes, got), R):
        return None if in_range(float(got[1])) else range_message(float(got[1]))
    right = _axes_text(axes, names)
    checks = [
        (transposed, lambda: _product(axes, got), R.T),
        (reversed_, lambda: _product(axes, got[::-1]), R),
        (say("diagnose.from_matrix.degrees"), lambda: _product(axes, np.radians(got)), R),
        *specific,
    ]
    checks += [
        (say("diagnose.from_matrix.sequence", seq=_dashed(s), seq_product=_axes_text(s, names),
             right_seq=_dashed(axes), right=right),
         lambda s=s: _product(s, got), R)
        for s in _SEQUENCES if s != axes
    ]
    for message, model, target in checks:
        try:
            if _close(model(), target):
                return say("diagnose.one", part=_cap(message))
        except Exception:
            continue
    return singular()


def _euler_from_matrix(args, got, expected):
    """``got`` are the student's angles, ``expected`` the matrix R they must reproduce."""
    R = expected

    def singular():
        if math.hypot(R[0, 2], R[1, 2]) < 1e-6:
            kind = "ψ + φ (ϑ = 0)" if R[2, 2] > 0 else "ψ − φ (ϑ = π)"
            return say("diagnose.euler.from_matrix.singular", kind=kind)
        return None

    return _from_matrix(
        got, R, axes="ZXZ", names=("ψ", "ϑ", "φ"),
        transposed=say("diagnose.euler.from_matrix.transposed"),
        reversed_=say("diagnose.euler.from_matrix.reversed"),
        in_range=lambda theta: -MATCH_TOL <= theta <= math.pi + MATCH_TOL,
        range_message=lambda theta: say("diagnose.euler.from_matrix.range", theta=f"{theta:.6g}"),
        specific=[], singular=singular)


def _cardan_from_matrix(args, got, expected):
    """``got`` are the student's angles (α, β, γ), ``expected`` the matrix R they must
    reproduce as A_x(α) A_y(β) A_z(γ)."""
    R = expected

    def singular():
        if math.hypot(R[0, 0], R[0, 1]) < 1e-6:
            kind = "α + γ (β = π/2)" if R[0, 2] > 0 else "α − γ (β = −π/2)"
            return say("diagnose.cardan.from_matrix.singular", kind=kind)
        return None

    # the Euler formulas, copied: the angles are R's Z-X-Z angles (the lecture's other sequence)
    zxz = (say("diagnose.cardan.from_matrix.zxz"), lambda: _product("ZXZ", got), R)
    half = math.pi / 2
    return _from_matrix(
        got, R, axes="XYZ", names=("α", "β", "γ"),
        transposed=say("diagnose.cardan.from_matrix.transposed"),
        reversed_=say("diagnose.cardan.from_matrix.reversed"),
        in_range=lambda beta: -half - MATCH_TOL <= beta <= half + MATCH_TOL,
        range_message=lambda beta: say("diagnose.cardan.from_matrix.range", beta=f"{beta:.6g}"),
        specific=[zxz], singular=singular)


def _euler_rates(args, got, expected):
    """``expected`` are the correct rates (ψ̇, ϑ̇, φ̇)."""
    angles, omega = (np.asarray(a, dtype=float) for a in args)
    A_IK = matrix_from_euler_zxz(*angles)
    M = euler_zxz_rate_matrix(angles)          # the lecture's matrix: rows (φ̇, ϑ̇, ψ̇)
    candidates = [
        (say("diagnose.euler.rates.reversed"), lambda: expected[::-1]),
        (say("diagnose.euler.rates.world"), lambda: _rates_for(angles, A_IK.T @ omega)),
        (say("diagnose.euler.rates.transposed"), lambda: (M.T @ omega)[::-1]),
        (say("diagnose.euler.rates.transposed_reversed"), lambda: M.T @ omega),
        (say("diagnose.rates.radians"), lambda: _rates_for(np.radians(angles), omega)),
        (say("diagnose.rates.degrees"), lambda: _rates_for(np.degrees(angles), omega)),
    ]
    return _first_match(got, expected, candidates)


def _cardan_rates(args, got, expected):
    """``expected`` are the correct rates (α̇, β̇, γ̇)."""
    angles, omega = (np.asarray(a, dtype=float) for a in args)
    A_IK = matrix_from_cardan_xyz(*angles)
    J = _cardan_jacobian(angles)               # ω_K = J (α̇, β̇, γ̇)
    candidates = [
        (say("diagnose.cardan.rates.reversed"), lambda: expected[::-1]),
        (say("diagnose.cardan.rates.world"), lambda: np.linalg.solve(J, A_IK.T @ omega)),
        (say("diagnose.cardan.rates.zxz"), lambda: _rates_for(angles, omega)),
        (say("diagnose.cardan.rates.transposed"), lambda: np.linalg.inv(J).T @ omega),
        (say("diagnose.rates.radians"),
         lambda: np.linalg.solve(_cardan_jacobian(np.radians(angles)), omega)),
        (say("diagnose.rates.degrees"),
         lambda: np.linalg.solve(_cardan_jacobian(np.degrees(angles)), omega)),
    ]
    return _first_match(got, expected, candidates)


def _rates_for(angles, omega_body) -> np.ndarray:
    """The correct (ψ̇, ϑ̇, φ̇), by inverting ω_K = J(angles) rates with the lab's forward map."""
    J = np.stack([omega_from_euler_zxz_rates(angles, e) for e in np.eye(3)], axis=-1)
    return np.linalg.solve(J, omega_body)


def _cardan_jacobian(angles) -> np.ndarray:
    """J(α, β, γ) with ω_K = J (α̇, β̇, γ̇), from the lab's forward map (defined everywhere)."""
    return np.stack([omega_from_cardan_xyz_rates(angles, e) for e in np.eye(3)], axis=-1)


def _is_rotation(args, got, expected):
    (R,) = args
    R = np.asarray(R, dtype=float)
    said, right = bool(got), bool(expected)
    if said == right:
        return None
    if R.shape != (3, 3):
        return None
    gram = float(np.max(np.abs(R.T @ R - np.eye(3))))
    if said:  # accepted a matrix that is not a rotation
        if gram > 1e-9:
            return say("diagnose.is_rotation.not_orthonormal", gram=f"{gram:.3g}")
        return say("diagnose.is_rotation.reflection")
    return say("diagnose.is_rotation.rejected", gram=f"{gram:.2g}",
               det=f"{np.linalg.det(R):.15g}")


# ---------------------------------------------------------------------------------------------
# homogeneous transforms
# ---------------------------------------------------------------------------------------------


def _homogeneous(args, got, expected):
    A, r = (np.asarray(a, dtype=float) for a in args)
    if got.shape == (4, 4) and not _close(got[3], [0.0, 0.0, 0.0, 1.0]):
        if _close(got.T, expected):
            return say("diagnose.homogeneous.transposed")
        return say("diagnose.homogeneous.bottom", row=got[3].round(6).tolist())
    return _first_match(got, expected, [
        (say("diagnose.homogeneous.block_transposed"), lambda: homogeneous(A.T, r)),
    ])


def _invert(args, got, expected):
    (D,) = args
    D = np.asarray(D, dtype=float)
    A, r = D[:3, :3], D[:3, 3]
    return _first_match(got, expected, [
        (say("diagnose.invert.whole"), lambda: D.T),
        (say("diagnose.invert.unrotated"), lambda: homogeneous(A.T, -r)),
        (say("diagnose.invert.not_transposed"), lambda: homogeneous(A.T, -A @ r)),
        (say("diagnose.invert.sign"), lambda: homogeneous(A.T, A.T @ r)),
        (say("diagnose.invert.only_negated"), lambda: homogeneous(A, -r)),
        (say("diagnose.invert.kept_a"), lambda: homogeneous(A, -A.T @ r)),
    ])


# ---------------------------------------------------------------------------------------------
# DH link transform and the RRR
# ---------------------------------------------------------------------------------------------

def _dh_link(args, got, expected):
    alpha, a, d, theta = (float(v) for v in args)
    options = [
        [(0, None, "modified"), (1, say("diagnose.dh.standard"), "standard")],
        [(0, None, False), (1, say("diagnose.dh.swapped"), True)],
        [(0, None, 1.0), (1, say("diagnose.dh.alpha_sign"), -1.0)],
        [(0, None, 1.0), (1, say("diagnose.dh.theta_sign"), -1.0)],
        _unit_options("diagnose.angles.dh"),
    ]

    def candidates():
        for _, parts, (conv, swap, s_alpha, s_theta, unit) in _combinations(options):

            def model(conv=conv, swap=swap, s_alpha=s_alpha, s_theta=s_theta, unit=unit):
                al = s_alpha * _convert(unit, alpha)
                th = s_theta * _convert(unit, theta)
                aa, dd = (d, a) if swap else (a, d)
                if conv == "modified":
                    return modified_dh_transform(al, aa, dd, th)
                return standard_dh_transform(th, dd, aa, al)

            yield _sentence(parts), model
        yield (say("diagnose.dh.transposed"), lambda: modified_dh_transform(alpha, a, d, theta).T)

    return _first_match(got, expected, candidates())


def _rrr_table(args, got, expected):
    (l,) = args
    T = expected
    h = math.pi / 2
    rows = say("diagnose.table.rows")
    return _first_match(got, expected, [
        (say("diagnose.table.alpha_sign"), lambda: T * [[-1, 1, 1, 1]]),
        (say("diagnose.table.swapped", rows=rows), lambda: T[:, [0, 2, 1, 3]]),
        (say("diagnose.table.degrees"),
         lambda: np.column_stack([np.degrees(T[:, 0]), T[:, 1:3], np.degrees(T[:, 3])])),
        (say("diagnose.table.shifted", rows=rows),
         lambda: np.array([[-h, 0, 0, 0], [0, l, 0, 0], [0, 0, 0, 0]])),
        (say("diagnose.table.standard_order", rows=rows), lambda: T[:, ::-1]),
    ])


@cache
def _rrr_chain(l: float, alpha_sign: float = 1.0, swap: bool = False,
               convention: str = "modified") -> Chain:
    """The lecture's RRR table with α_1's sign and row 3's a, d as given, in ``convention``."""
    rows = list(rrr(l=l).rows)
    rows[1] = DHRow(alpha=alpha_sign * rows[1].alpha)
    if swap:
        rows[2] = DHRow(alpha=0.0, a=0.0, d=l)
    return Chain(rows, convention=convention)


def _chained(links: np.ndarray, reverse: bool) -> np.ndarray:
    frames = [np.eye(4)]
    for L in links:
        frames.append(L @ frames[-1] if reverse else frames[-1] @ L)
    return np.array(frames)


def _rrr_variants(q, l: float) -> Iterator[tuple[list[str], Callable]]:
    """Mistake models of the RRR's frames (4, 4, 4), with parts of the message."""
    q = np.asarray(q, dtype=float)
    options = [
        [(0, None, "modified"), (1, say("diagnose.rrr.standard"), "standard")],
        [(0, None, 1.0), (1, say("diagnose.rrr.alpha_sign"), -1.0)],
        [(0, None, False), (1, say("diagnose.rrr.swapped"), True)],
        [(0, None, 1.0), (1, say("diagnose.rrr.theta_sign"), -1.0)],
        _unit_options("diagnose.angles.joints"),
        [(0, None, "chained"),
         (1, say("diagnose.rrr.links"), "links"),
         (1, say("diagnose.rrr.reverse"), "reverse")],
    ]
    for _, parts, (conv, s_alpha, swap, s_theta, unit, chaining) in _combinations(options):

        def model(conv=conv, s_alpha=s_alpha, swap=swap, s_theta=s_theta, unit=unit,
                  chaining=chaining):
            chain = _rrr_chain(l, s_alpha, swap, conv)
            qq = s_theta * _convert(unit, q)
            if chaining == "chained":
                return chain.frames(qq)
            links = chain.link_transforms(qq)
            if chaining == "links":
                return np.concatenate([np.eye(4)[None], links])
            return _chained(links, reverse=True)

        yield parts, model


def _rrr_frames(args, got, expected):
    q, l = args
    if got.shape == (3, 4, 4):
        return say("diagnose.rrr.three_frames")
    return _first_match(got, expected,
                        ((_sentence(parts), model) for parts, model in
                         _rrr_variants(q, float(l))))


def _rrr_tool(args, got, expected):
    q, l, l3 = (np.asarray(a, dtype=float) for a in args)
    l, l3 = float(l), float(l3)

    def point(frames, r3P):
        return frames[3, :3, 3] + frames[3, :3, :3] @ r3P

    right = np.array([l3, 0.0, 0.0])
    missing = say("diagnose.tool.missing")
    tool_mistakes = [
        (missing, lambda F: F[3, :3, 3]),
        (say("diagnose.tool.along_z"), lambda F: point(F, np.array([0.0, 0.0, l3]))),
        (say("diagnose.tool.along_y"), lambda F: point(F, np.array([0.0, l3, 0.0]))),
        (say("diagnose.tool.unrotated"), lambda F: F[3, :3, 3] + right),
    ]

    def candidates():
        frames = _rrr_chain(l).frames(q)
        for message, model in tool_mistakes:
            yield _sentence([message]), lambda model=model: model(frames)
        yield (_sentence([say("diagnose.tool.swapped")]),
               lambda: point(_rrr_chain(l3).frames(q), np.array([l, 0.0, 0.0])))
        for parts, model in _rrr_variants(q, l):
            yield _sentence(parts), lambda model=model: point(model(), right)
        for parts, model in _rrr_variants(q, l):
            if len(parts) == 1:
                yield _sentence([parts[0], missing]), lambda model=model: model()[3, :3, 3]

    return _first_match(got, expected, candidates())


# ---------------------------------------------------------------------------------------------
# generic findings
# ---------------------------------------------------------------------------------------------


def _orthonormal_error(R: np.ndarray) -> float:
    return float(np.max(np.abs(np.swapaxes(R, -1, -2) @ R - np.eye(3))))


def _wrong_signs(mask: np.ndarray) -> str:
    cells = [(int(i) + 1, int(j) + 1) for i, j in np.argwhere(mask)]
    if len(cells) == 1:
        return say("diagnose.sign.one", row=cells[0][0], column=cells[0][1])
    return say("diagnose.sign.many", cells=", ".join(f"({i}, {j})" for i, j in cells))


def _rotation_finding(R: np.ndarray, E: np.ndarray, what: str) -> str | None:
    """What is wrong with the rotation (block) ``R`` that should be ``E`` (a clause), or None;
    ``what`` names it (a ``diagnose.what.*`` phrase)."""
    if _close(R, E.T) and not _close(R, E):
        return say("diagnose.generic.transpose", what=what, active=_active("Z"))
    wrong = np.abs(R - E) > MATCH_TOL
    flipped = wrong & (np.abs(R + E) <= MATCH_TOL)
    signs = _wrong_signs(flipped) if wrong.any() and (flipped == wrong).all() else ""
    gram = _orthonormal_error(R)
    if gram > 1e-6:
        if signs:
            return say("diagnose.generic.not_orthonormal", what=what, gram=f"{gram:.3g}",
                       signs=signs)
        return say("diagnose.generic.not_orthonormal_check", what=what, gram=f"{gram:.3g}")
    if np.linalg.det(R) < 0:
        if signs:
            return say("diagnose.generic.reflection", what=what, signs=signs)
        return say("diagnose.generic.reflection_check", what=what)
    if signs:
        return say("diagnose.generic.other_rotation", what=what, signs=signs)
    return None


def _generic(got: np.ndarray, expected: np.ndarray) -> str | None:
    if got.shape != expected.shape:
        return say("diagnose.generic.shape", got=got.shape, expected=expected.shape)
    if got.shape == (3, 3):
        finding = _rotation_finding(got, expected, say("diagnose.what.matrix"))
        return None if finding is None else _sentence([finding])
    if got.shape[-2:] == (4, 4):
        stack = got.reshape(-1, 4, 4)
        want = expected.reshape(-1, 4, 4)
        for k, (D, E) in enumerate(zip(stack, want, strict=True)):
            framed = got.ndim > 2
            if not _close(D[3], [0.0, 0.0, 0.0, 1.0]):
                row = D[3].round(6).tolist()
                return (say("diagnose.generic.bottom_frame", frame=k, row=row) if framed
                        else say("diagnose.generic.bottom", row=row))
            what = (say("diagnose.what.block_frame", frame=k) if framed
                    else say("diagnose.what.block"))
            finding = _rotation_finding(D[:3, :3], E[:3, :3], what)
            if finding is not None:
                return _sentence([finding])
    return None


_HANDLERS: dict[str, Callable] = {
    "rot_x": _rot("X"),
    "rot_y": _rot("Y"),
    "rot_z": _rot("Z"),
    "is_rotation_matrix": _is_rotation,
    "matrix_from_euler_zxz": _euler_matrix,
    "matrix_from_cardan_xyz": _cardan_matrix,
    "euler_zxz_from_matrix": _euler_from_matrix,
    "euler_zxz_rates": _euler_rates,
    "cardan_xyz_from_matrix": _cardan_from_matrix,
    "cardan_xyz_rates": _cardan_rates,
    "homogeneous": _homogeneous,
    "invert_homogeneous": _invert,
    "dh_link_transform": _dh_link,
    "rrr_dh_table": _rrr_table,
    "rrr_frames": _rrr_frames,
    "rrr_tool_point": _rrr_tool,
}
# Functions whose ``expected`` is not comparable entry by entry with ``got``.
_NO_GENERIC = frozenset({"is_rotation_matrix", "euler_zxz_from_matrix", "cardan_xyz_from_matrix"})


# ---------------------------------------------------------------------------------------------
# exercise 6: frame assignment (the table is judged by its frames, lab.assignment)
# ---------------------------------------------------------------------------------------------


def _frame_assignment(args, got, expected):
    """``args`` = (the model: a shipped name, a path or an MjModel,); ``expected`` unused.

    The mistake models are lab.assignment's candidate corrections (the table read as standard
    DH, α's sign, a and d swapped, a_{i-1} or d_{i-1} off, a missing θ offset), each checked
    against MuJoCo's joint axes; the first that puts the first wrong frame right is named."""
    from lab.assignment import check_table

    verdict = check_table(args[0], got, tol=1e-6)
    if verdict.ok:
        return None
    return say("diagnose.frame", frame=verdict.frame, reason=verdict.reason)


#: The graded functions of exercise 6 and their robots (lab.robots.model_file names).
EX6_ROBOTS = {"scara_dh_table": "scara", "stanford_dh_table": "stanford",
              "puma560_dh_table": "puma560"}
_HANDLERS.update({name: _frame_assignment for name in EX6_ROBOTS})
_NO_GENERIC = _NO_GENERIC | frozenset(EX6_ROBOTS)

# exercises 7 and 8, the Jacobian and inverse kinematics: lab/grading/diagnose_motion.py
from lab.grading.diagnose_motion import HANDLERS as _MOTION  # noqa: E402

_HANDLERS.update(_MOTION)
_NO_GENERIC = _NO_GENERIC | frozenset(_MOTION)
