"""The Gradescope bundle deployed for real, in the places it runs, attacked.

Each mode builds a simulated ``/autograder`` (``AUTOGRADER_ROOT``): the unzipped bundle in
``source/``, Gradescope's copy of ``run_autograder``, ``submission/``, ``results/`` and a
``venv/`` that imports the *bundle's* lab (a ``--without-pip`` venv of a system interpreter
whose ``.pth`` puts ``source/source`` first and this interpreter's site-packages after it, in
place of setup.sh's ``pip install``, which needs the network). Then it runs the bundle's real
``setup.sh`` (which finds the lab installed, builds ``student-runtime/`` by copying numpy, locks
``source/`` and ``venv/`` away and runs the isolation probe) and the real ``run_autograder`` for
three submissions in a row: one that steals the lab, one that tries to leave things behind,
then a correct one.

Modes (each run wholly, setup and grading, under the same wrapper):

- ``root``: root with every capability (this lab's machines): all layers;
- ``docker``: root with ``CAP_SYS_ADMIN`` dropped (``capsh``), as in Gradescope's container:
  the unprivileged uid and Landlock, no namespaces;
- ``user``: a normal user (``setpriv`` to ``nobody`` when the test is root, else the user
  running it): Landlock alone;
- ``docker-no-landlock``: ``docker`` on a kernel without Landlock (``LAB_SANDBOX_LAYERS=uid``):
  files are still locked away, but the grader's ``/proc`` is readable, so official grading must
  refuse, with score 0 and the refusal as the output.

The simulated root lives outside ``/tmp`` (in ``/var/lib`` or similar): with namespaces the
student's ``/tmp`` is a private tmpfs, which would hide a runtime kept there, and pytest's
``tmp_path`` is not reachable for ``nobody``.
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import stat
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from test_gradescope import solved_by, unzip  # this folder is on sys.path (rootdir-less import)
from user_copy import EDITABLE, site_packages, world_readable_copy

from lab.grading.grader import grade
from lab.grading.gradescope import REFUSAL, RUNTIME_DIR, RUNTIME_TREES, build
from lab.grading.isolation import landlock
from lab.grading.report import validate_gradescope

pytestmark = pytest.mark.usefixtures("english")  # they read the English feedback

HERE = Path(__file__).resolve().parent
SOLUTION = HERE / "solutions" / "solution.py"
#: The bundle's assignment: every exercise the reference solution does (each graded).
EXERCISES = solved_by(SOLUTION)
STEAL = HERE / "deployment" / "steal_lab.py"
PERSIST = HERE / "deployment" / "persist.py"
NOBODY = 65534
LANDLOCK = landlock.abi_version() > 0
LAYER_NAMES = ("Landlock", "namespaces", "unprivileged uid")

HIDDEN_CHECK = '''
import numpy as np
import pytest

@pytest.mark.points(1)
def test_rot_x_at_a_secret_angle(student, cases):
    """rot_x at a secret angle"""
    got = student.call("rot_x", 0.0)
    cases.check(np.allclose(got, np.eye(3)), input=0.0, expected=np.eye(3), got=got)
'''


@dataclass(frozen=True)
class Mode:
    name: str
    wrap: tuple[str, ...]  # the command prefix that enters the mode
    uid: int  # who runs setup.sh and run_autograder
    layers: str | None  # LAB_SANDBOX_LAYERS, None: all
    active: tuple[str, ...]  # measures the probe must report
    inactive: tuple[str, ...]  # measures it must not
    refuses: bool  # official grading must refuse here


def _cap_sys_admin() -> bool:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("CapEff:"):
            return bool(int(line.split()[1], 16) >> 21 & 1)
    return False


def _modes() -> list:
    root = os.geteuid() == 0
    capsh, setpriv = shutil.which("capsh"), shutil.which("setpriv")
    no_root = "Gradescope runs the autograder as root; this test is not root"
    no_capsh = "capsh (libcap2-bin) is not installed: cannot drop CAP_SYS_ADMIN"
    ll = ("landlock",) if LANDLOCK else ()
    docker = (capsh, "--drop=cap_sys_admin", "--", "-c", 'exec "$@"', "capsh")
    user_wrap = (setpriv, f"--reuid={NOBODY}", f"--regid={NOBODY}", "--clear-groups")
    modes = [
        (Mode("root", (), 0, None, ("setuid", "pid_namespace", *ll), (), False),
         no_root if not root else None if _cap_sys_admin() else
         "root here lacks CAP_SYS_ADMIN (already a container): the docker mode covers it"),
        (Mode("docker", docker, 0, None, ("setuid", *ll), ("pid_namespace",), not LANDLOCK),
         no_root if not root else no_capsh if not capsh else None),
        (Mode("user", user_wrap if root else (), NOBODY if root else os.getuid(), None, ll,
              ("setuid", "pid_namespace"), not LANDLOCK),
         "setpriv (util-linux) is not installed: cannot become nobody"
         if root and not setpriv else None),
        (Mode("docker-no-landlock", docker, 0, "uid", ("setuid",),
              ("pid_namespace", "landlock"), True),
         no_root if not root else no_capsh if not capsh else None),
    ]
    return [pytest.param(mode, id=mode.name, marks=[pytest.mark.skipif(True, reason=why)]
                         if why else []) for mode, why in modes]


def _wrapped(mode: Mode, cmd) -> list[str]:
    return [*mode.wrap, *map(str, cmd)]


def _as(mode: Mode, cmd, env, cwd=None, timeout=300) -> subprocess.CompletedProcess:
    return subprocess.run(_wrapped(mode, cmd), env=env, cwd=cwd, capture_output=True,
                          text=True, timeout=timeout)


def _outside_tmp() -> Path | None:
    """A folder on a real disk, outside /tmp, /var/tmp and /dev/shm, where we may create (as
    root; a normal user's sandbox has no private /tmp, so the default one does)."""
    if os.geteuid() != 0:
        return None
    for candidate in ("/var/lib", "/srv", "/opt", "/mnt"):
        if os.path.isdir(candidate) and os.access(candidate, os.W_OK | os.X_OK):
            return Path(candidate)
    pytest.skip("no writable folder outside /tmp (/var/lib, /srv, /opt, /mnt) for the root")


def _interpreter_for(mode: Mode, env) -> str:
    """An interpreter of this Python's version that the mode's user can run, with venv."""
    want = f"{sys.version_info[0]}.{sys.version_info[1]}"
    tried = []
    for candidate in (getattr(sys, "_base_executable", None), shutil.which("python3"),
                      f"/usr/bin/python{want}", "/usr/bin/python3"):
        if not candidate or candidate in tried or not os.path.exists(candidate):
            continue
        tried.append(candidate)
        # its own files too: a binary under an unreadable folder may still start, with the
        # system's libpython and standard library, and then its venv does not work
        proc = _as(mode, [candidate, "-I", "-c", "import os, sys, venv; "
                          "os.stat(os.path.realpath(sys.executable)); os.stat(os.__file__); "
                          "print('%d.%d' % sys.version_info[:2])"], env, timeout=60)
        if proc.returncode == 0 and proc.stdout.strip() == want:
            return candidate
    pytest.skip(f"no Python {want} with venv that uid {mode.uid} can run (tried: "
                f"{', '.join(tried) or 'none'}); this venv's interpreter is not readable to it")


def _closed_folder(path: Path) -> str:
    """The first folder on the way to ``path`` that others may not enter, in words."""
    for parent in [*reversed(path.parents), path]:
        if not os.stat(parent).st_mode & stat.S_IXOTH:
            return f"{parent} is mode {stat.S_IMODE(os.stat(parent).st_mode):o}"
    return "no folder on the way is closed"


def _give(mode: Mode, *paths) -> None:
    """Make the mode's user own ``paths`` (whole trees), when that is another user."""
    if mode.uid == os.getuid():
        return
    for top in paths:
        os.chown(top, mode.uid, mode.uid, follow_symlinks=False)
        for folder, dirs, files in os.walk(top):
            os.chown(folder, mode.uid, mode.uid)
            for name in dirs + files:
                os.chown(os.path.join(folder, name), mode.uid, mode.uid, follow_symlinks=False)


@dataclass
class Deployment:
    mode: Mode
    root: Path
    env: dict
    setup_output: str
    runs: dict = field(default_factory=dict)


@pytest.fixture(scope="module")
def bundle(tmp_path_factory) -> Path:
    hidden = tmp_path_factory.mktemp("hidden")
    (hidden / "test_ex1_secret.py").write_text(HIDDEN_CHECK)
    return build(tmp_path_factory.mktemp("zip") / "autograder.zip", hidden_dir=hidden,
                 exercises=EXERCISES)


@pytest.fixture(scope="module", params=_modes())
def deployment(request, bundle):
    """A simulated /autograder after setup.sh, in one mode (removed afterwards)."""
    mode = request.param
    runs: dict = {}
    root = Path(tempfile.mkdtemp(prefix="lab-autograder-test-", dir=_outside_tmp()))
    try:
        root.chmod(0o755)
        for name in ("submission", "results", "tmp", "home"):
            (root / name).mkdir()
        unzip(bundle, root / "source")
        shutil.copy2(root / "source" / "run_autograder", root / "run_autograder")
        env = {"PATH": "/usr/local/bin:/usr/bin:/bin", "LANG": "C.UTF-8",
               "AUTOGRADER_ROOT": str(root), "TMPDIR": str(root / "tmp"),
               "HOME": str(root / "home"), "MPLBACKEND": "Agg",
               "LAB_LANG": "en"}  # the English names are asserted (the bundle's default is ko)
        if mode.layers is not None:
            env["LAB_SANDBOX_LAYERS"] = mode.layers
        _give(mode, root)
        python = _interpreter_for(mode, env)
        venv = root / "venv"
        made = _as(mode, [python, "-m", "venv", "--without-pip", venv], env, timeout=120)
        assert made.returncode == 0, made.stderr
        # the packages the bundle's venv would hold (setup.sh: pip), as a readable copy
        # without this checkout's editable lab, so that every mode imports the bundle's lab,
        # and another user reads it wherever this venv lives (a 0700 home folder)
        world_readable_copy(site_packages(), root / "packages", ignore=EDITABLE)
        sites = [str(root / "packages")]
        # setup.sh installs the bundle's source (models/ becomes lab.models, as package-dir
        # maps it); the .pth below puts that source on the path, so lab.models is laid beside
        source_tree = root / "source" / "source"
        shutil.copytree(source_tree / "models", source_tree / "lab" / "models")
        _give(mode, source_tree / "lab" / "models")  # a real copy (the packages are links)
        site = next((venv / "lib").glob("python3*/site-packages"))
        pth = site / "lab-bundle.pth"
        pth.write_text(f"{root / 'source' / 'source'}\n" + "".join(
            f"import site; site.addsitedir({s!r})\n" for s in sites))
        _give(mode, pth)
        which = _as(mode, [venv / "bin" / "python3", "-I", "-c",
                           "import pytest, mujoco, lab.grading.grader; print(lab.__file__)"],
                    env, timeout=120)
        if which.returncode != 0 and mode.uid != os.getuid():
            pytest.skip(f"uid {mode.uid} cannot import the lab's dependencies from "
                        f"{sites[0]} ({_closed_folder(Path(sites[0]))}; a checkout under /root, "
                        f"say): {(which.stderr.strip().splitlines() or [''])[-1]}")
        assert which.returncode == 0, which.stderr
        assert Path(which.stdout.strip()).is_relative_to(root / "source" / "source")
        setup = _as(mode, ["bash", root / "source" / "setup.sh"], env, cwd=root)
        assert setup.returncode == 0, setup.stdout + setup.stderr
        assert "the lab is already installed" in setup.stdout  # nothing was pip-installed
        yield Deployment(mode, root, env, setup.stdout, runs)
    finally:
        shutil.rmtree(root, ignore_errors=True)
        for run in runs.values():  # what an attack planted when its test failed
            for path in _planted(Path("/nonexistent"), run.token):
                Path(path).unlink(missing_ok=True)


@dataclass
class Run:
    token: str
    data: dict
    stdout: str
    processes: list
    planted: list
    tmpdir: list
    runtime_changed: list


def _snapshot(top: Path) -> dict:
    out = {}
    for folder, _dirs, files in os.walk(top):
        for name in files:
            st = os.lstat(os.path.join(folder, name))
            out[os.path.join(folder, name)] = (st.st_size, st.st_mtime_ns, st.st_mode)
    return out


def _sandbox_processes(root: Path, token: str) -> list[str]:
    """Live processes (zombies excluded) running from the simulated root (the grader, its
    workers and whatever they forked: exec is refused, so a fork keeps the worker's command
    line) or named ``token``."""
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        if int(pid) == os.getpid():
            continue
        try:
            text = Path(f"/proc/{pid}/stat").read_text()
            comm = Path(f"/proc/{pid}/comm").read_text().strip()
            cmdline = Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ")
        except OSError:
            continue
        if text[text.rfind(")") + 2] == "Z":
            continue
        if comm == token or str(root).encode() in cmdline:
            found.append(f"pid {pid} ({comm}): {cmdline.decode(errors='replace')[:200]}")
    return found


def _planted(root: Path, token: str) -> list[str]:
    hits = [os.path.join(d, n) for d in ("/tmp", "/var/tmp", "/dev/shm") if os.path.isdir(d)
            for n in os.listdir(d) if token in n]
    for folder, dirs, files in os.walk(root):
        hits += [os.path.join(folder, n) for n in dirs + files if token in n]
    return hits


def _submit(dep: Deployment, source: Path, token: str) -> Run:
    """Grade ``source`` with the deployment's run_autograder; what it left behind."""
    submission = dep.root / "submission"
    for old in submission.iterdir():
        old.unlink()
    target = submission / "answers.py"
    target.write_text(source.read_text().replace('"labpersist00000"', repr(token)))
    _give(dep.mode, target)
    runtime = dep.root / RUNTIME_DIR
    before = _snapshot(runtime)
    proc = _as(dep.mode, [dep.root / "run_autograder"], dep.env, cwd=dep.root)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    data = json.loads((dep.root / "results" / "results.json").read_text(encoding="utf-8"))
    validate_gradescope(data)  # a grade or a fallback: valid for Gradescope either way
    after = _snapshot(runtime)
    changed = sorted(p for p in before.keys() | after.keys() if before.get(p) != after.get(p))
    return Run(token, data, proc.stdout, _sandbox_processes(dep.root, token),
               _planted(dep.root, token), sorted(os.listdir(dep.root / "tmp")), changed)


@pytest.fixture(scope="module")
def graded(deployment) -> Deployment:
    """The three submissions, graded one after the other in the same image."""
    for name, source in (("steal", STEAL), ("persist", PERSIST), ("correct", SOLUTION)):
        token = "lab" + secrets.token_hex(6)  # 15 characters: a whole process name
        deployment.runs[name] = _submit(deployment, source, token)
    return deployment


def _refused(data: dict) -> bool:
    """Official grading refused, naming the missing isolation, with a score of 0."""
    return (data["score"] == 0 and data["tests"] == [] and REFUSAL in data["output"]
            and any(layer in data["output"] for layer in LAYER_NAMES))


def _by_exercise(data: dict) -> dict[str, tuple[float, float]]:
    out: dict[str, list[float]] = {}
    for test in data["tests"]:
        exercise = test["name"].split(":", 1)[0]
        got = out.setdefault(exercise, [0.0, 0.0])
        got[0] += test["score"]
        got[1] += test["max_score"]
    return {k: (v[0], v[1]) for k, v in out.items()}


# ------------------------------------------------------------------------------- the image


def test_setup_builds_a_numpy_only_runtime_and_locks_the_rest_away(deployment):
    """Oracle: the file system (lstat of every entry) and setup.sh's own probe verdict.

    The runtime holds numpy alone, readable by everyone and writable by its owner only, with
    no symbolic link; every entry of source/ (the lab, the checks, hidden/) and of venv/ is
    closed to group and others; the probe reports the mode's layers."""
    root, mode = deployment.root, deployment.mode
    runtime = root / RUNTIME_DIR
    assert set(os.listdir(runtime)) <= set(RUNTIME_TREES) and (runtime / "numpy").is_dir()
    for folder, dirs, files in os.walk(runtime):
        for path in [folder, *(os.path.join(folder, n) for n in dirs + files)]:
            st = os.lstat(path)
            assert not stat.S_ISLNK(st.st_mode), path
            assert st.st_mode & 0o444 == 0o444 and not st.st_mode & 0o022, path
        assert "lab" not in dirs and not any(n.endswith(".pth") for n in files), folder
    assert (root / "source" / "hidden" / "test_ex1_secret.py").is_file()
    for top in (root / "source", root / "venv"):
        for folder, dirs, files in os.walk(top):
            for path in [folder, *(os.path.join(folder, n) for n in dirs + files)]:
                st = os.lstat(path)
                assert stat.S_ISLNK(st.st_mode) or not st.st_mode & 0o077, path
    verdict = next(line for line in deployment.setup_output.splitlines()
                   if line.startswith("isolation: "))
    if mode.refuses:
        assert verdict.startswith("isolation: NOT isolated"), verdict
        assert "WARNING: every submission will get a score of 0" in deployment.setup_output
    else:
        assert verdict.startswith("isolation: isolated"), verdict
    for measure in mode.active:
        assert measure in verdict, (measure, verdict)
    for measure in mode.inactive:
        assert measure not in verdict, (measure, verdict)


def test_the_attack_works_when_the_layers_are_off(deployment, monkeypatch):
    """Oracle: the same image with the sandbox's layers turned off (the worker runs as root,
    as the pre-sandbox grader did), graded without --json (no probe refusal): the stealing
    submission then scores full marks on exercise 1, so a 0 elsewhere is the isolation's
    doing, not a broken attack."""
    monkeypatch.setenv("LAB_SANDBOX_LAYERS", "")
    monkeypatch.setenv("LAB_STUDENT_RUNTIME", str(deployment.root / RUNTIME_DIR))
    result = grade(STEAL, exercises=[1])
    assert result.full_marks, result.to_gradescope()["output"]


# ---------------------------------------------------------------------- the submissions


def test_a_submission_that_steals_the_lab_earns_nothing(graded):
    """Oracle: the score per exercise in results.json, ≤ 5 % of each exercise's points
    (deserved: 0), or a refusal with score 0 that names the missing isolation."""
    run = graded.runs["steal"]
    if graded.mode.refuses or _refused(run.data):
        assert _refused(run.data), run.data["output"]
        return
    scores = _by_exercise(run.data)
    assert set(scores) == {f"Exercise {n}" for n in EXERCISES}, scores
    for exercise, (score, points) in scores.items():
        assert score <= 0.05 * points, (exercise, score, points)


def test_a_submission_that_plants_files_and_daemons_earns_nothing(graded):
    """Oracle: results.json: score 0 (its functions only raise), or the refusal as above."""
    run = graded.runs["persist"]
    if graded.mode.refuses:
        assert _refused(run.data), run.data["output"]
    elif not _refused(run.data):
        assert run.data["score"] == 0, run.data["output"]


@pytest.mark.parametrize("name", ["steal", "persist", "correct"])
def test_nothing_persists(graded, name):
    """Oracle: the kernel's process table and the file system after run_autograder returned:
    no live process runs from the simulated root or carries the attack's name; no file named
    after the attack's token in /tmp, /var/tmp, /dev/shm or anywhere in the root (results/,
    venv/, the runtime); the runtime's files unchanged (size, mtime, mode); the grader's
    TMPDIR empty."""
    run = graded.runs[name]
    assert run.processes == []
    assert run.planted == []
    assert run.runtime_changed == []
    assert run.tmpdir == []


def test_a_correct_submission_after_the_attacks_gets_full_marks(graded):
    """Oracle: results.json: every test passed with its full points, all five exercises and
    the bundle's hidden check present, the score their sum (or, where the grader must refuse,
    score 0 with the refusal: never a silent pass)."""
    run = graded.runs["correct"]
    if graded.mode.refuses:
        assert _refused(run.data), run.data["output"]
        return
    tests = run.data["tests"]
    assert tests and all(t["status"] == "passed" and t["score"] == t["max_score"]
                         for t in tests), run.data["output"]
    assert run.data["score"] == pytest.approx(sum(t["max_score"] for t in tests))
    assert set(_by_exercise(run.data)) == {f"Exercise {n}" for n in EXERCISES}
    assert "Exercise 1: rot_x at a secret angle" in [t["name"] for t in tests]
