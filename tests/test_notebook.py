"""lab.notebook: setup(), show_render, render_slider and show_animation, run in a real kernel.

Oracles: MuJoCo's own renderer (lab.render.render at the same q and camera gives the very
pixels the notebook shows), PIL (the displayed bytes are a PNG / an animated GIF of the asked
size and frame count), the nbformat/ipywidgets protocol (the marker metadata, the sliders'
widget state: one FloatSlider per joint, the model's range or [-π, π]), numpy's own
get_printoptions, matplotlib's rcParams, IPython's display protocol (what a cell's last
expression shows). Argument errors are checked by their messages. Without ipywidgets (made
unimportable through sys.modules) the slider is one picture and one Korean line.
"""

from __future__ import annotations

import base64
import hashlib
import io
import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from nbformat.v4 import new_code_cell, new_notebook
from notebook_runner import run_notebook
from PIL import Image

from lab.notebook import (
    RENDER_MARKER,
    find_renders,
    render_slider,
    show_animation,
    show_render,
)

W, H = 160, 120  # small pictures: fast

CELLS = [
    # 0: the setup, twice (idempotent)
    "from lab.notebook import setup, show_render, render_slider, show_animation\n"
    "import numpy as np\n"
    "setup()\nsetup()\n"
    "import matplotlib as mpl\n"
    "print(json.dumps({'precision': np.get_printoptions()['precision'],\n"
    "                  'suppress': bool(np.get_printoptions()['suppress']),\n"
    "                  'family': list(mpl.rcParams['font.family']),\n"
    "                  'hooks': list(mpl.rcParams['figure.hooks']),\n"
    "                  'backend': mpl.get_backend()}))",
    # 1: one render as the cell's last expression (not echoed again)
    f"img = show_render('rrr', [0.5, -0.7, 1.0], width={W}, height={H})\nimg",
    # 2: the same picture from lab.render (same default camera): its checksum
    "from lab import robots\nfrom lab.render import render\n"
    f"ref = render(robots.model_file('rrr'), [0.5, -0.7, 1.0], width={W}, height={H}, "
    "labels=True, background='light')\n"
    "print(json.dumps({'same': bool(np.array_equal(ref, img)), 'shape': list(img.shape)}))",
    # 3: the sliders, printing q after each render
    f"panel = render_slider('rrr', q0=[0.1, 0.2, 0.3], width={W}, height={H},\n"
    "                      on_change=lambda q: print('형상', np.round(q, 3).tolist()))\npanel",
    # 4: a slider moved from code: the render follows, on_change is called again
    "panel.sliders['q2'].value = -0.5\n"
    "expected = render(panel.sim, panel.q, camera=panel.camera, "
    f"width={W}, height={H}, labels=True, background='light')\n"
    "import hashlib\n"
    "md5 = hashlib.md5(expected.tobytes()).hexdigest()\n"
    "print(json.dumps({'q': panel.q.tolist(), 'md5': md5}))",
    # 5: an animation of five frames
    "qs = np.linspace([0, 0, 0], [0.6, 1.2, 0.3], 5)\n"
    f"show_animation('gimbal_zxz', qs, fps=10, width={W}, height={H})",
    # 6: inline figures with Hangul and Greek after setup()
    "import matplotlib.pyplot as plt\n"
    "fig, ax = plt.subplots(figsize=(3, 2))\nax.semilogy([0, 1], [1e-9, 1e-3])\n"
    "ax.set_title('각속도 ϑ ψ φ ω, −1')\nax.set_xlabel(r'$\\vartheta$ (rad)')\n"
    "ax.set_ylabel(r'오차 $|\\dot\\psi|$')\nplt.show()",
    # 7: the returned image alone (already shown: nothing), 8: a slice of it (a plain array)
    "img",
    "img[:1, :2]",
    # 9: an error of the first drawing is raised in the cell; one after a move is shown
    "try:\n"
    f"    render_slider('rrr', width={W}, height={H}, on_change=lambda q: 1 / 0)\n"
    "except ZeroDivisionError:\n    print(json.dumps({'raised': True}))\n"
    "def picky(q):\n    if q[1] < 0:\n        raise ValueError('q2 < 0')\n"
    f"later = render_slider('rrr', q0=[0, 0.2, 0], width={W}, height={H}, on_change=picky)\n"
    "later.sliders['q2'].value = -0.3\n"
    "print(json.dumps({'moved': later.q.tolist(), 'output': later.output.model_id,\n"
    "                  'first': panel.output.model_id}))",
]


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    nb = new_notebook(cells=[new_code_cell("import json")] + [new_code_cell(c) for c in CELLS])
    return run_notebook(nb, tmp_path_factory.mktemp("nb"))


