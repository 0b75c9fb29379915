"""The lab as a student gets it: a wheel built from this source tree, installed with pip into a
fresh venv *without* the dev extra, used from an empty folder.

One session-scoped fixture builds the wheel (``pip wheel --no-deps`` on a copy of the
packaging inputs, so that the build writes nothing into the checkout), creates the venv and
installs the wheel into it; the tests then run that venv's python (and its ``kinlab``) from an
empty temporary folder, with an environment that names nothing of the checkout. Nothing here
depends on where the checkout is or what its folder is called: the source tree is this file's
grandparent, whatever its name.

The lecture notebooks run last, in a kernel of the same venv (ipykernel and ipywidgets are
installed there for them, after the lab's own tests: they are what Jupyter brings, not
dependencies of the lab), driven by nbclient from the dev venv over IPC sockets (no TCP port
to collide), with a timeout per cell.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time
import tomllib
import zipfile
from pathlib import Path

import pytest

pytestmark = pytest.mark.timeout(900)  # the first test also pays for the build and the install

ROOT = Path(__file__).resolve().parents[1]
#: What the wheel is built from (everything else of the checkout stays out of the build).
BUILD_INPUTS = ("pyproject.toml", "README.md", "LICENSE", "lab", "models")
#: The dev extra's packages that must not be in the student's venv.
DEV_ONLY = ("nbformat", "nbclient", "ipykernel", "hypothesis", "ruff", "pytest-timeout")
#: The modules that need the instructor extra (nbformat), and nothing else does.
INSTRUCTOR_ONLY = {"lab.grading.release": "nbformat"}
#: The lecture notebooks run with the installed lab.
NOTEBOOKS = ("05_rrr_case_study.ipynb",)  # renders, a slider and an animation, all installed
CELL_TIMEOUT = 120  # seconds per notebook cell
COMMAND_TIMEOUT = 300  # seconds per command
#: The report's last line, in English ("Total: 10/10") or Korean, the default ("총점: 10/10").
#: The report's total line, or the one-line report of a notebook with nothing written yet.
TOTAL = re.compile(r"(?:^(?:Total|총점): |(?:score|점수) )(\d+)/(\d+)", re.MULTILINE)


def _run(cmd, cwd, env, timeout=COMMAND_TIMEOUT) -> subprocess.CompletedProcess:
    return subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=timeout, stdin=subprocess.DEVNULL)


def _ok(proc: subprocess.CompletedProcess, what: str) -> subprocess.CompletedProcess:
    assert proc.returncode == 0, (f"{what} failed (exit {proc.returncode}):\n"
                                  f"{proc.stdout[-3000:]}\n{proc.stderr[-3000:]}")
    return proc


class Installed:
    """The fresh venv with the wheel installed, and how to run it from an empty folder."""

    def __init__(self, base: Path):
        self.base = base
        self.venv = base / "venv"
        self.python = self.venv / "bin" / "python"
        self.kinlab = self.venv / "bin" / "kinlab"
        self.wheel: Path | None = None
        self.pristine: dict[str, str] = {}  # package -> version, right after the install
        self.seconds: dict[str, float] = {}
        # The environment of a user's shell: nothing that points Python at the checkout, the
        # venv's bin first, headless matplotlib and MuJoCo.
        env = {k: v for k, v in os.environ.items()
               if not k.startswith(("PYTHON", "VIRTUAL_ENV", "PYTEST_", "LAB_", "MUJOCO_"))}
        env["PATH"] = os.pathsep.join([str(self.venv / "bin"), env.get("PATH", os.defpath)])
        env.update(MPLBACKEND="Agg", MUJOCO_GL="egl", PYTHONNOUSERSITE="1")
        env.pop("LAB_LANG", None)  # the student's default language: Korean
        self.env = env

    def run(self, *args, cwd: Path, timeout=COMMAND_TIMEOUT) -> subprocess.CompletedProcess:
        """``python ARGS`` with the venv's interpreter, in ``cwd``."""
        return _run([self.python, *args], cwd, self.env, timeout)

    def pip(self, *args, what: str) -> None:
        _ok(_run([self.python, "-m", "pip", "install", "--quiet", *args], self.base, self.env,
                 600), what)


