"""The kinematics lab: hand-written DH forward kinematics, checked frame by frame against MuJoCo.

The submodules follow the lecture, one concept each (where its text is garbled, the lab's
errata page ``notebooks/errata.md`` says what the lab does instead):

- :mod:`lab.rotations`: elementary rotations, Z-X-Z Euler and X-Y-Z Cardan angles, their rates;
- :mod:`lab.transforms`: homogeneous transforms ʲD_i = [[ʲA_i, ʲr_ji], [0 0 0 1]];
- :mod:`lab.dh`: Denavit-Hartenberg link transforms and chains;
- :mod:`lab.robots`: the gallery of DH tables (the lecture's RRR first);
- :mod:`lab.sim`: the MuJoCo bridge; :mod:`lab.compare`: DH against MuJoCo, frame by frame.
- :mod:`lab.jacobian`: the geometric Jacobian from the DH frames; :mod:`lab.ik`: inverse
  kinematics (the RRR in closed form, Newton and DLS for any chain).

``import lab`` is light: it imports nothing, and each submodule is loaded on first use, so
MuJoCo and matplotlib are only imported by the code that needs them.
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

_SUBMODULES = frozenset(
    {"rotations", "transforms", "dh", "robots", "sim", "compare", "mjcf", "extract", "plots",
     "render", "notebook", "fonts", "testing", "jacobian", "ik", "ik_check", "plots_velocity"}
)


def __getattr__(name: str):
    if name in _SUBMODULES:
        return importlib.import_module(f"lab.{name}")
    raise AttributeError(f"module 'lab' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | _SUBMODULES)
