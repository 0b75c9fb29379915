"""The frame-assignment verdicts (lab.assignment: Verdict.reason, exercise 6's feedback), in
English (``--lang en``); the same keys and fields as ``lab/locale/ko/assignment.py``.

Fields: ``k`` is the frame (and row) number, ``prev`` = k − 1, ``row`` a row number.
"""

MESSAGES = {
    # ---- the diagnosed mistake of the first wrong frame (Verdict.reason)
    "assignment.standard_dh": "this is a standard-DH row (row {k}): in the modified convention "
                              "row {k} holds α_{prev}, a_{prev}, the twist and length of the "
                              "link before joint {k}, and ⁱ⁻¹D_i = Rot_x(α_{{i-1}}) "
                              "Trans_x(a_{{i-1}}) Rot_z(θ_i) Trans_z(d_i)",
    "assignment.alpha_sign": "α_{r} has the wrong sign (row {row}): α_{r} is the angle from "
                             "z_{r} to z_{next} about x_{r}, by the right-hand rule",
    "assignment.a_sign": "a_{prev} has the wrong sign (row {k}): a_{prev} is measured along "
                         "x_{prev}, from z_{prev} to z_{k}",
    "assignment.swapped_a_d": "a and d swapped in row {k}: a_{prev} is along x_{prev} (the "
                              "common normal), d_{k} along z_{k}",
    "assignment.theta_offset": "x_{prev} is not along the common normal of z_{prev} and z_{k}: "
                               "θ_{prev} needs {offset} more (a missing θ offset in row "
                               "{prev}?)",
    "assignment.a_off": "a_{prev} is off (row {k}): z_{k} is {right} m from z_{prev} along "
                        "x_{prev}, not {given} m",
    "assignment.d_off": "d_{prev} is off by {delta} m (row {prev}): O_{prev} must be where the "
                        "common normal of z_{prev} and z_{k} meets z_{prev}",
    "assignment.not_parallel": "z_{k} is not on joint {k}'s axis: it is not parallel to it but "
                               "{angle}° apart (α_{prev}?)",
    "assignment.parallel_offset": "z_{k} is not on joint {k}'s axis: it is parallel but "
                                  "{distance} m away (a_{prev} or d_{prev}?)",
    "assignment.not_rigid": "B_{k} does not move rigidly with link {k}: x_{k} is not along the "
                            "common normal",
    # ---- grade_table's cases (exercise 6 and hidden robots)
    "assignment.input": "{func}(): frame B_{k} on joint {k}'s axis",
    "assignment.unusable": "Your table cannot be checked: {error}",
    "assignment.mistake": "{reason}.",
    "assignment.first_wrong": "B_{k} is the first wrong frame (right before it: {before}; "
                              "tolerance {tol} on positions and directions).",
    "assignment.row": " The row to fix is row {r} (α_{prev}, a_{prev}, d_{r}, θ_{r}): yours is "
                      "{yours}.",
    "assignment.after": "B_{k} comes after the first wrong frame, B_{first}.",
    # ---- a table that cannot be checked (ValueError)
    "assignment.rows.not_sequence": "rows must be a sequence of {n} rows (alpha_prev, a_prev, "
                                    "d, theta); got {type}",
    "assignment.rows.count": "expected {n} rows (one per joint) of (alpha_prev, a_prev, d, "
                             "theta); got {count} rows",
    "assignment.rows.row_not_sequence": "row {row} must be 4 numbers (alpha_prev, a_prev, d, "
                                        "theta); got {value}",
    "assignment.rows.row_length": "row {row} must have 4 numbers (alpha_prev, a_prev, d, "
                                  "theta); got {count}",
    "assignment.rows.not_number": "row {row}, entry {entry} must be a number; got {value}",
    "assignment.rows.not_finite": "row {row}, entry {entry} must be finite; got {value}",
}
