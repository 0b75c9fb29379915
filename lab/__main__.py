"""The lab's command line: ``kinlab SUBCOMMAND`` (or ``python -m lab SUBCOMMAND``).

Thin by design: each subcommand parses its arguments, calls one library function, prints the
result and sets the exit code (0 success, 1 a check failed, 2 bad input; ``grade``: 3 when
official grading is refused because the sandbox is not isolated).

The trusted process runs nothing from the working directory: before its first other import
this module takes the working directory ('' or its path, which ``python -m`` and ``python -c``
put first on ``sys.path``) off ``sys.path``, so a student's ``argparse.py``, ``json.py`` or
``numpy.py`` in a class folder one grades from is never imported. What runs before this
module cannot be helped from inside it: ``python -m lab`` itself finds a ``lab.py`` (or a
``lab/``) in the working directory first, and Python's start-up (``site``, ``runpy``: frozen
modules in CPython >= 3.11, found before ``sys.path``) runs first. Hence grade with the console
script ``kinlab`` (its ``sys.path[0]`` is its own bin folder) or ``python -I -m lab``.
"""

from __future__ import annotations

import sys


def _off_working_directory() -> None:
    """Take the working directory ('', '.', or its path) off ``sys.path``: the lab, its
    dependencies and the standard library never come from there (the ``lab`` package, once
    imported, finds its submodules through its own ``__path__``)."""
    import os  # loaded at start-up already (site imports it): nothing is looked up

    try:
        here = os.path.realpath(os.getcwd())
    except OSError:  # the working directory is gone: only the relative entries can be it
        here = None
    sys.path[:] = [p for p in sys.path if p not in ("", os.curdir)
                   and (here is None or not _same(p, here))]


def _same(entry: str, here: str) -> bool:
    import os

    try:
        return os.path.realpath(entry) == here
    except (OSError, ValueError):
        return False


_off_working_directory()

import argparse  # noqa: E402  (after: the working directory is off sys.path)
import json  # noqa: E402


class _BadInput(Exception):
    """Raised for input the user must fix; the CLI prints it and exits 2."""


def _model_arg(text: str):
    """A ``--model`` / ``MODEL`` argument: a file that exists is used as it is; otherwise the
    name of a model that ships with the lab (``rrr``, ``gimbal_zxz.xml`` …) is that model, so
    that the commands work from any folder. Anything else is passed on unchanged (the loader
    then says the file does not exist, exit 2)."""
    import os

    from lab import robots

    if os.path.exists(text) or os.sep in text or (os.altsep and os.altsep in text):
        return text
    try:
        return robots.model_file(text)
    except ValueError:
        return text


def _cmd_compare(args) -> int:
    import numpy as np

    from lab import robots
    from lab.compare import compare

    name = args.robot or "rrr"
    chain = robots.robot(name)  # an unknown name: ValueError listing the valid ones (exit 2)
    model = _model_arg(args.model) if args.model else robots.model_path(name)
    if args.q is not None and args.random is not None:
        raise _BadInput("give either --q or --random, not both")
    if args.q is not None:
        q = np.array(args.q)
    elif args.random is not None:
        if args.random < 1:
            raise _BadInput(f"--random must be a positive count; got {args.random}")
        q = robots.random_q(chain, args.random, np.random.default_rng(args.seed))
    elif name == "rrr":
        q = np.array(robots.RRR_Q)  # the lecture's (π/6, −π/4, π/3)
    else:
        q = robots.lecture_q(chain)
    report = compare(chain, model, q, tol=args.tol)
    if args.json:
        print(json.dumps(report.to_dict(), indent=2))
    else:
        whose = "the lecture's, Craig's" if chain.convention == "modified" else "Spong's"
        print(f"DH table of {name!r} ({chain.convention} convention, {whose}):")
        print(chain.table())
        print()
        print(report.format())
    return 0 if report.ok else 1


