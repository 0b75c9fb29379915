"""Shared fixtures and hypothesis settings for the lab's tests."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"

os.environ.setdefault("MPLBACKEND", "Agg")

settings.register_profile(
    "lab", max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "lab"))


#: Test files that run a grader as ``nobody`` (setpriv): under pytest-xdist they share one worker,
#: so that two of them never run at once (a hostile submission's kill(-1) as nobody must only
#: ever meet its own grader, which the sandbox protects).
NOBODY_GROUP = {"test_isolation_modes.py", "test_gradescope_deployments.py"}


#: The groups that take longest (about a minute each on these machines), started first so that
#: no long group is left running alone at the end.
LONGEST_FIRST = ("test_wheel.py", "nobody", "test_checks.py", "test_notebooks.py",
                 "test_exercise_selection.py", "test_release.py", "test_plots.py")


def _group(item) -> str:
    name = item.path.name
    return "nobody" if name in NOBODY_GROUP else name


def pytest_configure(config):
    # pytest-xdist registers it too; this keeps --strict-markers happy without the plugin
    config.addinivalue_line("markers", "xdist_group(name): tests that share one xdist worker")


@pytest.hookimpl(tryfirst=True)
def pytest_collection_modifyitems(config, items):
    """Under ``pytest -n N --dist loadgroup`` (``make test``): each test file is one group, run
    whole by one worker (its module fixtures run once), except :data:`NOBODY_GROUP`, one group
    together; the :data:`LONGEST_FIRST` groups come first (the order within a file is kept).
    Without xdist the marks change nothing."""
    rank = {g: k for k, g in enumerate(LONGEST_FIRST)}
    items.sort(key=lambda item: rank.get(_group(item), len(rank)))  # stable: files stay in order
    for item in items:
        item.add_marker(pytest.mark.xdist_group(_group(item)))


@pytest.fixture(scope="session")
def rrr_xml_path() -> Path:
    return MODELS / "rrr.xml"


@pytest.fixture(scope="session")
def rrr_xml(rrr_xml_path) -> str:
    return rrr_xml_path.read_text()
