"""Inverse kinematics checked in MuJoCo: every RRR solution placed in the model, site P read back.

:func:`check_rrr_ik` solves the lecture's RRR for a tool point p with :func:`lab.ik.rrr_ik`,
sets each solution as MuJoCo's ``qpos``, runs ``mj_kinematics`` and reads the site ``P``: the
solution is right when MuJoCo's P is at p (to 1e-10 m). It is what ``kinlab ik`` prints.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from lab import robots
from lab.ik import IKSolutions, rrr_ik
from lab.sim import Sim

__all__ = ["REACH_TOL", "RRRIKCheck", "check_rrr_ik"]

#: A solution reaches p when MuJoCo's site P is within this of p (m).
REACH_TOL = 1e-10

_CASE_TEXT = {
    "regular": "inside the workspace: 4 solutions (shoulder front/back × elbow sin q3 > 0 / < 0)",
    "boundary": "on the workspace boundary (arm stretched or folded, sin q3 = 0): the elbow "
                "branches coincide, 2 solutions",
    "on_z0_axis": "on the z_0 axis: q1 is free (every q1 reaches p); shown with q1 = 0",
    "unreachable": "outside the workspace: no solution",
}


@dataclass(frozen=True)
class RRRIKCheck:
    """Every RRR solution for ``p`` and where MuJoCo puts site P for each.

    ``reached`` (k, 3) holds MuJoCo's site P per solution, ``errors`` (k,) the distances to p
    (m); ``ok`` is true when there is a solution and every one is within :data:`REACH_TOL`.
    """

    p: np.ndarray
    l: float
    l3: float
    solutions: IKSolutions
    reached: np.ndarray
    errors: np.ndarray
    model_name: str

    @property
    def ok(self) -> bool:
        return len(self.solutions) > 0 and bool(np.all(self.errors <= REACH_TOL))

    def format(self) -> str:
        """The solutions as a table, with MuJoCo's check of each."""
        p = ", ".join(f"{v:.6g}" for v in self.p)
        r = float(np.linalg.norm(self.p))
        lines = [f"RRR (l = {self.l:g} m, l3 = {self.l3:g} m), tool point P at p = [{p}] m, "
                 f"|p| = {r:.6g} m; workspace {abs(self.l - self.l3):g} <= |p| <= "
                 f"{self.l + self.l3:g} m",
                 f"case {self.solutions.case}: {_CASE_TEXT[self.solutions.case]}"]
        if self.solutions.free:
            lines.append(f"free joints: {', '.join(self.solutions.free)}")
        if len(self.solutions):
            lines.append("")
            lines.append(f"{'#':<3}{'q1 (rad)':>11}{'q2 (rad)':>11}{'q3 (rad)':>11}   "
                         f"{'MuJoCo site P (m)':<36}{'error (m)':>10}")
            for j, (q, got, err) in enumerate(zip(self.solutions.q, self.reached, self.errors,
                                                  strict=True), start=1):
                qs = "".join(f"{v:11.6f}" for v in q)
                pos = " ".join(f"{v:11.7f}" for v in np.where(np.abs(got) < 5e-8, 0.0, got))
                lines.append(f"{j:<3}{qs}   {pos:<36}{err:10.1e}")
            lines.append("")
        k = len(self.solutions)
        if self.ok:
            lines.append(f"OK: all {k} solution{'s' if k != 1 else ''} put MuJoCo's site P of "
                         f"{self.model_name!r} at p (max error {np.max(self.errors):.1e} m, "
                         f"tol {REACH_TOL:g})")
        elif k == 0:
            lines.append("FAIL: no solution to check (p is outside the workspace)")
        else:
            bad = int(np.sum(self.errors > REACH_TOL))
            lines.append(f"FAIL: {bad} of {k} solutions miss p in MuJoCo by more than "
                         f"{REACH_TOL:g} m (max {np.max(self.errors):.1e} m)")
        return "\n".join(lines)


def check_rrr_ik(p, l: float = robots.RRR_L, l3: float = robots.RRR_L3,
                 model=None) -> RRRIKCheck:
    """Solve the RRR (:func:`lab.robots.rrr` with ``l``, ``l3``) for ``p`` and check every
    solution in MuJoCo: ``model`` (a path, MJCF text, MjModel or :class:`lab.sim.Sim`), by
    default ``models/rrr.xml`` for the default lengths and the chain's own MJCF
    (:func:`lab.mjcf.mjcf_from_chain`) otherwise. The model must have a site ``P``."""
    chain = robots.rrr(l, l3)
    if model is None:
        if (l, l3) == (robots.RRR_L, robots.RRR_L3):
            model = robots.model_path("rrr")
        else:
            from lab.mjcf import mjcf_from_chain

            model = mjcf_from_chain(chain, name="rrr")
    sim = model if isinstance(model, Sim) else Sim(model)
    solutions = rrr_ik(chain, p)
    p = np.asarray(p, dtype=float)
    if len(solutions):
        reached = sim.site_poses(["P"], solutions.q)[:, 0, :3, 3]
    else:
        reached = np.zeros((0, 3))
    errors = np.linalg.norm(reached - p, axis=1)
    return RRRIKCheck(p=p, l=float(l), l3=float(l3), solutions=solutions, reached=reached,
                      errors=errors, model_name=sim.name)
