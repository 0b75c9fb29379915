"""The student pack: ``python -m lab release --pack DIR --zip`` (lab.grading.release.pack).

Oracles: the repository's own folders, globbed here (which notebooks, which errata page), the
student versions that ``release`` writes (the pack's exercises are those plus one cell), the
file system (``os.stat`` modes, links that resolve, the zip's bytes against the folder's), the
wheel as a zip (its ``lab`` package and its metadata), the grader (the first cell changes no
score and adds one dropped statement) and Jupyter: the first cell runs in a kernel of a fresh
virtual environment that lacks ``lab``, and afterwards ``lab`` imports there, installed from the
pack's wheel (pip's ``direct_url.json`` names the file).

The pack is built once (a module fixture, about 6 s, most of it the wheel's build); the
kernels run once (one module fixture, about 9 s: three kernels in fresh venvs, one in the dev
environment). Kernels use IPC sockets (tests/notebook_runner.py), not TCP ports.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import site
import subprocess
import sys
import time
import venv
import zipfile
from pathlib import Path
from urllib.parse import unquote, urlparse

import nbformat
import pytest
from notebook_runner import run_notebook  # tests/ is on sys.path (tests/conftest.py's folder)

from lab.__main__ import main
from lab.grading import release as release_module
from lab.grading.release import (
    SETUP_TAG,
    pack,
    release,
    setup_cell,
)

ROOT = Path(__file__).resolve().parent.parent.parent
NOTEBOOKS = ROOT / "notebooks"
LECTURES = sorted(p.name for p in NOTEBOOKS.glob("0*.ipynb"))
EXERCISES = sorted(p.name for p in (NOTEBOOKS / "exercises").glob("*.ipynb"))
HAS_ERRATA = (NOTEBOOKS / "errata.md").is_file()
#: The exercises' shared pages (release.SHARED_PAGES) this checkout has.
PAGES = sorted(p.name for p in (NOTEBOOKS / "exercises").glob("*.md"))


def read(path):
    return nbformat.read(path, as_version=4)


def _bare_env() -> dict[str, str]:
    """This environment less what would put another Python's packages on a path."""
    return {k: v for k, v in os.environ.items()
            if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV", "PYTHONSTARTUP")}


def is_setup(cell) -> bool:
    return SETUP_TAG in cell.get("metadata", {}).get("tags", [])


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """The pack and its zip as ``release --pack DIR --zip`` writes them, under a umask of 077;
    and the repository's top-level listing before and after."""
    out = tmp_path_factory.mktemp("pack") / "student-pack"
    before = sorted(os.listdir(ROOT))
    old = os.umask(0o077)
    try:
        code = main(["release", "--pack", str(out), "--zip"])
    finally:
        os.umask(old)
    assert code == 0
    return {"dir": out, "zip": out.with_name("student-pack.zip"), "root_before": before,
            "root_after": sorted(os.listdir(ROOT))}


@pytest.fixture(scope="module")
def pack_dir(built) -> Path:
    return built["dir"]


@pytest.fixture(scope="module")
def wheel(pack_dir) -> Path:
    (path,) = pack_dir.glob("*.whl")
    return path


def test_the_pack_holds_the_notebooks_the_errata_the_wheel_and_a_readme(pack_dir, wheel):
    """Oracle: the repository's folders, globbed here: notebooks/0*.ipynb at the top,
    notebooks/exercises/*.ipynb in exercises/ with the exercises' pages (RULES.md, byte for
    byte), errata.md iff notebooks/errata.md exists, one wheel of the project, README.md;
    nothing else (no temporary file)."""
    files = sorted(p.relative_to(pack_dir).as_posix() for p in pack_dir.rglob("*") if p.is_file())
    expected = sorted([*LECTURES, *(f"exercises/{n}" for n in EXERCISES + PAGES), "README.md",
                       wheel.name, *(["errata.md"] if HAS_ERRATA else [])])
    assert files == expected
    assert PAGES == ["RULES.md"]
    for page in PAGES:
        assert (pack_dir / "exercises" / page).read_bytes() == \
            (NOTEBOOKS / "exercises" / page).read_bytes()
    assert len(LECTURES) >= 5 and len(EXERCISES) >= 6
    assert re.fullmatch(r"kinematics_lab-[^-]+-py3-none-any\.whl", wheel.name)
    assert sorted(p.name for p in pack_dir.iterdir() if p.is_dir()) == ["exercises"]


def test_the_errata_page_is_copied_byte_for_byte(pack_dir):
    """Oracle: notebooks/errata.md itself."""
    if not HAS_ERRATA:
        pytest.skip("no notebooks/errata.md in this checkout")
    assert (pack_dir / "errata.md").read_bytes() == (NOTEBOOKS / "errata.md").read_bytes()


def test_the_wheel_is_the_lab(wheel):
    """Oracle: the wheel read as a zip: it holds the lab package (the grader and this module
    too) and its metadata names the project kinematics-lab."""
    with zipfile.ZipFile(wheel) as z:
        names = set(z.namelist())
        (metadata,) = [n for n in names if n.endswith(".dist-info/METADATA")]
        text = z.read(metadata).decode()
    assert {"lab/__init__.py", "lab/__main__.py", "lab/grading/release.py"} <= names
    assert re.search(r"^Name: kinematics-lab$", text, re.M)


def test_building_the_pack_leaves_nothing_in_the_source_tree(built):
    """Oracle: the repository's top-level listing before and after the build: no build/,
    dist/ or *.egg-info appeared (the wheel is built from a copy), no pack, no temporary
    folder."""
    new = set(built["root_after"]) - set(built["root_before"])
    assert not [n for n in new if re.fullmatch(r"build|dist|.*\.egg-info|student-pack.*|\..*", n)]


@pytest.mark.parametrize("name", EXERCISES)
def test_a_pack_exercise_is_the_student_version_plus_the_first_cell(name, pack_dir, wheel,
                                                                    tmp_path):
    """Oracle: what ``release`` writes (its own tests pin it against the instructor notebook):
    the pack's exercise is that notebook, with the setup cell before its first code cell and
    nothing else changed (metadata: the exercise recorded)."""
    (reference,) = [p for p in release(tmp_path) if p.name == name]
    student, packed = read(reference), read(pack_dir / "exercises" / name)
    first_code = next(k for k, c in enumerate(student.cells) if c.cell_type == "code")
    assert [k for k, c in enumerate(packed.cells) if is_setup(c)] == [first_code]
    rest = [c for c in packed.cells if not is_setup(c)]
    assert rest == student.cells
    assert packed.metadata == student.metadata
    assert packed.metadata["kinematics_lab"] == {"exercise": int(name[2:name.index("_")])}
    assert packed.cells[first_code] == setup_cell(wheel.name)


@pytest.mark.parametrize("name", LECTURES)
def test_a_pack_lecture_notebook_is_the_repositorys_without_outputs_plus_the_first_cell(
        name, pack_dir, wheel):
    """Oracle: notebooks/NAME itself: the same cells (sources, ids, kinds) in the same order,
    code cells without outputs or execution counts, the setup cell before the first code
    cell, notebook metadata kernelspec and language_info only."""
    original, packed = read(NOTEBOOKS / name), read(pack_dir / name)
    first_code = next(k for k, c in enumerate(original.cells) if c.cell_type == "code")
    assert [k for k, c in enumerate(packed.cells) if is_setup(c)] == [first_code]
    rest = [c for c in packed.cells if not is_setup(c)]
    assert [(c.cell_type, c.get("id"), c.source) for c in rest] == [
        (c.cell_type, c.get("id"), c.source) for c in original.cells]
    for cell in rest:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
    assert set(packed.metadata) <= {"kernelspec", "language_info"}
    assert packed.cells[first_code] == setup_cell(wheel.name)
    nbformat.validate(packed)


def test_the_first_cell_of_each_notebook_finds_the_wheel_next_to_it(pack_dir, wheel):
    """Oracle: the file system: the setup cell names the pack's wheel, and from each notebook's
    folder that file is there (top level) or one folder up (exercises/)."""
    notebooks = sorted(pack_dir.rglob("*.ipynb"))
    assert len(notebooks) == len(LECTURES) + len(EXERCISES)
    for path in notebooks:
        (cell,) = [c for c in read(path).cells if is_setup(c)]
        assert f'_wheel = "{wheel.name}"' in cell.source
        assert (path.parent / wheel.name).is_file() or (path.parent.parent / wheel.name).is_file()


_LINK = re.compile(r"\]\(([^)\s]+)\)")


def _relative_links(text: str) -> list[str]:
    targets = []
    for target in _LINK.findall(text):
        if urlparse(target).scheme or target.startswith("#"):
            continue
        targets.append(unquote(target.split("#")[0]))
    return targets


def test_every_relative_link_that_resolves_in_the_repository_resolves_in_the_pack(pack_dir):
    """Oracle: the file system, in both places: a markdown link of a notebook (e.g.
    ``errata.md``, ``../errata.md``) or of the errata page that resolves beside the repository's
    file resolves beside the pack's; the links to the errata page are among them."""
    errata_links = 0
    for path in sorted(pack_dir.rglob("*.ipynb")) + sorted(pack_dir.glob("errata.md")):
        relative = path.relative_to(pack_dir)
        original = NOTEBOOKS / relative
        text = (path.read_text(encoding="utf-8") if path.suffix == ".md"
                else "\n".join(c.source for c in read(path).cells if c.cell_type == "markdown"))
        for target in _relative_links(text):
            if (original.parent / target).exists():
                assert (path.parent / target).exists(), f"{relative}: {target}"
                errata_links += Path(target).name == "errata.md"
    if HAS_ERRATA:
        assert errata_links > 0


def test_the_readme_is_korean_and_says_how_to_open_and_grade(pack_dir, wheel):
    """Oracle: the pack's own listing: the README is Korean, says Jupyter and Colab, tells the
    student to grade their own file (``python -m lab grade ex1_rotations.ipynb``), names the
    wheel, and every file it names in a backticked table cell exists in the pack."""
    text = (pack_dir / "README.md").read_text(encoding="utf-8")
    hangul = sum("가" <= ch <= "힣" for ch in text)
    assert hangul > 200
    assert "Jupyter" in text and "Colab" in text and "%pip install" in text
    assert "python -m lab grade ex1_rotations.ipynb" in text
    assert wheel.name in text
    listed = re.findall(r"^\| `([^`]+)` \|", text, re.M)
    assert len(listed) == len(LECTURES) + len(EXERCISES) + len(PAGES) + 1 + HAS_ERRATA
    for name in listed:
        assert (pack_dir / name).is_file(), name


def test_pack_files_are_mode_0644_and_folders_0755(built):
    """Oracle: ``os.stat`` of everything written under a umask of 077 (pip's own wheel and a
    temporary file alone would be 0600, a temporary folder 0700)."""
    pack_dir, zip_path = built["dir"], built["zip"]
    for path in [pack_dir, *pack_dir.rglob("*"), zip_path]:
        mode = path.stat().st_mode & 0o777
        assert mode == (0o755 if path.is_dir() else 0o644), f"{path}: {oct(mode)}"


def test_the_zip_holds_the_pack_folder_byte_for_byte_with_its_modes(built):
    """Oracle: the pack folder itself: the zip has one top folder named like it, every file
    with the same bytes, entries 0644 (files) and 0755 (folders)."""
    pack_dir = built["dir"]
    with zipfile.ZipFile(built["zip"]) as z:
        infos = {i.filename: i for i in z.infolist()}
        files = {n: z.read(n) for n in infos if not n.endswith("/")}
    expected = {f"{pack_dir.name}/{p.relative_to(pack_dir).as_posix()}": p.read_bytes()
                for p in pack_dir.rglob("*") if p.is_file()}
    assert files == expected
    assert {n for n in infos if n.endswith("/")} == {f"{pack_dir.name}/",
                                                     f"{pack_dir.name}/exercises/"}
    for name, info in infos.items():
        assert (info.external_attr >> 16) & 0o777 == (0o755 if name.endswith("/") else 0o644)


# --- the grader and the first cell ------------------------------------------------------------


def test_the_first_cell_changes_nothing_the_grader_runs(pack_dir, tmp_path):
    """Oracle: the grader's extraction of the same student version without the cell (written
    by ``release``): the same kept source and functions; at most one more dropped statement,
    the cell's single top-level ``try`` (none if the grader learns to skip the tagged cell
    silently; cell numbers after it move by one)."""
    from lab.grading.source import load_submission
    from lab.locale import say

    name = "ex1_rotations.ipynb"
    (reference,) = [p for p in release(tmp_path) if p.name == name]
    plain, packed = load_submission(reference), load_submission(pack_dir / "exercises" / name)
    assert packed.source == plain.source and packed.functions == plain.functions
    assert "lab" not in packed.source.split()  # no `import lab` reaches the worker
    setup_index = next(k for k, c in enumerate(read(pack_dir / "exercises" / name).cells, 1)
                       if is_setup(c))
    cell = say("report.source.cell", cell=setup_index)  # "cell 2" / "셀 2": the report's language
    extra = [d for d in packed.dropped if d.startswith(f"{cell},")]
    assert len(extra) <= 1 and all("try:" in d for d in extra), packed.dropped
    assert len(packed.dropped) == len(plain.dropped) + len(extra)


def test_a_solved_notebook_with_the_first_cell_scores_full_marks(tmp_path):
    """Oracle: the grader's score of the instructor notebook (full marks, pinned in
    test_release.py): with the setup cell inserted it still scores full marks."""
    from lab.grading.grader import grade

    nb = read(NOTEBOOKS / "exercises" / "ex1_rotations.ipynb")
    first = next(k for k, c in enumerate(nb.cells) if c.cell_type == "code")
    nb.cells.insert(first, setup_cell("kinematics_lab-0.1.0-py3-none-any.whl"))
    nbformat.write(nb, tmp_path / "ex1_rotations.ipynb")
    result = grade(tmp_path / "ex1_rotations.ipynb", exercises=[1])
    assert result.max_score > 0 and result.score == result.max_score


# --- the first cell in Jupyter kernels --------------------------------------------------------


def _bare_venv(root: Path) -> Path:
    """A fresh venv without lab: its python, whose only extra packages are the dev
    environment's others (ipykernel, numpy, MuJoCo …), reached through a folder of symbolic
    links that leaves out the lab's own files. pip therefore has every dependency of the wheel
    and needs no index; the lab can only come from the wheel."""
    venv.EnvBuilder(with_pip=False, symlinks=True).create(root / "venv")
    python = root / "venv" / "bin" / "python"
    purelib = subprocess.run(
        [python, "-I", "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"],
        capture_output=True, text=True, check=True).stdout.strip()
    deps = root / "deps"
    deps.mkdir()
    sites = set(site.getsitepackages())
    for folder in [Path(p) for p in dict.fromkeys(sys.path) if p in sites]:  # sys.path's order
        for entry in folder.iterdir():
            name = entry.name
            if (name == "lab" or "kinematics_lab" in name or name.endswith(".pth")
                    or (deps / name).exists()):
                continue
            (deps / name).symlink_to(entry)
    Path(purelib, "dev-dependencies.pth").write_text(f"{deps}\n")
    return python


_PROBE = ("import json, sys\nimport lab\nprint(json.dumps({'lab': lab.__file__, "
          "'prefix': sys.prefix}))")


def _text(cell) -> str:
    return "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")


