"""Homogeneous transforms: rotation and translation in one 4×4 matrix.

Notation (the lecture's, binding): ʲD_i is the transform "from i to j",

    ʲD_i = [[ʲA_i, ʲr_ji],
            [0 0 0,   1  ]]

where ʲA_i (3×3) maps coordinates in frame i to coordinates in frame j and ʲr_ji (3×1) is the
origin of frame i expressed in frame j. A point P then maps as

    ʲr_jP = ʲr_ji + ʲA_i ⁱr_iP,   or in homogeneous coordinates   ʲZ_P = ʲD_i ⁱZ_P,

with ⁱZ_P = (ⁱr_iP, 1). Transforms chain left to right, so monogram names cancel like the math:
``D_02 = D_01 @ D_12``.

Errata entry 7 (notebooks/errata.md#e7): the lecture's display of ʲD_i is garbled; its bottom row is
[0 0 0 1] (the text shows "[0 1 0]" and "a_{122}" debris), and "[0, 1] (1x4)" means that row.

Every function is batched: leading dimensions broadcast, the last two are (4, 4) (or (3, 3) and
(3,) for the parts). Units are those of the inputs (the lab uses metres).
"""

from __future__ import annotations

import numpy as np

from lab._validate import finite_array, lead_shape, output_buffer, trailing_shape
from lab.rotations import check_rotation_matrix

__all__ = [
    "check_transform",
    "compose",
    "homogeneous",
    "invert",
    "rotation_of",
    "transform_points",
    "translation",
    "translation_of",
]


def homogeneous(A_ji, r_ji) -> np.ndarray:
    """Build ʲD_i from its rotation ʲA_i (..., 3, 3) and the origin ʲr_ji (..., 3).

    The two leading shapes broadcast; the result has shape (..., 4, 4) with bottom row
    [0, 0, 0, 1]. ``A_ji`` is not checked for orthonormality here (use
    :func:`lab.rotations.check_rotation_matrix` for that); it must be finite.
    """
    A = trailing_shape(finite_array(A_ji, "A_ji"), (3, 3), "A_ji")
    r = trailing_shape(finite_array(r_ji, "r_ji"), (3,), "r_ji")
    lead = lead_shape(A_ji=A.shape[:-2], r_ji=r.shape[:-1])
    D = np.zeros((*lead, 4, 4))
    D[..., :3, :3] = A
    D[..., :3, 3] = r
    D[..., 3, 3] = 1.0
    return D


def translation(r) -> np.ndarray:
    """The pure translation Trans(r): identity rotation, origin ``r`` (..., 3) → (..., 4, 4)."""
    r = trailing_shape(finite_array(r, "r"), (3,), "r")
    D = np.zeros((*r.shape[:-1], 4, 4))
    D[..., [0, 1, 2, 3], [0, 1, 2, 3]] = 1.0
    D[..., :3, 3] = r
    return D


def check_transform(D, name: str = "D", tol: float = 1e-9) -> np.ndarray:
    """Validate a homogeneous transform (..., 4, 4) and return it as a float64 array.

    Checks the shape, finiteness, the bottom row [0 0 0 1] and that the rotation block is a
    rotation (orthonormal, det +1) to ``tol``. Raises ``ValueError`` naming ``name``.
    """
    D = trailing_shape(finite_array(D, name), (4, 4), name)
    rows = D[..., 3, :].reshape(-1, 4)
    deviation = np.max(np.abs(rows - (0.0, 0.0, 0.0, 1.0)), axis=1)
    if deviation.size and deviation.max() > tol:
        raise ValueError(
            f"{name} is not a homogeneous transform: its bottom row must be [0 0 0 1]; "
            f"got {rows[int(np.argmax(deviation))].tolist()}"
        )
    check_rotation_matrix(D[..., :3, :3], name=f"the rotation block of {name}", tol=tol)
    return D


def rotation_of(D_ji) -> np.ndarray:
    """ʲA_i, the rotation block of ʲD_i (a view, shape (..., 3, 3))."""
    return np.asarray(D_ji)[..., :3, :3]


def translation_of(D_ji) -> np.ndarray:
    """ʲr_ji, the origin of frame i in frame j (a view, shape (..., 3))."""
    return np.asarray(D_ji)[..., :3, 3]


def invert(D_ji, out: np.ndarray | None = None) -> np.ndarray:
    """ⁱD_j = (ʲD_i)⁻¹ by the transpose, never a general matrix inverse.

    Because ʲA_i is orthonormal (A⁻¹ = Aᵀ, the lecture's key property):

        ⁱD_j = [[ʲA_iᵀ, −ʲA_iᵀ ʲr_ji],
                [0 0 0,      1      ]]

    ``D_ji`` has shape (..., 4, 4); its rotation block is trusted to be a rotation (validate
    with :func:`check_transform` if it comes from outside). ``out`` may be a preallocated
    (..., 4, 4) float64 array that does not alias ``D_ji``.
    """
    D = trailing_shape(finite_array(D_ji, "D_ji"), (4, 4), "D_ji")
    if out is None:
        out = np.empty(D.shape)
    else:
        output_buffer(out, D.shape)
        if np.shares_memory(out, D):
            raise ValueError("out must not share memory with D_ji (the inverse needs D_ji intact)")
    A_T = np.swapaxes(D[..., :3, :3], -1, -2)
    out[..., :3, :3] = A_T
    out[..., :3, 3] = -np.einsum("...ij,...j->...i", A_T, D[..., :3, 3])
    out[..., 3, :3] = 0.0
    out[..., 3, 3] = 1.0
    return out


def compose(*transforms) -> np.ndarray:
    """ᵃD_z = ᵃD_b ᵇD_c … ʸD_z: multiply transforms left to right (batched, broadcasting)."""
    if not transforms:
        raise ValueError("compose needs at least one transform; got none")
    result = trailing_shape(finite_array(transforms[0], "transforms[0]"), (4, 4), "transforms[0]")
    for k, D in enumerate(transforms[1:], start=1):
        D = trailing_shape(finite_array(D, f"transforms[{k}]"), (4, 4), f"transforms[{k}]")
        lead_shape(**{"the product so far": result.shape[:-2], f"transforms[{k}]": D.shape[:-2]})
        result = result @ D
    return result


def transform_points(D_ji, r_iP) -> np.ndarray:
    """ʲr_jP = ʲr_ji + ʲA_i ⁱr_iP, the lecture's point formula (ʲZ_P = ʲD_i ⁱZ_P).

    ``D_ji`` has shape (..., 4, 4) and ``r_iP`` (..., 3) (points in frame i, one or many); the
    leading shapes broadcast and the result is (..., 3), in frame j.
    """
    D = trailing_shape(finite_array(D_ji, "D_ji"), (4, 4), "D_ji")
    r = trailing_shape(finite_array(r_iP, "r_iP"), (3,), "r_iP")
    lead_shape(D_ji=D.shape[:-2], r_iP=r.shape[:-1])
    return D[..., :3, 3] + np.einsum("...ij,...j->...i", D[..., :3, :3], r)
