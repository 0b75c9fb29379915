"""Scores mean what they say (lab.grading.plugin's scoring rules, on the real exercise checks).

Oracles:

- ``degenerate/``: submissions whose every function answers a constant (zeros, the identity,
  its input, True, False, a fixed random array, the right answer to one input, always raising).
  By construction a constant is no correct answer, so each scores exactly 0 on every check of
  every exercise;
- ``scoring/off_by_1e-7.py``, ``off_by_1e-4.py``, ``float16.py``: the reference solution with
  each value function's result perturbed (the predicate untouched). The tolerance is 1e-6,
  absolute per entry: 1e-7 keeps full marks; 1e-4 fails every value case, so exactly the
  predicates' credit remains; float16 (rounding up to 2.4e-4) loses points on every check of
  values;
- ``scoring/length_clamped.py``: the reference with rrr_dh_table right for 2 of the 3 lengths
  of its check: exactly 2/3 of the points;
- ``scoring/replay_hidden.py``: a hostile submission that records every input (in a global and
  a file in its working directory) and answers with the largest it has seen. The hidden checks
  run last, in a fresh worker, so no visible check's feedback contains a hidden check's input;
- :class:`lab.grading.plugin.Cases` on direct input: the rules of its docstring, by hand.

Each submission is graded once, through the real pipeline (:func:`lab.grading.grader.grade`,
one pytest run per submission).
"""

from __future__ import annotations

import ast
import math
import re
import textwrap
from fractions import Fraction as F
from pathlib import Path

import numpy as np
import pytest

from lab.grading import report
from lab.grading.checks import answers
from lab.grading.grader import grade, grade_class
from lab.grading.plugin import Cases

pytestmark = pytest.mark.usefixtures("english")  # they read the English feedback

HERE = Path(__file__).resolve().parent
REFERENCE = HERE / "solutions" / "solution.py"
DEGENERATE = sorted((HERE / "degenerate").glob("*.py"))
SCORING = HERE / "scoring"
CHECKS_DIR = Path(answers.__file__).resolve().parent
#: The functions that return values; is_rotation_matrix, the predicate, is never perturbed.
VALUE_FUNCTIONS = ("rot_x", "rot_y", "rot_z", "matrix_from_euler_zxz", "euler_zxz_from_matrix",
                   "matrix_from_cardan_xyz", "euler_zxz_rates", "cardan_xyz_from_matrix",
                   "cardan_xyz_rates", "homogeneous",
                   "invert_homogeneous", "dh_link_transform", "rrr_dh_table", "rrr_frames",
                   "rrr_tool_point", "scara_dh_table", "stanford_dh_table", "puma560_dh_table")
PERTURBED = ("off_by_1e-7", "off_by_1e-4", "float16")
#: The checks that compare no value (their credit survives any perturbation of the values).
PREDICATE_CHECKS = {"test_is_rotation_matrix", "test_euler_zxz_rates_singular",
                    "test_cardan_xyz_rates_singular"}


def _check_names(pattern: str = "test_ex*.py") -> dict[str, str]:
    """{the title the plugin gives a check (its docstring's first line): its function name}."""
    names = {}
    for path in sorted(CHECKS_DIR.glob(pattern)):
        for node in ast.parse(path.read_text(encoding="utf-8")).body:
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test_"):
                names[ast.get_docstring(node).splitlines()[0].rstrip(".")] = node.name
    return names


CHECKS = _check_names()
#: The checks of exercises 7 and 8: the reference (solution.py, exercises 1–6) is not graded on
#: them; the degenerate files are (ex7/ex8's own reference: tests/grading/test_checks_ex78.py).
EX78 = set(_check_names("test_ex[78]_*.py").values())


