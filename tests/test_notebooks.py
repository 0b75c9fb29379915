"""The lecture notebooks and the instructor versions of the exercises (notebooks/exercises/):
stored without outputs, and each runs top to bottom in a fresh kernel.

Oracle: the notebooks' own assertions (each checks the lecture's claims against MuJoCo or
mathematics with ``assert``), so a notebook whose check fails fails this test. The kernels are
run by :mod:`notebook_runner` (this folder): a timeout per cell, IPC sockets in a private
folder per kernel, polls that survive a lost ZeroMQ wake-up; the last tests pin those
properties.

Each notebook is executed once per test session (:func:`executed`); the tests after the run
read that executed copy. They hold the notebooks to teaching, in one language (issue 11), with
:mod:`notebook_style` (this folder) as the measure: at least three predict-then-check prompts
and a MuJoCo render per lecture notebook, Korean for what the student reads (the Hangul share
of the printed letters, code names aside), no glyph missing from a figure's font, one notation.
"""

from __future__ import annotations

import asyncio
import json
import threading
from pathlib import Path

import nbformat
import notebook_style as style
import pytest
from jupyter_client.channels import AsyncZMQSocketChannel
from nbclient.exceptions import CellTimeoutError
from nbformat.v4 import new_code_cell, new_notebook
from notebook_runner import SLICE, _Channel, errors, run_notebook

from lab.notebook import find_renders

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
ALL_NOTEBOOKS = sorted((ROOT / "notebooks").rglob("*.ipynb"))
# the instructor versions of the exercises (their self-checks assert against MuJoCo)
EXERCISES = sorted((ROOT / "notebooks" / "exercises").glob("*.ipynb"))


def _id(path: Path) -> str:
    return path.relative_to(ROOT / "notebooks").as_posix()


def test_the_lecture_notebooks_exist():
    names = [p.name for p in NOTEBOOKS]
    assert names == [
        "01_rotations.ipynb",
        "02_euler_singularity.ipynb",
        "03_minimal_coordinates.ipynb",
        "04_dh_and_homogeneous.ipynb",
        "05_rrr_case_study.ipynb",
        "06_velocity_jacobian.ipynb",
        "07_inverse_kinematics.ipynb",
    ]


@pytest.mark.parametrize("path", ALL_NOTEBOOKS, ids=_id)
def test_notebook_is_stored_without_outputs(path):
    nb = nbformat.read(path, as_version=4)
    for k, cell in enumerate(nb.cells):
        if cell.cell_type == "code":
            assert not cell.get("outputs"), f"{path.name}: cell {k} has outputs; strip them"
            assert cell.get("execution_count") is None, f"{path.name}: cell {k} was executed"


def test_the_exercise_notebooks_exist():
    assert [p.name for p in EXERCISES] == [
        "ex1_rotations.ipynb",
        "ex2_euler.ipynb",
        "ex3_homogeneous.ipynb",
        "ex4_dh.ipynb",
        "ex5_rrr.ipynb",
        "ex6_frame_assignment.ipynb",
        "ex7_jacobian.ipynb",
        "ex8_ik.ipynb",
    ]


_EXECUTED: dict[Path, object] = {}


@pytest.fixture(scope="session")
def executed(tmp_path_factory):
    """``executed(path)``: the notebook at ``path`` run top to bottom in a fresh kernel
    (matplotlib Agg, headless MuJoCo via EGL), its files written to ``LAB_OUT`` (a temporary
    folder); run once per session, later calls return the same executed notebook."""
    def run(path: Path):
        if path not in _EXECUTED:
            out = tmp_path_factory.mktemp(path.stem)
            _EXECUTED[path] = None  # a failed run is not retried by the next test
            _EXECUTED[path] = run_notebook(path, path.parent, {"LAB_OUT": str(out)})
        if _EXECUTED[path] is None:
            pytest.fail(f"{path.name} did not run (see test_notebook_runs_top_to_bottom)")
        return _EXECUTED[path]
    return run


@pytest.mark.parametrize("path", NOTEBOOKS + EXERCISES, ids=_id)
def test_notebook_runs_top_to_bottom(path, executed):
    """Executes every cell in a fresh kernel; a cell that fails or hangs fails here."""
    assert not errors(executed(path))


# ------------------------------------------------------------- teaching, in one language

#: Hangul letters per letter printed (stdout and plain results), code names aside
#: (:func:`notebook_style.letter_counts`). The notebooks print Korean sentences around
#: numbers; the English words left are proper names, which are not counted.
HANGUL_SHARE = 0.85


