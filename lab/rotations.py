"""Rotations: elementary matrices, Z-X-Z Euler angles, Cardan X-Y-Z angles and their rate maps.

This module follows the lecture "로봇의 언어: 좌표계와 변환 마스터하기" (sections on elementary
rotations, Euler angles Z-X-Z and Cardan angles X-Y-Z) and the lab's errata page,
``notebooks/errata.md``.

Conventions (binding for the whole lab)
---------------------------------------
* **Active elementary matrices, exactly as printed in the lecture**::

      A_x(α) = [[1, 0, 0], [0, cα, −sα], [0, sα, cα]]
      A_y(β) = [[cβ, 0, sβ], [0, 1, 0], [−sβ, 0, cβ]]
      A_z(γ) = [[cγ, −sγ, 0], [sγ, cγ, 0], [0, 0, 1]]

  Key property (lecture): every rotation matrix is orthonormal, so A⁻¹ = Aᵀ.
* **ʲA_i maps frame-i coordinates to frame-j coordinates** ("from i to j"): ʲr = ʲA_i ⁱr, and
  the columns of ʲA_i are the axes of frame i expressed in frame j. In code, ``A_IK`` is ᴵA_K.
* **Angles are in radians**; angular rates in radians per second.
* **Sequences are intrinsic** (about the moving axes): Z-X-Z is ψ about I_z, then ϑ about the new
  x axis, then φ about K_z, so ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ) (SciPy: ``from_euler("ZXZ", ...)``,
  upper case). Cardan X-Y-Z is α about I_x, then β about the new y, then γ about K_z, so
  ᴵA_K = A_x(α) A_y(β) A_z(γ).
* **Angular velocity ω is expressed in the body frame K** (ω_K with [ω_K]ₓ = ᴵA_Kᵀ d/dt ᴵA_K).
* **Batching**: every function accepts scalars or arrays. Angle arguments broadcast against
  each other; scalars give a (3, 3) matrix, arrays of shape S give S + (3, 3). Matrices have
  shape (..., 3, 3) and angle triples / vectors have shape (..., 3).

Errata of the lecture handled here (the lab's errata page is notebooks/errata.md; entry N has
the anchor #eN, and a test pins each numerically):

* Errata entry 3, notebooks/errata.md#e3 (:func:`matrix_from_euler_zxz`): the printed Z-X-Z
  matrix is ᴷA_I, the transpose of ᴵA_K; the printed product "ᴷA_I = A_z(φ) A_x(ϑ) A_z(ψ)"
  holds only for passive matrices.
* Errata entry 4, notebooks/errata.md#e4 (:func:`euler_zxz_rates`,
  :func:`euler_zxz_rate_matrix`): the rate relation takes ω in the body frame K, orders the
  rates (φ̇, ϑ̇, ψ̇), and is singular at ϑ = 0 *and* ϑ = π.
* Errata entry 5, notebooks/errata.md#e5 (:func:`matrix_from_cardan_xyz`): the printed
  "ᴷA_I = A_z(γ) A_y(β) A_x(α)" is the passive form; the lecture gives no Cardan rate map, so
  :func:`cardan_xyz_rates` is derived here; it is singular at β = ±π/2.
* Errata entry 1, notebooks/errata.md#e1 (OCR): the lecture's ``A_2``, ``I_2``, ``K_2`` mean
  A_z, I_z, K_z.
* Errata entry 10, notebooks/errata.md#e10 (:func:`euler_zxz_rates`): what "diverges" near
  ϑ = 0 is the Euler-angle rates, for a finite ω; the lecture's "각속도 변화율" (literally the
  rate of change of the angular velocity) is not what the relation gives.

Errors: bad input (non-numeric, NaN/inf, wrong trailing shape, not a rotation) raises
``ValueError`` naming the argument; an angle set at a singularity of a rate map raises
:class:`SingularityError` (a ``ValueError``); converting a singular matrix to angles still
succeeds but emits one :class:`SingularityWarning` per call.
"""

from __future__ import annotations

import warnings

import numpy as np

from lab._validate import finite_array, trailing_shape

__all__ = [
    "SingularityError",
    "SingularityWarning",
    "cardan_xyz_from_matrix",
    "cardan_xyz_rate_matrix",
    "cardan_xyz_rates",
    "cardan_xyz_singularity_distance",
    "check_rotation_matrix",
    "euler_zxz_from_matrix",
    "euler_zxz_rate_matrix",
    "euler_zxz_rates",
    "euler_zxz_singularity_distance",
    "is_rotation_matrix",
    "matrix_from_cardan_xyz",
    "matrix_from_euler_zxz",
    "omega_from_cardan_xyz_rates",
    "omega_from_euler_zxz_rates",
    "rot_x",
    "rot_y",
    "rot_z",
    "rotation_angle",
    "wrap_angle",
]


class SingularityWarning(UserWarning):
    """A matrix sits at (or within ``tol`` of) a singularity of an angle set.

    Only a combination of the first and third angle is determined there; the conversion
    functions then apply a documented rule (third angle = 0) and warn with this class.
    """