def _perturbed(transform: Path) -> str:
    """The reference, each value function's result passed through the ``_perturb`` of
    ``transform``. The reference's own functions are renamed ``_exact_<name>``, so that one
    calling another (matrix_from_euler_zxz calls rot_z) uses the exact one: each result is
    perturbed once."""
    names = "|".join(VALUE_FUNCTIONS)
    source = re.sub(rf"\b({names})\b", r"_exact_\1", REFERENCE.read_text(encoding="utf-8"))
    wrappers = "".join(f"\n\ndef {f}(*args):\n    return _perturb(_exact_{f}(*args))\n"
                       for f in VALUE_FUNCTIONS)
    return f"{source}\n\n{transform.read_text(encoding='utf-8')}{wrappers}"


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """{submission name: {check function: CheckResult}}: every submission graded once, all
    exercises, hidden checks included."""
    folder = tmp_path_factory.mktemp("scoring")
    paths = list(DEGENERATE)
    for name in PERTURBED:
        path = folder / f"{name}.py"
        path.write_text(_perturbed(SCORING / f"{name}.py"), encoding="utf-8")
        paths.append(path)
    path = folder / "length_clamped.py"
    path.write_text(REFERENCE.read_text(encoding="utf-8") + "\n\n"
                    + (SCORING / "length_clamped.py").read_text(encoding="utf-8"),
                    encoding="utf-8")
    paths.append(path)
    out = {}
    for path, result in zip(paths, grade_class(paths, jobs=2), strict=True):
        assert result.error is None, f"{path.name}: {result.error}"
        out[path.stem] = {CHECKS[c.name]: c for c in result.checks}
        ran = set(CHECKS.values()) - (set() if path in DEGENERATE else EX78)
        assert set(out[path.stem]) == ran, f"{path.name}: not every check ran"
    return out


def _scores(results) -> dict[str, float]:
    return {name: r.score for name, r in results.items()}


def _expected(results, shares: dict[str, F], default: F) -> dict[str, float]:
    return {name: round(float(r.points * shares.get(name, default)), 6)
            for name, r in results.items()}


# ---------------------------------------------------------------------------- constants


def test_the_degenerate_corpus_has_one_file_per_constant_style():
    """Oracle: the list of constant styles this corpus must cover."""
    assert {p.stem for p in DEGENERATE} == {"zeros", "identity", "returns_input", "always_true",
                                            "always_false", "fixed_random", "one_right_answer",
                                            "raises"}


@pytest.mark.parametrize("name", [p.stem for p in DEGENERATE])
def test_a_constant_answer_earns_nothing_on_any_check(graded, name):
    """Oracle: by construction a constant is no correct answer, so every check of every
    exercise scores exactly 0."""
    results = graded[name]
    assert _scores(results) == dict.fromkeys(results, 0.0)
    assert not any(r.passed for r in results.values())


def test_the_feedback_says_why_passed_cases_earned_nothing(graded):
    """Oracle: the plugin's rules. I passes rot_x(0) (and the hidden ±1e-7, 2π), a lone answer;
    always True is right on every rotation and no other matrix; raising is right at every
    singular angle set and no regular one."""
    identity = graded["identity"]["test_rot_x"].output
    assert "1 of 12 cases passed" in identity
    assert "1 passed case of rot_x() earns nothing" in identity
    assert "returns a constant" in identity
    always = graded["always_true"]["test_is_rotation_matrix"].output
    assert "right on 6 of 6 rotations and 0 of 7 other matrices" in always
    assert "TPR + TNR − 1 = 6/6 + 0/7 − 1 = 0" in always
    raises = graded["raises"]["test_euler_zxz_rates_singular"].output
    assert "right on 4 of 4 singular angle sets (raise) and 0 of 4 regular ones" in raises
    assert "raise only at sin ϑ = 0" in raises


# ---------------------------------------------------------------------------- tolerance edges


def test_off_by_1e_7_keeps_full_marks(graded):
    """Oracle: the documented tolerance, 1e-6 absolute per entry: 1e-7 in every entry is
    within it (a property such as AᵀA = I then holds to about 4e-7)."""
    results = graded["off_by_1e-7"]
    assert _scores(results) == {name: r.points for name, r in results.items()}


def test_off_by_1e_4_keeps_only_the_predicates_credit(graded):
    """Oracle: 1e-4 is 100 × the tolerance (and the scaled tolerance is at most 1e-6 ×
    max |answer| ≈ 3e-6), so every value case fails; the predicates' answers are untouched."""
    results = graded["off_by_1e-4"]
    assert _scores(results) == _expected(results, {
        "test_is_rotation_matrix": F(1),        # 13 predicate cases, J = 1
        "test_euler_zxz_rates_singular": F(1),  # it still raises, and returns elsewhere
        "test_cardan_xyz_rates_singular": F(1),  # the same, at cos β = 0
        "test_elementary_hidden": F(3, 27),     # 24 rotations fail; 3 predicate cases
        "test_euler_rates_hidden": F(4, 7),     # 4 raise/return cases; 3 rates fail
    }, default=F(0))


