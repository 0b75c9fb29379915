"""The lab's errata page, notebooks/errata.md, and every reference to it.

Oracle: the repository's own files (``git ls-files``, plus new files not ignored; outside a git
checkout, the tree without build and cache folders).

- Every link to the page, in Markdown (README, the page), notebook cells (Markdown and code),
  docstrings, comments and models, resolves to the page and to one of its anchors. Markdown
  links and anything in a notebook resolve relative to their own file, so they work on GitHub
  and in Jupyter. A path in a .py or .xml file may read from the repository's root, its own
  folder, or a notebook's folder (code that writes or describes a notebook's link), and the
  bare file name with an anchor there (a plot legend, a grader message) names the page.
- No file points at the team's private folder or its notes, and no "erratum N" / "정오표 N"
  is left without a link to entry N of the page ("errata entry N" is free in tests/).
- The page has one entry per anchor: ``<a id="eN"></a>`` then the heading "정오표 N", numbered
  1, 2, … without gaps; each entry says what the lecture says, what the lab does, the
  numerical check and where the lab teaches it (an existing notebook), and each is linked
  from somewhere in the lab.
- Each entry's check (its ``python`` block) runs and its assertions hold, from any folder.
"""

from __future__ import annotations

import functools
import json
import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "notebooks" / "errata.md"
PAGE_NAME = "errata" + ".md"

# Written in pieces so that this file does not contain what it forbids.
FORBIDDEN = ("../" + "shared", "/work/" + "shared", "LECTURE_NOTES" + ".md", "DESIGN" + ".md",
             "000_" + "8801bd653244a26d")
SKIP_DIRS = {".git", ".venv", "build", "dist", "__pycache__", ".pytest_cache", ".ruff_cache",
             ".hypothesis", ".ipynb_checkpoints"}

# the four parts of an entry
PARTS = ("**강의에 적힌 것.**", "**실습이 하는 것과 그 이유.**", "**수치 확인.**",
         "**실습에서 다루는 곳.**")

MD_LINK = re.compile(r"\[((?:[^\[\]]|\[[^\[\]]*\])*)\]\(([^)\s]+)\)")
# a mention of the page: optional folders, the file name, an optional fragment
MENTION = re.compile(r"(?<![\w/.-])((?:[\w.-]+/)*" + re.escape(PAGE_NAME) + r")(#[\w-]+)?")
NUMBERED = re.compile(r"(?i:erratum)\s*(\d+)|정오표\s*(\d+)")
ENTRY_WORDS = re.compile(r"(?i:errata entry)\s+(\d+)")
# the entries' numbers, read at collection (so that each entry is a test of its own)
ENTRY_NUMBERS = [int(n) for n in re.findall(r"<a id=\"e(\d+)\"></a>", PAGE.read_text(
    encoding="utf-8"))] if PAGE.is_file() else []


@functools.cache
def repo_files() -> tuple[Path, ...]:
    """The repository's files: tracked, plus untracked ones that .gitignore does not exclude."""
    try:
        out = subprocess.run(
            ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
            cwd=ROOT, capture_output=True, check=True, timeout=60).stdout
        paths = [ROOT / p for p in out.decode().split("\0") if p]
    except (OSError, subprocess.SubprocessError):
        paths = [p for p in ROOT.rglob("*")
                 if not SKIP_DIRS & set(p.relative_to(ROOT).parts)]
    return tuple(sorted(p for p in paths if p.is_file()))


def read_text(path: Path) -> str | None:
    try:
        return path.read_text(encoding="utf-8")
    except (UnicodeDecodeError, OSError):
        return None


@functools.cache
def text_files() -> tuple[tuple[Path, str], ...]:
    return tuple((p, t) for p in repo_files() if (t := read_text(p)) is not None)


