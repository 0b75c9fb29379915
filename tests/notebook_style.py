"""What makes a lab notebook read as teaching in one language, measured on the notebook itself.

Used by ``tests/test_notebooks.py``; each function takes an ``nbformat`` notebook node (stored,
or executed by :mod:`notebook_runner`) and returns what it found, so a test can assert on it and
print the offending piece.

- :func:`predict_prompts`: the predict-then-check moments, markdown cells tagged ``predict``
  that start with "**예측해 보세요.**", each followed by the code cell that reveals the answer;
- the MuJoCo renders are counted by :func:`lab.notebook.find_renders` (the marker is that
  module's);
- :func:`hangul_share`: the share of Hangul among the letters the notebook prints, code names
  aside;
- :func:`glyph_warnings`: matplotlib's "Glyph … missing from font(s)" in any output;
- :func:`style_slips`: markdown that breaks the notation or the terms (프레임, 스스로 확인,
  Unicode super/subscripts instead of LaTeX);
- :func:`repeated_glosses`: English terms given again after their first use, "형상
  (configuration)" twice.
"""

from __future__ import annotations

import io
import re
import tokenize

PREDICT_TAG = "predict"
PREDICT_MARK = "**예측해 보세요.**"
QUESTIONS_TAG = "questions"
QUESTIONS_MARK = "**생각해 볼 문제**"

#: Latin words that are names, not English text (counted as neither Hangul nor Latin).
NAMES = frozenset({"MuJoCo", "DH", "Denavit", "Hartenberg", "numpy", "NumPy", "lab", "Euler",
                   "Cardan", "RRR", "RK4", "qpos", "site", "body", "hinge", "Jupyter", "rad",
                   "deg", "SCARA", "PUMA", "Stanford", "MJCF", "Landlock"})
_WORD = re.compile(r"[가-힣]+|[A-Za-z0-9_]+")  # a Latin "word" with _ or digits is a code name
_HANGUL = re.compile(r"[가-힣]")
# Unicode letters the lab's old markdown used for frame superscripts/subscripts (ᴵA_K, ⁰D₃)
_UNICODE_SCRIPTS = re.compile("[ᴬ-ᵡ⁰-ⁿ₀-ₜ]")
_CODE_SPAN = re.compile(r"```.*?```|`[^`\n]*`|\$\$.*?\$\$|\$[^$\n]*\$|<[^>\n]*>|\]\([^)\n]*\)",
                        re.S)


def _tags(cell) -> list[str]:
    return list(cell.get("metadata", {}).get("tags", []))


def predict_prompts(nb) -> list[tuple[int, str]]:
    """(index, first line) of each ``predict`` cell that is well formed: markdown, starts with
    :data:`PREDICT_MARK`, and the next cell is a code cell (the reveal)."""
    found = []
    for k, cell in enumerate(nb.cells):
        if PREDICT_TAG not in _tags(cell):
            continue
        text = cell.source.lstrip()
        nxt = nb.cells[k + 1] if k + 1 < len(nb.cells) else None
        if (cell.cell_type == "markdown" and text.startswith(PREDICT_MARK)
                and nxt is not None and nxt.cell_type == "code"):
            found.append((k, text.splitlines()[0]))
    return found


def malformed_predict_cells(nb) -> list[int]:
    """Indices of cells tagged ``predict`` that are not well formed (see predict_prompts)."""
    good = {k for k, _ in predict_prompts(nb)}
    return [k for k, c in enumerate(nb.cells) if PREDICT_TAG in _tags(c) and k not in good]


def question_cells(nb) -> list[int]:
    return [k for k, c in enumerate(nb.cells) if QUESTIONS_TAG in _tags(c)
            and c.cell_type == "markdown" and c.source.lstrip().startswith(QUESTIONS_MARK)]


def _outputs(nb):
    for k, cell in enumerate(nb.cells):
        if cell.cell_type == "code":
            for out in cell.get("outputs", []):
                yield k, out
    # outputs printed inside widgets (interact, Output) live in the widget state
    state = nb.metadata.get("widgets", {}).get("application/vnd.jupyter.widget-state+json", {})
    for model in state.get("state", {}).values():
        for out in model.get("state", {}).get("outputs", []) or []:
            yield None, out


def printed_text(nb) -> str:
    """What the student reads as text: stdout and plain-text results (not the text stand-in of
    a picture or a widget, not stderr)."""
    parts = []
    for _, out in _outputs(nb):
        kind = out.get("output_type")
        if kind == "stream" and out.get("name") == "stdout":
            parts.append(out.get("text", ""))
        elif kind in ("display_data", "execute_result"):
            data = out.get("data", {})
            richer = any(m.startswith(("image/", "application/vnd.jupyter.widget"))
                         for m in data)
            if "text/plain" in data and not richer:
                parts.append(data["text/plain"])
    return "".join(p if isinstance(p, str) else "".join(p) for p in parts)


