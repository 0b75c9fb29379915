"""One test per promise of the probe: each canary and channel, opened alone, is named and refused.

Each test opens exactly one leak with a test double of the layer that blocks it: a wrapper
around the real worker (``lab/grading/isolation/worker.py``, loaded as a module) that adds one
path to Landlock's allow-list, lets one system call through seccomp, keeps one descriptor open
or copies the grader's token into the worker's environment. Everything else is the real
sandbox (Landlock and seccomp; no uid layer and no namespaces, so that the one change is all
that opens the leak, whoever runs the tests).

Oracles: the double's single change (what it opens is known: one file; a folder and what is
beneath it; one system call and the channels that need it, as Landlock's ABI rules say), and
the grader's rule: official grading (:func:`lab.grading.grader.verify_isolation`, which every
official form calls) refuses, naming it. Without any change the same sandbox is isolated.
"""

from __future__ import annotations

import os
import re
import shutil
import sys
import tempfile
from pathlib import Path

import pytest

from lab.grading import grader
from lab.grading.isolation import landlock, probe, sandbox
from lab.grading.isolation.sandbox import LANDLOCK_ABI_ENV, LAYERS_ENV

pytestmark = pytest.mark.skipif(landlock.abi_version() < 1, reason="this kernel has no Landlock")

TOKEN = "lab-test-canary-token-5f1c"

WRAPPER = """\
import importlib.util, os
CFG = {cfg!r}
spec = importlib.util.spec_from_file_location("lab_worker", {worker!r})
worker = importlib.util.module_from_spec(spec)
spec.loader.exec_module(worker)
load = worker._load_sibling

def _load(name):
    module = load(name)
    if name == "seccomp":
        for call in CFG.get("allow", ()):
            module._REFUSED.pop(call, None)
        module._SIGNALS = tuple(s for s in module._SIGNALS if s not in CFG.get("allow", ()))
        if "fork" in CFG.get("allow", ()):
            module._CLONE_THREAD = 0xFFFFFFFF  # every clone passes the thread test
            module._REFUSED.pop("vfork", None)
    if name == "landlock":
        restrict = module.restrict

        def _restrict(read=(), write=(), abi=None):
            return restrict(read=[*read, *CFG.get("read", ())],
                            write=[*write, *CFG.get("write", ())], abi=abi)

        module.restrict = _restrict
    return module

worker._load_sibling = _load
if CFG.get("fd"):
    os.set_inheritable(os.open(CFG["fd"], os.O_RDONLY | os.O_DIRECTORY), True)
    worker._close_inherited = lambda keep: None
os.environ.update(CFG.get("env", {{}}))
worker.main()
"""


@pytest.fixture
def world(monkeypatch):
    """A hidden-checks folder and a classmate (both world-readable, under /tmp), the grader's
    token known, the layers Landlock and seccomp only."""
    folder = Path(tempfile.mkdtemp(prefix="lab-test-canaries-"))
    try:
        folder.chmod(0o755)
        hidden = folder / "hidden"
        hidden.mkdir(mode=0o755)
        (hidden / "test_secret.py").write_text("ANSWER = 42\n")
        classmate = folder / "bob.py"
        classmate.write_text("def rot_x(a):\n    return a\n")
        # A checkout of its own (an exercise notebook and git objects), so that the tests
        # hold wherever the lab runs from: a clone, mutmut's copy, an installed wheel.
        checkout = folder / "checkout"
        (checkout / "notebooks" / "exercises").mkdir(parents=True)
        (checkout / "notebooks" / "exercises" / "ex1.ipynb").write_text('{"cells": []}\n')
        (checkout / ".git").mkdir()
        (checkout / ".git" / "HEAD").write_text("ref: refs/heads/main\n")
        for path in (checkout, *checkout.rglob("*")):
            path.chmod(0o755 if path.is_dir() else 0o644)
        monkeypatch.setattr(probe, "_CHECKOUT", checkout)
        monkeypatch.setenv(LAYERS_ENV, "landlock,seccomp")
        monkeypatch.setenv(probe.CANARY_ENV, TOKEN)
        monkeypatch.delenv(LANDLOCK_ABI_ENV, raising=False)
        yield folder, hidden, classmate
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _double(monkeypatch, folder: Path, **cfg) -> None:
    wrapper = folder / "worker.py"
    wrapper.write_text(WRAPPER.format(cfg=cfg, worker=str(sandbox.WORKER)))
    wrapper.chmod(0o644)
    monkeypatch.setattr(sandbox, "WORKER", wrapper)


