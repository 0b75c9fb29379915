"""lab.fonts: Hangul in figures from the font a dependency ships, no glyph drawn as a box.

Oracles: matplotlib's own missing-glyph messages while drawing (collected by
:func:`lab.fonts.draw_messages`), matplotlib's font manager, importlib.metadata's file list of
the font's distribution, and ``sys.modules`` of a fresh interpreter.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib
import matplotlib.pyplot as plt
import pytest

from lab import fonts
from lab.fonts import draw_messages, missing_glyphs


def _mixed_figure():
    """Plain Hangul with ϑ and −, Hangul with mathtext, pure mathtext, log ticks 10⁻³ … 10²."""
    fig, ax = plt.subplots(figsize=(4, 3))
    ax.semilogy([-1, 0, 1], [1e-3, 2e-2, 3e2], label=r"오일러 Z-X-Z: $|\sin\vartheta|$")
    ax.set_title("짐벌 잠금: ϑ → 0, ψ와 φ의 축이 일치, −1")
    ax.set_xlabel(r"$\vartheta$ (rad), $\dot\psi = -\omega_y$, ϑ − ψ")
    ax.set_ylabel(r"변화율 $|\dot\psi|$ (rad/s)")
    ax.legend()
    return fig


def test_use_korean_font_draws_hangul_greek_math_and_minus_without_a_missing_glyph():
    """Oracle: matplotlib's own missing-glyph messages while drawing (the text's warning, the
    mathtext logger's): none after use_korean_font() for a figure with Hangul, Greek ϑ ψ φ ω,
    minus signs, mathtext and log-axis ticks 10⁻¹ (\\mathdefault), plain and mixed; the same
    figure with matplotlib's default font alone misses the Hangul (so the check can fail)."""
    from matplotlib import font_manager

    saved = {k: matplotlib.rcParams[k] for k in ("font.family", "figure.hooks")}
    try:
        matplotlib.rcParams["font.family"] = ["DejaVu Sans"]
        without = draw_messages(_mixed_figure())
        assert missing_glyphs(without), without
        path = fonts.use_korean_font()
        assert fonts.use_korean_font() == path  # idempotent
        assert matplotlib.rcParams["font.family"] == ["NanumGothic", "DejaVu Sans"]
        assert matplotlib.rcParams["figure.hooks"].count(fonts.FIGURE_HOOK) == 1
        assert sum(f.name == "NanumGothic" and f.weight == 400
                   for f in font_manager.fontManager.ttflist) == 1
        found = font_manager.findfont(font_manager.FontProperties(family="NanumGothic"),
                                      fallback_to_default=False)
        assert Path(found).name == "NanumGothic.ttf"
        fig = _mixed_figure()
        warned = draw_messages(fig)
        assert not missing_glyphs(warned), warned
        # each text got the family it needs: Hangul ones NanumGothic first, others DejaVu first
        ax = fig.axes[0]
        assert list(ax.title.get_fontfamily()) == fonts.KOREAN_FAMILY
        assert list(ax.xaxis.label.get_fontfamily()) == fonts.LATIN_FAMILY
        assert list(ax.get_yticklabels()[0].get_fontfamily()) == fonts.LATIN_FAMILY
    finally:
        matplotlib.rcParams.update(saved)


def test_the_font_is_found_without_importing_koreanize_matplotlib():
    """Oracle: importlib.metadata's file list of the distribution, and sys.modules of a fresh
    interpreter (importing that package needs distutils, gone in Python 3.12)."""
    import importlib.metadata
    import subprocess
    import sys

    path = fonts.korean_font_path()
    files = {Path(f.locate()).resolve() for f in importlib.metadata.files("koreanize-matplotlib")}
    assert path.resolve() in files and path.name == "NanumGothic.ttf"
    code = ("import sys; from lab import fonts; fonts.use_korean_font(); "
            "print('koreanize_matplotlib' in sys.modules)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120, cwd=Path(__file__).parent)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "False"


def test_a_missing_font_is_a_clear_error(monkeypatch):
    import importlib.metadata
    import importlib.util

    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None)

    def no_dist(name):
        raise importlib.metadata.PackageNotFoundError(name)

    monkeypatch.setattr(importlib.metadata, "files", no_dist)
    with pytest.raises(RuntimeError, match=r"NanumGothic is missing.*pip install "
                                           r"koreanize-matplotlib"):
        fonts.korean_font_path()