def _timed(record: dict, key: str, fn):
    start = time.monotonic()
    out = fn()
    record[key] = time.monotonic() - start
    return out


@pytest.fixture(scope="session")
def installed(tmp_path_factory) -> Installed:
    """Build the wheel, make the venv, ``pip install`` the wheel (no extra). Removed at the
    end of the session (the venv is a few hundred MB)."""
    inst = Installed(tmp_path_factory.mktemp("wheel"))
    src, dist = inst.base / "src", inst.base / "dist"
    for name in BUILD_INPUTS:
        if (ROOT / name).is_dir():
            shutil.copytree(ROOT / name, src / name, ignore=shutil.ignore_patterns(
                "__pycache__", "*.pyc", "*.egg-info", ".ipynb_checkpoints"))
        else:
            src.mkdir(exist_ok=True)
            shutil.copy2(ROOT / name, src / name)
    # "./src" would be a name on the index; an absolute path is a folder
    _timed(inst.seconds, "build", lambda: _ok(_run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "--wheel-dir", dist,
         src.resolve()], inst.base, inst.env, 600), "pip wheel"))
    wheels = sorted(dist.glob("kinematics_lab-*.whl"))
    assert len(wheels) == 1, wheels
    inst.wheel = wheels[0]
    _timed(inst.seconds, "venv", lambda: _ok(_run(
        [sys.executable, "-m", "venv", inst.venv], inst.base, inst.env), "python -m venv"))
    _timed(inst.seconds, "install", lambda: inst.pip(inst.wheel, what="pip install <wheel>"))
    listing = _ok(_run([inst.python, "-m", "pip", "list", "--format=json"], inst.base,
                       inst.env), "pip list")
    inst.pristine = {p["name"].lower(): p["version"] for p in json.loads(listing.stdout)}
    yield inst
    shutil.rmtree(inst.venv, ignore_errors=True)


@pytest.fixture
def empty(tmp_path) -> Path:
    """An empty folder to run in, outside the checkout."""
    folder = tmp_path / "work"
    folder.mkdir()
    assert not folder.resolve().is_relative_to(ROOT)
    return folder


def _site_packages(inst: Installed) -> Path:
    proc = _ok(inst.run("-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])",
                        cwd=inst.base), "sysconfig")
    return Path(proc.stdout.strip()).resolve()


# the wheel and the install


def test_the_wheel_holds_every_module_and_model(installed):
    """Oracle: the source tree: every ``lab/**/*.py`` is in the wheel at the same path, every
    file of ``models/`` (the MJCF files, ``__init__.py``, ``generate.py``) at ``lab/models/``,
    and nothing else but the wheel's metadata (no tests, notebooks or benchmarks)."""
    expected = {p.relative_to(ROOT).as_posix() for p in (ROOT / "lab").rglob("*.py")
                if "__pycache__" not in p.parts}
    expected |= {f"lab/models/{p.name}" for p in (ROOT / "models").iterdir()
                 if p.is_file() and p.suffix in (".xml", ".py")}
    with zipfile.ZipFile(installed.wheel) as zf:
        names = set(zf.namelist())
    files = {n for n in names if ".dist-info/" not in n}
    assert files == expected
    licenses = [n for n in names if n.endswith(".dist-info/licenses/LICENSE")]
    assert licenses, "the wheel carries no LICENSE"
    print(f"wheel {installed.wheel.name}: {len(files)} files; seconds: "
          + ", ".join(f"{k} {v:.1f}" for k, v in installed.seconds.items()))