@pytest.mark.parametrize("path", NOTEBOOKS, ids=_id)
def test_lecture_notebook_asks_to_predict_before_it_checks(path):
    """Oracle: the stored notebook's cells. At least three markdown cells tagged ``predict``
    that start with "**예측해 보세요.**" and are followed by the code cell that reveals the
    answer; a ``predict`` cell that is not so is a slip; and a ``questions`` cell
    ("**생각해 볼 문제**") closes at least one section."""
    nb = nbformat.read(path, as_version=4)
    assert len(style.predict_prompts(nb)) >= 3, style.predict_prompts(nb)
    assert not style.malformed_predict_cells(nb)
    assert style.question_cells(nb)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=_id)
def test_lecture_notebook_shows_mujoco(path, executed):
    """Oracle: the executed notebook's outputs. At least one picture marked as a MuJoCo render
    by lab.notebook (its display metadata), so the student sees the model it checks against."""
    assert find_renders(executed(path))


@pytest.mark.parametrize("path", NOTEBOOKS + EXERCISES, ids=_id)
def test_notebook_prints_korean(path, executed):
    """Oracle: the letters of the executed notebook's printed output (stdout and plain-text
    results, widgets' outputs included). At least HANGUL_SHARE of them are Hangul; a Latin
    word counts unless it is a name of the notebook's code, has ``_`` or digits, has ≤ 2
    letters or is a proper name (:data:`notebook_style.NAMES`)."""
    share, words = style.hangul_share(executed(path))
    assert share >= HANGUL_SHARE, f"Hangul share {share:.2f}; English words: {words[:40]}"


@pytest.mark.parametrize("path", NOTEBOOKS + EXERCISES, ids=_id)
def test_no_figure_is_missing_a_glyph(path, executed):
    """Oracle: matplotlib's own warnings "Glyph N (…) missing from font(s) …" and "Font …
    does not have a glyph for …" (mathtext), which it emits for each character it draws as a
    box, and "findfont: …" (a font it cannot find): none in any output."""
    assert not style.glyph_warnings(executed(path))


@pytest.mark.parametrize("path", ALL_NOTEBOOKS, ids=_id)
def test_markdown_keeps_one_notation_and_the_lectures_terms(path):
    """Oracle: the stored markdown outside code and math. 좌표계, never 프레임 (the lecture's
    term for a frame); frames and matrices written in LaTeX, not in Unicode super/subscript
    letters."""
    assert not style.style_slips(nbformat.read(path, as_version=4))


@pytest.mark.parametrize("path", ALL_NOTEBOOKS, ids=_id)
def test_an_english_term_is_given_once_at_its_first_use(path):
    """Oracle: the stored markdown outside code and math: each English gloss after a Korean
    term, "형상(configuration)", appears once per notebook (not on every use of the term)."""
    assert not style.repeated_glosses(nbformat.read(path, as_version=4))


def test_the_style_measures_can_fail():
    """Oracle: hand-made cells whose answer is known: an English print has share 0, a Korean
    one 1; a predict cell without its reveal, 프레임 and ᴵA_K in prose, a glyph warning are
    each found."""
    nb = new_notebook(cells=[new_code_cell("print('hello world')")])
    nb.cells[0].outputs = [nbformat.v4.new_output("stream", name="stdout",
                                                  text="The error is small\n")]
    assert style.hangul_share(nb)[0] == 0.0
    nb.cells[0].outputs[0].text = "MuJoCo 대비 오차 A_0i: 1e-16\n"
    assert style.hangul_share(nb)[0] == 1.0
    prompt = nbformat.v4.new_markdown_cell("**예측해 보세요.** y축은?",
                                           metadata={"tags": ["predict"]})
    assert style.malformed_predict_cells(new_notebook(cells=[prompt])) == [0]
    assert len(style.predict_prompts(new_notebook(cells=[prompt, new_code_cell("1")]))) == 1
    slips = new_notebook(cells=[nbformat.v4.new_markdown_cell("프레임 ᴵA_K, `ᴵA_K` $B_0$")])
    assert len(style.style_slips(slips)) == 2
    glossed = new_notebook(cells=[nbformat.v4.new_markdown_cell(
        "형상(configuration), 형상(configuration), 각 (rad), 각 (rad), 책(Craig), 책(Craig)")])
    assert style.repeated_glosses(glossed) == {"configuration": 2}
    warn = new_notebook(cells=[new_code_cell("")])
    warn.cells[0].outputs = [nbformat.v4.new_output(
        "stream", name="stderr", text="UserWarning: Glyph 54633 (\\N{HANGUL SYLLABLE PYO}) "
        "missing from font(s) DejaVu Sans.\n")]
    assert style.glyph_warnings(warn)
    warn.cells[0].outputs[0].text = ("UserWarning: Font 'default' does not have a glyph for "
                                     "'\\u2212' [U+2212], substituting with a dummy symbol.\n")
    assert style.glyph_warnings(warn)