@pytest.fixture(scope="module")
def kernels(pack_dir, tmp_path_factory):
    """Every kernel run, once:

    - ``exercise``: the pack's ex1, top to bottom, in a fresh venv without lab (working folder
      exercises/, the wheel one folder up), then a probe cell and the setup cell again;
    - ``lecture``: the pack's first lecture notebook's setup cell, in another fresh venv
      (working folder: the pack, the wheel beside it), then the probe;
    - ``no_wheel``: the setup cell in a third fresh venv, in a folder without the wheel;
    - ``with_lab``: the setup cell in the dev environment's kernel, where lab is installed.
    """
    started = time.monotonic()
    root = tmp_path_factory.mktemp("kernels")
    runs, before = {}, {}
    for name in ("exercise", "lecture", "no_wheel"):
        (root / name).mkdir()
        python = _bare_venv(root / name)
        probe = subprocess.run([python, "-I", "-c", "import lab"], env=_bare_env(),
                               capture_output=True, text=True)
        before[name] = (python, probe)
    exercise = read(pack_dir / "exercises" / "ex1_rotations.ipynb")
    setup = next(c for c in exercise.cells if is_setup(c))
    exercise.cells += [nbformat.v4.new_code_cell(_PROBE), nbformat.from_dict(setup)]
    runs["exercise"] = run_notebook(exercise, pack_dir / "exercises",
                                    python=before["exercise"][0], allow_errors=True)
    lecture = read(pack_dir / LECTURES[0])
    lecture.cells = [c for c in lecture.cells if is_setup(c)] + [
        nbformat.v4.new_code_cell(_PROBE)]
    runs["lecture"] = run_notebook(lecture, pack_dir, python=before["lecture"][0])
    empty = root / "no_wheel" / "work"
    empty.mkdir()
    alone = nbformat.v4.new_notebook(cells=[nbformat.from_dict(setup)])
    runs["no_wheel"] = run_notebook(alone, empty, python=before["no_wheel"][0],
                                    allow_errors=True)
    runs["with_lab"] = run_notebook(nbformat.v4.new_notebook(cells=[nbformat.from_dict(setup)]),
                                    empty)
    seconds = time.monotonic() - started
    print(f"\nkernels fixture: {seconds:.1f} s")  # reported, never asserted
    return {"runs": runs, "before": before, "seconds": seconds}


