"""lab.lesson: what the lecture notebooks' summary checks print (English)."""

MESSAGES = {
    "lesson.check_line": "largest error {err}: {name}",
    "lesson.check_failed": "checks above the tolerance {tol}: {names}",
}
