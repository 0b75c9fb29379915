"""lab.grading.release: the student versions of the exercise notebooks.

Oracles: the instructor notebooks themselves, read independently of the module (every line of
every solution block must be gone from the student version, every other cell byte-identical),
Python's ``ast`` (each graded function still defined, its body raising NotImplementedError),
Jupyter (the student version runs, failing only with NotImplementedError) and the grader (the
instructor versions score full marks, the student versions 0, each check failing because of
NotImplementedError). What a student sees holds no answer (issue 15, item 2): ``tokenize`` and
``ast`` walk every released code cell for answer comments, calls of the lab's extraction and
names that only the instructor's solutions use; the instructor's ``# 답`` comments, read here
with a regex, are what the folded answer cells after the reveals must hold.
"""

from __future__ import annotations

import ast
import builtins
import io
import json
import keyword
import os
import re
import tokenize
from pathlib import Path

import nbformat
import pytest
from notebook_runner import run_notebook  # tests/ is on sys.path (tests/conftest.py's folder)

from lab.__main__ import main
from lab.grading.release import (
    EXERCISES_DIR,
    release,
    release_notebook,
    release_solutions,
    student_source,
)

ROOT = Path(__file__).resolve().parent.parent.parent
INSTRUCTOR = sorted((ROOT / "notebooks" / "exercises").glob("*.ipynb"))

#: notebook -> (exercise number, the graded functions: fixed names, interchangeable submissions)
GRADED = {
    "ex1_rotations.ipynb": (1, ["rot_x", "rot_y", "rot_z", "is_rotation_matrix"]),
    "ex2_euler.ipynb": (2, ["matrix_from_euler_zxz", "euler_zxz_from_matrix",
                            "matrix_from_cardan_xyz", "euler_zxz_rates",
                            "cardan_xyz_from_matrix", "cardan_xyz_rates"]),
    "ex3_homogeneous.ipynb": (3, ["homogeneous", "invert_homogeneous"]),
    "ex4_dh.ipynb": (4, ["dh_link_transform"]),
    "ex5_rrr.ipynb": (5, ["rrr_dh_table", "rrr_frames", "rrr_tool_point"]),
    "ex6_frame_assignment.ipynb": (6, ["scara_dh_table", "stanford_dh_table",
                                       "puma560_dh_table"]),
    "ex7_jacobian.ipynb": (7, ["rrr_jacobian", "geometric_jacobian_from_table"]),
    "ex8_ik.ipynb": (8, ["rrr_ik_all", "dls_step"]),
}

#: The exercises' shared rules page, which release copies beside the notebooks.
RULES = "RULES.md"

_BEGIN = re.compile(r"^(\s*)### BEGIN SOLUTION\s*$")
_END = re.compile(r"^\s*### END SOLUTION\s*$")
_STUB = re.compile(r'^(\s*)raise NotImplementedError\("(\w+): 여기에 코드를 작성하세요"\)$')


def solution_blocks(source: str) -> list[tuple[int, int, str]]:
    """(first, last, indentation) of each solution block, 0-based line numbers, markers incl."""
    blocks, begin, indent = [], None, ""
    for k, line in enumerate(source.split("\n")):
        if m := _BEGIN.match(line):
            assert begin is None, "nested BEGIN SOLUTION in an instructor notebook"
            begin, indent = k, m[1]
        elif _END.match(line):
            assert begin is not None, "END SOLUTION without BEGIN in an instructor notebook"
            blocks.append((begin, k, indent))
            begin = None
    assert begin is None, "BEGIN SOLUTION without END in an instructor notebook"
    return blocks


def code_cells(nb):
    return [(k, c) for k, c in enumerate(nb.cells) if c.cell_type == "code"]


def tags(cell) -> list[str]:
    return list(cell.get("metadata", {}).get("tags", []))


def is_solution_cell(cell) -> bool:
    """A cell only the after-deadline version holds (ex6's 풀이 보기), by its tag."""
    return "solution" in tags(cell)


def reveals(nb) -> list[int]:
    """Indices of the code cells right after a markdown cell tagged ``predict``."""
    return [k + 1 for k, c in enumerate(nb.cells[:-1])
            if "predict" in tags(c) and nb.cells[k + 1].cell_type == "code"]


_ANSWER_LINE = re.compile(r"^\s*#\s*답\s*:")


def answer_comment(source: str) -> tuple[list[str], str]:
    """(the answer's comment lines, the rest) of an instructor reveal: the opening comment lines
    from a ``# 답:`` line to the first line that is not a comment."""
    lines = source.split("\n")
    if not _ANSWER_LINE.match(lines[0]):
        return [], source
    end = next((k for k, line in enumerate(lines) if not line.lstrip().startswith("#")),
               len(lines))
    return lines[:end], "\n".join(lines[end:]).lstrip("\n")


