"""Self-grading where students are (issue 17, item 6): a worker without ``resource`` (Windows),
a machine without Landlock (macOS), an empty or untouched notebook.

Oracles: the lecture's A_x(α) (the worker's answer, computed here from its definition), the
reference solution's full marks, the released stubs (classrun_corpus: no function written), and
the report's own lines (one short Korean line says the run is not isolated; an untouched
notebook's report is one line).
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from classrun_corpus import SOLUTION, mixed_class  # noqa: F401 (a fixture)

from lab import locale
from lab.grading.isolation import sandbox
from lab.grading.source import load_submission

pytestmark = pytest.mark.timeout(240)

#: A worker started through this script sees no ``resource`` module, as on Windows: the import
#: fails as a missing module does (the real worker then runs as ``__main__``).
BLOCKER = '''
import importlib.abc, runpy, sys

class _Blocked(importlib.abc.MetaPathFinder):
    def find_spec(self, name, path=None, target=None):
        if name in {blocked!r}:
            raise ModuleNotFoundError(f"No module named {{name!r}}", name=name)
        return None

sys.modules.pop("resource", None)
sys.meta_path.insert(0, _Blocked())
runpy.run_path({worker!r}, run_name="__main__")
'''


def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def test_a_worker_without_resource_still_grades(tmp_path, monkeypatch):
    """Oracle: the lecture's A_x(α): a worker whose ``import resource`` fails (as on Windows)
    starts, answers rot_x(0.3) as the formula does, and lists no rlimits among its measures."""
    wrapper = tmp_path / "worker_without_resource.py"
    wrapper.write_text(BLOCKER.format(blocked={"resource"}, worker=str(sandbox.WORKER)))
    wrapper.chmod(0o644)
    tmp_path.chmod(0o755)
    monkeypatch.setattr(sandbox, "WORKER", wrapper)
    with sandbox.StudentProcess(load_submission(SOLUTION)) as student:
        got = student.call("rot_x", 0.3)
        measures = student.measures
    np.testing.assert_allclose(got, rot_x(0.3), atol=1e-15)
    assert "rlimits" not in measures, measures
    monkeypatch.undo()
    with sandbox.StudentProcess(load_submission(SOLUTION)) as student:  # the real worker
        assert "rlimits" in student.measures


def test_a_self_grade_without_landlock_says_so_in_one_short_line(tmp_path):
    """Oracle: the solution's full marks and the report's lines: with no isolation layer (as on
    macOS: no Landlock, no seccomp, no namespaces) a student's self-check still grades, and
    exactly one line, Korean and short, says that the run is not isolated."""
    env = dict(os.environ, **{sandbox.LAYERS_ENV: "", locale.ENV: "ko"})
    proc = subprocess.run([sys.executable, "-I", "-m", "lab", "grade", str(SOLUTION),
                           "--exercise", "1"], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=200)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = proc.stdout.splitlines()
    with locale.use("ko"):
        warning = locale.say("report.not_isolated")
    flagged = [line for line in lines if "격리" in line]
    assert flagged == [warning], flagged
    assert len(warning) <= 100 and "Landlock" not in proc.stdout
    assert "총점: 10/10" in proc.stdout


def test_an_untouched_notebook_gets_a_one_line_report(mixed_class):  # noqa: F811
    """Oracle: the released stubs (frank in classrun_corpus): the terminal report is one line
    naming the functions to write and the score, 0 of the exercise's 10."""
    frank = next(row.result for row in mixed_class.rows if row.name == "frank")
    with locale.use("ko"):
        text = frank.format()
    assert len(text.splitlines()) == 1, text
    assert text.startswith("frank.py: ") and "rot_x()" in text and "0/10" in text


def test_an_empty_notebook_gets_a_one_line_report(tmp_path):
    """Oracle: a notebook with no cell: nothing to grade, so a one-line report (its score 0 of
    the exercise's points), exit 1 (no full marks)."""
    empty = tmp_path / "empty.ipynb"
    empty.write_text('{"cells": [], "metadata": {}, "nbformat": 4, "nbformat_minor": 5}')
    proc = subprocess.run([sys.executable, "-I", "-m", "lab", "grade", str(empty),
                           "--exercise", "1"], cwd=tmp_path, capture_output=True, text=True,
                          timeout=200, env=dict(os.environ, **{locale.ENV: "ko"}))
    assert proc.returncode == 1, proc.stdout + proc.stderr
    assert proc.stdout.strip().count("\n") == 0 and "0/10" in proc.stdout, proc.stdout
    assert Path(empty).name in proc.stdout
