"""Copies in a class: every submission's graded code compared with every classmate's and with
the lab's own source, the released starter code left out.

The fingerprints and their comparison are copydetect's (https://github.com/blingenf/copydetect:
its ``winnow``, ``compare_files`` and token coverage), the winnowing of Schleimer, Wilkerson and
Aiken, "Winnowing: local algorithms for document fingerprinting" (SIGMOD 2003), the method of
MOSS. A document's fingerprints are hashes of its k-grams of :data:`NOISE` characters,
winnowed so that every shared run of :data:`GUARANTEE` characters or more is found; two
documents share code where they share fingerprints, and copydetect maps the shared
fingerprints back to the slices of code they came from. The k-gram hashes are computed here
(:func:`_kgram_hashes`): copydetect's ``CodeFingerprint`` uses Python's salted ``hash``, with
which the same class would score differently in every run.

What is fingerprinted is this module's tokenization, not copydetect's (its filtering is off):
copydetect's pygments filter turns *every* name into ``V``, so that ``rot_z(phi) @ rot_x(theta)
@ rot_z(psi)`` and ``rot_z(g) @ rot_y(b) @ rot_x(a)`` become the same text, and two honest
one-line answers of different exercises score 1.0 (measured on the grader's corpus of
one-mistake files); and it keeps ``self`` and the decorators, which a copier can rename.
Here each source is first normalized with :mod:`ast`, so that what a copier changes cheaply
changes nothing: docstrings and imports are dropped, the code is re-emitted by
:func:`ast.unparse` (one layout, no comments), and its top-level statements are sorted by
their tokens (so reordered functions, renamed or not, come out in the same order). Then it is
tokenized: a name the document chooses (what it defines, its arguments, the names and
attributes it assigns) becomes ``V``, unless the assignment dictates it (a graded function's
name); an imported alias becomes what it imports (``np`` -> ``numpy``); a string becomes ``S``;
layout goes; everything else stays (keywords, operators, numbers, the library's names
``numpy.arctan2``, the graded functions' names). A renaming of the document's own names,
consistent throughout, does not change its tokens.

Left out of every document (copydetect's *boilerplate*): the fingerprints of the starter code,
what a student receives in the released notebook (the stubs, the helper functions, the
constants; :func:`starter_code`), and the fingerprints that more than half of the class share
(at least :data:`COMMON_MIN` submissions: MOSS's ``-m``), code that every student writes the
same way or was given, except code that one of the lab's own modules holds: a class that mostly
pasted the lab is still flagged against it.

A submission's **score** is the largest share of its own code found in one other document: a
classmate's submission or one of the lab's modules that hold the reference implementations
(:data:`LAB_MODULES`, read from the installed package). Its own code is the characters of its
tokens that its fingerprints cover and no left-out k-gram does; the share is the part of them
in code the other document has too (a document with less than :data:`MIN_TOKENS` of its own
counts as that long). 1.0 means all of it; a copy scores near 1 against its source, whatever
it renamed or reordered. :data:`THRESHOLD` is where a score is flagged.
It flags; it never changes a grade.
"""

from __future__ import annotations

import ast
import html
import importlib.resources
import keyword
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import cache, lru_cache
from pathlib import Path

from lab.locale import say

__all__ = ["COMMON_MIN", "GUARANTEE", "LAB_MODULES", "MIN_TOKENS", "NOISE", "THRESHOLD",
           "Match", "find_copies", "graded_names", "normalize", "starter_code", "write_report"]