@pytest.mark.timeout(900)
def test_the_fresh_environments_lack_lab_but_have_its_dependencies(kernels):
    """Oracle: the venvs' own interpreters: ``import lab`` fails there (ModuleNotFoundError)
    before any cell runs, while the dependencies the wheel needs import."""
    for name, (python, probe) in kernels["before"].items():
        assert probe.returncode != 0 and "No module named 'lab'" in probe.stderr, name
        ok = subprocess.run([python, "-I", "-c", "import numpy, mujoco, ipykernel"],
                            env=_bare_env(), capture_output=True, text=True)
        assert ok.returncode == 0, ok.stderr


def _installed_from(python: Path, wheel: Path, probe_output: str) -> None:
    """lab imports in that kernel from the venv's own site-packages, installed from ``wheel``
    (pip's direct_url.json)."""
    seen = json.loads(probe_output.strip().splitlines()[-1])
    prefix = Path(seen["prefix"]).resolve()
    assert prefix == python.parent.parent.resolve()
    assert Path(seen["lab"]).resolve().is_relative_to(prefix)
    found = subprocess.run(  # -I: not the working folder's metadata (a checkout's egg-info)
        [python, "-I", "-c", "import importlib.metadata as m; "
         "print(m.distribution('kinematics-lab').read_text('direct_url.json'))"],
        env=_bare_env(), capture_output=True, text=True, check=True).stdout
    direct = json.loads(found)
    assert Path(unquote(urlparse(direct["url"]).path)).resolve() == wheel.resolve()
    digest = hashlib.sha256(wheel.read_bytes()).hexdigest()
    assert direct["archive_info"]["hashes"]["sha256"] == digest


