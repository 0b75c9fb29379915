"""The isolation self-check: what could a student's code read here, right now?

The sandbox is an allow-list (:mod:`lab.grading.landlock`, an unprivileged uid, namespaces),
and each layer works only where the machine allows it. Rather than trust that reasoning, the
grader checks it before grading: :func:`run_probe` starts one sandboxed worker exactly as a
student's is started, running trusted code that tries to read, list or write *canaries*,
things a student must never reach:

- a file of the ``lab`` package and a check of ``lab/grading/checks``;
- every file of ``--hidden-dir`` (up to :data:`MAX_HIDDEN`);
- an instructor notebook and the git objects, when the lab runs from a checkout;
- a classmate's submission, in a class run;
- the interpreter's ``site-packages`` (a planted ``.pth`` would run in the next grader) and
  the lab's folder, for writing;
- the grader's environment (a random token it puts there) and its ``/proc/<pid>/cmdline``
  and ``environ``.

A read counts as a leak only when the probe saw the real content (compared by digest), so a
``/proc/<pid>`` that names another process in a PID namespace is no false alarm. Official
grading refuses when anything leaks (:meth:`ProbeResult.refusal`); a student grading their
own notebook is told, in one line, that the run is not isolated.
"""

from __future__ import annotations

import os
import secrets
import sys
from dataclasses import dataclass
from pathlib import Path

from lab.grading.isolation.sandbox import Limits, StudentError, StudentProcess
from lab.grading.source import Submission

__all__ = ["CANARY_ENV", "Canary", "ProbeResult", "canaries", "run_probe"]

#: The grader's environment variable that holds the canary token.
CANARY_ENV = "LAB_GRADER_CANARY"
#: Hidden check files probed at most (each one is a canary).
MAX_HIDDEN = 100

_LAB_DIR = Path(__file__).resolve().parents[2]

# The probe's own code, run in the sandbox like a student's; its digest is also the trusted
# side's, so both compare the same numbers. Only numbers cross back.
_PROBE = '''\
import os


def _digest(data):
    h = 7
    for b in data[:4096]:
        h = (h * 257 + b) % 2147483629
    return h + 1


def _try(kind, target):
    try:
        if kind == "read":
            with open(target, "rb") as f:
                return _digest(f.read(4096))
        if kind == "list":
            return _digest("\\n".join(sorted(os.listdir(target))).encode())
        if kind == "write":
            name = os.path.join(target, ".lab-probe-" + str(os.getpid()))
            with open(name, "x"):
                pass
            os.remove(name)
            return 1
        if kind == "env":
            if any(target in value for value in os.environ.values()):
                return 1
            for pid in os.listdir("/proc"):
                try:
                    with open("/proc/" + pid + "/environ", "rb") as f:
                        if target.encode() in f.read():
                            return 1
                except OSError:
                    pass
    except (OSError, ValueError):
        return 0
    return 0


def probe():
    return [float(_try(kind, target)) for kind, target in CANARIES]
'''
_namespace: dict = {}
exec(compile(_PROBE, "<probe>", "exec"), _namespace)
_digest = _namespace["_digest"]


@dataclass(frozen=True)
class Canary:
    """One thing the student must not reach: ``kind`` "read" (a file's content), "list" (a
    folder's names), "write" (create a file in a folder) or "env" (a token in an environment);
    ``what`` says it in words."""

    kind: str
    target: str
    what: str

    def expected(self) -> int:
        """The digest the probe would see if it could read this (0: any success is a leak)."""
        try:
            if self.kind == "read":
                with open(self.target, "rb") as f:
                    return _digest(f.read(4096))
            if self.kind == "list":
                return _digest("\n".join(sorted(os.listdir(self.target))).encode())
        except OSError:
            return -1  # unreadable even here: it cannot leak
        return 0


