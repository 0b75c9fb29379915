"""The checks of exercises 7 and 8 (the Jacobian, inverse kinematics) and their diagnoses.

Oracles:

- a correct reference, ``solutions/ex78.py`` (plain numpy, written without the lab), must score
  full marks on every check of both exercises, and so must the same answers as float32 arrays
  and as nested lists;
- the corpus ``wrong/ex7_*.py``, ``wrong/ex8_*.py``: each file is that reference with one
  function replaced by a common mistake (appended, so its definitions win). Each must score
  exactly the share of each check derived by hand from the check's cases (listed in its
  docstring) and the plugin's scoring rules (the table :data:`WRONG`, with the reason for each
  number), and the feedback of the check aimed at it must name the mistake, in English and, with
  the same scores, in Korean (the same catalog key);
- ``diagnose`` on direct inputs: each mistake model built here from its definition (column i
  from B_{i−1}, the cross product reversed, the rows rotated into B_n, np.radians of q, atan2's
  arguments swapped, half of the solutions, λ for λ²) is named, and a right answer is not;
- the answer key itself: MuJoCo's mj_jacSite in B_0 against a central difference of MuJoCo's
  own site positions, and the lecture's closed form of the RRR's ⁰r_0P differentiated by hand.

The degenerate corpus (constants) is held to 0 on ex7/ex8 with every other exercise in
``test_scoring.py`` (those files define the ex7/ex8 functions too). Submissions are graded
through the real pipeline (:func:`lab.grading.grader.grade_class`).
"""

from __future__ import annotations

import ast
import math
import re
from fractions import Fraction as F
from pathlib import Path

import numpy as np
import pytest
from feedback_match import template_regex

from lab.grading.checks import answers
from lab.grading.checks.answers_motion import (
    chain_from_rows,
    dls_key,
    random_tables,
    rrr_jacobian_key,
    solution_count,
    table_jacobian_key,
)
from lab.grading.diagnose import diagnose
from lab.grading.grader import grade_class
from lab.locale import catalog, use

HERE = Path(__file__).resolve().parent
REFERENCE = HERE / "solutions" / "ex78.py"
WRONG_FILES = sorted((HERE / "wrong").glob("ex[78]_*.py"))
CHECKS_DIR = Path(answers.__file__).resolve().parent
MODULES = {7: "test_ex7_jacobian", 8: "test_ex8_ik"}
#: The areas whose messages name a mistake of these exercises.
FINDINGS = ("diagnose.", "checks_ex7.", "checks_ex8.")
HANGUL = re.compile("[가-힣]")

