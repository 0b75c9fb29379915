"""English: the grader's report (lab.grading.report, plugin, grader, source, gradescope)."""

MESSAGES = {
    # -- lab.grading.report: the report of a submission, results.json, the gradebook
    "report.empty_array": "(empty array of shape {shape})",
    "report.array_span": ", values from {low} to {high}",
    "report.array": "(array of shape {shape}{span})",
    "report.dropped_more": "  (and {count} more)",
    "report.dropped_head": "Not run by the grader (only imports, definitions and constants are "
                           "kept):",
    "report.excluded_head": "Imports left out of the grading (the grading runs with the "
                            "standard library and numpy only; imports for the self-checks are "
                            "not part of the grading):",
    "report.functions_more": " and {count} more",
    "report.broken_file": "The file does not parse as Python, so nothing in it is graded: "
                          "{error}",
    "report.unit_file": "the file",
    "report.unit_cell": "this cell",
    "report.broken_one": "A cell does not parse as Python. The grader skips such a cell whole, "
                         "so nothing in it is graded (cells are numbered from the top of the "
                         "notebook, markdown cells included):",
    "report.broken_many": "{count} cells do not parse as Python. The grader skips such a cell "
                          "whole, so nothing in it is graded (cells are numbered from the top "
                          "of the notebook, markdown cells included):",
    "report.broken_cell": "  {where}, the one that starts {first}: {error}",
    "report.broken_missing": "    so the submission has no {functions}: fix {unit} first",
    "report.cause": "{name}() is in {where}, which does not parse (see the top of this "
                    "feedback).",
    "report.graded": "Graded: {selection}",
    "report.not_finished": "Grading did not finish: {error}",
    "report.grading": "Grading {name}",
    "report.hidden": " (hidden)",
    "report.exercise": "Exercise {n}  ({got}/{top})",
    "report.hidden_note": "(a hidden check: its details are shown once the grades are "
                          "published)",
    "report.total": "Total: {score}/{top}",
    "report.full_marks": "  — full marks",
    "report.sandbox": "Sandbox: {summary}",
    "report.not_isolated": "WARNING: this run is not isolated, so it is a self-check, not an "
                           "official grade (details: grade --check-isolation).",
    "report.graded_file": "Graded file: {name}",
    "report.score": "Score: {score}/{top}",
    "report.test_name": "Exercise {n}: {name}",
    "report.passed": "Passed.",
    "report.status_error": "error",
    "report.status_full": "full marks",
    "report.status_partial": "partial",
    "report.note_broken_one": "{where} does not parse",
    "report.note_broken_many": "{where} do not parse",
    "report.note_dropped": "{count} statement(s) dropped",
    "report.class_head": "Graded {count} submission(s) in {seconds} s ({jobs} job(s))",
    "report.class_points": ": mean {mean}/{top}, median {median}, {full} with full marks",
    "report.class_errors": ", {count} could not be graded",
    "report.note_flagged": "another exercise's file (see the flag column)",
    "report.class_flagged": ", {count} flagged as another exercise's file",
    "report.class_similar": ", {count} flagged as similar to another's code (the similarity "
                            "column; --similarity-report shows the pairs)",
    "report.similarity_unavailable": "Similarity not checked: it needs the Python package "
                                     "copydetect (pip install 'kinematics-lab[instructor]').",
    # -- lab.grading.plugin: a check's feedback
    "report.input": "Input:",
    "report.expected": "Expected:",
    "report.received": "Received:",
    "report.frame": "First frame that differs: {frame}",
    "report.mistake": "Likely mistake: {mistake}",
    "report.all_passed": "All {total} cases passed.",
    "report.some_passed": "{passed} of {total} cases passed. The first that failed (case "
                          "{index}):",
    "report.more_failed_one": "({count} more case failed.)",
    "report.more_failed_many": "({count} more cases failed.)",
    "report.uncredited_one": "{count} passed case of {func}() earns nothing: {func}() got no "
                             "case with another answer right, so this case would pass with a "
                             "function that returns a constant (a right answer counts where "
                             "the function also tells inputs with other answers apart).",
    "report.uncredited_many": "{count} passed cases of {func}() earn nothing: {func}() got no "
                              "case with another answer right, so these cases would pass with "
                              "a function that returns a constant (a right answer counts where "
                              "the function also tells inputs with other answers apart).",
    "report.youden": "{func}(): right on {tp} of {p} {yes} and {tn} of {n} {no}; a predicate "
                     "earns TPR + TNR − 1 = {tp}/{p} + {tn}/{n} − 1 = {j} of its cases (at "
                     "least 0), so that answering one class only earns nothing.",
    "report.class_true": "cases whose answer is True",
    "report.class_false": "cases whose answer is False",
    "report.could_not_start": "The check could not start: {error}",
    "report.could_not_finish": "The check could not finish: {error}",
    "report.not_run": "Not run: grading stopped before this check.",
    "report.code_failed": "your code failed ({kind})",
    "report.missing": "the submission defines no function {func}()",
    "report.sandbox_timeout": "{func}() did not finish within {seconds} s (an endless loop?); it "
                              "was stopped and is not run again",
    "report.sandbox_disk": "{func}() wrote more than {mb} MB of files; it was stopped and is "
                           "not run again",
    "report.sandbox_died": "the worker process running {func}() died ({status}); the function "
                           "is not run again",
    "report.sandbox_unreadable": "the worker's reply to {func}() was not readable ({why}); the "
                                 "function is not run again",
    "report.import_timeout": "importing the submission did not finish within {seconds} s (an "
                             "endless loop at the top level?)",
    "report.import_disk": "importing the submission wrote more than {mb} MB of files",
    "report.import_died": "the worker ended while importing the submission ({status})",
    "report.import_again": "the submission could not be imported again after a failed call: "
                           "{inner}",
    "report.import_failed": "importing the submission failed: {inner}",
    "report.too_many_numbers": "the function returned more than {count} numbers",
    "report.returned": "the function returned {what}",
    "report.not_numbers": "the result cannot be read as an array of numbers ({why})",
    "report.result_deep": "the result is nested too deeply",
    "report.number_too_large": "a number too large for a float",
    "report.sys_exit": "SystemExit: {value} (the code called sys.exit)",
    "report.memory": "MemoryError (a submission may use at most {gb} GB of memory)",
    "report.not_in_grading": "{name} is not available when grading: the grader runs your "
                             "functions with the standard library and numpy only (imports for "
                             "the self-checks are left out), so a graded function cannot use "
                             "{name}.",
    # -- lab.grading.grader: which exercises, and why a run failed
    "report.grading_failed": "the grading failed",
    "report.not_graded": "Not graded: {error}",
    "report.exercise_one": "exercise {numbers}",
    "report.exercise_many": "exercises {numbers}",
    "report.select_all_asked": "every exercise, as asked",
    "report.select_asked": "{exercises}, as asked (--exercise)",
    "report.select_recorded": "{exercises}, as the notebook records in its metadata "
                              "(kinematics_lab.exercise)",
    "report.select_complete_one": "{exercises}: {note}the submission defines every function "
                                  "of it",
    "report.select_complete_many": "{exercises}: {note}the submission defines every function "
                                   "of each",
    "report.select_some_one": "{exercises}: {note}the submission defines some of its functions",
    "report.select_some_many": "{exercises}: {note}the submission defines some of their "
                               "functions",
    "report.select_none": "every exercise: {note}the submission defines none of the exercises' "
                          "functions",
    "report.recorded_no_check": "{name} records {exercises} in its metadata "
                                "(kinematics_lab.exercise), and there is no check for it; grade "
                                "it with --exercise N",
    "report.flag_recorded": "This file is recorded for {recorded} (kinematics_lab.exercise in "
                            "its metadata): graded as {assignment}, the assignment",
    "report.flag_defines": "This file defines the functions of {exercises} ({functions}): "
                           "graded as {assignment}, the assignment",
    "report.run_exit": "the check run ended with exit code {code}",
    "report.run_no_results": "the check run left no results",
    "report.run_unreadable": "the check run left unreadable results ({error})",
    "report.run_malformed": "the check run left malformed results ({error})",
    "report.no_check_one": " ({exercises} has no check)",
    "report.no_check_many": " ({exercises} have no check)",
    "report.run_timeout": "the checks did not finish within {seconds} s",
    "report.grader_failed": "the grader failed on this file: {error}",
    # -- lab.grading.source: what of a submission is run, and why a file cannot be read
    "report.source.cell": "cell {cell}",
    "report.source.cell_line": "cell {cell}, line {line}",
    "report.source.line": "line {line}",
    "report.source.the_file": "the file",
    "report.source.dropped": "{where}: {text}",
    "report.source.dropped_why": "{where}: {text} ({why})",
    "report.source.why_statement": "a top-level statement",
    "report.source.why_main": 'an if __name__ == "__main__" block',
    "report.source.why_shell": "a shell command",
    "report.source.why_magic": "a magic",
    "report.source.why_help": "a help request",
    "report.source.why_cell_magic_cell": "a cell magic; cell skipped",
    "report.source.why_cell_magic_file": "a cell magic; file skipped",
    "report.source.why_cell_magic_kept": "a cell magic; its body is kept",
    "report.source.why_depth": "nested more than {limit} levels deep, the grader's limit",
    "report.source.why_deep": "nested too deeply for the grader",
    "report.source.why_long_number": "a number too long for the grader to write out",
    "report.source.skipped_cell": "{where}: {reason} (cell skipped)",
    "report.source.skipped_file": "{reason} (file skipped)",
    "report.source.syntax_at": "{kind}: {msg} at line {line}",
    "report.source.syntax": "{kind}: {msg}",
    "report.source.parser_deep": "nested too deeply for Python's parser",
    "report.source.cannot_parse": "cannot be parsed: {detail}",
    "report.source.parse_timeout": "{name} took more than {seconds} s to parse; the grader "
                                   "gives up on it",
    "report.source.status_signal": "signal {signal}",
    "report.source.status_exit": "exit status {code}",
    "report.source.parse_limits": "{name} could not be parsed within the grader's limits ({mb} "
                                  "MB, {seconds} s; the parser ended with {status})",
    "report.source.too_large_to_parse": "{name} is too large or nested too deeply for the "
                                        "grader to parse",
    "report.source.too_much_code": "{name} holds {chars} characters of code; the grader parses "
                                   "at most {limit}",
    "report.source.cannot_be_graded": "{name} cannot be graded: {reason}",
    "report.source.link": "the submission {path} is a symbolic link; the grader reads only the "
                          "file itself, not a link",
    "report.source.no_such": "no such submission: {path}",
    "report.source.cannot_read": "cannot read the submission {path}: {why}",
    "report.source.not_a_file": "the submission is not a file: {path}",
    "report.source.no_suffix": "no suffix",
    "report.source.bad_suffix": "cannot grade {name}: a submission is a .ipynb notebook or a "
                                ".py file, not {suffix}",
    "report.source.clear_outputs": " (clear the notebook's outputs and save it again)",
    "report.source.too_large": "{name} is {size} bytes; the grader reads submissions of at "
                               "most {limit} bytes (4 MB){hint}",
    "report.source.not_utf8": "{name} is not UTF-8 text: {detail}",
    "report.source.json_deep": "{name} is not a notebook the grader can read: its JSON is "
                               "nested too deeply",
    "report.source.json_memory": "{name} is not a notebook the grader can read: its JSON needs "
                                 "too much memory",
    "report.source.invalid_json": "{name} is not a notebook (invalid JSON: {detail})",
    "report.source.no_cells": "{name} is not an nbformat 4 notebook (no list of cells)",
    "report.source.no_exercise_record": 'its metadata "{metadata}" records no exercise number '
                                        '(expected {{"exercise": N}})',
    # -- lab.grading.gradescope: run_autograder's own messages
    "report.gs.no_file": "No notebook (.ipynb) or Python file (.py) was found in your "
                         "submission.",
    "report.gs.refused": "This submission was not graded: the autograder could not verify that "
                         "your code runs isolated from the grader, so it gives no score rather "
                         "than one that cannot be trusted. Please tell the course staff; your "
                         "submission is kept and can be regraded.",
    "report.gs.failed": "The autograder could not grade {name}:",
    "report.gs.crashed": "The autograder failed before it could grade this submission; tell "
                         "the course staff.",
}
