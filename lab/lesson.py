"""Small helpers that keep the lecture notebooks' code cells short (issue 18).

A notebook's teaching cell shows one idea in a few lines; what it would otherwise repeat (the
largest entry-wise error of two arrays, an angle brought back into one turn, a section's list
of checks printed and asserted, Korean names on a slider panel) lives here, named after what it
does, with its own tests (``tests/test_lesson.py``).

Floor 5 (presentation, beside ``lab.notebook``): numpy and :mod:`lab.locale` only; no mujoco,
no matplotlib, no ipywidgets import (a slider panel is duck-typed). What a student reads comes
from ``lab/locale`` (area ``lesson``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from lab.locale import say

__all__ = ["check_all", "label_sliders", "max_error", "wrap_angle"]


def max_error(a, b) -> float:
    """The largest entry-wise difference ``max |a − b|`` of two arrays (or scalars) of shapes
    that broadcast, e.g. a batch ``(N, 3, 3)`` against one ``(3, 3)``; NaN anywhere gives NaN
    (so a check ``< tol`` fails).

    >>> max_error([1.0, 2.0], [1.0, 2.5])
    0.5
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    try:
        shape = np.broadcast_shapes(a.shape, b.shape)
    except ValueError:
        raise ValueError(f"max_error: a has shape {a.shape} and b has shape {b.shape}; "
                         "expected shapes that broadcast") from None
    if math.prod(shape) == 0:
        raise ValueError(f"max_error: a {a.shape} and b {b.shape} have no entries to compare")
    diff = np.abs(a - b)
    return float("nan") if np.isnan(diff).any() else float(diff.max())


def wrap_angle(angle):
    """``angle`` (rad, scalar or array) brought into (−π, π] by adding whole turns: the angle
    difference two configurations really differ by (a joint at π and at −π is the same).

    >>> round(float(wrap_angle(3 * math.pi / 2)), 12) == round(-math.pi / 2, 12)
    True
    """
    from lab.rotations import wrap_angle as wrap

    wrapped = wrap(angle)
    return float(wrapped) if wrapped.ndim == 0 else wrapped


def check_all(checks: Mapping[str, float], tol: float = 1e-12) -> None:
    """A section's summary check: print each ``name: largest error`` (in the language in use)
    and raise ``AssertionError`` naming every check whose error is not below ``tol`` (NaN
    included), after printing them all."""
    if not checks:
        raise ValueError("check_all: checks is empty; expected at least one named error")
    if not tol > 0:
        raise ValueError(f"check_all: tol must be positive; got {tol!r}")
    failed = []
    for name, err in checks.items():
        err = float(err)
        print(say("lesson.check_line", err=f"{err:.1e}", name=name))
        if not err < tol:
            failed.append(name)
    if failed:
        raise AssertionError(say("lesson.check_failed", tol=f"{tol:g}", names=", ".join(failed)))


def label_sliders(panel, labels: Mapping[str, str]) -> None:
    """Give the sliders of a :func:`lab.notebook.render_slider` panel the names a student reads
    (``{"hinge_x": "x축 힌지 q_x"}``); the joints keep their model names. Every key must be a
    slider of the panel."""
    sliders = getattr(panel, "sliders", None)
    if not isinstance(sliders, Mapping):
        raise ValueError(f"label_sliders: panel must be what render_slider returns (with a "
                         f".sliders mapping); got {type(panel).__name__}")
    unknown = sorted(set(labels) - set(sliders))
    if unknown:
        raise ValueError(f"label_sliders: labels name {', '.join(map(repr, unknown))}; the "
                         f"panel's sliders are {', '.join(map(repr, sliders))}")
    for name, text in labels.items():
        sliders[name].description = str(text)