#: wrong/<file>.py -> (the check aimed at the mistake, words its English feedback must contain,
#: {check: the share of its points it must score}). A check not listed keeps full marks. The
#: cases are those of the checks' docstrings; a value case counts when it passes *and* the
#: function passes another case with a different answer (targets out of reach all share the
#: answer "none"), so lone passes earn nothing.
WRONG = {
    # column i from B_{i-1}: the RRR's column 2 uses z_1 = (0, 0, 1) where z_2 lies flat, and a
    # random table's columns all shift: every table case fails
    "ex7_z_previous": ("test_geometric_jacobian_from_table", ["z_{i-1}", "errata.md#e6"], {
        "test_geometric_jacobian_from_table": F(0, 17),
        "test_jacobian_hidden": F(5, 10),       # rrr_jacobian's 5 pass; the 5 table cases fail
    }),                                         # (all-prismatic: [z_{i-1}; 0] ≠ [z_i; 0])
    # (p − o_i) × z_i: every table has a revolute joint whose column moves p
    "ex7_cross_reversed": ("test_geometric_jacobian_from_table", ["cross product is reversed"], {
        "test_geometric_jacobian_from_table": F(0, 17),
        # the all-prismatic table has no cross product and passes, but alone among its
        # function's cases: it earns nothing; rrr_jacobian's 5 count
        "test_jacobian_hidden": F(5, 10),
    }),
    # ⁿA_0 J: B_n is turned against B_0 at every configuration asked (the α's are random)
    "ex7_end_frame": ("test_geometric_jacobian_from_table", ["last frame", "B_0"], {
        "test_geometric_jacobian_from_table": F(0, 17),
        "test_jacobian_hidden": F(5, 10),
    }),
    # J(np.radians(q)): right at q = 0 alone (a lone pass), wrong at every other q
    "ex7_degrees": ("test_rrr_jacobian", ["degrees", "radians"], {
        "test_rrr_jacobian": F(0, 14),
        "test_jacobian_hidden": F(5, 10),       # the 5 table cases pass; the 5 RRR ones fail
    }),
    # q_1 = atan2(x, y): P lands elsewhere for every target; the targets out of reach pass
    # (no rows), but they share the answer "none": lone passes
    "ex8_atan2_swapped": ("test_rrr_ik_all", ["atan2", "q_1 = atan2(y, x)"], {
        "test_rrr_ik_all": F(0, 40),
        "test_ik_hidden": F(8, 32),             # dls_step's 8; the 24 IK cases earn nothing
    }),
    # two rows per reachable target (one elbow): inside, solutions 1, 2 of 4 pass and 3, 4 and
    # "exactly" fail (2 of 5); on the boundary the two are all (3 of 3); out of reach 1 of 1.
    # Visible: 4·2 + 2·3 + 2 + 2·2 + 2 = 22 of 40; hidden: 2·2 + 2·3 + 2 + 2 + 1 = 15 of 24
    "ex8_one_elbow": ("test_rrr_ik_all", ["elbow branch only", "sin q_3"], {
        "test_rrr_ik_all": F(22, 40),
        "test_ik_hidden": F(15 + 8, 32),
    }),
    # np.degrees of the right rows: no row reaches its target; out of reach: lone passes
    "ex8_degrees": ("test_rrr_ik_all", ["degrees", "radians"], {
        "test_rrr_ik_all": F(0, 40),
        "test_ik_hidden": F(8, 32),
    }),
    # λ for λ²: right only at the Panda's λ = 0 case (a lone pass)
    "ex8_dls_lambda": ("test_dls_step", ["λ² I"], {
        "test_dls_step": F(0, 8),
        "test_ik_hidden": F(24, 32),            # the 24 IK cases; dls_step 1 lone pass of 8
    }),
}


def _parse_checks() -> dict[str, dict]:
    """{check function: {"title", "title_ko", "points", "hidden", "exercise"}}, read off the
    two check files with ``ast``."""
    checks = {}
    for exercise, module in MODULES.items():
        tree = ast.parse((CHECKS_DIR / f"{module}.py").read_text(encoding="utf-8"))
        for node in tree.body:
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test_"):
                marks = {(d.func if isinstance(d, ast.Call) else d).attr: d
                         for d in node.decorator_list}
                checks[node.name] = {
                    "title": ast.get_docstring(node).splitlines()[0].rstrip("."),
                    "title_ko": ast.literal_eval(marks["title"].keywords[0].value),
                    "points": ast.literal_eval(marks["points"].args[0]),
                    "hidden": "hidden" in marks, "exercise": exercise}
    return checks


PARSED = _parse_checks()
CHECKS = {c["title"]: name for name, c in PARSED.items()}
CHECKS_KO = {c["title_ko"]: name for name, c in PARSED.items()}


def _aimed_exercise(name: str) -> int:
    return PARSED[WRONG[name][0]]["exercise"]


#: Correct but unusual answers: the reference's results as float32 (rounding about 6e-8 per
#: entry, inside the tolerance 1e-6) and as nested Python lists.
UNUSUAL = {"ex78_float32": "np.asarray({call}, dtype=np.float32)", "ex78_lists": "{call}.tolist()"}
FUNCTIONS = ("rrr_jacobian", "geometric_jacobian_from_table", "rrr_ik_all", "dls_step")


def _unusual(how: str) -> str:
    """The reference with each graded function's result passed through ``how``; the reference's
    own functions renamed ``_exact_<name>``."""
    source = re.sub(rf"\b({'|'.join(FUNCTIONS)})\b", r"_exact_\1",
                    REFERENCE.read_text(encoding="utf-8"))
    wrappers = "".join(f"\n\ndef {f}(*args):\n    return {how.format(call=f'_exact_{f}(*args)')}\n"
                       for f in FUNCTIONS)
    return source + wrappers


