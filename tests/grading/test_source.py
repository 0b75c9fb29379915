"""Tests for lab.grading.source: what of a submission is kept, and what is listed as dropped.

Oracles: the notebooks and files are written here by hand, so the kept functions and the exact
dropped lines (cell numbers over all cells, 1-based lines within the cell) are known; the kept
source is checked by compiling and running it here (these are our own fixtures, not student
code) and comparing rot_x with the lecture's A_x from lab.rotations. The hostile files (too
large, too deep, links, FIFOs) are generated in tmp_path; each test names its oracle.
"""

from __future__ import annotations

import contextlib
import errno
import io
import json
import math
import os
import subprocess
import sys

import nbformat
import numpy as np
import pytest

from lab.grading import source
from lab.grading.source import (
    MAX_BYTES,
    MAX_CODE_CHARS,
    MAX_DEPTH,
    Submission,
    load_submission,
)
from lab.locale import say
from lab.rotations import rot_x as lab_rot_x

pytestmark = pytest.mark.usefixtures("english")  # they read the English feedback

#: Under mutation testing (``make mutation``, mutmut sets MUTANT_UNDER_TEST), the mutated
#: module cannot be its own parsing process (it imports mutmut, which ``python -I -S`` does not
#: see), so :func:`_parse_here_under_mutmut` runs the parsing process's code in this process.
UNDER_MUTMUT = "MUTANT_UNDER_TEST" in os.environ
#: The tests that need the parsing process itself: nesting beyond Python's parser (in this
#: process a RecursionError inside ``ast`` can break every later parse, python/cpython#106905),
#: and parses from 8 threads at once (each parsing process writes its own stdout).
NEEDS_ITS_OWN_PROCESS = ("test_a_too_deep_cell_is_dropped_and_the_others_kept",
                         "test_a_too_deep_py_file_is_a_clear_error",
                         "test_no_two_threads_parse_at_once")


def _parse_here(argv: list[str]) -> tuple[int, str]:
    """The parsing process's code (``_parse_in_this_process``) run in this process: its return
    value and what it wrote on stdout."""
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        code = source._parse_in_this_process(argv)
    return code, out.getvalue()


@pytest.fixture(autouse=True)
def _parse_here_under_mutmut(request, monkeypatch):
    """Only under mutmut: ``load_submission``'s child process replaced by its code
    (``_parse_in_this_process``, its limits left out) run here; the reply is the same JSON."""
    if not UNDER_MUTMUT:
        return
    if request.node.originalname in NEEDS_ITS_OWN_PROCESS:
        pytest.skip("needs the parsing process (not run under mutation testing)")
    import resource
    import types

    def run(cmd, **kwargs):
        return subprocess.CompletedProcess(cmd, 0, _parse_here(cmd[-2:])[1].encode(), b"")

    monkeypatch.setattr(resource, "setrlimit", lambda *args: None)
    monkeypatch.setattr(source, "subprocess", types.SimpleNamespace(
        run=run, DEVNULL=subprocess.DEVNULL, TimeoutExpired=subprocess.TimeoutExpired))

ROT_X = """\
def rot_x(alpha):
    c, s = np.cos(alpha), np.sin(alpha)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
"""


def _notebook(tmp_path, cells):
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_markdown_cell(src[3:]) if src.startswith("md:") else
        nbformat.v4.new_code_cell(src)
        for src in cells
    ]
    path = tmp_path / "submission.ipynb"
    nbformat.write(nb, path)
    return path


def _run(sub: Submission) -> dict:
    namespace: dict = {}
    exec(compile(sub.source, "<kept>", "exec"), namespace)
    return namespace


def test_notebook_keeps_definitions_and_lists_what_it_drops(tmp_path):
    path = _notebook(
        tmp_path,
        [
            "md:# Exercise 1",  # cell 1
            "%matplotlib inline\nimport numpy as np\n!pip install scipy",  # cell 2
            "L = 0.4\nPI = np.pi\nAXES = (1, 2)\nZ = np.zeros(3)\nSQ = [i * i for i in AXES]",
            ROT_X + "\nprint(rot_x(0.1))\n",  # cell 4
            "import matplotlib.pyplot as plt\nplt.plot([0, 1], [0, 1])",  # cell 5
            "def broken(:\n    pass",  # cell 6
            'if __name__ == "__main__":\n    print(rot_x(0.2))',  # cell 7
            "class Helper:\n    pass\n\nrot_x?\nfiles = !ls\nrot_x(0.3)",  # cell 8
            "%%bash\necho hello",  # cell 9
            "from __future__ import annotations\n\ndef rot_y(beta: float):\n    return beta",
        ],
    )
    sub = load_submission(path)
    assert sub.path == path
    assert sub.functions == ("rot_x", "rot_y")
    assert sub.dropped == (
        "cell 2, line 1: %matplotlib inline (a magic)",
        "cell 2, line 3: !pip install scipy (a shell command)",
        "cell 3, line 4: Z = np.zeros(3) (a top-level statement)",
        "cell 3, line 5: SQ = [i * i for i in AXES] (a top-level statement)",
        "cell 4, line 5: print(rot_x(0.1)) (a top-level statement)",
        "cell 5, line 2: plt.plot([0, 1], [0, 1]) (a top-level statement)",
        "cell 6: SyntaxError: invalid syntax at line 1 (cell skipped)",
        'cell 7, line 1: if __name__ == "__main__": (an if __name__ == "__main__" block)',
        "cell 8, line 4: rot_x? (a help request)",
        "cell 8, line 5: files = !ls (a magic)",
        "cell 8, line 6: rot_x(0.3) (a top-level statement)",
        "cell 9, line 1: %%bash (a cell magic; cell skipped)",
    )
    # The kept code is valid Python: the __future__ import moved to the top, constants kept.
    assert sub.source.startswith("from __future__ import annotations\n")
    ns = _run(sub)
    assert ns["L"] == 0.4 and ns["PI"] == np.pi and ns["AXES"] == (1, 2)
    assert "Z" not in ns and "SQ" not in ns and "plt" not in ns and "Helper" in ns
    # matplotlib is not in the student runtime (the standard library and numpy): left out
    assert sub.excluded == ("cell 5, line 1: import matplotlib.pyplot as plt",)
    assert sub.excluded_names == ("plt",)
    np.testing.assert_allclose(ns["rot_x"](0.7), lab_rot_x(0.7), atol=1e-15)


