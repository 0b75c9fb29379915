"""The command line, as a user types it: output, JSON and exit codes 0 / 1 / 2."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from lab.__main__ import main


def test_compare_default_prints_the_step_by_step_table(capsys):
    assert main(["compare"]) == 0
    out = capsys.readouterr().out
    for frame in ("B0", "B1", "B2", "B3", "P"):
        assert f"\n{frame} " in out
    assert "-π/2" in out  # the DH table, as the lecture prints it
    assert out.rstrip().splitlines()[-1].startswith("OK: all 5 frames agree with MuJoCo")


def test_compare_random_json(capsys):
    assert main(["compare", "--random", "200", "--seed", "7", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["configurations"] == 200 and data["ok"] is True


def test_compare_wrong_model_exits_1_naming_the_frame(rrr_xml, tmp_path, capsys):
    wrong = tmp_path / "wrong.xml"
    wrong.write_text(rrr_xml.replace('quat="0.7071067811865476 -0.7071067811865476 0 0"',
                                     'quat="1 0 0 0"'))
    assert main(["compare", "--model", str(wrong), "--q", "0.1", "0.2", "0.3"]) == 1
    assert "FAIL: first divergent frame B2" in capsys.readouterr().out


@pytest.mark.parametrize("argv, message", [
    (["compare", "--q", "0.1", "0.2"], "q has 2 values; this chain has 3 joints"),
    (["compare", "--model", "no/such/model.xml"], "does not exist"),
    (["compare", "--random", "0"], "--random must be a positive count"),
    (["compare", "--random", "3", "--q", "1", "2", "3"], "either --q or --random"),
    (["compare", "--tol", "0"], "tol must be a positive number"),
    (["compare", "--q", "nan", "0", "0"], "q must be finite"),
])
def test_compare_bad_input_exits_2(argv, message, capsys):
    assert main(argv) == 2
    assert message in capsys.readouterr().err


def test_python_m_lab_entry_point():
    """The real entry point, in a fresh interpreter: exit code and output."""
    proc = subprocess.run([sys.executable, "-m", "lab", "compare", "--random", "5"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "OK: all 5 frames agree" in proc.stdout
    proc = subprocess.run([sys.executable, "-m", "lab", "compare", "--bogus"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2 and "unrecognized arguments" in proc.stderr


def test_import_lab_is_light():
    """Property: `import lab` and the math floors load neither MuJoCo nor matplotlib."""
    code = ("import sys, lab, lab.rotations, lab.transforms, lab.dh, lab.robots; "
            "lab.robots.rrr().frames([0.1, 0.2, 0.3]); "
            "print(sorted(m for m in ('mujoco', 'matplotlib') if m in sys.modules))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


@pytest.mark.parametrize("argv, message", [
    (["compare", "--random", "5", "--seed", "-1"], "--seed: must be a whole number ≥ 0"),
    (["extract", "models/rrr.xml", "--seed", "x"], "--seed: must be a whole number ≥ 0"),
])
def test_bad_seeds_are_named(argv, message, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    assert exc.value.code == 2 and message in capsys.readouterr().err


def test_a_request_too_large_for_memory_exits_2(capsys):
    assert main(["compare", "--random", "100000000000000"]) == 2
    assert "not enough memory" in capsys.readouterr().err


def test_a_reader_that_leaves_early_gets_no_traceback():
    """Oracle: the shell's contract for `kinlab … | head`: when the reader closes the pipe,
    the command ends quietly (Python's documented BrokenPipeError recipe: exit status 1)."""
    import subprocess
    import sys

    proc = subprocess.Popen([sys.executable, "-m", "lab", "compare"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)
    proc.stdout.close()  # the reader leaves before the first line, like `head -c 0`
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) in (0, 1)
    assert "Traceback" not in err and "BrokenPipeError" not in err, err


@pytest.mark.timeout(400)
def test_grading_runs_nothing_from_the_working_directory(tmp_path):
    """Oracle: marker files (issue 16, item 3). A class folder holds ``lab.py``,
    ``argparse.py``, ``numpy.py`` and ``pytest.py``, each writing a marker when imported (a
    top-level statement: the grader itself never runs it, it keeps only definitions). Graded
    from inside that folder with the console script ``kinlab`` and with ``python -I -m lab``,
    and, without ``lab.py`` (which ``python -m lab`` would itself import first, beyond any fix
    inside the lab), with ``python -m lab``: every file is graded, and no marker is written,
    so none of them ran in the trusted process (or in the check run it starts)."""
    import os
    import shutil

    kinlab = shutil.which("kinlab", path=os.path.dirname(sys.executable))
    assert kinlab, f"the console script kinlab is not installed beside {sys.executable}"
    markers = tmp_path / "markers"
    markers.mkdir()
    everything = ("lab", "argparse", "numpy", "pytest")
    runs = [("kinlab", [kinlab], everything),
            ("isolated", [sys.executable, "-I", "-m", "lab"], everything),
            ("module", [sys.executable, "-m", "lab"], everything[1:])]
    for name, command, modules in runs:
        folder = tmp_path / name
        folder.mkdir()
        for module in modules:
            marker = markers / f"{name}-{module}"
            (folder / f"{module}.py").write_text(f"open({str(marker)!r}, 'w').write('ran')\n")
        proc = subprocess.run([*command, "grade", ".", "--exercise", "1", "--jobs", "2",
                               "--lang", "en"], cwd=folder, capture_output=True, text=True,
                              timeout=300)
        assert proc.returncode == 0, (name, proc.stdout + proc.stderr)  # every file graded
        assert proc.stdout.startswith(f"Graded {len(modules)} submission(s)"), proc.stdout
        assert sorted(p.name for p in markers.iterdir()) == [], name


def test_the_help_says_how_to_grade_safely(capsys):
    """Oracle: issue 16's wording: ``grade --help`` names ``kinlab`` and ``python -I -m lab``
    and why plain ``python -m lab`` from the class folder is unsafe."""
    with pytest.raises(SystemExit):
        main(["grade", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "kinlab grade" in text and "python -I -m lab grade" in text
    assert "puts the working directory first on sys.path" in text