def _cell(nb, k):
    return nb.cells[k + 1]  # after the "import json" cell


def _json_line(cell) -> dict:
    text = "".join(o.get("text", "") for o in cell.outputs if o.output_type == "stream")
    return json.loads(text.strip().splitlines()[-1])


def _image(output, mime) -> Image.Image:
    return Image.open(io.BytesIO(base64.b64decode(output["data"][mime])))


def _widget_state(nb) -> dict:
    return nb.metadata["widgets"]["application/vnd.jupyter.widget-state+json"]["state"]


def test_setup_is_idempotent_and_sets_printing_font_and_inline(executed):
    """Oracle: numpy's get_printoptions and matplotlib's rcParams/backend in the kernel."""
    got = _json_line(_cell(executed, 0))
    assert got["precision"] == 4 and got["suppress"] is True
    assert got["family"] == ["NanumGothic", "DejaVu Sans"]
    assert got["hooks"] == ["lab.fonts:korean_figure_hook"]
    assert "inline" in got["backend"]  # %matplotlib inline, although MPLBACKEND=Agg


def test_show_render_displays_one_marked_png_of_mujocos_render(executed):
    """Oracle: PIL reads the displayed PNG; lab.render.render at the same q is the same image;
    the cell's last expression (the returned image) is not displayed a second time."""
    outputs = _cell(executed, 1).outputs
    assert [o.output_type for o in outputs] == ["display_data"]
    out = outputs[0]
    assert out.metadata[RENDER_MARKER] == {"render": "rrr", "kind": "image"}
    assert out.metadata["image/png"] == {"width": W, "height": H}  # W != H: not swapped
    with _image(out, "image/png") as im:
        assert im.format == "PNG" and im.size == (W, H)
        pixels = np.asarray(im.convert("RGB"))
    assert _json_line(_cell(executed, 2)) == {"same": True, "shape": [H, W, 3]}
    # light background: the top row is sky, white
    assert np.all(pixels[0] == 255)