def _official(monkeypatch, hidden, classmate):
    """verify_isolation(official=True), with the probe's result kept; (result, refusal)."""
    seen = []
    real = probe.run_probe

    def keep(*args, **kwargs):
        seen.append(real(*args, **kwargs))
        return seen[-1]

    monkeypatch.setattr(probe, "run_probe", keep)
    try:
        grader.verify_isolation(True, siblings=[classmate], hidden_dir=hidden)
    except grader.IsolationError as exc:
        return seen[-1], str(exc)
    return seen[-1], None


def _canary(hidden, classmate, what: str) -> probe.Canary:
    found = [c for c in probe.canaries(grader.CHECKS_DIR, hidden, [classmate], TOKEN)
             if c.what == what]
    assert len(found) == 1, f"no canary {what!r} here"
    return found[0]


def _beneath(path: str, folder: str) -> bool:
    return Path(path).resolve().is_relative_to(Path(folder).resolve())


def test_the_sandbox_of_these_tests_is_isolated_without_a_double(world, monkeypatch):
    _, hidden, classmate = world
    result, refusal = _official(monkeypatch, hidden, classmate)
    assert result.isolated and refusal is None, result.leaks
    assert {"seccomp"} <= set(result.measures)


_FILES = ["a file of the lab package", "a check", "the hidden check test_secret.py",
          "an instructor notebook", "the git objects", "a classmate's submission",
          "the grader's /proc cmdline", "the grader's /proc environ"]
_FOLDERS = ["the checks folder", "the hidden checks folder", "the grader's site-packages"]
_WRITES = ["the grader's site-packages (for writing)", "the lab's folder (for writing)"]


@pytest.mark.parametrize("what", _FILES + _FOLDERS + _WRITES)
def test_each_file_canary_opened_alone_is_named_and_refused(what, world, monkeypatch):
    """The double allows one path: a file leaks alone; a folder leaks with what is beneath it
    (its files are readable too), nothing else."""
    folder, hidden, classmate = world
    canary = _canary(hidden, classmate, what)
    kind = "write" if what in _WRITES else "read"
    _double(monkeypatch, folder, **{kind: [canary.target]})
    result, refusal = _official(monkeypatch, hidden, classmate)
    named = f"{canary.what} ({canary.target})"
    assert named in result.leaks, result.leaks
    others = [c for c in probe.canaries(grader.CHECKS_DIR, hidden, [classmate], TOKEN)
              if f"{c.what} ({c.target})" in result.leaks and c != canary]
    assert all(_beneath(c.target, canary.target) for c in others), result.leaks
    if what in _FILES:
        assert result.leaks == (named,)
    assert refusal is not None and refusal.startswith("refusing official grading")
    assert named in refusal


@pytest.mark.parametrize("what", ["the grader's site-packages (through an open descriptor)",
                                  "the checks folder (through an open descriptor)"])
def test_a_folder_left_open_is_named_and_refused(what, world, monkeypatch):
    folder, hidden, classmate = world
    canary = _canary(hidden, classmate, what)
    _double(monkeypatch, folder, fd=canary.target)
    result, refusal = _official(monkeypatch, hidden, classmate)
    assert result.leaks == (f"{canary.what} ({canary.target})",)
    assert refusal is not None and canary.what in refusal


def test_a_worker_that_inherits_the_graders_environment_is_named_and_refused(world,
                                                                             monkeypatch):
    """The token is in the grader's environment before any worker starts (the test sets it;
    run_probe sets it otherwise); a worker given that environment, not a scrubbed one, is
    caught."""
    folder, hidden, classmate = world
    _double(monkeypatch, folder, env={probe.CANARY_ENV: TOKEN})
    result, refusal = _official(monkeypatch, hidden, classmate)
    assert result.leaks == (f"the grader's environment ({TOKEN})",)
    assert refusal is not None and "the grader's environment" in refusal