class SingularityError(ValueError):
    """An angle set sits at (or within ``tol`` of) a singularity of its rate map.

    There the first and third rotation axes are aligned and the angle rates are unbounded
    (they grow like 1/sin ϑ for Z-X-Z, 1/cos β for Cardan X-Y-Z). Subclass of ValueError.
    """


# ---------------------------------------------------------------------------------------------
# small helpers (input checks, assembling batched matrices)
# ---------------------------------------------------------------------------------------------


def _matrix(rows) -> np.ndarray:
    """Assemble a batched (..., 3, 3) matrix from a nested list of (broadcastable) entries."""
    entries = np.broadcast_arrays(*[np.asarray(e, dtype=np.float64) for row in rows for e in row])
    flat = np.stack(entries, axis=-1)
    return flat.reshape((*flat.shape[:-1], 3, 3))


def _broadcast_shape(func: str, core: int = 0, **arrays: np.ndarray) -> tuple[int, ...]:
    """Broadcast shape of the batch parts (all but the last ``core`` axes).

    Raises ValueError naming the arguments and their shapes if they do not broadcast.
    """
    try:
        return np.broadcast_shapes(*(a.shape[: a.ndim - core] for a in arrays.values()))
    except ValueError:
        got = ", ".join(f"{name} {a.shape}" for name, a in arrays.items())
        raise ValueError(
            f"{func}: arguments cannot be broadcast together; got shapes {got}"
        ) from None


def _vectors(value, name: str) -> np.ndarray:
    """A finite float array of shape (..., 3)."""
    return trailing_shape(finite_array(value, name), (3,), name)


def _tolerance(tol) -> float:
    tol_arr = finite_array(tol, "tol")
    if tol_arr.ndim != 0 or tol_arr < 0:
        raise ValueError(f"tol must be a non-negative scalar; got {tol!r}")
    return float(tol_arr)


def _input_tol(R) -> float:
    """The orthonormality tolerance for an input matrix: 1e-9, or what its precision allows
    (a float32 rotation is orthonormal only to about 1e-7)."""
    dtype = getattr(R, "dtype", None)
    if dtype is not None and np.issubdtype(dtype, np.floating):
        return max(1e-9, 100 * float(np.finfo(dtype).eps))
    return 1e-9


def wrap_angle(angle) -> np.ndarray:
    """``angle`` (rad, scalar or array) brought into the half-open interval (−π, π] by adding
    whole turns (the one wrap of the lab: Euler/Cardan angles, inverse kinematics, lessons)."""
    wrapped = np.pi - np.mod(np.pi - np.asarray(angle, dtype=float), 2.0 * np.pi)
    return np.where(wrapped <= -np.pi, wrapped + 2.0 * np.pi, wrapped)


def _require_regular(func, label, trig, angle, distance, tol) -> None:
    """Raise SingularityError if any ``distance`` (|sin ϑ| or |cos β|) is below ``tol``."""
    singular = distance < tol
    if not np.any(singular):
        return
    index = tuple(int(i) for i in np.argwhere(singular)[0])
    symbol = label.split(" ")[0]
    msg = (
        f"{func}: {label} = {float(angle[index])!r} rad is singular "
        f"(|{trig} {symbol}| = {float(distance[index]):.3g} < tol = {tol:g}): "
        "the first and third axes are aligned"
    )
    if angle.ndim:
        msg += f" (at batch index {index}; {int(singular.sum())} of {singular.size} singular)"
    raise SingularityError(msg)


def _warn_singular(func: str, singular: np.ndarray, condition: str, rule: str) -> None:
    """One SingularityWarning per call, counting the singular matrices."""
    n = int(np.count_nonzero(singular))
    if n:
        warnings.warn(
            f"{func}: {n} of {singular.size} matrices singular ({condition}); {rule}",
            SingularityWarning,
            stacklevel=3,
        )


# ---------------------------------------------------------------------------------------------
# elementary rotations (lecture: "기본 회전 (Elementary Rotations)")
# ---------------------------------------------------------------------------------------------


def rot_x(alpha) -> np.ndarray:
    """Active elementary rotation about x, the lecture's A_x(α).

    A_x(α) = [[1, 0, 0], [0, cos α, −sin α], [0, sin α, cos α]]

    Parameters
    ----------
    alpha : array-like, shape S (scalar allowed)
        Rotation angle in radians, any real value.

    Returns
    -------
    ndarray, shape S + (3, 3)
        Rotation matrix: maps coordinates in the rotated frame to the original frame.

    Raises
    ------
    ValueError
        If ``alpha`` is not numeric or not finite.
    """
    a = finite_array(alpha, "alpha")
    c, s = np.cos(a), np.sin(a)
    return _matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(beta) -> np.ndarray:
    """Active elementary rotation about y, the lecture's A_y(β).

    A_y(β) = [[cos β, 0, sin β], [0, 1, 0], [−sin β, 0, cos β]]

    Parameters
    ----------
    beta : array-like, shape S (scalar allowed)
        Rotation angle in radians, any real value.

    Returns
    -------
    ndarray, shape S + (3, 3)

    Raises
    ------
    ValueError
        If ``beta`` is not numeric or not finite.
    """
    b = finite_array(beta, "beta")
    c, s = np.cos(b), np.sin(b)
    return _matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rot_z(gamma) -> np.ndarray:
    """Active elementary rotation about z, the lecture's A_z(γ) (OCR'd as ``A_2``).

    Errata entry 1 (notebooks/errata.md#e1): the lecture's ``A_2(·)`` is this matrix.

    A_z(γ) = [[cos γ, −sin γ, 0], [sin γ, cos γ, 0], [0, 0, 1]]

    Parameters
    ----------
    gamma : array-like, shape S (scalar allowed)
        Rotation angle in radians, any real value.

    Returns
    -------
    ndarray, shape S + (3, 3)

    Raises
    ------
    ValueError
        If ``gamma`` is not numeric or not finite.
    """
    g = finite_array(gamma, "gamma")
    c, s = np.cos(g), np.sin(g)
    return _matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


