"""Calling a student's functions in an isolated worker process (the trusted side).

Student code never runs in the process that computes the score. :class:`StudentProcess` starts
``lab/grading/worker.py`` and talks to it over pipes, one JSON line each way per call; only
numbers cross back, and they are rebuilt here into fresh ``float64`` arrays::

    with StudentProcess(load_submission("ex1.ipynb")) as student:
        A = student.call("rot_x", 0.3)          # np.ndarray, shape whatever the student returned
        student.call("rot_y", [0.1, 0.2])       # lists/tuples/arrays arrive as float64 arrays

A call that fails raises :class:`StudentError` with a ``kind`` the checks can score and a
``message`` the student can act on.

The security model, in one screen
---------------------------------
The student's code is hostile. It may read an **allow-list**: the standard library (without
its ``site-packages``), numpy (its own directory, or a prepared numpy-only runtime named by
``LAB_STUDENT_RUNTIME``) and its scratch folder; nothing else: not the lab, the checks, hidden
checks, notebooks, git objects, classmates, ``/proc`` of the grader or its environment. The
layers, each applied where the machine allows it and listed in :attr:`StudentProcess.measures`:

- ``landlock(abi=N)`` (:mod:`.landlock`; Linux >= 5.13, any user, Docker without extra
  capabilities): reads limited to the allow-list, writes to the scratch, no ``execve``, no
  TCP, no signals or abstract sockets outside the sandbox;
- ``seccomp`` (:mod:`.seccomp`; Linux on x86-64 or aarch64, any user, Docker): no process
  (fork, vfork, clone without ``CLONE_THREAD``, clone3), no program, no socket, no signal to
  another process, no ptrace or io_uring. Threads work. One process then holds the whole
  submission, so ``RLIMIT_AS`` bounds its memory and nothing of it can outlive the worker;
- ``setuid`` (:mod:`.permissions`; the grader is root, as on Gradescope): a uid of its own per
  worker, which reads only what is world-readable;
- ``hidden_paths``, ``private_tmp``, ``pid_namespace``, ``no_network`` (:mod:`.namespaces`;
  root with ``CAP_SYS_ADMIN``, which Docker's default profile withholds): the lab covered in its
  own mount namespace, private size-limited ``/tmp``, ``/var/tmp``, ``/dev/shm``, process 1 of
  its own PID namespace with its own ``/proc``, no network;
- ``rlimits``, ``no_new_privs``, ``pdeathsig`` (everywhere): CPU, memory, file size, open
  files and process limits; setuid binaries gain nothing; the worker dies with the grader.

The layers are an argument; :mod:`lab.grading.isolation.probe` is the proof: before official
grading a
worker started exactly like a student's tries to read canaries and every channel out (signals,
sockets, the network, fork, descriptors left open), and the grader refuses when one is open.
:data:`LAYERS_ENV` narrows the layers and :data:`LANDLOCK_ABI_ENV` caps Landlock's ABI (to
test that refusal).

Always, whatever the layers: a separate interpreter run by path (``python -I -S -B
worker.py``), a scrubbed environment (``PATH=/usr/bin:/bin``, ``HOME``/``TMPDIR`` the scratch,
one BLAS thread), every descriptor closed but the protocol's before Landlock, a fresh scratch
folder deleted on close, its own session and process group killed as a whole on a timeout, a
crash and on close, a wall-clock timeout per call (the function then fails fast). A watchdog
thread, from start to close, every 50 ms: accounts the disk the submission holds where it is
spent (the scratch tree, folders the student made unlistable opened up first, and the files
its processes hold open outside it, deleted ones included, by ``/proc/<pid>/fd``) and stops
it for good past :attr:`Limits.disk_bytes`, or when it writes while the file system has less
than that free; and records the worker's descendants by the kernel's record
(``/proc/<pid>/task/*/children``). The sweep on close kills those, the sandbox uid's processes
and the session's, and reaps what was re-parented here (this process is a child subreaper);
nothing the student can change (an environment variable) decides what is the sandbox's. The
worker drops its privileges itself, after importing numpy and before compiling the student's
code (see ``worker.py``).

**Only plain data crosses back**: the worker accepts only ``float``, ``int``, ``bool``, numpy
scalars, lists and tuples of those and ndarrays (read through the base class; numeric dtypes
only), and sends shape and numbers (at most :data:`MAX_NUMBERS`). This side parses the line
strictly (the request's id, known keys, numbers only, the shape matching the data) and builds a
new array. NaN and infinities pass, so a check can say "your matrix contains NaN".

What cannot be isolated
-----------------------
- The student's code runs *in* the worker's interpreter: it can forge a reply on the protocol
  fd or monkeypatch the worker's conversion code. A forged reply is still parsed strictly and
  must still carry the right numbers; it cannot reach the score or ``results.json``.
- Without Landlock the allow-list is only as good as the other layers: as root, everything
  world-readable stays readable to the sandbox uid (the probe then refuses official grading
  unless the secrets are locked away, as the Gradescope bundle does); as a normal user without
  Landlock there is no isolation at all, and the probe says so.
- Without a private ``/tmp`` the quota is accounted every 50 ms (and at every call), so a fast
  disk may briefly hold more than :attr:`Limits.disk_bytes` (at most what one process writes
  in 50 ms: each file is bounded by :attr:`Limits.file_bytes`, open files by
  :attr:`Limits.open_files`); without Landlock the student may also write ``/tmp`` itself.
- Without seccomp (another machine; the probe then refuses official grading) the memory and
  process limits are per process, and a process that escapes within one watchdog tick is
  found only by the sandbox uid (as root) or its session.
- CPU time is limited per process; threads left running after a call use the CPU until the
  worker is restarted or closed.
- One worker serves all calls of a :class:`StudentProcess`: state a function leaves behind is
  seen by later calls of the same submission, never by another submission.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import select
import shutil
import signal
import stat as stat_mod
import subprocess
import sys
import tempfile
import threading
import time
import weakref
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lab.grading.isolation import permissions
from lab.grading.source import Submission

__all__ = ["KINDS", "MAX_NUMBERS", "Limits", "StudentError", "StudentProcess"]

KINDS = ("missing", "exception", "timeout", "crashed", "bad-output", "import")
MAX_NUMBERS = 10_000  # numbers in one result (a 4x4 frame for 600 configurations, and more)

WORKER = Path(__file__).resolve().with_name("worker.py")
_LAB_DIR = Path(__file__).resolve().parents[2]
_AUTOGRADER = Path(os.environ.get("AUTOGRADER_ROOT") or "/autograder")
_AUTOGRADER_HIDE = (str(_AUTOGRADER / "source"), str(_AUTOGRADER / "results"))
#: The isolation layers, each applied where the machine allows it (all by default).
LAYERS = ("landlock", "seccomp", "uid", "namespaces")
#: The environment variable that narrows :data:`LAYERS` (comma-separated; for testing what
#: the probe reports on a machine that lacks some). Fewer layers never pass unnoticed: the
#: probe finds what leaks and official grading refuses.
LAYERS_ENV = "LAB_SANDBOX_LAYERS"
#: The environment variable that caps the Landlock ABI the worker uses (an integer; to test
#: what the probe finds on an older kernel, e.g. 5: no signal or abstract-socket scoping).
LANDLOCK_ABI_ENV = "LAB_LANDLOCK_ABI"
#: The environment variable naming a prepared numpy-only runtime (see :func:`student_runtime`).
RUNTIME_ENV = "LAB_STUDENT_RUNTIME"
_MAX_LINE = 4 * 1024 * 1024  # bytes of one reply line
_MAX_MESSAGE = 500
_PR_SET_CHILD_SUBREAPER = 36
_WATCH_SECONDS = 0.05  # how often the disk use is accounted and the descendants recorded
_subreaper_pid: int | None = None


@dataclass(frozen=True)
class Limits:
    """Limits of one worker: wall-clock seconds per call and for start-up (import included),
    CPU seconds, address space (with seccomp the whole submission's: it cannot start another
    process), largest file written, processes (the worker's own included; without seccomp),
    open files, bytes of files the submission may hold (its scratch folder and every file it
    holds open, deleted or not: accounted every 50 ms from start to close, and at every call;
    with namespaces also the size of its private ``/tmp``)."""

    call_seconds: float = 5.0
    startup_seconds: float = 15.0
    cpu_seconds: int = 30
    memory_bytes: int = 2 * 1024**3
    file_bytes: int = 16 * 1024**2
    processes: int = 64
    disk_bytes: int = 64 * 1024**2
    open_files: int = 32


class StudentError(Exception):
    """A call of student code that produced no usable result.

    ``kind`` is one of :data:`KINDS`: "missing" (no such function), "exception" (it raised;
    ``exc_type`` names the class, e.g. "ValueError"; sys.exit gives "SystemExit"), "timeout",
    "crashed" (the worker died: os._exit, a signal, a native crash), "bad-output" (the result
    is not numbers, or too many), "import" (importing the submission failed; every call then
    raises it). ``message`` is short and meant for the student.
    """

    def __init__(self, kind: str, message: str, exc_type: str | None = None,
                 exc_bases: tuple[str, ...] = ()):
        if kind not in KINDS:
            raise ValueError(f"unknown StudentError kind {kind!r}")
        super().__init__(message)
        self.kind = kind
        self.message = message
        self.exc_type = exc_type
        #: The built-in ancestors of the student's exception class (e.g. ("ValueError", …) for
        #: a ``class GimbalLock(ValueError)``), so a check can accept subclasses.
        self.exc_bases = tuple(exc_bases)

    def raised(self, *names: str) -> bool:
        """True if the student's code raised one of the built-in exceptions ``names`` or a
        subclass of one (only the class names cross the process boundary)."""
        return self.kind == "exception" and (
            self.exc_type in names or any(b in names for b in self.exc_bases))

    def __reduce__(self):
        return (type(self), (self.kind, self.message, self.exc_type, self.exc_bases))

    def __repr__(self) -> str:
        return f"StudentError({self.kind!r}, {self.message!r}, exc_type={self.exc_type!r})"

    def _copy(self) -> StudentError:
        return StudentError(self.kind, self.message, self.exc_type, self.exc_bases)


class _Timeout(Exception):
    pass


class _Protocol(Exception):
    pass


class _Disk(Exception):
    pass


class StudentProcess:
    """A worker process running one submission; a context manager (see the module doc).

    After ``__enter__``: :attr:`functions` are the callable names the worker found after the
    import, :attr:`import_error` the :class:`StudentError` (kind "import") when the import
    failed, :attr:`measures` the isolation measures the worker applied, :attr:`sandbox_uid` the
    uid the student's code runs as. Not thread-safe: one caller at a time.
    """

    def __init__(self, submission: Submission, limits: Limits = Limits()):
        self.submission = submission
        self.limits = limits
        self.functions: tuple[str, ...] = ()
        self.import_error: StudentError | None = None
        self.measures: tuple[str, ...] = ()
        self.sandbox_uid: int | None = None
        self._failed: dict[str, StudentError] = {}
        self._state = _State()
        self._finalizer = weakref.finalize(self, self._state.close)
        self._started = False
        self._next_id = 1
        self._buf = bytearray()

    # -- lifecycle ------------------------------------------------------------------------------

    def __enter__(self) -> StudentProcess:
        if self._started:
            raise RuntimeError("a StudentProcess can be entered only once")
        self._started = True
        try:
            _become_subreaper()
            st = self._state
            st.outer = Path(tempfile.mkdtemp(prefix="lab-sandbox-"))
            if os.geteuid() == 0 and "uid" in active_layers():
                st.outer.chmod(0o711)
                st.uid, st.gid = permissions.pick_ids()
            self.sandbox_uid = st.uid if st.uid is not None else os.getuid()
            error = self._launch()
            if error is not None:
                self.import_error = error
                st.kill_worker()
        except BaseException:
            self.close()
            raise
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def close(self) -> None:
        """Kill the worker's process group and every leftover descendant; delete the scratch."""
        self._finalizer()

    # -- calls ----------------------------------------------------------------------------------

    def call(self, func: str, *args) -> np.ndarray:
        """Call the student's ``func(*args)`` in the worker; the result as a float64 array.

        Python ints, floats, bools, strings and None are passed as they are; lists, tuples and
        arrays as float64 arrays. Raises :class:`StudentError` (see its kinds).
        """
        if not self._started or not self._finalizer.alive:
            raise RuntimeError("StudentProcess.call outside its `with` block")
        if self.import_error is not None:
            raise self.import_error._copy()
        if not isinstance(func, str):
            raise TypeError(f"a function name is a str, not {type(func).__name__}")
        if func in self._failed:
            raise self._failed[func]._copy()
        if func not in self.functions:
            raise StudentError("missing", f"the submission defines no function {func}()")
        encoded = [_encode_arg(a) for a in args]
        st = self._state
        if st.over_disk:  # stopped for good, whichever call wrote: nothing runs again
            st.kill_worker()
            raise self._disk_error(func)
        if st.proc is not None and st.proc.poll() is not None:
            st.kill_worker()  # it died between calls (a thread of an earlier call): no one to blame
        if st.proc is None:
            error = self._launch()
            if error is not None:
                st.kill_worker()
                self.import_error = StudentError(
                    "import",
                    f"the submission could not be imported again after a failed call: "
                    f"{error.message}",
                )
                raise self.import_error._copy()
        rid = self._next_id
        self._next_id += 1
        deadline = time.monotonic() + self.limits.call_seconds
        try:
            self._drain()
            self._send({"op": "call", "id": rid, "func": func, "args": encoded}, deadline)
            line = self._read_line(deadline)
            if line is None:
                raise self._crash(func)
            return self._parse_reply(line, rid)
        except _Timeout:
            st.kill_worker()
            error = StudentError(
                "timeout",
                f"{func}() did not finish within {self.limits.call_seconds:g} s "
                f"(an endless loop?); it was stopped and is not run again",
            )
        except _Disk:
            st.kill_worker()
            error = self._disk_error(func)
        except _Protocol as exc:
            st.kill_worker()
            error = StudentError(
                "bad-output",
                f"the worker's reply to {func}() was not readable ({exc}); "
                f"the function is not run again",
            )
        except StudentError as exc:
            if exc.kind != "crashed":
                raise
            error = exc
        self._failed[func] = error
        raise error._copy()

    # -- internals ------------------------------------------------------------------------------

    def _launch(self) -> StudentError | None:
        """Start a worker and import the source; the import's error, or None."""
        st = self._state
        st.start_worker(self.limits)
        self._buf.clear()
        deadline = time.monotonic() + self.limits.startup_seconds
        init = {
            "op": "init",
            "limits": {
                "cpu_seconds": int(self.limits.cpu_seconds),
                "memory_bytes": int(self.limits.memory_bytes),
                "file_bytes": int(self.limits.file_bytes),
                "disk_bytes": int(self.limits.disk_bytes),
            },
            "nproc": st.nproc(self.limits.processes),
            "uid": st.uid,
            "gid": st.gid,
            "hide": _hidden_paths(),
            "namespaces": "namespaces" in active_layers(),
            "landlock": "landlock" in active_layers(),
            "landlock_abi": _landlock_abi_cap(),
            "seccomp": "seccomp" in active_layers(),
            "open_files": int(self.limits.open_files),
            **student_runtime(),
            "parent": os.getpid(),
            "max_numbers": MAX_NUMBERS,
            "source": self.submission.source,
        }
        setup_done = False
        try:
            self._send(init, deadline)
            line = self._read_line(deadline)
            try:
                setup = _loads(line) if line is not None else None
            except _Protocol:
                setup = None
            if not (isinstance(setup, dict) and setup.get("phase") == "setup"):
                raise RuntimeError(f"the sandbox worker failed to start:\n{st.log_tail()}")
            if st.uid is not None and setup.get("uid") != st.uid:
                raise RuntimeError("the sandbox worker did not drop its privileges")
            measures = setup.get("measures")
            if isinstance(measures, list) and all(isinstance(m, str) for m in measures):
                self.measures = tuple(measures)
            st.bounded = "private_tmp" in self.measures
            setup_done = True
            line = self._read_line(deadline)
        except RuntimeError:
            st.kill_worker()
            raise
        except _Timeout:
            st.kill_worker()
            if not setup_done:
                raise RuntimeError(
                    f"the sandbox worker did not start within {self.limits.startup_seconds:g} s"
                ) from None
            return StudentError(
                "import",
                f"importing the submission did not finish within "
                f"{self.limits.startup_seconds:g} s (an endless loop at the top level?)",
            )
        except _Protocol as exc:
            st.kill_worker()
            return StudentError("import", f"the worker's reply was not readable ({exc})")
        except _Disk:
            st.kill_worker()
            return StudentError("import", f"importing the submission wrote more than "
                                          f"{self.limits.disk_bytes / 1024**2:g} MB of files")
        if line is None:
            status = st.wait_status()
            return StudentError(
                "import", f"the worker ended while importing the submission ({status})"
            )
        try:
            reply = _loads(line)
        except _Protocol:
            reply = None
        if not isinstance(reply, dict) or reply.get("phase") != "import":
            return StudentError("import", "the worker's reply was not readable")
        if reply.get("ok") is True:
            names = reply.get("functions")
            if not (isinstance(names, list) and all(isinstance(n, str) for n in names)):
                return StudentError("import", "the worker's reply was not readable")
            self.functions = tuple(n[:200] for n in names[:1000])
            return None
        exc_type = _text(reply.get("exc_type"), 100) or None
        message = _text(reply.get("message"), _MAX_MESSAGE) or "the import failed"
        return StudentError("import", f"importing the submission failed: {message}", exc_type)

    def _disk_error(self, func: str) -> StudentError:
        return StudentError(
            "crashed",
            f"{func}() wrote more than {self.limits.disk_bytes / 1024**2:g} MB of files; "
            f"it was stopped and is not run again",
        )

    def _crash(self, func: str) -> StudentError:
        status = self._state.wait_status()
        self._state.kill_worker()
        return StudentError(
            "crashed",
            f"the worker process running {func}() died ({status}); "
            f"the function is not run again",
        )

    def _send(self, obj, deadline: float) -> None:
        proc = self._state.proc
        assert proc is not None and proc.stdin is not None
        fd = proc.stdin.fileno()
        data = memoryview(json.dumps(obj, allow_nan=True, separators=(",", ":")).encode() + b"\n")
        while data:
            try:
                n = os.write(fd, data)
            except BlockingIOError:
                n = 0
            except BrokenPipeError:
                return  # the worker is gone; the read that follows reports it
            data = data[n:]
            if data:
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    raise _Timeout
                _wait_for(fd, select.POLLOUT, remaining)

    def _drain(self) -> None:
        """Discard anything the worker wrote between calls (nothing, unless forged)."""
        self._buf.clear()
        proc = self._state.proc
        assert proc is not None and proc.stdout is not None
        fd = proc.stdout.fileno()
        while _wait_for(fd, select.POLLIN, 0):
            if not os.read(fd, 1 << 16):
                break

    def _read_line(self, deadline: float) -> bytes | None:
        """One line from the worker; None at end of file; _Timeout after the deadline."""
        proc = self._state.proc
        assert proc is not None and proc.stdout is not None
        fd = proc.stdout.fileno()
        while True:
            i = self._buf.find(b"\n")
            if i >= 0:
                line = bytes(self._buf[:i])
                del self._buf[: i + 1]
                return line
            if len(self._buf) > _MAX_LINE:
                raise _Protocol("a reply longer than 4 MB")
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise _Timeout
            if not _wait_for(fd, select.POLLIN, min(remaining, 0.05)):
                self._check_disk()
                continue
            chunk = os.read(fd, 1 << 16)
            if not chunk:
                if self._state.over_disk:
                    raise _Disk
                return None
            self._buf += chunk

    def _check_disk(self) -> None:
        """_Disk when the submission holds more files than the limit (see :meth:`_State.over`)."""
        st = self._state
        if st.over_disk or st.over(self.limits):
            st.over_disk = True  # stopped for good: every later call fails fast
            raise _Disk

    def _parse_reply(self, line: bytes, rid: int) -> np.ndarray:
        reply = _loads(line)
        if not isinstance(reply, dict):
            raise _Protocol("not a JSON object")
        if reply.get("id") != rid or type(reply.get("id")) is not int:
            raise _Protocol("the reply of another call")
        ok = reply.get("ok")
        if ok is True:
            shape, data = reply.get("shape"), reply.get("data")
            if not (isinstance(shape, list) and len(shape) <= 32):
                raise _Protocol("no shape")
            if not all(type(n) is int and 0 <= n <= MAX_NUMBERS for n in shape):
                raise _Protocol("a bad shape")
            if not isinstance(data, list) or len(data) != math.prod(shape):
                raise _Protocol("the numbers do not match the shape")
            if len(data) > MAX_NUMBERS or not all(type(x) in (int, float) for x in data):
                raise _Protocol("not numbers")
            try:
                return np.array(data, dtype=np.float64).reshape(shape)
            except (OverflowError, ValueError) as exc:
                raise _Protocol("not numbers") from exc
        if ok is not False:
            raise _Protocol("neither ok nor an error")
        kind = reply.get("kind")
        if kind not in ("exception", "bad-output", "missing"):
            raise _Protocol("an unknown kind of error")
        message = _text(reply.get("message"), _MAX_MESSAGE) or kind
        exc_type = (_text(reply.get("exc_type"), 100) or None) if kind == "exception" else None
        bases = reply.get("exc_bases") if kind == "exception" else None
        bases = tuple(_text(b, 100) for b in bases[:8]) if isinstance(bases, list) else ()
        raise StudentError(kind, message, exc_type, bases)


class _State:
    """Everything that must be cleaned up, kept apart from StudentProcess for the finalizer."""

    def __init__(self):
        self.outer: Path | None = None
        self.scratch: Path | None = None
        self.proc: subprocess.Popen | None = None
        self.log = None
        self.uid: int | None = None
        self.gid: int | None = None
        self.sessions: set[int] = set()
        #: Every process seen below a worker (the kernel's record, taken every
        #: _WATCH_SECONDS): what must be dead before the scratch goes.
        self.seen: set[int] = set()
        self.starts = 0
        self.bounded = False  # a private, size-limited /tmp holds the scratch
        self.over_disk = False
        self.pidfd: int | None = None
        self._stop: threading.Event | None = None
        self._watcher: threading.Thread | None = None

    def nproc(self, processes: int) -> int:
        if self.uid is not None:
            return processes
        return permissions.count_user_processes(os.getuid()) + processes

    def start_worker(self, limits: Limits) -> None:
        assert self.outer is not None
        self.starts += 1
        self.scratch = self.outer / f"scratch-{self.starts}"
        self.scratch.mkdir(mode=0o700)
        if self.uid is not None:
            os.chown(self.scratch, self.uid, self.gid)
        if self.log is not None:
            self.log.close()
        self.log = open(self.outer / f"worker-{self.starts}.log", "w+b")
        env = {
            "PATH": "/usr/bin:/bin",
            "HOME": str(self.scratch),
            "TMPDIR": str(self.scratch),
            "LANG": "C.UTF-8",
            "OPENBLAS_NUM_THREADS": "1",
            "OMP_NUM_THREADS": "1",
            "MKL_NUM_THREADS": "1",
            "PYTHONDONTWRITEBYTECODE": "1",
            "MPLBACKEND": "Agg",
        }
        for name in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE"):
            if name in os.environ:
                env[name] = os.environ[name]
        if not sys.executable:
            raise RuntimeError("no Python interpreter to run the sandbox worker with")
        self.proc = subprocess.Popen(
            [sys.executable, "-I", "-S", "-B", str(WORKER)],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            stderr=self.log,
            cwd=self.scratch,
            env=env,
            start_new_session=True,
            close_fds=True,
        )
        # Only the current worker's session: an older worker's pid may belong to someone else now.
        self.sessions = {self.proc.pid}
        self.seen = set()
        self.bounded = False
        with contextlib.suppress(OSError, AttributeError):
            self.pidfd = os.pidfd_open(self.proc.pid)  # signals reach this process, never a reuse
        os.set_blocking(self.proc.stdin.fileno(), False)
        self._stop = threading.Event()
        self._watcher = threading.Thread(target=self._watch, args=(self.proc, limits, self._stop),
                                         name="lab-sandbox-watch", daemon=True)
        self._watcher.start()

    def usage(self, pid: int) -> int:
        """Bytes of files the submission holds: its scratch tree, and the regular files that
        the worker (``pid``) and its descendants hold open outside the tree: deleted ones, and
        ones open for writing elsewhere (the kernel's record in ``/proc/<pid>/fd``). With a
        private ``/tmp`` (:attr:`bounded`), that file system's own size bounds what is on it."""
        total = 0
        scratch = os.fspath(self.scratch) + "/" if self.scratch is not None else None
        if scratch is not None and not self.bounded:
            total = _usage(self.scratch, 1 << 62)
        for p in {pid} | permissions.descendants(pid):
            try:
                fds = os.listdir(f"/proc/{p}/fd")
            except OSError:
                continue
            for fd in fds:
                try:
                    target = os.readlink(f"/proc/{p}/fd/{fd}")
                    info = os.stat(f"/proc/{p}/fd/{fd}")
                except OSError:
                    continue
                if not stat_mod.S_ISREG(info.st_mode) or target.startswith("/dev/"):
                    continue
                if self.bounded and target.startswith(PRIVATE_TMP_PREFIXES):
                    continue
                deleted = target.endswith(" (deleted)")
                if not deleted and ((scratch is not None and target.startswith(scratch))
                                    or not _open_for_writing(p, fd)):
                    continue
                total += info.st_blocks * 512
        return total

    def over(self, limits: Limits) -> bool:
        """Whether the submission holds more than :attr:`Limits.disk_bytes` of files, or
        writes while its scratch's file system is nearly full (less than that left free)."""
        proc = self.proc
        if proc is None or proc.returncode is not None:
            return False
        used = self.usage(proc.pid)
        if used > limits.disk_bytes:
            return True
        if used > 1024**2 and self.outer is not None:
            with contextlib.suppress(OSError):
                fs = os.statvfs(self.outer)
                return fs.f_bavail * fs.f_frsize < limits.disk_bytes
        return False

    def _watch(self, proc: subprocess.Popen, limits: Limits, stop: threading.Event) -> None:
        """From start to close, every _WATCH_SECONDS: record the worker's descendants, and
        stop the worker (SIGKILL through its pidfd) when it is over its disk quota."""
        while not stop.wait(_WATCH_SECONDS):
            if proc is not self.proc or proc.returncode is not None:
                return
            try:
                self.seen |= permissions.descendants(proc.pid)
                if self.over(limits):
                    self.over_disk = True
                    self._signal(proc, signal.SIGKILL)
                    return
            except Exception:  # a vanished process or folder: try again at the next tick
                continue

    def _signal(self, proc: subprocess.Popen, sig: int) -> None:
        """Signal the worker through its pidfd (or, without one, its pid while it is unreaped:
        the number cannot belong to anyone else then)."""
        if proc is not self.proc:
            return
        with contextlib.suppress(OSError):
            if self.pidfd is not None:
                signal.pidfd_send_signal(self.pidfd, sig)
            elif proc.returncode is None:
                os.kill(proc.pid, sig)

    def log_tail(self) -> str:
        if self.log is None:
            return ""
        self.log.flush()
        self.log.seek(0)
        return self.log.read()[-2000:].decode(errors="replace")

    def wait_status(self) -> str:
        """How the worker ended, in words (waits up to 2 s for it to end)."""
        proc = self.proc
        if proc is None:
            return "it was stopped"
        try:
            code = proc.wait(timeout=2)
        except subprocess.TimeoutExpired:
            return "it closed its channel to the grader"
        if code >= 0:
            return f"exit status {code}: os._exit or a crash in native code"
        sig = -code
        try:
            name = signal.Signals(sig).name
        except ValueError:
            name = f"signal {sig}"
        why = {
            "SIGXCPU": "more than the CPU time allowed",
            "SIGSEGV": "a segmentation fault",
            "SIGKILL": "killed, perhaps for using too much memory",
            "SIGXFSZ": "a file larger than allowed",
        }.get(name)
        return f"killed by {name}" + (f": {why}" if why else "")

    def kill_worker(self) -> None:
        if self._stop is not None:
            self._stop.set()
        proc = self.proc
        if proc is not None:
            with contextlib.suppress(OSError):
                self.seen |= permissions.descendants(proc.pid)
            self._signal(proc, signal.SIGKILL)
        self.proc = None
        if self.pidfd is not None:
            with contextlib.suppress(OSError):
                os.close(self.pidfd)
            self.pidfd = None
        if proc is not None:
            with contextlib.suppress(ProcessLookupError, PermissionError):
                os.killpg(proc.pid, signal.SIGKILL)
            for stream in (proc.stdin, proc.stdout):
                with contextlib.suppress(OSError):
                    stream.close()
            with contextlib.suppress(subprocess.TimeoutExpired):
                proc.wait(timeout=10)
        self.sweep()
        if self.scratch is not None:
            _rmtree(self.scratch)
            self.scratch = None

    def sweep(self, seconds: float = 5.0) -> None:
        """Kill every leftover process of the sandbox and reap those re-parented to us.

        The sandbox's processes, by the kernel's record only: the descendants seen below the
        worker (:attr:`seen`) and theirs, those of the sandbox's own uid, the members of the
        worker's session. A seen pid counts only while it is this process's child (re-parented
        here: this process is a child subreaper) or a descendant of one, so that a number the
        kernel gave to someone else meanwhile is never killed.
        """
        if not self.sessions:
            return
        me = os.getpid()
        known: set[int] = set()
        deadline = time.monotonic() + seconds
        while True:
            adopted = permissions.children(me) & self.seen
            found = permissions.scan(self.uid, self.sessions, adopted)
            for pid in adopted:
                info = permissions.stat(pid)
                if info is not None:
                    found[pid] = (info[0], info[1])
            self.seen |= found.keys()
            known.update(found)
            alive = [pid for pid, (state, _) in found.items() if state != "Z"]
            for pid in alive:
                with contextlib.suppress(ProcessLookupError, PermissionError):
                    os.kill(pid, signal.SIGKILL)
            for pid in list(known):
                info = found.get(pid) or permissions.stat(pid)
                if info is None:
                    known.discard(pid)
                elif info[1] == me:
                    with contextlib.suppress(ChildProcessError):
                        if os.waitpid(pid, os.WNOHANG)[0]:
                            known.discard(pid)
            # done when nothing of the sandbox is left, not even a zombie to reap (a process
            # killed just now may be re-parented here a moment later)
            if not known or time.monotonic() > deadline:
                return
            time.sleep(0.002)

    def close(self) -> None:
        self.kill_worker()
        if self.log is not None:
            self.log.close()
            self.log = None
        if self.outer is not None:
            _rmtree(self.outer)
            self.outer = None


# -- helpers ----------------------------------------------------------------------------------


def _wait_for(fd: int, event: int, seconds: float) -> bool:
    """Whether ``fd`` is ready for ``event`` (or hung up) within ``seconds``."""
    poller = select.poll()
    poller.register(fd, event)
    return bool(poller.poll(max(0, math.ceil(seconds * 1000))))


def _encode_arg(x):
    if x is None or isinstance(x, bool | str):
        return x
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, int | np.integer):
        return int(x)
    if isinstance(x, float | np.floating):
        return float(x)
    if isinstance(x, list | tuple | np.ndarray):
        arr = np.asarray(x, dtype=np.float64)
        if arr.size > MAX_NUMBERS:
            raise ValueError(f"an argument with more than {MAX_NUMBERS} numbers")
        return {"shape": list(arr.shape), "data": arr.ravel().tolist()}
    raise TypeError(f"cannot pass a {type(x).__name__} to student code")


