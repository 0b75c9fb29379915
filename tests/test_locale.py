"""lab.locale: the student's text in one place per language, and the two never drift apart.

Oracles: the catalogs themselves (both languages have the same keys, each key the same
``{fields}``), the lab's source (every literal key it asks ``say`` for exists), and the
environment/context rules of :func:`lab.locale.current` stated in its docstring.
"""

from __future__ import annotations

import re
import string
from pathlib import Path

import pytest

from lab import locale
from lab.locale import catalog, current, say, use

LAB = Path(locale.__file__).resolve().parent.parent


def _fields(template: str) -> set[str]:
    return {name for _, name, _, _ in string.Formatter().parse(template) if name is not None}


def test_both_languages_have_the_same_keys():
    ko, en = catalog("ko"), catalog("en")
    assert sorted(set(ko) - set(en)) == [] and sorted(set(en) - set(ko)) == []


@pytest.mark.parametrize("key", sorted(catalog("ko")))
def test_each_message_has_the_same_fields_in_both_languages(key):
    assert _fields(catalog("ko")[key]) == _fields(catalog("en")[key]), key


def test_keys_are_prefixed_by_their_area_module():
    """A key "report.x" lives in lab/locale/<lang>/report.py, so a reader finds it."""
    import importlib
    import pkgutil

    for lang in locale.LANGS:
        package = importlib.import_module(f"lab.locale.{lang}")
        for info in pkgutil.iter_modules(package.__path__):
            area = importlib.import_module(f"{package.__name__}.{info.name}")
            wrong = [k for k in area.MESSAGES if not k.startswith(info.name + ".")]
            assert not wrong, f"lab/locale/{lang}/{info.name}.py: {wrong}"


_SAY = re.compile(r"""\bsay\(\s*["']([a-z_]+\.[A-Za-z0-9_.]+)["']""")


def test_every_key_the_code_asks_for_exists():
    """Every literal ``say("area.key", …)`` in lab/ names a message of both languages."""
    asked = {(path.relative_to(LAB).as_posix(), key)
             for path in LAB.rglob("*.py") if "locale" not in path.parts
             for key in _SAY.findall(path.read_text(encoding="utf-8"))}
    missing = sorted((where, key) for where, key in asked if key not in catalog("ko"))
    assert not missing


def test_korean_is_the_default_and_env_and_use_switch(monkeypatch):
    monkeypatch.delenv(locale.ENV, raising=False)
    assert current() == "ko"
    assert say("locale.example", name="q") == catalog("ko")["locale.example"].format(name="q")
    monkeypatch.setenv(locale.ENV, "en")
    assert current() == "en" and say("locale.example", name="q") == "q is an example"
    with use("ko"):
        assert current() == "ko"
    assert current() == "en"
    # lang= wins over $LAB_LANG: the Korean text, which is not the English one
    korean = say("locale.example", lang="ko", name="q")
    assert korean == catalog("ko")["locale.example"].format(name="q")
    assert korean != say("locale.example", name="q")
    with use("ko"):
        assert say("locale.example", lang="en", name="q") == "q is an example"


def test_a_bad_language_names_the_argument(monkeypatch):
    with pytest.raises(ValueError, match=r"lang must be one of ko, en; got 'fr'"):
        say("locale.example", lang="fr", name="q")
    monkeypatch.setenv(locale.ENV, "xx")
    with pytest.raises(ValueError, match=r"\$LAB_LANG must be one of ko, en; got 'xx'"):
        current()
    with pytest.raises(KeyError, match=r"no message 'locale\.nope'"):
        say("locale.nope", lang="en")


def test_import_is_light():
    """lab.locale imports neither numpy nor MuJoCo (the grader's trusted side and the
    notebooks both use it); checked in a fresh interpreter."""
    import subprocess
    import sys

    code = ("import sys, lab.locale; lab.locale.say('locale.example', name='q'); "
            "print(sorted(m for m in ('numpy', 'mujoco', 'matplotlib') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, timeout=60)
    assert out.stdout.strip() == "[]"


def _message_keys(path: Path) -> list[str]:
    """The literal keys of the ``MESSAGES = {…}`` of an area module, as written (a dict literal
    keeps only the last of two equal keys, so the module's dict cannot tell)."""
    import ast

    for node in ast.parse(path.read_text(encoding="utf-8")).body:
        target = node.target if isinstance(node, ast.AnnAssign) else (
            node.targets[0] if isinstance(node, ast.Assign) else None)
        if isinstance(target, ast.Name) and target.id == "MESSAGES":
            assert isinstance(node.value, ast.Dict), path
            return [k.value for k in node.value.keys if isinstance(k, ast.Constant)]
    raise AssertionError(f"{path}: no MESSAGES")


@pytest.mark.parametrize("lang", locale.LANGS)
def test_no_key_is_written_twice_in_an_area(lang):
    """Oracle: the source of each area module: every key of its MESSAGES literal once."""
    for path in sorted((LAB / "locale" / lang).glob("*.py")):
        if path.name == "__init__.py":
            continue
        keys = _message_keys(path)
        assert keys, path
        assert sorted(k for k in set(keys) if keys.count(k) > 1) == [], path


def test_a_key_defined_in_two_areas_is_refused(tmp_path, monkeypatch):
    """Oracle: catalog's docstring (the union of the areas' MESSAGES): two areas defining one
    key would make one of them silently lost, so building the catalog fails, naming the key.
    A language package of two areas is made here and put in the place of lab.locale.en."""
    import sys
    import types

    for area in ("aaa", "bbb"):
        (tmp_path / f"{area}.py").write_text(
            f"MESSAGES = {{'{area}.own': '{area}', 'aaa.shared': 'from {area}'}}\n",
            encoding="utf-8")
    fake = types.ModuleType("lab.locale.en")
    fake.__path__ = [str(tmp_path)]
    catalog.cache_clear()
    monkeypatch.setitem(sys.modules, "lab.locale.en", fake)
    try:
        with pytest.raises(RuntimeError, match=r"message 'aaa\.shared' is defined twice"):
            catalog("en")
        (tmp_path / "bbb.py").write_text("MESSAGES = {'bbb.own': 'bbb'}\n", encoding="utf-8")
        for name in ("lab.locale.en.aaa", "lab.locale.en.bbb"):
            sys.modules.pop(name, None)
        catalog.cache_clear()
        assert catalog("en") == {"aaa.own": "aaa", "aaa.shared": "from aaa", "bbb.own": "bbb"}
    finally:
        for name in ("lab.locale.en.aaa", "lab.locale.en.bbb"):
            sys.modules.pop(name, None)
        catalog.cache_clear()
