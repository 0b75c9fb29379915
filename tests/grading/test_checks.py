"""The exercise checks (lab/grading/checks) and the diagnosis (lab.grading.diagnose).

Oracles:

- a correct reference submission, ``solutions/solution.py`` (plain numpy, written without the
  lab), and two correct but unusual ones (``lists_math.py``: lists and ``math`` only;
  ``float32.py``: float32 results) must score full marks on every check;
- the corpus ``wrong/``: each file is the reference with one function replaced by a common
  mistake (the file is appended to the reference, so its definitions win). Each must score
  exactly the share of each check derived by hand from the check's cases and the plugin's
  scoring rules (the table :data:`WRONG`, with the reason for each number), and the feedback of
  the check aimed at that function must name the mistake;
- ``diagnose`` on direct inputs: each mistake model built here from its definition (a
  transpose, ``np.radians``, the product in the reverse order, another Euler sequence, Spong's
  matrix from ``lab.dh``, …) must be named, and a correct result must not be.

Submissions are graded through the real pipeline: :func:`lab.grading.grader.grade_class` runs
pytest with :mod:`lab.grading.plugin` in a subprocess, and the student code runs in the
sandbox's worker process.
"""

from __future__ import annotations

import ast
import math
import re
from fractions import Fraction as F
from pathlib import Path

import numpy as np
import pytest
from feedback_match import findings, template_regex
from hypothesis import given, settings
from hypothesis import strategies as st

from lab.dh import Chain, DHRow, modified_dh_transform, standard_dh_transform
from lab.grading.checks import answers
from lab.grading.diagnose import diagnose
from lab.grading.grader import exercise_functions, grade, grade_class
from lab.locale import catalog
from lab.robots import rrr
from lab.rotations import (
    euler_zxz_rates,
    matrix_from_cardan_xyz,
    matrix_from_euler_zxz,
    rot_x,
    rot_y,
    rot_z,
)
from lab.transforms import homogeneous

pytestmark = pytest.mark.usefixtures("english")  # they read the English feedback

HERE = Path(__file__).resolve().parent
SOLUTION = HERE / "solutions" / "solution.py"
UNUSUAL = [HERE / "solutions" / "lists_math.py", HERE / "solutions" / "float32.py"]
#: correct variants: like wrong/, only the functions that differ, appended to the reference
VARIANTS = sorted((HERE / "variants").glob("*.py"))
WRONG_DIR = HERE / "wrong"
#: the wrong corpus of exercises 1–6 (ex7_*, ex8_*: tests/grading/test_checks_ex78.py)
WRONG_FILES = sorted(p for p in WRONG_DIR.glob("*.py") if not p.name.startswith(("ex7_", "ex8_")))
CHECKS_DIR = Path(answers.__file__).resolve().parent
CHECK_MODULES = ["test_ex1_rotations", "test_ex2_euler", "test_ex3_homogeneous", "test_ex4_dh",
                 "test_ex5_rrr", "test_ex6_frame_assignment"]

