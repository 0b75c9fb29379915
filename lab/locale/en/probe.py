"""lab.grading.isolation.probe: the sandbox's verdict line of a report."""

MESSAGES = {
    "probe.none": "none",
    "probe.isolated": "isolated (checked {tried} canaries; active: {active})",
    "probe.not_verified": "NOT verified: {error}",
    "probe.not_isolated": "NOT isolated: the student's code could reach {leaks} (active: {active})",
}
