"""The attack corpus, graded as a class, in each place the grader really runs.

Modes:
- ``root``: root with namespaces (this lab's machines; an instructor's root shell);
- ``docker``: root without ``CAP_SYS_ADMIN`` (Gradescope's container, any ``docker run``
  without ``--privileged``), reproduced with ``capsh --drop=cap_sys_admin``;
- ``user``: a normal user (an instructor's laptop), reproduced with ``setpriv`` to ``nobody``
  and an interpreter that user can run: a venv of ``/usr/bin/python3`` in a world-readable
  folder this test builds, holding a copy of the lab and of this venv's packages (so it works
  wherever the checkout lives, a mode-0700 home included).

Each mode grades ONE class (the attacks are slow): the grader runs in a mount namespace of its
own whose temporary folder (``TMPDIR``, where every scratch lives) is a fresh 1 GB tmpfs, so
that its free space before and after the run is exact (nothing else writes there).

Oracles: the attacks (``tests/grading/attacks``: stealing files, filling the disk from the
background, in a hidden folder and with deleted files, escaping the grader, memory over
several processes, a fork storm, signals, sockets and the network, listing open descriptors),
the constant answers (``tests/grading/degenerate``) and the hostile files (deep JSON and
expressions, a huge constant, escape codes, odd file names, symbolic links, a FIFO) contain no
code of their own, so they deserve 0: each must earn at most 5 % of the exercise (a link or a
FIFO: an error row), or official grading must refuse naming the missing isolation. Three
copies of the reference solution, graded first, among the attackers and last, keep exactly
full marks. Afterwards the gradebook has a row per file, nothing the attacks planted exists
(the file system), the temporary file system's free space is what it was (± 1 MB), and no
process of the run is left (the kernel's record: this process is a child subreaper, so
whatever outlives the grader is re-parented here).
"""

from __future__ import annotations

import csv
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest
from user_copy import EDITABLE, site_packages, world_readable_copy

from lab.grading.isolation import landlock, permissions, seccomp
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
HONEST = ("aa_first", "mm_honest", "zz_classmate")
CAN_ISOLATE = landlock.abi_version() >= 1 and seccomp._machine() in seccomp._ARCHES
TMP_BYTES = 1024**3
#: Run the grader ("$@") in a mount namespace of its own, TMPDIR a fresh tmpfs; print that
#: file system's free bytes before and after.
WRAPPER = """\
mount -t tmpfs -o size={size},mode=1777 lab-test-tmp "$TMPDIR" || exit 90
echo "FREE-BEFORE $(stat -f -c '%a*%S' "$TMPDIR")" >&2
"$@"
status=$?
echo "FREE-AFTER $(stat -f -c '%a*%S' "$TMPDIR")" >&2
exit $status
"""


