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
#: Machine words of comments, not English text: the release's solution markers ("### BEGIN
#: SOLUTION"), Colab's form title ("#@title") and ruff's "noqa" (added for the exercises).
NAMES = NAMES | {"BEGIN", "END", "SOLUTION", "title", "noqa"}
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


# ------------------------------------------------------------------ issue 18: measures that fail

#: The prompt cell's metadata key holding its answer's giveaway strings: ``{"lab": {"answer":
#: ["e_z", …]}}``; none may appear in the reveal's visible source.
ANSWER_KEY = "answer"
GLOSSARY = "용어.md"


def visible_source(cell) -> str:
    """What a reader sees of a cell's source: nothing when its input is hidden (Jupyter's
    ``jupyter.source_hidden`` or Colab's ``cellView: form``, which Colab shows folded)."""
    md = cell.get("metadata", {})
    if md.get("jupyter", {}).get("source_hidden") or md.get("cellView") == "form":
        return ""
    return cell.source


def answer_tokens(cell) -> list[str]:
    return list(cell.get("metadata", {}).get("lab", {}).get(ANSWER_KEY, []))


def predict_leaks(nb) -> list[str]:
    """Each way a predict prompt fails to be a real prediction: no answer tokens marked in its
    metadata; a token in the visible source of the reveal (the next cell); no markdown cell
    (the explanation) right after the reveal."""
    found = []
    for k, _ in predict_prompts(nb):
        tokens = answer_tokens(nb.cells[k])
        reveal = visible_source(nb.cells[k + 1])
        if not tokens:
            found.append(f"cell {k}: no answer tokens in metadata lab.{ANSWER_KEY}")
        found += [f"cell {k + 1} (reveal of {k}) shows {t!r}" for t in tokens if t in reveal]
        after = nb.cells[k + 2] if k + 2 < len(nb.cells) else None
        if after is None or after.cell_type != "markdown":
            found.append(f"cell {k + 1} (reveal of {k}) is not followed by an explanation")
    return found


def _comment_text(source: str) -> str:
    """The comments and docstrings of a code cell's source (magics and shell lines skipped)."""
    source = "\n".join(ln for ln in source.splitlines() if not ln.lstrip().startswith(("%", "!")))
    parts = []
    try:
        tokens = list(tokenize.generate_tokens(io.StringIO(source).readline))
    except (tokenize.TokenError, IndentationError, SyntaxError):
        return "\n".join(re.findall(r"#(.*)", source))
    previous = tokenize.NEWLINE
    for tok in tokens:
        if tok.type == tokenize.COMMENT:
            parts.append(tok.string[1:])
        elif tok.type == tokenize.STRING and previous in (tokenize.NEWLINE, tokenize.INDENT,
                                                            tokenize.DEDENT, tokenize.NL):
            parts.append(tok.string)  # a string standing as a statement: a docstring
        if tok.type not in (tokenize.COMMENT, tokenize.NL):
            previous = tok.type
    return "\n".join(parts)


def comment_hangul_share(nb) -> tuple[float, list[str]]:
    """Hangul letters / (Hangul + counted Latin letters) of the notebook's code comments and
    docstrings (counted as :func:`letter_counts` does: code names, names, short words and
    words with ``_`` or digits aside); 1.0 without comments. And the Latin words counted."""
    text = "\n".join(_comment_text(c.source) for c in nb.cells if c.cell_type == "code")
    hangul, latin, words = letter_counts(text, code_names(nb))
    return (hangul / (hangul + latin) if hangul + latin else 1.0), words


#: Korean particles (and the copula's forms) that attach to the word before them.
PARTICLES = ("은 는 이 가 을 를 의 에 에서 에는 에서는 에도 와 과 와의 과의 와는 과는 "
             "로 으로 로는 으로는 로의 으로의 로도 으로도 도 만 까지 부터 처럼 보다 만큼 "
             "이고 이며 이다 입니다 이면 이라 이라고 이라서 이라는 라는 라고 이므로 "
             "이나 나 인 일 이지만 에게 에서의 까지의 까지는 부터는 만의 에서도 와도 과도 "
             "이라면 라면 으로서 로서 마다 씩 끼리").split()
_PARTICLE = "|".join(sorted(PARTICLES, key=len, reverse=True))
#: a particle after a space that follows a Latin or Greek word or a number, a code span, math, a
#: closing parenthesis, a format field or a quotation (not "]": "[그림 생략] 이 컴퓨터" is a
#: demonstrative): "MuJoCo 는", "`lab` 은", "$B_0$ 의", "q = 0 에서",
#: "ω 는", "(frame) 을", "{x} 의", "\"평행\" 은"
_BEFORE = "[A-Za-z0-9_\u0370-\u03ff\u0300-\u036f`$)}\"”」]"  # Latin, Greek, code, math, …
_DETACHED = re.compile(_BEFORE + r"[ \t]+(" + _PARTICLE + r")(?=[\s.,;:!?)\]\"']|$)", re.M)
# quotations keep the quoted words: "…", *"…"*, “…”
_QUOTED = re.compile(r"\"[^\"]*\"|“[^”]*”|「[^」]*」")