#: A score at or above this is flagged. Set from measurements (benchmarks/bench_similarity.py
#: prints them; NOISE 40, GUARANTEE 60, MIN_TOKENS 150), each exercise's part of the grader's
#: solutions alone, inside the exercise's released notebook code, and whole files:
#: independently written code (the solutions in their styles against each other and against
#: the lab's modules, 346 pairs; the one-mistake files of different exercises, 1378 pairs)
#: scores at most 0.33; float32.py against solution.py, whose rotation helpers are
#: solution.py's functions character for character (the same author), at most 0.64 (26
#: pairs); copies (a solution with every name renamed and its functions shuffled, the lab's
#: modules pasted that way, identical copies: 108 pairs) at least 0.81 (the least: an ex4
#: answer of 122 characters of its own, below MIN_TOKENS), most of them 1.0. 0.7 lies between
#: the highest honest score and the lowest copy: a submission is flagged when 70 % of its own
#: code is found in one other document.
THRESHOLD = 0.7
#: copydetect's noise threshold: the length (in tokenized characters, see the module doc) of
#: the shortest run of shared code that counts, about one line (``V,V=(numpy.cos(V),
#: numpy.sin(V));`` is 30). With copydetect's defaults (25 and 25) shared idioms count: honest
#: pairs then reach 0.62 (ex78.py in solution.py, exercise 4) and the same-author pair 0.74.
NOISE = 40
#: copydetect's guarantee threshold: shared runs at least this long are always found (the
#: winnowing window is ``GUARANTEE - NOISE + 1`` k-grams; about one k-gram in
#: ``(window + 1) / 2`` is kept as a fingerprint).
GUARANTEE = 60
#: A document with less code of its own than this (tokenized characters, about three lines)
#: is measured as if it had this much, so that one idiom that two three-line files share is
#: not half of either (``c, s = np.cos(a), np.sin(a)`` and ``return np.array([`` are 43
#: characters).
MIN_TOKENS = 150
#: A fingerprint shared by at least this many submissions, and by more than half of the class,
#: is left out as common code (none is, in a class smaller than this).
COMMON_MIN = 10
#: The lab's modules that hold the reference implementations of the graded functions (ex1-ex2
#: rotations, ex3 transforms, ex4 the DH link transform, ex5-ex6 the robots' tables, ex7 the
#: Jacobian, ex8 inverse kinematics). A submission's partner among them is named
#: ``"lab:<module>"``; one that this lab does not have is skipped.
LAB_MODULES = ("rotations", "transforms", "dh", "robots", "jacobian", "ik")
#: The most characters of one document compared (a submission's graded code is a few
#: thousand; the grader's extraction allows at most 256 KiB).
MAX_CHARS = 256 * 1024


@dataclass(frozen=True)
class Match:
    """A submission's closest document.

    ``score``: 0..1, the largest share of the submission's own code found in one other
    document; ``partner``: that document, a classmate's submission key or ``"lab:<module>"``
    (None when nothing is shared); ``flagged``: ``score >= THRESHOLD``.
    """

    score: float
    partner: str | None
    flagged: bool


# ------------------------------------------------------------------------------ normalizing

_MAGIC = re.compile(r"^[ \t]*[%!]")  # IPython magics and shell escapes: not Python


def _ast_lock():
    """The grader's lock around :mod:`ast` (see :data:`lab.grading.source.AST_LOCK`)."""
    from lab.grading.source import AST_LOCK

    return AST_LOCK


def _strip_docstring(body: list[ast.stmt]) -> list[ast.stmt]:
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
            and isinstance(body[0].value.value, str):
        body = body[1:]
    return body or [ast.Pass()]


def graded_names(exercises: tuple[int, ...]) -> frozenset[str]:
    """The names the assignment dictates, its graded functions' (read off the checks in
    :data:`lab.grading.grader.CHECKS_DIR` now; :func:`~lab.grading.grader.exercise_functions`
    keeps its result while those files stay the same): the same in every submission, so they
    are kept as they are, not replaced by ``V``."""
    from lab.grading.grader import CHECKS_DIR, exercise_functions

    table = exercise_functions(CHECKS_DIR)
    return frozenset().union(*(table.get(n, ()) for n in exercises))