# ---------------------------------------------------------------------------------------------
# validating rotation matrices (lecture: "A⁻¹ = Aᵀ", orthonormal)
# ---------------------------------------------------------------------------------------------


def check_rotation_matrix(R, name: str = "R", tol: float = 1e-9) -> np.ndarray:
    """Validate a (batch of) rotation matrices and return it as a float64 array.

    A rotation matrix is orthonormal (RᵀR = I, so R⁻¹ = Rᵀ) with det R = +1.

    Parameters
    ----------
    R : array-like, shape (..., 3, 3)
        Candidate rotation matrices.
    name : str
        Argument name used in error messages.
    tol : float
        Largest accepted entry of |RᵀR − I| (absolute, dimensionless), default 1e-9.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        ``R`` as float64.

    Raises
    ------
    ValueError
        If ``R`` is not numeric or not finite, has the wrong shape, is not orthonormal within
        ``tol``, or has det −1 (a reflection). The message names ``name`` and says expected vs
        got, e.g. ``R is not orthonormal: max |RᵀR − I| = 0.3 > tol 1e-09``.
    """
    arr = trailing_shape(finite_array(R, name), (3, 3), name)
    tol = _tolerance(tol)
    if arr.size == 0:
        return arr
    gram_error = np.abs(np.swapaxes(arr, -1, -2) @ arr - np.eye(3)).max(axis=(-2, -1))
    worst = np.unravel_index(np.argmax(gram_error), gram_error.shape)
    if gram_error[worst] > tol:
        where = f" (worst at batch index {tuple(map(int, worst))})" if arr.ndim > 2 else ""
        raise ValueError(
            f"{name} is not orthonormal: max |RᵀR − I| = {gram_error[worst]:.3g} > tol {tol:g}"
            + where
        )
    det = np.linalg.det(arr)
    if np.any(det < 0):  # orthonormal, so det is ±1
        first = tuple(int(i) for i in np.argwhere(np.atleast_1d(det < 0))[0])
        where = f" (at batch index {first})" if arr.ndim > 2 else ""
        raise ValueError(f"{name} has det −1 (a reflection); expected +1" + where)
    return arr


def is_rotation_matrix(R, tol: float = 1e-9) -> bool:
    """True iff ``R`` (shape (..., 3, 3)) holds only rotation matrices.

    Same test as :func:`check_rotation_matrix` (finite, orthonormal within ``tol``,
    det = +1), but returns a single Python bool instead of raising: True iff *all*
    matrices of the batch are rotations. Anything that is not a numeric (..., 3, 3) array
    gives False.
    """
    try:
        check_rotation_matrix(R, "R", tol)
    except ValueError:
        return False
    return True


def rotation_angle(A, B) -> np.ndarray:
    """The angle (rad, in [0, π]) of the relative rotation Aᵀ B, batched over (..., 3, 3).

    Computed as atan2(‖vee(M − Mᵀ)‖ / 2, (tr M − 1) / 2) with M = Aᵀ B: the arccos of the
    trace alone cannot resolve angles below about 1e-8, far coarser than the 1e-12 to which
    the lab's frames agree with MuJoCo.
    """
    A = np.asarray(A, dtype=float)
    B = np.asarray(B, dtype=float)
    M = np.swapaxes(A, -1, -2) @ B
    skew = np.stack(
        [M[..., 2, 1] - M[..., 1, 2], M[..., 0, 2] - M[..., 2, 0], M[..., 1, 0] - M[..., 0, 1]],
        axis=-1,
    )
    sin = 0.5 * np.linalg.norm(skew, axis=-1)
    cos = 0.5 * (np.trace(M, axis1=-2, axis2=-1) - 1.0)
    return np.arctan2(sin, cos)


# ---------------------------------------------------------------------------------------------
# Euler angles Z-X-Z (lecture: "오일러 각", errata entry 3: notebooks/errata.md#e3)
# ---------------------------------------------------------------------------------------------