def detached_particles(text: str) -> list[str]:
    """Each particle written apart from the Latin word, number, code or math before it, with
    its context ("MuJoCo 는" → "MuJoCo는")."""
    return [text[max(0, m.start() - 12):m.end()].replace("\n", " ")
            for m in _DETACHED.finditer(text)]


def _strings_and_comments(source: str) -> str:
    """The string literals (f-strings whole, fields included) and comments of a code cell,
    where Korean words live."""
    lines = source.splitlines(keepends=True)
    starts = [0]
    for line in lines:
        starts.append(starts[-1] + len(line))

    def offset(pos):
        return starts[pos[0] - 1] + pos[1]

    fstring_start = getattr(tokenize, "FSTRING_START", -1)
    fstring_end = getattr(tokenize, "FSTRING_END", -1)
    parts, opened = [], []
    try:
        for tok in tokenize.generate_tokens(io.StringIO(source).readline):
            if tok.type in (tokenize.STRING, tokenize.COMMENT) and not opened:
                parts.append(tok.string)
            elif tok.type == fstring_start:
                opened.append(offset(tok.start))
            elif tok.type == fstring_end and opened:
                begin = opened.pop()
                if not opened:
                    parts.append(source[begin:offset(tok.end)])
    except (tokenize.TokenError, IndentationError, SyntaxError):
        return source
    return "\n".join(parts)


def korean_texts(nb):
    """(label, text, is markdown) of what a notebook writes in Korean: its markdown (code
    blocks aside) and its code cells' strings and comments."""
    for k, cell in enumerate(nb.cells):
        if cell.cell_type == "markdown":
            yield f"cell {k}", re.sub(r"```.*?```", " ", cell.source, flags=re.S), True
        elif cell.cell_type == "code":
            yield f"cell {k}", _strings_and_comments(cell.source), False


def notebook_detached_particles(nb) -> list[str]:
    return [f"{label}: {hit!r}" for label, text, _ in korean_texts(nb)
            for hit in detached_particles(text)]


def forbidden_variants(glossary_text: str) -> dict[str, str]:
    """{forbidden variant: the term to use} from the glossary's table (third column, "쓰지 않는
    말", comma separated)."""
    found = {}
    for line in glossary_text.splitlines():
        cols = [c.strip() for c in line.strip().strip("|").split("|")]
        header = cols[2:3] == ["쓰지 않는 말"]
        if len(cols) >= 3 and cols[2] and not set(cols[2]) <= set("-: ") and not header:
            for variant in cols[2].split(","):
                found[variant.strip()] = cols[0]
    return found


def glossary_slips(text: str, variants: dict[str, str], prose: bool = True) -> list[str]:
    """Each forbidden variant in ``text`` (outside quotations when ``prose``: a quoted lecture
    keeps its words), with the term to use."""
    text = _QUOTED.sub(" ", text) if prose else text
    return [f"{v!r} (use {term!r})" for v, term in variants.items() if v in text]


def notebook_glossary_slips(nb, variants: dict[str, str]) -> list[str]:
    return [f"{label}: {slip}" for label, text, prose in korean_texts(nb)
            for slip in glossary_slips(text, variants, prose)]


def _png_or_gif_width(data: str) -> tuple[str, int] | None:
    import base64
    import struct
    raw = base64.b64decode(data[:64])
    if raw[:8] == b"\x89PNG\r\n\x1a\n":
        return "png", struct.unpack(">I", raw[16:20])[0]
    if raw[:4] == b"GIF8":
        return "gif", struct.unpack("<H", raw[6:8])[0]
    return None


#: Least width (px) of a MuJoCo picture and of an animation (GIF) in an executed notebook.
RENDER_WIDTH, GIF_WIDTH = 800, 480


def narrow_renders(renders) -> list[str]:
    """Each render (outputs found by :func:`lab.notebook.find_renders`) narrower than
    :data:`RENDER_WIDTH` (a still) or :data:`GIF_WIDTH` (an animation); HTML-wrapped images
    are read from their ``src``."""
    narrow = []
    for out in renders:
        data = out.get("data", {})
        blobs = [data[m] for m in ("image/png", "image/gif") if m in data]
        html = data.get("text/html", "")
        html = html if isinstance(html, str) else "".join(html)
        blobs += re.findall(r"base64,([A-Za-z0-9+/=]{64})", html)
        for blob in blobs:
            blob = blob if isinstance(blob, str) else "".join(blob)
            kind_width = _png_or_gif_width(blob.replace("\n", ""))
            if kind_width is None:
                continue
            kind, width = kind_width
            least = GIF_WIDTH if kind == "gif" else RENDER_WIDTH
            if width < least:
                narrow.append(f"{kind} {width} px < {least} px")
    return narrow