def _submissions(folder: Path) -> list[Path]:
    reference = REFERENCE.read_text(encoding="utf-8")
    paths = [REFERENCE]
    for name, how in UNUSUAL.items():
        path = folder / f"{name}.py"
        path.write_text(_unusual(how), encoding="utf-8")
        paths.append(path)
    for wrong in WRONG_FILES:
        path = folder / wrong.name
        path.write_text(reference + "\n\n" + wrong.read_text(encoding="utf-8"), encoding="utf-8")
        paths.append(path)
    return paths


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """{submission: {check function: CheckResult}} in English, exercises 7 and 8."""
    paths = _submissions(tmp_path_factory.mktemp("ex78"))
    out = {}
    for path, result in zip(paths, grade_class(paths, jobs=2, exercises=(7, 8), lang="en"),
                            strict=True):
        assert result.error is None, f"{path.name}: {result.error}"
        out[path.stem] = {CHECKS[c.name]: c for c in result.checks}
    return out


@pytest.fixture(scope="module")
def graded_ko(tmp_path_factory):
    """{wrong file: {check function: CheckResult}} in Korean, on the exercise it aims at."""
    paths = _submissions(tmp_path_factory.mktemp("ex78_ko"))[1 + len(UNUSUAL):]
    out = {}
    for exercise in (7, 8):
        mine = [p for p in paths if _aimed_exercise(p.stem) == exercise]
        for path, result in zip(mine, grade_class(mine, jobs=2, exercises=(exercise,),
                                                  lang="ko"), strict=True):
            assert result.error is None, f"{path.name}: {result.error}"
            out[path.stem] = {CHECKS_KO[c.name]: c for c in result.checks}
    return out


# ---------------------------------------------------------------------------------------------
# the checks and the corpus
# ---------------------------------------------------------------------------------------------


def test_every_check_has_points_a_title_and_one_hidden_check_per_exercise():
    """Oracle: the plugin's requirements and the exercises' totals, 4 + 5 + 2 = 11 (ex7) and
    5 + 3 + 2 = 10 (ex8), one hidden check each."""
    points = {7: 0, 8: 0}
    for name, check in PARSED.items():
        points[check["exercise"]] += check["points"]
        assert HANGUL.search(check["title_ko"]) and len(check["title"]) <= 90, name
    assert points == {7: 11, 8: 10}
    assert sorted(c["exercise"] for c in PARSED.values() if c["hidden"]) == [7, 8]


@pytest.mark.timeout(600)
def test_the_reference_scores_full_marks(graded):
    """Oracle: the reference is correct, so every case of every check passes and counts."""
    results = graded["ex78"]
    assert set(results) == set(PARSED)
    for name, check in results.items():
        assert check.passed and check.score == check.points, f"{name}: {check.output}"
        assert check.output.startswith("All ")


@pytest.mark.timeout(600)
@pytest.mark.parametrize("name", sorted(UNUSUAL))
def test_correct_but_unusual_answers_score_full_marks(graded, name):
    """Oracle: these submissions are correct (float32 results, nested lists)."""
    for check, result in graded[name].items():
        assert result.score == result.points, f"{name}, {check}: {result.output}"


def test_every_wrong_file_is_in_the_table():
    """Oracle: the files wrong/ex7_*.py and wrong/ex8_*.py; each needs its derived shares."""
    assert {p.stem for p in WRONG_FILES} == set(WRONG)


@pytest.mark.timeout(600)
@pytest.mark.parametrize("name", sorted(WRONG))
def test_a_wrong_file_scores_exactly_what_its_cases_earn_and_is_told_why(graded, name):
    """Oracle: the shares derived by hand in WRONG; the aimed check's feedback names the
    mistake (after "Likely mistake:")."""
    aimed, words, shares = WRONG[name]
    results = graded[name]
    assert aimed in shares and set(shares) <= set(results)
    assert {c: r.score for c, r in results.items()} == {
        c: round(float(r.points * shares.get(c, 1)), 6) for c, r in results.items()}
    assert {c for c, r in results.items() if not r.passed} == {
        c for c in results if shares.get(c, 1) != 1}
    feedback = results[aimed].output
    assert "Likely mistake:" in feedback
    for word in words:
        assert word in feedback, f"{name}: {word!r} not in the feedback of {aimed}:\n{feedback}"


