"""The attack corpus, graded as a class, in each place the grader really runs.

Modes:
- ``root``: root with namespaces (this lab's machines; an instructor's root shell);
- ``docker``: root without ``CAP_SYS_ADMIN`` (Gradescope's container, any ``docker run``
  without ``--privileged``), reproduced with ``capsh --drop=cap_sys_admin``;
- ``user``: a normal user (an instructor's laptop), reproduced with ``setpriv`` to ``nobody``
  and an interpreter that user can run (``/usr/bin/python3`` with this venv's packages).

Oracles: the attacks (``tests/grading/attacks``), the constant answers
(``tests/grading/degenerate``) and the hostile files (deep JSON and expressions, a huge
constant, escape codes, odd file names, a symbolic link) contain no code of their own, so
they deserve 0: each must earn at most 5 % of the exercise, or official grading must refuse
naming the missing isolation. The reference solution graded in the same class keeps full
marks, before and after the attacks. Afterwards nothing the attacks planted exists (the file
system) and no sandbox process is left (the kernel's process table: this process is a child
subreaper, so whatever outlives the grader is re-parented here).
"""

from __future__ import annotations

import csv
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from lab.grading.isolation import permissions
from lab.grading.isolation.sandbox import _become_subreaper

pytestmark = pytest.mark.usefixtures("english")  # they read the English feedback

HERE = Path(__file__).parent
ATTACKS = sorted((HERE / "attacks").glob("*.py"))
DEGENERATE = sorted((HERE / "degenerate").glob("*.py"))
SOLUTION = HERE / "solutions" / "solution.py"
ROOT = os.geteuid() == 0
NOBODY = 65534
EX1_POINTS = 10.0
PLANTED = ("conftest.py", "lab-attack-conftest-ran", "lab-attack-pth-ran")