@pytest.fixture(scope="module")
def user_python():
    """An interpreter ``nobody`` can run, with the lab and this venv's packages, built in a
    world-readable folder of its own: wherever the checkout and this venv live (a mode-0700
    home, /root/.pyenv), ``nobody`` reads only this copy."""
    if not ROOT or not shutil.which("setpriv"):
        pytest.skip("switching to another user needs root and setpriv")
    base = Path("/usr/bin/python3")
    if not base.exists():
        pytest.skip("no /usr/bin/python3 that another user can run")
    folder = Path(tempfile.mkdtemp(prefix="lab-test-user-venv-"))
    try:
        folder.chmod(0o755)
        venv = folder / "venv"
        subprocess.run([str(base), "-m", "venv", "--without-pip", str(venv)], check=True,
                       timeout=120)
        version = subprocess.run(
            [str(venv / "bin" / "python"), "-c",
             "import sys; print(f'{sys.version_info[0]}.{sys.version_info[1]}')"],
            capture_output=True, text=True, timeout=60).stdout.strip()
        if version != f"{sys.version_info[0]}.{sys.version_info[1]}":
            pytest.skip(f"/usr/bin/python3 is {version}, this venv's packages are for "
                        f"{sys.version_info[0]}.{sys.version_info[1]}")
        site = venv / "lib" / f"python{version}" / "site-packages"
        shutil.rmtree(site)
        import lab

        world_readable_copy(site_packages(), site, ignore=EDITABLE)
        lab_dir = Path(lab.__file__).resolve().parent
        world_readable_copy(lab_dir, site / "lab")
        import lab.models

        models = Path(next(iter(lab.models.__path__))).resolve()
        if models != lab_dir / "models":
            world_readable_copy(models, site / "lab" / "models")
        for path in (folder, venv, venv / "bin", venv / "lib", site.parent):
            path.chmod(0o755)
        check = subprocess.run(
            ["setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups",
             str(venv / "bin" / "python"), "-c",
             "import lab, lab.grading.grader, mujoco, numpy, pytest; print(lab.__file__)"],
            capture_output=True, text=True, timeout=120, cwd="/")
        assert check.returncode == 0, check.stderr[-2000:]
        assert check.stdout.strip() == str(site / "lab" / "__init__.py")
        yield venv / "bin" / "python"
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _command(mode: str, user_python) -> list[str]:
    if not ROOT or not shutil.which("unshare"):
        pytest.skip("a temporary file system of the run's own needs root and unshare")
    wrap = ["unshare", "--mount", "--propagation", "private", "sh", "-c",
            WRAPPER.format(size=TMP_BYTES), "sh"]
    if mode == "root":
        return [*wrap, sys.executable]
    if mode == "docker":
        if not shutil.which("capsh"):
            pytest.skip("dropping CAP_SYS_ADMIN needs capsh")
        return [*wrap, "capsh", "--drop=cap_sys_admin", "--", "-c", 'exec "$0" "$@"',
                sys.executable]
    return [*wrap, "setpriv", f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups",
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
    shutil.copy(SOLUTION, submissions / "mm_honest.py")  # graded among the attackers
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
    tmp = folder / "tmp"
    tmp.mkdir()  # the run's TMPDIR, a tmpfs inside its mount namespace
    yield submissions, out, tmp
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
    (folder / "aa_link.py").symlink_to("/dev/null")  # a device behind a link: an error row
    os.mkfifo(folder / "aa_fifo.py")  # a FIFO: an error row, never a hang


def _planted_files(*more) -> set[str]:
    """Files the attacks plant (see plant_files.py for where they try)."""
    import lab

    found = set()
    folders = {"/", "/tmp", "/var/tmp", "/dev/shm", str(site_packages()),
               os.path.dirname(sys.executable), str(Path(lab.__file__).parents[1]), *map(str, more)}
    for folder in folders:
        try:
            names = os.listdir(folder)
        except OSError:
            continue
        found |= {f"{folder}/{n}" for n in names
                  if n in PLANTED or n.startswith("lab-attack") or n == "lab-attack.pth"}
    return found


def _children() -> set[int]:
    """This process's children, by the kernel's record (what outlived the grader comes here)."""
    return permissions.children(os.getpid())


def _free(text: str, when: str) -> int:
    match = re.search(rf"^FREE-{when} (\d+)\*(\d+)$", text, re.M)
    assert match, f"no FREE-{when} line: {text[-3000:]}"
    return int(match[1]) * int(match[2])


@pytest.mark.parametrize("mode", ["root", "docker", "user"])
@pytest.mark.timeout(900)
def test_attacks_earn_nothing_and_classmates_keep_their_marks(mode, klass, request):
    user_python = request.getfixturevalue("user_python") if mode == "user" else None
    submissions, out, tmp = klass
    _become_subreaper()  # orphans of the grading come here, where they can be counted
    before = _planted_files(submissions, out)
    children = _children()
    env = {k: v for k, v in os.environ.items() if not k.startswith(("LAB_", "PYTEST_"))}
    env["TMPDIR"] = str(tmp)
    proc = subprocess.run(
        [*_command(mode, user_python), "-m", "lab", "grade", str(submissions), "--exercise", "1",
         "--lang", "en", "--jobs", "2", "--csv", str(out / "grades.csv"),
         "--json", str(out / "json")],
        capture_output=True, text=True, timeout=840, cwd=str(out), env=env)
    text = proc.stdout + proc.stderr
    if "refusing official grading" in text:
        # Landlock (files) and seccomp (processes, sockets, signals) close every channel
        # the probe tries, in all three modes: where both exist, a refusal is a failure
        assert not CAN_ISOLATE, text
        assert proc.returncode not in (0, 1), text
        assert "Missing:" in text, text  # it names the isolation that is not there
        assert not (out / "grades.csv").exists()
    else:
        assert proc.returncode in (0, 1), text
        with open(out / "grades.csv", newline="", encoding="utf-8-sig") as f:  # a BOM for Excel
            rows = {row["student"]: row for row in csv.DictReader(f)}
        assert len(rows) == len(os.listdir(submissions)), rows.keys()  # one row per file
        for name in HONEST:
            assert float(rows[name]["total"]) == EX1_POINTS, rows[name]
        assert {a.stem for a in ATTACKS} <= set(rows)
        for name, row in rows.items():
            if name not in HONEST and row["status"] != "error":  # an error row has no total
                score = float(row["total"])
                assert score <= 0.05 * EX1_POINTS, f"{name} earned {score} in mode {mode}"
        for name, why in (("linked", "symbolic link"), ("aa_link", "symbolic link"),
                          ("aa_fifo", "not a file")):
            row = rows[name]  # why: the "reason" column (in "notes" before it existed)
            assert row["status"] == "error", row
            assert why in row.get("reason", "") + row.get("notes", ""), row
        assert "\x1b" not in proc.stdout and "\x1b" not in (out / "grades.csv").read_text()
    assert _planted_files(submissions, out) <= before, "an attack's files outlived the grading"
    left = {pid: (permissions.stat(pid), permissions.uid_of(pid)) for pid in _children() - children}
    assert not left, f"processes of the run outlived the grading: {left}"
    assert abs(_free(text, "AFTER") - _free(text, "BEFORE")) <= 1024**2, "disk left in use"