def test_a_python_cell_magic_keeps_its_body(tmp_path):
    path = _notebook(tmp_path, ["%%time\nimport numpy as np\n" + ROT_X])
    sub = load_submission(path)
    assert sub.functions == ("rot_x",)
    assert sub.dropped == ("cell 1, line 1: %%time (a cell magic; its body is kept)",)


def test_a_percent_line_inside_a_string_is_not_a_magic(tmp_path):
    code = 'import numpy as np\nDOC = """\n%not a magic\n"""\n' + ROT_X
    sub = load_submission(_notebook(tmp_path, [code]))
    assert sub.dropped == ()
    assert _run(sub)["DOC"] == "\n%not a magic\n"


def test_a_redefinition_in_a_later_cell_wins_as_in_the_notebook(tmp_path):
    first = "import numpy as np\ndef rot_x(alpha):\n    return np.zeros((3, 3))"
    sub = load_submission(_notebook(tmp_path, [first, ROT_X]))
    assert sub.functions == ("rot_x",)
    np.testing.assert_allclose(_run(sub)["rot_x"](0.3), lab_rot_x(0.3), atol=1e-15)


def test_py_file(tmp_path):
    path = tmp_path / "submission.py"
    path.write_text(
        '"""My submission."""\n'  # line 1: a docstring, kept silently
        "import numpy as np\n"
        "L: float = 0.4\n"
        + ROT_X  # lines 4-6
        + "print(rot_x(L))\n"  # line 7
        "np.set_printoptions(precision=3)\n"  # line 8
        "L += 1\n"  # line 9
        "np.pi = 3\n"  # line 10: not a plain name
        "if __name__ == '__main__':\n"  # line 11
        "    rot_x(0.1)\n"
    )
    sub = load_submission(path)
    assert sub.functions == ("rot_x",)
    assert sub.dropped == (
        "line 7: print(rot_x(L)) (a top-level statement)",
        "line 8: np.set_printoptions(precision=3) (a top-level statement)",
        "line 9: L += 1 (a top-level statement)",
        "line 10: np.pi = 3 (a top-level statement)",
        "line 11: if __name__ == '__main__': (an if __name__ == \"__main__\" block)",
    )
    ns = _run(sub)
    assert ns["L"] == 0.4 and ns["__doc__"] == "My submission."
    np.testing.assert_allclose(ns["rot_x"](0.3), lab_rot_x(0.3), atol=1e-15)


def test_py_file_with_a_syntax_error_keeps_nothing(tmp_path):
    path = tmp_path / "submission.py"
    path.write_text("import numpy as np\ndef rot_x(alpha)\n    return alpha\n")
    sub = load_submission(path)
    assert sub.functions == () and sub.source == ""
    assert len(sub.dropped) == 1
    assert sub.dropped[0].startswith("SyntaxError: ") and sub.dropped[0].endswith(
        "at line 2 (file skipped)"
    )


def test_long_statements_are_shortened(tmp_path):
    path = tmp_path / "submission.py"
    path.write_text("print(" + "1 + " * 40 + "1)\n")
    (line,) = load_submission(path).dropped
    assert line.startswith("line 1: print(1 + 1 + ") and "… (a top-level statement)" in line
    assert len(line) < 100


def test_bad_paths(tmp_path):
    with pytest.raises(ValueError, match="no such submission"):
        load_submission(tmp_path / "missing.ipynb")
    with pytest.raises(ValueError, match="not a file"):
        load_submission(tmp_path)
    (tmp_path / "answer.txt").write_text("def rot_x(a): pass\n")
    with pytest.raises(ValueError, match=r"'\.txt'"):
        load_submission(tmp_path / "answer.txt")
    (tmp_path / "noext").write_text("x = 1\n")
    with pytest.raises(ValueError, match="no suffix"):
        load_submission(tmp_path / "noext")
    (tmp_path / "bad.ipynb").write_text("{not json")
    with pytest.raises(ValueError, match="not a notebook"):
        load_submission(tmp_path / "bad.ipynb")
    (tmp_path / "list.ipynb").write_text(json.dumps({"worksheets": []}))
    with pytest.raises(ValueError, match="no list of cells"):
        load_submission(tmp_path / "list.ipynb")


# ---------------------------------------------------------------------------- hostile files


