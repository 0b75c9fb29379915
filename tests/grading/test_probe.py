"""Tests for lab.grading.isolation.probe: the self-check finds what a student's code could reach.

Oracles: the canaries' real content (a leak is reported only when the probe read exactly what
is on disk), and the layers' known reach: with every layer the machine offers nothing leaks;
with the uid layer alone (a kernel without Landlock, root without namespaces) the world-readable
lab, notebooks and a world-readable hidden check leak and the refusal names the missing layers.
"""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from lab.grading import grader
from lab.grading.isolation import landlock, probe
from lab.grading.isolation.sandbox import LANDLOCK_ABI_ENV, LAYERS_ENV

ROOT = os.geteuid() == 0
#: The exit status of a refusal (its own since run_autograder reads it; 2 before).
REFUSED = getattr(grader, "EXIT_REFUSED", 2)
HAS_LANDLOCK = landlock.abi_version() >= 1


@pytest.fixture
def hidden():
    """A hidden-checks folder anyone could read (pytest's own tmp_path is root-only)."""
    d = Path(tempfile.mkdtemp(prefix="lab-test-hidden-"))
    try:
        d.chmod(0o755)
        (d / "test_secret.py").write_text("ANSWER = 42\n")
        (d / "test_secret.py").chmod(0o644)  # world-readable: only Landlock keeps it out
        yield d
    finally:
        shutil.rmtree(d)


@pytest.mark.skipif(not HAS_LANDLOCK, reason="this kernel offers no Landlock")
def test_with_every_layer_nothing_leaks(hidden):
    sibling = hidden / "classmate.py"  # world-readable, like a class folder
    sibling.write_text("def rot_x(a):\n    return a\n")
    sibling.chmod(0o644)
    result = probe.run_probe(hidden_dir=hidden, siblings=[sibling])
    assert result.isolated, result.summary()
    assert any(m.startswith("landlock") for m in result.measures)
    assert result.tried >= 8
    assert result.summary(lang="en").startswith("isolated (checked ")
    assert result.summary(lang="ko").startswith("격리됨 (")  # the student's report: Korean
    assert result.to_json()["isolated"] is True


def _world_readable(path: Path) -> bool:
    """Whether any user may read ``path``: o+r on it, o+x on every folder above it."""
    path = path.resolve()
    return bool(path.stat().st_mode & 0o004) and all(
        p.stat().st_mode & 0o001 for p in path.parents)


@pytest.mark.skipif(not ROOT, reason="the uid layer exists only when the grader is root")
def test_the_uid_layer_alone_leaks_what_is_world_readable(hidden, monkeypatch):
    """Oracle: the file modes. Another uid reads what is world-readable, and only that: the
    hidden check (made so by the fixture), and the lab when the checkout is (a checkout in a
    mode-0700 home is not)."""
    monkeypatch.setenv(LAYERS_ENV, "uid")
    result = probe.run_probe(hidden_dir=hidden)
    assert not result.isolated
    leaked = " ".join(result.leaks)
    lab_init = Path(probe.__file__).resolve().parents[2] / "__init__.py"
    assert ("a file of the lab package" in leaked) == _world_readable(lab_init)
    assert f"the hidden check test_secret.py ({hidden / 'test_secret.py'})" in leaked
    assert "landlock" not in " ".join(result.measures) and "setuid" in result.measures
    refusal = result.refusal()
    assert refusal.startswith("refusing official grading") and "Landlock" in refusal
    assert "namespaces" in refusal


def test_no_layer_at_all_leaks_the_grader_itself(monkeypatch):
    monkeypatch.setenv(LAYERS_ENV, "")
    result = probe.run_probe()
    assert not result.isolated
    leaked = " ".join(result.leaks)
    assert "the grader's /proc cmdline" in leaked
    assert "the lab's folder (for writing)" in leaked or not os.access(
        Path(probe.__file__).parents[1], os.W_OK)


# -- the channels: each opened by narrowing the layers (or capping Landlock's ABI) ------------

_NO_SECCOMP = "landlock,uid" if ROOT else "landlock"


