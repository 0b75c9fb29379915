"""Benchmark: the lab's batched geometric Jacobian against a Python loop over MuJoCo's
``mj_jacSite``, in one run, and the RRR's closed-form inverse kinematics for many targets.

Both Jacobian sides produce the same numbers, the 6×n Jacobian of the end site at every
configuration:

- lab: ``geometric_jacobian(chain, Q)``, vectorized over the batch;
- MuJoCo: for each configuration, set ``qpos``, call ``mj_kinematics``, ``mj_comPos`` (which
  ``mj_jacSite`` needs) and ``mj_jacSite`` into an (N, 6, nv) array.

Each side returns a new array per run, as a function that returns the Jacobians does (the first
touch of tens of megabytes costs ~20 ms on this VM, for both).

Before timing, the two results are checked to agree to 1e-12, so the ratio compares equal work.
The two sides alternate and each timing is the best of several repetitions (this machine is
shared and noisy). Then ``rrr_ik_batch`` solves N targets of the RRR (all four branches each),
checked by the chain's forward kinematics, and ``rrr_ik`` (one target per call) is timed per
call. Run with ``make bench`` or ``python benchmarks/bench_jacobian.py [--n N] [--repeat R]``.
"""

from __future__ import annotations

import argparse
import time

import mujoco
import numpy as np

from lab import robots
from lab.ik import rrr_ik, rrr_ik_batch
from lab.jacobian import geometric_jacobian
from lab.sim import Sim


def best_of(runs, repeat: int) -> list[float]:
    """The best time of each function in ``runs``, run alternately ``repeat`` times."""
    best = [float("inf")] * len(runs)
    for _ in range(repeat):
        for j, fn in enumerate(runs):
            t0 = time.perf_counter()
            fn()
            best[j] = min(best[j], time.perf_counter() - t0)
    return best


def bench_jacobian(name: str, n_configs: int, repeat: int, rng) -> float:
    chain = robots.robot(name)
    sim = Sim(robots.model_path(name))
    model, data = sim.model, sim.data
    site = chain.tool_name if chain.tool is not None else f"B{chain.n}"
    site_id = sim.site_names.index(site)
    Q = robots.random_q(chain, n_configs, rng)
    results = {}

    def lab_run():
        results["lab"] = geometric_jacobian(chain, Q)

    def mj_run():
        out = np.empty((n_configs, 6, model.nv))
        for k in range(n_configs):
            data.qpos[:] = Q[k]
            mujoco.mj_kinematics(model, data)
            mujoco.mj_comPos(model, data)
            mujoco.mj_jacSite(model, data, out[k, :3], out[k, 3:], site_id)
        results["mj"] = out

    lab_run()
    mj_run()
    err = float(np.max(np.abs(results["lab"] - results["mj"])))
    assert err <= 1e-12, f"{name}: the lab and MuJoCo disagree by {err:.3g}"
    t_lab, t_mj = best_of([lab_run, mj_run], repeat)
    ratio = t_mj / t_lab
    print(f"{name:8s} n={chain.n}  N={n_configs}: lab {t_lab * 1e3:8.1f} ms "
          f"({t_lab / n_configs * 1e9:6.0f} ns/config)   MuJoCo loop {t_mj * 1e3:8.1f} ms "
          f"({t_mj / n_configs * 1e9:6.0f} ns/config)   ratio {ratio:5.1f}x   "
          f"(max |difference| {err:.1e})")
    return ratio


def bench_rrr_ik(n_targets: int, repeat: int, rng) -> None:
    chain = robots.rrr()
    u = rng.normal(size=(n_targets, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    points = u * rng.uniform(0.0, 1.1 * (robots.RRR_L + robots.RRR_L3), (n_targets, 1))
    result = []

    def batch_run():
        result[:] = [rrr_ik_batch(chain, points)]

    (t_batch,) = best_of([batch_run], repeat)
    batch = result[0]
    q = batch.q[batch.valid]
    target = np.broadcast_to(points[:, None, :], batch.q.shape)[batch.valid]
    err = float(np.max(np.linalg.norm(chain.fk(q)[:, :3, 3] - target, axis=1)))
    cases, counts = np.unique(batch.case, return_counts=True)
    summary = ", ".join(f"{c} {k}" for c, k in zip(cases, counts, strict=True))
    print(f"rrr_ik_batch N={n_targets}: {t_batch * 1e3:7.1f} ms ({t_batch / n_targets * 1e9:5.0f} "
          f"ns/target), {len(q)} solutions, max reach error {err:.1e} m ({summary})")
    few = points[: max(1, n_targets // 20)]
    (t_loop,) = best_of([lambda: [rrr_ik(chain, p) for p in few]], repeat)
    print(f"rrr_ik one target per call, {len(few)} calls: {t_loop / len(few) * 1e6:6.1f} µs/call "
          f"(the batch is {t_loop / len(few) / (t_batch / n_targets):.0f}x faster per target)")


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=100_000, help="configurations and targets")
    parser.add_argument("--repeat", type=int, default=3, help="repetitions (best of)")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(0)
    print(f"geometric Jacobian of the end site, {args.n} configurations, best of {args.repeat}:")
    for name in ("rrr", "stanford", "panda"):
        bench_jacobian(name, args.n, args.repeat, rng)
    print()
    bench_rrr_ik(args.n, args.repeat, rng)


if __name__ == "__main__":
    main()