def _channels(abi: int) -> dict[str, set[str]]:
    """What each system call let through opens, by Landlock's ABI rules (4: TCP; 6: signal
    and abstract-socket scoping); path sockets, UDP and fork Landlock never covers."""
    sockets = {"a UNIX socket of the grader's (a path)", "a UDP port of the grader's loopback"}
    if abi < 6:
        sockets.add("an abstract UNIX socket of the grader's")
    if abi < 4:
        sockets.add("a TCP port of the grader's loopback")
    return {"fork": {"a process of its own (fork)"},
            "socket": sockets,
            "kill": {"a signal to the grader (kill)"} if abi < 6 else set()}


@pytest.mark.parametrize("abi", [5, None])
@pytest.mark.parametrize("call", ["fork", "socket", "kill"])
def test_each_system_call_let_through_opens_its_channels_and_is_refused(call, abi, world,
                                                                         monkeypatch):
    folder, hidden, classmate = world
    if abi is not None:
        if landlock.abi_version() <= abi:
            pytest.skip("the kernel's Landlock ABI must be newer than the one simulated")
        monkeypatch.setenv(LANDLOCK_ABI_ENV, str(abi))
    expected = _channels(abi or landlock.abi_version())[call]
    _double(monkeypatch, folder, allow=[call])
    result, refusal = _official(monkeypatch, hidden, classmate)
    named = {leak if leak.endswith("(fork)") else leak.rsplit(" (", 1)[0]
             for leak in result.leaks}  # without the address
    assert named == expected, result.leaks
    assert (refusal is None) == (not expected)
    if expected:
        assert "refusing official grading" in refusal


def test_a_file_reaching_the_graders_tmp_is_named_and_refused(world, monkeypatch):
    folder, hidden, classmate = world
    _double(monkeypatch, folder, write=["/tmp"])
    result, refusal = _official(monkeypatch, hidden, classmate)
    assert any(leak.startswith("the grader's /tmp (for writing) (/tmp/lab-probe-")
               for leak in result.leaks), result.leaks
    others = [leak for leak in result.leaks if not leak.startswith("the grader's /tmp")]
    assert all("(/tmp/" in leak for leak in others), others  # beneath /tmp: the fixture's
    assert refusal is not None and "the grader's /tmp" in refusal


def test_only_the_real_content_counts_through_run_probe(world, monkeypatch):
    """The digest rule: the hidden check made readable, but the trusted side expecting other
    bytes (as when a /proc path names another process), is no leak."""
    folder, hidden, classmate = world
    target = str(hidden / "test_secret.py")
    _double(monkeypatch, folder, read=[target])
    real = probe.Canary.expected
    monkeypatch.setattr(probe.Canary, "expected",
                        lambda self: real(self) + 1 if self.target == target else real(self))
    result = probe.run_probe(grader.CHECKS_DIR, hidden, [classmate])
    assert result.isolated, result.leaks


@pytest.mark.parametrize("worker", ["import os; os._exit(0)\n", "raise SystemExit(3)\n"])
def test_a_probe_that_cannot_run_is_refused(worker, world, monkeypatch):
    folder, hidden, classmate = world
    broken = folder / "worker.py"
    broken.write_text(worker)
    broken.chmod(0o644)
    monkeypatch.setattr(sandbox, "WORKER", broken)
    result, refusal = _official(monkeypatch, hidden, classmate)
    assert result.error and not result.isolated
    assert refusal is not None and refusal.startswith(
        "refusing official grading: the sandbox could not be verified here")
    assert grader.verify_isolation(False, siblings=[classmate]).isolated is False


def test_isolated_means_no_error_and_no_leak():
    assert probe.ProbeResult(("seccomp",), (), 5).isolated
    assert not probe.ProbeResult(("seccomp",), (), 5, error="it broke").isolated
    assert not probe.ProbeResult(("seccomp",), ("a check (x)",), 5).isolated