def names(source: str) -> set[str]:
    """The NAME tokens of a code cell (identifiers; comments and strings are not names)."""
    masked = "\n".join("" if re.match(r"^\s*[%!]", line) else line for line in source.split("\n"))
    return {t.string for t in tokenize.generate_tokens(io.StringIO(masked).readline)
            if t.type == tokenize.NAME}


def solution_only_names(nb) -> set[str]:
    """Names that appear only in the instructor notebook's solutions (the lines of its solution
    blocks and its solution cells), nowhere else in its code; keywords and builtins aside."""
    in_solutions, elsewhere = set(), set()
    for _, cell in code_cells(nb):
        if is_solution_cell(cell):
            in_solutions |= names(cell.source)
            continue
        lines = cell.source.split("\n")
        inside = set()
        for first, last, _ in solution_blocks(cell.source):
            inside |= set(range(first, last + 1))
        in_solutions |= names("\n".join(line.strip() for k, line in enumerate(lines)
                                        if k in inside and "SOLUTION" not in line))
        elsewhere |= names("\n".join(line for k, line in enumerate(lines) if k not in inside))
    return in_solutions - elsewhere - set(keyword.kwlist) - set(dir(builtins))


def top_level_functions(nb) -> dict[str, ast.FunctionDef]:
    """The top-level functions of the notebook's code cells, its solution cells aside."""
    functions = {}
    for _, cell in code_cells(nb):
        if is_solution_cell(cell):
            continue
        for node in ast.parse(cell.source).body:
            if isinstance(node, ast.FunctionDef):
                functions[node.name] = node
    return functions


def raises_not_implemented(function: ast.FunctionDef) -> bool:
    body = function.body
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
        body = body[1:]  # the docstring
    if len(body) != 1 or not isinstance(body[0], ast.Raise):
        return False
    exc = body[0].exc
    return (isinstance(exc, ast.Call) and isinstance(exc.func, ast.Name)
            and exc.func.id == "NotImplementedError")


def cell_json(cell) -> str:
    return json.dumps(cell, sort_keys=True, ensure_ascii=False)


@pytest.fixture(scope="module")
def released(tmp_path_factory) -> dict[str, Path]:
    out = tmp_path_factory.mktemp("release")
    paths = release(out)
    assert all(p.parent == out for p in paths)
    return {p.name: p for p in paths}


def read(path):
    return nbformat.read(path, as_version=4)


def test_the_exercise_notebooks_exist_and_are_all_released(released):
    assert [p.name for p in INSTRUCTOR] == list(GRADED)
    assert EXERCISES_DIR.resolve() == (ROOT / "notebooks" / "exercises").resolve()
    assert sorted(released) == sorted([*GRADED, RULES])  # the notebooks and the rules page


@pytest.mark.parametrize("name", GRADED)
def test_no_solution_code_and_no_markers_are_left(name, released):
    instructor, student = read(EXERCISES_DIR / name), read(released[name])
    solution_lines = set()
    for _, cell in code_cells(instructor):
        lines = cell.source.split("\n")
        for first, last, _ in solution_blocks(cell.source):
            solution_lines |= {line.strip() for line in lines[first + 1:last] if line.strip()}
    assert len(solution_lines) >= len(GRADED[name][1])  # the test has something to look for

    student_lines = {line.strip() for cell in student.cells for line in cell.source.split("\n")}
    leaked = sorted(solution_lines & student_lines)
    assert not leaked, f"{name}: solution lines left in the student version: {leaked}"
    for k, cell in enumerate(student.cells):
        for marker in ("BEGIN SOLUTION", "END SOLUTION"):
            assert marker not in cell.source, f"{name}: cell {k} still has {marker!r}"


@pytest.mark.parametrize("name", GRADED)
def test_every_graded_function_is_still_defined_and_raises_not_implemented(name, released):
    instructor, student = read(EXERCISES_DIR / name), read(released[name])
    before, after = top_level_functions(instructor), top_level_functions(student)
    assert set(before) == set(after)  # no function lost or gained
    stubbed = {n for n, f in after.items() if raises_not_implemented(f)}
    _, graded = GRADED[name]
    missing = [f for f in graded if f not in after]
    assert not missing, f"{name}: graded functions missing: {missing}"
    assert set(graded) <= stubbed, f"{name}: not stubs: {sorted(set(graded) - stubbed)}"
    # every function with a solution block is a stub (also the helpers copied from before),
    # and its arguments are unchanged
    for n in stubbed:
        assert ast.dump(before[n].args) == ast.dump(after[n].args)
        assert ast.get_docstring(before[n]) == ast.get_docstring(after[n])
    for n in set(after) - stubbed:  # the self-checks and their helpers: untouched
        assert ast.dump(before[n]) == ast.dump(after[n])