def code_names(nb) -> set[str]:
    """Every identifier in the notebook's code cells (magics and shell lines skipped)."""
    names: set[str] = set()
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        source = "\n".join(line for line in cell.source.splitlines()
                           if not line.lstrip().startswith(("%", "!")))
        try:
            for tok in tokenize.generate_tokens(io.StringIO(source).readline):
                if tok.type == tokenize.NAME:
                    names.add(tok.string)
        except (tokenize.TokenError, IndentationError, SyntaxError):
            names.update(re.findall(r"[A-Za-z_]\w*", source))
    return names


def letter_counts(text: str, names: set[str]) -> tuple[int, int, list[str]]:
    """(Hangul letters, counted Latin letters, the counted Latin words) of ``text``: a Latin
    word is not counted when it is a code name, has ``_`` or digits, is ≤ 2 letters or is in
    :data:`NAMES`."""
    hangul = latin = 0
    words = []
    for word in _WORD.findall(text):
        if _HANGUL.match(word):
            hangul += len(word)
        elif (word.isalpha() and len(word) > 2 and word not in names and word not in NAMES
              and word.lower() not in names):
            latin += len(word)
            words.append(word)
    return hangul, latin, words


def hangul_share(nb) -> tuple[float, list[str]]:
    """Hangul letters / (Hangul + counted Latin letters) of :func:`printed_text` (1.0 when
    nothing is printed), and the Latin words counted."""
    hangul, latin, words = letter_counts(printed_text(nb), code_names(nb))
    return (hangul / (hangul + latin) if hangul + latin else 1.0), words


#: matplotlib's words for a character drawn as a box: "Glyph 54633 (\\N{HANGUL SYLLABLE ...})
#: missing from font(s) DejaVu Sans." (text), "Font 'default' does not have a glyph for
#: '\\u2212' [U+2212], substituting with a dummy symbol." (mathtext), and "findfont: Font
#: family ... not found" / "findfont: Failed to find font ..." (the wanted font is absent).
GLYPH_WARNING = re.compile(r"Glyph \d+.*missing|does not have a glyph|substituting with a dummy"
                           r"|findfont: ")


def glyph_warnings(nb) -> list[str]:
    """Every output line in which matplotlib reports a character it cannot draw or a font it
    cannot find (:data:`GLYPH_WARNING`)."""
    lines = []
    for _, out in _outputs(nb):
        text = out.get("text", "")
        text = text if isinstance(text, str) else "".join(text)
        if out.get("output_type") == "error":
            text = "\n".join(out.get("traceback", []))
        lines += [ln for ln in text.splitlines() if GLYPH_WARNING.search(ln)]
    return lines


def style_slips(nb) -> list[str]:
    """Markdown outside code spans and math that uses 프레임 (the lecture says 좌표계) or
    Unicode super/subscript letters (the notebooks write frames in LaTeX: ${}^{0}A_{i}$)."""
    slips = []
    for k, cell in enumerate(nb.cells):
        if cell.cell_type != "markdown":
            continue
        prose = _CODE_SPAN.sub(" ", cell.source)
        if "프레임" in prose:
            slips.append(f"cell {k}: 프레임 (use 좌표계)")
        if "스스로 확인" in prose or "셀프 체크" in prose:
            slips.append(f"cell {k}: 스스로 확인/셀프 체크 (use 자가 점검)")
        if m := _UNICODE_SCRIPTS.search(prose):
            slips.append(f"cell {k}: {m.group()!r} outside math (write it in LaTeX)")
    return slips


#: Parenthesised words after Korean that are units, not glosses: "(rad)", "(m)".
UNITS = frozenset({"rad", "m", "s", "deg", "rad/s", "m/s"})
_GLOSS = re.compile(r"[가-힣]\s?\(([a-z][A-Za-z \-]*)\)")


def repeated_glosses(nb) -> dict[str, int]:
    """English glosses, "형상(configuration)", that the notebook's markdown gives more than once
    (outside code and math; lower-case words only, so a cited name "(Craig)" is not one, and
    units are not)."""
    counts: dict[str, int] = {}
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for term in _GLOSS.findall(_CODE_SPAN.sub(" ", cell.source)):
                if term not in UNITS:
                    counts[term.lower()] = counts.get(term.lower(), 0) + 1
    return {t: n for t, n in counts.items() if n > 1}