def test_the_wheel_declares_its_runtime_and_instructor_dependencies(installed):
    """Oracle: the wheel's METADATA (what pip resolves) against what the code imports: the
    student's commands need numpy, MuJoCo, matplotlib, Pillow and pytest (``grade`` runs the
    checks with it) and the Hangul font's package (koreanize-matplotlib) unconditionally;
    nbformat (``release``) only with the ``instructor``
    extra; ``kinlab`` is ``lab.__main__:main``."""
    with zipfile.ZipFile(installed.wheel) as zf:
        meta = next(n for n in zf.namelist() if n.endswith(".dist-info/METADATA"))
        text = zf.read(meta).decode()
        entry = next(n for n in zf.namelist() if n.endswith(".dist-info/entry_points.txt"))
        entry_points = zf.read(entry).decode()
    requires = [line.split(":", 1)[1].strip() for line in text.splitlines()
                if line.startswith("Requires-Dist:")]
    plain = {re.match(r"[A-Za-z0-9_.\-]+", r).group(0).lower() for r in requires
             if "extra ==" not in r}
    assert {"numpy", "mujoco", "matplotlib", "pillow", "pytest", "koreanize-matplotlib"} <= plain
    assert "nbformat" not in plain
    assert any(r.startswith("nbformat") and 'extra == "instructor"' in r for r in requires)
    assert "Provides-Extra: instructor" in text
    assert re.search(r"^kinlab\s*=\s*lab\.__main__:main$", entry_points, re.MULTILINE)


def test_the_venv_has_no_dev_extra(installed):
    """Oracle: ``pip list`` of the venv right after ``pip install <wheel>``: the lab and pytest
    are there, none of the dev extra's own packages."""
    assert "kinematics-lab" in installed.pristine
    assert "pytest" in installed.pristine
    assert not [p for p in DEV_ONLY if p in installed.pristine]


def test_the_installed_lab_and_its_models_come_from_the_venv(installed, empty):
    """Oracle: the venv's ``purelib`` (sysconfig): run from an empty folder, ``lab`` and
    ``lab.robots.MODELS_DIR`` are inside it and nothing of the checkout is used; the models
    folder holds every model of the source tree's ``models/``."""
    code = ("import json, lab, lab.robots as r; print(json.dumps([lab.__file__, "
            "str(r.MODELS_DIR), r.model_names()]))")
    proc = _ok(installed.run("-c", code, cwd=empty), "import lab")
    lab_file, models_dir, names = json.loads(proc.stdout)
    site = _site_packages(installed)
    assert Path(lab_file).resolve() == site / "lab" / "__init__.py"
    assert Path(models_dir).resolve() == site / "lab" / "models"
    assert names == sorted(p.stem for p in (ROOT / "models").glob("*.xml"))


def test_every_module_imports_without_the_dev_extra(installed, empty):
    """Oracle: importing each module of the installed wheel in its venv: every one imports,
    except (at most) the instructor-only ones, and those only for want of their extra's
    package (nbformat); a student's command importing nbformat would fail here."""
    code = r"""
import importlib, json, pkgutil, lab
failed = {}
for info in pkgutil.walk_packages(lab.__path__, "lab."):
    try:
        importlib.import_module(info.name)
    except ModuleNotFoundError as exc:
        failed[info.name] = exc.name
print(json.dumps(failed))
"""
    proc = _ok(installed.run("-c", code, cwd=empty), "import every module")
    failed = json.loads(proc.stdout)
    assert failed.items() <= INSTRUCTOR_ONLY.items(), failed


def test_the_installed_models_are_what_the_installed_generator_writes(installed, empty):
    """Oracle: ``python -m lab.models.generate --check`` of the installed lab
    (``lab.mjcf.mjcf_from_chain`` of each gallery robot) against the shipped files."""
    proc = _ok(installed.run("-m", "lab.models.generate", "--check", cwd=empty), "generate")
    assert "up to date" in proc.stdout


# the student's commands, from an empty folder


@pytest.mark.parametrize(("args", "frames"), [((), 5), (("--robot", "puma560"), 7)],
                         ids=["rrr", "puma560"])
