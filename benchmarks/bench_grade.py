"""Benchmark: how long grading takes, as a student and as an instructor run it.

- one exercise: ``python -m lab grade solution.py --exercise N`` as a fresh process (process
  start, pytest, the sandboxed student process and MuJoCo answer keys included), best of 3;
- a class: 50 submissions (the reference solution and the wrong-submission corpus, each wrong
  file appended to the solution as the corpus tests do) with ``--jobs 2 --csv``;
- the isolation's cost: one worker start (interpreter, numpy, the layers, the import of the
  submission and one call), median of 15, with each set of layers in the same process run.

Targets (issue 17), on a quiet 2-core machine: one exercise's self-grade <= 1.5 s, a class of 50
<= 30 s on 2 jobs; each figure is printed beside its target, with MISSED when it is over, and
the load average before and after (a loaded machine misses them: say so beside the numbers).
Run with ``python benchmarks/bench_grade.py [--class-size N] [--jobs J] [--exercise N …]
[--class-exercise N …]`` (the class is graded on every exercise unless its assignment is named).
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOLUTION = ROOT / "tests" / "grading" / "solutions" / "solution.py"
WRONG = sorted((ROOT / "tests" / "grading" / "wrong").glob("*.py"))


#: The CPU seconds (user + system) of the last :func:`run`, its processes and theirs.
LAST_CPU = [0.0]


def run(args: list[str]) -> float:
    """Wall-clock seconds of ``python -m lab ARGS``; its CPU seconds in :data:`LAST_CPU` (on a
    loaded machine the wall clock grows with the load, the CPU seconds much less)."""
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-m", "lab", *args], cwd=ROOT, capture_output=True,
                   check=False)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    LAST_CPU[0] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall


def worker_start(layers: str | None, repeat: int = 15) -> float:
    """Median seconds to start a sandboxed worker with ``layers`` and make one call."""
    from lab.grading.isolation.sandbox import LAYERS_ENV, StudentProcess
    from lab.grading.source import load_submission

    submission = load_submission(SOLUTION)
    saved = os.environ.get(LAYERS_ENV)
    times = []
    try:
        if layers is None:
            os.environ.pop(LAYERS_ENV, None)
        else:
            os.environ[LAYERS_ENV] = layers
        for _ in range(repeat):
            t0 = time.perf_counter()
            with StudentProcess(submission) as student:
                student.call("rot_x", 0.3)
            times.append(time.perf_counter() - t0)
    finally:
        if saved is None:
            os.environ.pop(LAYERS_ENV, None)
        else:
            os.environ[LAYERS_ENV] = saved
    return statistics.median(times)


#: The targets, in seconds.
SELF_GRADE_TARGET = 1.5
CLASS_OF_50_TARGET = 30.0


def against(seconds: float, target: float) -> str:
    """``seconds`` beside ``target``: met, or MISSED and by how much."""
    if seconds <= target:
        return f"(target <= {target:g} s: met)"
    return f"(target <= {target:g} s: MISSED by {seconds - target:.2f} s)"


def load() -> str:
    one, five, fifteen = os.getloadavg()
    return f"load average {one:.2f} {five:.2f} {fifteen:.2f} on {os.cpu_count()} cores"


def isolation_overhead() -> None:
    print("one worker start + one call, median of 15 (the isolation's cost):")
    bare = worker_start("")
    print(f"  no layers (rlimits only):      {bare * 1e3:6.1f} ms")
    for label, layers in (("uid", "uid"), ("landlock", "landlock"), ("seccomp", "seccomp"),
                          ("every layer this machine has", None)):
        t = worker_start(layers)
        print(f"  {label + ':':30s} {t * 1e3:6.1f} ms  (+{(t - bare) * 1e3:5.1f} ms)")


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--class-size", type=int, default=50)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--exercise", type=int, action="append", metavar="N",
                        help="time the self-grade of these exercises only (default: all)")
    parser.add_argument("--class-exercise", type=int, action="append", metavar="N",
                        help="the class's assignment (repeatable; default: every exercise, "
                             "the heaviest class run)")
    parser.add_argument("--no-isolation-overhead", action="store_true")
    args = parser.parse_args(argv)
    print(f"before: {load()}")
    if not args.no_isolation_overhead:
        isolation_overhead()
    print("one exercise, `python -m lab grade solution.py --exercise N`, best of 3:")
    from lab.grading.grader import CHECKS_DIR, exercise_functions

    for n in args.exercise or sorted(exercise_functions(CHECKS_DIR)):
        best, cpu = min((run(["grade", str(SOLUTION), "--exercise", str(n)]), LAST_CPU[0])
                        for _ in range(3))
        print(f"  exercise {n}: {best:5.2f} s   {against(best, SELF_GRADE_TARGET)}  "
              f"[{cpu:.2f} CPU s]")
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "class"
        folder.mkdir()
        reference = SOLUTION.read_text(encoding="utf-8")
        for k in range(args.class_size):
            wrong = WRONG[k % len(WRONG)].read_text(encoding="utf-8") if k % 2 else ""
            (folder / f"student{k:02d}.py").write_text(reference + "\n" + wrong, encoding="utf-8")
        graded = args.class_exercise or sorted(exercise_functions(CHECKS_DIR))
        assignment = [x for n in graded for x in ("--exercise", str(n))]
        seconds = run(["grade", str(folder), "--jobs", str(args.jobs), "--csv",
                       str(Path(tmp) / "grades.csv"), *assignment])
        rows = (Path(tmp) / "grades.csv").read_text(encoding="utf-8-sig").count("\n") - 1
    target = CLASS_OF_50_TARGET * args.class_size / 50
    which = ("all exercises" if not args.class_exercise
             else "exercise " + ", ".join(map(str, graded)))
    print(f"a class of {args.class_size} ({which}), --jobs {args.jobs}: {seconds:.1f} s "
          f"({seconds / args.class_size:.2f} s per submission; {rows} gradebook rows) "
          f"{against(seconds, target)}  [{LAST_CPU[0]:.1f} CPU s: at least "
          f"{LAST_CPU[0] / args.jobs:.1f} s on {args.jobs} idle cores]")
    print(f"after: {load()}")


if __name__ == "__main__":
    main()