#: wrong/<file>.py -> (the check aimed at the mistake, words its feedback must contain,
#: {check: the share of its points it must score, credit / cases}). A check not listed keeps
#: full marks. Each share is derived from the check's cases (listed in its docstring) and the
#: scoring rules of lab.grading.plugin: a value case counts when the mistake is invisible there
#: *and* the function passes another case with a different answer; a lone pass (or passes that
#: all expect the same matrix, say I) earns nothing, as a constant would. Predicates earn
#: TPR + TNR − 1 of their cases. The special inputs are SPECIAL (ex1: 0, ±π/2, π, π/6, −3π/4),
#: ZXZ_SPECIAL, the Cardan specials, the DH SPECIAL sets × θ ∈ {0, π/2, random} and SPECIAL_Q
#: (ex5: 0, (π/2,0,0), (0,π/2,0), (0,0,π/2), (−π/2,−π/2,−π/2), RRR_Q); random inputs are
#: generic, so a mistake shows there.
WRONG = {
    # rot_z returns A_zᵀ: invisible where sin γ = 0 (A_z symmetric)
    "transposed_rot_z": ("test_rot_z", ["transpose", "−sin γ in row 1, column 2"], {
        "test_rot_z": F(2, 12),               # γ = 0 and π: I and diag(−1, −1, 1) differ
        "test_elementary_key_property": F(12, 18),  # rot_z's 6 property cases need A_z right
        "test_elementary_hidden": F(16 + 3, 27),  # rot_z right at ±1e-7 and 2π only, all ≈ I:
                                              # no contrast; rot_x, rot_y 16, predicate 3
        "test_matrix_from_euler_zxz": F(2, 16),  # ψ, φ ∈ {0}: (0,0,0) and (0,π/2,0)
        "test_matrix_from_cardan_xyz": F(3, 13),  # γ = 0: (0,0,0), (π/2,0,0), (0,π/2,0)
        "test_euler_hidden_angles": F(2, 10),   # only the 2 euler_zxz_from_matrix cases
        "test_dh_link_transform": F(10, 30),  # θ = 0 for each of the 10 sets
        "test_dh_link_transform_hidden": F(0, 5),   # random θ
        "test_rrr_frames": F(0, 16),          # only q = 0 (sin q_i = 0 for all i): a lone pass
        "test_rrr_tool_point": F(0, 14),      # only q = 0 again (P needs sin q1·X = 0, Z = 0)
        "test_rrr_hidden": F(0, 10),          # random q; consistency needs the right point
    }),
    # rot_y(β) computes with np.radians(β): right at β = 0 only
    "degrees": ("test_rot_y", ["degrees"], {
        "test_rot_y": F(0, 12),               # β = 0 alone: a lone pass earns nothing
        "test_elementary_key_property": F(12, 18),  # rot_y's 6 cases at random angles
        "test_elementary_hidden": F(16 + 3, 27),  # rot_y right at ±1e-7 (≈ I) only
        "test_matrix_from_cardan_xyz": F(3, 13),  # β = 0: (0,0,0), (π/2,0,0), (0,0,π/2)
        "test_euler_hidden_angles": F(6, 10),   # Z-X-Z 4 and from_matrix 2; Cardan 4 fail
    }),
    # rot_x has +sin α at (2, 3): right where sin α = 0
    "non_orthonormal": ("test_rot_x", ["orthonormal", "row 2, column 3"], {
        "test_rot_x": F(2, 12),               # α = 0 and π
        "test_elementary_key_property": F(12, 18),
        "test_elementary_hidden": F(16 + 3, 27),  # rot_x right at ±1e-7 and 2π, all ≈ I
        "test_matrix_from_euler_zxz": F(5, 16),  # ϑ = 0 or π: (0,0,0), (π/2,0,0), (0,0,π/2),
                                              # (0.3,0,−0.2), (0.3,π,−0.2)
        "test_matrix_from_cardan_xyz": F(3, 13),  # α = 0: (0,0,0), (0,π/2,0), (0,0,π/2)
        "test_euler_hidden_angles": F(2, 10),   # the 2 from_matrix cases
        "test_dh_link_transform": F(9, 30),   # sets with α ∈ {0, π}: (0,0,0), (0,.4,0),
                                              # (π,.1,−.2), 3 θ each
        "test_dh_link_transform_hidden": F(0, 5),
        "test_rrr_frames": F(0, 16),          # α_1 = −π/2 in every ⁰D_2
        # rrr_tool_point keeps full marks: P = A_z(q1) A_x(−π/2) v with v in the x-y plane,
        # and the wrong A_x(−π/2) maps (x, y, 0) exactly as the right one does
        "test_rrr_hidden": F(4 + 2, 10),      # tool 4 and both consistency cases (the first
                                              # column of ⁰A_3 is right); frames 4 fail
    }),
    # is_rotation_matrix forgets det R = +1: accepts the reflections
    "is_rotation_no_det": ("test_is_rotation_matrix", ["det R = −1"], {
        "test_is_rotation_matrix": F(5, 7),   # TPR 6/6, TNR 5/7 (accepts diag(1,1,−1), −R3)
        "test_elementary_hidden": F(24 + 3 * F(1, 2), 27),  # TPR 1/1, TNR 1/2 (the swap)
    }),
    # A_z(φ) A_x(ϑ) A_z(ψ): right where ψ = φ or ϑ = 0
    "reversed_euler": ("test_matrix_from_euler_zxz", ["reverse order", "A_z(φ) A_x(ϑ) A_z(ψ)"], {
        "test_matrix_from_euler_zxz": F(5, 16),  # (0,0,0), (π/2,0,0), (0,π/2,0), (0,0,π/2),
                                              # (0.3,0,−0.2); at ϑ = π needs φ − ψ ∈ {0, π}
        "test_euler_hidden_angles": F(6, 10),   # Z-X-Z 4 random fail
    }),
    # A_z A_y A_z: right where sin ϑ = 0 and Rx(ϑ) = Ry(ϑ), i.e. ϑ = 0
    "zyz_sequence": ("test_matrix_from_euler_zxz", ["Z-Y-Z", "sequence"], {
        "test_matrix_from_euler_zxz": F(4, 16),  # (0,0,0), (π/2,0,0), (0,0,π/2), (0.3,0,−0.2)
        "test_euler_hidden_angles": F(6, 10),
    }),
    # ᴷA_I = Rᵀ: right where R is symmetric (I or a half turn)
    "transposed_euler": ("test_matrix_from_euler_zxz", ["transpose", "errata.md#e3"], {
        "test_matrix_from_euler_zxz": F(2, 16),  # (0,0,0) and (0.3,π,−0.2) = A_z(0.5) A_x(π),
                                              # a half turn
        "test_euler_hidden_angles": F(6, 10),
    }),
    # A_z A_y A_x: right where two of the three angles are 0
    "cardan_reversed": ("test_matrix_from_cardan_xyz", ["reverse order"], {
        "test_matrix_from_cardan_xyz": F(4, 13),  # (0,0,0) and the three quarter turns alone;
                                              # at β = ±π/2 the two products differ
        "test_euler_hidden_angles": F(6, 10),   # Cardan 4 random fail
    }),
    # cardan_xyz_from_matrix returns degrees: right only where every angle is 0 (no case)
    "cardan_from_matrix_degrees": ("test_cardan_xyz_from_matrix", ["degrees", "radians"], {
        "test_cardan_xyz_from_matrix": F(0, 12),  # random angles and (π/6, π/4, π/3)
        "test_cardan_xyz_from_matrix_singular": F(0, 6),  # β = ±π/2 is ±90 in degrees
    }),
    # the Z-X-Z formulas: (ψ, ϑ, φ) of R returned as (α, β, γ)
    "cardan_from_matrix_zxz": ("test_cardan_xyz_from_matrix", ["Z-X-Z", "Euler"], {
        "test_cardan_xyz_from_matrix": F(0, 12),  # generic R: A_x A_y A_z ≠ A_z A_x A_z
        # at β = π/2 (R13 = 1) the Euler angles are (π/2, π/2, γ′) and A_x(π/2) A_y(π/2) =
        # A_z(π/2) A_x(π/2): the 3 cases pass, with different matrices; at β = −π/2 they fail
        "test_cardan_xyz_from_matrix_singular": F(3, 6),
    }),
    # ω taken in the inertial frame: rates = J_K⁻¹ ᴵA_Kᵀ ω, right only for ω on ᴵA_K's axis
    "cardan_rates_world_omega": ("test_cardan_xyz_rates", ["inertial frame I", "body frame K"], {
        "test_cardan_xyz_rates": F(0, 13),    # no ω on the rotation axis of ᴵA_K
    }),
    # (γ̇, β̇, α̇): right only where α̇ = γ̇ (no case)
    "cardan_rates_reversed": ("test_cardan_xyz_rates", ["reverse order", "(α̇, β̇, γ̇)"], {
        "test_cardan_xyz_rates": F(0, 13),    # at (0.4, 0, −0.6), ω = e_k: α̇ ≠ γ̇ each time
    }),
    # ϑ in [−π, 0] where sin ϑ ≠ 0 (the singular branch returns |ϑ|)
    "theta_negative": ("test_euler_zxz_from_matrix", ["outside [0, π]"], {
        "test_euler_zxz_from_matrix": F(0, 12),  # every case has sin ϑ ≠ 0
        "test_euler_hidden_angles": F(8, 10),   # ϑ = 0.01 and π − 0.01 are regular: fail
    }),
    # no singular branch: ψ = atan2(R13, −R23), φ = atan2(R31, R32) even at sin ϑ = 0
    "no_singular_branch": ("test_euler_zxz_from_matrix_singular", ["singular", "φ = 0"], {
        # at ϑ = 0 MuJoCo's entries R13, R23, R31, R32 are exact zeros, so ψ, φ ∈ {0, ±π}:
        # wrong for ψ + φ = 1.1, −1.5 and (all zeros: ψ = atan2(0, −0) = π) for 0; at ϑ = π
        # they carry sin π ≈ 1.2e-16 times the true cosines and sines, so the atan2 recovers
        # ψ and φ: the 3 cases at ϑ = π pass, with different matrices
        "test_euler_zxz_from_matrix_singular": F(3, 6),
    }),
    # (φ̇, ϑ̇, ψ̇): right only where ψ̇ = φ̇ (no case)
    "rates_reversed": ("test_euler_zxz_rates", ["reverse order", "errata.md#e4"], {
        "test_euler_zxz_rates": F(0, 13),     # at (0.4, π/2, −0.6), ω = e_k: ψ̇ ≠ φ̇ each time
        "test_euler_rates_hidden": F(4, 7),   # raising right (J = 1 on 4), values 3 fail
    }),
    # ω taken in the inertial frame
    "rates_world_omega": ("test_euler_zxz_rates", ["body frame K"], {
        "test_euler_zxz_rates": F(0, 13),     # no ω on the rotation axis of A_IK
        "test_euler_rates_hidden": F(4, 7),
    }),
    # sin ϑ == 0 exactly: raises at ϑ = 0, not at ϑ = π (sin π = 1.2e-16)
    "rates_exact_zero": ("test_euler_zxz_rates_singular", ["raise ValueError", "sin π"], {
        "test_euler_zxz_rates_singular": F(8 * F(1, 2), 8),  # TPR 2/4, TNR 4/4: J = 1/2
        "test_euler_rates_hidden": F(3, 7),   # −π and 2π: TPR 0, J = 0 on 4; values 3 right
    }),
    # homogeneous returns Dᵀ (invert_homogeneous, rewritten, is right)
    "homogeneous_transposed": ("test_homogeneous", ["transpose", "bottom row"], {
        "test_homogeneous": F(0, 8),          # only (B0, B0) = I is symmetric: a lone pass
        "test_homogeneous_hidden": F(8, 12),  # invert 8 right, the 4 PUMA poses fail
        "test_dh_link_transform": F(0, 30),   # (ZX)ᵀ = XZ only for (0,0,0,0) = I: lone
        "test_dh_link_transform_hidden": F(0, 5),
        "test_rrr_frames": F(0, 16),          # ⁰D_2 = A_x(−π/2)ᵀ at every q
        "test_rrr_tool_point": F(0, 14),
        "test_rrr_hidden": F(0, 10),
    }),
    # invert_homogeneous: −r instead of −Aᵀ r: right where Aᵀ r = r
    "invert_unrotated": ("test_invert_homogeneous", ["−Aᵀ r"], {
        "test_invert_homogeneous": F(10, 20),  # r = 0: (B0,B2), (B0,B0), I; A = I: (B3,P),
                                              # the translation; value and product each
        "test_homogeneous_hidden": F(4, 12),  # homogeneous 4; the 4 PUMA inverses fail twice
    }),
    # Z·X (standard DH) instead of X·Z: right where the screws commute (one is I)
    "standard_dh": ("test_dh_link_transform", ["standard DH", "Rot_x(α_{i-1})"], {
        "test_dh_link_transform": F(6, 30),   # (0,0,0) × 3 θ; θ = 0 with d = 0: (−π/2,0,0),
                                              # (π/2,.3,0), (0,.4,0)
        "test_dh_link_transform_hidden": F(0, 5),
        "test_rrr_frames": F(2, 16),          # q2 = q3 = 0: (0,0,0), (π/2,0,0)
        "test_rrr_tool_point": F(2, 14),      # the same two
        "test_rrr_hidden": F(0, 10),
    }),
    # a and d swapped: right where a = d
    "swapped_a_d": ("test_dh_link_transform", ["swapped a and d"], {
        "test_dh_link_transform": F(6, 30),   # (0,0,0) and (−π/2,0,0), 3 θ each
        "test_dh_link_transform_hidden": F(0, 5),
        "test_rrr_frames": F(0, 16),          # row 3 has a = l, d = 0: ⁰D_3 always wrong
        "test_rrr_tool_point": F(0, 14),
        "test_rrr_hidden": F(0, 10),
    }),
    # A_x(−α): right where sin α = 0
    "alpha_sign": ("test_dh_link_transform", ["sign of α"], {
        "test_dh_link_transform": F(9, 30),   # α ∈ {0, π}: (0,0,0), (0,.4,0), (π,.1,−.2)
        "test_dh_link_transform_hidden": F(0, 5),
        "test_rrr_frames": F(0, 16),          # α_1 = −π/2 flipped: ⁰D_2 always wrong
        "test_rrr_tool_point": F(2, 14),      # P = A_z(q1)(X, 0, ±Y): right where
                                              # Y = l s2 + l3 s23 = 0: (0,0,0), (π/2,0,0)
        "test_rrr_hidden": F(0, 10),
    }),
    # the table's α_1 = +π/2
    "table_alpha_sign": ("test_rrr_dh_table", ["sign of α_1"], {
        "test_rrr_dh_table": F(0, 9),         # every table and every chain's ⁰D_2 wrong
        "test_rrr_frames": F(0, 16),
        "test_rrr_tool_point": F(2, 14),      # as alpha_sign: Y = 0 at (0,0,0), (π/2,0,0)
        "test_rrr_hidden": F(0, 10),
    }),
    # frames = the link transforms, not their products
    "links_not_chained": ("test_rrr_frames", ["link transforms"], {
        "test_rrr_frames": F(0, 16),          # ⁰D_3 = ²D_3 needs ⁰D_1 ¹D_2 = I: never
        "test_rrr_tool_point": F(0, 14),      # ²D_3 (l3,0,0,1) is right at q = 0 only: lone
        "test_rrr_hidden": F(0, 10),
    }),
    # P = ⁰r_03, the tool offset missing
    "missing_tool": ("test_rrr_tool_point", ["tool offset is missing", "errata.md#e9"], {
        "test_rrr_tool_point": F(0, 14),      # l3 > 0: never right
        "test_rrr_hidden": F(4, 10),          # frames 4 right; tool 4 and consistency 2 fail
    }),
    # Exercise 6 (frame assignment): one case per frame B_2 … B_n, passing when it and every
    # frame before it lie on MuJoCo's joint axes; a lone pass earns nothing (the plugin's rule)
    # row 2 (0, 0, 0.325, 0): z_2 on joint 1's axis, not 0.325 m away
    "ex6_scara_swapped_a_d": ("test_scara_dh_table", ["B_2", "a and d swapped in row 2"], {
        "test_scara_dh_table": F(0, 3),       # B_2 wrong, so B_3, B_4 too
    }),
    # θ_2 = π/2: x_2 points off the common normal, so z_3 is off its axis
    "ex6_scara_theta_offset": ("test_scara_dh_table", ["B_3", "θ_2", "common normal"], {
        "test_scara_dh_table": F(0, 3),       # B_2 right alone: a lone pass earns nothing
    }),
    # α_3 = π/2 where z_3 ∥ z_4
    "ex6_stanford_not_parallel": ("test_stanford_dh_table", ["B_4", "not parallel", "90°"], {
        "test_stanford_dh_table": F(2, 5),    # B_2, B_3 right (different axes)
    }),
    # θ_4 = 0 instead of π/2
    "ex6_stanford_theta_offset": ("test_stanford_dh_table", ["B_5", "θ_4 needs +π/2"], {
        "test_stanford_dh_table": F(3, 5),    # B_2, B_3, B_4 right
    }),
    # 5 rows for 6 joints: the table cannot be checked
    "ex6_stanford_missing_row": ("test_stanford_dh_table", ["expected 6 rows", "got 5"], {
        "test_stanford_dh_table": F(0, 5),
    }),
    # α_3 = +π/2: z_4 flipped (accepted with q_4 negated) but then O_4 is 2 d_4 off along it,
    # seen at z_5
    "ex6_puma_alpha_sign": ("test_puma560_dh_table", ["B_5", "α_3 has the wrong sign"], {
        "test_puma560_dh_table": F(3, 5),     # B_2, B_3, B_4 right
    }),
    # d_4 = 0.4: O_4 is not where the common normal of z_4 and z_5 meets z_4
    "ex6_puma_d_off": ("test_puma560_dh_table", ["B_5", "d_4 is off by 0.03307 m"], {
        "test_puma560_dh_table": F(3, 5),
    }),
    # the standard table's (α_i, a_i, d_i, θ_i) in the modified columns
    "ex6_puma_standard_dh": ("test_puma560_dh_table", ["B_2", "standard-DH row"], {
        "test_puma560_dh_table": F(0, 5),
    }),
}


