"""lab.notebook: what a notebook prints instead of a MuJoCo picture it cannot draw."""

MESSAGES = {
    "notebook.no_gl": (
        "[MuJoCo picture left out] This machine cannot render offscreen, so the MuJoCo picture "
        "is skipped; the computations and checks go on. Pictures need EGL or OSMesa. "
        "Reason: {reason}"
    ),
}