def _cmd_extract(args) -> int:
    import numpy as np

    from lab.extract import extract

    if args.site is not None and args.body is not None:
        raise _BadInput("give either --site or --body, not both")
    end, kind = (args.site, "site") if args.site is not None else (args.body, "body")
    result = extract(_model_arg(args.model), end, kind=None if end is None else kind)
    print(result.format())
    print()
    q = np.random.default_rng(args.seed).uniform(-np.pi, np.pi, size=(100, result.chain.n))
    err = result.frame_errors(q)
    residual, tol = max(err.values()), result.tolerance
    ok = residual <= tol
    k = len(result.snapped)
    snapped = f" after snapping {k} value{'s' if k > 1 else ''}" if k else ""
    print(f"{'OK' if ok else 'FAIL'}: checked against MuJoCo at {len(q)} random q: max position "
          f"error {err['position']:.2e} m, max rotation error {err['rotation']:.2e} rad of the "
          f"end frame; max frame error{snapped} {residual:.2e} (z_i on joint i's axis, O_i on "
          f"its line, the end frame; tol {tol:.2g})")
    return 0 if ok else 1


def _cmd_ik(args) -> int:
    from lab.ik_check import check_rrr_ik

    report = check_rrr_ik(args.p)  # --robot has one choice so far: the lecture's RRR
    print(report.format())
    return 0 if report.ok else 1


def _cmd_plots(args) -> int:
    from lab.plots import save_all

    try:
        paths = save_all(args.out, formats=tuple(args.formats))
    except OSError as exc:
        raise _BadInput(f"cannot write the figures into {args.out!r}: {exc}") from None
    for path in paths:
        print(path)
    return 0


def _cmd_render(args) -> int:
    from pathlib import Path

    from lab import robots
    from lab.render import image_format, render, save_image

    model = Path(_model_arg(args.model)) if args.model else robots.model_path("rrr")
    q = args.q
    if q is None and args.model is None:
        q = robots.RRR_Q  # the lecture's (π/6, −π/4, π/3)
    out = Path(args.out) if args.out else Path(f"{model.stem}.png")
    try:
        image_format(out)  # refuse a .gif or .svg before rendering
    except ValueError as exc:
        raise _BadInput(f"--out: {exc}") from None
    try:
        image = render(str(model), q=q, width=args.width, height=args.height,
                       frames=not args.no_frames, labels=args.labels,
                       joint_axes=args.joint_axes, background=args.background)
    except RuntimeError as exc:  # no offscreen OpenGL: the user must install one
        raise _BadInput(str(exc)) from None
    try:
        print(save_image(image, out))
    except OSError as exc:
        raise _BadInput(f"cannot write {str(out)!r}: {exc}") from None
    return 0


def _off_sys_path(folder: str) -> None:
    """Take ``folder`` (where the students' files are) off this process's ``sys.path``:
    ``python -m lab`` run from a class folder puts it first, and the grader's later imports
    (``csv``, ``numpy`` …) would find a student's file of that name. Only ``python -I -m lab``
    also covers the modules imported before this runs; the check run is always ``-I``."""
    import os

    try:
        here = os.path.realpath(folder)
        sys.path[:] = [p for p in sys.path if os.path.realpath(p or os.curdir) != here]
    except (OSError, ValueError):
        pass


def _lang(text: str) -> str:
    """``--lang``: one of lab.locale.LANGS (argparse exits 2 with this message otherwise)."""
    from lab.locale import LANGS

    if text not in LANGS:
        raise argparse.ArgumentTypeError(
            f"the feedback's language is ko (Korean, the default) or en (English); got {text!r}")
    return text


def _use_lang(lang: str | None) -> str:
    """The language of this run: ``--lang``, else ``$LAB_LANG``, else Korean; put in
    ``$LAB_LANG`` so that every process the grader starts speaks it."""
    import os

    from lab import locale

    lang = lang or locale.current()  # a bad $LAB_LANG is a ValueError: exit 2
    os.environ[locale.ENV] = lang
    return lang


