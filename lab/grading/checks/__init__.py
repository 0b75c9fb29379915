"""The exercise checks: one pytest module per exercise, run by :mod:`lab.grading.plugin`.

Each module sets ``pytestmark = pytest.mark.exercise(n)``; each check is a test function with
``@pytest.mark.points(p)`` (some also ``@pytest.mark.hidden``) that calls the student's function
through the ``student`` fixture and records its cases with the ``cases`` fixture: values with
``func=`` and the answer as ``key`` (a right answer counts only where the function also gets
another answer right, so constants earn nothing), predicates with ``cases.classify`` (Youden's
J); see :mod:`lab.grading.plugin`. Expected values come from
:mod:`lab.grading.checks.answers` (MuJoCo and mathematics); a failed case is named by
:func:`lab.grading.diagnose.diagnose`.
"""
