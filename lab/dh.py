"""Denavit-Hartenberg link transforms and serial chains.

The lecture's convention is the **modified** (Craig) one. Row i of a DH table holds
(a_{i-1}, α_{i-1}, d_i, θ_i), joint i turns (or slides) about z_i, and the link transform is

    ⁱ⁻¹D_i = Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i)

           = [[cθ_i,           −sθ_i,           0,           a_{i-1}      ],
              [sθ_i cα_{i-1},   cθ_i cα_{i-1},  −sα_{i-1},   −sα_{i-1} d_i],
              [sθ_i sα_{i-1},   cθ_i sα_{i-1},   cα_{i-1},    cα_{i-1} d_i],
              [0,               0,               0,           1            ]].

The **standard** (Spong, Corke's ``RevoluteDH``) convention is available by one explicit
switch, ``Chain(..., convention="standard")``: row i holds (θ_i, d_i, a_i, α_i), joint i turns
about z_{i-1}, and ⁱ⁻¹D_i = Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i).

Errata entry 6 (notebooks/errata.md#e6): step 1 of the lecture's frame-assignment guide
("z_{i-1} is the axis of joint i") is the standard numbering; everything else in the lecture
(the parameter definitions, the link matrix above, the RRR table, "B_0 coincides with B_1 at
q_1 = 0") is the modified convention, where z_i is the axis of joint i. The lab follows the
modified one.

A chain multiplies its link transforms left to right, ⁰D_n = ⁰D_1 ¹D_2 … ⁿ⁻¹D_n; angles are in
radians and lengths in metres.
"""

from __future__ import annotations

import math
import numbers
import threading
from dataclasses import dataclass

import numpy as np

from lab._validate import broadcast, finite_array, output_buffer
from lab.transforms import check_transform

__all__ = [
    "CONVENTIONS",
    "JOINT_TYPES",
    "Chain",
    "DHRow",
    "modified_dh_transform",
    "standard_dh_transform",
]

CONVENTIONS = ("modified", "standard")
# Batches are processed in blocks of this many configurations, so that the scratch arrays of
# :meth:`Chain._frames_batch` stay in cache (measured best on this 2-core VM: 2048).
_BLOCK = 2048
JOINT_TYPES = ("revolute", "prismatic")


def modified_dh_transform(alpha_prev, a_prev, d, theta) -> np.ndarray:
    """ⁱ⁻¹D_i of the modified (lecture, Craig) convention; the lecture's link matrix.

    ⁱ⁻¹D_i = Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i). Arguments are angles in
    radians and lengths in metres, scalars or arrays that broadcast; the result has shape
    (..., 4, 4).
    """
    alpha_prev = finite_array(alpha_prev, "alpha_prev")
    a_prev = finite_array(a_prev, "a_prev")
    d = finite_array(d, "d")
    theta = finite_array(theta, "theta")
    alpha_prev, a_prev, d, theta = broadcast(alpha_prev=alpha_prev, a_prev=a_prev, d=d,
                                             theta=theta)
    ca, sa, ct, st = np.cos(alpha_prev), np.sin(alpha_prev), np.cos(theta), np.sin(theta)
    D = np.zeros((*theta.shape, 4, 4))
    D[..., 0, 0], D[..., 0, 1], D[..., 0, 3] = ct, -st, a_prev
    D[..., 1, 0], D[..., 1, 1], D[..., 1, 2], D[..., 1, 3] = st * ca, ct * ca, -sa, -sa * d
    D[..., 2, 0], D[..., 2, 1], D[..., 2, 2], D[..., 2, 3] = st * sa, ct * sa, ca, ca * d
    D[..., 3, 3] = 1.0
    return D