_CONSTANTS = {"NaN": math.nan, "Infinity": math.inf, "-Infinity": -math.inf}


def _loads(line: bytes):
    try:
        return json.loads(line, parse_constant=_CONSTANTS.__getitem__)
    except (ValueError, KeyError, RecursionError) as exc:
        raise _Protocol("not JSON") from exc


def _text(value, limit: int) -> str:
    if not isinstance(value, str):
        return ""
    value = "".join(c if c.isprintable() else "?" for c in value[: limit * 2])
    return value if len(value) <= limit else value[: limit - 1] + "…"


#: Where a private ``/tmp`` lives (the worker's mount namespace: see namespaces.PRIVATE_TMP).
PRIVATE_TMP_PREFIXES = ("/tmp/", "/var/tmp/", "/dev/shm/")


def _open_for_writing(pid: int, fd: str) -> bool:
    """Whether ``fd`` of ``pid`` is open for writing (O_WRONLY or O_RDWR; unknown: yes)."""
    try:
        with open(f"/proc/{pid}/fdinfo/{fd}", "rb") as f:
            for line in f:
                if line.startswith(b"flags:"):
                    return int(line.split()[1], 8) & 3 != 0
    except (OSError, ValueError, IndexError):
        pass
    return True


def _landlock_abi_cap() -> int | None:
    """The Landlock ABI cap set by :data:`LANDLOCK_ABI_ENV`, or None."""
    value = os.environ.get(LANDLOCK_ABI_ENV, "").strip()
    if not value:
        return None
    if not value.isdigit():
        raise ValueError(f"{LANDLOCK_ABI_ENV} must be a whole number; got {value!r}")
    return int(value)