SUMMARY_MARK = "# 이 절의 종합 점검"
#: an exercise's self-check cell, the exercises' summary check
SELF_CHECK_MARK = "# 자가 점검"


def _string_lines(source: str) -> set[int]:
    """Line numbers (0-based) inside multi-line string literals (an MJCF model's text)."""
    inside = set()
    try:
        for tok in tokenize.generate_tokens(io.StringIO(source).readline):
            if tok.type == tokenize.STRING and tok.end[0] > tok.start[0]:
                inside.update(range(tok.start[0], tok.end[0]))  # 0-based: lines after the first
    except (tokenize.TokenError, IndentationError, SyntaxError):
        pass
    return inside


def teaching_cells(nb) -> list[tuple[int, int]]:
    """(index, lines) of each teaching code cell: visible code cells but the first (imports and
    set-up), the summary checks ("# 이 절의 종합 점검") and an exercise's self-checks ("# 자가
    점검"); lines are the non-blank lines not
    inside a multi-line string (a model's text is read as the model, not as code)."""
    found, first = [], True
    for k, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        if first:
            first = False
            continue
        source = visible_source(cell)
        if not source.strip() or source.lstrip().startswith((SUMMARY_MARK, SELF_CHECK_MARK)):
            continue
        if "solution" in _tags(cell):  # an exercise's 풀이 보기: only the after-deadline version
            continue
        skip = _string_lines(source) | _solution_lines(source)
        lines = [ln for n, ln in enumerate(source.splitlines()) if ln.strip() and n not in skip]
        found.append((k, len(lines)))
    return found


def _solution_lines(source: str) -> set[int]:
    """Line numbers (0-based) of an exercise's solution blocks but their first: the student
    reads one stub line there (lab.grading.release), the instructor the solution."""
    inside, begin = set(), None
    for n, line in enumerate(source.splitlines()):
        if re.match(r"^\s*#+\s*BEGIN SOLUTION\s*$", line):
            begin = n
        elif re.match(r"^\s*#+\s*END SOLUTION\s*$", line) and begin is not None:
            inside.update(range(begin + 1, n + 1))
            begin = None
    return inside


#: Idioms a first-year does not read, kept out of teaching cells (issue 18).
HARD_IDIOMS = ("einsum", "moveaxis", "np.angle(np.exp(", ".mT", "swapaxes")


def hard_idioms(nb) -> list[str]:
    return [f"cell {k}: {idiom}" for k, _ in teaching_cells(nb)
            for idiom in HARD_IDIOMS if idiom in nb.cells[k].source]


#: Particle pairs that change with the word's last sound: (after a final consonant, after a
#: vowel); 으로/로 takes 로 after ㄹ too.
PARTICLE_PAIRS = (("이", "가"), ("을", "를"), ("은", "는"), ("과", "와"), ("으로", "로"))


def _has_final_consonant(syllable: str) -> tuple[bool, bool]:
    """(has a final consonant, that consonant is ㄹ) of a Hangul syllable."""
    final = (ord(syllable) - 0xAC00) % 28
    return final != 0, final == 8


def particle_mismatches(text: str, terms) -> list[str]:
    """Each glossary term followed by the wrong form of a particle ("이름표이" for "이름표가",
    "이름표을" for "이름표를"): the form is fixed by the term's last syllable."""
    found = []
    for term in terms:
        last = term.rstrip()[-1:]
        if not ("가" <= last <= "힣"):
            continue
        consonant, rieul = _has_final_consonant(last)
        for with_c, with_v in PARTICLE_PAIRS:
            if with_c == "으로":
                wrong = "으로" if (not consonant or rieul) else "로"
            else:
                wrong = with_v if consonant else with_c
            for m in re.finditer(re.escape(term) + re.escape(wrong) + r"(?=[\s.,;:!?)\"']|$)",
                                 text):
                found.append(text[m.start():m.end()])
    return found


def glossary_terms(glossary_text: str) -> list[str]:
    """The terms (first column) of the glossary's table, "…을 중심으로" aside."""
    terms = []
    for line in glossary_text.splitlines():
        cols = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("| ") and cols[0] not in ("용어", "") and not cols[0].startswith("…"):
            terms.append(cols[0])
    return terms
