"""lab.notebook: what a notebook prints instead of a MuJoCo picture it cannot draw, or of the
sliders it cannot show."""

MESSAGES = {
    "notebook.no_gl": (
        "[MuJoCo 그림 생략] 이 컴퓨터에서는 화면 없이(offscreen) 그림을 그릴 수 없어 MuJoCo 그림을 "
        "건너뜁니다. 계산과 점검은 그대로 진행됩니다. 그림을 보려면 EGL 또는 OSMesa가 필요합니다. "
        "원인: {reason}"
    ),
    "notebook.no_widgets": (
        "[슬라이더 생략] ipywidgets가 설치되어 있지 않아 슬라이더 대신 처음 형상 q0의 그림 한 장을 "
        "보여 줍니다. 슬라이더를 쓰려면 ipywidgets를 설치하세요(pip install ipywidgets)."
    ),
}