def active_layers() -> set[str]:
    """The layers to try: :data:`LAYERS`, narrowed by :data:`LAYERS_ENV` when it is set."""
    chosen = os.environ.get(LAYERS_ENV)
    if chosen is None:
        return set(LAYERS)
    return {name.strip() for name in chosen.split(",")} & set(LAYERS)


def student_runtime() -> dict[str, list[str]]:
    """What the student's interpreter may import beyond the standard library: numpy alone.

    ``paths``: the ``sys.path`` entries; ``runtime``: the trees Landlock lets it read (numpy's
    package directory and its bundled libraries, not the ``site-packages`` around them);
    ``deny``: trees that no broader allowance may open (the lab, this interpreter's
    ``site-packages`` and venv, the Gradescope folders). The environment variable
    :data:`RUNTIME_ENV` names a prepared runtime instead: a directory that holds numpy and
    nothing of the lab (Gradescope's ``setup.sh`` builds one), readable as a whole.
    """
    deny = [str(_LAB_DIR), *_AUTOGRADER_HIDE]
    if (_LAB_DIR.parent / "pyproject.toml").is_file():
        deny.append(str(_LAB_DIR.parent))  # a checkout: the notebooks, the git objects
    stdlib = Path(os.__file__).resolve().parent
    deny += [p for p in sys.path if p and Path(p).is_dir()
             and not Path(p).resolve().is_relative_to(stdlib)]
    if sys.prefix != sys.base_prefix:
        deny.append(sys.prefix)
    prepared = os.environ.get(RUNTIME_ENV)
    if prepared:
        return {"paths": [prepared], "runtime": [prepared], "deny": deny}
    numpy_dir = Path(np.__file__).resolve().parent
    trees = [numpy_dir] + [p for p in (numpy_dir.parent / "numpy.libs",) if p.is_dir()]
    return {"paths": [str(numpy_dir.parent)], "runtime": [str(t) for t in trees], "deny": deny}