def standard_dh_transform(theta, d, a, alpha) -> np.ndarray:
    """ⁱ⁻¹D_i of the standard (Spong, Corke ``RevoluteDH``) convention.

    ⁱ⁻¹D_i = Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i)

           = [[cθ, −sθ cα,  sθ sα, a cθ],
              [sθ,  cθ cα, −cθ sα, a sθ],
              [0,   sα,     cα,    d   ],
              [0,   0,      0,     1   ]].

    Radians and metres; broadcasting arguments; result (..., 4, 4).
    """
    theta = finite_array(theta, "theta")
    d = finite_array(d, "d")
    a = finite_array(a, "a")
    alpha = finite_array(alpha, "alpha")
    theta, d, a, alpha = broadcast(theta=theta, d=d, a=a, alpha=alpha)
    ca, sa, ct, st = np.cos(alpha), np.sin(alpha), np.cos(theta), np.sin(theta)
    D = np.zeros((*theta.shape, 4, 4))
    D[..., 0, 0], D[..., 0, 1], D[..., 0, 2], D[..., 0, 3] = ct, -st * ca, st * sa, a * ct
    D[..., 1, 0], D[..., 1, 1], D[..., 1, 2], D[..., 1, 3] = st, ct * ca, -ct * sa, a * st
    D[..., 2, 1], D[..., 2, 2], D[..., 2, 3] = sa, ca, d
    D[..., 3, 3] = 1.0
    return D


@dataclass(frozen=True)
class DHRow:
    """One row of a DH table.

    In the modified (lecture) convention ``alpha`` and ``a`` are α_{i-1} and a_{i-1}; in the
    standard one they are α_i and a_i. ``theta`` and ``d`` are the fixed parts of θ_i and d_i:
    the joint variable q_i adds to θ_i for a ``"revolute"`` joint and to d_i for a
    ``"prismatic"`` one. ``qlim`` optionally bounds q_i (radians or metres).
    """

    alpha: float = 0.0
    a: float = 0.0
    d: float = 0.0
    theta: float = 0.0
    joint: str = "revolute"
    qlim: tuple[float, float] | None = None

    def __post_init__(self):
        for field in ("alpha", "a", "d", "theta"):
            value = getattr(self, field)
            if not isinstance(value, numbers.Real) or isinstance(value, bool):
                raise ValueError(f"DHRow {field} must be a number; got {value!r}")
            value = float(value)
            if not math.isfinite(value):
                raise ValueError(f"DHRow {field} must be finite; got {value}")
            object.__setattr__(self, field, value)
        if self.joint not in JOINT_TYPES:
            raise ValueError(
                f"DHRow joint must be one of {', '.join(map(repr, JOINT_TYPES))}; "
                f"got {self.joint!r}"
            )
        if self.qlim is not None:
            message = (f"DHRow qlim must be finite (lower, upper) with lower < upper; "
                       f"got {self.qlim!r}")
            if (not isinstance(self.qlim, tuple | list) or len(self.qlim) != 2
                    or not all(isinstance(v, numbers.Real) and not isinstance(v, bool)
                               for v in self.qlim)):
                raise ValueError(message)
            lo, hi = (float(v) for v in self.qlim)
            if not (math.isfinite(lo) and math.isfinite(hi) and lo < hi):
                raise ValueError(message)
            object.__setattr__(self, "qlim", (lo, hi))

    @property
    def revolute(self) -> bool:
        return self.joint == "revolute"


def format_angle(x: float) -> str:
    """An angle (rad) for a printed table: a multiple of π/12 as such, else radians."""
    k = x / (math.pi / 12)
    if abs(k - round(k)) < 1e-12:
        k = round(k)
        if k == 0:
            return "0"
        num, den = k, 12
        g = math.gcd(abs(num), den)
        num, den = num // g, den // g
        head = "-" if num < 0 else ""
        num = abs(num)
        top = "π" if num == 1 else f"{num}π"
        return f"{head}{top}" if den == 1 else f"{head}{top}/{den}"
    return f"{x:.6g}"


def format_length(x: float) -> str:
    """A length (m) for a printed table."""
    return "0" if x == 0 else f"{x:.6g}"


