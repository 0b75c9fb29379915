"""Tests for lab.grading.isolation.permissions: the sandbox uid, and locking secrets away from it.

Oracles: the file system's own mode bits after lock_away (and the target of a symbolic link,
which must not change), /etc/passwd and /proc for the uid choice (no passwd entry, no running
process), and the kernel's DAC as seen by that uid (a locked file cannot be read by it).
"""

from __future__ import annotations

import os
import pwd
import shutil
import stat
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from lab.grading.isolation import permissions


def _mode(path) -> int:
    return stat.S_IMODE(os.lstat(path).st_mode)


def test_lock_away_removes_group_and_other_access_without_following_links(tmp_path):
    tree = tmp_path / "source"
    (tree / "lab").mkdir(parents=True)
    (tree / "lab" / "rotations.py").write_text("def rot_x(a): ...\n")
    (tree / "lab" / "rotations.py").chmod(0o644)
    (tree / "lab").chmod(0o755)
    outside = tmp_path / "outside.txt"
    outside.write_text("not ours")
    outside.chmod(0o644)
    (tree / "link").symlink_to(outside)
    assert permissions.lock_away(tree, tmp_path / "absent") == [str(tree)]
    assert _mode(tree) & 0o077 == 0  # group/other bits gone
    assert _mode(tree / "lab") == 0o700 and _mode(tree / "lab" / "rotations.py") == 0o600
    assert _mode(outside) == 0o644  # the link's target is untouched


def test_pick_ids_gives_a_uid_nobody_uses():
    uid, gid = permissions.pick_ids()
    assert uid != 0 and gid != 0
    if uid != permissions.NOBODY:
        with pytest.raises(KeyError):
            pwd.getpwuid(uid)
    assert uid not in permissions.process_uids()


@pytest.mark.skipif(os.geteuid() != 0, reason="switching uid needs root")
def test_a_locked_file_is_unreadable_to_the_sandbox_uid():
    folder = Path(tempfile.mkdtemp(prefix="lab-test-lock-"))  # world-searchable, unlike tmp_path
    secret = folder / "answers.py"
    secret.write_text("ANSWER = 42\n")
    secret.chmod(0o644)
    folder.chmod(0o755)
    uid, gid = permissions.pick_ids()
    read = [sys.executable, "-I", "-S", "-c",
            f"import os; os.setgid({gid}); os.setuid({uid}); open({str(secret)!r}).read()"]
    if not os.access(sys.executable, os.X_OK):
        pytest.skip("no interpreter to run as another uid")
    before = subprocess.run(read, capture_output=True, text=True, timeout=60)
    permissions.lock_away(secret)
    after = subprocess.run(read, capture_output=True, text=True, timeout=60)
    shutil.rmtree(folder)
    assert before.returncode == 0, before.stderr  # the control: readable before
    assert after.returncode != 0 and "PermissionError" in after.stderr