def matrix_from_euler_zxz(psi, theta, phi) -> np.ndarray:
    """Rotation matrix ᴵA_K from intrinsic Z-X-Z Euler angles (ψ, ϑ, φ).

    ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ)

    Step 1: ψ about I_z; step 2: ϑ about the new x axis (the lecture's 1_x); step 3: φ about
    K_z. ᴵA_K maps body (K) coordinates to inertial (I) coordinates; its columns are K's axes
    in I, e.g. its third column is K_z = (sψ sϑ, −cψ sϑ, cϑ).

    Errata entry 3 (notebooks/errata.md#e3): the 3×3 matrix printed in the lecture,
    [[cψcφ − sψcϑsφ, sψcφ + cψcϑsφ, sϑsφ], [−cψsφ − sψcϑcφ, −sψsφ + cψcϑcφ, sϑcφ],
    [sψsϑ, −cψsϑ, cϑ]], is the *transpose* ᴷA_I = (ᴵA_K)ᵀ (I- to K-coordinates). The printed
    product "ᴷA_I = A_z(φ) A_x(ϑ) A_z(ψ)" is right only if A_z, A_x there are the passive
    (transposed) elementary matrices.

    Parameters
    ----------
    psi, theta, phi : array-like, broadcastable shapes (scalars allowed)
        ψ, ϑ, φ in radians. Any real values are accepted; the principal ranges returned by
        :func:`euler_zxz_from_matrix` are ψ, φ in (−π, π], ϑ in [0, π].

    Returns
    -------
    ndarray, shape broadcast(psi, theta, phi) + (3, 3)
        ᴵA_K.

    Raises
    ------
    ValueError
        If an angle is not numeric/finite (names it) or the shapes do not broadcast.
    """
    psi, theta, phi = (finite_array(psi, "psi"), finite_array(theta, "theta"),
                       finite_array(phi, "phi"))
    _broadcast_shape("matrix_from_euler_zxz", psi=psi, theta=theta, phi=phi)
    return rot_z(psi) @ rot_x(theta) @ rot_z(phi)


def euler_zxz_from_matrix(R, tol: float = 1e-9) -> np.ndarray:
    """Intrinsic Z-X-Z Euler angles (ψ, ϑ, φ) of ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ).

    Read off ᴵA_K (the transpose of the lecture's printed matrix, notebooks/errata.md#e3)::

        third column  (R13, R23, R33) = (sψ sϑ, −cψ sϑ, cϑ)
        third row     (R31, R32, R33) = (sϑ sφ, sϑ cφ, cϑ)

        ϑ = atan2(√(R13² + R23²), R33)  in [0, π]
        ψ = atan2(R13, −R23)            in (−π, π]
        φ = atan2(R31, R32)             in (−π, π]   (textbook form, see below)

    Near the singularity R31, R32 are tiny and the textbook φ loses digits, so φ is taken from
    the well-conditioned sums of the upper-left 2×2 block instead::

        R21 − R12 = (1 + cϑ) sin(ψ + φ),   R11 + R22 = (1 + cϑ) cos(ψ + φ)   (used if cϑ ≥ 0)
        R21 + R12 = (1 − cϑ) sin(ψ − φ),   R11 − R22 = (1 − cϑ) cos(ψ − φ)   (used if cϑ < 0)

    Away from the singularity both give the same φ; this way the angles reproduce R to rounding
    (≈1e-15) however close ϑ is to 0 or π.

    Singularity (the lecture's "특이점"; notebooks/errata.md#e4: at ϑ = 0 *and* ϑ = π): if
    sin ϑ < ``tol`` the first and third axes are aligned and only ψ + φ (ϑ ≈ 0) or ψ − φ
    (ϑ ≈ π) is determined. Rule: **φ = 0 and ψ takes the whole angle**, ψ = atan2(R21, R11)
    (with φ = 0, R = A_z(ψ) A_x(ϑ), whose first column is (cψ, sψ, 0)). One
    :class:`SingularityWarning` is emitted per call, saying how many matrices were singular. For
    an exactly singular R the result reproduces R to rounding; for 0 < sin ϑ < tol the error is
    below about 2·sin ϑ.

    Parameters
    ----------
    R : array-like, shape (..., 3, 3)
        Rotation matrices ᴵA_K; must pass :func:`check_rotation_matrix` (default tolerance).
    tol : float
        Singularity threshold on sin ϑ (dimensionless), default 1e-9.

    Returns
    -------
    ndarray, shape (..., 3)
        (ψ, ϑ, φ) in radians, with ψ, φ in (−π, π] and ϑ in [0, π].

    Raises
    ------
    ValueError
        If ``R`` is not a (batch of) rotation matrices.

    Warns
    -----
    SingularityWarning
        If any matrix has sin ϑ < tol.
    """
    R = check_rotation_matrix(R, "R", tol=_input_tol(R))
    tol = _tolerance(tol)
    R11, R12, R13 = R[..., 0, 0], R[..., 0, 1], R[..., 0, 2]
    R21, R22, R23 = R[..., 1, 0], R[..., 1, 1], R[..., 1, 2]
    R33 = R[..., 2, 2]

    sin_theta = np.hypot(R13, R23)
    theta = np.arctan2(sin_theta, R33)
    psi = np.arctan2(R13, -R23)
    psi_plus_phi = np.arctan2(R21 - R12, R11 + R22)
    psi_minus_phi = np.arctan2(R21 + R12, R11 - R22)
    phi = np.where(R33 >= 0, psi_plus_phi - psi, psi - psi_minus_phi)

    singular = sin_theta < tol
    psi = np.where(singular, np.arctan2(R21, R11), psi)
    phi = np.where(singular, 0.0, phi)
    _warn_singular(
        "euler_zxz_from_matrix", singular, f"sin ϑ < tol = {tol:g}, ϑ ≈ 0 or π",
        "only ψ ± φ is determined there; returned φ = 0 and ψ carries the whole angle",
    )
    return np.stack([wrap_angle(psi), theta, wrap_angle(phi)], axis=-1)


