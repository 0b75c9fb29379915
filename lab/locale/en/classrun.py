"""lab.grading.classrun, gradebook, feedback, class_report: a class run's progress, gradebook,
per-student feedback and class report, in English (``--lang en``)."""

MESSAGES = {
    # -- progress and interruption
    "classrun.line": "[{k}/{total}] {name}  {score}  {status}  {seconds} s",
    "classrun.resumed": "Resuming: {done} students are in the gradebook already, {left} left.",
    "classrun.interrupted": "Interrupted: the results of {done} of {total} students are in {csv}. "
                            "Run the same command with --resume to grade the rest.",
    "classrun.interrupted_nocsv": "Interrupted: {done} of {total} students graded, no gradebook "
                                  "written (with --csv each result is saved as it finishes).",
    "classrun.interrupted_early": "Interrupted (Ctrl-C).",
    "classrun.no_csv_to_resume": "--resume needs the gradebook to complete: give --csv PATH",
    # -- the gradebook
    "classrun.missing_reason": "no submission: the folder {folder} holds no .ipynb or .py file",
    "classrun.incomplete_row": "in progress: {done} of {total} students graded (if it stopped, "
                               "--resume grades the rest)",
    "classrun.status.full marks": "full marks",
    "classrun.status.partial": "partial",
    "classrun.status.not attempted": "not attempted",
    "classrun.status.error": "error",
    "classrun.status.missing": "missing",
    "classrun.class_missing": ", {count} missing",
    "classrun.class_not_attempted": ", {count} not attempted",
    # -- an empty notebook's one-line report
    "classrun.not_attempted": "{name}: none of the functions is written yet ({functions}), "
                              "score 0/{top}. Write them, then grade again.",
    # -- per-student feedback (HTML)
    "classrun.feedback_title": "{name}: grading feedback",
    "classrun.feedback_score": "Score: {score}/{top}",
    "classrun.feedback_exercise": "Exercise {n}: {got}/{top}",
    "classrun.feedback_check": "Check",
    "classrun.feedback_points": "Points",
    "classrun.feedback_details": "Details",
    "classrun.feedback_passed": "passed",
    "classrun.feedback_missing": "No submission: nothing was graded.",
    # -- the class report (HTML)
    "classrun.report_title": "Class grading report: exercise {exercises}",
    "classrun.report_summary": "{count} students, {graded} submissions graded, mean "
                               "{mean}/{top}, median {median}",
    "classrun.report_distribution": "Score distribution",
    "classrun.report_axis_score": "score (out of {top})",
    "classrun.report_axis_students": "students",
    "classrun.report_checks": "Pass rate of each check",
    "classrun.report_check": "check",
    "classrun.report_passed": "passed",
    "classrun.report_rate": "pass rate",
    "classrun.report_mistakes": "The class's mistakes (counted from the grader's diagnoses)",
    "classrun.report_mistake": "{func}: {count} of {total} — {mistake}",
    "classrun.report_no_mistakes": "No mistake was diagnosed.",
    "classrun.report_statuses": "Students by status",
}