def rel(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


@functools.cache
def page_text() -> str:
    return PAGE.read_text(encoding="utf-8")


def github_slug(heading: str) -> str:
    """GitHub's anchor for a heading: lower case, punctuation dropped, spaces to hyphens."""
    text = re.sub(r"<[^>]+>", "", heading).strip().lower()
    text = re.sub(r"[^\w\- ]", "", text)
    return text.replace(" ", "-")


@functools.cache
def page_anchors() -> frozenset[str]:
    text = page_text()
    ids = re.findall(r"<a\s+id=\"([^\"]+)\"\s*>\s*</a>", text)
    slugs = [github_slug(h) for h in re.findall(r"^#{1,6}\s+(.+?)\s*$", text, flags=re.M)]
    return frozenset(ids) | frozenset(slugs)


@functools.cache
def entries() -> tuple[tuple[int, str], ...]:
    """(N, the entry's text from its anchor to the next anchor), in the page's order."""
    text = page_text()
    starts = [(m.start(), int(m[1])) for m in re.finditer(r"<a id=\"e(\d+)\"></a>", text)]
    bounds = [s for s, _ in starts] + [len(text)]
    return tuple((n, text[bounds[k]:bounds[k + 1]]) for k, (_, n) in enumerate(starts))


def units(path: Path, text: str):
    """(label, kind, text, base folder) for each part of a file: 'markdown' for Markdown files
    and notebook Markdown cells, 'code' for everything else."""
    if path.suffix == ".ipynb":
        nb = json.loads(text)
        for k, cell in enumerate(nb["cells"]):
            source = cell["source"]
            source = "".join(source) if isinstance(source, list) else source
            kind = "markdown" if cell["cell_type"] == "markdown" else "code"
            yield f"{rel(path)} cell {k}", kind, source, path.parent
    else:
        yield rel(path), "markdown" if path.suffix == ".md" else "code", text, path.parent


def resolves(target: str, bases) -> tuple[bool, str]:
    """Whether ``target`` (path#fragment) names the page from one of ``bases``, and why not."""
    path, _, fragment = target.partition("#")
    if path and not any((base / path).resolve() == PAGE for base in bases):
        return False, f"{path!r} is not the page from {', '.join(rel(b) or '.' for b in bases)}"
    if fragment and fragment not in page_anchors():
        return False, f"the page has no anchor #{fragment}"
    return True, ""


def page_links():
    """Every reference to the page: (label, target, ok, why)."""
    for path, text in text_files():
        for label, kind, source, base in units(path, text):
            if kind == "markdown":
                for m in MD_LINK.finditer(source):
                    target = m[2]
                    if PAGE_NAME in target or (path == PAGE and target.startswith("#")):
                        yield (label, target, *resolves(target.split(" ")[0], [base]))
            strict = path.suffix in (".md", ".ipynb")
            for m in MENTION.finditer(source):
                target = m[1] + (m[2] or "")
                bases = [base] if strict else [ROOT, base, PAGE.parent, PAGE.parent / "exercises"]
                yield (label, target, *resolves(target, bases))


def test_the_page_exists_and_is_in_the_repository():
    assert PAGE.is_file()
    assert PAGE in repo_files(), "notebooks/errata.md is ignored by git"


def test_every_link_to_the_page_resolves_to_an_anchor():
    links = list(page_links())
    bad = [f"{label}: {target}: {why}" for label, target, ok, why in links if not ok]
    assert not bad, "\n".join(bad)
    # the references the lab relies on are there (so the scan itself found something)
    labels = {label.split(" cell ")[0] for label, *_ in links}
    for required in ("README.md", "lab/rotations.py", "lab/plots.py",
                     "notebooks/01_rotations.ipynb", "notebooks/exercises/ex2_euler.ipynb"):
        assert required in labels, f"{required} has no link to the errata page"


def test_no_file_points_at_the_team_folder_or_its_notes():
    found = [f"{rel(p)}:{t[: t.index(s)].count(chr(10)) + 1}: {s}"
             for p, t in text_files() for s in FORBIDDEN if s in t]
    assert not found, "\n".join(found)


def _linked_spans(source: str, base: Path):
    """(start, end, entry number) of each Markdown link to an entry of the page."""
    for m in MD_LINK.finditer(source):
        path, _, fragment = m[2].partition("#")
        if path and re.fullmatch(r"e\d+", fragment) and resolves(m[2], [base])[0]:
            yield m.start(), m.end(), int(fragment[1:])


def test_every_numbered_erratum_links_to_its_entry():
    """"erratum N" / "정오표 N": inside a Markdown link to entry N (Markdown), or with a link to
    entry N on the same line (code). "errata entry N" outside tests/ needs a link to entry N on
    its line or the next one."""
    bad = []
    for path, text in text_files():
        if path == PAGE:
            continue
        for label, kind, source, base in units(path, text):
            lines = source.split("\n")
            spans = list(_linked_spans(source, base)) if kind == "markdown" else []
            for m in NUMBERED.finditer(source):
                n = int(m[1] or m[2])
                line = source[: m.start()].count("\n")
                if kind == "markdown":
                    ok = any(s <= m.start() and m.end() <= e and k == n for s, e, k in spans)
                else:
                    ok = f"{PAGE_NAME}#e{n}" in lines[line]
                if not ok:
                    bad.append(f"{label}, line {line + 1}: {lines[line].strip()}")
            if rel(path).startswith("tests/"):
                continue
            for m in ENTRY_WORDS.finditer(source):
                line = source[: m.start()].count("\n")
                near = "\n".join(lines[line:line + 2])
                if f"{PAGE_NAME}#e{m[1]}" not in near:
                    bad.append(f"{label}, line {line + 1}: {lines[line].strip()}")
    assert not bad, "mentions without a link to their entry:\n" + "\n".join(bad)


def test_the_page_has_one_entry_per_anchor_numbered_without_gaps():
    text = page_text()
    ids = re.findall(r"<a\s+id=\"([^\"]+)\"\s*>\s*</a>", text)
    assert len(ids) == len(set(ids)), f"duplicate anchors: {ids}"
    numbers = [n for n, _ in entries()]
    assert ids == [f"e{n}" for n in numbers], "every anchor is an entry anchor e1, e2, …"
    assert numbers == list(range(1, len(numbers) + 1)), numbers
    assert len(numbers) >= 10
    for n, body in entries():
        heading = body.split("\n", 2)[1]
        assert re.fullmatch(rf"## 정오표 {n} — \S.*", heading), (n, heading)
        assert len(re.findall(r"^## ", body, flags=re.M)) == 1, f"entry {n}: one heading"
    referenced = {t.partition("#")[2] for _, t, ok, _ in page_links() if ok and "#" in t}
    entry_ids = {f"e{n}" for n in numbers}
    assert referenced <= entry_ids, f"links to anchors that are no entry: {referenced - entry_ids}"


def test_the_pages_own_links_resolve():
    """Links from the page to notebooks and exercises (relative to notebooks/) exist."""
    targets = [t for _, t in MD_LINK.findall(page_text())]
    assert targets
    for target in targets:
        path = target.partition("#")[0]
        if path and "://" not in path:
            assert (PAGE.parent / path).is_file(), target


@pytest.mark.parametrize("n", ENTRY_NUMBERS, ids=lambda n: f"e{n}")
def test_each_entry_has_its_four_parts_and_a_notebook(n):
    body = dict(entries())[n]
    positions = [body.find(part) for part in PARTS]
    assert all(p >= 0 for p in positions), f"entry {n} lacks {PARTS[positions.index(-1)]}"
    assert positions == sorted(positions), f"entry {n}: parts out of order"
    check = body[positions[2]:positions[3]]
    assert "```python\n" in check, f"entry {n}: no runnable check"
    where = body[positions[3]:]
    notebooks = [t for _, t in MD_LINK.findall(where) if t.endswith(".ipynb")]
    assert notebooks, f"entry {n}: no notebook named where the lab teaches it"
    for target in notebooks:
        assert (PAGE.parent / target).is_file(), f"entry {n}: {target} does not exist"


def test_the_table_of_contents_lists_every_entry():
    toc = page_text().split("<a id=", 1)[0]
    listed = [int(k) for k in re.findall(r"\[정오표 (\d+)\]\(#e\1\)", toc)]
    assert listed == [n for n, _ in entries()]


def test_every_entry_is_linked_from_the_lab():
    linked = {t.partition("#")[2] for label, t, ok, _ in page_links()
              if ok and not label.startswith("notebooks/errata.md")}
    missing = [n for n, _ in entries() if f"e{n}" not in linked]
    assert not missing, f"entries no file of the lab links to: {missing}"


@pytest.mark.parametrize("n", ENTRY_NUMBERS, ids=lambda n: f"e{n}")
def test_each_entrys_numerical_check_runs(n, tmp_path, monkeypatch, capsys):
    """The page's own code, as a student pastes it: run from an empty folder, every assert
    holds."""
    body = dict(entries())[n]
    blocks = re.findall(r"^```python\n(.*?)^```", body, flags=re.M | re.S)
    assert blocks, f"entry {n} has no python block"
    monkeypatch.chdir(tmp_path)
    for k, code in enumerate(blocks):
        exec(compile(code, f"{PAGE_NAME}, entry {n}, block {k + 1}", "exec"), {"__name__": f"e{n}"})


#: Entries issue 18 added: (the notebook that teaches it, a text of the teaching cell, the
#: lecture's words the cell quotes).
TAUGHT = {
    12: ("04_dh_and_homogeneous.ipynb", "3. **$x$ 축 설정.**", "방향은 자유롭게 선택할 수"),
    13: ("04_dh_and_homogeneous.ipynb", "$d_i$ 링크 오프셋(link offset)",
         "한 링크를 따라 측정된 관절 축의 오프셋"),
}


@pytest.mark.parametrize("n", sorted(TAUGHT), ids=lambda n: f"e{n}")
def test_the_new_entries_are_checked_and_quoted_where_taught(n):
    """Oracle: the page and the notebook's stored cells. Entry n (issue 18: the parallel-axes
    rule of DH step 3; the description of d_i) has a python check with asserts, and the cell
    that teaches that part links to #e{n} and quotes the lecture's words it corrects."""
    body = dict(entries()).get(n)
    assert body is not None, f"entry {n} is missing"
    blocks = re.findall(r"^```python\n(.*?)^```", body, flags=re.M | re.S)
    assert blocks and all("assert " in b for b in blocks)
    name, marker, quote = TAUGHT[n]
    cells = json.loads((PAGE.parent / name).read_text(encoding="utf-8"))["cells"]
    sources = ["".join(c["source"]) if isinstance(c["source"], list) else c["source"]
               for c in cells if c["cell_type"] == "markdown"]
    teaching = [s for s in sources if marker in s]
    assert len(teaching) == 1, f"{name}: {len(teaching)} cells hold {marker!r}"
    assert f"({PAGE_NAME}#e{n})" in teaching[0] and quote in teaching[0]
