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
- and, when no model fits, generic findings: the wrong shape, a non-orthonormal rotation
  (RᵀR ≠ I), a wrong bottom row of a homogeneous transform.

A model is only reported if it matches ``got`` (within :data:`MATCH_TOL`) *and* differs from
``expected``, so a mistake that is invisible at these inputs is never named. Models are tried
in order of the number of mistakes they combine (at most two), so the simplest explanation wins.
``diagnose`` never raises: a model that cannot be evaluated is skipped, and ``None`` means "no
known mistake fits".

``expected`` is the value the check compares with: the correct result, except for
``euler_zxz_from_matrix``, where it is the matrix R that the student's angles must reproduce,
and ``is_rotation_matrix``, where it is the correct truth value.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator
from functools import cache

import numpy as np

from lab.dh import Chain, DHRow, modified_dh_transform, standard_dh_transform
from lab.robots import rrr
from lab.rotations import (
    euler_zxz_rate_matrix,
    matrix_from_euler_zxz,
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
#: The lecture's active matrices, as the feedback quotes them.
_ACTIVE = {
    "X": "A_x(α) has −sin α in row 2, column 3",
    "Y": "A_y(β) has +sin β in row 1, column 3 and −sin β in row 3, column 1",
    "Z": "A_z(γ) has −sin γ in row 1, column 2",
}
# Most often confused first: the sequence a failed case names is the first that fits.
_SEQUENCES = ("ZXZ", "ZYZ", "XYZ", "ZYX", "XZX", "XYX", "YXY", "YZY", "XZY", "YXZ", "YZX", "ZXY")

# How a unit mistake maps the angle arguments, and what it says.
_UNITS = (
    (None, None),
    (np.radians, "you treated the angles as degrees (np.radians / math.radians applied to them): "
                 "they are already in radians"),
    (np.degrees, "you fed degrees to cos/sin (the angles converted with np.degrees): np.cos and "
                 "math.cos take radians, and the inputs are radians"),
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
        return "Your function returned something that is not an array of numbers."
    if not np.all(np.isfinite(got)):
        return ("Your result contains NaN or inf: look for a division by zero, or arccos/arcsin "
                "of a value just outside [−1, 1] (clip it).")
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
    if len(parts) == 1:
        return parts[0][0].upper() + parts[0][1:] + "."
    return "Two mistakes: " + "; and ".join(parts) + "."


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


def _unit_options(angle_text: str = "the angles") -> list[tuple[int, str | None, object]]:
    return [(0, None, None)] + [
        (1, message.replace("the angles", angle_text), conv) for conv, message in _UNITS[1:]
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
            text = (f"you rotated about {s.lower()} instead of {axes.lower()}: "
                    f"{_ACTIVE[axes]}")
        else:
            text = (f"you used the {_dashed(s)} sequence ({_axes_text(s, names)}) instead of the "
                    f"lecture's {_dashed(axes)} sequence, ᴵA_K = {right}")
        seq_options.append((1, text, s))
    order_options = [(0, None, False)]
    if not single:
        order_options.append((1, f"you multiplied the rotations in the reverse order "
                                  f"({_axes_text(axes[::-1], names[::-1])}); rotations about "
                                  f"the moving axes multiply left to right in the order they "
                                  f"are applied: ᴵA_K = {right}", True))
    n = len(axes)
    # Transposed (passive) or degree-taking elementary matrices, all of them or those about one
    # axis (a slip in the student's rot_y shows up in every product that uses it).
    passive_options = [(0, None, "")]
    unit_options = [(0, None, (None, ""))]
    if single:
        unit_options += [(1, message, (conv, "XYZ")) for conv, message in _UNITS[1:]]
    else:
        passive_options.append((1, "your elementary matrices are the transposed (passive) ones: "
                                   "build the product from the lecture's active A_x, A_y, A_z "
                                   "(" + _ACTIVE["Z"] + ")", "XYZ"))
        for axis in sorted(set(axes)) + sorted(set("XYZ") - set(axes)):
            passive_options.append((1, f"A_{axis.lower()} is transposed in your product "
                                       f"(passive instead of active, check your rot_"
                                       f"{axis.lower()}): {_ACTIVE[axis]}", axis))
        unit_options += [(1, message, (conv, "XYZ")) for conv, message in _UNITS[1:]]
        for axis in sorted(set(axes)):
            a = axis.lower()
            unit_options += [
                (1, f"your A_{a} treats its angle as degrees (np.radians applied; check your "
                    f"rot_{a}): the angles are already in radians", (np.radians, axis)),
                (1, f"your A_{a} feeds degrees to cos/sin (np.degrees applied; check your "
                    f"rot_{a}): the angles are radians", (np.degrees, axis)),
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
    return (f"your matrix is the transpose of the expected one: active vs passive — the "
            f"lecture's {_ACTIVE[axis]}")


def _rot(axis: str):
    def handler(args, got, expected):
        (angle,) = args
        return _first_match(got, expected, _rotation_candidates(
            axis, (float(angle),), ("α" if axis == "X" else "β" if axis == "Y" else "γ",),
            _transpose_single(axis)))
    return handler


_TRANSPOSE_EULER = ("your matrix is the transpose of ᴵA_K: it is ᴷA_I, the matrix the lecture "
                    "prints (notebooks/errata.md#e3); return ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ), "
                    "whose columns are K's axes in I")
_TRANSPOSE_CARDAN = ("your matrix is the transpose of ᴵA_K: it is ᴷA_I, the lecture's passive "
                     "form (notebooks/errata.md#e5); return ᴵA_K = A_x(α) A_y(β) A_z(γ)")


def _euler_matrix(args, got, expected):
    angles = tuple(float(a) for a in args)
    return _first_match(got, expected, _rotation_candidates(
        "ZXZ", angles, ("ψ", "ϑ", "φ"), _TRANSPOSE_EULER))


def _cardan_matrix(args, got, expected):
    angles = tuple(float(a) for a in args)
    return _first_match(got, expected, _rotation_candidates(
        "XYZ", angles, ("α", "β", "γ"), _TRANSPOSE_CARDAN))


def _product(axes: str, angles) -> np.ndarray:
    M = np.eye(3)
    for axis, angle in zip(axes, angles, strict=True):
        M = M @ _ELEMENTARY[axis](angle)
    return M


def _euler_from_matrix(args, got, expected):
    """``got`` are the student's angles, ``expected`` the matrix R they must reproduce."""
    R = expected
    if got.shape != (3,):
        return f"return the three angles (ψ, ϑ, φ), shape (3,); you returned shape {got.shape}"
    psi, theta, phi = (float(v) for v in got)
    if _close(matrix_from_euler_zxz(psi, theta, phi), R):
        if not (-MATCH_TOL <= theta <= math.pi + MATCH_TOL):
            return (f"Your angles reproduce R, but ϑ = {theta:.6g} is outside [0, π]: take the "
                    "root with sin ϑ ≥ 0, ϑ = atan2(√(R13² + R23²), R33), and ψ, φ from it.")
        return None
    checks = [
        ("your angles reproduce Rᵀ, not R: you read them off the transpose (ᴷA_I, the matrix "
         "the lecture prints, notebooks/errata.md#e3); read them off ᴵA_K = A_z(ψ) A_x(ϑ) "
         "A_z(φ), whose third column is (sψ sϑ, −cψ sϑ, cϑ)", lambda: _product("ZXZ", got), R.T),
        ("you returned the angles in the reverse order (φ, ϑ, ψ): return (ψ, ϑ, φ)",
         lambda: _product("ZXZ", got[::-1]), R),
        ("you returned degrees: return the angles in radians",
         lambda: _product("ZXZ", np.radians(got)), R),
    ]
    checks += [
        (f"your angles are those of the {_dashed(s)} sequence ({_axes_text(s, ('ψ', 'ϑ', 'φ'))});"
         " the lecture's sequence is Z-X-Z, ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ)",
         lambda s=s: _product(s, got), R)
        for s in _SEQUENCES if s != "ZXZ"
    ]
    for message, model, target in checks:
        try:
            if _close(model(), target):
                return message[0].upper() + message[1:] + "."
        except Exception:
            continue
    if math.hypot(R[0, 2], R[1, 2]) < 1e-6:
        kind = "ψ + φ (ϑ = 0)" if R[2, 2] > 0 else "ψ − φ (ϑ = π)"
        return ("R is singular (sin ϑ = 0, gimbal lock): only " + kind + " is determined, and "
                "atan2 of the vanishing entries R13, R23, R31, R32 gives arbitrary angles. "
                "Detect sin ϑ ≈ 0 (a tolerance, not == 0), set φ = 0 and take "
                "ψ = atan2(R21, R11).")
    return None


def _euler_rates(args, got, expected):
    """``expected`` are the correct rates (ψ̇, ϑ̇, φ̇)."""
    angles, omega = (np.asarray(a, dtype=float) for a in args)
    A_IK = matrix_from_euler_zxz(*angles)
    M = euler_zxz_rate_matrix(angles)          # the lecture's matrix: rows (φ̇, ϑ̇, ψ̇)
    candidates = [
        ("You returned the rates in the reverse order (φ̇, ϑ̇, ψ̇), the row order of the "
         "lecture's matrix (notebooks/errata.md#e4): return them in the order of the angles, "
         "(ψ̇, ϑ̇, φ̇).",
         lambda: expected[::-1]),
        ("Your rates are those for ω expressed in the inertial frame I: ω_body is expressed in "
         "the body frame K (notebooks/errata.md#e4).",
         lambda: _rates_for(angles, A_IK.T @ omega)),
        ("Your rates use the transpose of the lecture's rate matrix.",
         lambda: (M.T @ omega)[::-1]),
        ("You used the transpose of the lecture's rate matrix, and returned (φ̇, ϑ̇, ψ̇) in "
         "the reverse order.", lambda: M.T @ omega),
        ("You treated the angles as degrees (np.radians applied to them): they are already in "
         "radians.", lambda: _rates_for(np.radians(angles), omega)),
        ("You fed degrees to cos/sin (the angles converted with np.degrees): the inputs are "
         "radians.", lambda: _rates_for(np.degrees(angles), omega)),
    ]
    return _first_match(got, expected, candidates)


def _rates_for(angles, omega_body) -> np.ndarray:
    """The correct (ψ̇, ϑ̇, φ̇), by inverting ω_K = J(angles) rates with the lab's forward map."""
    J = np.stack([omega_from_euler_zxz_rates(angles, e) for e in np.eye(3)], axis=-1)
    return np.linalg.solve(J, omega_body)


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
            return (f"You accepted a matrix that is not orthonormal (max |RᵀR − I| = {gram:.3g}): "
                    "test RᵀR = I with a small tolerance, e.g. 1e-9.")
        return ("You accepted an orthonormal matrix with det R = −1, a reflection: a rotation "
                "also needs det R = +1.")
    return (f"You rejected a rotation matrix (max |RᵀR − I| = {gram:.2g}, det R = "
            f"{np.linalg.det(R):.15g}): compare with a tolerance (e.g. np.allclose or 1e-9), "
            "never with ==, since floating-point rotations are orthonormal only to rounding.")


# ---------------------------------------------------------------------------------------------
# homogeneous transforms
# ---------------------------------------------------------------------------------------------


def _homogeneous(args, got, expected):
    A, r = (np.asarray(a, dtype=float) for a in args)
    if got.shape == (4, 4) and not _close(got[3], [0.0, 0.0, 0.0, 1.0]):
        if _close(got.T, expected):
            return ("Your matrix is the transpose of the expected one: ʲr_ji goes in the last "
                    "column and [0 0 0 1] is the bottom row.")
        return f"The bottom row must be [0 0 0 1]; yours is {got[3].round(6).tolist()}."
    return _first_match(got, expected, [
        ("The rotation block of your matrix is the transpose of A: D = [[A, r], [0 0 0 1]].",
         lambda: homogeneous(A.T, r)),
    ])


def _invert(args, got, expected):
    (D,) = args
    D = np.asarray(D, dtype=float)
    A, r = D[:3, :3], D[:3, 3]
    return _first_match(got, expected, [
        ("You transposed the whole 4×4 matrix: only the rotation block is transposed, and the "
         "translation of the inverse is −Aᵀ r; the bottom row stays [0 0 0 1].", lambda: D.T),
        ("The translation of the inverse is −Aᵀ r, not −r: the origin must be rotated into the "
         "other frame too.", lambda: homogeneous(A.T, -r)),
        ("The translation of the inverse is −Aᵀ r, not −A r.", lambda: homogeneous(A.T, -A @ r)),
        ("The translation of the inverse is −Aᵀ r: you lost the minus sign.",
         lambda: homogeneous(A.T, A.T @ r)),
        ("The rotation block of the inverse is Aᵀ (A⁻¹ = Aᵀ), and its translation −Aᵀ r: you "
         "only negated r.", lambda: homogeneous(A, -r)),
        ("The rotation block of the inverse is Aᵀ (A⁻¹ = Aᵀ): you kept A.",
         lambda: homogeneous(A, -A.T @ r)),
    ])


# ---------------------------------------------------------------------------------------------
# DH link transform and the RRR
# ---------------------------------------------------------------------------------------------

_STANDARD_DH = ("this is the standard DH matrix (Spong: Rot_z(θ) Trans_z(d) Trans_x(a) Rot_x(α), "
                "the factors in the reverse order); the lecture's link transform is the modified "
                "(Craig) one, Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i)")
_SWAPPED = ("you swapped a and d: a_{i-1} is the distance along x_{i-1} (it sits in row 1 of "
            "the last column), d_i the offset along z_i")
_ALPHA_SIGN = ("the sign of α is flipped (your Rot_x is the transpose of the lecture's): "
               "Rot_x(α) = [[1, 0, 0], [0, cos α, −sin α], [0, sin α, cos α]], so entry (2, 3) "
               "of the link transform is −sin α_{i-1}")
_THETA_SIGN = ("the sign of θ is flipped (your Rot_z is the transpose of the lecture's): "
               "Rot_z(θ) has −sin θ in row 1, column 2")


def _dh_link(args, got, expected):
    alpha, a, d, theta = (float(v) for v in args)
    options = [
        [(0, None, "modified"), (1, _STANDARD_DH, "standard")],
        [(0, None, False), (1, _SWAPPED, True)],
        [(0, None, 1.0), (1, _ALPHA_SIGN, -1.0)],
        [(0, None, 1.0), (1, _THETA_SIGN, -1.0)],
        _unit_options("α and θ"),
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
        yield ("Your matrix is the transpose of the link transform: the translation belongs in "
               "the last column.", lambda: modified_dh_transform(alpha, a, d, theta).T)

    return _first_match(got, expected, candidates())


_TABLE_ROWS = "(α_{i-1}, a_{i-1}, d_i, θ_i offset)"


def _rrr_table(args, got, expected):
    (l,) = args
    T = expected
    h = math.pi / 2
    return _first_match(got, expected, [
        ("The sign of α_1 is flipped: B_2 is B_1 turned by α_1 = −π/2 about x_1, so row 2 of the "
         "lecture's table starts with −π/2.", lambda: T * [[-1, 1, 1, 1]]),
        (f"a and d are swapped: the columns are {_TABLE_ROWS}, and l is a_2, the distance along "
         "x_2 (row 3, column 2).", lambda: T[:, [0, 2, 1, 3]]),
        ("You wrote α in degrees: the table is in radians (−π/2, not −90).",
         lambda: np.column_stack([np.degrees(T[:, 0]), T[:, 1:3], np.degrees(T[:, 3])])),
        ("Your rows are shifted by one, the standard DH numbering (α_i, a_i in row i): the "
         f"lecture's modified table holds {_TABLE_ROWS} in row i, starting with the row of "
         "joint 1, [0, 0, 0, 0].", lambda: np.array([[-h, 0, 0, 0], [0, l, 0, 0], [0, 0, 0, 0]])),
        (f"Your columns are in the standard DH order (θ, d, a, α): the lecture's rows are "
         f"{_TABLE_ROWS}.", lambda: T[:, ::-1]),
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
        [(0, None, "modified"), (1, _STANDARD_DH + " (for every link)", "standard")],
        [(0, None, 1.0), (1, "the sign of α_1 is flipped: the lecture's table has α_1 = −π/2 "
                             "(row 2)", -1.0)],
        [(0, None, False), (1, "you swapped a and d in row 3: l is a_2 (along x_2), not d_3",
                            True)],
        [(0, None, 1.0), (1, "the joint angles enter with the wrong sign (your Rot_z is the "
                             "transpose of the lecture's: Rot_z(θ) has −sin θ in row 1, "
                             "column 2)", -1.0)],
        _unit_options("the joint angles q"),
        [(0, None, "chained"),
         (1, "you returned the link transforms ⁱ⁻¹D_i; the frames are the chained products "
             "⁰D_i = ⁰D_1 ¹D_2 … ⁱ⁻¹D_i (⁰D_0 = I)", "links"),
         (1, "you multiplied the link transforms in the reverse order (¹D_2 ⁰D_1 …): chains "
             "multiply left to right, ⁰D_i = ⁰D_{i-1} ⁱ⁻¹D_i", "reverse")],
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
        return ("Return four frames, ⁰D_0 (the identity), ⁰D_1, ⁰D_2, ⁰D_3: shape (4, 4, 4); "
                "you returned three.")
    return _first_match(got, expected,
                        ((_sentence(parts), model) for parts, model in
                         _rrr_variants(q, float(l))))


def _rrr_tool(args, got, expected):
    q, l, l3 = (np.asarray(a, dtype=float) for a in args)
    l, l3 = float(l), float(l3)

    def point(frames, r3P):
        return frames[3, :3, 3] + frames[3, :3, :3] @ r3P

    right = np.array([l3, 0.0, 0.0])
    missing = ("the tool offset is missing: you returned ⁰r_03, the origin of B_3, which does not "
               "move with q_3 (notebooks/errata.md#e9); P sits at ³r_3P = (l3, 0, 0) in B_3, so "
               "⁰r_0P = ⁰r_03 + ⁰A_3 ³r_3P")
    tool_mistakes = [
        (missing, lambda F: F[3, :3, 3]),
        ("the tool offset ³r_3P = (l3, 0, 0) lies along x_3, not along z_3",
         lambda F: point(F, np.array([0.0, 0.0, l3]))),
        ("the tool offset ³r_3P = (l3, 0, 0) lies along x_3, not along y_3",
         lambda F: point(F, np.array([0.0, l3, 0.0]))),
        ("the tool offset must be rotated into B_0: ⁰r_0P = ⁰r_03 + ⁰A_3 ³r_3P, not "
         "⁰r_03 + ³r_3P", lambda F: F[3, :3, 3] + right),
    ]

    def candidates():
        frames = _rrr_chain(l).frames(q)
        for message, model in tool_mistakes:
            yield _sentence([message]), lambda model=model: model(frames)
        yield (_sentence(["you swapped l and l3: l = a_2 is the link between joints 2 and 3, "
                          "l3 the tool offset along x_3"]),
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
        return f"the entry in row {cells[0][0]}, column {cells[0][1]} has the wrong sign"
    where = ", ".join(f"({i}, {j})" for i, j in cells)
    return f"the entries at (row, column) {where} have the wrong sign"


def _rotation_finding(R: np.ndarray, E: np.ndarray, what: str) -> str | None:
    """What is wrong with the rotation (block) ``R`` that should be ``E``, or None."""
    if _close(R, E.T) and not _close(R, E):
        return (f"{what} is the transpose of the expected one: active vs passive rotation "
                f"matrices ({_ACTIVE['Z']})")
    wrong = np.abs(R - E) > MATCH_TOL
    flipped = wrong & (np.abs(R + E) <= MATCH_TOL)
    sign = (f"; {_wrong_signs(flipped)}"
            if wrong.any() and (flipped == wrong).all() else "")
    gram = _orthonormal_error(R)
    if gram > 1e-6:
        return (f"{what} is not orthonormal (max |RᵀR − I| = {gram:.3g}), so it is no rotation"
                + (sign or ": check each entry, and the signs of the sines, against the "
                           "lecture's formula"))
    if np.linalg.det(R) < 0:
        return (f"{what} has det −1: it is orthonormal but a reflection, not a rotation (a "
                f"rotation is orthonormal with det +1)"
                + (sign or "; check the signs of the sines against the lecture's formula"))
    if sign:
        return f"{what} is a rotation, but not the expected one" + sign
    return None


def _generic(got: np.ndarray, expected: np.ndarray) -> str | None:
    if got.shape != expected.shape:
        return f"Your result has shape {got.shape}; expected shape {expected.shape}."
    if got.shape == (3, 3):
        finding = _rotation_finding(got, expected, "your matrix")
        return None if finding is None else finding[0].upper() + finding[1:] + "."
    if got.shape[-2:] == (4, 4):
        stack = got.reshape(-1, 4, 4)
        want = expected.reshape(-1, 4, 4)
        for k, (D, E) in enumerate(zip(stack, want, strict=True)):
            where = f" (frame {k})" if got.ndim > 2 else ""
            if not _close(D[3], [0.0, 0.0, 0.0, 1.0]):
                return (f"The bottom row must be [0 0 0 1]{where}; yours is "
                        f"{D[3].round(6).tolist()}.")
            finding = _rotation_finding(D[:3, :3], E[:3, :3], f"the rotation block{where}")
            if finding is not None:
                return finding[0].upper() + finding[1:] + "."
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
    "homogeneous": _homogeneous,
    "invert_homogeneous": _invert,
    "dh_link_transform": _dh_link,
    "rrr_dh_table": _rrr_table,
    "rrr_frames": _rrr_frames,
    "rrr_tool_point": _rrr_tool,
}
# Functions whose ``expected`` is not comparable entry by entry with ``got``.
_NO_GENERIC = frozenset({"is_rotation_matrix", "euler_zxz_from_matrix"})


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
    return f"Frame B_{verdict.frame}: {verdict.reason}."


#: The graded functions of exercise 6 and their robots (lab.robots.model_file names).
EX6_ROBOTS = {"scara_dh_table": "scara", "stanford_dh_table": "stanford",
              "puma560_dh_table": "puma560"}
_HANDLERS.update({name: _frame_assignment for name in EX6_ROBOTS})
_NO_GENERIC = _NO_GENERIC | frozenset(EX6_ROBOTS)