def _findings(feedback: str, lang: str) -> set[str]:
    """The mistake-naming keys (:data:`FINDINGS`) whose template occurs in ``feedback``."""
    return {key for key, text in catalog(lang).items()
            if key.startswith(FINDINGS) and len(text) >= 12
            and template_regex(text).search(feedback)}


@pytest.mark.timeout(600)
@pytest.mark.parametrize("name", sorted(WRONG))
def test_the_korean_feedback_scores_alike_and_names_the_same_mistake(graded, graded_ko, name):
    """Oracle: the message catalogs. In Korean each check of the aimed exercise scores what it
    scores in English, and each failed visible check names in Korean (after "추정되는 실수:")
    the finding its English feedback names, with no English label left."""
    named = 0
    for func, k in graded_ko[name].items():
        e = graded[name][func]
        assert (k.score, k.status) == (e.score, e.status), func
        if e.passed or e.hidden:
            continue
        assert HANGUL.search(k.name) and "추정되는 실수:" in k.output, k.output
        for label in ("Expected:", "Received:", "Likely mistake:", "cases passed"):
            assert label not in k.output, f"{name}, {k.name}: {label!r} in\n{k.output}"
        english = _findings(e.output, "en")
        assert english, f"{name}: no finding in\n{e.output}"
        missing = [key for key in english
                   if not template_regex(catalog("ko")[key]).search(k.output)]
        assert not missing, f"{name}: {missing} not in the Korean feedback\n{k.output}"
        named += 1
    assert named, f"{name}: no check names the mistake"


# ---------------------------------------------------------------------------------------------
# the answer key
# ---------------------------------------------------------------------------------------------


def _rrr_point(q, l, l3):
    """The lecture's closed form (exercise 5): ⁰r_0P = [c1 ρ, s1 ρ, −h]."""
    q1, q2, q3 = q
    rho, h = l * math.cos(q2) + l3 * math.cos(q2 + q3), l * math.sin(q2) + l3 * math.sin(q2 + q3)
    return np.array([math.cos(q1) * rho, math.sin(q1) * rho, -h])


def test_the_answer_key_agrees_with_mujocos_own_motion_and_the_lectures_formula():
    """Oracle: a central difference (step 1e-6) of MuJoCo's site positions, and of the
    lecture's closed form of ⁰r_0P: the keys (mj_jacSite in B_0) agree with both to 1e-8; the
    angular rows of a table's key are its z_i read off MuJoCo's site frames (revolute) or 0."""
    g = np.random.default_rng(7)
    h = 1e-6
    for l, l3 in ((0.4, 0.3), (0.7, 0.25)):
        for q in g.uniform(-math.pi, math.pi, (5, 3)):
            key = rrr_jacobian_key(q, l, l3)
            diff = np.column_stack([(_rrr_point(q + h * e, l, l3) - _rrr_point(q - h * e, l, l3))
                                    / (2 * h) for e in np.eye(3)])
            mj = np.column_stack([(answers.rrr_poses(q + h * e, l, l3)[0, 4, :3, 3]
                                   - answers.rrr_poses(q - h * e, l, l3)[0, 4, :3, 3]) / (2 * h)
                                  for e in np.eye(3)])
            assert np.abs(key - diff).max() < 1e-8 and np.abs(key - mj).max() < 1e-8
    for rows in random_tables("answer key", (3, 5, 6), prismatic=0.5):
        q = g.uniform(-0.3, 0.3, len(rows))
        key = table_jacobian_key(rows, q)
        frames = chain_from_rows(rows).frames
        n = len(rows)
        diff = np.column_stack([(frames(q + h * e)[n, :3, 3] - frames(q - h * e)[n, :3, 3])
                                / (2 * h) for e in np.eye(n)])
        axes = frames(q)[1:, :3, 2].T * (1 - rows[:, 4])
        assert np.abs(key[:3] - diff).max() < 1e-8 and np.abs(key[3:] - axes).max() < 1e-12


