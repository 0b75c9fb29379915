"""``kinlab ik``: every RRR solution printed with MuJoCo's check, and the exit codes 0 / 1 / 2.

Oracles: MuJoCo (the printed joint values placed in models/rrr.xml put site P at p, read here
with lab.sim, not by the command's own code), and the workspace geometry for the cases.
"""

from __future__ import annotations

import re
import subprocess
import sys

import numpy as np
import pytest

from lab import robots
from lab.__main__ import main
from lab.sim import Sim

ROW = re.compile(r"^(\d+)\s+(-?\d+\.\d+)\s+(-?\d+\.\d+)\s+(-?\d+\.\d+)\s+.*\s(\S+)$")


def printed_solutions(out: str) -> tuple[np.ndarray, np.ndarray]:
    """The q of every printed row (k, 3) and its printed error (k,)."""
    rows = [ROW.match(line) for line in out.splitlines()]
    rows = [m for m in rows if m]
    q = np.array([[float(m.group(i)) for i in (2, 3, 4)] for m in rows]).reshape(-1, 3)
    return q, np.array([float(m.group(5)) for m in rows])


@pytest.fixture(scope="module")
def sim():
    return Sim(robots.model_path("rrr"))


@pytest.mark.parametrize("p, count, case", [
    ((0.3, 0.2, 0.1), 4, "regular"),
    ((0.0, 0.7, 0.0), 2, "boundary"),
    ((0.0, 0.0, -0.45), 2, "on_z0_axis"),
])
def test_every_printed_solution_reaches_p_in_mujoco(p, count, case, sim, capsys):
    """Oracle: MuJoCo: each printed q (6 decimals, so to 1e-6 m) puts site P at p; the count
    follows the geometry (4 inside, 2 on the boundary or the z_0 axis), every printed error is
    within 1e-10 m, and the exit code is 0."""
    assert main(["ik", "--p", *map(str, p)]) == 0
    out = capsys.readouterr().out
    q, errors = printed_solutions(out)
    assert q.shape == (count, 3), out
    assert f"case {case}:" in out
    reached = sim.site_poses(["P"], q)[:, 0, :3, 3]
    assert np.max(np.linalg.norm(reached - np.array(p), axis=1)) < 2e-6
    assert np.all(errors <= 1e-10)
    assert out.rstrip().splitlines()[-1].startswith(f"OK: all {count} solution")
    if case == "on_z0_axis":
        assert "free joints: q1" in out


def test_an_unreachable_point_exits_1(capsys):
    """Oracle: the geometry: |p| = 0.8 m > l + l3 = 0.7 m has no solution; exit 1."""
    assert main(["ik", "--robot", "rrr", "--p", "0.8", "0", "0"]) == 1
    out = capsys.readouterr().out
    assert "case unreachable" in out and "FAIL: no solution" in out
    assert printed_solutions(out)[0].shape == (0, 3)


def test_bad_input_exits_2(capsys):
    assert main(["ik", "--p", "nan", "0", "0"]) == 2
    assert "p must be finite" in capsys.readouterr().err
    for argv in (["ik", "--p", "1", "2"], ["ik", "--robot", "panda", "--p", "0", "0", "0"],
                 ["ik"]):
        with pytest.raises(SystemExit) as exc:
            main(argv)
        assert exc.value.code == 2


def test_python_m_lab_ik_entry_point():
    """The real entry point, in a fresh interpreter."""
    proc = subprocess.run([sys.executable, "-m", "lab", "ik", "--p", "0.3", "0.2", "0.1"],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert printed_solutions(proc.stdout)[0].shape == (4, 3)
