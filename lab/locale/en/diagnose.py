"""The grader's "Likely mistake: …" findings (lab.grading.diagnose), in English (``--lang en``).

Templates for :meth:`str.format` (literal braces doubled: ``α_{{i-1}}``); the same keys and
fields as ``lab/locale/ko/diagnose.py``. A finding is one part (``diagnose.one``) or two
(``diagnose.two``); the parts are clauses that the code never glues together otherwise.
"""

MESSAGES = {
    # ---- the entry point and how parts become a sentence
    "diagnose.not_numbers": "Your function returned something that is not an array of numbers.",
    "diagnose.not_finite": "Your result contains NaN or inf: look for a division by zero, or "
                           "arccos/arcsin of a value just outside [−1, 1] (clip it).",
    "diagnose.one": "{part}.",
    "diagnose.two": "Two mistakes: {first}; and {second}.",
    # ---- the lecture's active elementary matrices, as the feedback quotes them
    "diagnose.active.x": "A_x(α) has −sin α in row 2, column 3",
    "diagnose.active.y": "A_y(β) has +sin β in row 1, column 3 and −sin β in row 3, column 1",
    "diagnose.active.z": "A_z(γ) has −sin γ in row 1, column 2",
    # ---- units (the {angles} are one of the diagnose.angles.* phrases)
    "diagnose.angles.all": "the angles",
    "diagnose.angles.dh": "α and θ",
    "diagnose.angles.joints": "the joint angles q",
    "diagnose.unit.radians": "you treated {angles} as degrees (np.radians / math.radians "
                             "applied to them): they are already in radians",
    "diagnose.unit.degrees": "you fed degrees to cos/sin ({angles} converted with np.degrees): "
                             "np.cos and math.cos take radians, and the inputs are radians",
    # ---- rotation matrices: one elementary matrix or a product of three
    "diagnose.rot.axis": "you rotated about {wrong} instead of {right}: {active}",
    "diagnose.rot.sequence": "you used the {seq} sequence ({seq_product}) instead of the "
                             "lecture's {right_seq} sequence, ᴵA_K = {right}",
    "diagnose.rot.reverse": "you multiplied the rotations in the reverse order ({reversed}); "
                            "rotations about the moving axes multiply left to right in the "
                            "order they are applied: ᴵA_K = {right}",
    "diagnose.rot.passive_all": "your elementary matrices are the transposed (passive) ones: "
                                "build the product from the lecture's active A_x, A_y, A_z "
                                "({active})",
    "diagnose.rot.passive_one": "A_{axis} is transposed in your product (passive instead of "
                                "active, check your rot_{axis}): {active}",
    "diagnose.rot.radians_one": "your A_{axis} treats its angle as degrees (np.radians applied; "
                                "check your rot_{axis}): the angles are already in radians",
    "diagnose.rot.degrees_one": "your A_{axis} feeds degrees to cos/sin (np.degrees applied; "
                                "check your rot_{axis}): the angles are radians",
    "diagnose.rot.transpose": "your matrix is the transpose of the expected one: active vs "
                              "passive — the lecture's {active}",
    "diagnose.euler.transpose": "your matrix is the transpose of ᴵA_K: it is ᴷA_I, the matrix "
                                "the lecture prints (notebooks/errata.md#e3); return ᴵA_K = "
                                "A_z(ψ) A_x(ϑ) A_z(φ), whose columns are K's axes in I",
    "diagnose.cardan.transpose": "your matrix is the transpose of ᴵA_K: it is ᴷA_I, the "
                                 "lecture's passive form (notebooks/errata.md#e5); return "
                                 "ᴵA_K = A_x(α) A_y(β) A_z(γ)",
    # ---- angles from a matrix (Euler Z-X-Z and Cardan X-Y-Z)
    "diagnose.from_matrix.shape": "return the three angles {names}, shape (3,); you returned "
                                  "shape {shape}",
    "diagnose.from_matrix.degrees": "you returned degrees: return the angles in radians",
    "diagnose.from_matrix.sequence": "your angles are those of the {seq} sequence "
                                     "({seq_product}); the lecture's sequence is {right_seq}, "
                                     "ᴵA_K = {right}",
    "diagnose.euler.from_matrix.range": "Your angles reproduce R, but ϑ = {theta} is outside "
                                        "[0, π]: take the root with sin ϑ ≥ 0, ϑ = "
                                        "atan2(√(R13² + R23²), R33), and ψ, φ from it.",
    "diagnose.euler.from_matrix.transposed": "your angles reproduce Rᵀ, not R: you read them "
                                             "off the transpose (ᴷA_I, the matrix the lecture "
                                             "prints, notebooks/errata.md#e3); read them off "
                                             "ᴵA_K = A_z(ψ) A_x(ϑ) A_z(φ), whose third column "
                                             "is (sψ sϑ, −cψ sϑ, cϑ)",
    "diagnose.euler.from_matrix.reversed": "you returned the angles in the reverse order "
                                           "(φ, ϑ, ψ): return (ψ, ϑ, φ)",
    "diagnose.euler.from_matrix.singular": "R is singular (sin ϑ = 0, gimbal lock): only "
                                           "{kind} is determined, and atan2 of the vanishing "
                                           "entries R13, R23, R31, R32 gives arbitrary "
                                           "angles. Detect sin ϑ ≈ 0 (a tolerance, not == 0), "
                                           "set φ = 0 and take ψ = atan2(R21, R11).",
    "diagnose.cardan.from_matrix.range": "Your angles reproduce R, but β = {beta} is outside "
                                         "[−π/2, π/2]: take the root with cos β ≥ 0, β = "
                                         "atan2(R13, √(R11² + R12²)), and α, γ from it.",
    "diagnose.cardan.from_matrix.transposed": "your angles reproduce Rᵀ, not R: you read them "
                                              "off the transpose (ᴷA_I, the lecture's passive "
                                              "form, notebooks/errata.md#e5); read them off "
                                              "ᴵA_K = A_x(α) A_y(β) A_z(γ), whose third "
                                              "column is (sβ, −sα cβ, cα cβ)",
    "diagnose.cardan.from_matrix.reversed": "you returned the angles in the reverse order "
                                            "(γ, β, α): return (α, β, γ)",
    "diagnose.cardan.from_matrix.zxz": "you used the Z-X-Z (Euler) formulas: your angles are "
                                       "the Euler angles of R, A_z(α) A_x(β) A_z(γ) = R; the "
                                       "Cardan angles belong to ᴵA_K = A_x(α) A_y(β) A_z(γ), "
                                       "whose first row is (cβ cγ, −cβ sγ, sβ) and third "
                                       "column (sβ, −sα cβ, cα cβ)",
    "diagnose.cardan.from_matrix.singular": "R is singular (cos β = 0, gimbal lock): only "
                                            "{kind} is determined, and atan2 of the vanishing "
                                            "entries R11, R12, R23, R33 gives arbitrary "
                                            "angles. Detect cos β ≈ 0 (a tolerance, not == 0), "
                                            "set γ = 0 and take α = atan2(R32, R22).",
    # ---- angle rates from ω_K
    "diagnose.rates.radians": "You treated the angles as degrees (np.radians applied to them): "
                              "they are already in radians.",
    "diagnose.rates.degrees": "You fed degrees to cos/sin (the angles converted with "
                              "np.degrees): the inputs are radians.",
    "diagnose.euler.rates.reversed": "You returned the rates in the reverse order (φ̇, ϑ̇, ψ̇), "
                                     "the row order of the lecture's matrix "
                                     "(notebooks/errata.md#e4): return them in the order of "
                                     "the angles, (ψ̇, ϑ̇, φ̇).",
    "diagnose.euler.rates.world": "Your rates are those for ω expressed in the inertial frame "
                                  "I: ω_body is expressed in the body frame K "
                                  "(notebooks/errata.md#e4).",
    "diagnose.euler.rates.transposed": "Your rates use the transpose of the lecture's rate "
                                       "matrix.",
    "diagnose.euler.rates.transposed_reversed": "You used the transpose of the lecture's rate "
                                                "matrix, and returned (φ̇, ϑ̇, ψ̇) in the "
                                                "reverse order.",
    "diagnose.cardan.rates.reversed": "You returned the rates in the reverse order "
                                      "(γ̇, β̇, α̇): return them in the order of the angles, "
                                      "(α̇, β̇, γ̇).",
    "diagnose.cardan.rates.world": "Your rates are those for ω expressed in the inertial frame "
                                   "I: ω_body is expressed in the body frame K, ω_K = "
                                   "ᴵA_Kᵀ ω_I.",
    "diagnose.cardan.rates.zxz": "You used the Z-X-Z (Euler) rate formulas: the Cardan X-Y-Z "
                                 "rates are α̇ = (cγ ω_x − sγ ω_y)/cβ, β̇ = sγ ω_x + cγ ω_y, "
                                 "γ̇ = ω_z − sβ α̇, singular at cos β = 0, not at sin β = 0.",
    "diagnose.cardan.rates.transposed": "Your rates use the transpose of the rate matrix "
                                        "(α̇, β̇, γ̇) = M(β, γ) ω_K.",
    # ---- is_rotation_matrix
    "diagnose.is_rotation.not_orthonormal": "You accepted a matrix that is not orthonormal "
                                            "(max |RᵀR − I| = {gram}): test RᵀR = I with a "
                                            "small tolerance, e.g. 1e-9.",
    "diagnose.is_rotation.reflection": "You accepted an orthonormal matrix with det R = −1, a "
                                       "reflection: a rotation also needs det R = +1.",
    "diagnose.is_rotation.rejected": "You rejected a rotation matrix (max |RᵀR − I| = {gram}, "
                                     "det R = {det}): compare with a tolerance (e.g. "
                                     "np.allclose or 1e-9), never with ==, since "
                                     "floating-point rotations are orthonormal only to "
                                     "rounding.",
    # ---- homogeneous transforms
    "diagnose.homogeneous.transposed": "Your matrix is the transpose of the expected one: "
                                       "ʲr_ji goes in the last column and [0 0 0 1] is the "
                                       "bottom row.",
    "diagnose.homogeneous.bottom": "The bottom row must be [0 0 0 1]; yours is {row}.",
    "diagnose.homogeneous.block_transposed": "The rotation block of your matrix is the "
                                             "transpose of A: D = [[A, r], [0 0 0 1]].",
    "diagnose.invert.whole": "You transposed the whole 4×4 matrix: only the rotation block is "
                             "transposed, and the translation of the inverse is −Aᵀ r; the "
                             "bottom row stays [0 0 0 1].",
    "diagnose.invert.unrotated": "The translation of the inverse is −Aᵀ r, not −r: the origin "
                                 "must be rotated into the other frame too.",
    "diagnose.invert.not_transposed": "The translation of the inverse is −Aᵀ r, not −A r.",
    "diagnose.invert.sign": "The translation of the inverse is −Aᵀ r: you lost the minus sign.",
    "diagnose.invert.only_negated": "The rotation block of the inverse is Aᵀ (A⁻¹ = Aᵀ), and "
                                    "its translation −Aᵀ r: you only negated r.",
    "diagnose.invert.kept_a": "The rotation block of the inverse is Aᵀ (A⁻¹ = Aᵀ): you kept A.",
    # ---- DH link transforms, the RRR's table, frames and tool point
    "diagnose.dh.standard": "this is the standard DH matrix (Spong: Rot_z(θ) Trans_z(d) "
                            "Trans_x(a) Rot_x(α), the factors in the reverse order); the "
                            "lecture's link transform is the modified (Craig) one, "
                            "Rot_x(α_{{i-1}}) Trans_x(a_{{i-1}}) Rot_z(θ_i) Trans_z(d_i)",
    "diagnose.dh.swapped": "you swapped a and d: a_{{i-1}} is the distance along x_{{i-1}} (it "
                           "sits in row 1 of the last column), d_i the offset along z_i",
    "diagnose.dh.alpha_sign": "the sign of α is flipped (your Rot_x is the transpose of the "
                              "lecture's): Rot_x(α) = [[1, 0, 0], [0, cos α, −sin α], "
                              "[0, sin α, cos α]], so entry (2, 3) of the link transform is "
                              "−sin α_{{i-1}}",
    "diagnose.dh.theta_sign": "the sign of θ is flipped (your Rot_z is the transpose of the "
                              "lecture's): Rot_z(θ) has −sin θ in row 1, column 2",
    "diagnose.dh.transposed": "Your matrix is the transpose of the link transform: the "
                              "translation belongs in the last column.",
    "diagnose.table.rows": "(α_{{i-1}}, a_{{i-1}}, d_i, θ_i offset)",
    "diagnose.table.alpha_sign": "The sign of α_1 is flipped: B_2 is B_1 turned by α_1 = −π/2 "
                                 "about x_1, so row 2 of the lecture's table starts with −π/2.",
    "diagnose.table.swapped": "a and d are swapped: the columns are {rows}, and l is a_2, the "
                              "distance along x_2 (row 3, column 2).",
    "diagnose.table.degrees": "You wrote α in degrees: the table is in radians (−π/2, not −90).",
    "diagnose.table.shifted": "Your rows are shifted by one, the standard DH numbering (α_i, "
                              "a_i in row i): the lecture's modified table holds {rows} in row "
                              "i, starting with the row of joint 1, [0, 0, 0, 0].",
    "diagnose.table.standard_order": "Your columns are in the standard DH order (θ, d, a, α): "
                                     "the lecture's rows are {rows}.",
    "diagnose.rrr.standard": "this is the standard DH matrix (Spong: Rot_z(θ) Trans_z(d) "
                             "Trans_x(a) Rot_x(α), the factors in the reverse order); the "
                             "lecture's link transform is the modified (Craig) one, "
                             "Rot_x(α_{{i-1}}) Trans_x(a_{{i-1}}) Rot_z(θ_i) Trans_z(d_i) "
                             "(for every link)",
    "diagnose.rrr.alpha_sign": "the sign of α_1 is flipped: the lecture's table has α_1 = "
                               "−π/2 (row 2)",
    "diagnose.rrr.swapped": "you swapped a and d in row 3: l is a_2 (along x_2), not d_3",
    "diagnose.rrr.theta_sign": "the joint angles enter with the wrong sign (your Rot_z is the "
                               "transpose of the lecture's: Rot_z(θ) has −sin θ in row 1, "
                               "column 2)",
    "diagnose.rrr.links": "you returned the link transforms ⁱ⁻¹D_i; the frames are the chained "
                          "products ⁰D_i = ⁰D_1 ¹D_2 … ⁱ⁻¹D_i (⁰D_0 = I)",
    "diagnose.rrr.reverse": "you multiplied the link transforms in the reverse order "
                            "(¹D_2 ⁰D_1 …): chains multiply left to right, ⁰D_i = "
                            "⁰D_{{i-1}} ⁱ⁻¹D_i",
    "diagnose.rrr.three_frames": "Return four frames, ⁰D_0 (the identity), ⁰D_1, ⁰D_2, ⁰D_3: "
                                 "shape (4, 4, 4); you returned three.",
    "diagnose.tool.missing": "the tool offset is missing: you returned ⁰r_03, the origin of "
                             "B_3, which does not move with q_3 (notebooks/errata.md#e9); P "
                             "sits at ³r_3P = (l3, 0, 0) in B_3, so ⁰r_0P = ⁰r_03 + ⁰A_3 ³r_3P",
    "diagnose.tool.along_z": "the tool offset ³r_3P = (l3, 0, 0) lies along x_3, not along z_3",
    "diagnose.tool.along_y": "the tool offset ³r_3P = (l3, 0, 0) lies along x_3, not along y_3",
    "diagnose.tool.unrotated": "the tool offset must be rotated into B_0: ⁰r_0P = ⁰r_03 + "
                               "⁰A_3 ³r_3P, not ⁰r_03 + ³r_3P",
    "diagnose.tool.swapped": "you swapped l and l3: l = a_2 is the link between joints 2 and "
                             "3, l3 the tool offset along x_3",
    # ---- generic findings (what is wrong with a rotation or a homogeneous transform)
    "diagnose.sign.one": "the entry in row {row}, column {column} has the wrong sign",
    "diagnose.sign.many": "the entries at (row, column) {cells} have the wrong sign",
    "diagnose.what.matrix": "your matrix",
    "diagnose.what.block": "the rotation block",
    "diagnose.what.block_frame": "the rotation block (frame {frame})",
    "diagnose.generic.transpose": "{what} is the transpose of the expected one: active vs "
                                  "passive rotation matrices ({active})",
    "diagnose.generic.not_orthonormal": "{what} is not orthonormal (max |RᵀR − I| = {gram}), "
                                        "so it is no rotation; {signs}",
    "diagnose.generic.not_orthonormal_check": "{what} is not orthonormal (max |RᵀR − I| = "
                                              "{gram}), so it is no rotation: check each "
                                              "entry, and the signs of the sines, against the "
                                              "lecture's formula",
    "diagnose.generic.reflection": "{what} has det −1: it is orthonormal but a reflection, not "
                                   "a rotation (a rotation is orthonormal with det +1); "
                                   "{signs}",
    "diagnose.generic.reflection_check": "{what} has det −1: it is orthonormal but a "
                                         "reflection, not a rotation (a rotation is "
                                         "orthonormal with det +1); check the signs of the "
                                         "sines against the lecture's formula",
    "diagnose.generic.other_rotation": "{what} is a rotation, but not the expected one; "
                                       "{signs}",
    "diagnose.generic.shape": "Your result has shape {got}; expected shape {expected}.",
    "diagnose.generic.bottom": "The bottom row must be [0 0 0 1]; yours is {row}.",
    "diagnose.generic.bottom_frame": "The bottom row must be [0 0 0 1] (frame {frame}); yours "
                                     "is {row}.",
    # ---- exercise 6: the first wrong frame and lab.assignment's reason
    "diagnose.frame": "Frame B_{frame}: {reason}.",
}