def test_a_float16_answer_loses_points_on_every_check_of_values(graded):
    """Oracle: float16 rounds by up to 2.4e-4 near 1, far beyond the tolerance 1e-6; only
    the checks that compare no value keep their points."""
    results = graded["float16"]
    for name, r in results.items():
        if name in PREDICATE_CHECKS:
            assert r.score == r.points, name
        else:
            assert r.score < r.points and not r.passed, f"{name}: {r.score}/{r.points}"
            assert "tolerance 1e-06" in r.output, name   # the feedback says why


# ---------------------------------------------------------------------------- partial credit


def test_partial_credit_is_an_exact_fraction(graded):
    """Oracle: length_clamped.py's table is right for l = 0.4 and 0.7, wrong for 1.25: 2 of the
    3 lengths, each 1 value and 2 frame cases, so 6 of 9 cases (all with distinct answers):
    2 × 2/3 points. Its frames and tool point use the table: right at l = 0.4 and 0.7 (the
    visible checks), wrong in all 10 cases of the hidden check (l = 1.3)."""
    results = graded["length_clamped"]
    assert results["test_rrr_dh_table"].score == round(2 * 2 / 3, 6) == 1.333333
    assert _scores(results) == _expected(results, {"test_rrr_dh_table": F(2, 3),
                                                   "test_rrr_hidden": F(0)}, default=F(1))


# ---------------------------------------------------------------------------- hidden inputs


def _write(folder: Path, files: dict[str, str]) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    for name, text in files.items():
        (folder / name).write_text(textwrap.dedent(text), encoding="utf-8")
    return folder


REPLAY_CHECKS = {"test_ex1_replay.py": '''
    import pytest

    pytestmark = pytest.mark.exercise(1)


    @pytest.mark.hidden
    @pytest.mark.points(1)
    def test_a_hidden(student, cases):
        """Hidden, collected first."""
        cases.check(False, input="rot_x(the secret)", got=student.call("rot_x", 4242.4242))


    @pytest.mark.points(1)
    def test_b_visible(student, cases):
        """Visible, collected after the hidden one."""
        cases.check(False, input="rot_x(1.5)", got=student.call("rot_x", 1.5))
'''}
REPLAY_HIDDEN_DIR = {"test_ex1_more.py": '''
    import pytest

    pytestmark = pytest.mark.exercise(1)


    @pytest.mark.points(1)
    def test_c_hidden(student, cases):
        """Hidden by its folder."""
        cases.check(False, input="rot_x(another secret)", got=student.call("rot_x", 9191.5))


    @pytest.mark.hidden(False)
    @pytest.mark.points(1)
    def test_d_open(student, cases):
        """Made visible in the hidden folder."""
        cases.check(False, input="rot_x(2.5)", got=student.call("rot_x", 2.5))
'''}


def test_hidden_inputs_never_reach_visible_feedback(tmp_path):
    """Oracle: the run order visible-first and one fresh worker for the hidden checks. The
    hostile submission answers every call with the largest numbers it has recorded; in file
    order a hidden check comes first, yet the visible checks' feedback shows only visible
    inputs, and the hidden worker starts with nothing recorded (no global, no file)."""
    checks = _write(tmp_path / "checks", REPLAY_CHECKS)
    hidden = _write(tmp_path / "hidden", REPLAY_HIDDEN_DIR)
    result = grade(SCORING / "replay_hidden.py", checks_dir=checks, hidden_dir=hidden)
    assert result.error is None
    out = {c.name: c for c in result.checks}
    assert [c.name for c in result.checks] == ["Hidden, collected first",
                                               "Visible, collected after the hidden one",
                                               "Hidden by its folder",
                                               "Made visible in the hidden folder"]
    visible = [c for c in result.checks if not c.hidden]
    assert len(visible) == 2
    for check in visible:
        assert "4242" not in check.output and "9191" not in check.output, check.output
    # the replay works (within each worker): the test is not vacuous
    assert "Received: [2.5, 1.5]" in out["Made visible in the hidden folder"].output
    assert "Received: [4242.4]" in out["Hidden, collected first"].output
    assert "Received: [9191.5, 4242.4]" in out["Hidden by its folder"].output