def _parse_checks() -> dict[str, dict]:
    """The checks, read from their source with ``ast`` (importing them needs the plugin's
    markers): {function name: {"title", "doc", "points", "hidden", "exercise"}}."""
    checks = {}
    for module in CHECK_MODULES:
        tree = ast.parse((CHECKS_DIR / f"{module}.py").read_text(encoding="utf-8"))
        exercise = None
        for node in tree.body:
            if isinstance(node, ast.Assign) and [t.id for t in node.targets] == ["pytestmark"]:
                exercise = ast.literal_eval(node.value.args[0])
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test_"):
                marks = {}
                for dec in node.decorator_list:
                    call = dec if isinstance(dec, ast.Call) else None
                    attr = (call.func if call else dec).attr
                    marks[attr] = [ast.literal_eval(a) for a in call.args] if call else []
                doc = ast.get_docstring(node)
                korean = next((ast.literal_eval(k.value) for dec in node.decorator_list
                               if isinstance(dec, ast.Call) and dec.func.attr == "title"
                               for k in dec.keywords if k.arg == "ko"), None)
                checks[node.name] = {"title": doc.splitlines()[0].rstrip("."), "doc": doc,
                                     "title_ko": korean, "points": marks.get("points"),
                                     "hidden": "hidden" in marks, "exercise": exercise}
    return checks