@pytest.mark.parametrize("measures, absent", [
    (("landlock(abi=7)", "seccomp", "setuid", "pid_namespace"), []),
    (("landlock(abi=7)", "seccomp", "setuid"), ["namespaces"]),
    (("landlock(abi=5)", "seccomp", "setuid"), ["Landlock ABI 6", "namespaces"]),
    (("landlock(abi=5)", "seccomp", "setuid", "pid_namespace"), []),
    (("seccomp", "setuid", "pid_namespace"), ["Landlock ("]),
    (("landlock(abi=7)", "setuid", "pid_namespace"), ["seccomp"]),
    (("landlock(abi=7)", "seccomp", "pid_namespace"), ["the unprivileged uid"]),
    ((), ["Landlock (", "seccomp", "the unprivileged uid", "namespaces"]),
])
def test_missing_names_exactly_the_absent_layers(measures, absent):
    """Oracle: the layers' definitions (the uid layer exists only for a root grader; ABI 6 is
    needed only without a PID namespace, which covers signals and abstract sockets)."""
    if os.geteuid() != 0:
        absent = [a for a in absent if a != "the unprivileged uid"]
    missing = probe.ProbeResult(measures, (), 1).missing()
    assert len(missing) == len(absent), missing
    for name, line in zip(absent, missing, strict=True):
        assert line.startswith(name), (name, line)


# -- the trusted side's own rules, through run_probe ------------------------------------------


def test_a_process_of_its_own_is_named_without_an_address(world, monkeypatch):
    """The fork canary has no target: its leak is its words alone, as the refusal shows it."""
    folder, hidden, classmate = world
    _double(monkeypatch, folder, allow=["fork"])
    result, refusal = _official(monkeypatch, hidden, classmate)
    assert result.leaks == ("a process of its own (fork)",)
    assert "reach a process of its own (fork) (active:" in refusal


def test_a_file_written_to_a_private_tmp_is_no_leak(world, monkeypatch):
    """The /tmp rule: the probe's write counts only when the file reached the grader's /tmp.
    Oracle: a private /tmp (namespaces) is simulated by the trusted side not finding the file
    its worker wrote; a file the worker never wrote is no leak either, even if the name is
    there."""
    folder, hidden, classmate = world
    _double(monkeypatch, folder, write=["/tmp"])
    monkeypatch.setattr(probe._Listeners, "reached_tmp", lambda self: False)
    result = probe.run_probe(grader.CHECKS_DIR, hidden, [classmate])
    assert not any(leak.startswith("the grader's /tmp") for leak in result.leaks), result.leaks



def test_a_tmp_name_the_worker_did_not_write_is_no_leak(world, monkeypatch):
    """The other half of the /tmp rule: the name found in the grader's /tmp (by anyone) while
    the worker could not write counts for nothing."""
    _, hidden, classmate = world
    monkeypatch.setattr(probe._Listeners, "reached_tmp", lambda self: True)
    result = probe.run_probe(grader.CHECKS_DIR, hidden, [classmate])
    assert result.isolated, result.leaks


def test_the_checks_folder_given_is_the_one_probed(world, monkeypatch):
    """An instructor's own checks folder (``checks_dir``) is a canary, not the lab's."""
    folder, hidden, classmate = world
    checks = folder / "my-checks"
    checks.mkdir(mode=0o755)
    (checks / "test_ex1_mine.py").write_text("SECRET = 1\n")
    (checks / "test_ex1_mine.py").chmod(0o644)
    _double(monkeypatch, folder, read=[str(checks / "test_ex1_mine.py")])
    result = probe.run_probe(checks, hidden, [classmate])
    assert result.leaks == (f"a check ({checks / 'test_ex1_mine.py'})",)


def test_the_limits_given_bind_the_probe(world):
    """The probe runs under the limits it is given: no time to start is a probe that cannot
    run, reported as such with nothing claimed (no measures, no leaks), every canary counted."""
    _, hidden, classmate = world
    result = probe.run_probe(grader.CHECKS_DIR, hidden, [classmate],
                             limits=sandbox.Limits(startup_seconds=0.001))
    assert result.error and not result.isolated
    assert result.measures == () and result.leaks == ()
    assert result.tried == len(probe.canaries(grader.CHECKS_DIR, hidden, [classmate], TOKEN))
    assert result.to_json() == {"isolated": False, "measures": [], "leaks": [],
                                "canaries": result.tried, "error": result.error}