class Chain:
    """A serial chain given by its DH table: frames ⁰D_0 … ⁰D_n and forward kinematics.

    ``Chain(rows, convention="modified", base=None, tool=None)``

    - ``rows``: a sequence of :class:`DHRow` (at least one), one per joint;
    - ``convention``: ``"modified"`` (the lecture's, Craig) or ``"standard"`` (Spong);
    - ``base``: the fixed pose ᵂD_0 of B_0 in the world (the simulator's) frame, default I;
    - ``tool``: the fixed pose ⁿD_T of a tool frame in B_n (for the lecture's RRR, the point P
      at ³r_3P = (l_3, 0, 0)), default none;
    - ``tool_name``: the name of that tool frame (the MuJoCo site that matches it).

    Frames are named ``B0`` … ``Bn`` (:attr:`frame_names`). :meth:`frames` returns every frame
    in the world frame, ᵂD_i = ᵂD_0 ⁰D_1 ¹D_2 … ⁱ⁻¹D_i; with the default base the world is B_0,
    so these are the lecture's ⁰D_i. :meth:`fk` returns ᵂD_n ⁿD_T.

    ``q`` is one configuration, shape (n,), or a batch, shape (..., n): radians for revolute
    joints, metres for prismatic ones. The batch path is vectorized over the batch and writes
    into a preallocated ``out`` when given; a single configuration takes a scalar fast path.
    """

    def __init__(self, rows, convention: str = "modified", base=None, tool=None,
                 tool_name: str = "tool"):
        if convention not in CONVENTIONS:
            raise ValueError(
                f"convention must be one of {', '.join(map(repr, CONVENTIONS))}; "
                f"got {convention!r}"
            )
        try:
            rows = tuple(rows)
        except TypeError:
            raise ValueError(f"rows must be a sequence of DHRow; got {rows!r}") from None
        if not rows:
            raise ValueError("rows is empty: a chain needs at least one DHRow")
        for i, row in enumerate(rows):
            if not isinstance(row, DHRow):
                raise ValueError(f"rows[{i}] must be a DHRow; got {type(row).__name__}")
        self._rows = rows
        self._convention = convention
        self._base = None if base is None else _rigid(base, "base")
        self._tool = None if tool is None else _rigid(tool, "tool")
        self.tool_name = str(tool_name)
        n = len(rows)
        self._revolute = np.array([r.revolute for r in rows])
        self._theta0 = np.array([r.theta for r in rows])
        self._d0 = np.array([r.d for r in rows])
        self._a = np.array([r.a for r in rows])
        self._alpha = np.array([r.alpha for r in rows])
        self._ca, self._sa = np.cos(self._alpha), np.sin(self._alpha)
        # The same constants as Python floats, for the single-configuration path.
        self._consts = [
            (r.revolute, r.theta, r.d, r.a, math.cos(r.alpha), math.sin(r.alpha)) for r in rows
        ]
        base = np.eye(4) if self._base is None else self._base
        self._base_flat = [float(v) for v in base.ravel()]
        self._tool_flat = None if self._tool is None else [float(v) for v in self._tool.ravel()]
        self._local = threading.local()  # scratch buffers, one set per thread
        self.n = n

    # ------------------------------------------------------------------ description
    @property
    def rows(self) -> tuple[DHRow, ...]:
        return self._rows

    @property
    def convention(self) -> str:
        return self._convention

    @property
    def base(self) -> np.ndarray | None:
        return self._base

    @property
    def tool(self) -> np.ndarray | None:
        return self._tool

    @property
    def frame_names(self) -> list[str]:
        """``["B0", "B1", …, "Bn"]``, the names of the frames :meth:`frames` returns."""
        return [f"B{i}" for i in range(self.n + 1)]

    @property
    def joint_types(self) -> tuple[str, ...]:
        return tuple(r.joint for r in self._rows)

    def __len__(self) -> int:
        return self.n

    def __repr__(self) -> str:
        return f"Chain({list(self._rows)!r}, convention={self._convention!r})"

    def table(self) -> str:
        """The DH table printed the way the lecture prints it (joint variables as q_i)."""
        if self._convention == "modified":
            head = ("i", "α_{i-1}", "a_{i-1}", "d_i", "θ_i")
        else:
            head = ("i", "θ_i", "d_i", "a_i", "α_i")
        lines = []
        for i, r in enumerate(self._rows, start=1):
            theta = format_angle(r.theta)
            d = format_length(r.d)
            if r.revolute:
                theta = f"q{i}" if theta == "0" else f"q{i} + {theta}"
            else:
                d = f"q{i}" if d == "0" else f"q{i} + {d}"
            if self._convention == "modified":
                lines.append((str(i), format_angle(r.alpha), format_length(r.a), d, theta))
            else:
                lines.append((str(i), theta, d, format_length(r.a), format_angle(r.alpha)))
        widths = [max(len(x[k]) for x in [head, *lines]) for k in range(5)]
        fmt = "  ".join(f"{{:<{w}}}" for w in widths)
        return "\n".join(fmt.format(*x).rstrip() for x in [head, *lines])

    # ------------------------------------------------------------------ conventions
    def to_modified(self, allow_fixed: bool = True) -> Chain:
        """The same robot in the modified (lecture) convention: the same :meth:`fk` for every q.

        Regrouping the standard product Π Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i) (and
        using that Trans_x and Rot_x commute) gives modified rows (α_{i-1}, a_{i-1}, d_i, θ_i)
        with α_0 = a_0 = 0, and a leftover Trans_x(a_n) Rot_x(α_n) that becomes part of the tool.
        The modified frame B_i is the standard B_{i-1} moved along joint i's axis:
        B_i^mod = B_{i-1}^std Rot_z(θ_i) Trans_z(d_i) = B_i^std (Trans_x(a_i) Rot_x(α_i))⁻¹.

        With ``allow_fixed=False`` a table whose last row has a_n ≠ 0 or α_n ≠ 0 (which needs
        that tool transform) raises ``ValueError`` instead.
        """
        if self._convention == "modified":
            return self._with(self._rows, "modified", self._base, self._tool)
        rows = [
            DHRow(alpha=prev.alpha if prev else 0.0, a=prev.a if prev else 0.0, d=r.d,
                  theta=r.theta, joint=r.joint, qlim=r.qlim)
            for prev, r in zip((None, *self._rows[:-1]), self._rows, strict=True)
        ]
        last = self._rows[-1]
        tool = self._tool
        if last.a != 0.0 or last.alpha != 0.0:
            if not allow_fixed:
                raise ValueError(
                    f"this standard table needs a tool transform in the modified convention: "
                    f"its last row has a_n = {last.a:g}, α_n = {last.alpha:g}, and "
                    f"Trans_x(a_n) Rot_x(α_n) has no modified row; use allow_fixed=True"
                )
            tail = modified_dh_transform(last.alpha, last.a, 0.0, 0.0)
            tool = tail if tool is None else tail @ tool
        return self._with(rows, "modified", self._base, tool)

    def to_standard(self, allow_fixed: bool = True) -> Chain:
        """The same robot in the standard (Spong) convention: the same :meth:`fk` for every q.

        The modified product Π Rot_x(α_{i-1}) Trans_x(a_{i-1}) Rot_z(θ_i) Trans_z(d_i) regroups
        into standard rows (θ_i, d_i, a_i, α_i) taking a_i, α_i from modified row i+1 (a_n =
        α_n = 0), with the leading Rot_x(α_0) Trans_x(a_0) moved into the base. The standard
        frame B_i (i ≥ 1) is the modified B_{i+1} at q_{i+1} = −θ_{i+1}, d_{i+1} = 0, i.e.
        B_i^std = B_i^mod Trans_x(a_i) Rot_x(α_i) (with the modified row i+1's a_i, α_i), and
        B_n^std = B_n^mod.

        With ``allow_fixed=False`` a table whose first row has α_0 ≠ 0 or a_0 ≠ 0 (which needs
        that base transform) raises ``ValueError`` instead.
        """
        if self._convention == "standard":
            return self._with(self._rows, "standard", self._base, self._tool)
        rows = [
            DHRow(theta=r.theta, d=r.d, a=nxt.a if nxt else 0.0,
                  alpha=nxt.alpha if nxt else 0.0, joint=r.joint, qlim=r.qlim)
            for r, nxt in zip(self._rows, (*self._rows[1:], None), strict=True)
        ]
        first = self._rows[0]
        base = self._base
        if first.a != 0.0 or first.alpha != 0.0:
            if not allow_fixed:
                raise ValueError(
                    f"this modified table needs a base transform in the standard convention: "
                    f"its first row has a_0 = {first.a:g}, α_0 = {first.alpha:g}, and "
                    f"Rot_x(α_0) Trans_x(a_0) has no standard row; use allow_fixed=True"
                )
            head = modified_dh_transform(first.alpha, first.a, 0.0, 0.0)
            base = head if base is None else base @ head
        return self._with(rows, "standard", base, self._tool)

    def _with(self, rows, convention, base, tool) -> Chain:
        return Chain(rows, convention=convention, base=base, tool=tool, tool_name=self.tool_name)

    # ------------------------------------------------------------------ kinematics
    def check_q(self, q) -> np.ndarray:
        """Validate ``q`` (finite, shape (n,) or (..., n)) and return it as float64."""
        q = finite_array(q, "q")
        if q.ndim == 0:
            raise ValueError(
                f"q must have shape ({self.n},) or (N, {self.n}); got a scalar"
            )
        if q.shape[-1] != self.n:
            if q.ndim == 1:
                raise ValueError(
                    f"q has {q.shape[0]} values; this chain has {self.n} joints"
                )
            raise ValueError(
                f"q has shape {q.shape}; expected (..., {self.n}) for this chain's "
                f"{self.n} joints"
            )
        return q

    def link_transforms(self, q) -> np.ndarray:
        """Every link transform ⁱ⁻¹D_i(q_i), shape (..., n, 4, 4), by the lecture's formula."""
        q = self.check_q(q)
        theta = self._theta0 + np.where(self._revolute, q, 0.0)
        d = self._d0 + np.where(self._revolute, 0.0, q)
        alpha = self._alpha
        if self._convention == "modified":
            return modified_dh_transform(alpha, self._a, d, theta)
        return standard_dh_transform(theta, d, self._a, alpha)

    def _single(self, q) -> list[float] | None:
        """One finite configuration of n values as Python floats, or None (take the slow path).

        A cheap test for the common case, so that one configuration costs microseconds; anything
        unusual (a batch, bad values, odd types) goes through :meth:`check_q` and its messages.
        """
        if type(q) is np.ndarray:
            if q.shape != (self.n,) or q.dtype.kind not in "fiu":
                return None
            values = q.tolist()
        elif type(q) in (list, tuple) and len(q) == self.n:
            try:
                values = [float(v) for v in q]
            except (TypeError, ValueError):
                return None
        else:
            return None
        return values if all(map(math.isfinite, values)) else None

    def _split(self, q) -> tuple[list[float] | None, np.ndarray | None]:
        """(the values, None) for one configuration, (None, q validated) for a batch."""
        values = self._single(q)
        if values is not None:
            return values, None
        q = self.check_q(q)
        return (q.tolist(), None) if q.ndim == 1 else (None, q)

    @staticmethod
    def _emit(flat: list[float], shape: tuple[int, ...], out) -> np.ndarray:
        """One configuration's flat result as an array of ``shape`` (into ``out`` if given)."""
        if out is None:
            return np.array(flat).reshape(shape)
        output_buffer(out, shape).reshape(-1)[:] = flat
        return out

    def frames(self, q, out: np.ndarray | None = None) -> np.ndarray:
        """Every DH frame ᵂD_0 … ᵂD_n at ``q``: shape (n+1, 4, 4), or (..., n+1, 4, 4).

        ᵂD_0 is the base and ᵂD_i = ᵂD_{i-1} ⁱ⁻¹D_i(q_i). ``out``, if given, must be a
        C-contiguous float64 array of exactly that shape; it is filled and returned.
        """
        values, q = self._split(q)
        if values is not None:
            return self._emit(self._frames_flat(values), (self.n + 1, 4, 4), out)
        shape = (*q.shape[:-1], self.n + 1, 4, 4)
        out = np.empty(shape) if out is None else output_buffer(out, shape)
        qb, target = q.reshape(-1, self.n), out.reshape(-1, self.n + 1, 4, 4)
        for i in range(0, qb.shape[0], _BLOCK):
            self._frames_batch(qb[i:i + _BLOCK], target[i:i + _BLOCK])
        return out

    def fk(self, q, out: np.ndarray | None = None) -> np.ndarray:
        """Forward kinematics ᵂD_n ⁿD_T (the tool pose; ᵂD_n without a tool).

        Shape (4, 4) for one configuration, (..., 4, 4) for a batch; ``out`` as in
        :meth:`frames`.
        """
        values, q = self._split(q)
        if values is not None:
            flat = self._frames_flat(values)[-16:]
            if self._tool is not None:
                flat = _matmul_flat(flat, self._tool_flat)
            return self._emit(flat, (4, 4), out)
        shape = (*q.shape[:-1], 4, 4)
        out = np.empty(shape) if out is None else output_buffer(out, shape)
        qb, target = q.reshape(-1, self.n), out.reshape(-1, 4, 4)
        for i in range(0, qb.shape[0], _BLOCK):
            last = self._frames_batch(qb[i:i + _BLOCK], None).transpose(2, 1, 0)
            if self._tool is None:
                target[i:i + _BLOCK] = last
            else:
                np.matmul(last, self._tool, out=target[i:i + _BLOCK])
        return out

    # ------------------------------------------------------------------ one configuration
    def _frames_flat(self, q: list[float]) -> list[float]:
        """All frames for one configuration as a flat row-major list of (n+1)·16 floats.

        Plain Python floats: for a handful of 4×4 products this beats numpy's per-call cost.
        The columns x, y, z of each frame's rotation and its origin p are updated exactly as in
        :meth:`_frames_batch` (see there for the formulas).
        """
        x0, y0, z0, p0, x1, y1, z1, p1, x2, y2, z2, p2 = self._base_flat[:12]
        flat = list(self._base_flat)
        cos, sin = math.cos, math.sin
        modified = self._convention == "modified"
        for (revolute, theta, d, a, ca, sa), qi in zip(self._consts, q, strict=True):
            if revolute:
                theta += qi
            else:
                d += qi
            ct, st = cos(theta), sin(theta)
            if modified:
                v0, v1, v2 = ca * y0 + sa * z0, ca * y1 + sa * z1, ca * y2 + sa * z2
                z0, z1, z2 = ca * z0 - sa * y0, ca * z1 - sa * y1, ca * z2 - sa * y2
                p0, p1, p2 = p0 + a * x0 + d * z0, p1 + a * x1 + d * z1, p2 + a * x2 + d * z2
                x0, x1, x2, y0, y1, y2 = (
                    ct * x0 + st * v0, ct * x1 + st * v1, ct * x2 + st * v2,
                    ct * v0 - st * x0, ct * v1 - st * x1, ct * v2 - st * x2,
                )
            else:
                u0, u1, u2 = ct * x0 + st * y0, ct * x1 + st * y1, ct * x2 + st * y2
                v0, v1, v2 = ct * y0 - st * x0, ct * y1 - st * x1, ct * y2 - st * x2
                p0, p1, p2 = p0 + d * z0 + a * u0, p1 + d * z1 + a * u1, p2 + d * z2 + a * u2
                x0, x1, x2 = u0, u1, u2
                y0, y1, y2, z0, z1, z2 = (
                    ca * v0 + sa * z0, ca * v1 + sa * z1, ca * v2 + sa * z2,
                    ca * z0 - sa * v0, ca * z1 - sa * v1, ca * z2 - sa * v2,
                )
            flat += (x0, y0, z0, p0, x1, y1, z1, p1, x2, y2, z2, p2, 0.0, 0.0, 0.0, 1.0)
        return flat

    # ------------------------------------------------------------------ a batch
    def _buffer(self, key: str, shape: tuple[int, ...], N: int) -> np.ndarray:
        """A scratch array ``shape + (N,)``, kept between calls as a view of one block-sized
        allocation (this VM re-faults freed memory slowly)."""
        workspace = self._local.__dict__
        buf = workspace.get(key)
        if buf is None or buf.shape[:-1] != shape or buf.shape[-1] < N:
            buf = np.empty((*shape, max(N, _BLOCK)))
            workspace[key] = buf
        return buf[..., :N]

    def _frames_batch(self, q: np.ndarray, out: np.ndarray | None) -> np.ndarray:
        """Fill ``out`` (N, n+1, 4, 4) with the frames at ``q`` (N, n), vectorized over N.

        The work is done column by column in a structure-of-arrays scratch ``S`` of shape
        (4 columns, 4 rows, N), so that every ufunc runs over contiguous memory; each frame is
        then copied once into ``out`` (skipped when ``out`` is None, for :meth:`fk`). Callers
        pass blocks of at most ``_BLOCK`` configurations, so that ``S`` stays in cache. With the
        rotation's columns x, y, z and the origin p of the previous frame, link i gives:

        - modified: R' = R Rot_x(α) Rot_z(θ), so with v = cα y + sα z and z' = cα z − sα y:
          x' = cθ x + sθ v,  y' = cθ v − sθ x,  p' = p + a x + d z';
        - standard: R' = R Rot_z(θ) Rot_x(α), so with x' = cθ x + sθ y and v = cθ y − sθ x:
          y' = cα v + sα z,  z' = cα z − sα v,  p' = p + d z + a x'.

        Returns the last frame's scratch (4, 4, N): column j, row r at [j, r].
        """
        N, n = q.shape
        angle = self._buffer("angle", (n,), N)
        cos, sin = self._buffer("cos", (n,), N), self._buffer("sin", (n,), N)
        tmp, v = self._buffer("tmp", (3,), N), self._buffer("v", (3,), N)
        S = self._buffer("frames", (2, 4, 4), N)
        np.add(q.T, self._theta0[:, None], out=angle)
        angle[~self._revolute] = self._theta0[~self._revolute, None]
        np.cos(angle, out=cos)
        np.sin(angle, out=sin)
        offsets = None
        if not self._revolute.all():
            offsets = self._buffer("offset", (n,), N)
            np.add(q.T, self._d0[:, None], out=offsets)
            offsets[self._revolute] = self._d0[self._revolute, None]

        base = np.eye(4) if self._base is None else self._base
        S[0] = base.T[:, :, None]
        S[:, :, 3, :] = ((0.0,), (0.0,), (0.0,), (1.0,))   # bottom rows [0 0 0 1]
        if out is not None:
            out[:, 0] = base
        modified = self._convention == "modified"
        for k in range(n):
            (x, y, z, p), (x1, y1, z1, p1) = S[k % 2, :, :3], S[(k + 1) % 2, :, :3]
            c, s = cos[k], sin[k]
            ca, sa, a = self._ca[k], self._sa[k], self._a[k]
            d = self._d0[k] if offsets is None else offsets[k]
            if modified:
                _mix(y, ca, z, sa, out=v, tmp=tmp)       # v  = cα y + sα z
                _mix(z, ca, y, -sa, out=z1, tmp=tmp)     # z' = cα z − sα y
                _mix(p, 1.0, z1, d, out=p1, tmp=tmp)     # p' = p + d z' (+ a x below)
                if a != 0.0:
                    np.multiply(x, a, out=tmp)
                    np.add(p1, tmp, out=p1)
                np.multiply(x, c, out=x1)                # x' = cθ x + sθ v
                np.multiply(v, s, out=tmp)
                np.add(x1, tmp, out=x1)
                np.multiply(v, c, out=y1)                # y' = cθ v − sθ x
                np.multiply(x, s, out=tmp)
                np.subtract(y1, tmp, out=y1)
            else:
                np.multiply(x, c, out=x1)                # x' = cθ x + sθ y
                np.multiply(y, s, out=tmp)
                np.add(x1, tmp, out=x1)
                np.multiply(y, c, out=v)                 # v  = cθ y − sθ x
                np.multiply(x, s, out=tmp)
                np.subtract(v, tmp, out=v)
                _mix(v, ca, z, sa, out=y1, tmp=tmp)      # y' = cα v + sα z
                _mix(z, ca, v, -sa, out=z1, tmp=tmp)     # z' = cα z − sα v
                _mix(p, 1.0, z, d, out=p1, tmp=tmp)      # p' = p + d z + a x'
                if a != 0.0:
                    np.multiply(x1, a, out=tmp)
                    np.add(p1, tmp, out=p1)
            if out is not None:
                out[:, k + 1] = S[(k + 1) % 2].transpose(2, 1, 0)
        return S[n % 2]


def _rigid(D, name: str) -> np.ndarray:
    """A validated, read-only copy of a fixed transform with its bottom row exactly [0 0 0 1]."""
    D = check_transform(D, name).copy()
    if D.shape != (4, 4):
        raise ValueError(f"{name} must be one 4×4 transform; got shape {D.shape}")
    D[3] = (0.0, 0.0, 0.0, 1.0)
    D.flags.writeable = False
    return D


def _mix(u, cu, v, cv, out, tmp) -> None:
    """out = cu u + cv v for (3, N) columns; skips a zero scalar ``cv`` (α = 0, d = 0)."""
    if cu == 1.0:
        out[...] = u
    else:
        np.multiply(u, cu, out=out)
    if np.ndim(cv) == 0 and cv == 0.0:
        return
    np.multiply(v, cv, out=tmp)
    np.add(out, tmp, out=out)


def _matmul_flat(a: list[float], b: list[float]) -> list[float]:
    """The product of two 4×4 matrices given as flat row-major lists of 16 floats."""
    return [
        sum(a[4 * i + k] * b[4 * k + j] for k in range(4)) for i in range(4) for j in range(4)
    ]