def test_compare_from_an_empty_folder(installed, empty, args, frames):
    """Oracle: MuJoCo (``compare`` checks every DH frame against the site of the shipped
    model): exit 0 and every frame (B_0 … B_n and the tool) agrees."""
    proc = _ok(installed.run("-m", "lab", "compare", *args, cwd=empty), "compare")
    assert f"OK: all {frames} frames agree with MuJoCo" in proc.stdout


def test_kinlab_is_python_m_lab(installed, empty):
    """Oracle: ``python -m lab``: the console script prints the same report and exits the same
    (0) for ``compare`` and ``compare --json --random 3``."""
    for args in (["compare"], ["compare", "--json", "--random", "3"]):
        script = _run([installed.kinlab, *args], empty, installed.env)
        module = installed.run("-m", "lab", *args, cwd=empty)
        assert (script.returncode, script.stdout) == (module.returncode, module.stdout) \
            and script.returncode == 0, script.stderr
    usage = _run([installed.kinlab, "--help"], empty, installed.env)
    assert usage.returncode == 0 and usage.stdout.startswith("usage: kinlab")


def test_extract_a_shipped_model_by_name(installed, empty):
    """Oracle: MuJoCo (``extract`` checks the table it reads off the model at 100 random q):
    ``extract rrr --site P`` finds the shipped ``rrr.xml`` by name and agrees."""
    proc = _ok(installed.run("-m", "lab", "extract", "rrr", "--site", "P", cwd=empty),
               "extract")
    assert "OK: checked against MuJoCo" in proc.stdout