@pytest.mark.parametrize("name", GRADED)
def test_other_cells_are_byte_identical_and_solution_cells_differ_only_in_the_blocks(
        name, released):
    """Oracle: the instructor notebook, read here. The student version is the instructor's
    cells less its solution cells; a reveal is the instructor's source (less its answer
    comment, if it opens with one) under a title line, its input hidden, and an answer comment
    becomes one new folded answer cell after it; every other cell is byte-identical, except for
    the solution blocks."""
    instructor, student = read(EXERCISES_DIR / name), read(released[name])
    ids = {c.get("id") for c in instructor.cells}
    kept = [c for c in instructor.cells if not is_solution_cell(c)]
    shown = [c for c in student.cells if c.get("id") in ids]
    added = [k for k, c in enumerate(student.cells) if c.get("id") not in ids]
    assert len(kept) == len(shown)
    moved = [k for k in reveals(instructor) if answer_comment(instructor.cells[k].source)[0]]
    assert len(added) == len(moved)  # one answer cell per answer comment
    for k in added:
        assert "answer" in tags(student.cells[k]) and k - 1 in reveals(student)
    assert (student.nbformat, student.nbformat_minor) == (instructor.nbformat,
                                                          instructor.nbformat_minor)
    # stored clean (kernelspec, language_info), plus the exercise the notebook is for
    assert student.metadata == {**instructor.metadata,
                                "kinematics_lab": {"exercise": GRADED[name][0]}}
    revealing = {id(instructor.cells[k]) for k in reveals(instructor)}
    changed = 0
    for k, (a, b) in enumerate(zip(kept, shown, strict=True)):
        if id(a) in revealing:  # input hidden under a title line, the answer comment moved
            _, rest = answer_comment(a.source)
            body = b.source if rest.startswith("#@title") else b.source.split("\n", 1)[1]
            assert b.source.startswith("#@title ") and body == rest, f"{name}: cell {k}"
            assert b.metadata["jupyter"]["source_hidden"] is True
            assert b.metadata["cellView"] == "form"
            continue
        blocks = solution_blocks(a.source) if a.cell_type == "code" else []
        if not blocks:
            assert cell_json(a) == cell_json(b), f"{name}: cell {k} changed"
            continue
        changed += 1
        assert {key: v for key, v in a.items() if key != "source"} == {
            key: v for key, v in b.items() if key != "source"}
        lines, expected, previous = a.source.split("\n"), [], 0
        for first, last, _ in blocks:
            expected += [*lines[previous:first], None]  # None: the stub line
            previous = last + 1
        expected += lines[previous:]
        got = b.source.split("\n")
        assert len(got) == len(expected), f"{name}: cell {k}"
        stub_names = []
        block_indents = iter(indent for _, _, indent in blocks)
        for want, line in zip(expected, got, strict=True):
            if want is None:
                m = _STUB.match(line)
                assert m, f"{name}: cell {k}: {line!r} is not the stub"
                assert m[1] == next(block_indents), f"{name}: cell {k}: stub indentation"
                stub_names.append(m[2])
            else:
                assert line == want, f"{name}: cell {k}: {line!r} != {want!r}"
        # each stub names the function it sits in
        functions = [n for n in ast.parse(b.source).body if isinstance(n, ast.FunctionDef)]
        assert stub_names == [f.name for f in functions if raises_not_implemented(f)]
    assert changed >= 1


def _with_outputs(nb):
    """A copy of nb as a run leaves it: outputs, execution counts, run metadata, widgets."""
    nb = nbformat.from_dict(nb)
    for n, cell in enumerate(nb.cells):
        cell.metadata["execution"] = {"iopub.status.busy": "2024-01-01T00:00:00.000Z"}
        cell.metadata["scrolled"] = True
        cell.metadata["tags"] = [*cell.metadata.get("tags", []), "keep-me"]
        if cell.cell_type == "code":
            cell.execution_count = n + 1
            cell.outputs = [nbformat.v4.new_output("stream", name="stdout", text="a solution\n"),
                            nbformat.v4.new_output("error", ename="E", evalue="v", traceback=[])]
    nb.metadata["widgets"] = {"application/vnd.jupyter.widget-state+json": {"state": {}}}
    nb.metadata["vscode"] = {"interpreter": {"hash": "0" * 8}}
    return nb


def test_outputs_execution_counts_and_run_metadata_are_stripped(tmp_path):
    src, out = tmp_path / "src", tmp_path / "out"
    src.mkdir()
    instructor = read(EXERCISES_DIR / "ex1_rotations.ipynb")
    nbformat.write(_with_outputs(instructor), src / "ex1_rotations.ipynb")
    (path,) = release(out, src_dir=src)
    student, expected = read(path), read(EXERCISES_DIR / "ex1_rotations.ipynb")
    # widgets and vscode gone; the exercise recorded
    assert student.metadata == {**expected.metadata, "kinematics_lab": {"exercise": 1}}
    for cell in student.cells:
        if "answer" in tags(cell):  # the folded answer after a reveal: made by the release
            continue
        assert "keep-me" in tags(cell)  # the cells' own metadata stays, the run's goes
        assert not {"execution", "scrolled", "ExecuteTime", "collapsed"} & set(cell.metadata)
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
    # the stored instructor notebook has no outputs, so its student version is the same
    reference = release(tmp_path / "reference")[0]
    assert [c.source for c in student.cells] == [c.source for c in read(reference).cells]