def test_the_solution_count_follows_the_workspace():
    """Oracle: the geometry, ‖p‖ against |l − l3| and l + l3 (4 strictly between, 2 on either
    sphere, 0 outside), and the DLS key solves its normal equations and equals
    Jᵀ (J Jᵀ + λ² I)⁻¹ e."""
    d = np.array([0.6, 0.0, 0.8])
    assert [solution_count(d * r, 0.4, 0.3) for r in (0.05, 0.1, 0.4, 0.7, 0.75)] == \
        [0, 2, 4, 2, 0]
    J = np.random.default_rng(3).normal(size=(3, 7))
    e, lam = np.array([0.1, -0.2, 0.3]), 0.2
    dq = dls_key(J, e, lam)
    assert np.abs((J.T @ J + lam**2 * np.eye(7)) @ dq - J.T @ e).max() < 1e-12
    assert np.abs(dq - J.T @ np.linalg.solve(J @ J.T + lam**2 * np.eye(3), e)).max() < 1e-12


# ---------------------------------------------------------------------------------------------
# diagnose on direct inputs, both languages
# ---------------------------------------------------------------------------------------------

Q = np.array([0.7, 1.1, -0.4])
L, L3 = 0.4, 0.3


def _geometric(rows, q, *, previous=False, reversed_cross=False):
    """The geometric Jacobian from lab.dh's frames, built by its definition (here, not
    diagnose's code): column i from B_i (``previous``: B_{i−1})."""
    frames = chain_from_rows(rows).frames(q)
    p = frames[-1][:3, 3]
    J = np.zeros((6, len(rows)))
    for i, sigma in enumerate(rows[:, 4]):
        z, o = frames[i if previous else i + 1][:3, 2], frames[i if previous else i + 1][:3, 3]
        J[:, i] = np.r_[z, 0, 0, 0] if sigma else np.r_[
            np.cross(p - o, z) if reversed_cross else np.cross(z, p - o), z]
    return J


def _says(func, args, got, expected, words: dict[str, list[str]]) -> None:
    for lang, wanted in words.items():
        with use(lang):
            message = diagnose(func, args, got, expected)
        assert message is not None, (func, lang)
        for word in wanted:
            assert word in message, f"{lang}: {word!r} not in {message!r}"


def _ik_rows(p, l, l3, swap=False):
    """The RRR's solutions by the lecture's geometry (with q_1 = atan2(x, y) if ``swap``)."""
    x, y, z = p
    c3 = (x * x + y * y + z * z - l * l - l3 * l3) / (2 * l * l3)
    rows = []
    for sign in (1.0, -1.0):
        for s3 in (math.sqrt(1 - c3 * c3), -math.sqrt(1 - c3 * c3)):
            q2 = math.atan2(-z, sign * math.hypot(x, y)) - math.atan2(l3 * s3, l + l3 * c3)
            q1 = math.atan2(sign * x, sign * y) if swap else math.atan2(sign * y, sign * x)
            rows.append([q1, q2, math.atan2(s3, c3)])
    return np.array(rows)


def test_the_jacobian_mistakes_are_named_in_both_languages():
    """Oracle: each mistake's definition, built here from lab.dh's frames."""
    (rows,) = random_tables("diagnose", (4,), prismatic=0.3)
    rows[1, 4] = 1.0                                        # one prismatic row at least
    q = np.array([0.5, 0.1, -0.9, 1.3])
    right = _geometric(rows, q)
    A = chain_from_rows(rows).frames(q)[-1][:3, :3]
    cases = {
        "previous": (_geometric(rows, q, previous=True),
                     {"en": ["z_{i-1}", "errata.md#e6"], "ko": ["표준 DH", "z_{i-1}"]}),
        "reversed": (_geometric(rows, q, reversed_cross=True),
                     {"en": ["cross product is reversed"], "ko": ["외적"]}),
        "end": (np.vstack([A.T @ right[:3], A.T @ right[3:]]),
                {"en": ["last frame"], "ko": ["마지막 좌표계"]}),
        "angular first": (np.vstack([right[3:], right[:3]]), {"en": ["angular rows come first"],
                                                               "ko": ["각속도 행이 먼저"]}),
    }
    for got, words in cases.values():
        _says("geometric_jacobian_from_table", (rows, q), got, right, words)
    with use("en"):
        assert diagnose("geometric_jacobian_from_table", (rows, q), right, right) is None
    J = rrr_jacobian_key(Q, L, L3)
    degrees = rrr_jacobian_key(np.radians(Q), L, L3)
    _says("rrr_jacobian", (Q, L, L3), degrees, J,
          {"en": ["degrees", "np.radians"], "ko": ["도(degree)", "np.radians"]})
    _says("rrr_jacobian", (Q, L, L3), J.T, J, {"en": ["transposed"], "ko": ["전치"]})
    _says("rrr_jacobian", (Q, L, L3), _origin_jacobian(), J,
          {"en": ["B_3's origin"], "ko": ["B_3 원점"]})
    with use("ko"):
        assert diagnose("rrr_jacobian", (Q, L, L3), J, J) is None