def test_render_slider_has_one_slider_per_joint_and_the_render_follows(executed):
    """Oracle: the ipywidgets state nbclient recorded (FloatSliders, their ranges: the RRR's
    hinges are unlimited, so [-π, π]); lab.render.render at the sliders' q (the md5 of the
    expected image equals the md5 of the picture in the Output widget); on_change's printout."""
    state = _widget_state(executed)
    first = _json_line(_cell(executed, 9))["first"]  # the Output of the cell-3 panel
    box, = [m["state"] for m in state.values() if m["model_name"] == "VBoxModel"
            and f"IPY_MODEL_{first}" in m["state"]["children"]]
    sliders = [state[c.removeprefix("IPY_MODEL_")]["state"] for c in box["children"][:-1]]
    assert all(state[c.removeprefix("IPY_MODEL_")]["model_name"] == "FloatSliderModel"
               for c in box["children"][:-1])
    assert sorted(s["description"] for s in sliders) == ["q1", "q2", "q3"]
    for s in sliders:
        assert abs(s["min"] + math.pi) < 1e-12 and abs(s["max"] - math.pi) < 1e-12
    values = {s["description"]: s["value"] for s in sliders}
    assert values == pytest.approx({"q1": 0.1, "q2": -0.5, "q3": 0.3}, abs=1e-12)
    # the slider cell shows the widget once (no echo of the returned panel)
    views = [o for o in _cell(executed, 3).outputs
             if "application/vnd.jupyter.widget-view+json" in o.get("data", {})]
    assert len(views) == 1 and len(_cell(executed, 3).outputs) == 1
    assert state[first]["model_name"] == "OutputModel"
    shown = state[first]["state"]["outputs"]  # after the move: the new render, the printout
    marked = [o for o in shown if RENDER_MARKER in o.get("metadata", {})]
    assert len(marked) == 1 and marked[0]["metadata"][RENDER_MARKER]["kind"] == "slider"
    with _image(marked[0], "image/png") as im:
        assert im.size == (W, H)
        md5 = hashlib.md5(np.asarray(im.convert("RGB")).tobytes()).hexdigest()
    moved = _json_line(_cell(executed, 4))
    assert moved["q"] == pytest.approx([0.1, -0.5, 0.3], abs=1e-12)
    assert md5 == moved["md5"]
    text = "".join(o.get("text", "") for o in shown if o["output_type"] == "stream")
    assert text == "형상 [0.1, -0.5, 0.3]\n"


def test_show_animation_displays_a_looping_gif_with_one_frame_per_row(executed):
    """Oracle: PIL's GIF reader (frame count, size, loop=0: forever, frame duration 1/fps)."""
    outputs = _cell(executed, 5).outputs
    assert len(outputs) == 1
    out = outputs[0]
    assert out.metadata[RENDER_MARKER] == {"render": "gimbal_zxz", "kind": "animation"}
    assert out.metadata["image/gif"] == {"width": W, "height": H}
    with _image(out, "image/gif") as im:
        assert im.format == "GIF" and im.size == (W, H)
        assert im.n_frames == 5 and im.info.get("loop") == 0
        assert im.info.get("duration") == 100
        frames = []
        for k in range(im.n_frames):
            im.seek(k)
            frames.append(np.asarray(im.convert("RGB")))
    assert not np.array_equal(frames[0], frames[-1])  # the gimbal moves


def test_find_renders_counts_cells_and_widget_outputs(executed):
    """Oracle: the cells above: one image, one animation, and the sliders' Outputs (the first
    panel's after its move, the second's after its move: the render then the error, the
    first's error at its first drawing, with its render)."""
    kinds = sorted(o["metadata"][RENDER_MARKER]["kind"] for o in find_renders(executed))
    assert kinds == ["animation", "image", "slider", "slider", "slider"]


def test_the_returned_image_is_not_echoed_but_a_slice_is_shown_as_an_array(executed):
    """Oracle: IPython's display protocol in the kernel (a cell's last expression is displayed
    through ``_ipython_display_``) and numpy's repr: the image show_render returned, already
    shown, displays nothing; a slice of it is a plain array, shown as numpy prints it (the
    light background's white sky, 255)."""
    assert _cell(executed, 7).outputs == []
    outputs = _cell(executed, 8).outputs
    assert len(outputs) == 1 and "image/png" not in outputs[0].get("data", {})
    expected = repr(np.full((1, 2, 3), 255, dtype=np.uint8))
    assert outputs[0]["data"]["text/plain"] == expected


def test_an_error_of_the_first_drawing_is_raised_and_a_later_one_shown(executed):
    """Oracle: the kernel's outputs and the ipywidgets state nbclient recorded: on_change
    failing at the first drawing raises in the cell (caught there); failing after a slider
    moved, the error is shown in that panel's Output (an error output naming it), after the
    new render, and the slider holds the new value."""
    got = _json_line(_cell(executed, 9))
    text = "".join(o.get("text", "") for o in _cell(executed, 9).outputs
                   if o.output_type == "stream")
    assert json.loads(text.splitlines()[0]) == {"raised": True}
    assert got["moved"] == pytest.approx([0.0, -0.3, 0.0], abs=1e-12)
    shown = _widget_state(executed)[got["output"]]["state"]["outputs"]
    assert [o["output_type"] for o in shown] == ["display_data", "error"]
    assert shown[1]["ename"] == "ValueError" and shown[1]["evalue"] == "q2 < 0"