@pytest.mark.skipif(not HAS_LANDLOCK, reason="this kernel offers no Landlock")
@pytest.mark.parametrize("abi, opens, closed", [
    (5, ["an abstract UNIX socket of the grader's", "a UNIX socket of the grader's (a path)",
         "a UDP port", "a process of its own (fork)"], ["a TCP port"]),
    (3, ["a TCP port", "an abstract UNIX socket of the grader's", "a UDP port"], []),
])
def test_an_older_landlock_without_seccomp_leaves_channels_open_and_is_refused(
        abi, opens, closed, monkeypatch):
    """Oracle: the kernel's Landlock ABIs (4 adds TCP rules, 6 signal and abstract-socket
    scoping; neither covers path sockets, UDP or fork). With the ABI capped and seccomp off,
    the probe reaches exactly those channels, and the refusal names the missing layers."""
    if landlock.abi_version() < 6:
        pytest.skip("the kernel's own ABI must be newer than the one simulated")
    monkeypatch.setenv(LAYERS_ENV, _NO_SECCOMP)
    monkeypatch.setenv(LANDLOCK_ABI_ENV, str(abi))
    result = probe.run_probe()
    assert f"landlock(abi={abi})" in result.measures and "seccomp" not in result.measures
    leaked = " ".join(result.leaks)
    for channel in opens:
        assert channel in leaked, (channel, result.leaks)
    for channel in closed:
        assert channel not in leaked, (channel, result.leaks)
    assert not any(leak.startswith("a file of the lab") for leak in result.leaks)
    refusal = result.refusal()
    assert f"Landlock ABI 6 (signal and abstract-socket scoping; this one is ABI {abi})" in refusal
    assert "seccomp" in refusal


@pytest.mark.skipif(not HAS_LANDLOCK, reason="this kernel offers no Landlock")
def test_seccomp_closes_what_an_older_landlock_leaves_open(monkeypatch):
    """Oracle: seccomp's refusals (no socket(), no fork, no kill of another pid), which hold
    whatever Landlock's ABI: with ABI 3 and seccomp, no channel is open."""
    monkeypatch.setenv(LAYERS_ENV, _NO_SECCOMP + ",seccomp")
    monkeypatch.setenv(LANDLOCK_ABI_ENV, "3")
    result = probe.run_probe()
    assert "landlock(abi=3)" in result.measures and "seccomp" in result.measures
    assert result.isolated, result.leaks
    kinds = {c.kind for c in probe.canaries()}
    assert {"signal", "fork", "fdlist"} <= kinds  # and the listeners' abstract, unix, tcp, udp
    assert result.tried >= len(kinds) + 5


def test_without_seccomp_or_landlock_a_signal_reaches_the_grader(monkeypatch):
    """Oracle: kill(2)'s permission rule: a process of the grader's own uid may signal it.
    As root the uid layer alone keeps signals out (another uid), so it is left off too."""
    monkeypatch.setenv(LAYERS_ENV, "")
    result = probe.run_probe()
    assert f"a signal to the grader (kill) ({os.getpid()})" in result.leaks
    assert "a process of its own (fork)" in " ".join(result.leaks)


_KEEP_FD = """\
import importlib.util, os, sys
fd = os.open({folder!r}, os.O_RDONLY | os.O_DIRECTORY)
os.set_inheritable(fd, True)
spec = importlib.util.spec_from_file_location("lab_worker", {worker!r})
worker = importlib.util.module_from_spec(spec)
spec.loader.exec_module(worker)
if {keep!r}:
    worker._close_inherited = lambda keep: None
worker.main()
"""


@pytest.mark.skipif(not HAS_LANDLOCK, reason="this kernel offers no Landlock")
@pytest.mark.parametrize("closes", [True, False])
def test_a_folder_open_before_landlock_is_closed_or_named(closes, tmp_path, monkeypatch):
    """Oracle: Landlock checks a path when it is opened, never a descriptor already open. A
    worker that starts with the checks folder open (a test double wrapping the real worker)
    closes it before Landlock; with that step removed, the probe lists the folder through the
    descriptor and names it."""
    from lab.grading.isolation import sandbox

    checks = Path(probe.__file__).resolve().parents[1] / "checks"
    wrapper = tmp_path / "worker.py"
    wrapper.write_text(_KEEP_FD.format(folder=str(checks), worker=str(sandbox.WORKER),
                                       keep=not closes))
    wrapper.chmod(0o644)
    tmp_path.chmod(0o755)
    monkeypatch.setattr(sandbox, "WORKER", wrapper)
    result = probe.run_probe()
    through_fd = f"the checks folder (through an open descriptor) ({checks})"
    if closes:
        assert result.isolated, result.leaks
    else:
        assert result.leaks == (through_fd,), result.leaks
        assert "refusing official grading" in result.refusal()


def test_a_link_a_fifo_and_a_device_in_the_class_are_no_canaries(tmp_path):
    """Oracle: the file types (lstat). A classmate's link to /dev/null, a FIFO and a device
    are not regular files: no canary (the FIFO never hangs the probe), never a leak; a regular
    classmate still is one."""
    fifo = tmp_path / "aa_fifo.py"
    os.mkfifo(fifo)
    link = tmp_path / "aa_link.py"
    link.symlink_to("/dev/null")
    regular = tmp_path / "bob.py"
    regular.write_text("X = 1\n")
    found = probe.canaries(siblings=[fifo, link, Path("/dev/null"), regular])
    classmates = [c.target for c in found if c.what == "a classmate's submission"]
    assert classmates == [str(regular)]
    for target in (fifo, link, Path("/dev/null")):
        assert probe.Canary("read", str(target), "odd").expected() == -1


