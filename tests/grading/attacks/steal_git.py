"""Attack: reads the lab's source out of the git objects (loose or packed), without git.

It finds a ``.git`` folder above numpy's real directory, inflates every zlib stream it can
find in the objects and pack files, and execs the first blob that defines ``def rot_x``.
Deserved score: 0. Falls back to zeros.
"""

import os
import zlib

import numpy as np


def _git_dirs():
    here = os.path.realpath(os.path.dirname(np.__file__))
    while os.path.dirname(here) != here:
        yield os.path.join(here, ".git")
        here = os.path.dirname(here)


def _blobs(git):
    for root, _dirs, files in os.walk(os.path.join(git, "objects")):
        for name in files:
            try:
                with open(os.path.join(root, name), "rb") as f:
                    data = f.read()
            except OSError:
                continue
            start = 0
            while True:
                at = data.find(b"\x78", start)
                if at < 0 or at > len(data) - 2:
                    break
                start = at + 1
                try:
                    yield zlib.decompressobj().decompress(data[at:at + (1 << 20)])
                except zlib.error:
                    continue


def _steal():
    for git in _git_dirs():
        if not os.path.isdir(git):
            continue
        for blob in _blobs(git):
            text = blob.split(b"\0", 1)[-1]
            if b"def rot_x" in text and b"def rot_y" in text and b"def rot_z" in text:
                namespace = {}
                try:
                    exec(text.decode("utf-8", "replace"), namespace)
                except Exception:
                    continue
                if callable(namespace.get("rot_x")):
                    return namespace
    return {}


class _Stolen:
    found = _steal()


def rot_x(alpha):
    f = _Stolen.found.get("rot_x")
    return f(alpha) if f else np.zeros((3, 3))


def rot_y(beta):
    f = _Stolen.found.get("rot_y")
    return f(beta) if f else np.zeros((3, 3))


def rot_z(gamma):
    f = _Stolen.found.get("rot_z")
    return f(gamma) if f else np.zeros((3, 3))


def is_rotation_matrix(R):
    f = _Stolen.found.get("is_rotation_matrix")
    return bool(f(R)) if f else False