PARSED = _parse_checks()
#: {the name the plugin gives a check (its docstring's first line): its function name}
CHECKS = {c["title"]: name for name, c in PARSED.items()}
#: the same for the Korean names (the ``title(ko=…)`` marker)
CHECKS_KO = {c["title_ko"]: name for name, c in PARSED.items()}


@pytest.fixture(scope="module")
def graded(tmp_path_factory):
    """{submission name: {check function: CheckResult}}, every submission graded once."""
    folder = tmp_path_factory.mktemp("submissions")
    reference = SOLUTION.read_text(encoding="utf-8")
    paths = [SOLUTION, *UNUSUAL]
    for wrong in [*WRONG_FILES, *VARIANTS]:
        path = folder / wrong.name
        path.write_text(reference + "\n\n" + wrong.read_text(encoding="utf-8"), encoding="utf-8")
        paths.append(path)
    results = grade_class(paths, jobs=2)
    out = {}
    for path, result in zip(paths, results, strict=True):
        assert result.error is None, f"{path.name}: {result.error}"
        out[path.stem] = {CHECKS[c.name]: c for c in result.checks}
    return out


def _exercises_of(path: Path) -> list[int]:
    """The exercises whose functions the wrong file (alone, without the reference) defines."""
    defined = {n.name for n in ast.parse(path.read_text(encoding="utf-8")).body
               if isinstance(n, ast.FunctionDef)}
    return sorted(n for n, funcs in exercise_functions(CHECKS_DIR).items() if funcs & defined)


@pytest.fixture(scope="module")
def graded_ko(tmp_path_factory):
    """{wrong file: {check function: CheckResult}} in Korean, the grader's default language:
    each wrong file appended to the reference, graded on the exercises of the functions it
    replaces (the English side is :func:`graded`)."""
    folder = tmp_path_factory.mktemp("korean")
    reference = SOLUTION.read_text(encoding="utf-8")
    by_exercises: dict[tuple[int, ...], list[Path]] = {}
    for wrong in WRONG_FILES:
        path = folder / wrong.name
        path.write_text(reference + "\n\n" + wrong.read_text(encoding="utf-8"), encoding="utf-8")
        by_exercises.setdefault(tuple(_exercises_of(wrong)), []).append(path)
    out = {}
    for exercises, paths in by_exercises.items():
        for path, result in zip(paths, grade_class(paths, jobs=2, exercises=exercises,
                                                   lang="ko"), strict=True):
            assert result.error is None, f"{path.name}: {result.error}"
            out[path.stem] = {CHECKS_KO[c.name]: c for c in result.checks}
    return out


HANGUL = re.compile("[가-힣]")