def test_releasing_a_student_version_again_changes_nothing(released, tmp_path):
    again = release(tmp_path / "again", src_dir=next(iter(released.values())).parent)
    for path in again:
        assert path.read_bytes() == released[path.name].read_bytes()


def _notebook_with(tmp_path, *sources) -> Path:
    src = tmp_path / "src"
    src.mkdir(exist_ok=True)
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_markdown_cell("# title")]
    nb.cells += [nbformat.v4.new_code_cell(s) for s in sources]
    nbformat.write(nb, src / "broken.ipynb")
    return src


GOOD = 'def f(x):\n    ### BEGIN SOLUTION\n    return x\n    ### END SOLUTION\n'


@pytest.mark.parametrize("source, message", [
    ('def f(x):\n    ### BEGIN SOLUTION\n    return x\n', "has no END SOLUTION"),
    ('def f(x):\n    return x\n    ### END SOLUTION\n', "without a BEGIN SOLUTION"),
    ('def f(x):\n    ### BEGIN SOLUTION\n    ### BEGIN SOLUTION\n    return x\n'
     '    ### END SOLUTION\n', "inside the block opened at line 2"),
    ('def f(x):\n    ### BEGIN SOLUTION\n    return x\n    ### END SOLUTION\n'
     '    ### END SOLUTION\n', "without a BEGIN SOLUTION"),
], ids=["begin-without-end", "end-without-begin", "nested-begin", "two-ends"])
def test_unbalanced_markers_raise_value_error_naming_notebook_and_cell(
        tmp_path, source, message):
    src = _notebook_with(tmp_path, GOOD, source)
    out = tmp_path / "out"
    with pytest.raises(ValueError, match=r"unbalanced solution markers") as info:
        release(out, src_dir=src)
    assert "broken.ipynb, cell 2" in str(info.value) and message in str(info.value)
    assert not out.exists()  # nothing written


@pytest.mark.parametrize("source, message", [
    ("x = 1\n### BEGIN SOLUTION\ny = 2\n### END SOLUTION\n", "not inside a function"),
    ('def f(x):\n    # BEGIN SOLUTION: the fast way\n    return x\n', "is not one"),
    ('def f(x):\n    ### BEGIN SOLUTION\n    return (x\n    ### END SOLUTION\n',
     "does not parse"),
], ids=["outside-a-function", "malformed-marker", "does-not-parse"])
def test_other_bad_markers_raise_value_error(tmp_path, source, message):
    src = _notebook_with(tmp_path, source)
    with pytest.raises(ValueError, match=message) as info:
        release(tmp_path / "out", src_dir=src)
    assert "broken.ipynb, cell 1" in str(info.value)


def test_student_source_replaces_each_block_at_its_indentation():
    source = ("import numpy as np\n\n\nclass K:\n    def m(self):\n        ### BEGIN SOLUTION\n"
              "        return 1\n        ### END SOLUTION\n\n\ndef f(x):\n"
              "    def inner(y):\n        ### BEGIN SOLUTION\n        return y\n"
              "        ### END SOLUTION\n\n    ### BEGIN SOLUTION\n    return inner(x)\n"
              "    ### END SOLUTION\n")
    assert student_source(source) == (
        "import numpy as np\n\n\nclass K:\n    def m(self):\n"
        '        raise NotImplementedError("m: 여기에 코드를 작성하세요")\n\n\ndef f(x):\n'
        '    def inner(y):\n'
        '        raise NotImplementedError("inner: 여기에 코드를 작성하세요")\n\n'
        '    raise NotImplementedError("f: 여기에 코드를 작성하세요")\n')
    assert student_source("print(1)\n") == "print(1)\n"
    magic = "%matplotlib inline\n" + GOOD
    assert student_source(magic) == (
        '%matplotlib inline\ndef f(x):\n'
        '    raise NotImplementedError("f: 여기에 코드를 작성하세요")\n')


def test_release_notebook_leaves_its_input_alone():
    nb = read(EXERCISES_DIR / "ex4_dh.ipynb")
    before = nbformat.writes(nb)
    release_notebook(nb, "ex4_dh.ipynb")
    assert nbformat.writes(nb) == before


