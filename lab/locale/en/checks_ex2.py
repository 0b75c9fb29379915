"""Exercise 2's checks (lab/grading/checks/test_ex2_euler.py): their notes, case labels and
inputs, in English (``--lang en``); the same keys and fields as ``lab/locale/ko/checks_ex2.py``.
"""

MESSAGES = {
    "checks_ex2.input.from_matrix": "{func}(R = K of the gimbal at {label} {angles})",
    "checks_ex2.label.angles": "angles",
    "checks_ex2.label.singular": "the singular angles",
    "checks_ex2.label.nearly_singular": "the nearly singular angles",
    "checks_ex2.three_angles": "Expected three finite angles {names}; got shape {shape}.",
    "checks_ex2.off_r": "Your angles {angles} set on the gimbal give a matrix off R by "
                        "{error} ({tolerance}).",
    "checks_ex2.euler_range": "ϑ = {theta} must lie in [0, π].",
    "checks_ex2.cardan_range": "β = {beta} must lie in [−π/2, π/2].",
    "checks_ex2.three_rates": "Expected the three rates {names}; got shape {shape}.",
    "checks_ex2.jacobian": "MuJoCo's body Jacobian maps your rates to ω_K = {mapped}, not "
                           "{omega} (error {error}, {tolerance}).",
    "checks_ex2.raises": "raises ValueError",
    "checks_ex2.returns": "returns the rates",
    "checks_ex2.raised": "raised {name}",
    "checks_ex2.class.singular": "singular angle sets (raise)",
    "checks_ex2.class.regular": "regular ones (return the rates)",
    "checks_ex2.euler_exists": "At sin ϑ = {value} the rates exist: raise only at sin ϑ = 0 "
                               "(|sin ϑ| below a small tolerance).",
    "checks_ex2.cardan_exists": "At cos β = {value} the rates exist: raise only at cos β = 0 "
                                "(|cos β| below a small tolerance).",
    "checks_ex2.wrong_error": "Raise ValueError at the singularity, not {name}.",
    "checks_ex2.euler_must_raise": "At sin ϑ = 0 (ϑ = 0 or π) the rates are unbounded "
                                   "(1/sin ϑ): raise ValueError, comparing |sin ϑ| with a "
                                   "small tolerance (sin π is 1.2e-16, not 0).",
    "checks_ex2.cardan_must_raise": "At cos β = 0 (β = ±π/2) the rates are unbounded "
                                    "(1/cos β): raise ValueError, comparing |cos β| with a "
                                    "small tolerance (cos(π/2) is 6.1e-17, not 0).",
}