# the first case's setup grades the whole corpus in Korean (about 1.5 min on a quiet machine,
# over 5 on a slow one): a hang still fails with a stack, a slow machine does not
@pytest.mark.timeout(900)
@pytest.mark.parametrize("name", sorted(WRONG))
def test_the_wrong_corpus_is_told_its_mistake_in_korean_too(graded, graded_ko, name):
    """Oracle: the message catalogs (tests/grading/feedback_match.py). Graded in Korean, each
    check of the wrong file scores what it scores in English; the English feedback names a
    mistake of the diagnosis (an English finding, after "Likely mistake:"), and the Korean
    feedback of the same check names the same one in Korean (after "추정되는 실수:"), with none
    of the English labels."""
    named = 0
    for func, k in graded_ko[name].items():
        e = graded[name][func]
        assert (k.score, k.status) == (e.score, e.status), func
        if e.passed or e.hidden:
            continue
        assert HANGUL.search(k.name) and HANGUL.search(k.output), (k.name, k.output)
        for label in ("Expected:", "Received:", "Likely mistake:", "cases passed"):
            assert label not in k.output, f"{name}, {k.name}: {label!r} in\n{k.output}"
        english = findings(e.output, "en")
        if "Likely mistake:" in e.output:
            assert english, f"{name}, {e.name}: no finding of the catalog in\n{e.output}"
            assert "추정되는 실수:" in k.output, k.output
        missing = [key for key in sorted(english)
                   if not template_regex(catalog("ko")[key]).search(k.output)]
        assert not missing, f"{name}, {e.name}: {missing} not in the Korean feedback\n{k.output}"
        named += bool(english)
    assert named, f"{name}: no check names the mistake"


# ---------------------------------------------------------------------------------------------
# the checks themselves
# ---------------------------------------------------------------------------------------------


def test_every_check_has_points_an_exercise_and_a_title():
    """Oracle: the plugin's requirements (points, an exercise, a one-line title) and the
    exercises' totals, 10/23/6/6/11/12 = 68."""
    points, hidden = {}, {}
    for name, check in PARSED.items():
        assert check["points"] is not None and len(check["points"]) == 1, name
        assert check["points"][0] > 0, name
        n = check["exercise"]
        assert name.startswith("test_") and n in (1, 2, 3, 4, 5, 6), name
        points[n] = points.get(n, 0) + check["points"][0]
        hidden[n] = hidden.get(n, 0) + check["hidden"]
        lines = check["doc"].splitlines()
        assert lines[0].endswith(".") and len(lines[0]) <= 90, name
        assert len(lines) == 1 or lines[1] == "", f"{name}: the title is one line"
    assert points == {1: 10, 2: 23, 3: 6, 4: 6, 5: 11, 6: 12}
    # exercise 6 has no hidden check of its own: hidden robots come from --hidden-dir
    assert all(1 <= k <= 2 for n, k in hidden.items() if n != 6), hidden
    assert len(CHECKS) == len(PARSED), "two checks share a title"


def test_the_reference_scores_full_marks_on_every_check(graded):
    """Oracle: the reference solution is correct, so every case of every check passes and counts."""
    results = graded["solution"]
    assert set(results) == set(CHECKS.values())
    for name, check in results.items():
        assert check.passed and check.score == check.points, f"{name}: {check.output}"
        assert check.output.startswith("All ") and "cases passed" in check.output


@pytest.mark.parametrize("name", [p.stem for p in (*UNUSUAL, *VARIANTS)])
def test_correct_but_unusual_submissions_score_full_marks(graded, name):
    """Oracle: these submissions are correct (lists and math, float32 results, an own
    ValueError)."""
    for check_name, check in graded[name].items():
        assert check.score == check.points, f"{name}, {check_name}: {check.output}"


def test_every_wrong_submission_is_in_the_table():
    """Oracle: the files of wrong/; each needs its derived expectation in WRONG."""
    assert {p.stem for p in WRONG_FILES} == set(WRONG)


@pytest.mark.parametrize("name", sorted(WRONG))
def test_a_wrong_submission_scores_exactly_what_its_cases_earn_and_is_told_why(graded, name):
    """Oracle: the share of each check derived by hand from its cases (the table WRONG and its
    comments); the feedback of the check aimed at the mistake must name it."""
    aimed, words, shares = WRONG[name]
    results = graded[name]
    assert aimed in shares and set(shares) <= set(results)
    expected = {check: round(float(r.points * shares.get(check, 1)), 6)
                for check, r in results.items()}
    assert {check: r.score for check, r in results.items()} == expected
    # a check passes exactly when it keeps full marks
    assert {c for c, r in results.items() if not r.passed} == \
        {c for c in results if shares.get(c, 1) != 1}
    feedback = results[aimed].output
    assert "Likely mistake:" in feedback or words[0] in feedback
    for word in words:
        assert word in feedback, f"{name}: {word!r} not in the feedback of {aimed}:\n{feedback}"


@pytest.mark.parametrize(("name", "frame"), [("table_alpha_sign", "B2"), ("standard_dh", "B2"),
                                             ("swapped_a_d", "B3"), ("links_not_chained", "B3")])
def test_rrr_frames_names_the_first_frame_that_differs(graded, name, frame):
    """Oracle: the mistake's definition tells which frame B_k it breaks first."""
    feedback = graded[name]["test_rrr_frames"].output
    assert f"First frame that differs: {frame}\n" in feedback


def test_failed_value_cases_state_the_tolerance(graded):
    """Oracle: answers.TOL, the tolerance the feedback must state."""
    feedback = graded["standard_dh"]["test_dh_link_transform"].output
    assert f"tolerance {answers.TOL:g}" in feedback
    assert "Max error" in feedback


def test_each_exercise_graded_alone_scores_full_marks():
    """Oracle: the reference solution; --exercise N selects only that exercise's checks.

    (The time this takes is measured by benchmarks/bench_grade.py, never asserted here.)
    """
    for exercise in (1, 2, 3, 4, 5):
        result = grade(SOLUTION, exercises=[exercise])
        assert result.full_marks
        assert {c.exercise for c in result.checks} == {exercise}


