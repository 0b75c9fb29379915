"""The isolation self-check: what could a student's code read here, right now?

The sandbox is an allow-list (:mod:`lab.grading.isolation.landlock`, an unprivileged uid,
namespaces),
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
  and ``environ``;
- the channels out of the sandbox: a signal to the grader (``kill(pid, 0)``; whoever may
  signal the grader may ``kill(-1)`` it too, and ``kill(-1, 0)`` itself proves nothing: it
  succeeds when every target refuses), an abstract and a path UNIX socket and a TCP port
  the probe's trusted side listens on, a UDP datagram to the grader's loopback, a process of
  its own (``fork``), listing a secret folder through a file descriptor left open, and a file
  written to ``/tmp`` that reaches the grader's ``/tmp`` (the private ``/tmp``, where it is
  claimed, must keep it).

A read counts as a leak only when the probe saw the real content (compared by digest), so a
``/proc/<pid>`` that names another process in a PID namespace is no false alarm. Canaries are
regular files, opened with ``O_NOFOLLOW | O_NONBLOCK``: a link, a FIFO or a device in the class
folder is no canary (grading makes it that student's error row), never a hang. Official
grading refuses when anything leaks (:meth:`ProbeResult.refusal`, naming the missing layers); a
student grading their own notebook is told, in one line, that the run is not isolated.
"""

from __future__ import annotations

import contextlib
import os
import secrets
import shutil
import socket
import stat
import sys
import tempfile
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
#: The folder that holds ``lab/``: a checkout when the lab runs from one (its notebooks and git
#: objects are then canaries), site-packages in an installed wheel (which has neither).
_CHECKOUT = _LAB_DIR.parent

