"""lab.plots: the titles, axis labels, legends and notes of the lecture's figures (English).

Mathematics comes in as fields (``{a}`` = "$a_{i-1}$"), so the templates need no escaped
braces; units stay SI symbols (m, rad, rad/s).
"""

MESSAGES = {
    # frames and chains
    "plots.axis": "{axis} axis",
    "plots.links": "links",
    "plots.unit_rad": "rad",
    "plots.unit_rad_m": "rad and m",
    "plots.chain_title": "DH frames at q = ({values}) {unit}",
    # the DH parameters drawn on the robot
    "plots.joint_axis": "{z} (joint {i})",
    "plots.dh_title": "Modified DH parameters{source} at q = ({values}) {unit}",
    "plots.dh_converted": " (converted from a standard table)",
    "plots.legend_a": "{a} along {x}",
    "plots.legend_d": "{d} along {z}",
    "plots.legend_alpha": "{alpha} about {x}",
    "plots.legend_theta": "{theta} about {z}",
    "plots.legend_joint_axis": "joint axis {z}",
    "plots.dh_table_note": "lengths in m, angles in rad;\nzeros are not drawn",
    # angle-rate singularities
    "plots.rate_zero": " (= 0, not on a log scale)",
    "plots.rate_norm": "norm of the rates",
    "plots.rate_overlay": "{expr} ({source}), {c}",
    "plots.source_lecture": "lecture",
    "plots.source_derived": "derived; errata.md#e5",
    "plots.singular": "singular: {expr}",
    "plots.rate_ylabel": "|angle rate| (rad/s)",
    "plots.euler_title": "Z-X-Z Euler rates for a constant body ω = {omega} rad/s",
    "plots.cardan_title": "Cardan X-Y-Z rates for a constant body ω = {omega} rad/s",
    "plots.rate_sub": "{params}: {a} and {b} grow like {like}",
    # gimbal lock: the rank of the angular Jacobian
    "plots.closed_form": "closed form {expr}, 1",
    "plots.rank_2": "rank 2\n({angle} = {value})",
    "plots.rank_3": "rank 3",
    "plots.sv_ylabel": "singular value of {J} (dimensionless)",
    "plots.seq_zxz": "Z-X-Z Euler",
    "plots.seq_xyz": "Cardan X-Y-Z",
    "plots.gimbal_title": "{seq} gimbal: singular values of the angular Jacobian of K\n"
                          "MuJoCo mj_jacSite at q = {q}; linear y",
    # workspace and the check against MuJoCo
    "plots.base": "base {b}",
    "plots.base_top": "base",
    "plots.workspace_title": "Workspace of {point}: {n} random configurations",
    "plots.top_view": "top view (x-y plane)",
    "plots.position_error": "position error (m)",
    "plots.rotation_error": "rotation error (rad)",
    "plots.tolerance": "tolerance {tol} (m or rad)",
    "plots.exact_zero": "exact zero, drawn at {floor}",
    "plots.errors_xlabel": "frame (DH frame {b} and the tool)",
    "plots.errors_ylabel": "error (m or rad; 0 drawn at {floor})",
    "plots.errors_title": "DH chain vs MuJoCo model{model}: error of every frame\n"
                          "configurations: {n}; worst {worst} m or rad",
    # the gimbal-lock animation
    "plots.gimbal_axis": "{name} axis",
    "plots.body_x": "body {x}",
    "plots.unit_vectors": "{axis} (unit vectors)",
    "plots.lock_head": "{seq} gimbal: {middle} = {value} rad",
    "plots.lock_tail": "GIMBAL LOCK: {a} and {b} axes aligned",
    "plots.angle_tail": "angle between {a} and {b} axes: {angle}°",
}
