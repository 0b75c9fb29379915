"""lab.plots_velocity: the titles, labels and legends of the velocity-kinematics figures
(English).

Mathematics comes in as fields (``{det}`` = "$\\det J$"); units stay SI symbols (m, rad, s).
"""

MESSAGES = {
    # det J of the RRR over (q2, q3)
    "plots_velocity.det_title": "Determinant {det} of the RRR's Jacobian\n({lengths}; "
                                "independent of {q1})",
    "plots_velocity.det_colorbar": "{det} (m³)",
    "plots_velocity.singular_elbow": "singular: {expr} (elbow straight or folded)",
    "plots_velocity.singular_axis": "singular: {expr} (P on the {z0} axis)",
    "plots_velocity.lecture_q": "the lecture's configuration {q}",
    # manipulability ellipsoids along a path
    "plots_velocity.ellipsoid_title": "Manipulability ellipsoids along a path\n"
                                      "P + Δt·J q̇,  ‖q̇‖ = 1 rad/s,  Δt = {dt} s",
    "plots_velocity.path": "path of P",
    "plots_velocity.ellipsoid": "velocity ellipsoid",
    "plots_velocity.arm": "the arm (s = {s})",
    "plots_velocity.w_title": "Manipulability {w} along the path",
    "plots_velocity.w_xlabel": "path parameter s ($0 \\to 1$)",
    "plots_velocity.w_ylabel": "manipulability {w} (m$^3$/rad$^3$)",
    "plots_velocity.w_marks": "where the ellipsoids are drawn",
}