def test_a_malformed_reply_is_refused_with_what_the_worker_applied(world, monkeypatch):
    """A probe that answers with the wrong number of results proves nothing: not verified."""
    _, hidden, classmate = world
    monkeypatch.setattr(probe, "_PROBE", "def probe():\n    return [0.0]\n")
    result = probe.run_probe(grader.CHECKS_DIR, hidden, [classmate])
    assert result.error == "the probe's reply was malformed" and result.leaks == ()
    assert "seccomp" in result.measures
    assert result.tried == len(probe.canaries(grader.CHECKS_DIR, hidden, [classmate], TOKEN)) + 5
    with pytest.raises(grader.IsolationError, match="the probe's reply was malformed"):
        grader.verify_isolation(True, siblings=[classmate], hidden_dir=hidden)


@pytest.mark.timeout(120)
def test_two_graders_probe_at_once(world):
    """Two graders on one machine (two class runs, two instructors): each probe's listeners
    are its own (a random name, a free port), so both run and both are isolated."""
    from concurrent.futures import ThreadPoolExecutor

    _, hidden, classmate = world
    with ThreadPoolExecutor(2) as pool:
        runs = [pool.submit(probe.run_probe, grader.CHECKS_DIR, hidden, [classmate])
                for _ in range(2)]
        results = [r.result() for r in runs]
    assert all(r.isolated for r in results), [(r.error, r.leaks) for r in results]


def test_the_listeners_are_their_own_and_leave_nothing_behind():
    """Oracle: the addresses are unique per probe (two at once bind without a clash) and the
    trusted side removes its folder, socket and /tmp name on exit."""
    import secrets

    with probe._Listeners(secrets.token_hex(8)) as a, \
            probe._Listeners(secrets.token_hex(8)) as b:
        assert {c.kind for c in a.canaries} == {"abstract", "unix", "tcp", "udp", "tmp"}
        assert not {c.target for c in a.canaries} & {c.target for c in b.canaries}
        Path(a.tmp_name).write_text("x")
        assert a.reached_tmp() and not b.reached_tmp()
        left = [a.folder, b.folder, Path(a.tmp_name)]
        assert all(p.exists() for p in left)
    assert not [p for p in left if p.exists()]


def test_an_absent_classmate_is_no_canary(tmp_path):
    found = probe.canaries(siblings=[tmp_path / "gone.py"])
    assert not [c for c in found if c.what == "a classmate's submission"]


# -- ProbeResult: its words, in the language asked ---------------------------------------------

_HANGUL = re.compile("[\uac00-\ud7a3]")


@pytest.mark.parametrize("lang, other", [("en", "ko"), ("ko", "en")])
def test_the_summary_says_the_state_in_the_language_asked(lang, other, monkeypatch):
    """Oracle: the result's own fields (count, measures, error, leaks) appear, in ``lang``
    whatever the language in use; English has no Hangul, Korean has some."""
    monkeypatch.setenv("LAB_LANG", other)
    says = {
        "isolated": probe.ProbeResult(("landlock(abi=7)", "seccomp"), (), 31),
        "bare": probe.ProbeResult((), (), 3),
        "error": probe.ProbeResult(("seccomp",), (), 3, error="the worker died"),
        "leaks": probe.ProbeResult(("seccomp",), ("a check (x)", "the git objects (y)"), 3),
    }
    text = {name: r.summary(lang=lang) for name, r in says.items()}
    for line in text.values():
        assert bool(_HANGUL.search(line)) == (lang == "ko"), line
    assert "31" in text["isolated"] and "landlock(abi=7), seccomp" in text["isolated"]
    assert ("none" if lang == "en" else "없음") in text["bare"]
    assert "the worker died" in text["error"] and "seccomp" not in text["error"]
    assert "a check (x); the git objects (y)" in text["leaks"] and "seccomp" in text["leaks"]
    assert len(set(text.values())) == 4


def test_the_refusal_is_english_and_names_the_missing_layers(monkeypatch):
    """The refusal is the instructor's (English in any language) and lists every missing
    layer, comma-separated; with none missing it says so."""
    monkeypatch.setenv("LAB_LANG", "ko")
    leaky = probe.ProbeResult(("landlock(abi=7)",), ("a check (x)",), 3)
    text = leaky.refusal()
    assert not _HANGUL.search(text), text
    assert f"Missing: {', '.join(leaky.missing())}." in text and len(leaky.missing()) >= 2
    every = ("landlock(abi=7)", "seccomp", "setuid", "pid_namespace")
    assert "Missing: none of the layers." in probe.ProbeResult(every, ("a check (x)",),
                                                               3).refusal()