# ---------------------------------------------------------------------------------------------
# Cardan (Tait-Bryan) angles X-Y-Z (lecture: "카르단 각", errata entry 5: notebooks/errata.md#e5)
# ---------------------------------------------------------------------------------------------


def matrix_from_cardan_xyz(alpha, beta, gamma) -> np.ndarray:
    """Rotation matrix ᴵA_K from intrinsic Cardan (Tait-Bryan) X-Y-Z angles (α, β, γ).

    ᴵA_K = A_x(α) A_y(β) A_z(γ)

    Step 1: α about I_x; step 2: β about the new y axis (the lecture's 1_y); step 3: γ about
    K_z. Written out::

        [[ cβcγ,              −cβsγ,              sβ   ],
         [ cαsγ + sαsβcγ,      cαcγ − sαsβsγ,     −sαcβ ],
         [ sαsγ − cαsβcγ,      sαcγ + cαsβsγ,      cαcβ ]]

    Errata entry 5 (notebooks/errata.md#e5): the lecture's "ᴷA_I = A_z(γ) A_y(β) A_x(α)" is
    the passive form; with the active matrices it reads ᴷA_I = (ᴵA_K)ᵀ = A_z(γ)ᵀ A_y(β)ᵀ A_x(α)ᵀ.

    Parameters
    ----------
    alpha, beta, gamma : array-like, broadcastable shapes (scalars allowed)
        α, β, γ in radians. Any real values are accepted; the principal ranges returned by
        :func:`cardan_xyz_from_matrix` are α, γ in (−π, π], β in [−π/2, π/2].

    Returns
    -------
    ndarray, shape broadcast(alpha, beta, gamma) + (3, 3)
        ᴵA_K.

    Raises
    ------
    ValueError
        If an angle is not numeric/finite (names it) or the shapes do not broadcast.
    """
    alpha, beta, gamma = (finite_array(alpha, "alpha"), finite_array(beta, "beta"),
                          finite_array(gamma, "gamma"))
    _broadcast_shape("matrix_from_cardan_xyz", alpha=alpha, beta=beta, gamma=gamma)
    return rot_x(alpha) @ rot_y(beta) @ rot_z(gamma)


def cardan_xyz_from_matrix(R, tol: float = 1e-9) -> np.ndarray:
    """Intrinsic Cardan X-Y-Z angles (α, β, γ) of ᴵA_K = A_x(α) A_y(β) A_z(γ).

    Read off ᴵA_K (see :func:`matrix_from_cardan_xyz`)::

        first row     (R11, R12, R13) = (cβ cγ, −cβ sγ, sβ)
        third column  (R13, R23, R33) = (sβ, −sα cβ, cα cβ)

        β = atan2(R13, √(R11² + R12²))  in [−π/2, π/2]
        α = atan2(−R23, R33)            in (−π, π]
        γ = atan2(−R12, R11)            in (−π, π]   (textbook form, see below)

    As for Z-X-Z, γ is taken from well-conditioned sums that keep their digits near the
    singularity::

        R21 + R32 = (1 + sβ) sin(α + γ),   R22 − R31 = (1 + sβ) cos(α + γ)   (used if sβ ≥ 0)
        R32 − R21 = (1 − sβ) sin(α − γ),   R22 + R31 = (1 − sβ) cos(α − γ)   (used if sβ < 0)

    Singularity (notebooks/errata.md#e5: β = ±π/2, where the first and third axes align): if
    cos β < ``tol`` only α + γ (β ≈ π/2) or α − γ (β ≈ −π/2) is determined. Rule: **γ = 0 and
    α takes the whole angle**, α = atan2(R32, R22) (with γ = 0, R = A_x(α) A_y(β), whose second
    column is (0, cα, sα)). One :class:`SingularityWarning` per call, counting the singular
    matrices. Exactly singular R are reproduced to rounding; for 0 < cos β < tol the error is
    below about 2·cos β.

    Parameters
    ----------
    R : array-like, shape (..., 3, 3)
        Rotation matrices ᴵA_K; must pass :func:`check_rotation_matrix` (default tolerance).
    tol : float
        Singularity threshold on cos β (dimensionless), default 1e-9.

    Returns
    -------
    ndarray, shape (..., 3)
        (α, β, γ) in radians, with α, γ in (−π, π] and β in [−π/2, π/2].

    Raises
    ------
    ValueError
        If ``R`` is not a (batch of) rotation matrices.

    Warns
    -----
    SingularityWarning
        If any matrix has cos β < tol.
    """
    R = check_rotation_matrix(R, "R", tol=_input_tol(R))
    tol = _tolerance(tol)
    R11, R12, R13 = R[..., 0, 0], R[..., 0, 1], R[..., 0, 2]
    R21, R22, R23 = R[..., 1, 0], R[..., 1, 1], R[..., 1, 2]
    R31, R32, R33 = R[..., 2, 0], R[..., 2, 1], R[..., 2, 2]

    cos_beta = np.hypot(R11, R12)
    beta = np.arctan2(R13, cos_beta)
    alpha = np.arctan2(-R23, R33)
    alpha_plus_gamma = np.arctan2(R21 + R32, R22 - R31)
    alpha_minus_gamma = np.arctan2(R32 - R21, R22 + R31)
    gamma = np.where(R13 >= 0, alpha_plus_gamma - alpha, alpha - alpha_minus_gamma)

    singular = cos_beta < tol
    alpha = np.where(singular, np.arctan2(R32, R22), alpha)
    gamma = np.where(singular, 0.0, gamma)
    _warn_singular(
        "cardan_xyz_from_matrix", singular, f"cos β < tol = {tol:g}, β ≈ ±π/2",
        "only α ± γ is determined there; returned γ = 0 and α carries the whole angle",
    )
    return np.stack([wrap_angle(alpha), beta, wrap_angle(gamma)], axis=-1)