def test_figures_show_inline_without_a_missing_glyph(executed):
    """Oracle: the inline backend displays the figure as a PNG; matplotlib complains on stderr
    when a glyph is missing ("Glyph … missing from font(s)" for text, "does not have a glyph"
    for mathtext: the log axis's 10⁻⁹, the mixed Korean/math label): no such complaint."""
    outputs = _cell(executed, 6).outputs
    assert any("image/png" in o.get("data", {}) for o in outputs)
    errs = "".join(o.get("text", "") for c in executed.cells for o in c.outputs
                   if o.output_type == "stream" and o.name == "stderr")
    for complaint in ("Glyph", "missing from", "does not have a glyph", "findfont"):
        assert complaint not in errs, errs


def test_import_is_light():
    """Oracle: sys.modules of a fresh interpreter after `import lab.notebook`."""
    code = ("import sys, lab.notebook\n"
            "heavy = [m for m in ('mujoco', 'matplotlib', 'PIL', 'IPython', 'ipywidgets') "
            "if m in sys.modules]\nprint(heavy)")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60, cwd=Path(__file__).parent)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


@pytest.mark.parametrize(("call", "message"), [
    (lambda: show_render("no_such_model"), r"model: expected MJCF text.*got 'no_such_model'"),
    (lambda: show_render(42), r"model: expected .* got int"),
    (lambda: show_render("rrr", [0.1, 0.2]), r"q: expected 3 finite numbers .* got shape \(2,\)"),
    (lambda: show_render("rrr", [0.1, np.nan, 0.2]), r"q: .*not finite"),
    (lambda: show_render("rrr", width=0), r"width: expected a whole number .* got 0"),
    (lambda: show_render("rrr", height=2.5), r"height: expected .* got 2.5"),
    (lambda: show_render("rrr", background="grey"),
     r"background: expected one of 'dark', 'light'; got 'grey'"),
    (lambda: show_render("rrr", labels="yes"), r"labels: expected True or False; got 'yes'"),
    (lambda: render_slider("rrr", joints=["q9"]), r"joints: no hinge or slide joint named 'q9'"),
    (lambda: render_slider("rrr", joints="q1"), r"joints: expected a non-empty list"),
    (lambda: render_slider("rrr", joints=[]), r"joints: expected a non-empty list .* got \[\]"),
    (lambda: render_slider("rrr", q0=[0, 0]), r"q0: expected 3 finite numbers"),
    (lambda: render_slider("rrr", q0=[4.0, 0, 0]), r"q0: joint 'q1' starts at 4, outside"),
    (lambda: render_slider("rrr", on_change=3), r"on_change: expected a function"),
    (lambda: show_animation("rrr", np.zeros((4, 2))),
     r"qs: expected shape \(n, 3\) .* got shape \(4, 2\)"),
    (lambda: show_animation("rrr", np.zeros(3)), r"qs: expected shape \(n, 3\)"),
    (lambda: show_animation("rrr", np.zeros((2, 3)), fps=0), r"fps: expected .* got 0"),
])
def test_bad_arguments_are_value_errors_naming_the_argument(call, message):
    """Checked before anything is rendered or displayed."""
    with pytest.raises(ValueError, match=message):
        call()