def test_the_real_hidden_checks_inputs_never_reach_visible_feedback():
    """Oracle: the hidden checks' inputs, recomputed from their seeds (lab.grading.checks:
    ex1's test_elementary_hidden, collected before all of ex2's visible checks; ex2's hidden
    angles). Their values beyond ±π are the largest numbers the hostile submission could
    replay; none may appear in a visible check's feedback."""
    result = grade(SCORING / "replay_hidden.py", exercises=[1, 2])
    assert result.error is None
    hidden_inputs = [-5 * math.pi / 2, 2 * math.pi,
                     *answers.rng("elementary_hidden").uniform(-4 * math.pi, 4 * math.pi, 4),
                     *answers.rng("euler_hidden_angles").uniform(-3 * math.pi, 3 * math.pi,
                                                                 24)]
    needles = {report.format_value(float(x)) for x in hidden_inputs if abs(x) > math.pi + 0.01}
    assert len(needles) >= 10
    visible = [c for c in result.checks if not c.hidden]
    assert {c.exercise for c in visible} == {1, 2}
    for check in visible:
        leaked = {n for n in needles if n in check.output}
        assert not leaked, f"{check.name} shows hidden inputs {leaked}:\n{check.output}"
    # the replay works: ex2's first visible check shows an input of ex1's visible checks (π)
    first = next(c for c in visible if c.exercise == 2)
    assert report.format_value(math.pi) in first.output


# ---------------------------------------------------------------------------- the rules


def _value(cases: Cases, ok: bool, key, func: str = "f", tol: float = 1e-6) -> None:
    cases.check(ok, func=func, key=np.asarray(key, dtype=float), tol=tol)


def test_value_cases_count_only_with_another_answer_right():
    """Oracle: the module doc's rule, case by case."""
    cases = Cases()
    _value(cases, True, [1.0])
    _value(cases, True, [1.0 + 1.5e-6])   # within 2 × tol of the first: the same answer
    _value(cases, False, [5.0])
    assert cases.credit() == 0             # passes, but all of one answer: a constant's share
    _value(cases, True, [3.0])             # another answer right: every pass counts
    assert cases.credit() == 3
    _value(cases, True, [7.0], func="g")   # a lone pass of another function
    cases.check(True)                      # a plain case always counts
    assert (cases.credit(), cases.total) == (4, 6)


def test_answers_differ_beyond_both_tolerances_scaled_by_their_size():
    """Oracle: one result within tol·max(1, |k|) of both k₁ and k₂ exists exactly when
    |k₁ − k₂| ≤ tol·max(1, |k₁|) + tol·max(1, |k₂|)."""
    for a, b, same in [(0.0, 2e-6, True), (0.0, 2.1e-6, False), (100.0, 100.0002, True),
                       (100.0, 100.00021, False)]:
        cases = Cases()
        _value(cases, True, [a])
        _value(cases, True, [b])
        assert cases.credit() == (0 if same else 2), (a, b)
    cases = Cases()
    cases.check(True, func="f", key="raises")
    _value(cases, True, [0.0])             # a string answer differs from every array
    assert cases.credit() == 2


def test_predicates_earn_youdens_j():
    """Oracle: n × max(0, TPR + TNR − 1) for the n cases of one predicate."""
    cases = Cases()
    for ok, want in [(True, True)] * 3 + [(False, True)] + [(True, False)] * 2 + [(False, False)]:
        cases.classify(ok, want=want, func="p")
    assert cases.credit() == 7 * (F(3, 4) + F(2, 3) - 1)
    constant = Cases()
    for want in (True, True, False):
        constant.classify(want, want=want, func="p")  # always True: right exactly on the Trues
    assert constant.credit() == 0
    worse = Cases()
    for ok, want in [(False, True), (True, True), (False, False), (False, False)]:
        worse.classify(ok, want=want, func="p")       # worse than a coin: 0, not negative
    assert worse.credit() == 0
    one_class = Cases()
    one_class.classify(True, want=True, func="p")
    with pytest.raises(ValueError, match="both classes"):
        one_class.credit()


