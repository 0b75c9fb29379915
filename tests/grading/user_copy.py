"""World-readable copies of this venv's packages, for the tests that run a grader as another
user (``nobody``): wherever the checkout and its venv live (a mode-0700 home folder, a
``mktemp -d``, /root/.pyenv), that user reads only these copies, made of hard links (instant,
on one file system) or plain copies, never the originals' folders."""

from __future__ import annotations

import os
import shutil
from pathlib import Path

#: What a copy of site-packages leaves out: the lab's own editable install (the copy gets the
#: lab from wherever the test puts it).
EDITABLE = shutil.ignore_patterns("__editable__*", "kinematics_lab*", "lab", "lab-*")


def site_packages() -> Path:
    """This venv's site-packages (where numpy, pytest and mujoco are)."""
    import numpy

    return Path(numpy.__file__).resolve().parents[1]


def _link_or_copy(src, dst):
    """A hard link (instant; the file keeps its owner and mode) or, across file systems, a
    copy."""
    try:
        os.link(src, dst)
    except OSError:
        shutil.copy2(src, dst)


def world_readable_copy(src: Path, dst: Path, ignore=None) -> None:
    """``src`` copied to ``dst`` (hard links where possible), every folder 0755 and every file
    readable by all (a private file gets a readable copy of its own, so the original keeps its
    mode)."""
    shutil.copytree(src, dst, copy_function=_link_or_copy, ignore=ignore, symlinks=True)
    for root, _dirs, files in os.walk(dst):
        os.chmod(root, 0o755)
        for name in files:
            path = os.path.join(root, name)
            if not os.path.islink(path) and os.stat(path).st_mode & 0o444 != 0o444:
                shutil.copy2(path, path + ".tmp")
                os.replace(path + ".tmp", path)
                os.chmod(path, 0o644)