@pytest.mark.timeout(900)
def test_in_a_kernel_without_lab_the_first_cell_installs_the_wheel_one_folder_up(
        kernels, wheel):
    """Oracle: the kernel itself, after the cell (a probe cell: lab imports, from the fresh
    venv, installed from the pack's wheel), and the notebook's own self-checks: with that lab
    every one runs and fails only with NotImplementedError (the student has not written
    anything yet); run again, the first cell prints nothing."""
    nb = kernels["runs"]["exercise"]
    setup_cells = [c for c in nb.cells if is_setup(c)]
    first, again = setup_cells[0], setup_cells[-1]
    assert not [o for o in first.outputs if o.output_type == "error"], first.outputs
    assert "lab 을 설치했습니다" in _text(first)
    probe = nb.cells[-2]
    assert [o for o in probe.outputs if o.output_type == "error"] == []
    _installed_from(kernels["before"]["exercise"][0], wheel, _text(probe))
    errors = [o for c in nb.cells[:-2] for o in c.get("outputs", []) if o.output_type == "error"]
    assert errors and {e.ename for e in errors} == {"NotImplementedError"}, [
        (e.ename, e.evalue) for e in errors]
    assert again.outputs == []


@pytest.mark.timeout(900)
def test_in_a_kernel_without_lab_the_first_cell_installs_the_wheel_beside_a_lecture(
        kernels, wheel):
    """Oracle: as above, for a lecture notebook at the pack's top level (the wheel in the same
    folder)."""
    nb = kernels["runs"]["lecture"]
    assert "lab 을 설치했습니다" in _text(nb.cells[0])
    _installed_from(kernels["before"]["lecture"][0], wheel, _text(nb.cells[-1]))


