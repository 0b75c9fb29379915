"""Whether a submission holds any attempt at its assignment: the gradebook's ``not attempted``.

A submission is *not attempted* when it scored nothing and none of the functions its exercises'
checks call (:func:`lab.grading.grader.exercise_functions`, of the checks the run used: an
instructor's own checks folder or hidden checks included) is defined with a body of its own:
each is absent, or its body is only a docstring, ``pass``, ``...`` or ``raise
NotImplementedError(…)`` (the released starter's stub). An empty notebook, the untouched
release and a file of unrelated code are not attempted; a wrong answer is an attempt.
"""

from __future__ import annotations

import ast

__all__ = ["attempted_functions", "not_attempted"]


def _trivial(statement: ast.stmt) -> bool:
    if isinstance(statement, ast.Pass):
        return True
    if isinstance(statement, ast.Expr) and isinstance(statement.value, ast.Constant):
        return isinstance(statement.value.value, str) or statement.value.value is Ellipsis
    if isinstance(statement, ast.Raise) and statement.exc is not None:
        exc = statement.exc.func if isinstance(statement.exc, ast.Call) else statement.exc
        return isinstance(exc, ast.Name) and exc.id == "NotImplementedError"
    return False


def attempted_functions(source: str, names) -> set[str]:
    """The functions of ``names`` that ``source`` defines at its top level with a body of its
    own (not a stub). A source that does not parse: every name it mentions in a ``def``
    counts (the student wrote something)."""
    names = set(names)
    try:
        tree = ast.parse(source or "")
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        return {n for n in names if f"def {n}" in (source or "")}
    return {node.name for node in tree.body
            if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and node.name in names
            and not all(_trivial(s) for s in node.body)}


def not_attempted(result) -> bool:
    """Whether ``result`` (a :class:`lab.grading.grader.GradeResult`) is of a submission with no
    attempt at the exercises it was graded on (see the module doc). A result that could not be
    graded, or that scored anything, is never "not attempted"."""
    if result.error or not result.checks or result.score > 0:
        return False
    if getattr(result, "broken", ()):  # cells that do not parse: the student wrote something
        return False
    names = getattr(result, "functions", None)
    if names is None:  # a result made without the run's checks: the lab's own checks
        from lab.grading.grader import CHECKS_DIR, exercise_functions

        table = exercise_functions(CHECKS_DIR)
        names = {f for n in {c.exercise for c in result.checks} for f in table.get(n, ())}
    if not names:
        return False
    return not attempted_functions(getattr(result, "source", ""), names)