def _bound(tree: ast.AST) -> set[str]:
    """The names a document chooses: what it defines, its arguments, the names and the
    attributes it assigns, its ``except ... as`` names. Drops the docstrings on the way."""
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Name | ast.Attribute):
            if isinstance(node.ctx, ast.Store):
                names.add(node.id if isinstance(node, ast.Name) else node.attr)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
        elif isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            names.add(node.name)
            node.body = _strip_docstring(node.body)
        elif isinstance(node, ast.ExceptHandler) and node.name:
            names.add(node.name)
        elif isinstance(node, ast.Global | ast.Nonlocal):
            names.update(node.names)
    return names


def _aliases(tree: ast.Module) -> dict[str, str]:
    """{local name: what it imports}: ``import numpy as np`` gives {"np": "numpy"}."""
    found = {}
    for node in tree.body:
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.asname:
                    found[alias.asname] = alias.name
        elif isinstance(node, ast.ImportFrom) and node.module:
            for alias in node.names:
                found[alias.asname or alias.name] = f"{node.module}.{alias.name}"
    return found


@dataclass(frozen=True)
class _Code:
    """A document as compared: ``text``, the normalized source shown in the report;
    ``tokens``, what is fingerprinted (one string, no layout); ``starts``/``ends``: for each
    character of ``tokens``, the span of ``text`` it stands for."""

    text: str
    tokens: str
    starts: tuple[int, ...]
    ends: tuple[int, ...]


# A token of ast.unparse's output: a string (with its prefix), a number, a name, a line's end,
# or one character of an operator (an operator of several characters comes out as the same
# text). ast.unparse writes one logical line per line and no comments, so a newline outside a
# string ends a statement; indentation and blanks are left out.
_STRING = (r"(?:[rRbBuUfF]{1,2})?(?:'{3}(?:\\.|[^\\])*?'{3}|\"{3}(?:\\.|[^\\])*?\"{3}"
           r"|'(?:\\.|[^'\\\n])*'|\"(?:\\.|[^\"\\\n])*\")")
_NUMBER = (r"0[xXoObB][0-9a-fA-F_]+"
           r"|(?:[0-9][0-9_]*\.?[0-9_]*|\.[0-9][0-9_]*)(?:[eE][+-]?[0-9][0-9_]*)?[jJ]?")
_TOKEN = re.compile(f"(?P<string>{_STRING})|(?P<number>{_NUMBER})|(?P<name>[^\\W\\d]\\w*)"
                    r"|(?P<newline>\n\s*)|(?P<blank>[ \t]+)|(?P<op>\S)")


def _tokenized(text: str, chosen: set[str], aliases: Mapping[str, str]) -> _Code:
    """``text`` (ast.unparse's output) as fingerprinted: a name the document chose becomes
    ``V``, an imported alias the module it names, a string ``S``, a statement's end ``;``;
    other tokens stay (keywords, operators, numbers, the library's and the graded functions'
    names); layout goes."""
    out, starts, ends = [], [], []
    for match in _TOKEN.finditer(text):
        kind, begin, end = match.lastgroup, match.start(), match.end()
        if kind == "name":
            name = match.group()
            piece = name if keyword.iskeyword(name) else \
                "V" if name in chosen else aliases.get(name, name)
        elif kind == "string":
            piece = "S"
        elif kind == "newline":
            piece, end = ";", begin + 1
        elif kind == "blank":
            continue
        else:
            piece = match.group()
        out.append(piece)
        starts += [begin] * len(piece)
        ends += [end] * len(piece)
    if not out or out[-1] != ";":
        out.append(";")  # the last statement's end
        starts.append(len(text))
        ends.append(len(text))
    return _Code(text, "".join(out), tuple(starts), tuple(ends))


def _raw(text: str) -> _Code:
    """Text that is not Python: fingerprinted as its characters, blanks left out."""
    kept = [(k, c) for k, c in enumerate(text) if not c.isspace()]
    return _Code(text, "".join(c for _, c in kept), tuple(k for k, _ in kept),
                 tuple(k + 1 for k, _ in kept))