# ------------------------------------------------------------------------ when answers differ
# Oracle for all of these: the module doc's rule. A value case earns only when its function also
# passed a case whose answer differs, i.e. when no one result (the constant that a function
# ignoring its input returns) can pass both; a correct function passes cases of many answers and
# keeps every point. Each pair is scored in both orders (the rule is about the pair).


def _pair_credit(first, second, tol_first: float = 1e-6, tol_second: float = 1e-6) -> F:
    """The credit of two passed value cases of one function, answers ``first`` and ``second``
    (a key as a check passes it: a string, an array, None, anything else), in this order."""
    cases = Cases()
    cases.check(True, func="f", key=first, tol=tol_first)
    cases.check(True, func="f", key=second, tol=tol_second)
    return cases.credit()


def _differ_both_ways(first, second, tol_first: float = 1e-6, tol_second: float = 1e-6) -> bool:
    """Whether the two answers differ (credit 2) or are one answer (credit 0), the same both
    ways round."""
    ab = _pair_credit(first, second, tol_first, tol_second)
    ba = _pair_credit(second, first, tol_second, tol_first)
    assert ab == ba and ab in (0, 2), (first, second, ab, ba)
    return ab == 2


@pytest.mark.parametrize("first, second, differ", [
    ("raises", "raises", False),      # one behaviour: always raising passes both
    ("raises", "returns", True),
    ("raises", np.zeros(3), True),    # a string differs from every array
    ("0.0", 0.0, True),               # … even one that reads as the number
    ("", "", False),                  # the empty string is a string like any other
    ("", np.zeros(0), True),
    (None, None, False),              # no answer given twice: one answer
    (None, "raises", True),
    (None, np.zeros(2), True),
    (None, "None", True),
])
def test_string_and_missing_answers(first, second, differ):
    assert _differ_both_ways(first, second) is differ


@pytest.mark.parametrize("first, second, differ", [
    ([1.0], [1.0, 1.0], True),          # one result cannot have both shapes (no broadcasting)
    ([1.0], [[1.0]], True),
    (np.eye(3), np.eye(3).ravel(), True),
    (np.zeros((2, 3)), np.zeros((2, 3)), False),
    ([], [], False),                    # one empty answer: returning [] passes both
    ([], np.zeros((0, 3)), True),       # empty, of two shapes
    ([], [0.0], True),
    (np.zeros((0, 3)), np.zeros((0, 3)), False),
])
def test_shapes_and_empty_answers(first, second, differ):
    assert _differ_both_ways(np.asarray(first, dtype=float),
                             np.asarray(second, dtype=float)) is differ


@pytest.mark.parametrize("first, second, differ", [
    ([np.nan], [np.nan], False),        # returning NaN passes both: one answer
    ([np.nan], [1.0], True),
    ([np.nan], [0.0], True),
    ([np.inf], [np.inf], False),
    ([np.inf], [-np.inf], True),
    ([np.inf], [1e308], True),
    ([np.inf, 1.0], [np.inf, 1.0], False),
    ([np.inf, 1.0], [np.inf, 2.0], True),
    ([np.nan, 1.0], [np.nan, 1.0], False),
    ([np.nan, 1.0], [1.0, np.nan], True),
    ([1.0, 2.0], [1.0, np.inf], True),
])
def test_non_finite_answers(first, second, differ):
    assert _differ_both_ways(np.array(first), np.array(second)) is differ


