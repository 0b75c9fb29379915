"""Benchmark: the copy detector's scores (honest pairs vs copies) and its cost in a class run.

- the score distribution that :data:`lab.grading.similarity.THRESHOLD` is set from: pairs of
  independently written code (the grader's solution corpora, in three styles, against each
  other and against the lab's modules; the one-mistake files of different exercises) against
  constructed copies (a solution with every name renamed and its functions shuffled, the lab's
  modules pasted the same way, identical copies), for whole files, for each exercise's part,
  and for each part inside the exercise's released notebook code (as a student hands it in).
  A pair's score is the share of the first document's own code found in the second.
- the time similarity adds to a class run: :func:`find_copies` and :func:`write_report` on
  50 submissions (the solutions and the wrong-file corpus appended to them, each disguised
  differently, three of them identical), in a fresh process (imports and the starter code
  included), exercises 1-6. Target on this 2-core machine: under 10 s.

Run with ``python benchmarks/bench_similarity.py``.
"""

from __future__ import annotations

import itertools
import os
import re
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests" / "grading"))

from similarity_corpus import SOLUTIONS, WRONG, disguise, lab_module, part  # noqa: E402

from lab.grading import similarity  # noqa: E402
from lab.grading.grader import CHECKS_DIR, exercise_functions  # noqa: E402

#: The pair of the solution corpus that is not independent: float32.py's rotation helpers are
#: solution.py's rot_x/rot_y/rot_z, character for character (the same author).
SAME_AUTHOR = {"solution", "float32"}
#: What a copier of the lab adds so that the lab's functions answer to the graded names.
ALIASES = {3: "invert_homogeneous = invert\n", 4: "dh_link_transform = modified_dh_transform\n"}
PASTES = {"rotations": (1, 2), "transforms": (3,), "dh": (4,)}


def _exercise(functions: dict[int, frozenset[str]], path: Path) -> int | None:
    """The exercise a one-mistake file belongs to (its functions' exercise)."""
    text = path.read_text(encoding="utf-8")
    found = {n for n, names in functions.items() if any(f"def {f}(" in text for f in names)}
    return min(found) if found else None


def distribution() -> dict[str, list[tuple[float, str]]]:
    """{category: [(score, which pair)]}."""
    functions = exercise_functions(CHECKS_DIR)
    everything = tuple(sorted(functions))
    solutions = {p.stem: p.read_text(encoding="utf-8") for p in SOLUTIONS}
    labs = [f"lab:{m}" for m in similarity.LAB_MODULES]
    found: dict[str, list[tuple[float, str]]] = {
        "honest: independent solutions, and each against the lab": [],
        "honest: float32.py vs solution.py (same author, shared helpers)": [],
        "honest: one-mistake files of different exercises": [],
        "copy: a solution renamed and reordered": [],
        "copy: identical": [],
        "copy: the lab's module pasted, renamed and reordered": [],
    }
    starter = similarity.starter_code(everything)
    # each exercise's part alone, the whole files, and each part in the exercise's notebook
    # (the released starter code around it, as a student hands it in)
    runs = [(n, "") for n in (None, *everything)] + [(n, starter[n] + "\n") for n in starter]
    for n, given in runs:
        exercises = everything if n is None else (n,)
        names = frozenset().union(*(functions[e] for e in exercises))
        where = "whole file" if n is None else f"ex{n}" + (" in its notebook" if given else "")
        sources = {k: part(v, names) for k, v in solutions.items()}
        sources = {k: v for k, v in sources.items() if any(f"def {f}(" in v for f in names)}
        # a copier keeps the names the notebook's own code calls (or it stops working)
        kept = names | set(re.findall(r"[A-Za-z_]\w*", given))
        copies = {f"copy of {k}": given + disguise(v, keep=kept, seed=len(k))
                  for k, v in sources.items()}
        sources = {k: given + v for k, v in sources.items()}
        docs = similarity._documents({**sources, **copies, "twin": sources.get("solution", "")},
                                     exercises, None)
        for a, b in itertools.permutations(sources, 2):
            key = ("honest: float32.py vs solution.py (same author, shared helpers)"
                   if {a, b} == SAME_AUTHOR else
                   "honest: independent solutions, and each against the lab")
            found[key].append((docs.compare(a, b)[0], f"{a} in {b}, {where}"))
        for a, b in itertools.product(sources, labs):
            found["honest: independent solutions, and each against the lab"].append(
                (docs.compare(a, b)[0], f"{a} in {b}, {where}"))
        for k in sources:
            found["copy: a solution renamed and reordered"] += [
                (docs.compare(f"copy of {k}", k)[0], f"copy of {k} in {k}, {where}"),
                (docs.compare(k, f"copy of {k}")[0], f"{k} in its copy, {where}")]
        if "solution" in sources:
            found["copy: identical"].append((docs.compare("twin", "solution")[0],
                                             f"solution twice, {where}"))
    for module, exercises in PASTES.items():
        names = frozenset().union(*(functions[e] for e in exercises))
        pasted = lab_module(module) + "".join(ALIASES.get(e, "") for e in exercises)
        docs = similarity._documents({"paste": disguise(pasted, keep=names, seed=1)},
                                     exercises, None)
        found["copy: the lab's module pasted, renamed and reordered"].append(
            (docs.compare("paste", f"lab:{module}")[0], f"{module}.py, ex{exercises}"))
    wrong = [(p, _exercise(functions, p)) for p in WRONG]
    docs = similarity._documents({p.stem: p.read_text(encoding="utf-8") for p, _ in wrong},
                                 everything, None)
    for (a, ea), (b, eb) in itertools.permutations(wrong, 2):
        if ea is not None and eb is not None and ea != eb:
            found["honest: one-mistake files of different exercises"].append(
                (docs.compare(a.stem, b.stem)[0], f"{a.stem} in {b.stem}"))
    return found