# ------------------------------------------ issue 18: real predictions, one Korean, less code

GLOSSARY = ROOT / "notebooks" / style.GLOSSARY
LOCALE_KO = sorted((ROOT / "lab" / "locale" / "ko").glob("*.py"))
#: Hangul letters per counted letter of the code comments and docstrings of a notebook.
COMMENT_SHARE = 0.8
#: Most non-blank lines of a teaching code cell ("about 8"; a model's text not counted).
TEACHING_LINES = 10


def _variants() -> dict[str, str]:
    return style.forbidden_variants(GLOSSARY.read_text(encoding="utf-8"))


def test_the_glossary_fixes_the_terms_issue_18_names():
    """Oracle: the glossary page's table. Each term the issue found in two voices is fixed
    once, with its forbidden variants."""
    variants = _variants()
    for variant, term in [("공통 법선", "공통 수선"), ("야코비안", "자코비안"),
                          ("짐벌 락", "짐벌 잠김"), ("Stanford 팔", "스탠퍼드 팔"),
                          ("작업 영역", "작업 공간"), ("라벨", "이름표"),
                          ("회전 오차", "자세 오차"), ("둘레로", "…을 중심으로")]:
        assert variants.get(variant) == term, (variant, variants.get(variant))


@pytest.mark.parametrize("path", ALL_NOTEBOOKS, ids=_id)
def test_each_prediction_is_real(path):
    """Oracle: the stored notebook. Every predict prompt marks its answer's giveaway strings
    (metadata lab.answer); none is in the visible source of its reveal (hidden input shows
    none); an explanation (markdown) follows the reveal."""
    assert not style.predict_leaks(nbformat.read(path, as_version=4))


@pytest.mark.parametrize("path", ALL_NOTEBOOKS, ids=_id)
def test_notebook_uses_the_glossarys_terms_with_particles_attached(path):
    """Oracle: notebooks/용어.md (its column of words not to use, its terms) and Korean
    spelling: no forbidden variant outside quotations, no particle written apart from the
    Latin word, number, code or math before it ("MuJoCo 는"), and no term followed by the
    particle's wrong form ("이름표이" for "이름표가"), in markdown, strings and comments."""
    nb = nbformat.read(path, as_version=4)
    assert not style.notebook_glossary_slips(nb, _variants())
    assert not style.notebook_detached_particles(nb)
    terms = style.glossary_terms(GLOSSARY.read_text(encoding="utf-8"))
    assert not [hit for _, text, _ in style.korean_texts(nb)
                for hit in style.particle_mismatches(text, terms)]


@pytest.mark.parametrize("path", LOCALE_KO, ids=lambda p: p.name)
def test_korean_messages_use_the_glossarys_terms_with_particles_attached(path):
    """Oracle: as above, for the Korean catalogue lab/locale/ko (feedback, figures)."""
    text = path.read_text(encoding="utf-8")
    assert not style.glossary_slips(text, _variants(), prose=False)
    assert not style.detached_particles(text)
    terms = style.glossary_terms(GLOSSARY.read_text(encoding="utf-8"))
    assert not style.particle_mismatches(text, terms)


@pytest.mark.parametrize("path", ALL_NOTEBOOKS, ids=_id)
def test_code_comments_are_korean(path):
    """Oracle: the letters of the stored code cells' comments and docstrings; at least
    COMMENT_SHARE of them are Hangul (code names, proper names and short words aside)."""
    share, words = style.comment_hangul_share(nbformat.read(path, as_version=4))
    assert share >= COMMENT_SHARE, f"Hangul share {share:.2f}; English words: {words[:40]}"


@pytest.mark.parametrize("path", ALL_NOTEBOOKS, ids=_id)
def test_teaching_cells_are_short_and_plain(path):
    """Oracle: the stored notebook's visible code cells past the first, summary checks aside:
    at most TEACHING_LINES non-blank lines each, and none of the idioms a first-year does not
    read (einsum, moveaxis, np.angle(np.exp(…)), batched .mT, swapaxes)."""
    nb = nbformat.read(path, as_version=4)
    long = [(k, n) for k, n in style.teaching_cells(nb) if n > TEACHING_LINES]
    assert not long, f"cells (index, lines) over {TEACHING_LINES} lines: {long}"
    assert not style.hard_idioms(nb)


