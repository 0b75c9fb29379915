"""lab.notebook: what a notebook prints instead of a MuJoCo picture it cannot draw, or of the
sliders it cannot show."""

MESSAGES = {
    "notebook.no_gl": (
        "[MuJoCo picture left out] This machine cannot render offscreen, so the MuJoCo picture "
        "is skipped; the computations and checks go on. Pictures need EGL or OSMesa. "
        "Reason: {reason}"
    ),
    "notebook.no_widgets": (
        "[Slider left out] ipywidgets is not installed, so instead of the sliders this is one "
        "picture at the starting configuration q0. For the sliders, install ipywidgets "
        "(pip install ipywidgets)."
    ),
}