@pytest.mark.parametrize("inside", [".", "student", "a/b"])
def test_refuses_an_output_folder_inside_the_exercises(inside):
    out = EXERCISES_DIR / inside
    existed = out.exists()
    with pytest.raises(ValueError, match="refusing to write"):
        release(out)
    assert out.exists() == existed
    assert sorted(p.name for p in EXERCISES_DIR.iterdir() if p.suffix == ".ipynb") == list(GRADED)


def test_cli_release_prints_the_written_paths(tmp_path, capsys):
    out = tmp_path / "student"
    assert main(["release", "--out", str(out)]) == 0
    printed = capsys.readouterr().out.split()
    assert printed == [str(out.resolve() / name) for name in [*GRADED, RULES]]
    assert all(Path(p).is_file() for p in printed)


def test_cli_release_refuses_bad_input_with_exit_2(tmp_path, capsys):
    assert main(["release", "--out", str(EXERCISES_DIR / "student")]) == 2
    assert "refusing to write" in capsys.readouterr().err
    src = _notebook_with(tmp_path, 'def f():\n    ### BEGIN SOLUTION\n    pass\n')
    assert main(["release", "--out", str(tmp_path / "out"), "--src", str(src)]) == 2
    assert "unbalanced solution markers" in capsys.readouterr().err


@pytest.mark.parametrize("name", GRADED)
def test_the_student_version_runs_and_fails_only_with_not_implemented(name, released, tmp_path):
    """Run top to bottom, errors allowed: the setup cells run, each self-check cell raises
    NotImplementedError (it calls a stub), nothing raises anything else."""
    nb = run_notebook(read(released[name]), tmp_path, allow_errors=True)
    errors = [o for _, c in code_cells(nb) for o in c.outputs if o.output_type == "error"]
    assert errors, f"{name}: no self-check cell failed in the student version"
    assert {e.ename for e in errors} == {"NotImplementedError"}, [e.evalue for e in errors]


# --- with the grader (lab/grading/grader.py): the documented API grade(path, exercises=[n])


@pytest.mark.parametrize("name", GRADED)
def test_the_instructor_notebook_scores_full_marks(name):
    from lab.grading.grader import grade

    exercise, _ = GRADED[name]
    result = grade(EXERCISES_DIR / name, exercises=[exercise])
    assert result.max_score > 0 and result.checks
    failed = [f"{c.name}: {c.output}" for c in result.checks if c.score < c.points]
    assert result.score == result.max_score, "\n".join(failed)


@pytest.mark.parametrize("name", GRADED)
def test_the_student_notebook_scores_zero_without_a_crash(name, released):
    from lab.grading.grader import grade

    exercise, _ = GRADED[name]
    result = grade(released[name], exercises=[exercise])
    assert result.max_score > 0 and result.checks
    assert result.score == 0
    for check in result.checks:
        assert check.score == 0, check.name
        assert "NotImplementedError" in check.output, f"{check.name}: {check.output}"


# --- what the student version records and says; how it is written (issue 9, items 2, 3, 7)


@pytest.mark.parametrize("name", GRADED)
def test_the_released_notebook_records_its_exercise_in_the_metadata(name, released):
    """Oracle: the notebook file's raw JSON (read with ``json``, not nbformat) and this test's
    own table of exercise numbers (GRADED): ``metadata.kinematics_lab == {"exercise": N}``, the
    key ``grade`` reads, exactly as specified."""
    raw = json.loads(released[name].read_text(encoding="utf-8"))
    assert raw["metadata"]["kinematics_lab"] == {"exercise": GRADED[name][0]}
    assert type(raw["metadata"]["kinematics_lab"]["exercise"]) is int


def test_a_notebook_not_named_exN_records_no_exercise(tmp_path):
    """Oracle: the file name rule ``ex<N>_*.ipynb``: ``broken.ipynb`` gets no key; ``ex12_x``
    gets 12 (several digits), ``ex3.ipynb`` none (no underscore)."""
    src = _notebook_with(tmp_path, GOOD)
    for name in ("ex12_x.ipynb", "ex3.ipynb"):
        (src / name).write_bytes((src / "broken.ipynb").read_bytes())
    written = {p.name: read(p).metadata for p in release(tmp_path / "out", src_dir=src)}
    assert "kinematics_lab" not in written["broken.ipynb"]
    assert "kinematics_lab" not in written["ex3.ipynb"]
    assert written["ex12_x.ipynb"]["kinematics_lab"] == {"exercise": 12}


_GRADE_COMMAND = re.compile(r"(?:python -m lab|kinlab) grade (\S+)")


@pytest.mark.parametrize("name", GRADED)
def test_the_released_notebook_tells_the_student_to_grade_their_own_file(name, released):
    """Oracle: the released file's own name. Every ``python -m lab grade FILE`` in the student
    version names that file, as it sits in the student's folder (no path into the
    repository's instructor notebooks)."""
    commands = [m[1] for cell in read(released[name]).cells
                for m in _GRADE_COMMAND.finditer(cell.source)]
    assert commands, f"{name}: no grade command for the student"
    assert set(commands) == {released[name].name}, commands
    text = "\n".join(cell.source for cell in read(released[name]).cells)
    assert "notebooks/exercises/" not in text