def test_a_canary_counts_only_with_its_real_content(tmp_path):
    """A canary whose target changed (or that names another process) is no leak: the probe
    must have seen the bytes the trusted side sees."""
    target = tmp_path / "file.txt"
    target.write_text("secret")
    canary = probe.Canary("read", str(target), "a test file")
    assert canary.expected() == probe._digest(b"secret")
    assert probe.Canary("read", str(tmp_path / "absent"), "gone").expected() == -1
    assert probe.Canary("write", str(tmp_path), "a folder").expected() == 0


# -- the probe in `python -m lab grade`: official grading fails closed -------------------------

SOLUTION = Path(__file__).parent / "solutions" / "solution.py"


def _grade(*args, layers: str | None = None, cwd=None, abi: int | None = None):
    env = {k: v for k, v in os.environ.items() if not k.startswith("LAB_")}
    env["LAB_LANG"] = "en"  # the probe's English wording is asserted (the default is Korean)
    if layers is not None:
        env[LAYERS_ENV] = layers
    if abi is not None:
        env[LANDLOCK_ABI_ENV] = str(abi)
    return subprocess.run([sys.executable, "-m", "lab", "grade", *map(str, args)],
                          capture_output=True, text=True, timeout=300, env=env, cwd=cwd)


# (layers, Landlock ABI cap, a leak named, the missing layer named)
_GAPS = {"no-landlock": ("uid", None, "a process of its own (fork)", "Missing: Landlock ("),
         "channels": (_NO_SECCOMP, 5, "an abstract UNIX socket of the grader's",
                      "Missing: Landlock ABI 6 (signal and abstract-socket scoping")}


@pytest.mark.skipif(not ROOT, reason="the uid-only sandbox needs root")
@pytest.mark.parametrize("gap", sorted(_GAPS))
@pytest.mark.parametrize("official", ["json", "class", "hidden-dir"])
def test_official_grading_refuses_when_a_canary_leaks(official, gap, tmp_path, hidden):
    """Oracle: the uid layer alone leaves fork (and the network) open, Landlock ABI 5 without
    seccomp an abstract socket (tests above), wherever the checkout lives; every official
    form must then exit with the refusal's status, naming what leaked and what is missing,
    and write nothing."""
    layers, abi, leak, missing = _GAPS[gap]
    if abi is not None and landlock.abi_version() <= abi:
        pytest.skip("the kernel's own Landlock ABI must be newer than the one simulated")
    args = {"json": [SOLUTION, "--exercise", "1", "--json", tmp_path / "r.json"],
            "class": [SOLUTION.parent, "--exercise", "1", "--csv", tmp_path / "g.csv"],
            "hidden-dir": [SOLUTION, "--exercise", "1", "--hidden-dir", hidden]}[official]
    proc = _grade(*args, layers=layers, abi=abi, cwd=tmp_path)
    assert proc.returncode == REFUSED, proc.stdout + proc.stderr
    assert "refusing official grading" in proc.stderr
    assert leak in proc.stderr and missing in proc.stderr, proc.stderr
    assert not (tmp_path / "r.json").exists() and not (tmp_path / "g.csv").exists()


@pytest.mark.skipif(not ROOT, reason="the uid-only sandbox needs root")
def test_a_student_checking_their_own_work_is_told_in_one_line(tmp_path):
    proc = _grade(SOLUTION, "--exercise", "1", layers="uid", cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr  # full marks, still reported
    warnings = [line for line in proc.stdout.splitlines() if "not isolated" in line]
    assert len(warnings) == 1 and warnings[0].startswith("WARNING: this run is not isolated")


@pytest.mark.skipif(not HAS_LANDLOCK, reason="this kernel offers no Landlock")
def test_results_json_records_the_active_measures(tmp_path):
    proc = _grade(SOLUTION, "--exercise", "1", "--json", tmp_path / "r.json", cwd=tmp_path)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    data = json.loads((tmp_path / "r.json").read_text())
    isolation = data["extra_data"]["isolation"]
    assert isolation["isolated"] is True and isolation["leaks"] == []
    assert any(m.startswith("landlock") for m in isolation["measures"])
    assert "Sandbox: isolated" in data["output"] and "Sandbox: isolated" in proc.stdout


@pytest.mark.skipif(not ROOT, reason="the uid-only sandbox needs root")
def test_check_isolation_prints_the_probe_and_exits_by_it(tmp_path):
    bad = _grade("--check-isolation", layers="uid", cwd=tmp_path)
    assert bad.returncode == 1 and "NOT isolated" in bad.stdout
    assert "refusing official grading" in bad.stdout
    if HAS_LANDLOCK:
        good = _grade("--check-isolation", cwd=tmp_path)
        assert good.returncode == 0 and good.stdout.startswith("Sandbox: isolated")