@pytest.mark.timeout(900)
def test_without_the_wheel_the_first_cell_says_where_to_put_it(kernels, wheel):
    """Oracle: the cell's own contract: no wheel beside the notebook or one folder up is a
    FileNotFoundError naming the wheel and, in Korean, where to put it (Colab: upload)."""
    (cell,) = kernels["runs"]["no_wheel"].cells
    (error,) = [o for o in cell.outputs if o.output_type == "error"]
    assert error.ename == "FileNotFoundError"
    assert wheel.name in error.evalue and "Colab" in error.evalue


@pytest.mark.timeout(900)
def test_where_lab_is_installed_the_first_cell_does_nothing(kernels):
    """Oracle: the dev environment's kernel, where lab imports: the cell has no output at all
    (no pip run, no message, no error)."""
    (cell,) = kernels["runs"]["with_lab"].cells
    assert cell.outputs == []


# --- refusals, replacing an earlier pack, no checkout -------------------------------------------


def _tiny_notebooks(folder: Path, errata: bool) -> Path:
    """A notebooks/ folder of one lecture notebook and one exercise (with a solution)."""
    (folder / "exercises").mkdir(parents=True)
    lecture = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_markdown_cell("# 01. 제목\n\n[정오표](errata.md)"),
        nbformat.v4.new_code_cell("x = 1")])
    nbformat.write(lecture, folder / "01_intro.ipynb")
    exercise = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_markdown_cell("# 연습 1\n\n[정오표](../errata.md)"),
        nbformat.v4.new_code_cell("def f(x):\n    ### BEGIN SOLUTION\n    return x\n"
                                  "    ### END SOLUTION\n")])
    nbformat.write(exercise, folder / "exercises" / "ex1_intro.ipynb")
    if errata:
        (folder / "errata.md").write_text("# 정오표\n", encoding="utf-8")
    return folder


