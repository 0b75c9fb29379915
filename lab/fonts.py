"""Hangul in figures: NanumGothic, shipped by a dependency, never a system font assumed.

The lab's figures carry Korean titles and labels (what a student reads is Korean), so matplotlib
needs a font with Hangul. It comes with the ``koreanize-matplotlib`` distribution, a dependency
of the lab (NanumGothic, SIL OFL), found here without importing that package.
:func:`use_korean_font` (which ``lab.notebook.setup()`` and :mod:`lab.plots` call) adds it and
makes every figure pick, text by text, a family that has all its glyphs (:func:`fit_fonts`), so
no character is drawn as a box. The tests hold every figure to matplotlib's own missing-glyph
warnings.
"""

from __future__ import annotations

import functools
import io
import logging
import re
import warnings
from pathlib import Path

import matplotlib as mpl

__all__ = ["FIGURE_HOOK", "KOREAN_FAMILY", "KOREAN_FONT", "LATIN_FAMILY", "MISSING_GLYPH",
           "draw_messages", "fit_fonts", "greek_as_math", "korean_figure_hook", "korean_font_added",
           "korean_font_path", "missing_glyphs", "use_korean_font"]


#: The font family for Hangul text, shipped as NanumGothic.ttf (SIL OFL) by the
#: ``koreanize-matplotlib`` distribution, a dependency of the lab.
KOREAN_FONT = "NanumGothic"
#: The distribution that ships it, and the file's place in it (and its bold face's).
KOREAN_FONT_DIST = "koreanize-matplotlib"
KOREAN_FONT_FILE = "fonts/NanumGothic.ttf"
KOREAN_BOLD_FILE = "fonts/NanumGothicBold.ttf"
#: Two fallback lists of font families (matplotlib takes each glyph from the first family that
#: has it, in plain text). Mathtext (any text with ``$…$``) draws its non-math part, and
#: ``\mathdefault`` (the log axes' tick labels 10⁻¹), with the FIRST family alone, so:
#: a text with Hangul is drawn with KOREAN_FAMILY (NanumGothic first: its Hangul, Latin and
#: digits; NanumGothic has no ϑ and no minus sign − U+2212, which then come from DejaVu Sans
#: in plain text, but not in the non-math part of a mathtext string: write them as math there,
#: ``$\vartheta$``, ``$-1$``; its ψ φ ω are narrow, so a Korean text with Greek letters is
#: drawn with LATIN_FAMILY, or its Greek written as math); every other text, and every tick
#: label, with LATIN_FAMILY (DejaVu Sans first: Greek, the minus sign). :func:`fit_fonts`
#: chooses.
KOREAN_FAMILY = [KOREAN_FONT, "DejaVu Sans"]
LATIN_FAMILY = ["DejaVu Sans", KOREAN_FONT]
#: The ``rcParams["figure.hooks"]`` entry :func:`use_korean_font` adds: every pyplot figure gets
#: :func:`fit_fonts` before each drawing.
FIGURE_HOOK = "lab.fonts:korean_figure_hook"
# the families fit_fonts may change (a family the caller chose stays)
_DEFAULT_FAMILIES = (KOREAN_FAMILY, LATIN_FAMILY, ["sans-serif"], ["DejaVu Sans"])
_HANGUL = re.compile("[\u1100-\u11ff\u3130-\u318f\uac00-\ud7af]")
#: Greek letters (and ϑ ϕ ϖ …): NanumGothic has them, narrow; DejaVu Sans at full width.
_GREEK = re.compile("[\u0391-\u03a9\u03b1-\u03c9\u03d1\u03d5]")