def _hidden_paths() -> list[str]:
    """Paths to cover in the worker's mount namespace (none holding what the worker needs)."""
    needed = [Path(np.__file__).resolve(), Path(sys.executable).resolve(), WORKER]
    needed += [Path(sys.prefix).resolve(), Path(sys.base_prefix).resolve()]
    out = []
    for candidate in (_LAB_DIR, *map(Path, _AUTOGRADER_HIDE)):
        if not candidate.is_dir():
            continue
        path = candidate.resolve()
        if any(n.is_relative_to(path) for n in needed if n != WORKER):
            continue
        out.append(str(path))
    return out


def _become_subreaper() -> None:
    """Mark this process a child subreaper, once per process (a fork does not inherit it)."""
    global _subreaper_pid
    if _subreaper_pid == os.getpid() or not sys.platform.startswith("linux"):
        return
    _subreaper_pid = os.getpid()
    with contextlib.suppress(OSError, AttributeError):
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_CHILD_SUBREAPER, 1, 0, 0, 0)


def _usage(path: Path, limit: int, max_entries: int = 10_000) -> int:
    """Bytes held by the files under ``path`` (without following links); more than ``limit``
    as soon as that is certain, or when the tree has more than ``max_entries`` entries."""
    total, seen, stack = 0, 0, [os.fspath(path)]
    while stack:
        directory = stack.pop()
        try:
            entries = os.scandir(directory)
        except PermissionError:  # the student's own mode-0300 folder (the grader's uid)
            try:
                os.chmod(directory, 0o700)
                entries = os.scandir(directory)
            except OSError:
                return limit + 1  # a folder that cannot be accounted is over the quota
        except OSError:
            continue
        try:
            with entries:
                for entry in entries:
                    seen += 1
                    if seen > max_entries:
                        return limit + 1
                    if entry.is_dir(follow_symlinks=False):
                        stack.append(entry.path)
                    else:
                        total += entry.stat(follow_symlinks=False).st_blocks * 512
                    if total > limit:
                        return total
        except OSError:
            continue
    return total


def _rmtree(path: Path) -> None:
    """Remove a scratch tree, even one the student made unreadable (as an ordinary user).

    Called only after every sandbox process is dead, so nothing changes the tree meanwhile;
    symbolic links are removed, never followed.
    """
    shutil.rmtree(path, ignore_errors=True)
    if not os.path.lexists(path):
        return
    stack = [os.fspath(path)]
    while stack:
        directory = stack.pop()
        with contextlib.suppress(OSError):
            os.chmod(directory, 0o700)
        try:
            with os.scandir(directory) as entries:
                stack += [e.path for e in entries if e.is_dir(follow_symlinks=False)]
        except OSError:
            continue
    shutil.rmtree(path, ignore_errors=True)
