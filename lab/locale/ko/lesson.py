"""lab.lesson: what the lecture notebooks' summary checks print (Korean)."""

MESSAGES = {
    "lesson.check_line": "최대 오차 {err}: {name}",
    "lesson.check_failed": "허용 오차 {tol}를 넘은 점검: {names}",
}