# ---------------------------------------------------------------------------------------------
# angular velocity and angle rates (lecture: the 1/sin ϑ rate relation, notebooks/errata.md#e4)
# ---------------------------------------------------------------------------------------------


def euler_zxz_singularity_distance(angles) -> np.ndarray:
    """Closeness of Z-X-Z angles to their singularity: |sin ϑ|.

    0 at the singularity (ϑ = 0 or ϑ = π, notebooks/errata.md#e4), 1 farthest from it (ϑ = π/2).
    The rate
    map scales like 1 / |sin ϑ|.

    Parameters
    ----------
    angles : array-like, shape (..., 3)
        (ψ, ϑ, φ) in radians.

    Returns
    -------
    ndarray, shape (...)
        |sin ϑ|, dimensionless, in [0, 1].
    """
    angles = _vectors(angles, "angles")
    return np.abs(np.sin(angles[..., 1]))


def cardan_xyz_singularity_distance(angles) -> np.ndarray:
    """Closeness of Cardan X-Y-Z angles to their singularity: |cos β|.

    0 at the singularity (β = ±π/2, notebooks/errata.md#e5), 1 farthest from it (β = 0). The
    rate map
    scales like 1 / |cos β|.

    Parameters
    ----------
    angles : array-like, shape (..., 3)
        (α, β, γ) in radians.

    Returns
    -------
    ndarray, shape (...)
        |cos β|, dimensionless, in [0, 1].
    """
    angles = _vectors(angles, "angles")
    return np.abs(np.cos(angles[..., 1]))


def euler_zxz_rate_matrix(angles, tol: float = 1e-9) -> np.ndarray:
    """The lecture's Euler-rate matrix, as printed: rows ordered (φ̇, ϑ̇, ψ̇).

    [φ̇, ϑ̇, ψ̇]ᵀ = 1/sϑ · [[−sφ cϑ, −cφ cϑ, sϑ],
                         [ sϑ cφ, −sϑ sφ,  0],
                         [ sφ,     cφ,     0]] · [ω_x, ω_y, ω_z]ᵀ

    Errata entry 4 (notebooks/errata.md#e4): ω = (ω_x, ω_y, ω_z) is the angular velocity
    expressed in the **body frame K**,
    and the **rows are ordered (φ̇, ϑ̇, ψ̇)**, the reverse of the angle order (ψ, ϑ, φ).
    :func:`euler_zxz_rates` returns the rates in the angle order. The matrix is singular at
    sin ϑ = 0, i.e. at ϑ = 0 **and** ϑ = π.

    Parameters
    ----------
    angles : array-like, shape (..., 3)
        (ψ, ϑ, φ) in radians.
    tol : float
        Singularity threshold on |sin ϑ|, default 1e-9.

    Returns
    -------
    ndarray, shape (..., 3, 3)
        The matrix (units 1: rad/s of rate per rad/s of ω).

    Raises
    ------
    SingularityError
        If |sin ϑ| < tol (message names ϑ and its value).
    ValueError
        If ``angles`` is not finite or not of shape (..., 3).
    """
    return _euler_zxz_rate_matrix(_vectors(angles, "angles"), tol, "euler_zxz_rate_matrix")


def _euler_zxz_rate_matrix(angles: np.ndarray, tol, caller: str) -> np.ndarray:
    """The lecture's printed matrix (rows φ̇, ϑ̇, ψ̇); ``caller`` names the function in errors."""
    tol = _tolerance(tol)
    theta, phi = angles[..., 1], angles[..., 2]
    s_th, c_th = np.sin(theta), np.cos(theta)
    s_ph, c_ph = np.sin(phi), np.cos(phi)
    _require_regular(caller, "ϑ (theta)", "sin", theta, np.abs(s_th), tol)
    M = _matrix([
        [-s_ph * c_th, -c_ph * c_th, s_th],
        [s_th * c_ph, -s_th * s_ph, 0],
        [s_ph, c_ph, 0],
    ])
    return M / s_th[..., None, None]