def _modes(paths) -> dict[str, str]:
    return {str(p): oct(p.stat().st_mode & 0o777) for p in paths}


def test_released_files_are_mode_0644_and_new_folders_0755_whatever_the_umask(tmp_path):
    """Oracle: ``os.stat`` of what ``release`` wrote under a umask of 077 (a temporary file
    alone would give 0600): every notebook 0644, every folder it created 0755, an existing
    folder's mode left alone."""
    existing = tmp_path / "existing"
    existing.mkdir(mode=0o700)
    os.chmod(existing, 0o700)
    out = existing / "a" / "b"
    old = os.umask(0o077)
    try:
        paths = release(out)
        again = release(out)  # replacing files keeps the modes
    finally:
        os.umask(old)
    assert paths == again and len(paths) == len(GRADED) + 1  # the notebooks and RULES.md
    assert set(_modes(paths).values()) == {"0o644"}
    assert _modes([existing / "a", out]) == {str(existing / "a"): "0o755", str(out): "0o755"}
    assert oct(existing.stat().st_mode & 0o777) == "0o700"
    assert sorted(p.name for p in out.iterdir()) == sorted([*GRADED, RULES])  # no temporary file


def test_release_without_nbformat_says_which_extra_to_install(monkeypatch, capsys):
    """Oracle: the instructor extra of pyproject.toml (``kinematics-lab[instructor]``). With
    nbformat missing, ``release`` exits 2 with one line naming the package and the extra, no
    traceback."""
    import sys

    monkeypatch.setitem(sys.modules, "nbformat", None)  # import nbformat -> ModuleNotFoundError
    monkeypatch.delitem(sys.modules, "lab.grading.release")
    assert main(["release", "--out", "unused"]) == 2
    err = capsys.readouterr().err
    assert "'nbformat'" in err and "kinematics-lab[instructor]" in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not Path("unused").exists()


def test_gradescope_with_a_missing_dependency_says_which_extra_to_install(monkeypatch, capsys):
    """Oracle: as above, for ``gradescope``: a third-party module missing while building gives
    one line with the extra; a missing module of the lab itself is a bug and is raised."""
    from lab.grading import gradescope

    def missing(name):
        def build(*args, **kwargs):
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
        return build

    monkeypatch.setattr(gradescope, "build", missing("some_instructor_dependency"))
    assert main(["gradescope", "--out", "unused.zip"]) == 2
    err = capsys.readouterr().err
    assert "'some_instructor_dependency'" in err and "kinematics-lab[instructor]" in err
    monkeypatch.setattr(gradescope, "build", missing("lab.nothing"))
    with pytest.raises(ModuleNotFoundError):
        main(["gradescope", "--out", "unused.zip"])


def test_cli_zip_without_pack_is_bad_input(capsys):
    """Oracle: the CLI's contract (exit 2 on bad input): ``--zip`` is the pack's zip, so it
    needs ``--pack``; ``--out`` and ``--pack`` exclude each other (argparse exits 2)."""
    assert main(["release", "--zip"]) == 2
    assert "--pack" in capsys.readouterr().err
    with pytest.raises(SystemExit) as info:
        main(["release", "--out", "a", "--pack", "b"])
    assert info.value.code == 2


# --- the rules, once, in a shared page (issue 11, item 6)

_LINK = re.compile(r"\]\(([^)#\s]+)(?:#[^)\s]*)?\)")


def test_the_rules_page_is_shipped_beside_the_released_notebooks(released):
    """Oracle: the repository's notebooks/exercises/RULES.md, read here: release writes it beside
    the student notebooks, byte for byte, mode 0644, and returns it after the notebooks."""
    assert (EXERCISES_DIR / RULES).is_file()
    page = released[RULES]
    assert page.read_bytes() == (EXERCISES_DIR / RULES).read_bytes()
    assert oct(page.stat().st_mode & 0o777) == "0o644"
    text = page.read_text(encoding="utf-8")
    assert sum("가" <= ch <= "힣" for ch in text) > 300  # Korean, for the students
    assert "python -m lab grade" in text and "numpy" in text


@pytest.mark.parametrize("name", GRADED)
def test_every_exercise_links_the_rules_page_and_the_link_resolves(name, released):
    """Oracle: the file system beside the released notebook: each student notebook's markdown
    links RULES.md, and the link resolves in the release folder (as it does in the repository);
    the long rules paragraph is no longer repeated in the notebook."""
    student = read(released[name])
    markdown = "\n".join(c.source for c in student.cells if c.cell_type == "markdown")
    targets = [t for t in _LINK.findall(markdown) if t.endswith(RULES)]
    assert targets, f"{name}: no link to {RULES}"
    for target in targets:
        assert (released[name].parent / target).is_file(), target
        assert (EXERCISES_DIR / target).is_file(), target
    assert "**규칙 (rules)**" not in markdown


