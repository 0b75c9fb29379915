"""lab.grading.class_report: the class report of ``--report class.html`` (issue 17, item 4).

Oracles: numpy's histogram of the gradebook's totals (the figure's bins and counts, read off
the matplotlib Axes), lab.grading.diagnose run here on the wrong corpus's functions at the
inputs of tests/grading/test_diagnose.py (the mistakes counted, and how many students made
each, by construction of classrun_corpus), the checks' results (pass rates), and headless
Chromium from the system packages (the page opens offline and its figure is drawn: the bars'
colour is on the screenshot where the image is).
"""

from __future__ import annotations

import base64
import csv
import io
import re
import shutil
import subprocess

import numpy as np
import pytest
from classrun_corpus import STUDENTS, mixed_class  # noqa: F401 (a fixture)

from lab import locale
from lab.grading import class_report
from lab.grading.class_report import class_report_html, mistake_counts, pass_rates, score_bins
from lab.grading.diagnose import diagnose

pytestmark = pytest.mark.timeout(300)

#: The bars' colour in the figure (class_report.score_figure), as RGB.
BAR = (0x3A, 0x6F, 0xB0)


def totals(mixed) -> list[float]:
    text = mixed.csv.read_text(encoding="utf-8-sig")
    return [float(r["total"]) for r in csv.DictReader(io.StringIO(text)) if r["total"]]


def test_the_figure_is_the_histogram_of_the_gradebook(mixed_class):  # noqa: F811
    """Oracle: numpy.histogram of the gradebook's totals over one bin per point (0-10): the
    Axes' bars have those edges and those heights; a missing student is in no bin."""
    scores = totals(mixed_class)
    assert len(scores) == len(STUDENTS) - 1  # erin handed nothing in
    edges = score_bins(10.0)
    assert edges == [float(k) for k in range(11)]
    fig = class_report.score_figure(mixed_class.rows, [1])
    (ax,) = fig.axes
    bars = ax.patches
    counts, want_edges = np.histogram(scores, bins=edges)
    assert [b.get_height() for b in bars] == list(counts)
    lefts = [b.get_x() for b in bars] + [bars[-1].get_x() + bars[-1].get_width()]
    np.testing.assert_allclose(lefts, want_edges, atol=1e-12)
    assert sum(counts) == len(scores)


def _first_clause(message: str) -> str:
    return message.split(": ", 1)[0].rstrip(".")


def test_the_mistakes_are_the_diagnoses_of_the_wrong_corpus(mixed_class):  # noqa: F811
    """Oracle: diagnose() run here on each wrong-corpus function of the class (at
    test_diagnose's inputs where the mistake shows): the report counts that finding for that
    function, once per student who handed that file in, out of the students graded."""
    import test_diagnose

    with locale.use("ko"):
        counts = {(func, finding): (n, of) for func, finding, n, of in
                  mistake_counts(mixed_class.rows)}
        want = {}
        for _, wrong, _ in STUDENTS.values():
            if wrong in test_diagnose.CORPUS:
                func, args, expected, _ = test_diagnose.CORPUS[wrong]
                got = test_diagnose._submission(wrong)[func](*args)
                key = (func, _first_clause(diagnose(func, args, got, expected)))
                want[key] = want.get(key, 0) + 1
    graded = len(STUDENTS) - 1
    assert want == {k: n for k, (n, _) in counts.items() if k in want}, counts
    assert len(want) == 2 and all(of == graded for _, of in counts.values())
    assert set(counts) == set(want), counts  # no finding that the corpus does not hold


def test_pass_rates_are_the_checks_results(mixed_class):  # noqa: F811
    """Oracle: the checks' results themselves: for each check, the graded students who
    passed it; the solution passes all of them, the stubs none."""
    graded = [row for row in mixed_class.rows if row.result is not None]
    for ex, name, passed, total in pass_rates(mixed_class.rows):
        assert ex == 1 and total == len(graded)
        assert passed == sum(c.passed for row in graded for c in row.result.checks
                             if c.name == name)
        assert 1 <= passed <= total - 1  # alice passes, frank does not


def test_the_report_in_english(mixed_class):  # noqa: F811
    """Oracle: the English catalogue: with --lang en the page's own words are English (the
    headings, the mistake line "N of M —"; the findings keep the language they were graded
    in)."""
    with locale.use("en"):
        html = class_report_html(mixed_class.rows, [1])
    assert '<html lang="en">' in html and "Score distribution" in html
    assert "Pass rate of each check" in html and "of 5 —" in html


def _chromium() -> str:
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found is None:
        pytest.fail("Chromium is needed (apt-get install -y chromium)")
    return found


@pytest.mark.timeout(180)
def test_the_page_opens_offline_and_shows_its_figure(mixed_class, tmp_path):  # noqa: F811
    """Oracle: headless Chromium's screenshot of the page (network off: no outside source is
    needed): the embedded PNG decodes, and the bars' colour fills a region of the screenshot
    as large as the figure's bars (the image is drawn, not a broken icon)."""
    from PIL import Image

    html = mixed_class.report.read_text(encoding="utf-8")
    assert not re.search(r"""(src|href)=["']?(https?:|//)""", html)
    png = base64.b64decode(re.search(r'src="data:image/png;base64,([^"]+)"', html).group(1))
    figure = np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)
    bar_pixels = int((figure == np.array(BAR)).all(axis=2).sum())
    assert bar_pixels > 1000
    shot = tmp_path / "class.png"
    subprocess.run([_chromium(), "--headless", "--no-sandbox", "--disable-gpu",
                    "--disable-background-networking", "--no-first-run",
                    f"--user-data-dir={tmp_path / 'profile'}", "--window-size=1000,1400",
                    "--force-device-scale-factor=1", f"--screenshot={shot}",
                    mixed_class.report.as_uri()], capture_output=True, timeout=150, check=False)
    image = Image.open(shot).convert("RGB")
    arr = np.asarray(image).astype(int)
    near = (np.abs(arr - np.array(BAR)).sum(axis=2) <= 12)
    assert near.sum() >= 0.8 * bar_pixels, (near.sum(), bar_pixels)
    rows, cols = np.nonzero(near)
    assert rows.min() > 100  # below the title and the summary, where the figure stands
    assert (arr[rows.min():rows.max(), cols.min():cols.max()] < 250).any()