def euler_zxz_rates(angles, omega_body, tol: float = 1e-9) -> np.ndarray:
    """Z-X-Z Euler-angle rates (ψ̇, ϑ̇, φ̇) from the body angular velocity ω_K.

    This is the lecture's relation (:func:`euler_zxz_rate_matrix`), whose rows are
    (φ̇, ϑ̇, ψ̇), reordered to the angle order (ψ̇, ϑ̇, φ̇) (notebooks/errata.md#e4)::

        ψ̇ = (sφ ω_x + cφ ω_y) / sϑ
        ϑ̇ =  cφ ω_x − sφ ω_y
        φ̇ = ω_z − cϑ (sφ ω_x + cφ ω_y) / sϑ

    Away from the singularity the rates grow like 1/sin ϑ (no clamping) while ω stays finite:
    what diverges is the Euler-angle rates (notebooks/errata.md#e10). Within ``tol`` of it
    (|sin ϑ| < tol, ϑ = 0 or ϑ = π) SingularityError is raised. Inverse:
    :func:`omega_from_euler_zxz_rates`.

    Parameters
    ----------
    angles : array-like, shape (..., 3)
        (ψ, ϑ, φ) in radians.
    omega_body : array-like, shape (..., 3)
        Angular velocity ω_K of K relative to I, expressed in K, in rad/s. Broadcasts with
        ``angles``.
    tol : float
        Singularity threshold on |sin ϑ|, default 1e-9.

    Returns
    -------
    ndarray, shape broadcast(...) + (3,)
        (ψ̇, ϑ̇, φ̇) in rad/s.

    Raises
    ------
    SingularityError
        If |sin ϑ| < tol, e.g. ``euler_zxz_rates: ϑ (theta) = 0.0 rad is singular
        (|sin ϑ| = 0 < tol = 1e-09): the first and third axes are aligned``.
    ValueError
        If an argument is not finite, not of shape (..., 3), or the shapes do not broadcast.
    """
    angles, omega = _vectors(angles, "angles"), _vectors(omega_body, "omega_body")
    _broadcast_shape("euler_zxz_rates", 1, angles=angles, omega_body=omega)
    M = _euler_zxz_rate_matrix(angles, tol, "euler_zxz_rates")  # rows (φ̇, ϑ̇, ψ̇)
    phi_dot, theta_dot, psi_dot = np.moveaxis((M @ omega[..., None])[..., 0], -1, 0)
    return np.stack([psi_dot, theta_dot, phi_dot], axis=-1)


def omega_from_euler_zxz_rates(angles, rates) -> np.ndarray:
    """Body angular velocity ω_K from Z-X-Z angles and rates (ψ̇, ϑ̇, φ̇); defined everywhere.

    For ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ), each rate turns about its own axis expressed in K::

        ω_K = ψ̇ (sϑ sφ, sϑ cφ, cϑ)     (I_z in K)
            + ϑ̇ (cφ, −sφ, 0)          (the intermediate x axis in K)
            + φ̇ (0, 0, 1)             (K_z)

    The inverse of :func:`euler_zxz_rates` (and of the lecture's rate relation).

    Parameters
    ----------
    angles : array-like, shape (..., 3)
        (ψ, ϑ, φ) in radians.
    rates : array-like, shape (..., 3)
        (ψ̇, ϑ̇, φ̇) in rad/s, in the angle order. Broadcasts with ``angles``.

    Returns
    -------
    ndarray, shape broadcast(...) + (3,)
        ω_K in rad/s, expressed in the body frame K.

    Raises
    ------
    ValueError
        If an argument is not finite, not of shape (..., 3), or the shapes do not broadcast.
    """
    angles, rates = _vectors(angles, "angles"), _vectors(rates, "rates")
    _broadcast_shape("omega_from_euler_zxz_rates", 1, angles=angles, rates=rates)
    theta, phi = angles[..., 1], angles[..., 2]
    s_th, c_th = np.sin(theta), np.cos(theta)
    s_ph, c_ph = np.sin(phi), np.cos(phi)
    # columns: ψ̇, ϑ̇, φ̇
    E = _matrix([
        [s_th * s_ph, c_ph, 0],
        [s_th * c_ph, -s_ph, 0],
        [c_th, 0, 1],
    ])
    return (E @ rates[..., None])[..., 0]


def cardan_xyz_rate_matrix(angles, tol: float = 1e-9) -> np.ndarray:
    """Cardan X-Y-Z rate matrix: [α̇, β̇, γ̇]ᵀ = M ω_K (not in the lecture; derived here).

    The lecture gives no Cardan rate map (notebooks/errata.md#e5). Derivation: for ᴵA_K = A_x(α)
    A_y(β) A_z(γ), ω_K = α̇ (cβcγ, −cβsγ, sβ) + β̇ (sγ, cγ, 0) + γ̇ (0, 0, 1) (see
    :func:`omega_from_cardan_xyz_rates`); inverting that 3×3 matrix gives::

        [α̇, β̇, γ̇]ᵀ = 1/cβ · [[ cγ,       −sγ,      0 ],
                             [ cβ sγ,     cβ cγ,    0 ],
                             [ −sβ cγ,    sβ sγ,    cβ]] · [ω_x, ω_y, ω_z]ᵀ

    Rows are in the angle order (α̇, β̇, γ̇). Singular at cos β = 0 (β = ±π/2).

    Parameters
    ----------
    angles : array-like, shape (..., 3)
        (α, β, γ) in radians.
    tol : float
        Singularity threshold on |cos β|, default 1e-9.

    Returns
    -------
    ndarray, shape (..., 3, 3)

    Raises
    ------
    SingularityError
        If |cos β| < tol (message names β and its value).
    ValueError
        If ``angles`` is not finite or not of shape (..., 3).
    """
    return _cardan_xyz_rate_matrix(_vectors(angles, "angles"), tol, "cardan_xyz_rate_matrix")