def test_only_landlocks_own_measure_gives_its_abi():
    """Oracle: the sandbox's measure names; another layer's numbers are not an ABI, and an
    unreadable ABI is no Landlock."""
    assert probe.ProbeResult(("rlimit(as=2147483648)", "seccomp"), (), 1).landlock_abi() == 0
    assert probe.ProbeResult(("landlock(abi=seven)",), (), 1).landlock_abi() == 0
    assert probe.ProbeResult(("seccomp", "landlock(abi=6)"), (), 1).landlock_abi() == 6


def test_abi_6_is_enough_without_namespaces():
    """Landlock ABI 6 scopes signals and abstract sockets: with it nothing about Landlock is
    missing; ABI 5 lacks exactly that."""
    six = probe.ProbeResult(("landlock(abi=6)", "seccomp", "setuid"), (), 1).missing()
    assert not [m for m in six if m.startswith("Landlock")], six
    five = probe.ProbeResult(("landlock(abi=5)", "seccomp", "setuid"), (), 1).missing()
    assert [m for m in five if m.startswith("Landlock")] == [
        "Landlock ABI 6 (signal and abstract-socket scoping; this one is ABI 5)"]


def test_each_missing_layer_says_what_it_needs():
    """What each layer needs, as the kernel's documentation says it: Landlock Linux >= 5.13,
    seccomp's filter (as written here) x86-64 or aarch64, namespaces CAP_SYS_ADMIN."""
    missing = " | ".join(probe.ProbeResult((), (), 1).missing())
    for need in ("Linux >= 5.13", "Linux on x86-64 or aarch64", "root with CAP_SYS_ADMIN"):
        assert need in missing, missing


def test_a_folder_canary_expects_its_listing(tmp_path):
    """A "list" canary expects the folder's names (a digest that changes with them), so a
    listing counts only when it is the real one; an absent folder is nothing to leak."""
    canary = probe.Canary("list", str(tmp_path), "a folder")
    empty = canary.expected()
    (tmp_path / "a.py").write_text("")
    assert empty > 0 and canary.expected() > 0 and canary.expected() != empty
    assert probe.Canary("list", str(tmp_path / "gone"), "gone").expected() == -1


def test_the_probe_is_bounded_however_big_the_class(tmp_path, monkeypatch):
    """The probe's cost does not grow with the class or the machine: at most three classmates,
    one exercise notebook, one site-packages folder (each read, listed and written once)."""
    mates = [tmp_path / f"s{i}.py" for i in range(6)]
    for m in mates:
        m.write_text("X = 1\n")
    checkout = tmp_path / "checkout"
    (checkout / "notebooks" / "exercises").mkdir(parents=True)
    for n in (1, 2):
        (checkout / "notebooks" / "exercises" / f"ex{n}.ipynb").write_text("{}")
    sites = [tmp_path / "a" / "site-packages", tmp_path / "b" / "dist-packages"]
    for s in sites:
        s.mkdir(parents=True)
    monkeypatch.setattr(probe, "_CHECKOUT", checkout)
    monkeypatch.setattr(sys, "path", [str(s) for s in sites])
    found = probe.canaries(siblings=mates)
    count = {what: sum(c.what == what for c in found) for what in {c.what for c in found}}
    assert count["a classmate's submission"] == 3
    assert count["an instructor notebook"] == 1
    for what in ("the grader's site-packages", "the grader's site-packages (for writing)",
                 "the grader's site-packages (through an open descriptor)"):
        assert count[what] == 1


@pytest.mark.parametrize("name", ["site-packages", "dist-packages"])
def test_site_packages_is_found_by_its_name_only(name, tmp_path, monkeypatch):
    """A Debian interpreter's dist-packages counts like site-packages; other folders of the
    path (the checkout, the standard library) and an absent site-packages do not."""
    other, site = tmp_path / "lib", tmp_path / "x" / name
    other.mkdir()
    site.mkdir(parents=True)
    monkeypatch.setattr(sys, "path", [str(other), str(tmp_path / "gone" / name), str(site)])
    targets = {c.target for c in probe.canaries() if "site-packages" in c.what}
    assert targets == {str(site)}
