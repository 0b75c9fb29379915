"""lab.notebook: what a notebook prints instead of a MuJoCo picture it cannot draw."""

MESSAGES = {
    "notebook.no_gl": (
        "[MuJoCo 그림 생략] 이 컴퓨터에서는 화면 없이(offscreen) 그림을 그릴 수 없어 MuJoCo 그림을 "
        "건너뜁니다. 계산과 점검은 그대로 진행됩니다. 그림을 보려면 EGL 또는 OSMesa가 필요합니다. "
        "원인: {reason}"
    ),
}