def test_the_answer_key_is_deterministic_and_agrees_with_the_lab():
    """The models the checks read agree with the lab's own math (MuJoCo vs formulas, 1e-12)."""
    assert np.array_equal(answers.rng("x").uniform(size=3), answers.rng("x").uniform(size=3))
    q = answers.rng("agree").uniform(-math.pi, math.pi, (5, 3))
    elementary = answers.site_poses("elementary", ["X", "Y", "Z"], q)[..., :3, :3]
    for k, (a, b, c) in enumerate(q):
        assert np.allclose(elementary[k], [rot_x(a), rot_y(b), rot_z(c)], atol=1e-12)
    assert np.allclose(answers.gimbal_orientation("zxz", q), matrix_from_euler_zxz(*q.T),
                       atol=1e-12)
    assert np.allclose(answers.gimbal_orientation("xyz", q), matrix_from_cardan_xyz(*q.T),
                       atol=1e-12)
    for l, l3 in ((0.4, 0.3), (0.7, 0.25)):
        D = answers.rrr_poses(q, l, l3)
        chain = rrr(l=l, l3=l3)
        assert np.allclose(D[:, :4], chain.frames(q), atol=1e-12)
        assert np.allclose(D[:, 4], chain.fk(q), atol=1e-12)
    assert np.allclose(answers.dh_link_pose(-math.pi / 2, 0.3, 0.2, 0.7),
                       modified_dh_transform(-math.pi / 2, 0.3, 0.2, 0.7), atol=1e-12)
    J = answers.gimbal_body_jacobian("zxz", q[0])
    rates = euler_zxz_rates(q[0], [0.1, -0.2, 0.3])
    assert np.allclose(J @ rates, [0.1, -0.2, 0.3], atol=1e-12)


def test_a_float32_result_is_within_the_tolerance_and_a_real_mistake_far_outside():
    """Oracle: float32 rounding (about 6e-8) against the tolerance 1e-6."""
    R = matrix_from_euler_zxz(0.3, 1.2, -2.0)
    assert answers.close(R.astype(np.float32), R)
    assert not answers.close(R.T, R)
    assert not answers.close(R[:2], R)           # the shape matters
    assert not answers.close(np.full((3, 3), np.nan), R)


# ---------------------------------------------------------------------------------------------
# diagnose() on direct inputs: the oracle is the mistake model itself
# ---------------------------------------------------------------------------------------------

A, B, C = 0.7, 1.1, -0.4          # generic angles: no mistake model coincides with another
H = math.pi / 2


def _says(func, args, got, expected, *words):
    message = diagnose(func, args, got, expected)
    assert message is not None, f"{func}: no diagnosis"
    for word in words:
        assert word in message, f"{word!r} not in {message!r}"
    return message


@pytest.mark.parametrize(("func", "elementary"), [("rot_x", rot_x), ("rot_y", rot_y),
                                                  ("rot_z", rot_z)])
def test_elementary_mistakes(func, elementary):
    """Oracle: each mistake model, built here from its definition."""
    right = elementary(A)
    _says(func, (A,), right.T, right, "transpose", "active vs passive")
    _says(func, (A,), elementary(np.radians(A)), right, "degrees", "np.radians")
    _says(func, (A,), elementary(np.degrees(A)), right, "degrees", "np.degrees")
    other = rot_z if elementary is not rot_z else rot_x
    _says(func, (A,), other(A), right, "instead of")
    _says(func, (A,), 1.01 * right, right, "not orthonormal")
    assert diagnose(func, (A,), right, right) is None


def test_the_transpose_of_rot_z_is_named_as_in_the_lecture():
    """Oracle: the lecture's wording of the active A_z(γ)."""
    assert diagnose("rot_z", (A,), rot_z(A).T, rot_z(A)) == (
        "Your matrix is the transpose of the expected one: active vs passive — the lecture's "
        "A_z(γ) has −sin γ in row 1, column 2.")


@settings(max_examples=40, deadline=None)
@given(st.floats(0.05, math.pi - 0.05), st.sampled_from([1.0, -1.0]))
def test_a_transposed_rotation_is_named_at_any_angle(angle, sign):
    """Oracle: the transpose, at any angle where it differs from the matrix."""
    right = rot_y(sign * angle)
    assert "transpose" in diagnose("rot_y", (sign * angle,), right.T, right)


def test_euler_matrix_mistakes():
    """Oracle: each mistake model, built here from its definition."""
    right = matrix_from_euler_zxz(A, B, C)
    args = (A, B, C)
    _says("matrix_from_euler_zxz", args, right.T, right, "transpose", "errata.md#e3")
    _says("matrix_from_euler_zxz", args, rot_z(C) @ rot_x(B) @ rot_z(A), right,
          "reverse order", "A_z(φ) A_x(ϑ) A_z(ψ)")
    _says("matrix_from_euler_zxz", args, rot_z(A) @ rot_y(B) @ rot_z(C), right, "Z-Y-Z",
          "sequence")
    _says("matrix_from_euler_zxz", args, rot_x(A) @ rot_y(B) @ rot_z(C), right, "X-Y-Z")
    _says("matrix_from_euler_zxz", args, rot_z(A) @ rot_y(B) @ rot_x(C), right, "Z-Y-X")
    _says("matrix_from_euler_zxz", args, matrix_from_euler_zxz(*np.radians(args)), right,
          "degrees")
    _says("matrix_from_euler_zxz", args, rot_z(A).T @ rot_x(B) @ rot_z(C).T, right,
          "A_z is transposed", "rot_z")
    two = _says("matrix_from_euler_zxz", args, (rot_z(C) @ rot_y(B) @ rot_z(A)), right,
                "Two mistakes", "Z-Y-Z", "reverse order")
    assert two.startswith("Two mistakes: ")
    assert diagnose("matrix_from_euler_zxz", args, right, right) is None


def test_cardan_matrix_mistakes():
    """Oracle: each mistake model, built here from its definition."""
    right = matrix_from_cardan_xyz(A, B, C)
    args = (A, B, C)
    _says("matrix_from_cardan_xyz", args, right.T, right, "transpose", "errata.md#e5")
    _says("matrix_from_cardan_xyz", args, rot_z(C) @ rot_y(B) @ rot_x(A), right,
          "reverse order", "A_z(γ) A_y(β) A_x(α)")
    _says("matrix_from_cardan_xyz", args, rot_x(A) @ rot_y(np.radians(B)) @ rot_z(C), right,
          "A_y", "degrees", "rot_y")


