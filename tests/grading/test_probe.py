"""Tests for lab.grading.probe: the self-check finds what a student's code could reach.

Oracles: the canaries' real content (a leak is reported only when the probe read exactly what
is on disk), and the layers' known reach: with every layer the machine offers nothing leaks;
with the uid layer alone (a kernel without Landlock, root without namespaces) the world-readable
lab, notebooks and a world-readable hidden check leak and the refusal names the missing layers.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from pathlib import Path

import pytest

from lab.grading import landlock, probe
from lab.grading.sandbox import LAYERS_ENV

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
    assert "isolated" in result.summary() and result.to_json()["isolated"] is True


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