def print_distribution(found) -> None:
    print(f"scores (share of the first document's code found in the second), "
          f"NOISE={similarity.NOISE}, THRESHOLD={similarity.THRESHOLD}:")
    bins = [k / 10 for k in range(11)]
    print(f"  {'':66s} {'n':>4s} {'min':>5s} {'median':>6s} {'max':>5s}   "
          + " ".join(f"{b:.1f}" for b in bins[:-1]))
    for category, scores in found.items():
        values = [s for s, _ in scores]
        counts = [sum(lo <= v < hi or (hi == 1.0 and v == 1.0) for v in values)
                  for lo, hi in itertools.pairwise(bins)]
        print(f"  {category:66s} {len(values):4d} {min(values):5.2f} "
              f"{statistics.median(values):6.2f} {max(values):5.2f}   "
              + " ".join(f"{c:3d}" for c in counts))
        extreme = max(scores) if category.startswith("honest") else min(scores)
        print(f"  {'':66s} {'highest' if category.startswith('honest') else 'lowest'}: "
              f"{extreme[0]:.2f} ({extreme[1]})")
    honest = max(s for c, v in found.items() if c.startswith("honest: independent")
                 or c.startswith("honest: one-mistake") for s, _ in v)
    copies = min(s for c, v in found.items() if c.startswith("copy") for s, _ in v)
    print(f"  independent honest pairs at most {honest:.2f}; copies at least {copies:.2f}; "
          f"THRESHOLD {similarity.THRESHOLD}")


_CLASS_RUN = """
import sys, time
sys.path.insert(0, {corpus!r})
from similarity_corpus import SOLUTIONS, WRONG, disguise
base = [p.read_text() for p in SOLUTIONS if p.stem != "ex78"]
sources = {{}}
for k, wrong in enumerate((WRONG * 2)[:47]):
    sources[f"student{{k:02d}}.py"] = disguise(base[k % len(base)] + wrong.read_text(), seed=k)
for k in range(3):
    sources[f"twin{{k}}.py"] = sources["student00.py"]
t1, c1 = time.perf_counter(), time.process_time()
from lab.grading.similarity import find_copies, write_report
matches = find_copies(sources, exercises=[1, 2, 3, 4, 5, 6])
t2, c2 = time.perf_counter(), time.process_time()
write_report({report!r}, sources, matches, exercises=[1, 2, 3, 4, 5, 6])
t3, c3 = time.perf_counter(), time.process_time()
flagged = sum(m.flagged for m in matches.values())
print(len(sources), t2 - t1, c2 - c1, t3 - t2, c3 - c2, flagged)
"""


def class_run(report: Path) -> None:
    """Time find_copies and write_report on a class of 50 in a fresh process: wall-clock
    seconds and the process's CPU seconds (what they cost on an idle core; the wall clock
    also counts the other processes on this shared machine)."""
    code = _CLASS_RUN.format(corpus=str(ROOT / "tests" / "grading"), report=str(report))
    load = os.getloadavg()[0]
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout.split()
    n, flagged = int(out[0]), int(out[5])
    find, find_cpu, write, write_cpu = map(float, out[1:5])
    print(f"a class of {n} (exercises 1-6, whole files; 47 built from 3 solutions, so nearly "
          f"all flag), fresh process, imports and starter code included:")
    print(f"  find_copies {find:.2f} s wall, {find_cpu:.2f} s CPU; write_report {write:.2f} s "
          f"wall, {write_cpu:.2f} s CPU")
    print(f"  similarity adds {find + write:.2f} s wall ({find_cpu + write_cpu:.2f} s CPU) "
          f"to the class run: target < 10 s; load average {load:.1f} on "
          f"{os.cpu_count()} cores; {flagged} flagged")


def main() -> None:
    t0 = time.perf_counter()
    print_distribution(distribution())
    print(f"(the distribution took {time.perf_counter() - t0:.1f} s)")
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        class_run(Path(folder) / "similarity.html")


if __name__ == "__main__":
    main()