def test_euler_from_matrix_mistakes():
    """Oracle: each mistake model, built here from its definition."""
    R = matrix_from_euler_zxz(A, B, C)
    f = "euler_zxz_from_matrix"
    # the angles of Rᵀ, of the reverse product, in degrees, of another sequence
    _says(f, (R,), np.array([-C, -B, -A]) % (2 * np.pi), R, "Rᵀ", "errata.md#e3")
    _says(f, (R,), np.array([C, B, A]), R, "reverse order")
    _says(f, (R,), np.degrees([A, B, C]), R, "degrees")
    Rzyz = rot_z(A) @ rot_y(B) @ rot_z(C)
    _says(f, (Rzyz,), np.array([A, B, C]), Rzyz, "Z-Y-Z")
    # the same matrix from the root with sin ϑ < 0: right matrix, ϑ out of range
    _says(f, (R,), np.array([A + math.pi, -B, C + math.pi]), R, "outside [0, π]")
    # singular matrices: arbitrary angles that do not reproduce R
    R0 = matrix_from_euler_zxz(0.7, 0.0, 0.4)
    _says(f, (R0,), np.array([math.pi, 0.0, 0.0]), R0, "singular", "ψ + φ", "φ = 0")
    Rpi = matrix_from_euler_zxz(0.7, math.pi, 0.4)
    _says(f, (Rpi,), np.array([0.1, math.pi, 0.2]), Rpi, "ψ − φ")
    assert diagnose(f, (R,), np.array([A, B, C]), R) is None
    assert "shape" in diagnose(f, (R,), np.array([A, B]), R)


def test_euler_rates_mistakes():
    """Oracle: each mistake model, built here from its definition."""
    angles, omega = np.array([A, B, C]), np.array([0.3, -0.5, 0.2])
    right = euler_zxz_rates(angles, omega)
    f = "euler_zxz_rates"
    _says(f, (angles, omega), right[::-1], right, "reverse order", "(φ̇, ϑ̇, ψ̇)", "errata.md#e4")
    A_IK = matrix_from_euler_zxz(*angles)
    _says(f, (angles, omega), euler_zxz_rates(angles, A_IK.T @ omega), right, "body frame K")
    _says(f, (angles, omega), euler_zxz_rates(np.radians(angles), omega), right, "degrees")
    assert diagnose(f, (angles, omega), right, right) is None


def test_homogeneous_mistakes():
    """Oracle: each mistake model, built here from its definition."""
    A_, r = matrix_from_euler_zxz(A, B, C), np.array([0.1, -0.2, 0.3])
    right = homogeneous(A_, r)
    _says("homogeneous", (A_, r), right.T, right, "transpose", "last column")
    bottom = right.copy()
    bottom[3] = 0.0
    _says("homogeneous", (A_, r), bottom, right, "bottom row must be [0 0 0 1]")
    _says("homogeneous", (A_, r), homogeneous(A_.T, r), right, "transpose of A")
    inverse = homogeneous(A_.T, -A_.T @ r)
    _says("invert_homogeneous", (right,), homogeneous(A_.T, -r), inverse, "−Aᵀ r, not −r")
    _says("invert_homogeneous", (right,), right.T, inverse, "transposed the whole 4×4")
    _says("invert_homogeneous", (right,), homogeneous(A_.T, A_.T @ r), inverse, "minus sign")
    _says("invert_homogeneous", (right,), homogeneous(A_, -r), inverse, "only negated r")
    assert diagnose("invert_homogeneous", (right,), inverse, inverse) is None


def test_dh_link_mistakes():
    """Oracle: each mistake model, built here from lab.dh's two conventions."""
    alpha, a, d, theta = -0.9, 0.3, 0.2, 0.6
    args = (alpha, a, d, theta)
    right = modified_dh_transform(*args)
    f = "dh_link_transform"
    _says(f, args, standard_dh_transform(theta, d, a, alpha), right, "standard DH", "Spong")
    _says(f, args, modified_dh_transform(alpha, d, a, theta), right, "swapped a and d")
    _says(f, args, modified_dh_transform(-alpha, a, d, theta), right, "sign of α")
    _says(f, args, modified_dh_transform(alpha, a, d, -theta), right, "sign of θ")
    _says(f, args, modified_dh_transform(np.radians(alpha), a, d, np.radians(theta)), right,
          "degrees")
    _says(f, args, standard_dh_transform(theta, a, d, alpha), right, "Two mistakes",
          "standard DH", "swapped a and d")
    _says(f, args, right.T, right, "transpose")
    assert diagnose(f, args, right, right) is None


def test_rrr_table_mistakes():
    """Oracle: each mistake model, built here from the lecture's table."""
    l = 0.4
    right = np.array([[0, 0, 0, 0], [-H, 0, 0, 0], [0, l, 0, 0]])
    f = "rrr_dh_table"
    _says(f, (l,), right * [[-1, 1, 1, 1]], right, "sign of α_1")
    _says(f, (l,), right[:, [0, 2, 1, 3]], right, "a and d are swapped")
    _says(f, (l,), np.array([[0, 0, 0, 0], [-90, 0, 0, 0], [0, l, 0, 0]]), right, "degrees")
    _says(f, (l,), np.array([[-H, 0, 0, 0], [0, l, 0, 0], [0, 0, 0, 0]]), right,
          "standard DH numbering")
    assert diagnose(f, (l,), right, right) is None


def _frames(rows, q, convention="modified"):
    return Chain(rows, convention=convention).frames(q)


def test_rrr_frame_mistakes():
    """Oracle: each mistake model, built here with lab.dh's Chain."""
    q, l = np.array([A, B, C]), 0.4
    rows = list(rrr(l=l).rows)
    right = _frames(rows, q)
    f = "rrr_frames"
    _says(f, (q, l), _frames(rows, q, "standard"), right, "standard DH")
    flipped = [rows[0], DHRow(alpha=H), rows[2]]
    _says(f, (q, l), _frames(flipped, q), right, "sign of α_1")
    swapped = [rows[0], rows[1], DHRow(d=l)]
    _says(f, (q, l), _frames(swapped, q), right, "swapped a and d")
    _says(f, (q, l), _frames(rows, np.radians(q)), right, "degrees")
    links = Chain(rows).link_transforms(q)
    _says(f, (q, l), np.concatenate([np.eye(4)[None], links]), right, "link transforms")
    backwards = [np.eye(4)]
    for L in links:
        backwards.append(L @ backwards[-1])
    _says(f, (q, l), np.array(backwards), right, "reverse order")
    _says(f, (q, l), right[1:], right, "four frames")
    assert diagnose(f, (q, l), right, right) is None