@pytest.mark.parametrize("errata", [True, False], ids=["with-errata", "without-errata"])
def test_the_errata_page_is_in_the_pack_exactly_when_there_is_one(tmp_path, wheel, errata):
    """Oracle: the given notebooks folder: errata.md in the pack (same bytes) and in the
    README's table iff it is in the folder."""
    notebooks = _tiny_notebooks(tmp_path / "notebooks", errata)
    out = tmp_path / "pack"
    pack(out, notebooks_dir=notebooks, wheel=wheel)
    assert (out / "errata.md").exists() == errata
    if errata:
        assert (out / "errata.md").read_bytes() == (notebooks / "errata.md").read_bytes()
    assert ("`errata.md`" in (out / "README.md").read_text(encoding="utf-8")) == errata
    assert sorted(p.name for p in out.rglob("*.ipynb")) == ["01_intro.ipynb", "ex1_intro.ipynb"]


def test_an_earlier_pack_is_replaced_whole_and_a_foreign_folder_refused(tmp_path, wheel):
    """Oracle: the folder's listing: packing over an earlier pack leaves exactly the new
    pack's files (an old wheel does not survive to confuse the first cell); a folder holding
    anything else is refused and left untouched, as are folders in or around the sources."""
    notebooks = _tiny_notebooks(tmp_path / "notebooks", errata=True)
    out = tmp_path / "pack"
    first = pack(out, notebooks_dir=notebooks, wheel=wheel)
    (out / "kinematics_lab-0.0.1-py3-none-any.whl").write_bytes(b"old")
    (out / "exercises" / "ex9_old.ipynb").write_text("{}")
    second = pack(out, notebooks_dir=notebooks, wheel=wheel)
    assert second == first
    assert sorted(p for p in out.rglob("*") if p.is_file()) == first
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []  # no staging

    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    with pytest.raises(ValueError, match="not a student pack's"):
        pack(foreign, notebooks_dir=notebooks, wheel=wheel)
    assert [p.name for p in foreign.iterdir()] == ["notes.txt"]
    for inside in (notebooks / "pack", notebooks / "exercises" / "pack", tmp_path):
        with pytest.raises(ValueError, match="refusing"):
            pack(inside, notebooks_dir=notebooks, wheel=wheel)
    assert not (notebooks / "pack").exists()