def test_render_from_an_empty_folder(installed, empty):
    """Oracle: the PNG's own header (signature, 640 × 480: the command's defaults) when the
    machine renders offscreen (MUJOCO_GL=egl); where it cannot, the command's documented exit
    2 with its message naming what to install, and nothing else."""
    proc = installed.run("-m", "lab", "render", "--out", "x.png", cwd=empty)
    if proc.returncode == 2:
        assert "offscreen" in proc.stderr and "apt-get install" in proc.stderr, proc.stderr
        assert not (empty / "x.png").exists()
        return
    _ok(proc, "render")
    data = (empty / "x.png").read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    assert (int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")) == (640, 480)


def test_plots_from_an_empty_folder(installed, empty):
    """Oracle: the files themselves: every path ``plots`` prints exists under ``figs/`` and is
    not empty, PNG and SVG figures and the GIF are among them (their magic bytes), and nothing
    is written elsewhere."""
    proc = _ok(installed.run("-m", "lab", "plots", "--out", "figs/", cwd=empty), "plots")
    paths = [empty / line for line in proc.stdout.split()]
    assert paths and all(p.resolve().parent == (empty / "figs").resolve() for p in paths)
    assert all(p.is_file() and p.stat().st_size > 0 for p in paths)
    magic = {".png": b"\x89PNG", ".svg": b"<?xml", ".gif": b"GIF8"}
    assert {p.suffix for p in paths} == set(magic)
    assert all(p.read_bytes().startswith(magic[p.suffix]) for p in paths)
    assert sorted(p.name for p in empty.iterdir()) == ["figs"]


# grading, from the wheel


def _total(text: str) -> tuple[int, int]:
    found = TOTAL.findall(text)
    assert len(found) == 1, text
    return int(found[0][0]), int(found[0][1])


def test_grade_a_solved_exercise_gets_full_marks(installed, empty):
    """Oracle: the checks' answer key (MuJoCo and mathematics) applied to the instructor's
    solution of exercise 1: full marks (the total equals the maximum), exit 0."""
    shutil.copy(ROOT / "notebooks" / "exercises" / "ex1_rotations.ipynb", empty)
    proc = installed.run("-m", "lab", "grade", "ex1_rotations.ipynb", "--exercise", "1",
                         cwd=empty)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    got, full = _total(proc.stdout)
    assert got == full > 0
    assert "총점: " in proc.stdout and "Total: " not in proc.stdout  # Korean, the default


def test_grade_a_released_exercise_gets_zero(installed, empty, tmp_path):
    """Oracle: the released notebook's ``raise NotImplementedError`` in every solution: each
    check of exercise 1 scores 0, exit 1. The release is made by the dev venv's lab (the
    instructor's side)."""
    out = tmp_path / "release"
    _ok(_run([sys.executable, "-m", "lab", "release", "--out", out], tmp_path,
             dict(os.environ)), "release")
    shutil.copyfile(out / "ex1_rotations.ipynb", empty / "ex1_rotations.ipynb")
    proc = installed.run("-m", "lab", "grade", "ex1_rotations.ipynb", "--exercise", "1",
                         cwd=empty)
    assert proc.returncode == 1, proc.stdout + proc.stderr
    got, full = _total(proc.stdout)
    assert got == 0 and full > 0


def _probe_verdict(proc: subprocess.CompletedProcess) -> bool:
    line = next((x for x in proc.stdout.splitlines() if x.startswith(("Sandbox: ", "샌드박스: "))),
                None)
    assert line is not None and proc.returncode in (0, 1), proc.stdout + proc.stderr
    return proc.returncode == 0 and line.startswith(("Sandbox: isolated", "샌드박스: 격리됨"))


def test_the_installed_grader_is_as_isolated_as_the_checkout(installed, empty, tmp_path):
    """Oracle: the isolation probe of the editable install on the same machine (``grade
    --check-isolation`` from the dev venv): where it finds the student's sandbox isolated, the
    probe of the installed wheel does too (the probe tries the lab's files, the checks and the
    venv's site-packages from inside a student's sandbox)."""
    dev = _probe_verdict(_run([sys.executable, "-m", "lab", "grade", "--check-isolation"],
                              tmp_path, dict(os.environ)))
    proc = installed.run("-m", "lab", "grade", "--check-isolation", cwd=empty)
    wheel = _probe_verdict(proc)
    assert wheel or not dev, proc.stdout


# the lecture notebooks, in a kernel of the venv


@pytest.fixture(scope="session")
def kernel(installed) -> Installed:
    """ipykernel and ipywidgets in the venv (what a Jupyter install brings; the notebooks use
    widgets), at the dev extra's versions."""
    dev = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    dev = dev["project"]["optional-dependencies"]["dev"]
    wanted = [r for r in dev if re.match(r"(ipykernel|ipywidgets)\b", r)]
    assert len(wanted) == 2, dev
    _timed(installed.seconds, "kernel", lambda: installed.pip(*wanted, what="ipykernel"))
    return installed


@pytest.mark.parametrize("name", NOTEBOOKS)
def test_lecture_notebook_runs_with_the_installed_lab(kernel, empty, name):
    """Oracle: the notebook's own assertions (each checks the lecture against MuJoCo or
    mathematics), run top to bottom in a fresh kernel of the venv from an empty folder, plus a
    first cell asserting that its ``lab`` is the installed one; its MuJoCo pictures are there
    (the installed lab renders) and its figures miss no glyph (the font came with the wheel's
    dependencies, not from the machine)."""
    import nbformat
    from notebook_runner import run_notebook  # this folder

    nb = nbformat.read(ROOT / "notebooks" / name, as_version=4)
    nb.cells.insert(0, nbformat.v4.new_code_cell(
        "import sys\nfrom pathlib import Path\nimport lab\n"
        f"assert Path(sys.prefix).resolve() == Path({str(kernel.venv)!r}).resolve(), sys.prefix\n"
        "assert Path(lab.__file__).resolve().is_relative_to(Path(sys.prefix).resolve()), "
        "lab.__file__"))
    run_notebook(nb, empty, dict(kernel.env, LAB_OUT=str(empty)), python=str(kernel.python),
                 allow_errors=True)
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
              if o.get("output_type") == "error"]
    assert not errors
    import notebook_style as style

    from lab.notebook import find_renders

    assert find_renders(nb) and not style.glyph_warnings(nb)
