"""Fixtures shared by the grader's tests."""

from __future__ import annotations

import pytest

from lab.locale import ENV


@pytest.fixture(scope="module")
def english():
    """Pin the feedback's language to English for a whole test module (the grader's default is
    Korean; tests/grading/test_lang.py tests both). A module that reads English feedback says
    ``pytestmark = pytest.mark.usefixtures("english")``."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(ENV, "en")
        yield
