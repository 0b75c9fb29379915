"""Student-facing text, one place per language: ``lab/locale/ko/`` and ``lab/locale/en/``.

Everything a student reads from the lab's code (the grader's feedback, the self-checks in the
exercise notebooks, the frame-assignment verdicts) is looked up here by a key, so the Korean and
the English never drift apart: ``tests/test_locale.py`` checks that both languages have the same
keys with the same ``{fields}``, and that every key the code asks for exists.

Each language is a package whose modules (one per area: ``report``, ``diagnose``, ``checks``,
``assignment``, ``selfcheck``, …) define ``MESSAGES: dict[str, str]``; keys start with the area's
name (``"diagnose.transposed"``). Templates use :meth:`str.format` fields.

The language is Korean (``"ko"``, the lecture's) unless asked otherwise: by ``use("en")``, by the
``lang=`` argument of :func:`say`, or by the environment variable ``LAB_LANG`` (which the
grader's ``--lang`` sets, so that its pytest process and workers speak the same language).

numpy-free and import-light: the grader's trusted side and the notebooks both use it.
"""

from __future__ import annotations

import contextlib
import contextvars
import importlib
import os
import pkgutil
from collections.abc import Iterator
from functools import cache

__all__ = ["DEFAULT", "ENV", "LANGS", "catalog", "current", "say", "use"]

#: The languages the lab speaks; the first is the default (the lecture is Korean).
LANGS = ("ko", "en")
DEFAULT = "ko"
#: The environment variable that carries the language across processes.
ENV = "LAB_LANG"

_override: contextvars.ContextVar[str | None] = contextvars.ContextVar("lab_lang", default=None)


def _checked(lang: str, name: str = "lang") -> str:
    if lang not in LANGS:
        raise ValueError(f"{name} must be one of {', '.join(LANGS)}; got {lang!r}")
    return lang


def current() -> str:
    """The language in use: :func:`use`'s, else ``$LAB_LANG``'s, else ``"ko"``."""
    lang = _override.get()
    if lang is not None:
        return lang
    env = os.environ.get(ENV, "").strip()
    return _checked(env, f"${ENV}") if env else DEFAULT


@contextlib.contextmanager
def use(lang: str) -> Iterator[str]:
    """``with use("en"): ...``: speak ``lang`` inside the block (this thread/task only)."""
    token = _override.set(_checked(lang))
    try:
        yield lang
    finally:
        _override.reset(token)


@cache
def catalog(lang: str) -> dict[str, str]:
    """Every message of ``lang``: the union of its area modules' ``MESSAGES``."""
    package = importlib.import_module(f"lab.locale.{_checked(lang)}")
    messages: dict[str, str] = {}
    for info in sorted(pkgutil.iter_modules(package.__path__), key=lambda i: i.name):
        area = importlib.import_module(f"{package.__name__}.{info.name}")
        for key, text in area.MESSAGES.items():
            if key in messages:
                raise RuntimeError(f"message {key!r} is defined twice in lab/locale/{lang}/")
            messages[key] = text
    return messages


def say(key: str, /, lang: str | None = None, **fields) -> str:
    """The message ``key`` in ``lang`` (default :func:`current`), its fields filled in.

    >>> say("locale.example", lang="en", name="q")
    'q is an example'
    """
    messages = catalog(_checked(lang) if lang is not None else current())
    try:
        template = messages[key]
    except KeyError:
        raise KeyError(f"no message {key!r} in lab/locale/{lang or current()}/") from None
    return template.format(**fields) if fields else template
