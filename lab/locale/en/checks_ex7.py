"""Exercise 7 (the Jacobian, lab/grading/checks/test_ex7_jacobian.py): the likely mistakes that
lab.grading.diagnose_motion names, in English; the same keys and fields as
``lab/locale/ko/checks_ex7.py``.
"""

MESSAGES = {
    "checks_ex7.z_previous": "column i is built from z_{{i-1}} and o_{{i-1}}, the standard-DH "
                             "numbering (joint i about z_{{i-1}}); in the lecture's modified "
                             "convention joint i turns about z_i, the z axis of B_i "
                             "(notebooks/errata.md#e6), so column i is [z_i × (p − o_i); z_i]",
    "checks_ex7.cross_reversed": "the cross product is reversed: (p − o_i) × z_i = "
                                 "−z_i × (p − o_i); joint i moves p with velocity "
                                 "z_i × (p − o_i) per unit q̇_i",
    "checks_ex7.end_frame": "your Jacobian is expressed in the last frame (ⁿA_0 J): its rows "
                            "must be velocities in B_0, as z_i and o_i read off ⁰D_i are",
    "checks_ex7.angular_first": "the angular rows come first: here the rows are [linear "
                                "velocity; angular velocity] (Modern Robotics writes [ω; v])",
    "checks_ex7.tool_missing": "this is the Jacobian of B_3's origin, not of P: P sits at "
                               "³r_3P = (l3, 0, 0) (notebooks/errata.md#e9)",
    "checks_ex7.transposed": "your matrix is transposed: row k is the velocity component k "
                             "and column i belongs to joint i (∂⁰r_0P/∂q_i)",
}