def _joined(pieces: Sequence[_Code], separator: str = "\n\n") -> _Code:
    """The documents ``pieces`` one after the other, ``separator`` between their texts."""
    text, tokens, starts, ends, at = [], [], [], [], 0
    for piece in pieces:
        text.append(piece.text)
        tokens.append(piece.tokens)
        starts += [at + k for k in piece.starts]
        ends += [at + k for k in piece.ends]
        at += len(piece.text) + len(separator)
    return _Code(separator.join(text) + "\n", "".join(tokens), tuple(starts), tuple(ends))


@lru_cache(maxsize=256)  # a class's documents, normalized once for find_copies and the report
def _code(source: str, keep: frozenset[str] = frozenset()) -> _Code:
    """``source`` normalized (see the module doc): imports and docstrings dropped, re-emitted
    by :func:`ast.unparse`, its top-level statements sorted by their tokens, then tokenized
    (:func:`_tokenized`; the names in ``keep`` are kept). Source that does not parse is
    compared as text."""
    source = source[:MAX_CHARS]
    try:
        with _ast_lock():
            tree = ast.parse(source)
            aliases = _aliases(tree)
            chosen = _bound(tree) - keep - set(aliases)
            statements = [ast.unparse(node) for node in _strip_docstring(tree.body)
                          if not isinstance(node, ast.Import | ast.ImportFrom | ast.Pass)]
        pieces = [_tokenized(text, chosen, aliases) for text in statements]
        return _joined(sorted(pieces, key=lambda piece: (piece.tokens, piece.text)))
    except (SyntaxError, ValueError, RecursionError, MemoryError, SystemError):
        # SystemError: python/cpython#106905 (see lab.grading.source.AST_LOCK)
        return _raw(source)


def normalize(source: str, exercises: Sequence[int] = ()) -> str:
    """``source`` as the report shows it: imports and docstrings dropped, re-emitted by
    :func:`ast.unparse`, its top-level statements in a fixed order (by their tokens, so
    neither a renaming nor a reordering changes it)."""
    return _code(source, graded_names(tuple(exercises))).text


# -------------------------------------------------------------------------- what is compared

@cache
def _lab_code(module: str, keep: frozenset[str]) -> _Code | None:
    """The lab's module ``module`` as installed (wheel or checkout), normalized (None when
    this lab has no such module)."""
    try:
        text = importlib.resources.files("lab").joinpath(f"{module}.py").read_text(
            encoding="utf-8")
    except OSError:
        return None
    return _code(text, keep)


@cache
def _released_starter(path: str, mtime_ns: int) -> str:
    """The code a student receives in the exercise notebook ``path``: the code cells of its
    student release (:func:`lab.grading.release.release_notebook`) that parse, magics blanked
    (all of it, not only what the grader keeps: the rest never is in a submission)."""
    import nbformat

    from lab.grading.release import release_notebook

    student = release_notebook(nbformat.read(path, as_version=4), Path(path).name)
    cells = []
    for cell in student.cells:
        if cell.cell_type == "code":
            text = "\n".join("" if _MAGIC.match(line) else line
                             for line in cell.source.split("\n"))
            try:
                with _ast_lock():
                    ast.parse(text)
            except (SyntaxError, ValueError, RecursionError, MemoryError, SystemError):
                continue
            cells.append(text)
    return "\n\n".join(cells)


def starter_code(exercises: Sequence[int]) -> dict[int, str]:
    """{exercise: its released starter code} for the exercises whose instructor notebook
    (``notebooks/exercises/ex<N>_*.ipynb`` of the lab's checkout) is at hand: the student
    release of the notebook (solutions replaced by stubs and solution cells removed, as
    :mod:`lab.grading.release` hands it out): its code cells that parse. An exercise without
    one (a lab installed without its checkout, or without ``nbformat``, or a notebook that
    cannot be released) is missing from the result; its starter is then left out only
    through the class's common code (see the module doc)."""
    from lab.grading.release import EXERCISES_DIR, exercise_number

    found: dict[int, str] = {}
    if not EXERCISES_DIR.is_dir():
        return found
    try:
        import nbformat  # noqa: F401  (the instructor's extra)
    except ImportError:
        return found
    for path in sorted(EXERCISES_DIR.glob("ex*_*.ipynb")):
        n = exercise_number(path.name)
        if n in exercises and n not in found:
            try:
                found[n] = _released_starter(str(path), path.stat().st_mtime_ns)
            except (OSError, ValueError):  # a notebook that cannot be released: no starter
                continue
    return found