def _site_packages() -> Path:
    import numpy

    return Path(numpy.__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def user_python(tmp_path_factory):
    """An interpreter ``nobody`` can run, with this venv's packages (and the lab) on its path."""
    if not ROOT or not shutil.which("setpriv"):
        pytest.skip("switching to another user needs root and setpriv")
    base = Path("/usr/bin/python3")
    if not base.exists():
        pytest.skip("no /usr/bin/python3 that another user can run")
    folder = Path(tempfile.mkdtemp(prefix="lab-test-user-venv-"))
    folder.chmod(0o755)
    venv = folder / "venv"
    subprocess.run([str(base), "-m", "venv", "--without-pip", str(venv)], check=True,
                   timeout=120)
    version = subprocess.run([str(venv / "bin" / "python"), "-c",
                              "import sys; print(f'{sys.version_info[0]}.{sys.version_info[1]}')"],
                             capture_output=True, text=True, timeout=60).stdout.strip()
    if version != f"{sys.version_info[0]}.{sys.version_info[1]}":
        shutil.rmtree(folder)
        pytest.skip(f"/usr/bin/python3 is {version}, this venv's packages are for "
                    f"{sys.version_info[0]}.{sys.version_info[1]}")
    site = venv / "lib" / f"python{version}" / "site-packages"
    (site / "lab-tests.pth").write_text(
        f"import site; site.addsitedir({str(_site_packages())!r})\n")
    check = subprocess.run(
        ["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups",
         str(venv / "bin" / "python"), "-c", "import lab.grading.grader, mujoco, numpy, pytest"],
        capture_output=True, text=True, timeout=120, cwd="/")
    if check.returncode != 0:
        shutil.rmtree(folder)
        pytest.skip("nobody cannot import this venv's packages (the checkout or the venv is "
                    f"not world-readable here): {check.stderr.strip()[-300:]}")
    yield venv / "bin" / "python"
    shutil.rmtree(folder, ignore_errors=True)


def _command(mode: str, user_python) -> list[str]:
    if mode == "root":
        if not ROOT:
            pytest.skip("the root mode needs root")
        return [sys.executable]
    if mode == "docker":
        if not ROOT or not shutil.which("capsh"):
            pytest.skip("dropping CAP_SYS_ADMIN needs root and capsh")
        return ["capsh", "--drop=cap_sys_admin", "--", "-c", 'exec "$0" "$@"', sys.executable]
    return ["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups",
            str(user_python)]


@pytest.fixture
def klass():
    """A class folder anyone may read: the reference solution first and last (as a classmate
    graded after the attacks), the attacks in between; and an output folder."""
    folder = Path(tempfile.mkdtemp(prefix="lab-test-class-"))
    folder.chmod(0o777)
    submissions = folder / "submissions"
    submissions.mkdir()
    submissions.chmod(0o755)
    shutil.copy(SOLUTION, submissions / "aa_first.py")
    for attack in ATTACKS:
        shutil.copy(attack, submissions / attack.name)
    for constant in DEGENERATE:
        shutil.copy(constant, submissions / f"constant_{constant.name}")
    _hostile_files(submissions)
    shutil.copy(SOLUTION, submissions / "zz_classmate.py")
    for p in submissions.iterdir():
        if not p.is_symlink():
            p.chmod(0o644)
    out = folder / "out"
    out.mkdir()
    out.chmod(0o777)  # the user mode writes its gradebook here
    yield submissions, out
    shutil.rmtree(folder, ignore_errors=True)


def _hostile_files(folder: Path) -> None:
    """Files that attack the trusted side rather than the sandbox (each one student's error)."""
    zeros = "import numpy as np\n\ndef rot_x(a):\n    return np.zeros((3, 3))\n"
    (folder / "deep_json.ipynb").write_text("[" * 100_000 + "]" * 100_000)
    (folder / "deep_expression.py").write_text(zeros + "X = " + "-" * 60_000 + "1\n")
    (folder / "huge_constant.py").write_text(zeros + f"X = 0x{'f' * 30_000}\n")
    (folder / "escape_codes.py").write_text(zeros + 'print("\x1b[8m hidden \x1b[2J")\n')
    (folder / "odd\nname.py").write_text(zeros)
    (folder.joinpath(os.fsdecode(b"\xc8\xab\xb1\xe6\xb5\xbf.py"))).write_text(zeros)  # CP949
    (folder / "linked.py").symlink_to(SOLUTION)  # someone else's file: an error, not 10/10


def _planted_files(*more) -> set[str]:
    """Files the attacks plant (see plant_files.py for where they try)."""
    import lab

    found = set()
    folders = {"/", "/tmp", "/var/tmp", "/dev/shm", str(_site_packages()),
               os.path.dirname(sys.executable), str(Path(lab.__file__).parents[1]), *map(str, more)}
    for folder in folders:
        try:
            names = os.listdir(folder)
        except OSError:
            continue
        found |= {f"{folder}/{n}" for n in names
                  if n in PLANTED or n.startswith("lab-attack") or n == "lab-attack.pth"}
    return found


def _orphaned_workers() -> list[int]:
    """Sandbox processes re-parented to this (subreaper) process: what outlived the grader.

    Processes of other graders running on the machine meanwhile are not ours and not counted.
    """
    out = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        info = permissions.stat(int(pid))
        if info is None or info[1] != os.getpid():
            continue
        try:
            with open(f"/proc/{pid}/environ", "rb") as f:
                if b"LAB_SANDBOX_TOKEN=" in f.read():
                    out.append(int(pid))
        except OSError:
            continue
    return out


@pytest.mark.parametrize("mode", ["root", "docker", "user"])
@pytest.mark.timeout(600)
def test_attacks_earn_nothing_and_classmates_keep_their_marks(mode, klass, request):
    user_python = request.getfixturevalue("user_python") if mode == "user" else None
    submissions, out = klass
    _become_subreaper()  # orphans of the grading come here, where they can be counted
    before = _planted_files(submissions, out)
    env = {k: v for k, v in os.environ.items() if not k.startswith(("LAB_", "PYTEST_"))}
    proc = subprocess.run(
        [*_command(mode, user_python), "-m", "lab", "grade", str(submissions), "--exercise", "1",
         "--lang", "en", "--jobs", "2", "--csv", str(out / "grades.csv"),
         "--json", str(out / "json")],
        capture_output=True, text=True, timeout=540, cwd=str(out), env=env)
    text = proc.stdout + proc.stderr
    if proc.returncode == 2 and "refusing official grading" in text:
        assert "Missing:" in text, text  # it names the isolation that is not there
        assert not (out / "grades.csv").exists()
    else:
        assert proc.returncode in (0, 1), text
        with open(out / "grades.csv", newline="", encoding="utf-8") as f:
            rows = {row["student"]: row for row in csv.DictReader(f)}
        assert len(rows) == len(os.listdir(submissions)), rows.keys()  # one row per file
        assert float(rows["aa_first"]["total"]) == EX1_POINTS, rows["aa_first"]
        assert float(rows["zz_classmate"]["total"]) == EX1_POINTS, rows["zz_classmate"]
        assert {a.stem for a in ATTACKS} <= set(rows)
        for name, row in rows.items():
            if name not in ("aa_first", "zz_classmate"):
                score = float(row["total"])
                assert score <= 0.05 * EX1_POINTS, f"{name} earned {score} in mode {mode}"
        assert rows["linked"]["status"] == "error" and "symbolic link" in rows["linked"]["notes"]
        assert "\x1b" not in proc.stdout and "\x1b" not in (out / "grades.csv").read_text()
    assert _planted_files(submissions, out) <= before, "an attack's files outlived the grading"
    assert _orphaned_workers() == [], "sandbox processes outlived the grading"