def test_without_a_source_checkout_the_pack_says_it_needs_one(tmp_path, monkeypatch, capsys):
    """Oracle: an installed layout (site-packages/lab, no pyproject.toml, no notebooks/
    beside it): ``release --pack`` exits 2 with one message saying that a pack needs the
    lab's source checkout; nothing is written."""
    installed = tmp_path / "site-packages" / "lab"
    installed.mkdir(parents=True)
    monkeypatch.setattr(release_module, "_PACKAGE_DIR", installed)
    monkeypatch.setattr(release_module, "EXERCISES_DIR", installed.parent / "notebooks" /
                        "exercises")
    with pytest.raises(ValueError, match="source checkout"):
        release_module.source_checkout()
    out = tmp_path / "pack"
    assert main(["release", "--pack", str(out)]) == 2
    err = capsys.readouterr().err
    assert "needs the lab's source checkout" in err and "Traceback" not in err
    assert main(["release", "--out", str(tmp_path / "out")]) == 2
    assert "without its source checkout" in capsys.readouterr().err
    assert not out.exists() and not (tmp_path / "out").exists()


def test_the_cli_prints_every_file_of_the_pack_then_the_zip(capsys, tmp_path, wheel,
                                                           monkeypatch):
    """Oracle: the written folder's listing: ``release --pack`` prints each of its files,
    sorted, then the zip (the module fixture ran the CLI; this reruns it on a prebuilt wheel
    through the same code path)."""
    def prebuilt(repo, dest, skip=()):
        return release_module._write(dest / wheel.name, wheel.read_bytes())

    monkeypatch.setattr(release_module, "build_wheel", prebuilt)
    out = tmp_path / "p"
    assert main(["release", "--pack", str(out), "--zip"]) == 0
    printed = capsys.readouterr().out.split()
    files = sorted(str(p) for p in out.resolve().rglob("*") if p.is_file())
    assert printed == [*files, str(out.resolve().with_name("p.zip"))]


def test_the_wheel_build_failing_is_one_error_with_pips_words(tmp_path, monkeypatch):
    """Oracle: a checkout whose pyproject.toml is broken: the build's failure is a ValueError
    (exit 2 at the CLI) quoting pip, and no pack is left."""
    repo = tmp_path / "repo"
    repo.mkdir()
    (repo / "pyproject.toml").write_text("[project\nname = 'broken'\n")
    with pytest.raises(ValueError, match="building the lab's wheel failed") as info:
        release_module.build_wheel(repo, tmp_path / "dest")
    assert "exit" in str(info.value)
    assert not (tmp_path / "dest").exists()


def test_the_setup_cell_is_one_python_statement_with_no_top_level_import():
    """Oracle: Python's ``ast``: the cell parses as plain Python (no IPython syntax the
    grader would have to blank) into one ``try`` statement; so the grader keeps nothing of it
    (it keeps top-level imports, which would fail in the worker, which has no lab)."""
    import ast

    cell = setup_cell("kinematics_lab-1.2.3-py3-none-any.whl")
    (node,) = ast.parse(cell.source).body
    assert isinstance(node, ast.Try)
    assert cell.metadata == {"tags": [SETUP_TAG]} and cell.id == SETUP_TAG
    with pytest.raises(ValueError):
        setup_cell("x.whl; rm -rf /")



# --- the pack's wheel is a student build (issue 15, item 2) -----------------------------------

CHECKS = ROOT / "lab" / "grading" / "checks"


def _checks_of(source: str) -> dict[str, tuple[float, bool]]:
    """{test function: (points, hidden)} of a check module, read with ``ast``: the points of
    its ``pytest.mark.points(p)``, hidden when a decorator is ``pytest.mark.hidden`` (bare or
    called with no false flag)."""
    import ast

    out = {}
    for node in ast.parse(source).body:
        if not (isinstance(node, ast.FunctionDef) and node.name.startswith("test_")):
            continue
        points, hidden = None, False
        for d in node.decorator_list:
            call = d if isinstance(d, ast.Call) else None
            text = ast.unparse(d.func if call else d)
            if text == "pytest.mark.points":
                points = float(call.args[0].value)
            elif text == "pytest.mark.hidden":
                hidden = not (call and call.args and not call.args[0].value)
        out[node.name] = (points, hidden)
    return out


