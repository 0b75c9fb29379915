"""lab.notebook: setup(), show_render, render_slider and show_animation, run in a real kernel.

Oracles: MuJoCo's own renderer (lab.render.render at the same q and camera gives the very
pixels the notebook shows), PIL (the displayed bytes are a PNG / an animated GIF of the asked
size and frame count), the nbformat/ipywidgets protocol (the marker metadata, the sliders'
widget state: one FloatSlider per joint, the model's range or [-π, π]), numpy's own
get_printoptions, matplotlib's rcParams. Argument errors are checked by their messages.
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

from lab import notebook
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
    sliders = [m["state"] for m in state.values() if m["model_name"] == "FloatSliderModel"]
    assert sorted(s["description"] for s in sliders) == ["q1", "q2", "q3"]
    for s in sliders:
        assert abs(s["min"] + math.pi) < 1e-12 and abs(s["max"] - math.pi) < 1e-12
    values = {s["description"]: s["value"] for s in sliders}
    assert values == pytest.approx({"q1": 0.1, "q2": -0.5, "q3": 0.3}, abs=1e-12)
    # the slider cell shows the widget once (no echo of the returned panel)
    views = [o for o in _cell(executed, 3).outputs
             if "application/vnd.jupyter.widget-view+json" in o.get("data", {})]
    assert len(views) == 1 and len(_cell(executed, 3).outputs) == 1
    outputs = [m["state"]["outputs"] for m in state.values() if m["model_name"] == "OutputModel"]
    assert len(outputs) == 1
    shown = outputs[0]  # after the move: the new render, then the new printout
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
    kinds = sorted(o["metadata"][RENDER_MARKER]["kind"] for o in find_renders(executed))
    assert kinds == ["animation", "image", "slider"]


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


def test_rendered_is_an_array_not_echoed_but_a_slice_is():
    image = np.zeros((2, 2, 3), np.uint8).view(notebook.Rendered)
    image._shown = True
    assert isinstance(image, np.ndarray) and image[0]._shown is False


def test_notebook_is_a_lazy_submodule_of_lab():
    import lab

    assert "notebook" in dir(lab) and lab.notebook is notebook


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

    ref = covering_camera(sim, qs)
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