@pytest.mark.parametrize("path", NOTEBOOKS + EXERCISES, ids=_id)
def test_mujoco_pictures_are_wide_enough_to_show_the_frames(path, executed):
    """Oracle: the PNG/GIF headers of the executed notebook's MuJoCo renders: stills at least
    RENDER_WIDTH px wide, animations at least GIF_WIDTH."""
    assert not style.narrow_renders(find_renders(executed(path)))


def test_the_issue_18_measures_can_fail():
    """Oracle: hand-made cells whose answer is known: a reveal that shows its answer, a prompt
    without tokens, a reveal without explanation; a forbidden variant and a detached particle;
    English comments; a long teaching cell and an einsum; a 320 px render."""
    prompt = nbformat.v4.new_markdown_cell("**예측해 보세요.** y축은?",
                                           metadata={"tags": ["predict"],
                                                     "lab": {"answer": ["e_z"]}})
    leak = new_notebook(cells=[prompt, new_code_cell("assert y == e_z  # 답"),
                               nbformat.v4.new_markdown_cell("설명")])
    assert style.predict_leaks(leak) == ["cell 1 (reveal of 0) shows 'e_z'"]
    hidden = nbformat.v4.new_code_cell("assert y == e_z",
                                       metadata={"jupyter": {"source_hidden": True}})
    leak.cells[1] = hidden
    assert style.predict_leaks(leak) == []
    leak.cells.pop()
    assert style.predict_leaks(leak) == ["cell 1 (reveal of 0) is not followed by an explanation"]
    leak.cells[0].metadata.pop("lab")
    assert "no answer tokens" in style.predict_leaks(leak)[0]
    variants = style.forbidden_variants("| 용어 | 영어 | 쓰지 않는 말 |\n|---|---|---|\n"
                                        "| 자코비안 | Jacobian | 야코비안, 자코비언 |\n")
    assert variants == {"야코비안": "자코비안", "자코비언": "자코비안"}
    assert style.glossary_slips("야코비안의 열", variants)
    assert not style.glossary_slips('강의의 "야코비안" 은 인용', variants)
    assert len(style.detached_particles("MuJoCo 는 $B_0$ 의 q = 0 에서")) == 3
    assert not style.detached_particles("MuJoCo는 $B_0$의 원점, 이 행렬")
    terms = ["이름표", "공구 점"]
    assert style.particle_mismatches("이름표이 하나, 이름표를, 공구 점으로", terms) == ["이름표이"]
    english = new_notebook(cells=[new_code_cell("x = 1  # the position of the point")])
    assert style.comment_hangul_share(english)[0] == 0.0
    english.cells[0].source = "x = 1  # 점의 위치"
    assert style.comment_hangul_share(english)[0] == 1.0
    long = new_notebook(cells=[new_code_cell("import numpy"),
                               new_code_cell("\n".join(f"x{k} = {k}" for k in range(12))),
                               new_code_cell("M = \'\'\'<a>\n<b/>\n<c/>\n</a>\'\'\'\n"
                                             "np.einsum('i,i', a, a)")])
    assert style.teaching_cells(long) == [(1, 12), (2, 2)]
    assert style.hard_idioms(long) == ["cell 2: einsum"]
    import base64
    import struct
    png = b"\x89PNG\r\n\x1a\n" + b"\0\0\0\rIHDR" + struct.pack(">II", 320, 240) + b"\0" * 40
    out = {"data": {"image/png": base64.b64encode(png).decode()}}
    assert style.narrow_renders([out]) == ["png 320 px < 800 px"]
    gif = b"GIF89a" + struct.pack("<HH", 320, 240) + b"\0" * 40  # show_animation(width=320)
    assert style.narrow_renders([{"data": {"image/gif": base64.b64encode(gif).decode()}}]) == [
        "gif 320 px < 480 px"]


# ---------------------------------------------------------------------------- the runner


def _notebook(*sources: str):
    return new_notebook(cells=[new_code_cell(s) for s in sources])


def _stdout(cell) -> str:
    return "".join(o.get("text", "") for o in cell.outputs if o.get("output_type") == "stream")