def _check_sources(sources) -> dict[str, str]:
    if not isinstance(sources, Mapping):
        raise ValueError(f"sources must be a mapping of submission key to source; got "
                         f"{type(sources).__name__}")
    for key, text in sources.items():
        if not isinstance(key, str) or not isinstance(text, str):
            raise ValueError(f"sources must map str keys to str sources; got "
                             f"{type(key).__name__} -> {type(text).__name__} for {key!r}")
        if key.startswith("lab:"):
            raise ValueError(f"a submission key may not start with 'lab:' (the lab's own "
                             f"modules are named so); got {key!r}")
    return dict(sources)


class _Documents:
    """The fingerprints of one class: its submissions and the lab's modules, with the starter
    and the class's common code left out."""

    def __init__(self, sources: Mapping[str, str], starter_sources: Sequence[str],
                 keep: frozenset[str]):
        import numpy as np

        self.codes = {key: _code(text, keep) for key, text in sources.items()}
        self.codes.update({f"lab:{m}": code for m in LAB_MODULES
                           if (code := _lab_code(m, keep)) is not None})
        kgrams = {key: _kgram_hashes(code.tokens, NOISE) for key, code in self.codes.items()}
        # every k-gram of the starter, and every k-gram that more than half of the class has
        left_out = [_kgram_hashes(_code(text, keep).tokens, NOISE) for text in starter_sources]
        if len(sources) >= COMMON_MIN:
            values, counts = np.unique(np.concatenate([np.unique(kgrams[key]) for key in sources]),
                                       return_counts=True)
            common = values[counts >= max(COMMON_MIN, len(sources) // 2 + 1)]
            # the lab's own code is never common code: a class that mostly pasted the lab's
            # reference implementations is flagged against them, not excused by its numbers
            lab = [np.unique(kgrams[key]) for key in self.codes if key.startswith("lab:")]
            if lab:
                common = np.setdiff1d(common, np.concatenate(lab))
            left_out.append(common)
        boilerplate = np.unique(np.concatenate(left_out)) if left_out else np.zeros(0, np.int64)
        self.prints = {key: _Print(code, kgrams[key], boilerplate)
                       for key, code in self.codes.items()}

    def bound(self, a: str, b: str) -> float:
        """An upper bound of :meth:`compare`'s share, cheap: every fingerprint of a that b
        has covers at most NOISE characters."""
        first, second = self.prints[a], self.prints[b]
        found = sum(len(first.hash_idx[h]) for h in first.hashes & second.hashes)
        return min(1.0, found * NOISE / max(first.own, MIN_TOKENS))

    def compare(self, a: str, b: str) -> tuple[float, list, list]:
        """(the share of a's own code found in b, the spans of a's and of b's text they share)
        (copydetect's compare_files, its slices mapped back to the normalized texts)."""
        from copydetect import compare_files

        first, second = self.prints[a], self.prints[b]
        if first.hashes.isdisjoint(second.hashes):
            return 0.0, [], []
        _, _, (slices_a, slices_b) = compare_files(first, second)
        shared = sum(int(first.own_before[int(end)] - first.own_before[int(begin)])
                     for begin, end in zip(*slices_a, strict=True)) if len(slices_a) else 0
        share = min(1.0, shared / max(first.own, MIN_TOKENS))
        return share, self._spans(self.codes[a], slices_a), self._spans(self.codes[b], slices_b)

    @staticmethod
    def _spans(code: _Code, slices) -> list[tuple[int, int]]:
        spans = []
        if len(slices) == 2 and len(slices[0]):
            for first, last in zip(slices[0], slices[1], strict=True):
                begin, end = code.starts[int(first)], code.ends[int(last) - 1]
                if spans and begin <= spans[-1][1]:
                    spans[-1] = (spans[-1][0], max(end, spans[-1][1]))
                else:
                    spans.append((begin, end))
        return spans


class _Print:
    """A document's fingerprints (copydetect's winnowing of its k-gram hashes, those left out
    dropped), with the attributes of copydetect's ``CodeFingerprint`` that its
    ``compare_files`` reads (``k``, ``hashes``, ``hash_idx``, ``filtered_code``,
    ``token_coverage``, ``offsets``); ``own``: how many of its characters its fingerprints
    cover and no left-out k-gram does (its own code), ``own_before[i]``: how many of them come
    before character i."""

    def __init__(self, code: _Code, kgrams, boilerplate):
        import numpy as np
        from copydetect.utils import winnow

        self.k, self.filtered_code, self.offsets = NOISE, code.tokens, np.array([])
        hashes, idx = winnow(kgrams, GUARANTEE - NOISE + 1, remove_duplicates=False)
        own = np.ones(len(code.tokens), dtype=bool)
        if len(boilerplate) and len(kgrams):
            left_out = np.isin(kgrams, boilerplate)
            hashes, idx = hashes[~left_out[idx]], idx[~left_out[idx]]
            own = ~_covered(np.flatnonzero(left_out), len(code.tokens))
        own &= _covered(idx, len(code.tokens))  # and fingerprinted: all of a twin's is shared
        self.own_before = np.concatenate([[0], np.cumsum(own)])
        self.own = int(self.own_before[-1])
        self.hash_idx: dict[int, list[int]] = {}
        for value, at in zip(hashes.tolist(), idx.tolist(), strict=True):
            self.hash_idx.setdefault(value, []).append(at)
        self.hashes = set(self.hash_idx)
        self.token_coverage = max(self.own, 1)  # compare_files divides by it (unused here)


def _covered(starts, length: int):
    """Which of ``length`` characters the k-grams (k = NOISE) at ``starts`` cover."""
    import numpy as np

    edges = np.zeros(length + 1, dtype=np.int64)
    np.add.at(edges, starts, 1)
    np.add.at(edges, np.asarray(starts) + NOISE, -1)
    return np.cumsum(edges[:-1]) > 0


def _kgram_hashes(text: str, k: int):
    """A 64-bit polynomial hash of every k characters of ``text`` (int64), the same in every
    process. (copydetect's own ``CodeFingerprint`` hashes with Python's ``hash``, which is
    salted per process: the fingerprints the winnowing picks, and so the scores, would change
    from one run of the same class to the next.)"""
    import numpy as np

    chars = np.frombuffer(text.encode("utf-32-le"), dtype=np.uint32).astype(np.uint64)
    n = len(chars) - k + 1
    if n <= 0:
        return np.zeros(0, dtype=np.int64)
    value = np.zeros(n, dtype=np.uint64)
    for j in range(k):  # Horner's rule, modulo 2**64
        value = value * np.uint64(0x100000001B3) + chars[j:j + n]
    value ^= value >> np.uint64(31)
    value *= np.uint64(0x9E3779B97F4A7C15)
    return value.view(np.int64)


#: The last class fingerprinted, by what it was made of: write_report after find_copies on the
#: same class does not do it again.
_LAST: dict[tuple, _Documents] = {}


def _documents(sources, exercises, starter) -> _Documents:
    sources = _check_sources(sources)
    if isinstance(exercises, str | bytes) or not isinstance(exercises, Iterable):
        raise ValueError(f"exercises must be a sequence of exercise numbers; got {exercises!r}")
    exercises = tuple(exercises)
    if not all(isinstance(n, int) and not isinstance(n, bool) for n in exercises):
        raise ValueError(f"exercises must be exercise numbers (int); got {list(exercises)!r}")
    if starter is None:
        starter = starter_code(exercises)
    elif not isinstance(starter, Mapping):
        raise ValueError(f"starter must be a mapping of exercise number to source; got "
                         f"{type(starter).__name__}")
    starter_sources = tuple(text for n, text in sorted(starter.items()) if n in exercises)
    keep = graded_names(exercises)
    key = (tuple(sorted(sources.items())), exercises, starter_sources, keep,
           NOISE, GUARANTEE, MIN_TOKENS, COMMON_MIN)
    if key not in _LAST:
        _LAST.clear()
        _LAST[key] = _Documents(sources, starter_sources, keep)
    return _LAST[key]


def find_copies(sources: Mapping[str, str], *, exercises: Sequence[int],
                starter: Mapping[int, str] | None = None) -> dict[str, Match]:
    """{submission key: its :class:`Match`} for a class.

    ``sources`` maps each submission's key (its file name) to the Python source of its graded
    code (as :mod:`lab.grading.source` extracts it: its helpers, constants and aliases
    included, since a copy of the lab hides there); ``exercises`` are the assignment's
    exercises: their starter code is left out and their graded functions' names are kept;
    ``starter`` maps an exercise to its released starter code (default: :func:`starter_code`,
    from the lab's checkout). Every submission is compared with every other and with the
    lab's modules (:data:`LAB_MODULES`). Deterministic: the same class gets the same matches
    in every process.
    """
    docs = _documents(sources, exercises, starter)
    keys = sorted(sources)
    partners = keys + [key for key in docs.codes if key.startswith("lab:")]
    matches = {}
    for key in keys:
        best, partner = 0.0, None
        bounds = sorted(((docs.bound(key, other), other) for other in partners if other != key),
                        key=lambda item: -item[0])
        for bound, other in bounds:
            if bound <= best:
                break  # no partner left can share more
            share = docs.compare(key, other)[0]
            if share > best:
                best, partner = share, other
        matches[key] = Match(score=best, partner=partner, flagged=best >= THRESHOLD)
    return matches


# ------------------------------------------------------------------------------- the report

_CSS = """
body { font-family: "Noto Sans KR", "NanumGothic", "Malgun Gothic", sans-serif; margin: 1.5em; }
h1 { font-size: 1.4em; } h2 { font-size: 1.1em; margin-top: 2em; }
table.pair { width: 100%; border-collapse: collapse; table-layout: fixed; }
table.pair td { vertical-align: top; width: 50%; padding: 0 .5em; }
pre { font-family: "D2Coding", "NanumGothicCoding", monospace; font-size: 12px;
      background: #f6f6f6; border: 1px solid #ddd; padding: .5em; white-space: pre-wrap;
      word-break: break-all; }
mark { background: #ffd54f; }
table.scores td, table.scores th { padding: .1em .8em; text-align: left; }
.note { color: #444; } .gap { color: #888; font-style: italic; }
"""

#: Lines of unshared code shown around shared code in the report; longer stretches are cut.
CONTEXT_LINES = 4


def _gap(count: int) -> str:
    return f"<span class=\"gap\">{html.escape(say('similarity.omitted', count=count))}</span>"


def _highlighted(text: str, spans: Sequence[tuple[int, int]]) -> str:
    """``text`` as HTML, each span in ``<mark>``; stretches of more than
    ``2 * CONTEXT_LINES`` lines without shared code are replaced by one line saying so."""
    lines, at = [], 0
    for line in text.split("\n"):
        lines.append((at, at + len(line)))
        at += len(line) + 1
    touched = [any(b <= end and begin < e for b, e in spans) for begin, end in lines]
    near = [any(touched[max(0, k - CONTEXT_LINES):k + CONTEXT_LINES + 1])
            for k in range(len(lines))]
    out, skipped = [], 0
    for k, (begin, end) in enumerate(lines):
        if not near[k]:
            skipped += 1
            continue
        if skipped:
            out.append(_gap(skipped))
            skipped = 0
        pieces, at = [], begin
        for b, e in spans:
            b, e = max(b, begin), min(e, end)
            if b < e:
                pieces += [html.escape(text[at:b]), "<mark>", html.escape(text[b:e]), "</mark>"]
                at = e
        pieces.append(html.escape(text[at:end]))
        out.append("".join(pieces))
    if skipped:
        out.append(_gap(skipped))
    return "\n".join(out)


def _name(key: str) -> str:
    """A submission key as HTML text (control characters escaped, length capped)."""
    from lab.grading.report import safe_text

    return html.escape(safe_text(key))


def write_report(path, sources: Mapping[str, str], matches: Mapping[str, Match], *,
                 exercises: Sequence[int] | None = None,
                 starter: Mapping[int, str] | None = None) -> None:
    """Write the similarity report, one offline HTML file (no scripts, no outside links):
    every flagged submission beside its partner, the shared code highlighted, then every
    submission's score. Text in the language in use (:mod:`lab.locale`, Korean by default).

    ``matches`` is :func:`find_copies`'s result for ``sources``; give the same ``exercises``
    and ``starter`` as to it so the same code is left out (default: every exercise's starter).
    The code shown is the normalized code that was compared (:func:`normalize`).
    """
    from lab.grading.report import write_bytes_atomic

    if exercises is None:
        exercises = tuple(range(1, 100))
    docs = _documents(sources, tuple(exercises), starter)
    flagged = sorted((key for key, m in matches.items() if m.flagged and m.partner is not None
                      and key in docs.codes and m.partner in docs.codes),
                     key=lambda k: (-matches[k].score, k))
    parts = [f"<!DOCTYPE html>\n<html lang=\"{html.escape(say('similarity.lang'))}\">"
             f"<head><meta charset=\"utf-8\"><title>{html.escape(say('similarity.title'))}"
             f"</title><style>{_CSS}</style></head><body>",
             f"<h1>{html.escape(say('similarity.title'))}</h1>",
             f"<p class=\"note\">{html.escape(say('similarity.explain', threshold=THRESHOLD))}"
             f"</p>"]
    if not flagged:
        parts.append(f"<p>{html.escape(say('similarity.none', threshold=THRESHOLD))}</p>")
    shown = set()
    for key in flagged:
        partner = matches[key].partner
        if (partner, key) in shown:  # the pair is already on the page
            continue
        shown.add((key, partner))
        _, mine, theirs = docs.compare(key, partner)
        parts.append(
            f"<h2>{_name(say('similarity.pair', a=key, b=partner))}: "
            f"{matches[key].score:.2f}</h2>"
            f"<table class=\"pair\"><tr><th>{_name(key)}</th><th>{_name(partner)}</th></tr>"
            f"<tr><td><pre>{_highlighted(docs.codes[key].text, mine)}</pre></td>"
            f"<td><pre>{_highlighted(docs.codes[partner].text, theirs)}</pre></td></tr></table>")
    parts.append(f"<h2>{html.escape(say('similarity.all'))}</h2><table class=\"scores\"><tr>"
                 f"<th>{html.escape(say('similarity.submission'))}</th>"
                 f"<th>{html.escape(say('similarity.score'))}</th>"
                 f"<th>{html.escape(say('similarity.partner'))}</th></tr>")
    for key in sorted(matches, key=lambda k: (-matches[k].score, k)):
        m = matches[key]
        parts.append(f"<tr><td>{_name(key)}</td><td>{m.score:.2f}"
                     f"{' ⚑' if m.flagged else ''}</td>"
                     f"<td>{_name(m.partner) if m.partner else '-'}</td></tr>")
    parts.append("</table></body></html>\n")
    write_bytes_atomic("".join(parts).encode("utf-8"), Path(path))