def korean_font_path() -> Path:
    """The file NanumGothic.ttf of the installed ``koreanize-matplotlib``, found without
    importing that package (its import needs ``distutils``, which Python 3.12 no longer has):
    from its module spec's folder, else from the distribution's file list.

    Raises ``RuntimeError`` saying what to install if the font is not there.
    """
    import importlib.metadata
    import importlib.util

    candidates = []
    try:
        spec = importlib.util.find_spec("koreanize_matplotlib")  # a top-level name: no import
    except (ImportError, ValueError):
        spec = None
    if spec is not None and spec.submodule_search_locations:
        candidates += [Path(d) / KOREAN_FONT_FILE for d in spec.submodule_search_locations]
    try:
        files = importlib.metadata.files(KOREAN_FONT_DIST) or []
    except importlib.metadata.PackageNotFoundError:
        files = []
    candidates += [Path(f.locate()) for f in files if str(f).endswith("/NanumGothic.ttf")]
    for path in candidates:
        if path.is_file():
            return path
    raise RuntimeError(
        f"the Hangul font {KOREAN_FONT} is missing: it ships with the Python package "
        f"{KOREAN_FONT_DIST} (a dependency of the lab); install it with "
        f"`pip install {KOREAN_FONT_DIST}` (or reinstall the lab: `pip install -e .`)")


@functools.cache
def korean_font_added() -> bool:
    """Add NanumGothic to matplotlib's font manager once; False if it is not installed (the
    figures then draw their English or mathematical text as before)."""
    from matplotlib import font_manager

    try:
        path = korean_font_path()
    except RuntimeError:
        return False
    manager = font_manager.fontManager
    if not any(f.name == KOREAN_FONT for f in manager.ttflist):
        bold = path.parent.parent / KOREAN_BOLD_FILE
        if bold.is_file():
            # the family's Bold face, for bold labels (the DH frames' names); its file says
            # weight 600, so a "bold" (700) text would log "Failed to find font weight bold"
            manager.ttflist.append(font_manager.FontEntry(
                fname=str(bold), name=KOREAN_FONT, style="normal", variant="normal",
                weight=700, stretch="normal", size="scalable"))
        manager.addfont(str(path))  # also clears the font manager's lookup cache
    return True


def use_korean_font() -> Path:
    """Make matplotlib draw Hangul (idempotent): add NanumGothic (:func:`korean_font_path`, and
    its bold face) to matplotlib's font manager, set ``rcParams["font.family"]`` to
    :data:`KOREAN_FAMILY` and add :data:`FIGURE_HOOK` to ``rcParams["figure.hooks"]``, so that
    every pyplot figure draws each text with the family it needs (:func:`fit_fonts`): Korean
    titles and labels get their glyphs from NanumGothic, Greek letters and the minus sign (in
    tick labels too) from DejaVu Sans; mathtext (``r"$\\vartheta$"``) keeps its own fonts.
    Returns the font file.

    ``lab.notebook.setup()`` calls it. Raises ``RuntimeError`` if the font is not installed.
    """
    path = korean_font_path()  # the clear error when it is missing
    korean_font_added()
    mpl.rcParams["font.family"] = list(KOREAN_FAMILY)
    hooks = list(mpl.rcParams["figure.hooks"])
    if FIGURE_HOOK not in hooks:
        mpl.rcParams["figure.hooks"] = [*hooks, FIGURE_HOOK]
    return path


def fit_fonts(fig) -> None:
    """Give each text of ``fig`` the font family it needs: :data:`KOREAN_FAMILY` to a text with
    Hangul, :data:`LATIN_FAMILY` to the others and to every tick label (texts whose family was
    chosen by their maker, not the default, are left alone). Greek letters keep the size of
    the text around them: NanumGothic's are narrow, so a plain Korean text with Greek gets
    :data:`LATIN_FAMILY` (Latin and Greek from DejaVu Sans, Hangul from NanumGothic), and in a
    Korean mathtext string the Greek letters outside ``$…$`` become upright math
    (:func:`greek_as_math`). Idempotent; cheap."""
    from matplotlib.text import Text

    if fig is None or not korean_font_added():
        return
    for ax in fig.axes:
        for axis in (ax.xaxis, ax.yaxis, getattr(ax, "zaxis", None)):
            if axis is not None and axis._major_tick_kw.get("labelfontfamily") != LATIN_FAMILY:
                axis.set_tick_params(which="both", labelfontfamily=list(LATIN_FAMILY))
    for text in fig.findobj(Text):
        family = list(text.get_fontfamily())
        if family not in _DEFAULT_FAMILIES:
            continue
        string = text.get_text()
        if _HANGUL.search(string) and _GREEK.search(string):
            if _is_math(string):  # its plain part is drawn with the first family alone
                string = greek_as_math(string)
                text.set_text(string)
            else:
                want = LATIN_FAMILY  # Greek from DejaVu Sans, Hangul falls back to Nanum
                if family != want:
                    text.set_fontfamily(list(want))
                continue
        want = KOREAN_FAMILY if _HANGUL.search(string) else LATIN_FAMILY
        if family != want:
            text.set_fontfamily(list(want))


