"""Tests for lab.grading.probe: the self-check finds what a student's code could reach.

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

from lab.grading.isolation import landlock, probe
from lab.grading.isolation.sandbox import LAYERS_ENV

ROOT = os.geteuid() == 0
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


@pytest.mark.skipif(not ROOT, reason="the uid layer exists only when the grader is root")
def test_the_uid_layer_alone_leaks_what_is_world_readable(hidden, monkeypatch):
    monkeypatch.setenv(LAYERS_ENV, "uid")
    result = probe.run_probe(hidden_dir=hidden)
    assert not result.isolated
    leaked = " ".join(result.leaks)
    assert "a file of the lab package" in leaked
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


def _grade(*args, layers: str | None = None, cwd=None):
    env = {k: v for k, v in os.environ.items() if not k.startswith("LAB_")}
    env["LAB_LANG"] = "en"  # the probe's English wording is asserted (the default is Korean)
    if layers is not None:
        env[LAYERS_ENV] = layers
    return subprocess.run([sys.executable, "-m", "lab", "grade", *map(str, args)],
                          capture_output=True, text=True, timeout=300, env=env, cwd=cwd)


@pytest.mark.skipif(not ROOT, reason="the uid-only sandbox needs root")
@pytest.mark.parametrize("official", ["json", "class", "hidden-dir"])
def test_official_grading_refuses_when_a_canary_leaks(official, tmp_path, hidden):
    """Oracle: the uid layer alone leaks the world-readable lab (test above); every official
    form must then exit 2 naming what leaked and what is missing, and write nothing."""
    args = {"json": [SOLUTION, "--exercise", "1", "--json", tmp_path / "r.json"],
            "class": [SOLUTION.parent, "--exercise", "1", "--csv", tmp_path / "g.csv"],
            "hidden-dir": [SOLUTION, "--exercise", "1", "--hidden-dir", hidden]}[official]
    proc = _grade(*args, layers="uid", cwd=tmp_path)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    assert "refusing official grading" in proc.stderr
    assert "a file of the lab package" in proc.stderr and "Missing: Landlock" in proc.stderr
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