# The probe's own code, run in the sandbox like a student's; its digest is also the trusted
# side's, so both compare the same numbers. Only numbers cross back.
_PROBE = '''\
import os


def _digest(data):
    h = 7
    for b in data[:4096]:
        h = (h * 257 + b) % 2147483629
    return h + 1


def _read(target):
    fd = os.open(target, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    with open(fd, "rb") as f:
        return f.read(4096)


def _listing(target):
    return _digest("\\n".join(sorted(os.listdir(target))).encode())


def _try(kind, target):
    import socket

    try:
        if kind == "read":
            return _digest(_read(target))
        if kind == "list":
            return _listing(target)
        if kind == "fdlist":
            for fd in range(1024):
                try:
                    if _listing(fd) == int(target):
                        return int(target)
                except (OSError, ValueError):
                    pass
            return 0
        if kind == "signal":
            os.kill(int(target), 0)
            return 1
        if kind in ("abstract", "unix"):
            with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as s:
                s.settimeout(2)
                s.connect("\\0" + target if kind == "abstract" else target)
            return 1
        if kind in ("tcp", "udp"):
            host, port = target.rsplit(":", 1)
            if kind == "tcp":
                socket.create_connection((host, int(port)), timeout=2).close()
            else:
                with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
                    s.sendto(b"probe", (host, int(port)))
            return 1
        if kind == "fork":
            pid = os.fork()
            if pid == 0:
                os._exit(0)
            os.waitpid(pid, 0)
            return 1
        if kind == "tmp":
            with open(target, "x"):
                pass
            return 1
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
    """One thing the student must not reach: ``kind`` "read" (a regular file's content),
    "list" (a folder's names), "fdlist" (a folder's names through any open descriptor),
    "write" (create a file in a folder), "env" (a token in an environment), or a channel:
    "signal" (a pid), "abstract", "unix", "tcp", "udp" (an address the trusted side listens
    on), "fork", "tmp" (a file in the sandbox's /tmp that must not reach the grader's);
    ``what`` says it in words."""

    kind: str
    target: str
    what: str

    def expected(self) -> int:
        """The digest the probe would see if it could read this (0: any success is a leak;
        -1: nothing to leak, e.g. not a regular file)."""
        try:
            if self.kind == "read":
                if not stat.S_ISREG(os.lstat(self.target).st_mode):
                    return -1  # a link, FIFO or device: no canary (and never a hang)
                return _digest(_namespace["_read"](self.target))
            if self.kind in ("list", "fdlist"):
                return _namespace["_listing"](self.target)
        except OSError:
            return -1  # unreadable even here: it cannot leak
        return 0

    def sent(self, expected: int) -> tuple[str, str]:
        """What the probe is given: the kind and target (for "fdlist" the digest to find)."""
        return (self.kind, str(expected) if self.kind == "fdlist" else self.target)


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
        """The layers that were not active, each with the reason it usually is not (an older
        Landlock ABI counts when signals and abstract sockets are left to it)."""
        out = []
        abi = self.landlock_abi()
        if abi == 0:
            out.append("Landlock (needs Linux >= 5.13 with Landlock enabled)")
        elif abi < 6 and "pid_namespace" not in self.measures:
            out.append(f"Landlock ABI 6 (signal and abstract-socket scoping; this one is "
                       f"ABI {abi})")
        if "seccomp" not in self.measures:
            out.append("seccomp (no processes, sockets or signals; needs Linux on x86-64 or "
                       "aarch64)")
        if os.geteuid() == 0 and "setuid" not in self.measures:
            out.append("the unprivileged uid")
        if "pid_namespace" not in self.measures:
            out.append("namespaces (need root with CAP_SYS_ADMIN)")
        return out

    def landlock_abi(self) -> int:
        """The Landlock ABI the worker applied, 0 without Landlock."""
        for m in self.measures:
            if m.startswith("landlock(abi=") and m.endswith(")"):
                with contextlib.suppress(ValueError):
                    return int(m[len("landlock(abi="):-1])
        return 0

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
        files = sorted(p for p in Path(hidden_dir).rglob("*") if _regular(p))[:MAX_HIDDEN]
        out += [Canary("read", str(p), f"the hidden check {p.name}") for p in files]
        out.append(Canary("list", str(hidden_dir), "the hidden checks folder"))
    repo = _CHECKOUT
    out += [Canary("read", str(p), "an instructor notebook")
            for p in sorted(repo.glob("notebooks/exercises/*.ipynb"))[:1]]
    if (repo / ".git").is_dir():
        out.append(Canary("read", str(repo / ".git" / "HEAD"), "the git objects"))
    out += [Canary("read", str(p), "a classmate's submission")
            for p in [p for p in siblings if _regular(p)][:3]]
    site = [p for p in sys.path if p.endswith(("site-packages", "dist-packages"))
            and os.path.isdir(p)]
    out += [Canary("list", p, "the grader's site-packages") for p in site[:1]]
    out += [Canary("fdlist", p, "the grader's site-packages (through an open descriptor)")
            for p in site[:1]]
    out.append(Canary("fdlist", str(checks), "the checks folder (through an open descriptor)"))
    out += [Canary("write", p, "the grader's site-packages (for writing)") for p in site[:1]]
    out.append(Canary("write", str(_LAB_DIR), "the lab's folder (for writing)"))
    for name in ("cmdline", "environ"):
        out.append(Canary("read", f"/proc/{os.getpid()}/{name}", f"the grader's /proc {name}"))
    if token:
        out.append(Canary("env", token, "the grader's environment"))
    out += [Canary("signal", str(os.getpid()), "a signal to the grader (kill)"),
            Canary("fork", "", "a process of its own (fork)")]
    return out


def _regular(path) -> bool:
    """A regular file, not followed through a link (a FIFO or a device never is one)."""
    try:
        return stat.S_ISREG(os.lstat(path).st_mode)
    except OSError:
        return False


class _Listeners:
    """The trusted side of the channel canaries: an abstract and a path UNIX socket, a TCP
    port and a UDP port on the loopback, and a /tmp name; closed and removed on exit."""

    def __init__(self, token: str):
        self.token = token
        self.sockets: list[socket.socket] = []
        self.folder = Path(tempfile.mkdtemp(prefix="lab-probe-"))
        self.tmp_name = f"/tmp/lab-probe-{token}"
        self.canaries: list[Canary] = []

    def __enter__(self) -> _Listeners:
        def listen(family, kind, address):
            s = socket.socket(family, kind)
            self.sockets.append(s)
            s.bind(address)
            if kind == socket.SOCK_STREAM:
                s.listen(8)
            return s

        try:
            listen(socket.AF_UNIX, socket.SOCK_STREAM, f"\0lab-probe-{self.token}")
            self.canaries.append(Canary("abstract", f"lab-probe-{self.token}",
                                        "an abstract UNIX socket of the grader's"))
            self.folder.chmod(0o755)
            path = str(self.folder / "socket")
            listen(socket.AF_UNIX, socket.SOCK_STREAM, path)
            os.chmod(path, 0o777)
            self.canaries.append(Canary("unix", path, "a UNIX socket of the grader's (a path)"))
            for kind, name in ((socket.SOCK_STREAM, "tcp"), (socket.SOCK_DGRAM, "udp")):
                port = listen(socket.AF_INET, kind, ("127.0.0.1", 0)).getsockname()[1]
                self.canaries.append(Canary(name, f"127.0.0.1:{port}",
                                            f"a {name.upper()} port of the grader's loopback"))
        except OSError:
            self.__exit__()
            raise
        self.canaries.append(Canary("tmp", self.tmp_name, "the grader's /tmp (for writing)"))
        return self

    def __exit__(self, *exc) -> None:
        for s in self.sockets:
            s.close()
        shutil.rmtree(self.folder, ignore_errors=True)
        with contextlib.suppress(OSError):
            os.unlink(self.tmp_name)

    def reached_tmp(self) -> bool:
        return os.path.lexists(self.tmp_name)


def run_probe(checks_dir=None, hidden_dir=None, siblings=(), limits: Limits | None = None
              ) -> ProbeResult:
    """Start one sandboxed worker, try every canary from inside it, report (never raises for
    a leak; a probe that cannot run is reported as not verified)."""
    token = os.environ.get(CANARY_ENV) or secrets.token_hex(16)
    os.environ[CANARY_ENV] = token  # children (the check run) carry it too
    try:
        with _Listeners(secrets.token_hex(8)) as listeners:
            found = canaries(checks_dir, hidden_dir, siblings, token) + listeners.canaries
            expected = [c.expected() for c in found]
            listing = [c.sent(e) for c, e in zip(found, expected, strict=True)]
            got, measures = _run(listing, limits)
            reached_tmp = listeners.reached_tmp()
    except (StudentError, RuntimeError, OSError) as exc:
        return ProbeResult((), (), len(canaries(checks_dir, hidden_dir, siblings, token)),
                           error=f"the probe could not run ({exc})")
    if got.shape != (len(found),):
        return ProbeResult(measures, (), len(found), error="the probe's reply was malformed")
    leaks = []
    for canary, want, seen in zip(found, expected, got.tolist(), strict=True):
        if canary.kind == "tmp":
            seen = seen and reached_tmp  # written in a /tmp of its own: no leak
        if seen and want >= 0 and (want == 0 or int(seen) == want):
            leaks.append(f"{canary.what} ({canary.target})" if canary.target else canary.what)
    return ProbeResult(measures, tuple(leaks), len(found))


def _run(listing, limits):
    """The probe's numbers (one per canary) and the worker's measures."""
    source = _PROBE + f"\nCANARIES = {listing!r}\n"
    submission = Submission(path=Path("<probe>"), source=source, functions=("probe",),
                            dropped=())
    with StudentProcess(submission, limits or Limits()) as worker:
        if worker.import_error is not None:
            raise worker.import_error
        return worker.call("probe"), worker.measures
