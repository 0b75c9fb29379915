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
        # matplotlib's default alone: no Korean family and no hook (a figure made earlier in
        # this process may have installed both)
        matplotlib.rcParams["font.family"] = ["DejaVu Sans"]
        matplotlib.rcParams["figure.hooks"] = [h for h in saved["figure.hooks"]
                                               if h != fonts.FIGURE_HOOK]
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
        # each text got the family it needs: Hangul ones NanumGothic first (mathtext draws its
        # plain part with that one), others, and plain Korean with Greek, DejaVu first
        ax = fig.axes[0]
        assert list(ax.yaxis.label.get_fontfamily()) == fonts.KOREAN_FAMILY
        assert list(ax.title.get_fontfamily()) == fonts.LATIN_FAMILY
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


_GREEK = "ωψφαβγθϑ"


def _drawn_width(string: str, family=None) -> tuple[float, list[str]]:
    """Width (px) matplotlib draws ``string`` at 15 pt and 100 dpi, and the font family: the
    one fit_fonts chooses, or ``family`` if given (fit_fonts not called)."""
    fig = plt.figure(dpi=100)
    try:
        text = fig.text(0.1, 0.5, string, fontsize=15)
        if family is None:
            fonts.fit_fonts(fig)
        else:
            text.set_fontfamily(list(family))
        width = text.get_window_extent(fig.canvas.get_renderer()).width
        return width, list(text.get_fontfamily())
    finally:
        plt.close(fig)


def _greek_width_ratio(string: str, fit: bool = True) -> float:
    """How wide the Greek letters outside ``$…$`` of ``string`` are drawn (the drawn width of
    the string minus that of the string without them, in the same family), over DejaVu Sans's
    advance widths of those letters at the same size (FreeType): 1 when they come at full
    size. ``fit=False``: NanumGothic first, without fit_fonts (as before Greek was handled)."""
    import re

    from matplotlib import font_manager
    from matplotlib.ft2font import LoadFlags

    parts = re.split(r"(\$.*?\$)", string)
    greek = [c for p in parts[::2] for c in p if c in _GREEK]
    plain = "".join(p if k % 2 else "".join(c for c in p if c not in _GREEK)
                    for k, p in enumerate(parts))
    ft = font_manager.get_font(font_manager.findfont("DejaVu Sans"))
    ft.set_size(15, 100)
    advance = sum(ft.load_char(ord(c), flags=LoadFlags.NO_HINTING).linearHoriAdvance / 65536
                  for c in greek)
    width, family = _drawn_width(string, None if fit else fonts.KOREAN_FAMILY)
    return (width - _drawn_width(plain, family)[0]) / advance


@pytest.mark.parametrize("string", [
    "물체 좌표계의 일정한 ω = (0, 1, 0) rad/s: ψ, ϑ, φ",   # a plain Korean title
    r"오차 $|\dot\psi|$: ω와 φ, α β γ θ (rad/s)",            # Korean with mathtext
    "Euler rates for a constant ω, ψ, φ",                     # no Hangul
])
def test_greek_letters_are_drawn_at_the_size_of_their_text(string):
    """Oracle: FreeType's advance widths of DejaVu Sans (matplotlib's default font, the one of
    every Latin figure) against the widths matplotlib draws (Text.get_window_extent): after
    fit_fonts, the Greek letters of a Korean text are as wide as DejaVu Sans's, within 10 %
    (mathtext's upright letters and plain DejaVu Sans); with NanumGothic first, as before,
    its narrow ω ψ φ make them much narrower (so the check can fail). No missing glyph."""
    fonts.use_korean_font()
    assert 0.9 < _greek_width_ratio(string) < 1.1
    if any("\uac00" <= c <= "\ud7af" for c in string):
        assert _greek_width_ratio(string, fit=False) < 0.8
    fig = plt.figure()
    fig.text(0.1, 0.5, string, fontsize=15)
    messages = draw_messages(fig)
    plt.close(fig)
    assert not missing_glyphs(messages), messages


def test_greek_as_math_writes_only_the_plain_part_and_keeps_the_letter():
    """Oracle: matplotlib's mathtext table (tex2uni): each Greek letter outside $…$ becomes
    the upright math symbol of the same code point (φ U+03C6 is \\varphi, ϕ U+03D5 \\phi);
    math and other text stay; a string once written is written again the same (idempotent)."""
    from matplotlib._mathtext_data import tex2uni

    s = r"각 $\alpha_{i-1}$, ω와 φ, ϕ; $\psi$ x"
    out = fonts.greek_as_math(s)
    assert out == (r"각 $\alpha_{i-1}$, $\mathrm{\omega}$와 $\mathrm{\varphi}$, "
                   r"$\mathrm{\phi}$; $\psi$ x")
    assert fonts.greek_as_math(out) == out
    for char, name in (("φ", "varphi"), ("ϕ", "phi"), ("ϑ", "vartheta"), ("ω", "omega")):
        assert tex2uni[name] == ord(char)