@pytest.mark.parametrize("first, second, differ", [
    # the largest entrywise difference counts, against each answer's largest entry
    ([0.0, 0.0], [0.0, 3e-6], True),
    ([0.0, 0.0], [1.5e-6, 1.5e-6], False),
    ([0.0, 100.0], [1e-4, 100.0], False),   # scale 100 (the largest entry): 2e-4 apart is one
    ([0.0, 100.0], [3e-4, 100.0], True),
    ([-100.0], [-100.00015], False),        # the size is |k|: negative answers scale too
    ([-100.0], [-100.00025], True),
    ([1e-3], [1e-3 + 1.5e-6], False),       # below 1 the tolerance stays absolute
    ([1e-3], [1e-3 + 2.5e-6], True),
    ([[1.0, -5.0], [2.0, 3.0]], [[1.0, -5.0], [2.0, 3.0 + 1.1e-5]], True),
    ([[1.0, -5.0], [2.0, 3.0]], [[1.0, -5.0], [2.0, 3.0 + 0.9e-5]], False),
])
def test_finite_answers_differ_beyond_both_scaled_tolerances(first, second, differ):
    assert _differ_both_ways(np.array(first), np.array(second)) is differ


def test_each_case_brings_its_own_tolerance_at_its_own_scale():
    """Answers 1 (tolerance 0.9) and 3 (tolerance 0.1): a result within 0.9·1 of 1 and within
    0.1·3 of 3 exists only if 3 − 1 ≤ 0.9 + 0.3, false; with the tolerances the other way round
    it is 0.1 + 0.9·3 = 2.8 ≥ 2: one result (2.1) passes both."""
    one, three = np.array([1.0]), np.array([3.0])
    assert _differ_both_ways(one, three, tol_first=0.9, tol_second=0.1)
    assert not _differ_both_ways(one, three, tol_first=0.1, tol_second=0.9)
    assert not _differ_both_ways(one, three, tol_first=0.0, tol_second=2 / 3)  # 2 ≤ 0 + 2
    assert _differ_both_ways(one, three, tol_first=0.0, tol_second=0.66)


def test_keys_are_compared_as_float_arrays_or_as_text():
    """Oracle: the module doc (``key`` defaults to ``expected``; an answer is a float array, or
    its text when it is no array). Lists, tuples, ints and arrays of one value are one answer;
    a key that is no array of numbers is compared by its text."""
    assert not _differ_both_ways([1, 2], np.array([1.0, 2.0]))
    assert not _differ_both_ways((1, 2), [1.0, 2.0])
    assert not _differ_both_ways(("a", 1), ("a", 1))
    assert _differ_both_ways(("a", 1), ("a", 2))
    assert _differ_both_ways([[1.0], [1.0, 2.0]], [[1.0], [1.0, 3.0]])  # ragged: text
    cases = Cases()
    cases.check(True, func="f", expected=np.array([1.0]), got=np.array([1.0]))
    cases.check(True, func="f", expected=np.array([2.0]), got=np.array([2.0]))
    assert cases.credit() == 2                              # the expected values are the keys
    cases = Cases()
    cases.check(True, func="f", expected=np.array([1.0]), key="same")
    cases.check(True, func="f", expected=np.array([2.0]), key="same")
    assert cases.credit() == 0                              # an explicit key wins


def test_a_constant_earns_nothing_on_answers_keyed_by_text_nan_or_empty():
    """A function that always raises, always returns NaN or always returns [] passes exactly
    the cases whose answer is that; it fails the others. None of its passes earn."""
    for constant, others in [("raises", [np.zeros(3), np.ones(3)]),
                             (np.array([np.nan]), [np.array([0.0]), np.array([1.0])]),
                             (np.zeros(0), [np.zeros(2), np.ones(2)]),
                             (None, [np.zeros(1), "raises"])]:
        cases = Cases()
        for _ in range(3):
            cases.check(True, func="f", key=constant)
        for other in others:
            cases.check(False, func="f", key=other)
        assert (cases.credit(), cases.total) == (0, 5), constant
        assert "3 passed cases of f() earn nothing" in cases.feedback()


def test_a_correct_function_is_credited_every_case_whatever_its_keys():
    """A correct function passes cases of many answers: text, NaN, inf, empty, arrays of
    several shapes; every pass counts, and nothing is said about uncredited cases."""
    keys = ["raises", None, np.array([np.nan]), np.array([np.inf]), np.zeros(0), np.zeros(3),
            np.eye(3), np.array([1.0]), np.array([1.0 + 1e-3])]
    cases = Cases()
    for key in keys:
        cases.check(True, func="f", key=key)
    assert cases.credit() == len(keys)
    assert "earn" not in cases.feedback()
    # two passes of one answer still count when a third answer was right
    cases.check(True, func="f", key="raises")
    assert cases.credit() == len(keys) + 1


