"""English: the exercise checks' feedback (lab/grading/checks: answers.py and test_ex*.py)."""

MESSAGES = {
    # -- answers.py: every value case
    "checks.tolerance": "tolerance {tol} (absolute, per entry)",
    "checks.max_error": "Max error {err} > {tol}.",
    "checks.shape": "Shape {shape}, expected {expected}.",
    "checks.not_finite": "Not finite.",
    "checks.versus": "{a} vs {b}",
    # -- exercise 1: elementary rotations, is_rotation_matrix
    "checks.ex1.shapes": "Expected 3×3 matrices; got shapes {a} and {b}.",
    "checks.ex1.not_rotation": "AᵀA − I up to {gram}, det A = {det}: a rotation needs AᵀA = I "
                               "and det A = +1 ({tol}).",
    "checks.ex1.property_only": "AᵀA = I and det A = +1 hold, but A is not MuJoCo's {func}: a "
                                "property counts only together with the right matrix.",
    "checks.ex1.inverse": "A(−x) must equal A(x)ᵀ, the inverse rotation ({tol}).",
    "checks.ex1.inverse_only": "A(−x) = A(x)ᵀ holds, but the matrices are not MuJoCo's: a "
                               "property counts only together with the right matrices.",
    "checks.ex1.one_bool": "Return one True or False (e.g. np.allclose, not np.isclose).",
    "checks.ex1.rotation_rule": "A rotation matrix is orthonormal (RᵀR = I, to a tolerance of "
                                "about 1e-9) with det R = +1.",
    "checks.ex1.class_rotations": "rotations",
    "checks.ex1.class_others": "other matrices",
    "checks.ex1.matrix.identity": "the identity",
    "checks.ex1.matrix.site": "a MuJoCo site orientation",
    "checks.ex1.matrix.half_turn": "a half turn, diag(1, −1, −1)",
    "checks.ex1.matrix.off_1e-12": "a rotation off by 1e-12 (within the tolerance)",
    "checks.ex1.matrix.scaled": "a rotation scaled by 1.001",
    "checks.ex1.matrix.reflection": "a reflection, diag(1, 1, −1) (det −1)",
    "checks.ex1.matrix.minus": "−R of a rotation R (det −1)",
    "checks.ex1.matrix.bumped": "a rotation with one entry changed by 0.01",
    "checks.ex1.matrix.shear": "a shear",
    "checks.ex1.matrix.zero": "the zero matrix",
    "checks.ex1.matrix.off_1e-4": "a rotation off by 1e-4",
    "checks.ex1.matrix.cyclic": "a cyclic permutation (det +1)",
    "checks.ex1.matrix.swap": "a swap of x and y (det −1)",
    # -- exercise 3: homogeneous transforms
    "checks.ex3.inverse_is": "The inverse of ^{j} D_{i} is ^{i} D_{j}, the pose of {j} seen from "
                             "{i}",
    "checks.ex3.identity": "D · D⁻¹ must be I ({tol}).",
    "checks.ex3.identity_only": "D · D⁻¹ = I holds, but D⁻¹ is not MuJoCo's pose: the property "
                                "counts only together with the right value.",
    "checks.ex3.product": "D · invert_homogeneous(D) for D = ^{j} D_{i}",
    # -- exercise 5: the RRR
    "checks.ex5.table_as_chain": "your table as a DH chain at q = {q}, l = {l}",
    "checks.ex5.not_a_table": "Your table is not a 3×4 table of finite numbers.",
    "checks.ex5.table_frames": "The frames of your table differ from the MuJoCo model from "
                               "{frame} on ({tol}).",
    "checks.ex5.frames_before": "The frames before {frame} agree; ⁰D_{k} shown",
    "checks.ex5.your_D3": "your ⁰D_3",
    "checks.ex5.frames_shape": "Your frames have shape {shape}, not (4, 4, 4).",
    "checks.ex5.tool_rule": "⁰r_0P must be ⁰D_3 ³Z_P with ³r_3P = (l3, 0, 0) ({tol}).",
    "checks.ex5.tool_only": "Your point agrees with your ⁰D_3, but neither is the MuJoCo model's: "
                            "the consistency counts only together with the right point.",
}