def test_a_source_folder_without_a_rules_page_releases_only_its_notebooks(tmp_path):
    """Oracle: the folder given as ``src_dir``: without RULES.md nothing but the notebooks is
    written (the page is copied when present, never invented)."""
    src = _notebook_with(tmp_path, GOOD)
    written = release(tmp_path / "out", src_dir=src)
    assert [p.name for p in written] == ["broken.ipynb"]
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["broken.ipynb"]


@pytest.mark.parametrize("name", GRADED)
def test_the_student_version_asks_for_thought_with_hints_on_demand(name, released):
    """Oracle: the released notebook's markdown (issue 11, item 6): hints are collapsed
    ``<details><summary>힌트…</summary>`` blocks (nothing shown until opened), at least one
    predict-then-check prompt is followed by its reveal cell, and the notebook ends its work
    with conceptual questions whose answers are collapsed too."""
    import notebook_style as style  # tests/ is on sys.path

    nb = read(released[name])
    markdown = [c.source for c in nb.cells if c.cell_type == "markdown"]
    hints = [m for text in markdown for m in re.findall(r"<details><summary>힌트[^<]*</summary>",
                                                         text)]
    assert hints, f"{name}: no hint on demand"
    assert all(text.count("<details>") == text.count("</details>") for text in markdown)
    assert style.predict_prompts(nb) and not style.malformed_predict_cells(nb)
    questions = style.question_cells(nb)
    assert questions and "<summary>답 보기</summary>" in nb.cells[questions[-1]].source


# --- no answers before the student acts (issue 15, item 2) ----------------------------------

#: The lab's table extraction: a call of either gives ex6's answer tables.
EXTRACTION = {"extract", "chain_from_model"}


def extraction_calls(source: str) -> list[str]:
    """The calls of EXTRACTION (as a name or an attribute) and imports of lab.extract in a
    code cell, by ``ast``."""
    masked = "\n".join("" if re.match(r"^\s*[%!]", line) else line for line in source.split("\n"))
    found = []
    for node in ast.walk(ast.parse(masked)):
        if isinstance(node, ast.Call):
            func = node.func
            name = func.id if isinstance(func, ast.Name) else getattr(func, "attr", None)
            if name in EXTRACTION:
                found.append(ast.unparse(node))
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith("lab.extract"):
            found.append(ast.unparse(node))
        elif isinstance(node, ast.Import) and any(a.name.startswith("lab.extract")
                                                  for a in node.names):
            found.append(ast.unparse(node))
    return found


def answers_left(nb, forbidden: set[str]) -> list[str]:
    """What a student would see that gives an answer away: in every code cell, a line that is
    an answer comment (``# 답``), a call of the lab's extraction, a solution-only name."""
    found = []
    for k, cell in code_cells(nb):
        found += [f"cell {k}: {line.strip()}" for line in cell.source.split("\n")
                  if re.match(r"^\s*#\s*답", line)]
        found += [f"cell {k}: {call}" for call in extraction_calls(cell.source)]
        found += [f"cell {k}: name {n}" for n in sorted(names(cell.source) & forbidden)]
    return found


def answer_after(nb, k) -> str | None:
    """The folded answer (markdown tagged ``answer``) right after the reveal at ``k``."""
    cell = nb.cells[k + 1] if k + 1 < len(nb.cells) else None
    return cell.source if cell is not None and "answer" in tags(cell) else None


def test_the_instructor_notebooks_hold_the_answers_the_test_looks_for():
    """Oracle: the instructor notebooks themselves: 17 reveals (ex1 3, ex2 4, ex3 2, ex4 2,
    ex5 3, ex6 3), each with its input hidden and its answer in a folded markdown cell right
    after it (or an answer comment that release moves there); ex6's solution cell calls
    chain_from_model, and every notebook has solution-only names; so the walks below have
    something to find."""
    counts = {}
    for name in list(GRADED)[:6]:  # ex1 … ex6 (issue 15's count); later exercises alike below
        nb = read(EXERCISES_DIR / name)
        counts[name] = len(reveals(nb))
        for k in reveals(nb):
            assert answer_after(nb, k) or answer_comment(nb.cells[k].source)[0], (name, k)
            assert nb.cells[k].metadata.get("jupyter", {}).get("source_hidden"), (name, k)
        assert solution_only_names(nb), name
        assert answers_left(nb, solution_only_names(nb)), name
    assert list(counts.values()) == [3, 4, 2, 2, 3, 3]
    ex6 = read(EXERCISES_DIR / "ex6_frame_assignment.ipynb")
    assert any(extraction_calls(c.source) for _, c in code_cells(ex6) if is_solution_cell(c))
    assert {"chain_from_model", "reveal_dh_parameters"} <= solution_only_names(ex6)