def _cmd_grade(args) -> int:
    import os

    lang = _use_lang(args.lang)
    if args.check_isolation:
        from lab.grading.grader import CHECKS_DIR
        from lab.grading.isolation.probe import run_probe
        from lab.locale import say

        result = run_probe(CHECKS_DIR, args.hidden_dir)
        print(say("report.sandbox", summary=result.summary()))
        if not result.isolated:
            print(result.refusal())
        return 0 if result.isolated else 1
    if args.submission is None:
        raise _BadInput("grade needs a SUBMISSION (a notebook, a .py or a folder), or "
                        "--check-isolation")
    target = args.submission
    _off_sys_path(target if os.path.isdir(target) else os.path.dirname(target) or os.curdir)
    from lab.grading import grader, report  # after: its imports must not come from there

    if args.jobs < 1:
        raise _BadInput(f"--jobs must be a positive count; got {args.jobs}")
    try:
        text, ok = grader.grade_and_write(
            target, jobs=args.jobs, json_path=args.json, csv_path=args.csv,
            exercises=args.exercise, include_hidden=not args.no_hidden,
            hidden_dir=args.hidden_dir, lang=lang, similarity_report=args.similarity_report,
            feedback_dir=args.feedback, report_path=args.report, resume=args.resume)
    except grader.IsolationError as exc:  # its own exit code: run_autograder reads it
        print(f"error: {exc}", file=sys.stderr)
        return grader.EXIT_REFUSED
    except (ValueError, grader.GraderError) as exc:  # messages may quote a student's file
        raise _BadInput(report.safe_text(exc, report.BLOCK_CHARS, lines=True)) from None
    except OSError as exc:  # not one of the grader's own operations: name the file that failed
        raise _BadInput(report.safe_text(grader.os_error_text("finish grading", exc),
                                         report.BLOCK_CHARS)) from None
    print(text)
    return 0 if ok else 1


def _missing_extra(command: str, exc: ModuleNotFoundError) -> _BadInput:
    """The one line for an instructor command whose dependency is not installed (a module of
    the lab itself missing is a bug, not a missing extra: it is raised as it is)."""
    name = exc.name or ""
    if not name or name == "lab" or name.startswith("lab."):
        raise exc
    return _BadInput(f"'{command}' needs the Python package {name!r}, which comes with the lab's "
                     f"instructor extra: pip install 'kinematics-lab[instructor]' (in a "
                     f"checkout: pip install -e '.[instructor]')")


def _cmd_gradescope(args) -> int:
    if args.all and args.exercise:
        raise _BadInput("give either --exercise N or --all, not both")
    try:
        from lab.grading.gradescope import build, build_all

        if args.all:
            for path in build_all(args.out, hidden_dir=args.hidden_dir, lang=args.lang):
                print(path)
        else:
            print(build(args.out, hidden_dir=args.hidden_dir, exercises=args.exercise,
                        lang=args.lang))
    except ModuleNotFoundError as exc:
        raise _missing_extra("gradescope", exc) from None
    except OSError as exc:
        raise _BadInput(f"cannot write {args.out!r}: {exc}") from None
    return 0


def _cmd_release(args) -> int:
    from pathlib import Path

    try:
        from lab.grading.release import pack, release, release_solutions
    except ModuleNotFoundError as exc:
        raise _missing_extra("release", exc) from None

    if args.zip and args.pack is None:
        raise _BadInput("--zip writes the student pack as a zip: give it with --pack [DIR]")
    try:
        if args.solutions is not None:
            paths = release_solutions(args.solutions, src_dir=args.src)
        elif args.pack is None:
            paths = release(args.out, src_dir=args.src)
        else:
            folder = Path(args.pack).resolve()
            zip_path = folder.with_name(folder.name + ".zip") if args.zip else None
            paths = pack(args.pack, zip_path=zip_path, src_dir=args.src)
    except OSError as exc:  # its text names the file that failed
        what = "notebooks" if args.pack is None else "pack"
        where = args.out if args.pack is None else args.pack
        raise _BadInput(f"writing the student {what} into {where!r} failed: {exc}") from None
    for path in paths:
        print(path)
    return 0