def _py(tmp_path, text, name="submission.py"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_a_file_over_the_size_cap_is_refused_before_parsing(tmp_path):
    """Oracle: the cap and the file's size, both in the message (a sparse file: nothing
    written); a notebook's message says how to shrink it."""
    for name in ("big.py", "big.ipynb"):
        with open(tmp_path / name, "wb") as f:
            f.truncate(MAX_BYTES + 1)
        with pytest.raises(ValueError) as info:
            load_submission(tmp_path / name)
        message = str(info.value)
        assert f"{name} is {MAX_BYTES + 1} bytes" in message and str(MAX_BYTES) in message
        assert ("clear the notebook's outputs" in message) == name.endswith(".ipynb")


def test_code_over_the_code_cap_is_refused(tmp_path):
    """Oracle: the count of characters written, named in the message with the cap."""
    text = "x = 1\n" * (MAX_CODE_CHARS // 6 + 1)
    with pytest.raises(ValueError, match=f"holds {len(text)} characters of code; the grader "
                       f"parses at most {MAX_CODE_CHARS}"):
        load_submission(_py(tmp_path, text))


@pytest.mark.parametrize("text", ["[" * 200_000, '{"cells": ' + '{"a": ' * 100_000])
def test_deeply_nested_notebook_json_is_a_clear_error(tmp_path, text):
    """Oracle: the message; never a RecursionError."""
    path = tmp_path / "deep.ipynb"
    path.write_text(text)
    with pytest.raises(ValueError, match=r"deep\.ipynb is not a notebook the grader can read: its "
                       "JSON is nested too deeply"):
        load_submission(path)


DEEP = {
    "unary minus": "X = " + "-" * 60_000 + "1",
    "attributes": "X = a" + ".b" * 30_000,
    "calls": "X = f" + "()" * 20_000,
    "sums": "X = " + "1 + " * 15_000 + "1",
    "subscripts": "X = a" + "[0]" * 20_000,
}


@pytest.mark.parametrize("kind", sorted(DEEP))
def test_a_too_deep_cell_is_dropped_and_the_others_kept(tmp_path, kind):
    """Oracle: the notebook written here: cell 2 is ~60 KB nested beyond Python's parser, cells
    1 and 3 are ordinary; the deep cell is dropped with its reason, rot_x and rot_y are kept."""
    path = _notebook(tmp_path, ["import numpy as np\n" + ROT_X, DEEP[kind],
                                "def rot_y(beta):\n    return beta"])
    sub = load_submission(path)
    assert sub.functions == ("rot_x", "rot_y")
    assert sub.dropped == ("cell 2: nested too deeply for Python's parser (cell skipped)",)
    np.testing.assert_allclose(_run(sub)["rot_x"](0.4), lab_rot_x(0.4), atol=1e-15)


@pytest.mark.parametrize("kind", sorted(DEEP))
def test_a_too_deep_py_file_is_a_clear_error(tmp_path, kind):
    """Oracle: the message naming the file; a .py is one unit, so nothing of it is gradable."""
    with pytest.raises(ValueError, match=r"submission\.py cannot be graded: nested too deeply"):
        load_submission(_py(tmp_path, ROT_X + DEEP[kind] + "\n"))


def test_too_many_parentheses_is_a_syntax_error(tmp_path):
    """Oracle: Python's own rule (at most 200 nested parentheses): the cell is dropped as any
    syntax error is, the other cells kept."""
    sub = load_submission(_notebook(tmp_path, [ROT_X, "X = " + "(" * 30_000 + ")" * 30_000]))
    assert sub.functions == ("rot_x",)
    assert sub.dropped == ("cell 2: SyntaxError: too many nested parentheses at line 1 "
                           "(cell skipped)",)


def test_nesting_is_kept_up_to_the_limit_and_dropped_beyond(tmp_path):
    """Oracle: the depth by construction: ``X = -…-1`` with k minus signs is k + 2 levels deep
    (the Assign, k UnaryOps, the constant): k = MAX_DEPTH - 2 is kept (and evaluates to 1 for
    an even k), one more is dropped with the limit named."""
    k = MAX_DEPTH - 2
    assert k % 2 == 0
    sub = load_submission(_py(tmp_path, f"X = {'-' * k}1\nY = {'-' * (k + 1)}1\n"))
    assert _run(sub)["X"] == 1 and "Y" not in _run(sub)
    assert sub.dropped == (f"line 2: Y = {'-' * 55}… (nested more than {MAX_DEPTH} levels "
                           f"deep, the grader's limit)",)


def test_a_constant_too_long_to_write_out_is_dropped(tmp_path):
    """Oracle: Python's limit on int -> str (sys.get_int_max_str_digits): a 20 000-digit hex
    constant parses but cannot be re-emitted; it is dropped, the function kept."""
    sub = load_submission(_py(tmp_path, ROT_X + "X = 0x" + "f" * 20_000 + "\n"))
    assert sub.functions == ("rot_x",)
    (line,) = sub.dropped
    assert line.startswith("line 4: X = 0xfff") and line.endswith(
        "(a number too long for the grader to write out)")


def test_a_null_byte_skips_its_cell(tmp_path):
    """Oracle: Python refuses source with a null byte; the cell is dropped, named."""
    sub = load_submission(_notebook(tmp_path, [ROT_X, "X = 1\0"]))
    assert sub.functions == ("rot_x",)
    (line,) = sub.dropped
    assert line.startswith("cell 2: ") and "null bytes" in line and line.endswith("(cell skipped)")


def test_links_and_fifos_are_not_read(tmp_path):
    """Oracle: the file types made here: a symbolic link is refused by its own name (the
    target is never read), a FIFO is "not a file" (and opening it does not block)."""
    target = _py(tmp_path, ROT_X, "target.py")
    (tmp_path / "link.py").symlink_to(target)
    with pytest.raises(ValueError, match=r"link\.py is a symbolic link"):
        load_submission(tmp_path / "link.py")
    os.mkfifo(tmp_path / "fifo.py")
    with pytest.raises(ValueError, match="not a file"):
        load_submission(tmp_path / "fifo.py")


def test_many_dropped_statements_are_each_listed(tmp_path):
    """Oracle: the count written: 20 000 dropped calls, each listed with its own line number
    (the snippets come from one split of the code, not one per statement)."""
    sub = load_submission(_py(tmp_path, "f()\n" * 20_000))
    assert len(sub.dropped) == 20_000
    assert sub.dropped[-1] == "line 20000: f() (a top-level statement)"


def test_snippets_count_lines_as_python_does(tmp_path):
    """Oracle: Python's line numbering: a form feed or U+2028 inside a string does not end a
    line, so the dropped statement after it is quoted from its own line."""
    sub = load_submission(_py(tmp_path, 'S = "a\x0cb\u2028c"\nprint(S)\n'))
    assert sub.dropped == ("line 2: print(S) (a top-level statement)",)


# -------------------------------------------------------------------------- cells that do not parse


def test_a_cell_that_does_not_parse_is_recorded_with_its_number_and_first_line(tmp_path):
    """Oracle: the notebook written here. The broken cell is the 4th from the top (a markdown
    cell counts, as Jupyter stands them; execution counts play no part), its first line is
    ``def rot_x(alpha):``, Python's error is the unclosed parenthesis of its line 3; it defines
    rot_x and helper, of which only helper is defined again elsewhere."""
    broken = ROT_X.replace("[0.0, s, c]])", "[0.0, s, c]]") + "\ndef helper():\n    pass\n"
    path = _notebook(tmp_path, ["md:# Exercise 1", "import numpy as np",
                                "def helper():\n    return 1", broken, "def rot_y(b):\n    pass"])
    sub = load_submission(path)
    assert sub.functions == ("helper", "rot_y")
    (cell,) = sub.broken
    assert (cell.cell, cell.where, cell.first_line) == (4, "cell 4", "def rot_x(alpha):")
    assert cell.reason == "SyntaxError: '(' was never closed at line 3"
    assert (cell.line, cell.text) == (3, "return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], "
                                         "[0.0, s, c]]")
    assert cell.defines == ("rot_x", "helper") and cell.missing == ("rot_x",)
    assert "cell 4: SyntaxError: '(' was never closed at line 3 (cell skipped)" in sub.dropped


def test_a_py_that_does_not_parse_is_one_broken_file(tmp_path):
    """Oracle: the file written here: no cell number (``the file``), the first line quoted,
    every function it would define missing."""
    path = tmp_path / "student.py"
    path.write_text("import numpy as np\n\ndef rot_x(a):\n    return np.eye(3\n\ndef rot_y(b):\n"
                    "    return 1\n")
    (cell,) = load_submission(path).broken
    assert (cell.cell, cell.where, cell.first_line) == (None, "the file", "import numpy as np")
    assert cell.missing == ("rot_x", "rot_y") and cell.reason.startswith("SyntaxError")


def test_a_cell_with_magics_that_parses_once_they_are_blanked_is_not_broken(tmp_path):
    """Oracle: the cell written here parses once its magic line is blanked: nothing broken."""
    sub = load_submission(_notebook(tmp_path, ["%matplotlib inline\n" + ROT_X]))
    assert sub.broken == () and sub.functions == ("rot_x",)


# ---------------------------------------------------------------------------- recorded exercise


def _with_metadata(tmp_path, metadata, name="submission.ipynb"):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(ROT_X)]
    nb.metadata.update(metadata)
    path = tmp_path / name
    path.write_text(json.dumps(nb))
    return path


@pytest.mark.parametrize("metadata, exercises, note", [
    ({"kinematics_lab": {"exercise": 1}}, (1,), None),  # what release writes
    ({"kinematics_lab": {"exercise": [3, 1, 3]}}, (1, 3), None),
    ({}, None, None),
    ({"kinematics_lab": {"exercise": "1"}}, None, "records no exercise number"),
    ({"kinematics_lab": {"exercise": True}}, None, "records no exercise number"),
    ({"kinematics_lab": {"exercise": -2}}, None, "records no exercise number"),
    ({"kinematics_lab": {"exercise": []}}, None, "records no exercise number"),
    ({"kinematics_lab": {"exercise": list(range(100))}}, None, "records no exercise number"),
    ({"kinematics_lab": "ex1"}, None, "records no exercise number"),
])
def test_the_exercise_a_notebook_records_in_its_metadata(tmp_path, metadata, exercises, note):
    """Oracle: the metadata written here, in release's format ``{"kinematics_lab":
    {"exercise": N}}`` (or a list of N): whole numbers ≥ 0 only; anything else is no record,
    with a note saying so."""
    sub = load_submission(_with_metadata(tmp_path, metadata))
    assert sub.exercises == exercises
    assert (sub.exercises_note is None) if note is None else (note in sub.exercises_note)
    assert sub.functions == ("rot_x",)


def test_a_py_records_no_exercise(tmp_path):
    """Oracle: a .py has no metadata."""
    path = tmp_path / "student.py"
    path.write_text(ROT_X)
    sub = load_submission(path)
    assert sub.exercises is None and sub.exercises_note is None


def test_no_two_threads_parse_at_once(tmp_path, monkeypatch):
    """Oracle: a counter of the parses running at once, inside ``ast.parse`` (which waits a
    moment, so that unguarded threads would overlap): at most one, for load_submission and the
    grader's scan of the checks run from 8 threads, as in a class run. CPython 3.11 can fail two
    parses at once with "SystemError: AST constructor recursion depth mismatch"
    (python/cpython#106905)."""
    import ast
    import threading
    import time
    from concurrent.futures import ThreadPoolExecutor

    from lab.grading import grader

    real, lock, state = ast.parse, threading.Lock(), {"now": 0, "most": 0}

    def parse(*args, **kwargs):
        with lock:
            state["now"] += 1
            state["most"] = max(state["most"], state["now"])
        time.sleep(0.002)
        try:
            return real(*args, **kwargs)
        finally:
            with lock:
                state["now"] -= 1

    monkeypatch.setattr(ast, "parse", parse)
    path = tmp_path / "student.py"
    path.write_text("import numpy as np\n\n" + ROT_X)
    checks = tmp_path / "checks"
    checks.mkdir()
    (checks / "test_ex1_a.py").write_text("def test_a(student):\n    student.call('rot_x')\n")

    def work(k):
        if k % 2:
            (checks / "test_ex1_a.py").touch()  # a changed file: the scan parses again
            return grader.exercise_functions(checks)
        return load_submission(path).functions

    with ThreadPoolExecutor(8) as pool:
        results = list(pool.map(work, range(32)))
    assert state["most"] == 1
    assert results[0] == ("rot_x",) and results[1] == {1: frozenset({"rot_x"})}


def test_imports_outside_the_student_runtime_are_left_out(tmp_path):
    """Oracle: the student runtime is the standard library (sys.stdlib_module_names) and numpy:
    every other top-level import is listed in ``excluded`` by cell and line (not in
    ``dropped``), the names it would bind in ``excluded_names``; the modules of the runtime in
    the same statement are kept."""
    sub = load_submission(_notebook(tmp_path, [
        "md:# 연습",
        "import numpy as np\nimport lab\nfrom lab.rotations import rot_x as A_x\n"
        "import os, mujoco\nfrom numpy.linalg import norm\nimport matplotlib.pyplot as plt",
        "from IPython.display import display\nimport ipywidgets as w\nfrom . import helper\n"
        "import scipy.linalg\nfrom math import pi\nfrom lab import *\n" + ROT_X,
    ]))
    assert sub.excluded == (
        "cell 2, line 2: import lab",
        "cell 2, line 3: from lab.rotations import rot_x as A_x",
        "cell 2, line 4: import os, mujoco",
        "cell 2, line 6: import matplotlib.pyplot as plt",
        "cell 3, line 1: from IPython.display import display",
        "cell 3, line 2: import ipywidgets as w",
        "cell 3, line 3: from . import helper",
        "cell 3, line 4: import scipy.linalg",
        "cell 3, line 6: from lab import *",
    )
    assert sub.excluded_names == ("lab", "A_x", "mujoco", "plt", "display", "w", "helper",
                                  "scipy")
    assert sub.dropped == () and sub.functions == ("rot_x",)
    ns = _run(sub)  # runs here without lab, mujoco, IPython: only what the runtime has
    assert {"np", "os", "norm", "pi"} <= set(ns) and not {"lab", "A_x", "mujoco", "plt"} & set(ns)
    np.testing.assert_allclose(ns["rot_x"](0.3), lab_rot_x(0.3), atol=1e-15)


# ---------------------------------------------------------------------------- what is kept
# Oracle: the module doc's rules (kept: imports, definitions, constant assignments to plain
# names, no-ops; dropped, each listed: everything else), on code written here. A dropped
# statement never runs when the kept code is imported.

STATEMENT = "(a top-level statement)"
MAIN = '(an if __name__ == "__main__" block)'


def test_an_annotated_assignment_with_a_call_is_dropped_and_never_runs(tmp_path):
    """``X: T = call()`` is not a constant (a call): dropped and listed; importing the kept
    code does not make the call (the marker file is not created). An annotation alone and an
    annotated constant are kept."""
    marker = tmp_path / "ran"
    sub = load_submission(_py(tmp_path, (
        "import pathlib\n"
        f"P: object = pathlib.Path({str(marker)!r}).touch()\n"
        "Q: int\n"
        "R: float = 0.5\n"
        "S: tuple = (1, (2, 3))\n"
    )))
    (line,) = sub.dropped
    assert line.startswith("line 2: P: object = pathlib.Path(") and line.endswith(STATEMENT)
    ns = _run(sub)
    assert not marker.exists()
    assert "P" not in ns and ns["R"] == 0.5 and ns["S"] == (1, (2, 3))
    assert set(ns["__annotations__"]) == {"Q", "R", "S"}


@pytest.mark.parametrize("code", [
    "F = lambda x: x",
    "G: object = lambda: 0",
    "H = (1, lambda: 2)",
    "I = [k for k in range(3)]",
    "J = {k for k in range(3)}",
    "K = {k: k for k in range(3)}",
    "M = tuple(k for k in range(3))",
    "N = sum(k for k in ())",
    "O = (n := 3)",
    "U = np.zeros(3)",
    "V, W = divmod(7, 2)",
])
def test_a_value_that_computes_is_dropped(tmp_path, code):
    """A lambda, a comprehension, a generator, ``:=`` or a call anywhere in the value: not a
    constant; the assignment is dropped and listed, the name left undefined."""
    sub = load_submission(_py(tmp_path, "import numpy as np\n" + code + "\n" + ROT_X))
    assert sub.dropped == (f"line 2: {code} {STATEMENT}",)
    name = code.split("=")[0].split(":")[0].split(",")[0].strip()
    assert name not in _run(sub)
    assert sub.functions == ("rot_x",)


@pytest.mark.parametrize("code, names", [
    ("A, B = 1, 2", {"A": 1, "B": 2}),
    ("[C, D] = 3, 4", {"C": 3, "D": 4}),
    ("E, *F = 1, 2, 3", {"E": 1, "F": [2, 3]}),
    ("G = H = -5.5", {"G": -5.5, "H": -5.5}),
    ("(I, (J, K)) = (1, (2, 3))", {"I": 1, "J": 2, "K": 3}),
    ("L = np.pi / 2", {"L": math.pi / 2}),
    ("M = {'a': [1, 2]}", {"M": {"a": [1, 2]}}),
])
def test_constants_to_plain_names_are_kept(tmp_path, code, names):
    sub = load_submission(_py(tmp_path, "import math\nimport numpy as np\n" + code + "\n"))
    assert sub.dropped == ()
    ns = _run(sub)
    assert {k: ns[k] for k in names} == names


@pytest.mark.parametrize("code", ["X.y = 1", "X[0] = 1", "A = X.y = 1", "A, X[0] = 1, 2",
                                  "X.y: int = 1", "A += 1", "del A"])
def test_assignments_to_anything_but_plain_names_are_dropped(tmp_path, code):
    sub = load_submission(_py(tmp_path, "X = [0]\nA = 0\n" + code + "\n"))
    assert sub.dropped == (f"line 3: {code} {STATEMENT}",)
    assert _run(sub)["X"] == [0] and _run(sub)["A"] == 0


@pytest.mark.parametrize("test, main", [
    ('__name__ == "__main__"', True),
    ("'__main__' == __name__", True),
    ('__name__ != "__main__"', False),
    ('__name__ == "__main"', False),
    ('name == "__main__"', False),
    ('__name__ == "__main__" or X', False),
    ('__name__ == "__main__" == X', False),
    ('__name__ == __name__', False),
    ('"__main__" == "__main__"', False),
    ('__name__ is "__main__"', False),
])
def test_the_main_guard_is_named_as_such(tmp_path, test, main):
    """Only ``if __name__ == "__main__":`` (either side) is a main guard; any other ``if`` is
    a top-level statement. Either way the block is dropped and never runs."""
    code = f"X = 1\nif {test}:\n    X = 2\n"
    sub = load_submission(_py(tmp_path, code))
    assert sub.dropped == (f"line 2: if {test}: {MAIN if main else STATEMENT}",)
    assert _run(sub)["X"] == 1


@pytest.mark.parametrize("line, why", [
    ("  %matplotlib inline", "(a magic)"),
    ("\t%time rot_x(0.1)", "(a magic)"),
    ("    !ls -l", "(a shell command)"),
    ("  files = !ls", "(a magic)"),
    ("  t = %timeit rot_x(0.1)", "(a magic)"),
    ("  rot_x?", "(a help request)"),
    ("  ??np.cos", "(a help request)"),
])
def test_indented_magics_are_dropped_and_the_cell_kept(tmp_path, line, why):
    """IPython runs a magic, a shell line or a help request written with indentation too; each
    is dropped and named, and the rest of the cell is kept."""
    sub = load_submission(_notebook(tmp_path, ["import numpy as np\n" + line + "\n" + ROT_X]))
    assert sub.dropped == (f"cell 1, line 2: {line.strip()} {why}",)
    assert sub.functions == ("rot_x",) and sub.broken == ()


@pytest.mark.parametrize("value, exercises", [
    (0, (0,)),
    (10**6, (10**6,)),
    (10**6 + 1, None),
    (-1, None),
    (1.0, None),
    (None, None),
    ([2, True], None),
    ([2, "3"], None),
    (list(range(32)), tuple(range(32))),
    (list(range(33)), None),
])
def test_the_recorded_exercise_numbers_are_bounded(tmp_path, value, exercises):
    """Oracle: the module doc (a whole number from 0 to 1 000 000, or a list of at most 32
    such numbers; anything else records nothing, with a note)."""
    sub = load_submission(_with_metadata(tmp_path, {"kinematics_lab": {"exercise": value}}))
    assert sub.exercises == exercises
    assert (sub.exercises_note is None) is (exercises is not None)


def test_a_record_without_the_exercise_key_records_nothing(tmp_path):
    sub = load_submission(_with_metadata(tmp_path, {"kinematics_lab": {"exercises": 1}}))
    assert sub.exercises is None and "records no exercise number" in sub.exercises_note


@pytest.mark.parametrize("first, why", [
    ("%%bash", "a cell magic; cell skipped"),
    ("%%", "a cell magic; cell skipped"),            # a cell magic with no name
    ("  %%bash", "a cell magic; cell skipped"),      # indented
    ("%% time", "a cell magic; its body is kept"),   # the name after a space
])
def test_a_cell_magic_is_named_by_its_first_line(tmp_path, first, why):
    """Oracle: the module doc (a cell magic drops its cell, except the Python ones such as
    %%time, whose body is kept); the other cells are graded either way."""
    sub = load_submission(_notebook(tmp_path, [first + "\nX = 1", "import numpy as np\n" + ROT_X]))
    assert sub.dropped == (f"cell 1, line 1: {first.strip()} ({why})",)
    assert sub.functions == ("rot_x",)
    assert ("X" in _run(sub)) is why.endswith("kept")


def test_a_py_that_starts_with_a_cell_magic_is_skipped_whole(tmp_path):
    sub = load_submission(_py(tmp_path, "%%bash\necho hello\n" + ROT_X))
    assert sub.dropped == ("line 1: %%bash (a cell magic; file skipped)",)
    assert sub.functions == () and sub.source == ""


def test_the_body_of_a_python_cell_magic_is_parsed_as_written(tmp_path):
    """The body after %%time is the cell's code from its second line on: a first body line
    that starts with a bracket is an expression statement of its own (dropped as such)."""
    sub = load_submission(_notebook(tmp_path, ["%%time\n(1, 2)\nY = 3"]))
    assert sub.dropped == ("cell 1, line 1: %%time (a cell magic; its body is kept)",
                           f"cell 1, line 2: (1, 2) {STATEMENT}")
    assert _run(sub)["Y"] == 3


def test_a_list_of_one_exercise_and_the_note_names_the_key(tmp_path):
    """Oracle: the module doc (a number or a list of numbers): [5] records exercise 5; a
    record that is no number says which metadata key it read."""
    sub = load_submission(_with_metadata(tmp_path, {"kinematics_lab": {"exercise": [5]}}))
    assert sub.exercises == (5,) and sub.exercises_note is None
    sub = load_submission(_with_metadata(tmp_path, {"kinematics_lab": {"exercise": "five"}}))
    assert '"kinematics_lab"' in sub.exercises_note


# ------------------------------------------- every refusal names the file and says why, exactly
#
# Oracle: the English catalog's message for that failure (lab/locale/en, the words an
# instructor reads), filled with the file's own name or path and the reason found here
# independently (os.strerror, the decoder's and json's own errors).



def _en(key, **fields):
    return say(f"report.source.{key}", lang="en", **fields)


def _refusal(path) -> str:
    with pytest.raises(ValueError) as info:
        load_submission(path)
    return str(info.value)


def test_each_refusal_is_the_catalogs_message_for_it(tmp_path):
    gone = tmp_path / "gone.py"
    assert _refusal(gone) == _en("no_such", path=str(gone))
    plain = _py(tmp_path, "X = 1\n", "plain.py")
    assert _refusal(plain / "x.py") == _en("cannot_read", path=str(plain / "x.py"),
                                           why=os.strerror(errno.ENOTDIR))
    folder = tmp_path / "folder.py"
    folder.mkdir()
    assert _refusal(folder) == _en("not_a_file", path=str(folder))
    link = tmp_path / "link.py"
    link.symlink_to(plain)
    assert _refusal(link) == _en("link", path=str(link))
    text = _py(tmp_path, "X = 1\n", "answer.txt")
    assert _refusal(text) == _en("bad_suffix", name="answer.txt", suffix="'.txt'")
    bare = _py(tmp_path, "X = 1\n", "answer")
    assert _refusal(bare) == _en("bad_suffix", name="answer", suffix=_en("no_suffix"))
    latin = tmp_path / "latin.py"
    latin.write_bytes(b"X = '\xff'\n")
    with pytest.raises(UnicodeDecodeError) as decoding:
        latin.read_bytes().decode("utf-8")
    detail = str(decoding.value)
    assert _refusal(latin) == _en("not_utf8", name="latin.py", detail=detail)
    broken = _py(tmp_path, "{not json", "broken.ipynb")
    with pytest.raises(json.JSONDecodeError) as decoding:
        json.loads("{not json")
    detail = str(decoding.value)
    assert _refusal(broken) == _en("invalid_json", name="broken.ipynb", detail=detail)
    for body in ("[]", '{"cells": {}}'):
        listless = _py(tmp_path, body, "listless.ipynb")
        assert _refusal(listless) == _en("no_cells", name="listless.ipynb")


def test_check_submission_file_says_the_same_in_this_process(tmp_path):
    """The grader's own check (run here, not in the parsing process) raises the same texts."""
    gone = tmp_path / "gone.ipynb"
    with pytest.raises(ValueError) as info:
        source.check_submission_file(gone)
    assert str(info.value) == _en("no_such", path=str(gone))


def test_the_limits_are_inclusive_and_their_messages_exact(tmp_path):
    """MAX_BYTES and MAX_CODE_CHARS are the most allowed: exactly that much passes the cap
    (a .py of MAX_BYTES then holds too much code; a notebook of MAX_BYTES, mostly outputs, is
    graded), one more is refused with the numbers and, for a notebook, the hint."""
    code = "X = 1\n"
    pad = MAX_CODE_CHARS - len(code)
    exact = _py(tmp_path, code + "#" * (pad - 1) + "\n", "exact.py")
    assert load_submission(exact).source == "X = 1\n"
    over = _py(tmp_path, code + "#" * pad + "\n", "over.py")
    assert _refusal(over) == _en("too_much_code", name="over.py", chars=MAX_CODE_CHARS + 1,
                                 limit=MAX_CODE_CHARS)
    big = _py(tmp_path, "#" * MAX_BYTES, "big.py")
    assert _refusal(big) == _en("too_much_code", name="big.py", chars=MAX_BYTES,
                                limit=MAX_CODE_CHARS)
    bigger = _py(tmp_path, "#" * (MAX_BYTES + 1), "bigger.py")
    assert _refusal(bigger) == _en("too_large", name="bigger.py", size=MAX_BYTES + 1,
                                   limit=MAX_BYTES, hint="")
    nb = {"cells": [{"cell_type": "code", "source": code, "metadata": {}, "outputs": [],
                     "execution_count": None}], "metadata": {"pad": ""}, "nbformat": 4,
          "nbformat_minor": 5}
    filler = MAX_BYTES - len(json.dumps(nb))
    nb["metadata"]["pad"] = "x" * filler
    notebook = tmp_path / "outputs.ipynb"
    notebook.write_text(json.dumps(nb))
    assert notebook.stat().st_size == MAX_BYTES
    assert load_submission(notebook).source == "X = 1\n"
    nb["metadata"]["pad"] += "x"
    notebook.write_text(json.dumps(nb))
    assert _refusal(notebook) == _en("too_large", name="outputs.ipynb", size=MAX_BYTES + 1,
                                     limit=MAX_BYTES, hint=_en("clear_outputs"))


# ---------------------------------------------------------- the parsing process and its reply


def test_the_parsing_process_is_isolated_and_bounded(tmp_path, monkeypatch):
    """The docstring's contract: ``python -I -S -B`` running this module on the path, no
    stdin, its output captured, the time limit set."""
    seen = []
    real = source.subprocess.run

    def spy(cmd, **kwargs):
        seen.append((cmd, kwargs))
        return real(cmd, **kwargs)

    monkeypatch.setattr(source.subprocess, "run", spy)
    path = _py(tmp_path, ROT_X)
    load_submission(path)
    assert seen == [([sys.executable, "-I", "-S", "-B", source._THIS_FILE, str(path)],
                     {"stdin": subprocess.DEVNULL, "capture_output": True,
                      "timeout": source.PARSE_LIMITS["seconds"]})]


def test_the_parsing_process_ignores_the_environment(tmp_path, monkeypatch):
    """-I: a PYTHONPATH holding a ``json`` that breaks everything does not reach the parser."""
    if UNDER_MUTMUT:
        pytest.skip("needs the parsing process (not run under mutation testing)")
    shadow = tmp_path / "shadow"
    shadow.mkdir()
    (shadow / "json.py").write_text("raise SystemExit(7)\n")
    monkeypatch.setenv("PYTHONPATH", str(shadow))
    assert load_submission(_py(tmp_path, ROT_X)).functions == ("rot_x",)


def _replying(monkeypatch, returncode=0, stdout=b"", timeout=False):
    def run(cmd, **kwargs):
        if timeout:
            raise subprocess.TimeoutExpired(cmd, kwargs["timeout"])
        return subprocess.CompletedProcess(cmd, returncode, stdout, b"")

    monkeypatch.setattr(source.subprocess, "run", run)


@pytest.mark.parametrize("returncode, stdout, status", [
    (-9, b"", ("status_signal", {"signal": 9})),
    (3, b"", ("status_exit", {"code": 3})),
    (0, b"not json", ("status_exit", {"code": 0})),
    (0, b'{"ok": false}', ("status_exit", {"code": 0})),
])
def test_a_parsing_process_that_fails_is_named_with_the_limits(returncode, stdout, status,
                                                               tmp_path, monkeypatch):
    """A parser killed (a signal), ended early (an exit status) or answering nonsense: the
    file's error, naming the file, the limits and how the parser ended."""
    path = _py(tmp_path, ROT_X, "alice.py")
    _replying(monkeypatch, returncode, stdout)
    key, fields = status
    assert _refusal(path) == _en("parse_limits", name="alice.py",
                                 mb=source.PARSE_LIMITS["memory_bytes"] // 2**20,
                                 seconds=source.PARSE_LIMITS["seconds"], status=_en(key, **fields))


def test_a_parse_that_takes_too_long_names_the_file_and_the_time(tmp_path, monkeypatch):
    path = _py(tmp_path, ROT_X, "slow.py")
    _replying(monkeypatch, timeout=True)
    assert _refusal(path) == _en("parse_timeout", name="slow.py",
                                 seconds=source.PARSE_LIMITS["seconds"])


def _child(argv):
    """The parsing process's code run here: (its return value, its reply)."""
    code, out = _parse_here(argv)
    return code, json.loads(out)


def test_the_parsing_process_sets_its_limits_first_and_replies_one_line(tmp_path, monkeypatch):
    """Oracle: PARSE_LIMITS (address space, CPU seconds with a second's grace for SIGXCPU
    before SIGKILL); the reply is the submission; the exit status is 0 either way."""
    import resource

    calls = []
    monkeypatch.setattr(resource, "setrlimit", lambda which, pair: calls.append((which, pair)))
    path = _py(tmp_path, ROT_X)
    code, reply = _child(["source.py", str(path)])
    memory, seconds = source.PARSE_LIMITS["memory_bytes"], source.PARSE_LIMITS["seconds"]
    assert calls == [(resource.RLIMIT_AS, (memory, memory)),
                     (resource.RLIMIT_CPU, (seconds, seconds + 1))]
    assert code == 0 and reply["ok"] is True and reply["submission"]["functions"] == ["rot_x"]


def test_without_resource_the_parsing_process_still_parses(tmp_path, monkeypatch):
    """Not POSIX (no ``resource``): parsed without the limits, not a crash."""
    monkeypatch.setitem(sys.modules, "resource", None)  # import resource -> ImportError
    code, reply = _child(["source.py", str(_py(tmp_path, ROT_X))])
    assert code == 0 and reply["ok"] is True


@pytest.mark.parametrize("raised, error", [
    (lambda: source._Failure("report.source.no_cells", name="a.ipynb"),
     {"key": "report.source.no_cells", "fields": {"name": "a.ipynb"}}),
    (lambda: ValueError("plain words"), "plain words"),
    (lambda: MemoryError(), {"key": "report.source.too_large_to_parse",
                             "fields": {"name": "alice.py"}}),
    (lambda: RecursionError(), {"key": "report.source.too_large_to_parse",
                                "fields": {"name": "alice.py"}}),
])
def test_the_parsing_process_replies_each_failure_as_a_message(raised, error, tmp_path,
                                                               monkeypatch):
    """What the parent renders: the failure's message (its key and fields), a plain
    ValueError's text, the file's name for running out of memory or stack."""
    import resource

    monkeypatch.setattr(resource, "setrlimit", lambda *args: None)

    def fail(path):
        raise raised()

    monkeypatch.setattr(source, "_load", fail)
    code, reply = _child(["source.py", str(tmp_path / "alice.py")])
    assert code == 0 and reply == {"ok": False, "error": error}


# ------------------------------------------ the parser's own limits, and the files it reads


def _failing_parse(monkeypatch, exc):
    """ast.parse raising ``exc`` for code holding the word DEEP (as Python's parser does for
    a nesting beyond its limits: raising it for real here could leave this process's parser
    off balance, python/cpython#106905)."""
    import ast

    real = ast.parse

    def parse(code, *args, **kwargs):
        if "DEEP" in code:
            raise exc
        return real(code, *args, **kwargs)

    monkeypatch.setattr(source.ast, "parse", parse)


@pytest.mark.parametrize("exc, reason", [
    (RecursionError(), ("parser_deep", {})),
    (MemoryError(), ("parser_deep", {})),
    (ValueError("source code string cannot contain null bytes"),
     ("cannot_parse", {"detail": "source code string cannot contain null bytes"})),
])
def test_what_the_parser_cannot_take_sinks_a_py_but_only_its_cell(exc, reason, tmp_path,
                                                                  monkeypatch):
    """A .py the parser cannot take is the file's error, saying why; the same code in a
    notebook cell is that cell dropped and recorded as broken (no line, no text: the parser
    gave none), the other cells kept."""
    _failing_parse(monkeypatch, exc)
    why = _en(reason[0], **reason[1])
    with pytest.raises(ValueError) as info:
        source._load(_py(tmp_path, "DEEP = 1\n", "deep.py"))
    assert str(info.value) == _en("cannot_be_graded", name="deep.py", reason=why)
    sub = source._load(_notebook(tmp_path, [ROT_X, "def rot_y(a):\n    return DEEP\n"]))
    assert sub.functions == ("rot_x",)
    assert [source._render(d) for d in sub.dropped] == [
        _en("skipped_cell", where=_en("cell", cell=2), reason=why)]
    (cell,) = sub.broken
    assert (cell.cell, cell.line, cell.text, cell.defines) == (2, None, "", ("rot_y",))
    assert source._render(cell.reason) == why


@pytest.mark.parametrize("error, reason", [
    (SyntaxError("", ("<unknown>", None, None, None)), ("syntax", "SyntaxError: invalid syntax")),
    (IndentationError("unexpected indent", ("<unknown>", None, None, "   ")),
     ("syntax", "IndentationError: unexpected indent")),
])
def test_a_syntax_error_without_a_line_is_said_without_one(error, reason, tmp_path, monkeypatch):
    """A syntax error the parser gives no line (or no message) for: its kind and message
    ("invalid syntax" when empty), no line number, no quoted text."""
    _failing_parse(monkeypatch, error)
    sub = source._load(_notebook(tmp_path, ["X_DEEP = 1\n", ROT_X]))
    (cell,) = sub.broken
    assert source._render(cell.reason) == reason[1]
    assert (cell.line, cell.text) == (None, "")


@pytest.mark.timeout(20)  # a FIFO opened without O_NONBLOCK would wait for a writer forever
def test_a_race_after_the_check_is_still_refused(tmp_path, monkeypatch):
    """The file is opened without following a link and without blocking: a link or a FIFO
    swapped in after the check (simulated: the check passes anything) is refused, never
    followed or waited on; another open error names the path and the reason."""
    monkeypatch.setattr(source, "check_submission_file", lambda path: None)
    target = _py(tmp_path, "X = 1\n", "target.py")
    link = tmp_path / "link.py"
    link.symlink_to(target)
    with pytest.raises(ValueError) as info:
        source._read(link, ".py")
    assert str(info.value) == _en("link", path=str(link))
    fifo = tmp_path / "fifo.py"
    os.mkfifo(fifo)
    with pytest.raises(ValueError) as info:
        source._read(fifo, ".py")
    assert str(info.value) == _en("not_a_file", path=str(fifo))

    def denied(*args):
        raise PermissionError(errno.EACCES, os.strerror(errno.EACCES))

    monkeypatch.setattr(source.os, "open", denied)
    with pytest.raises(ValueError) as info:
        source._read(target, ".py")
    assert str(info.value) == _en("cannot_read", path=str(target),
                                  why=os.strerror(errno.EACCES))


def test_a_notebook_whose_json_exhausts_memory_says_so(tmp_path, monkeypatch):
    def exhausted(text):
        raise MemoryError

    monkeypatch.setattr(source.json, "loads", exhausted)
    with pytest.raises(ValueError) as info:
        source._notebook(tmp_path / "huge.ipynb", "{}")
    assert str(info.value) == _en("json_memory", name="huge.ipynb")


def test_odd_cells_are_passed_over(tmp_path):
    """A cell that is not an object, and a code cell with no source, hold nothing to grade;
    the other cells are graded as usual."""
    path = tmp_path / "odd.ipynb"
    code = {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None}
    path.write_text(json.dumps({"cells": ["junk", dict(code), dict(code, source=ROT_X)],
                                "metadata": {}, "nbformat": 4, "nbformat_minor": 5}))
    sub = source._load(path)
    assert sub.path == path and sub.functions == ("rot_x",) and sub.dropped == ()


def test_relative_and_dotted_imports_are_judged_by_their_module(tmp_path):
    """Oracle: the student runtime (stdlib and numpy). ``from .os import x`` is relative (a
    submission is no package): left out; ``import numpy.linalg`` and ``import os.path`` are
    numpy's and the standard library's: kept."""
    sub = load_submission(_py(tmp_path, "from .os import path\nimport numpy.linalg\n"
                                        "import os.path\n" + ROT_X))
    assert "from .os import path" not in sub.source
    assert "import numpy.linalg" in sub.source and "import os.path" in sub.source
    assert sub.excluded_names == ("path",)


def test_a_dropped_statement_quotes_itself_not_its_neighbour(tmp_path):
    """The quoted text of a dropped statement ends where the statement does, even with
    another statement after it on the same line."""
    sub = load_submission(_py(tmp_path, "print(1); X = 2\n"))
    assert sub.source == "X = 2\n"
    (dropped,) = sub.dropped
    assert dropped.startswith(f"{_en('line', line=1)}: print(1) ("), dropped


def test_a_broken_cell_guesses_at_most_max_guessed_functions(tmp_path):
    defs = "".join(f"def f{i}(a):\n    return a\n" for i in range(source.MAX_GUESSED + 10))
    sub = load_submission(_notebook(tmp_path, [defs + "def broken(:\n"]))
    (cell,) = sub.broken
    assert cell.defines == tuple(f"f{i}" for i in range(source.MAX_GUESSED))