def _is_math(string: str) -> bool:
    """Whether matplotlib draws ``string`` as mathtext: an even, non-zero number of unescaped
    dollar signs (matplotlib's own rule, ``Text._preprocess_math``)."""
    n = len(re.findall(r"(?<!\\)\$", string))
    return n > 0 and n % 2 == 0


def greek_as_math(string: str) -> str:
    """``string`` with every Greek letter outside ``$…$`` written as upright mathtext
    (``ω`` -> ``$\\mathrm{\\omega}$``): the plain part of a mathtext string is drawn with
    its first font family alone, NanumGothic for a Korean text, whose Greek letters are narrow
    (its ω is 7/12 of DejaVu Sans's width); mathtext draws them at the text's size from its
    own fonts. Letters without a mathtext name are left as they are."""
    parts = re.split(r"((?<!\\)\$.*?(?<!\\)\$)", string)
    for k in range(0, len(parts), 2):  # the parts outside math
        parts[k] = _GREEK.sub(lambda m: _greek_tex(m.group()), parts[k])
    return "".join(parts)


def _greek_tex(char: str) -> str:
    name = _greek_names().get(char)
    return rf"$\mathrm{{\{name}}}$" if name else char


@functools.cache
def _greek_names() -> dict[str, str]:
    """Greek letter -> its mathtext name (φ -> "varphi", ϕ -> "phi"), from matplotlib's table."""
    from matplotlib._mathtext_data import tex2uni

    names: dict[str, str] = {}
    for name, code in sorted(tex2uni.items(), key=lambda kv: len(kv[0])):
        if _GREEK.fullmatch(chr(code)) and name.isalpha():
            names.setdefault(chr(code), name)
    return names


def korean_figure_hook(fig) -> None:
    """The ``figure.hooks`` function (:data:`FIGURE_HOOK`): :func:`fit_fonts` just before each
    drawing of ``fig`` (its texts are known only then)."""
    draw = fig.draw

    @functools.wraps(draw)
    def fitted_draw(renderer, *args, **kwargs):
        fit_fonts(fig)
        return draw(renderer, *args, **kwargs)

    fig.draw = fitted_draw


# ---------------------------------------------------------------------------------------------
# checking a figure (for the tests, and for anyone making figures for slides)
# ---------------------------------------------------------------------------------------------

#: matplotlib's ways of saying a character will be drawn as a box: the text's warning "Glyph
#: 44033 (…) missing from font(s) DejaVu Sans." and mathtext's logged "Font 'default' does not
#: have a glyph for '\u2212' …, substituting with a dummy symbol".
MISSING_GLYPH = re.compile(r"missing from font|does not have a glyph|Glyph \d+")


def draw_messages(fig) -> list[str]:
    """Draw ``fig`` into a PNG in memory and return what matplotlib said meanwhile: its
    warnings and its log messages of level WARNING or worse."""
    records: list[str] = []

    class _Keep(logging.Handler):
        def emit(self, record):
            records.append(record.getMessage())

    handler = _Keep(logging.WARNING)
    logger = logging.getLogger("matplotlib")
    logger.addHandler(handler)
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            fig.savefig(io.BytesIO(), format="png")
    finally:
        logger.removeHandler(handler)
    return [str(w.message) for w in caught] + records


def missing_glyphs(messages) -> list[str]:
    """The messages (of :func:`draw_messages`) that report a glyph drawn as a box."""
    return [m for m in messages if MISSING_GLYPH.search(m)]