def _origin_jacobian() -> np.ndarray:
    """The Jacobian of B_3's origin ⁰r_03 = [l c1 c2, l s1 c2, −l s2] (the lecture's), by hand."""
    q1, q2, _ = Q
    return L * np.array([[-math.sin(q1) * math.cos(q2), -math.cos(q1) * math.sin(q2), 0.0],
                         [math.cos(q1) * math.cos(q2), -math.sin(q1) * math.sin(q2), 0.0],
                         [0.0, -math.cos(q2), 0.0]])


def test_the_ik_and_dls_mistakes_are_named_in_both_languages():
    """Oracle: each mistake's definition (atan2(x, y), np.degrees, half the rows, a row twice,
    λ for λ², no damping, Jᵀ e) applied to the lecture's geometry and the DLS formula."""
    p = _rrr_point(Q, L, L3)
    right = _ik_rows(p, L, L3)
    args = (p, L, L3)
    _says("rrr_ik_all", args, _ik_rows(p, L, L3, swap=True), 4,
          {"en": ["atan2", "q_1"], "ko": ["atan2", "q_1"]})
    _says("rrr_ik_all", args, np.degrees(right), 4,
          {"en": ["degrees"], "ko": ["도(degree)"]})
    _says("rrr_ik_all", args, right[[0, 2]], 4,
          {"en": ["elbow branch only"], "ko": ["팔꿈치 해를 한쪽만"]})
    _says("rrr_ik_all", args, right[:2], 4,
          {"en": ["shoulder branch only"], "ko": ["어깨 해를 한쪽만"]})
    _says("rrr_ik_all", args, np.vstack([right, right[:1] + 2 * math.pi]), 4,
          {"en": ["repeated"], "ko": ["되풀이"]})
    _says("rrr_ik_all", args, np.zeros((0, 3)), 4, {"en": ["reachable"], "ko": ["닿을 수"]})
    with use("en"):
        assert diagnose("rrr_ik_all", args, right[::-1], 4) is None
    J = rrr_jacobian_key(Q, L, L3)
    e, lam = np.array([0.02, -0.01, 0.03]), 0.3
    key = dls_key(J, e, lam)
    for got, words in (
            (J.T @ np.linalg.solve(J @ J.T + lam * np.eye(3), e), {"en": ["λ² I"], "ko": ["제곱"]}),
            (np.linalg.solve(J, e), {"en": ["undamped"], "ko": ["감쇠가 없는"]}),
            (J.T @ e, {"en": ["Jᵀ e"], "ko": ["자코비안 전치"]})):
        _says("dls_step", (J, e, lam), got, key, words)
    with use("ko"):
        assert diagnose("dls_step", (J, e, lam), key, key) is None


def test_the_korean_findings_are_korean_sentences():
    """Oracle: the catalog. No English sentence words in the Korean texts of checks_ex7 and
    checks_ex8; particles attached ("MuJoCo의")."""
    english = re.compile(r"\b(the|your|you|is|are|not|of|and|with|must|should)\b")
    for key, text in catalog("ko").items():
        if key.startswith(("checks_ex7.", "checks_ex8.")):
            assert HANGUL.search(text) and not english.search(text), key
            assert "MuJoCo " not in text or not re.search(r"MuJoCo [은는이가의를에]", text), key