CONNECTION = ("import json, ipykernel\n"
              "print(json.dumps(json.loads(ipykernel.get_connection_info())))")


def test_two_kernels_started_at_once_each_get_private_ipc_sockets(tmp_path):
    """Oracle: each kernel's own connection info (``ipykernel.get_connection_info``): transport
    IPC, its sockets in a folder of its own, different for the two kernels started at the same
    moment (TCP ports picked by two kernels at once can collide: "Address already in use");
    each folder is gone afterwards."""
    results, failures = {}, []

    def one(name: str) -> None:
        try:
            results[name] = run_notebook(_notebook(CONNECTION), tmp_path)
        except Exception as exc:  # reported below, with the other kernel's result
            failures.append(exc)

    threads = [threading.Thread(target=one, args=(n,)) for n in ("a", "b")]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not failures, failures
    infos = [json.loads(_stdout(results[n].cells[0])) for n in ("a", "b")]
    folders = {Path(info["ip"]).parent for info in infos}
    assert all(info["transport"] == "ipc" for info in infos)
    assert len(folders) == 2
    assert not any(folder.exists() for folder in folders)


def test_a_widget_cell_runs_headless_and_its_function_runs_once(tmp_path):
    """Oracle: ipywidgets' documented ``interact`` behaviour, which calls the function once
    with the widget's initial value: the notebook's last cell is an ``interact`` cell (as in
    notebooks 03 and 04), it finishes without a frontend, and its output is that one call."""
    nb = run_notebook(_notebook(
        "from ipywidgets import FloatSlider, interact",
        "def show(x=0.5):\n    print('x =', x)\n\n"
        "interact(show, x=FloatSlider(value=0.25, min=0.0, max=1.0));"), tmp_path)
    widget_outputs = [o for o in nb.cells[1].outputs if o.get("output_type") == "display_data"]
    assert widget_outputs and "application/vnd.jupyter.widget-view+json" in \
        widget_outputs[0]["data"]
    state = nb.metadata["widgets"]["application/vnd.jupyter.widget-state+json"]["state"]
    printed = [o for m in state.values() for o in m["state"].get("outputs", [])]
    assert [o["text"] for o in printed if o.get("name") == "stdout"] == ["x = 0.25\n"]


def test_a_cell_that_hangs_fails_with_a_timeout(tmp_path):
    """Oracle: nbclient's CellTimeoutError for the hanging cell (the second): a hang fails the
    test and names the cell instead of stopping the suite; the cell before it ran."""
    nb = _notebook("print('before')", "import time\nwhile True:\n    time.sleep(1)")
    with pytest.raises(CellTimeoutError, match="while True"):
        run_notebook(nb, tmp_path, cell_timeout=3)
    assert _stdout(nb.cells[0]) == "before\n"


class _LostWakeUp:
    """A socket that holds a message from the start but whose wake-up was lost: a poll finds
    the message only when the poll's time is up (as pyzmq's poll does when it times out), and a
    poll without a timeout never returns."""

    def __init__(self):
        self.polls: list[int | None] = []

    async def poll(self, timeout_ms=None):
        self.polls.append(timeout_ms)
        if timeout_ms is None:
            await asyncio.Event().wait()  # forever
        await asyncio.sleep(timeout_ms / 1000)
        return 1


def _channel(cls):
    channel = cls.__new__(cls)  # no ZeroMQ: only the socket and the receive are used
    channel.socket = _LostWakeUp()

    async def received():
        return {"msg_type": "execute_reply"}

    channel._recv = received
    return channel


@pytest.mark.parametrize("timeout", [None, 120.0])
def test_a_message_whose_wake_up_was_lost_is_found_within_one_slice(timeout):
    """Oracle: the polls the channel asks of its socket. jupyter_client's own channel makes one
    poll as long as the whole wait (nbclient: the cell's timeout; nbconvert: none, forever), so
    with the wake-up lost it is still waiting when the test gives up on it; ours polls at most
    SLICE at a time and has the message after one slice."""
    stock = _channel(AsyncZMQSocketChannel)

    async def bounded():
        return await asyncio.wait_for(stock.get_msg(timeout=timeout), 1.0)

    with pytest.raises(asyncio.TimeoutError):
        asyncio.run(bounded())
    assert stock.socket.polls == [None if timeout is None else int(timeout * 1000)]

    ours = _channel(_Channel)
    assert asyncio.run(ours.get_msg(timeout=timeout)) == {"msg_type": "execute_reply"}
    assert ours.socket.polls == [int(SLICE * 1000)]