def test_the_packs_wheel_holds_no_hidden_check(wheel):
    """Oracle: the checkout's check modules and the wheel read as a zip: the checkout marks at
    least six checks hidden (so this can fail); in the wheel no check module has one, and each
    holds exactly the checkout's visible checks with their points; the student build of a student
    build is the same bytes; the RECORD's sha256 and size match every entry (PEP 376)."""
    import base64
    import csv

    sources = {f"lab/grading/checks/{p.name}": p.read_text(encoding="utf-8")
               for p in CHECKS.glob("*.py")}
    instructor = {name: _checks_of(text) for name, text in sources.items()}
    assert sum(h for checks in instructor.values() for _, h in checks.values()) >= 6
    with zipfile.ZipFile(wheel) as z:
        entries = {n: z.read(n) for n in z.namelist()}
    assert set(sources) <= set(entries)
    for name, checks in instructor.items():
        shipped = _checks_of(entries[name].decode("utf-8"))
        assert shipped == {f: ph for f, ph in checks.items() if not ph[1]}, name
    # a student build stays as it is (nothing hidden is left to cut, entries copied as they are)
    assert release_module.student_wheel(wheel.read_bytes()) == wheel.read_bytes()
    (record,) = [n for n in entries if n.endswith(".dist-info/RECORD")]
    rows = list(csv.reader(entries[record].decode().splitlines()))
    assert {r[0] for r in rows} == set(entries)
    for path, digest, size in rows:
        if path == record:
            continue
        want = base64.urlsafe_b64encode(hashlib.sha256(entries[path]).digest()).rstrip(b"=")
        assert digest == "sha256=" + want.decode() and int(size) == len(entries[path]), path


@pytest.mark.timeout(300)
def test_the_student_wheels_checks_still_grade(wheel, tmp_path):
    """Oracle: the grader run with the checkout's checks: the wheel's check modules (copied to
    a folder, ``grade(checks_dir=…)``) grade the instructor's ex4 notebook with exactly the
    visible checks of the checkout's run, full marks, and no hidden check."""
    from lab.grading.grader import grade

    folder = tmp_path / "checks"
    folder.mkdir()
    with zipfile.ZipFile(wheel) as z:
        for name in z.namelist():
            if name.startswith("lab/grading/checks/") and name.endswith(".py"):
                (folder / Path(name).name).write_bytes(z.read(name))
    notebook = NOTEBOOKS / "exercises" / "ex4_dh.ipynb"
    student = grade(notebook, exercises=[4], checks_dir=folder)
    full = grade(notebook, exercises=[4])
    assert any(c.hidden for c in full.checks) and not any(c.hidden for c in student.checks)
    assert [(c.name, c.points) for c in student.checks] == \
        [(c.name, c.points) for c in full.checks if not c.hidden]
    assert student.max_score > 0 and student.score == student.max_score


def test_the_readme_says_what_the_pack_holds_and_what_is_graded(pack_dir):
    """Oracle: the checkout's check modules (``ast``, as above): the README says there are no
    answers and no hidden checks in the pack, that the lab's reference functions and extract
    are there to read and run, how the instructor grades (hidden checks, a robot the student
    has not seen, the similarity report), and for each exercise the number and points of the
    pack's checks and of the instructor's hidden ones."""
    text = (pack_dir / "README.md").read_text(encoding="utf-8")
    for words in ("답이 없습니다", "풀이판", "숨은 검사", "참고 구현", "extract", "유사도 검사",
                  "보지 못한 로봇", "공개 검사"):
        assert words in text, words
    for path in sorted(CHECKS.glob("test_ex*.py")):
        n = int(re.match(r"test_ex(\d+)_", path.name)[1])
        checks = _checks_of(path.read_text(encoding="utf-8")).values()
        visible = [p for p, h in checks if not h]
        hidden = [p for p, h in checks if h]
        row = (f"| 연습 {n} | {len(visible)}개, {sum(visible):g}점 | "
               f"{len(hidden)}개, {sum(hidden):g}점 |")
        assert row in text, row