@pytest.mark.parametrize("name", GRADED)
def test_no_released_code_cell_gives_an_answer_away(name, released):
    """Oracle: ``tokenize`` and ``ast`` on every code cell of the released student notebook: no
    ``# 답`` line, no call of extract/chain_from_model (or import of lab.extract), no name that
    only the instructor's solutions use (solution blocks and solution cells, read here)."""
    forbidden = solution_only_names(read(EXERCISES_DIR / name))
    assert not answers_left(read(released[name]), forbidden)


@pytest.mark.parametrize("name", GRADED)
def test_each_reveal_is_folded_and_its_answer_follows_it_folded(name, released):
    """Oracle: the instructor's answers (its folded answer cells, or its answer comments read
    here with a regex). In the student
    version each predict prompt is followed by its reveal, input hidden (JupyterLab's
    source_hidden, Colab's form view), then by a markdown cell whose only content is a
    ``<details>`` block holding that answer's words; no answer cell anywhere else."""
    instructor, student = read(EXERCISES_DIR / name), read(released[name])
    expected = [answer_comment(instructor.cells[k].source)[0] or [answer_after(instructor, k)]
                for k in reveals(instructor)]
    got = []
    for k in reveals(student):
        reveal, answer = student.cells[k], student.cells[k + 1]
        assert reveal.metadata["jupyter"]["source_hidden"] is True
        assert reveal.metadata["cellView"] == "form" and reveal.source.startswith("#@title ")
        assert answer.cell_type == "markdown" and "answer" in tags(answer)
        text = answer.source.strip()
        assert text.startswith("<details><summary>") and text.endswith("</details>")
        assert text.count("<details>") == 1
        got.append(text)
    assert len(got) == len(expected) == sum("answer" in tags(c) for c in student.cells)
    for lines, text in zip(expected, got, strict=True):
        words = " ".join(re.sub(r"^\s*#\s*(답\s*:)?", "", line) for line in lines).split()
        assert words and all(w in text for w in words), (words, text)


def test_an_answer_comment_outside_a_reveal_is_refused(tmp_path):
    """Oracle: the rule that no answer comment reaches a student: a ``# 답:`` line in a code
    cell that is no reveal is a ValueError naming the notebook and the cell, nothing written;
    the same line opening a reveal (the cell after a predict prompt) is moved after it."""
    src = _notebook_with(tmp_path, GOOD, "x = 1\n# 답: 42\n")
    with pytest.raises(ValueError, match=r"broken\.ipynb, cell 2: line 2 is an answer comment"):
        release(tmp_path / "out", src_dir=src)
    assert not (tmp_path / "out").exists()
    nb = read(src / "broken.ipynb")
    nb.cells.insert(2, nbformat.v4.new_markdown_cell("**예측해 보세요.** x?",
                                                     metadata={"tags": ["predict"]}))
    nb.cells[3].source = "# 답: 42 입니다.\n# 정말로.\n\nprint(42)"
    nbformat.write(nb, src / "broken.ipynb")
    (path,) = release(tmp_path / "out", src_dir=src)
    student = read(path)
    assert student.cells[3].source.split("\n", 1)[1] == "print(42)"
    assert "42 입니다.\n정말로." in student.cells[4].source


def test_the_solutions_release_keeps_solutions_answers_and_solution_cells(tmp_path, capsys):
    """Oracle: the instructor notebooks, read here: ``release --solutions DIR`` writes each
    one's cells byte for byte (sources, metadata; outputs stripped), so every answer comment,
    ex6's call of chain_from_model and every solution-only name are there; the notebook
    records its exercise; the rules page comes along."""
    assert main(["release", "--solutions", str(tmp_path / "after")]) == 0
    printed = capsys.readouterr().out.split()
    written = release_solutions(tmp_path / "again")
    assert [Path(p).name for p in printed] == [p.name for p in written] == [*GRADED, RULES]
    for name, (exercise, _) in GRADED.items():
        instructor, after = read(EXERCISES_DIR / name), read(tmp_path / "after" / name)
        assert [cell_json(c) for c in after.cells] == [cell_json(c) for c in instructor.cells]
        assert after.metadata["kinematics_lab"] == {"exercise": exercise}
        assert all(answer_after(after, k) for k in reveals(instructor))  # the answers
        assert solution_only_names(instructor) <= set().union(
            *(names(c.source) for _, c in code_cells(after)))
    ex6 = read(tmp_path / "after" / "ex6_frame_assignment.ipynb")
    assert any(extraction_calls(c.source) for _, c in code_cells(ex6))
    with pytest.raises(ValueError, match="refusing to write the solution versions"):
        release_solutions(EXERCISES_DIR / "inside")