def _seed(text: str) -> int:
    """A random seed: a whole number ≥ 0."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError(f"must be a whole number ≥ 0; got {text!r}")
    return value


def _prog() -> str:
    """How the user started the command line: ``kinlab`` (the console script) or
    ``python -m lab``; both run :func:`main`."""
    import os

    name = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else ""
    return "kinlab" if name.startswith("kinlab") else "python -m lab"


_MODEL_HELP = ("an MJCF file, or the name of a model shipped with the lab (rrr, gimbal_zxz, "
               "puma560 …: the files of lab.robots.MODELS_DIR)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog=_prog(),
        description="The kinematics lab: DH forward kinematics checked against MuJoCo.",
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser(
        "compare",
        help="compare the DH chain with the MuJoCo model frame by frame",
        description="Compare a gallery robot's DH chain (default: the lecture's RRR) with its "
        "MuJoCo model, frame by frame (sites B0..Bn and the tool). Exit 0 if every frame "
        "agrees within --tol, 1 if one does not, 2 on bad input.",
    )
    p.add_argument("--robot", metavar="NAME",
                   help="the gallery robot: rrr (default), planar_rr, planar_rrr, scara, "
                   "stanford, puma560, panda")
    p.add_argument("--model", metavar="PATH",
                   help=f"{_MODEL_HELP} (default: the lab's own model of the robot, "
                   "models/NAME.xml)")
    p.add_argument("--q", type=float, nargs="+", metavar="Q",
                   help="one configuration, radians for revolute joints and metres for "
                   "prismatic ones (default for the RRR: π/6 −π/4 π/3; for the other robots "
                   "±0.3 rad alternating, prismatic joints mid-range)")
    p.add_argument("--random", type=int, metavar="N",
                   help="compare at N random configurations: revolute joints uniform in "
                   "[−π, π), prismatic ones inside their limits ([0, 0.5] m without)")
    p.add_argument("--seed", type=_seed, default=0, metavar="S", help="seed for --random")
    p.add_argument("--tol", type=float, default=1e-12, metavar="T",
                   help="tolerance in metres and radians (default 1e-12)")
    p.add_argument("--json", action="store_true", help="print the report as JSON")
    p.set_defaults(func=_cmd_compare)

    p = sub.add_parser(
        "extract",
        help="read the DH table off a MuJoCo model (the lecture's frame-assignment rules)",
        description="Extract the modified DH table of a MuJoCo model (MJCF or URDF) from the "
        "world to an end site or body (default: the last body with a joint; a model that "
        "branches, such as an arm with a gripper, needs the end), with base, tool and how each "
        "parameter was found; joints off that path are listed as ignored (held at qpos0). Then "
        "check it against MuJoCo at 100 random q. Exit 0 if every frame agrees within 1e-12 "
        "(plus what snapping values to clean numbers costs), 1 if not, 2 on bad input.",
    )
    p.add_argument("model", metavar="MODEL", help=_MODEL_HELP)
    p.add_argument("--site", metavar="NAME", help="the end frame: a site")
    p.add_argument("--body", metavar="NAME", help="the end frame: a body")
    p.add_argument("--seed", type=_seed, default=0, metavar="S", help="seed for the check's q")
    p.set_defaults(func=_cmd_extract)

    p = sub.add_parser(
        "ik",
        help="every inverse-kinematics solution of the RRR for a tool point, checked in MuJoCo",
        description="Solve the lecture's RRR for its tool point P at p in closed form (lab.ik: "
        "shoulder front/back × elbow up/down; on the workspace boundary and on the z_0 axis "
        "the degenerate case is named), place each solution in models/rrr.xml and print "
        "MuJoCo's site P and its distance to p. Exit 0 if every solution reaches p within "
        "1e-10 m, 1 if one does not or p is out of reach, 2 on bad input.",
    )
    p.add_argument("--robot", choices=["rrr"], default="rrr",
                   help="the robot: rrr, the lecture's (the only one with a closed form here)")
    p.add_argument("--p", type=float, nargs=3, required=True, metavar=("X", "Y", "Z"),
                   help="the tool point P in B_0, metres")
    p.set_defaults(func=_cmd_ik)

    p = sub.add_parser(
        "plots",
        help="write the lecture's figures (PNG, SVG) and the gimbal-lock GIF",
        description="Write every figure of lab.plots into a folder: the RRR's DH frames, the "
        "DH parameters drawn on the RRR and on the PUMA 560, the Euler and Cardan rate "
        "singularities, both gimbals' Jacobian singular values, the "
        "RRR's workspace and its frame errors against MuJoCo, its det J over (q2, q3) with "
        "the singular curves and its manipulability ellipsoids, and the gimbal-lock GIF. "
        "Prints each path.",
    )
    p.add_argument("--out", default="figures", metavar="DIR",
                   help="the folder to write into (default: figures/)")
    p.add_argument("--formats", nargs="+", default=["png", "svg"], choices=["png", "svg", "pdf"],
                   metavar="FMT", help="file formats of the figures: png, svg, pdf "
                   "(default: png svg)")
    p.set_defaults(func=_cmd_plots)

    p = sub.add_parser(
        "render",
        help="render a MuJoCo model offscreen, with its site frames, to a PNG or JPEG",
        description="Render a MuJoCo model offscreen (EGL or OSMesa; MUJOCO_GL if set) at one "
        "configuration, with every site drawn as an RGB triad, and write a PNG or a JPEG (by "
        "the suffix of --out). Prints its path. Exit 0 on success, 2 on bad input (an --out "
        "that is not .png, .jpg or .jpeg among them) or when no offscreen OpenGL is available.",
    )
    p.add_argument("--model", metavar="PATH",
                   help=f"{_MODEL_HELP} (default: the lab's models/rrr.xml)")
    p.add_argument("--q", type=float, nargs="+", metavar="Q",
                   help="the joint coordinates (qpos; radians for hinges, metres for slides); "
                   "default without --model: the RRR at the lecture's π/6 −π/4 π/3; with "
                   "--model: the model's reference configuration")
    p.add_argument("--out", metavar="FILE",
                   help="the picture to write: FILE.png a PNG, FILE.jpg or FILE.jpeg a JPEG; "
                   "other suffixes are refused (default: rrr.png, or MODEL-NAME.png for --model)")
    p.add_argument("--width", type=int, default=640, metavar="W", help="pixels (default 640)")
    p.add_argument("--height", type=int, default=480, metavar="H", help="pixels (default 480)")
    p.add_argument("--background", choices=["dark", "light"], default="dark",
                   help="dark: MuJoCo's black sky (default); light: white, for slides, with "
                   "dark labels")
    p.add_argument("--labels", action="store_true", help="write each site's name beside it "
                   "(coinciding sites share one label: B0 = B1 = B2)")
    p.add_argument("--joint-axes", action="store_true",
                   help="draw each joint's axis as a line labelled with its joint variable "
                   "(q1, q2, …; axes on one line share one: q3 = q4)")
    p.add_argument("--no-frames", action="store_true", help="do not draw the site frames")
    p.set_defaults(func=_cmd_render)

    p = sub.add_parser(
        "release",
        help="write the student versions of the exercise notebooks (solutions replaced)",
        description="Write the student version of every notebook in notebooks/exercises/: each "
        "solution block (### BEGIN SOLUTION ... ### END SOLUTION) becomes raise "
        "NotImplementedError(...), outputs and execution counts are stripped, metadata "
        "cleaned, and each records its exercise (metadata kinematics_lab.exercise, from the "
        "name exN_*.ipynb). With --pack, writes the student pack instead. Files are written "
        "mode 0644. Prints each path. Exit 0 on success, 2 on bad input (unbalanced markers, "
        "an output folder inside the exercise folder, no source checkout for --pack).",
    )
    where = p.add_mutually_exclusive_group()
    where.add_argument("--out", default="release", metavar="DIR",
                       help="the folder to write the student notebooks into (default: release/)")
    where.add_argument("--pack", nargs="?", const="student-pack", metavar="DIR",
                       help="write the student pack instead, a self-contained folder: the "
                       "student notebooks (exercises/), the lecture notebooks, the errata page, "
                       "the lab's wheel (built from this checkout) and a Korean README; every "
                       "notebook's first cell installs the wheel when lab is missing (default "
                       "DIR: student-pack/)")
    where.add_argument("--solutions", metavar="DIR",
                       help="write the after-deadline versions instead, for instructors to hand "
                       "out later: the instructor notebooks with their solutions, answers and "
                       "solution cells, outputs stripped")
    p.add_argument("--zip", action="store_true",
                   help="with --pack: also write the pack as DIR.zip")
    p.add_argument("--src", metavar="DIR",
                   help="the folder of instructor notebooks (default: notebooks/exercises/)")
    p.set_defaults(func=_cmd_release)

    p = sub.add_parser(
        "grade",
        help="grade a submission (a notebook or .py), or a folder of them, with the exercise "
        "checks",
        description="Grade a student's notebook or .py with the exercise checks: the student's "
        "functions run in an isolated process, each check is compared with MuJoCo or "
        "mathematics and scores partial credit per case. Prints the report, exercise by "
        "exercise. Exit 0 for full marks, 1 otherwise, 2 on bad input, 3 when official grading "
        "is refused. Official grading (a folder, --json, --hidden-dir) grades the assignment "
        "the instructor names with --exercise N, whatever a file records (exit 2 without it); "
        "a file that looks like another exercise's work (its notebook records another "
        "exercise, or it defines another exercise's functions) is graded on the assignment "
        "and flagged in the gradebook's flag column and in its feedback. Given a folder (a "
        "class: one file or one folder per student, a Canvas, Moodle or Blackboard download, "
        "nbgrader's submitted/), grades each student's notebook or .py (--jobs at a time), "
        "reporting each as it finishes and rewriting the gradebook then (an 'incomplete' last "
        "row until the run ends; Ctrl-C stops it, exit 130, and --resume grades the rest), "
        "and prints a summary; exit 0 if every file handed in could be graded, 1 if not (a "
        "student with no file is a 'missing' row). The --json and --csv files of an earlier "
        "run are removed first: a run that fails leaves none. Before grading, a sandboxed "
        "probe checks that the student's code can reach nothing but the standard library, "
        "numpy and its scratch folder; official grading refuses with exit 3 when it can. "
        "Checking one's own notebook (a single file, no --json) without --exercise grades the "
        "exercise its notebook records (release writes it into the metadata), else the "
        "exercises whose functions it defines, else all; the report says which and why. "
        "Grade as `kinlab grade …` or `python -I -m lab grade …`, not `python -m lab` from "
        "the class folder: -m puts the working directory first on sys.path, where a "
        "student's lab.py would run as the grader before any of the lab's code can stop it.",
    )
    p.add_argument("submission", metavar="SUBMISSION", nargs="?",
                   help="the notebook or .py file, or a folder of them (a class)")
    p.add_argument("--check-isolation", action="store_true",
                   help="only run the sandbox probe and print what the student's code could "
                   "reach here (exit 0 isolated, 1 not)")
    p.add_argument("--exercise", type=int, action="append", metavar="N",
                   help="the assignment: grade exercise N (repeatable; required for official "
                   "grading; for one's own notebook the default is the exercise it records, "
                   "else those whose functions it defines, else all)")
    p.add_argument("--json", metavar="PATH",
                   help="also write Gradescope's results.json to PATH (for a folder: one "
                   "STUDENT.json per submission in the folder PATH)")
    p.add_argument("--csv", metavar="PATH",
                   help="write the gradebook (student, total, max, one column per exercise, "
                   "status, flag, similarity for a folder, notes) to PATH")
    p.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="for a folder: grade N submissions at a time (default 1)")
    p.add_argument("--similarity-report", metavar="FILE.html",
                   help="for a folder: also write the similarity report, an offline HTML page "
                   "with every submission whose graded code is largely found in a classmate's "
                   "or in the lab's own source (the gradebook's similarity column: the highest "
                   "share and with whom) beside it, the shared code highlighted; it flags, it "
                   "never changes a score")
    p.add_argument("--feedback", metavar="DIR",
                   help="for a folder: write one HTML feedback page per student in DIR (the "
                   "terminal report's findings, readable offline)")
    p.add_argument("--report", metavar="FILE.html",
                   help="for a folder: write the class report (the score distribution, each "
                   "check's pass rate, the class's mistakes), self-contained HTML")
    p.add_argument("--resume", action="store_true",
                   help="for a folder: grade only the students not yet in the --csv gradebook "
                   "of an interrupted run")
    p.add_argument("--hidden-dir", metavar="DIR",
                   help="a folder of instructor check files, graded too (hidden checks)")
    p.add_argument("--no-hidden", action="store_true",
                   help="leave out the hidden checks")
    p.add_argument("--lang", type=_lang, metavar="LANG",
                   help="the feedback's language: ko (Korean, the exercises' language) or en "
                   "(English); default $LAB_LANG if set, else ko")
    p.set_defaults(func=_cmd_grade)

    p = sub.add_parser(
        "gradescope",
        help="build the Gradescope autograder zip (setup.sh, run_autograder, the lab)",
        description="Write the Gradescope autograder bundle of an assignment: setup.sh "
        "(Python and the lab in a venv), run_autograder (grades the first notebook or .py of "
        "the submission on the assignment's exercises, whatever the file records, and always "
        "leaves a valid results.json) and the lab's source. The assignment is named: "
        "--exercise N (repeatable) or --all (one zip per exercise with checks); without, exit "
        "2. Prints the zip's path (each, for --all).",
    )
    p.add_argument("--out", default="autograder.zip", metavar="FILE",
                   help="the zip to write (default: autograder.zip); with --all, NAME.zip "
                   "gives NAME-exN.zip, a folder DIR/autograder-exN.zip")
    p.add_argument("--hidden-dir", metavar="DIR",
                   help="a folder of instructor check files to bundle as hidden checks")
    p.add_argument("--exercise", type=int, action="append", metavar="N",
                   help="the assignment: grade exercise N (repeatable)")
    p.add_argument("--all", action="store_true",
                   help="write one bundle per exercise with checks (one assignment each)")
    p.add_argument("--lang", type=_lang, default="ko", metavar="LANG",
                   help="the students' feedback language: ko (Korean, default) or en "
                   "(English); LAB_LANG in the assignment's environment overrides it")
    p.set_defaults(func=_cmd_gradescope)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.func(args)
    except (_BadInput, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except MemoryError:
        print("error: not enough memory for this request (ask for fewer configurations)",
              file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:  # Ctrl-C: one line (a class run says how to resume)
        from lab.locale import say

        print(str(exc) or say("classrun.interrupted_early"), file=sys.stderr)
        return 130
    except BrokenPipeError:  # `kinlab … | head`: the reader left; say nothing more
        import os

        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # no flush error at exit
        return 1


if __name__ == "__main__":
    sys.exit(main())