def test_a_limited_slide_gets_its_range_and_an_unlimited_hinge_pi():
    """Oracle: the SCARA model's jnt_range (q3 is a limited slide) and [-π, π] for q4."""
    from lab.notebook import _joint_ids, _sim, _slider_range

    sim = _sim("scara")
    ids = _joint_ids(sim, ["q3", "q4"])
    m = sim.model
    assert _slider_range(sim, ids[0]) == tuple(float(v) for v in m.jnt_range[ids[0]])
    assert _slider_range(sim, ids[1]) == (-math.pi, math.pi)


def test_notebook_is_a_lazy_submodule_of_lab():
    """Oracle: sys.modules of a fresh interpreter (this one imported lab.notebook already):
    ``import lab`` leaves it out, ``lab.notebook`` imports it, the same module object."""
    code = ("import importlib, sys, lab\n"
            "before = 'lab.notebook' in sys.modules\n"
            "module = lab.notebook\n"
            "print(before, module is importlib.import_module('lab.notebook'), "
            "'notebook' in dir(lab))")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=60, cwd=Path(__file__).parent)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.split() == ["False", "True", "True"]


SLIDE_AND_HINGE = """<mujoco><compiler angle="radian"/><worldbody>
  <body><joint name="free_slide" type="slide" axis="1 0 0"/><geom size="0.05"/>
    <body><joint name="held_hinge" axis="0 0 1" range="-0.4 1.1" limited="true"/>
      <geom size="0.05"/></body></body></worldbody></mujoco>"""


def test_an_unlimited_slide_spans_prismatic_span_and_a_limited_hinge_its_range():
    """Oracle: render_slider's documented ranges: an unlimited slide [0, PRISMATIC_SPAN] m
    (lab.robots), a limited joint its jnt_range from the MJCF (-0.4, 1.1), whatever its type."""
    from lab.notebook import _joint_ids, _sim, _slider_range
    from lab.robots import PRISMATIC_SPAN

    sim = _sim(SLIDE_AND_HINGE)
    slide, hinge = _joint_ids(sim, None)
    assert _slider_range(sim, slide) == (0.0, PRISMATIC_SPAN) and PRISMATIC_SPAN > 0
    assert _slider_range(sim, hinge) == pytest.approx((-0.4, 1.1), abs=1e-12)


def test_without_ipywidgets_the_slider_is_one_picture_and_one_korean_line(monkeypatch,
                                                                           capsys):
    """Oracle: a Python where ``import ipywidgets`` fails (sys.modules entry None, as Python
    documents), IPython's display (recorded), lab.locale's Korean text and lab.render at the
    slider's fixed camera (covering_camera over the sliders' ranges): render_slider prints
    that one line, displays that one marked PNG (its size in the metadata) at q0, calls
    on_change(q0) and returns None; with ipywidgets it would show widgets (not recorded here:
    the sliders test above)."""
    import IPython.display

    from lab.locale import catalog
    from lab.notebook import _sim
    from lab.render import covering_camera, render

    shown, called = [], []
    monkeypatch.setitem(sys.modules, "ipywidgets", None)
    monkeypatch.setattr(IPython.display, "display",
                        lambda obj, **kw: shown.append((obj, kw)))
    q0 = [0.1, 0.2, 0.3]
    assert render_slider("rrr", q0=q0, width=W, height=H, on_change=called.append) is None
    printed = capsys.readouterr().out.splitlines()
    assert printed == [catalog("ko")["notebook.no_widgets"]]
    assert len(shown) == 1
    bundle, kw = shown[0]
    assert kw["metadata"][RENDER_MARKER] == {"render": "rrr", "kind": "image"}
    assert kw["metadata"]["image/png"] == {"width": W, "height": H}
    with Image.open(io.BytesIO(bundle["image/png"])) as im:
        pixels = np.asarray(im.convert("RGB"))
    sim = _sim("rrr")
    corners = [q0] + [[q1, 0.2, 0.3] for q1 in (-math.pi, 0.0, math.pi)] + [
        [0.1, q2, 0.3] for q2 in (-math.pi, 0.0, math.pi)] + [
        [0.1, 0.2, q3] for q3 in (-math.pi, 0.0, math.pi)]
    expected = render(sim, q0, width=W, height=H, labels=True, background="light",
                      camera=covering_camera(sim, np.array(corners)))
    assert np.array_equal(pixels, expected)
    assert len(called) == 1 and np.array_equal(called[0], q0)