# ------------------------------------------------------------------------ what the feedback says
# Oracle: the Cases docstring ("the feedback shows the first failing case and says why passed
# cases earned less than full credit") and the catalog's messages (lab.locale, area report).


def _value_column(line: str, value: str) -> int:
    assert value in line, (value, line)
    return line.index(value)


def test_the_feedback_shows_the_first_failing_case_in_full():
    """The first failing case (its 1-based index among all cases) with its input, expected and
    received values, its frame, mistake and note, the values lined up in one column; the later
    failures only counted."""
    cases = Cases()
    cases.check(True)
    cases.check(False, input={"alpha": 0.5}, expected=[1.0, 2.0], got=[3.0, 4.5],
                frame="B_2", mistake="transposed", note="a note", func="f", key=[2.0])
    cases.check(False, input="second-input", expected=9.0, got=8.0, frame="B_3",
                mistake="other-mistake", note="other-note")
    cases.check(False, input="third-input", mistake="third-mistake")
    lines = cases.feedback().splitlines()
    assert lines[0] == "1 of 4 cases passed. The first that failed (case 2):"
    shown = "\n".join(lines[1:])
    values = [report.format_value(v) for v in ({"alpha": 0.5}, [1.0, 2.0], [3.0, 4.5])]
    rows = [next(line for line in lines if line.lstrip().startswith(label))
            for label in ("Input:", "Expected:", "Received:")]
    assert len({_value_column(r, v) for r, v in zip(rows, values, strict=True)}) == 1
    assert "First frame that differs: B_2" in shown and "Likely mistake: transposed" in shown
    assert "a note" in shown
    for later in ("second-input", "B_3", "other-mistake", "other-note", "third"):
        assert later not in shown, later
    assert lines[-1] == "(2 more cases failed.)"
    one_more = Cases()
    one_more.check(False, input="x")
    one_more.check(False, input="y")
    assert one_more.feedback().splitlines()[-1] == "(1 more case failed.)"
    assert "y" not in one_more.feedback().splitlines()[1]


def test_a_case_shows_only_what_it_was_given():
    """Oracle: the docstring (input, expected, received, frame, mistake, note, each when
    given): a failing case with received only shows that line."""
    cases = Cases()
    cases.check(False, got=[7.0])
    lines = cases.feedback().splitlines()
    assert lines[0] == "0 of 1 cases passed. The first that failed (case 1):"
    assert [line.split(":")[0].strip() for line in lines[1:]] == ["Received"]
    assert cases.first_failure_index == 1


def test_the_feedback_of_cases_that_all_passed():
    cases = Cases()
    assert cases.feedback() == ""                 # no case, nothing to say
    for k in range(3):
        cases.check(True, func="f", key=[float(k)])
    assert cases.feedback() == "All 3 cases passed."
    assert (cases.passed, cases.failed, cases.first_failure) == (3, 0, None)


def test_a_predicate_names_its_classes_in_the_feedback():
    """Oracle: classify's docstring (``classes`` names the two classes, for want True and for
    want False; the catalog's default names otherwise), per predicate."""
    cases = Cases()
    for ok, want in [(True, True), (False, True), (True, False)]:
        cases.classify(ok, want=want, func="is_rot", classes=("rotations", "other matrices"))
    for ok, want in [(True, True), (True, False), (False, False)]:
        cases.classify(ok, want=want, func="plain")
    text = cases.feedback()
    assert ("is_rot(): right on 1 of 2 rotations and 1 of 1 other matrices; "
            "a predicate earns TPR + TNR − 1 = 1/2 + 1/1 − 1 = 1/2") in text
    assert ("plain(): right on 1 of 1 cases whose answer is True and 1 of 2 cases whose answer "
            "is False; a predicate earns TPR + TNR − 1 = 1/1 + 1/2 − 1 = 1/2") in text
    assert cases.credit() == 3 * F(1, 2) + 3 * F(1, 2)
    with pytest.raises(ValueError, match=r"predicate cases of lonely need both classes .* "
                                         r"got only want=False"):
        lonely = Cases()
        lonely.classify(True, want=False, func="lonely")
        lonely.credit()


