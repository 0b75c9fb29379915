"""English: lab.grading.similarity's report (the instructor's HTML)."""

MESSAGES = {
    "similarity.lang": "en",
    "similarity.title": "Similarity report: copied code",
    "similarity.explain": "A score is the share of a submission's code that is also found in "
                          "one other document (a classmate's submission, or lab:<module>, the "
                          "lab's own source), from 0 to 1. Renamed variables and reordered "
                          "functions count as the same code. The released starter code and "
                          "code that most of the class wrote alike are left out. A score of "
                          "{threshold} or more is flagged. A flag never changes a grade: it is "
                          "for the instructor to read and judge. The code below is as it was "
                          "compared (comments, docstrings and imports removed, top-level "
                          "definitions sorted); what the two documents share is highlighted.",
    "similarity.none": "No submission scores {threshold} or more.",
    "similarity.pair": "{a} ↔ {b}",
    "similarity.all": "Every submission's score",
    "similarity.submission": "Submission",
    "similarity.score": "Score",
    "similarity.partner": "Closest document",
    "similarity.omitted": "⋯ {count} lines without shared code left out ⋯",
}