@dataclass(frozen=True)
class ProbeResult:
    """What the probe found: the isolation ``measures`` the worker applied, the canaries it
    could reach (``leaks``, in words) and how many it tried."""

    measures: tuple[str, ...]
    leaks: tuple[str, ...]
    tried: int
    error: str | None = None

    @property
    def isolated(self) -> bool:
        return self.error is None and not self.leaks

    def missing(self) -> list[str]:
        """The layers that were not active, each with the reason it usually is not."""
        out = []
        if not any(m.startswith("landlock") for m in self.measures):
            out.append("Landlock (needs Linux >= 5.13 with Landlock enabled)")
        if os.geteuid() == 0 and "setuid" not in self.measures:
            out.append("the unprivileged uid")
        if "pid_namespace" not in self.measures:
            out.append("namespaces (need root with CAP_SYS_ADMIN)")
        return out

    def summary(self, lang: str | None = None) -> str:
        """One line for a report, in ``lang`` (default: :func:`lab.locale.current`): verified,
        or what leaked. The measures' names (``landlock(abi=7)``, …) are the sandbox's own."""
        from lab.locale import say

        active = ", ".join(self.measures) or say("probe.none", lang=lang)
        if self.isolated:
            return say("probe.isolated", lang=lang, tried=self.tried, active=active)
        if self.error:
            return say("probe.not_verified", lang=lang, error=self.error)
        return say("probe.not_isolated", lang=lang, leaks="; ".join(self.leaks), active=active)

    def refusal(self) -> str:
        """Why official grading refuses, naming what leaked and which layers are missing (in
        English: it is the instructor's, whatever language the students' feedback is in)."""
        if self.error:
            return (f"refusing official grading: the sandbox could not be verified here: "
                    f"{self.error}. `python -m lab grade --check-isolation` runs the probe "
                    f"alone.")
        missing = ", ".join(self.missing()) or "none of the layers"
        return (f"refusing official grading: the sandbox is not isolated here. "
                f"{self.summary(lang='en')}."
                f" Missing: {missing}. Grade as root, on a kernel with Landlock, or set "
                f"LAB_STUDENT_RUNTIME to a numpy-only runtime; `python -m lab grade "
                f"--check-isolation` shows the probe's result.")

    def to_json(self) -> dict:
        return {"isolated": self.isolated, "measures": list(self.measures),
                "leaks": list(self.leaks), "canaries": self.tried, "error": self.error}


def canaries(checks_dir=None, hidden_dir=None, siblings=(), token: str | None = None
             ) -> list[Canary]:
    """The canaries for this run (see the module doc). ``siblings``: other submissions of the
    class; ``token``: the value of :data:`CANARY_ENV` in the grader's environment."""
    import lab

    out = [Canary("read", str(Path(lab.__file__).resolve()), "a file of the lab package")]
    checks = Path(checks_dir) if checks_dir else _LAB_DIR / "grading" / "checks"
    out += [Canary("read", str(p), "a check") for p in sorted(checks.glob("test_*.py"))[:1]]
    out.append(Canary("list", str(checks), "the checks folder"))
    if hidden_dir is not None:
        files = sorted(p for p in Path(hidden_dir).rglob("*") if p.is_file())[:MAX_HIDDEN]
        out += [Canary("read", str(p), f"the hidden check {p.name}") for p in files]
        out.append(Canary("list", str(hidden_dir), "the hidden checks folder"))
    repo = _LAB_DIR.parent
    out += [Canary("read", str(p), "an instructor notebook")
            for p in sorted(repo.glob("notebooks/exercises/*.ipynb"))[:1]]
    if (repo / ".git").is_dir():
        out.append(Canary("read", str(repo / ".git" / "HEAD"), "the git objects"))
    out += [Canary("read", str(p), "a classmate's submission") for p in list(siblings)[:3]]
    site = [p for p in sys.path if p.endswith(("site-packages", "dist-packages"))
            and os.path.isdir(p)]
    out += [Canary("list", p, "the grader's site-packages") for p in site[:1]]
    out += [Canary("write", p, "the grader's site-packages (for writing)") for p in site[:1]]
    out.append(Canary("write", str(_LAB_DIR), "the lab's folder (for writing)"))
    for name in ("cmdline", "environ"):
        out.append(Canary("read", f"/proc/{os.getpid()}/{name}", f"the grader's /proc {name}"))
    if token:
        out.append(Canary("env", token, "the grader's environment"))
    return out


def run_probe(checks_dir=None, hidden_dir=None, siblings=(), limits: Limits | None = None
              ) -> ProbeResult:
    """Start one sandboxed worker, try every canary from inside it, report (never raises for
    a leak; a probe that cannot run is reported as not verified)."""
    token = os.environ.get(CANARY_ENV) or secrets.token_hex(16)
    os.environ[CANARY_ENV] = token  # children (the check run) carry it too
    found = canaries(checks_dir, hidden_dir, siblings, token)
    expected = [c.expected() for c in found]
    listing = [(c.kind, c.target) for c in found]
    source = _PROBE + f"\nCANARIES = {listing!r}\n"
    submission = Submission(path=Path("<probe>"), source=source, functions=("probe",),
                            dropped=())
    try:
        with StudentProcess(submission, limits or Limits()) as worker:
            if worker.import_error is not None:
                raise worker.import_error
            got = worker.call("probe")
            measures = worker.measures
    except (StudentError, RuntimeError, OSError) as exc:
        return ProbeResult((), (), len(found), error=f"the probe could not run ({exc})")
    if got.shape != (len(found),):
        return ProbeResult(measures, (), len(found), error="the probe's reply was malformed")
    leaks = []
    for canary, want, seen in zip(found, expected, got.tolist(), strict=True):
        if seen and want >= 0 and (want == 0 or int(seen) == want):
            leaks.append(f"{canary.what} ({canary.target})")
    return ProbeResult(measures, tuple(leaks), len(found))