def test_the_model_may_be_text_path_name_mjmodel_or_sim():
    """Oracle: lab.sim.Sim of the same file gives the same model name and nq."""
    from lab import robots
    from lab.notebook import _sim
    from lab.sim import Sim

    path = robots.model_file("rrr")
    for model in (path, str(path), path.read_text(), "rrr", "rrr.xml", Sim(path),
                  Sim(path).model):
        sim = _sim(model)
        assert sim.name == "rrr" and sim.nq == 3



def test_a_camera_dict_keeps_its_angles_and_the_view_stays_fixed():
    """Oracle: lab.render.covering_camera (every configuration in view, tested in
    test_render): a dict's azimuth/elevation are kept, the rest computed once for all rows."""
    from lab.notebook import _sim, _steady_camera

    sim = _sim("rrr")
    qs = np.array([[0.0, 0.0, 0.0], [1.5, -0.5, 1.0]])
    cam = _steady_camera(sim, qs, {"azimuth": 90.0, "elevation": -10.0})
    assert (cam.azimuth, cam.elevation) == (90.0, -10.0)
    from lab.render import covering_camera

    ref = covering_camera(sim, qs, azimuth=90.0, elevation=-10.0)  # the box fit at those angles
    assert cam.distance == pytest.approx(ref.distance, abs=1e-12)
    np.testing.assert_allclose(cam.lookat, ref.lookat, atol=1e-12)
    with pytest.raises(ValueError, match="camera: expected a dict with keys among"):
        _steady_camera(sim, qs, {"zoom": 2})


def test_without_offscreen_opengl_the_notebook_goes_on_and_says_why(tmp_path):
    """Oracle: a kernel where no backend works (MUJOCO_GL=osmesa on a machine without OSMesa,
    as :func:`lab.render.available_backend` reports: asserted first, so the test cannot pass
    vacuously). The three functions print the Korean notice once with the reason, display no
    render, raise nothing, and the slider still calls on_change."""
    from lab.locale import catalog

    probe = new_notebook(cells=[new_code_cell(
        "from lab.render import available_backend\n"
        "try:\n    available_backend()\n    print('WORKS')\n"
        "except RuntimeError as exc:\n    print('NO GL')")])
    probed = run_notebook(probe, tmp_path, {"MUJOCO_GL": "osmesa"})
    if "WORKS" in probed.cells[0].outputs[0]["text"]:
        pytest.skip("OSMesa works on this machine: no backend-less kernel to test here")
    nb = new_notebook(cells=[new_code_cell(
        "from lab.notebook import render_slider, show_animation, show_render\n"
        f"print(show_render('rrr', width={W}, height={H}))\n"
        f"show_animation('rrr', [[0, 0, 0], [0.1, 0.2, 0.3]], width={W}, height={H})\n"
        f"render_slider('rrr', width={W}, height={H}, on_change=lambda q: print('q', q))")])
    nb = run_notebook(nb, tmp_path, {"MUJOCO_GL": "osmesa"})
    assert not find_renders(nb)
    text = "".join(o.get("text", "") for o in nb.cells[0].outputs)
    widget = "".join(o.get("text", "") for m in nb.metadata["widgets"][
        "application/vnd.jupyter.widget-state+json"]["state"].values()
        for o in m["state"].get("outputs", []) or [])
    notice = catalog("ko")["notebook.no_gl"].split("{reason}")[0]
    assert (text + widget).count(notice) == 1  # once per reason, not per picture
    assert "None" in text and "MUJOCO_GL=osmesa" in text + widget
    assert "q [0. 0. 0.]" in widget or "q [0. 0. 0.]" in text