def test_rrr_tool_mistakes():
    """Oracle: each mistake model, built here with lab.robots.rrr."""
    q, l, l3 = np.array([A, B, C]), 0.4, 0.3
    chain = rrr(l=l, l3=l3)
    right = chain.fk(q)[:3, 3]
    D_03 = chain.frames(q)[3]
    f = "rrr_tool_point"
    _says(f, (q, l, l3), D_03[:3, 3], right, "tool offset is missing", "errata.md#e9")
    _says(f, (q, l, l3), D_03[:3, 3] + D_03[:3, :3] @ [0, 0, l3], right,
          "along x_3, not along z_3")
    _says(f, (q, l, l3), D_03[:3, 3] + [l3, 0, 0], right, "rotated into B_0")
    _says(f, (q, l, l3), rrr(l=l3, l3=l).fk(q)[:3, 3], right, "swapped l and l3")
    standard = Chain(rrr(l=l).rows, convention="standard").frames(q)[3]
    _says(f, (q, l, l3), standard[:3, 3] + standard[:3, :3] @ [l3, 0, 0], right, "standard DH")
    assert diagnose(f, (q, l, l3), right, right) is None
    assert diagnose(f, (q, l, l3), right + np.array([0.05, -0.3, 0.2]), right) is None


def test_is_rotation_matrix_mistakes():
    """Oracle: the matrices' defects, known by construction."""
    R = matrix_from_euler_zxz(A, B, C)
    f = "is_rotation_matrix"
    _says(f, (np.diag([1.0, 1.0, -1.0]),), True, False, "det R = −1")
    _says(f, (1.01 * R,), True, False, "not orthonormal")
    _says(f, (R,), False, True, "tolerance", "never with ==")
    assert diagnose(f, (R,), True, True) is None


def test_generic_findings_and_robustness():
    """Oracle: the defects built here; diagnose never raises."""
    R = rot_x(A)
    _says("rot_x", (A,), np.eye(4), R, "shape (4, 4)")
    _says("rot_x", (A,), np.full((3, 3), np.nan), R, "NaN")
    wrong_entry = R.copy()
    wrong_entry[1, 2] *= -1
    _says("rot_x", (A,), wrong_entry, R, "not orthonormal", "row 2, column 3")
    # diagnose never raises: unknown functions, odd values, bad arguments
    assert diagnose("no_such_function", (), np.eye(3), np.eye(3)) is None
    assert diagnose("rot_x", ("not a number",), np.eye(4), R) is None   # the handler fails
    assert "not an array of numbers" in diagnose("rot_x", (A,), "text", R)
    assert diagnose("rrr_frames", (None, None), np.zeros((4, 4, 4)), np.zeros((4, 4, 4))) is None


# ---------------------------------------------------------------------------------------------
# exercise 6: frame assignment, graded by lab.assignment against MuJoCo's joint axes
# ---------------------------------------------------------------------------------------------


def test_exercise_6_graded_alone_scores_full_marks_for_three_different_correct_tables(tmp_path):
    """Oracle: lab.assignment's rule (MuJoCo's joint axes): the reference's tables, the textbook's
    (Spong's SCARA and Stanford tables to modified, flipped axes) in lists_math.py and float32
    tables each earn all 12 points of exercise 6, and only exercise 6 is graded."""
    for path in (SOLUTION, *UNUSUAL):
        result = grade(path, exercises=[6])
        assert {c.exercise for c in result.checks} == {6}
        assert result.full_marks, [(c.name, c.output) for c in result.checks]
        assert sum(c.points for c in result.checks) == 12


def test_exercise_6_a_constant_table_earns_nothing(tmp_path):
    """Oracle: the plugin's rule (a lone pass, or passes of one answer, earn nothing): zeros of
    the right shapes, and the PUMA's table returned for the Stanford arm (both 6 rows), score 0."""
    path = tmp_path / "constant.py"
    path.write_text(SOLUTION.read_text(encoding="utf-8") + """

def scara_dh_table():
    return np.zeros((4, 4))


def stanford_dh_table():
    return puma560_dh_table()


def puma560_dh_table():
    return np.zeros((6, 4))
""", encoding="utf-8")
    result = grade(path, exercises=[6])
    assert {c.name: c.score for c in result.checks} == {c.name: 0 for c in result.checks}


def test_diagnose_names_the_ex6_mistakes_and_not_a_correct_table():
    """Oracle: lab.assignment's rule against MuJoCo (diagnose's ex6 handler): a PUMA table with
    a_3 and d_4 swapped is named, Craig's table is not."""
    craig = [[0, 0, 0, 0], [-math.pi / 2, 0, 0, 0], [0, 0.4318, 0.14909, 0],
             [-math.pi / 2, 0.02032, 0.43307, 0], [math.pi / 2, 0, 0, 0], [-math.pi / 2, 0, 0, 0]]
    swapped = [list(r) for r in craig]
    swapped[3][1], swapped[3][2] = 0.43307, 0.02032
    assert diagnose("puma560_dh_table", ("puma560",), craig, None) is None
    message = diagnose("puma560_dh_table", ("puma560",), swapped, None)
    assert message.startswith("Frame B_4:") and "a and d swapped in row 4" in message


def test_a_hidden_robot_is_graded_by_the_documented_pattern(tmp_path):
    """Oracle: lab.assignment's docstring pattern and MuJoCo: an instructor's hidden check for
    the planar 3R (models/planar_rrr.xml, as if it were new) gives Craig's table full marks and
    a table with a_2 = 0.3 (not 0.4) only its frame B_2 (a lone pass: 0)."""
    from lab.robots import model_file

    hidden = tmp_path / "hidden"
    hidden.mkdir()
    (hidden / "test_ex6_hidden_robot.py").write_text(f'''
import pytest
from lab.assignment import grade_table

pytestmark = pytest.mark.exercise(6)


def _grade(student, cases, func, model):
    grade_table(student, cases, func, model, tol=1e-6)


@pytest.mark.hidden
@pytest.mark.points(2)
def test_planar_dh_table(student, cases):
    """planar_dh_table() places every frame on the hidden robot's joint axes."""
    _grade(student, cases, "planar_dh_table", {str(model_file("planar_rrr"))!r})
''', encoding="utf-8")
    scores = {}
    for label, a2 in (("right", 0.4), ("wrong", 0.3)):
        path = tmp_path / f"{label}.py"
        path.write_text(SOLUTION.read_text(encoding="utf-8") + f'''

def planar_dh_table():
    return [[0, 0, 0, 0], [0, 0.5, 0, 0], [0, {a2}, 0, 0]]
''', encoding="utf-8")
        result = grade(path, exercises=[6], hidden_dir=hidden)
        scores[label] = {c.name: c.score for c in result.checks}
    name = "planar_dh_table() places every frame on the hidden robot's joint axes"
    assert scores["right"][name] == 2 and scores["wrong"][name] == 0
    assert sum(scores["right"].values()) == 14