def _cardan_xyz_rate_matrix(angles: np.ndarray, tol, caller: str) -> np.ndarray:
    """The derived Cardan rate matrix (rows α̇, β̇, γ̇); ``caller`` names the function in errors."""
    tol = _tolerance(tol)
    beta, gamma = angles[..., 1], angles[..., 2]
    s_b, c_b = np.sin(beta), np.cos(beta)
    s_g, c_g = np.sin(gamma), np.cos(gamma)
    _require_regular(caller, "β (beta)", "cos", beta, np.abs(c_b), tol)
    M = _matrix([
        [c_g, -s_g, 0],
        [c_b * s_g, c_b * c_g, 0],
        [-s_b * c_g, s_b * s_g, c_b],
    ])
    return M / c_b[..., None, None]


def cardan_xyz_rates(angles, omega_body, tol: float = 1e-9) -> np.ndarray:
    """Cardan X-Y-Z angle rates (α̇, β̇, γ̇) from the body angular velocity ω_K.

    Derived here (the lecture gives none; see :func:`cardan_xyz_rate_matrix`)::

        α̇ = (cγ ω_x − sγ ω_y) / cβ
        β̇ =  sγ ω_x + cγ ω_y
        γ̇ = ω_z − sβ (cγ ω_x − sγ ω_y) / cβ

    The rates grow like 1/cos β towards β = ±π/2 (no clamping); within ``tol`` of it
    (|cos β| < tol) SingularityError is raised. Inverse: :func:`omega_from_cardan_xyz_rates`.

    Parameters
    ----------
    angles : array-like, shape (..., 3)
        (α, β, γ) in radians.
    omega_body : array-like, shape (..., 3)
        ω_K in rad/s, expressed in the body frame K. Broadcasts with ``angles``.
    tol : float
        Singularity threshold on |cos β|, default 1e-9.

    Returns
    -------
    ndarray, shape broadcast(...) + (3,)
        (α̇, β̇, γ̇) in rad/s.

    Raises
    ------
    SingularityError
        If |cos β| < tol, e.g. ``cardan_xyz_rates: β (beta) = 1.5707963267948966 rad is
        singular (|cos β| = 6.12e-17 < tol = 1e-09): the first and third axes are aligned``.
    ValueError
        If an argument is not finite, not of shape (..., 3), or the shapes do not broadcast.
    """
    angles, omega = _vectors(angles, "angles"), _vectors(omega_body, "omega_body")
    _broadcast_shape("cardan_xyz_rates", 1, angles=angles, omega_body=omega)
    M = _cardan_xyz_rate_matrix(angles, tol, "cardan_xyz_rates")
    return (M @ omega[..., None])[..., 0]


def omega_from_cardan_xyz_rates(angles, rates) -> np.ndarray:
    """Body angular velocity ω_K from Cardan X-Y-Z angles and rates (α̇, β̇, γ̇).

    For ᴵA_K = A_x(α) A_y(β) A_z(γ), each rate turns about its own axis expressed in K::

        ω_K = α̇ (cβ cγ, −cβ sγ, sβ)    (I_x in K)
            + β̇ (sγ, cγ, 0)           (the intermediate y axis in K)
            + γ̇ (0, 0, 1)             (K_z)

    Defined everywhere; the inverse of :func:`cardan_xyz_rates`.

    Parameters
    ----------
    angles : array-like, shape (..., 3)
        (α, β, γ) in radians.
    rates : array-like, shape (..., 3)
        (α̇, β̇, γ̇) in rad/s. Broadcasts with ``angles``.

    Returns
    -------
    ndarray, shape broadcast(...) + (3,)
        ω_K in rad/s, expressed in the body frame K.

    Raises
    ------
    ValueError
        If an argument is not finite, not of shape (..., 3), or the shapes do not broadcast.
    """
    angles, rates = _vectors(angles, "angles"), _vectors(rates, "rates")
    _broadcast_shape("omega_from_cardan_xyz_rates", 1, angles=angles, rates=rates)
    beta, gamma = angles[..., 1], angles[..., 2]
    s_b, c_b = np.sin(beta), np.cos(beta)
    s_g, c_g = np.sin(gamma), np.cos(gamma)
    # columns: α̇, β̇, γ̇
    E = _matrix([
        [c_b * c_g, s_g, 0],
        [-c_b * s_g, c_g, 0],
        [s_b, 0, 1],
    ])
    return (E @ rates[..., None])[..., 0]