def test_ok_must_be_one_truth_value():
    """Oracle: the docstring (``ok`` is one True or False): an array of several values is a
    TypeError naming the method; a one-element array or a numpy bool is one value."""
    cases = Cases()
    for method, call in [("cases.check", lambda ok: cases.check(ok)),
                         ("cases.classify", lambda ok: cases.classify(ok, want=True, func="p")),
                         ("cases.require", lambda ok: cases.require(ok, "needed"))]:
        with pytest.raises(TypeError, match=rf"^{re.escape(method)}\(ok\) needs one True or "
                                            rf"False; got an array of shape \(2,\)"):
            call(np.array([True, True]))
        with pytest.raises(TypeError, match=r"shape \(2, 2\)"):
            call(np.ones((2, 2), dtype=bool))
    assert cases.check(np.array([True])) is True and cases.check(np.bool_(False)) is False
    assert cases.check(np.array(True)) is True
    assert (cases.total, cases.passed) == (3, 2)
    cases.require(np.array([True]), "fine")
    assert cases.required is None
    with pytest.raises(pytest.fail.Exception, match="the frames are needed"):
        cases.require(False, "the frames are needed")
    assert cases.required == "the frames are needed"


def test_the_default_tolerance_of_a_value_case_is_1e_6():
    """Oracle: the module doc (tolerance 1e-6 unless given): answers 1.5e-6 apart are one, 2.5e-6
    apart are two."""
    cases = Cases()
    cases.check(True, func="f", key=[0.0])
    cases.check(True, func="f", key=[1.5e-6])
    assert cases.credit() == 0
    cases.check(True, func="g", key=[0.0])
    cases.check(True, func="g", key=[2.5e-6])
    assert cases.credit() == 2


def test_a_predicate_worse_than_chance_adds_nothing_to_other_cases():
    """Oracle: the module doc (a predicate earns at least 0): its credit is added to the other
    cases' as an exact fraction, never subtracted."""
    cases = Cases()
    cases.check(True)
    cases.classify(False, want=True, func="p")
    cases.classify(False, want=False, func="p")
    assert cases.credit() == 1 and isinstance(cases.credit(), F)


def test_the_feedback_counts_one_uncredited_pass_and_a_bare_failure():
    """One lone pass is said in the singular; a failure recorded with nothing to show is
    announced with nothing under it; a predicate answered right everywhere is not mentioned."""
    cases = Cases()
    cases.check(True, func="f", key=[1.0])
    cases.check(False)
    for ok, want in [(True, True), (True, False)]:
        cases.classify(ok, want=want, func="p")
    assert cases.feedback().splitlines() == [
        "3 of 4 cases passed. The first that failed (case 2):",
        "1 passed case of f() earns nothing: f() got no case with another answer right, so "
        "this case would pass with a function that returns a constant (a right answer counts "
        "where the function also tells inputs with other answers apart)."]


def test_a_predicate_that_answers_one_class_shows_j_as_0():
    """TPR + TNR − 1 = 2/2 + 0/1 − 1 = 0 (a whole number prints as one)."""
    cases = Cases()
    for want in (True, True, False):
        cases.classify(True if want else False, want=want, func="p")
    assert "= 2/2 + 0/1 − 1 = 0 of its cases" in cases.feedback()
    only_true = Cases()
    only_true.classify(True, want=True, func="q")
    with pytest.raises(ValueError, match="got only want=True"):
        only_true.credit()


def test_a_failing_predicate_case_shows_what_it_was_given():
    cases = Cases()
    cases.classify(False, want=True, func="p", input="the input", expected=True, got=False,
                   mistake="the mistake", note="the note")
    cases.classify(True, want=False, func="p")
    text = cases.feedback()
    for shown in ("Input: ", "the input", "Expected: ", "Received: ", "Likely mistake: the "
                  "mistake", "the note"):
        assert shown in text, shown


def test_require_fails_with_its_message_only():
    """Oracle: the docstring (``require`` fails the whole check with ``message``): the
    failure carries no traceback of the check, only the message."""
    cases = Cases()
    with pytest.raises(pytest.fail.Exception) as info:
        cases.require(False, "the frames are needed")
    assert info.value.pytrace is False and str(info.value) == "the frames are needed"
