"""The sandbox worker: imports one submission and calls its functions on request.

Run by :mod:`lab.grading.isolation.sandbox`, *by path*, as ``python -I -S -B worker.py`` in a
scrubbed environment, a scratch directory and its own session. It must not import :mod:`lab`
(nor could it: ``-S`` leaves site-packages off ``sys.path``; the trusted side passes the one
directory that holds numpy). Everything the student's code does happens in this process and
its children.

Protocol: one JSON line each way over private copies of the stdin/stdout pipes (fds 0, 1 and 2
are then pointed at ``/dev/null``, so the student's prints go nowhere).

1. The trusted side sends ``{"op": "init", ...}``: the limits, the directories to put on
   ``sys.path``, the uid/gid to drop to, the paths to hide and the source.
2. The worker, still with the privileges it was started with: sets the resource limits;
   as root, enters new namespaces where allowed (``namespaces.py``: a private mount namespace
   with the lab covered and a private ``/tmp``, no network, and a PID namespace whose first
   process, a fork, carries on while the parent waits outside); sets ``no_new_privs``;
   imports numpy; takes the folder numpy came from off ``sys.path`` and closes every
   descriptor but the protocol's and the standard library's aliases (an open folder stays
   listable under Landlock); restricts itself with Landlock to the allow-list
   (``landlock.py``: the standard library without ``site-packages``, numpy, the shared
   libraries, the scratch); drops to the unprivileged uid (as root); limits its open files;
   installs the seccomp filter (``seccomp.py``: no process, program, socket or signal to
   another process); and answers ``{"phase": "setup", ...}`` with the measures that took
   effect. Any failure so far is the grader's, not the student's: the
   worker prints a traceback to its stderr (a log the trusted side reads) and exits with
   status 3.
3. It imports the source as module ``submission`` and answers ``{"phase": "import", "ok": ...}``
   with the callable names, or the exception raised at import (then it exits).
4. For each ``{"op": "call", "id": n, "func": name, "args": [...]}`` it answers ``{"id": n,
   "ok": true, "shape": [...], "data": [...]}`` or ``{"id": n, "ok": false, "kind": ...,
   "message": ..., "exc_type": ...}``. Arrays travel as ``{"shape": [...], "data": [...]}``;
   NaN and infinities use JSON's ``NaN``/``Infinity`` extension, deliberately, on both sides.

Why the drop happens here and not in the parent's ``preexec_fn``: the interpreter may live
where the unprivileged user cannot read it (this lab's machines use ``/root/.pyenv``, mode
0700), and a ``preexec_fn`` is unsafe in a threaded parent. Nothing the student controls runs
before the drop: only this file, the standard library and numpy, with the source held as a
string. Standard-library directories are opened while still root and added to ``sys.path`` as
``/proc/self/fd/N`` after their real paths, so later imports (``math``, ``fractions``, ...) still
work when the real paths are unreadable.
"""

import builtins
import json
import os
import signal
import sys
import types

try:
    import resource
except ImportError:  # not POSIX (Windows): no resource limits; the probe reports the run
    resource = None

# Captured before any student code runs: a submission that monkeypatches these modules changes
# what *it* sees, not what the worker uses to convert its results.
_dumps = json.dumps
_loads = json.loads
_type = builtins.type
_len = builtins.len
_float = builtins.float
_isinstance = builtins.isinstance
_issubclass = builtins.issubclass
_str = builtins.str
_write = os.write
_getpid = os.getpid
_exit = os._exit

SETUP_FAILED = 3  # exit status: the worker could not set itself up (the grader's problem)

_MAIN_PID = _getpid()
_NAMESPACES = None  # the namespaces module, once loaded
_OUT_FD = -1
_IN_FD = -1


def _send(obj):
    """Write one JSON line to the trusted side (only ever from the worker's own process)."""
    if _getpid() != _MAIN_PID:  # a forked child of student code: never speak for the worker
        _exit(0)
    data = (_dumps(obj, allow_nan=True, separators=(",", ":")) + "\n").encode()
    view = memoryview(data)
    while view:
        n = _write(_OUT_FD, view)
        view = view[n:]


def _close_protocol_in_child():
    for fd in (_IN_FD, _OUT_FD):
        try:
            os.close(fd)
        except OSError:
            pass


# -- setup (runs with the privileges the worker was started with) -----------------------------


def _set_limits(limits, nproc):
    """The resource limits; False where the platform has none (no ``resource`` module)."""
    if resource is None:
        return False

    def lim(which, soft, hard=None):
        resource.setrlimit(which, (soft, soft if hard is None else hard))

    lim(resource.RLIMIT_CORE, 0)
    lim(resource.RLIMIT_CPU, limits["cpu_seconds"], limits["cpu_seconds"] + 1)
    lim(resource.RLIMIT_AS, limits["memory_bytes"])
    lim(resource.RLIMIT_FSIZE, limits["file_bytes"])
    if nproc is not None:
        lim(resource.RLIMIT_NPROC, nproc)
    return True


def _libc():
    import ctypes  # only when needed; the standard library is still readable here

    return ctypes.CDLL(None, use_errno=True)


def _load_sibling(name):
    """A standard-library-only module of lab/grading, loaded by path (the worker never imports
    the ``lab`` package); done first, while the files are still readable."""
    import importlib.util

    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), name + ".py")
    spec = importlib.util.spec_from_file_location("_lab_" + name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _allowed_reads(runtime, deny):
    """What the student may read (besides its scratch): the standard library without its
    ``site-packages``, the numpy runtime, and the shared libraries the interpreter uses.

    ``deny`` never becomes readable through a broader entry: a directory that holds one (the
    base interpreter's ``lib/`` with a ``site-packages`` inside) is allowed child by child.
    """
    deny = [os.path.realpath(d) for d in deny]
    reads = []

    def allow(path):
        real = os.path.realpath(path)
        if real in deny or os.path.basename(real) in ("site-packages", "dist-packages"):
            return
        if any(d.startswith(real.rstrip("/") + "/") for d in deny):
            try:
                names = os.listdir(real)
            except OSError:
                return
            for name in names:
                allow(os.path.join(real, name))
            return
        reads.append(real)

    stdlib = os.path.dirname(os.__file__)
    for name in os.listdir(stdlib):
        allow(os.path.join(stdlib, name))
    for entry in sys.path:
        if entry.endswith(".zip") or os.path.basename(entry) == "lib-dynload":
            allow(entry)
    libdirs = set()
    with open("/proc/self/maps") as maps:
        for line in maps:
            fields = line.split(None, 5)
            if len(fields) == 6 and fields[5].startswith("/"):
                path = fields[5].strip()
                if os.path.isfile(path):
                    reads.append(path)
                    if os.path.basename(path).startswith("libc.so"):
                        libdirs.add(os.path.dirname(path))  # the multiarch dir: libffi, libz, …
    for path in sorted(libdirs):
        allow(path)
    return reads + [os.path.realpath(p) for p in runtime]


def _no_new_privs(measures):
    libc = _libc()
    if libc.prctl(38, 1, 0, 0, 0) == 0:  # PR_SET_NO_NEW_PRIVS: setuid binaries gain nothing
        measures.append("no_new_privs")


def _extend_path(dirs, trees):
    """Put ``dirs`` on sys.path after the standard library's entries, each of those followed
    by a /proc/self/fd alias of it; alias the runtime ``trees`` (numpy's package directory)
    too, without putting them on sys.path.

    Returns {real directory: alias} for :func:`_alias_packages`. ``dirs`` themselves get no
    alias: an open directory stays listable whatever Landlock allows later, and the one that
    holds numpy is the grader's ``site-packages`` (the names of its packages).
    """
    entries, aliases = [], {}

    def alias(path):
        try:
            fd = os.open(path, os.O_RDONLY | os.O_DIRECTORY)  # non-inheritable
        except OSError:
            return None
        aliases[path.rstrip("/")] = f"/proc/self/fd/{fd}"
        return aliases[path.rstrip("/")]

    for path in list(sys.path):
        entries.append(path)
        if alias(path) is not None:
            entries.append(aliases[path.rstrip("/")])
    entries += list(dirs)
    for tree in trees:
        alias(os.path.realpath(tree))
    sys.path[:] = entries
    return aliases


def _forget_paths(dirs, keep):
    """Take ``dirs`` (where numpy was found) off sys.path once numpy is imported, with the
    import system's cached listing of them, unless they are allowed (``keep``) anyway."""
    keep = {os.path.realpath(k) for k in keep}
    for path in dirs:
        if os.path.realpath(path) in keep:
            continue
        while path in sys.path:
            sys.path.remove(path)
        sys.path_importer_cache.pop(path, None)


def _close_inherited(keep):
    """Close every file descriptor but ``keep``: what is open when Landlock is applied stays
    usable (a directory stays listable), so nothing the student needs not is left open."""
    try:
        fds = [int(name) for name in os.listdir("/proc/self/fd")]
    except OSError:
        fds = list(range(3, 1024))
    for fd in fds:
        if fd not in keep:
            try:
                os.close(fd)
            except OSError:
                pass


def _alias_packages(aliases):
    """Give packages imported so far (importlib, json, numpy, ...) the aliases in ``__path__``
    too: their submodules are looked up there, not on sys.path."""
    for module in list(sys.modules.values()):
        paths = getattr(module, "__path__", None)
        if not _isinstance(paths, list):
            continue
        extra = []
        for entry in paths:
            for real, alias in aliases.items():
                if _isinstance(entry, str) and (entry == real or entry.startswith(real + "/")):
                    extra.append(alias + entry[len(real) :])
        paths.extend(e for e in extra if e not in paths)


def _drop(uid, gid, measures):
    os.setgroups([])
    os.setgid(gid)
    os.setuid(uid)
    if os.getuid() != uid or os.geteuid() != uid or os.getgid() != gid:
        raise RuntimeError("the uid/gid did not change")
    try:
        os.setuid(0)
    except PermissionError:
        pass
    else:
        raise RuntimeError("could regain root after dropping privileges")
    measures.append("setuid")


def _parent_death_signal(parent, measures):
    """SIGKILL when the parent dies; set after the drop (changing credentials clears it).
    ``parent`` is the pid the parent must have, 0 inside a PID namespace (it is outside)."""
    libc = _libc()
    if libc.prctl(1, signal.SIGKILL, 0, 0, 0) == 0:  # PR_SET_PDEATHSIG
        measures.append("pdeathsig")
    if os.getppid() != parent:  # the parent died before the line above
        _exit(SETUP_FAILED)


def _outside_pid_namespace(init, child):
    """The worker's parent half once the PID namespace's first process exists: it keeps no
    channel to the grader, runs nothing of the student's, drops its privileges and waits."""
    for fd in (_IN_FD, _OUT_FD):
        os.close(fd)
    ignored = []
    _no_new_privs(ignored)
    _drop(init["uid"], init["gid"], ignored)
    _parent_death_signal(init["parent"], ignored)
    _NAMESPACES.wait_and_mirror(child)


# -- converting values --------------------------------------------------------------------------


def _numpy_tools(np):
    scalars = {np.bool_, np.float16, np.float32, np.float64, np.longdouble}
    for name in ("int8", "int16", "int32", "int64", "uint8", "uint16", "uint32", "uint64"):
        scalars.add(getattr(np, name))
    scalars.update({np.intc, np.uintc, np.int_, np.uint, np.longlong, np.ulonglong})
    return {
        "array": np.array,
        "ndarray": np.ndarray,
        "view": np.ndarray.view,
        "reshape": np.ndarray.reshape,
        "ravel": np.ndarray.ravel,
        "tolist": np.ndarray.tolist,
        "float64": np.float64,
        "scalars": frozenset(scalars),
    }


class _BadOutput(Exception):
    pass


def _sanitize(x, tools, budget, depth=0):
    """A copy of ``x`` made only of Python floats, lists and base-class float64 arrays.

    ``budget`` is a one-element list: the numbers still allowed. Only exact builtin types,
    exact numpy scalar types and ndarrays (any subclass, read through the base class) are
    accepted, so no ``__float__``, ``__array__``, ``__iter__`` or ``__eq__`` of the student's
    runs here.
    """
    t = _type(x)
    if t is float or t is int or t is bool:
        budget[0] -= 1
        return _float(x)
    if t in tools["scalars"]:
        budget[0] -= 1
        return _float(x)
    if _issubclass(t, tools["ndarray"]):
        base = tools["view"](x, tools["ndarray"])
        if base.dtype.kind not in "biuf":
            raise _BadOutput(f"an array of dtype {_str(base.dtype)}, not numbers")
        budget[0] -= base.size
        if budget[0] < 0:
            raise _BadOutput("too many numbers")
        return tools["array"](base, dtype=tools["float64"])
    if t is list or t is tuple:
        if depth > 32:
            raise _BadOutput("a list nested too deeply")
        out = []
        for item in list.__iter__(x) if t is list else tuple.__iter__(x):
            out.append(_sanitize(item, tools, budget, depth + 1))
            if budget[0] < 0:
                raise _BadOutput("too many numbers")
        return out
    name = t.__name__ if _isinstance(getattr(t, "__name__", None), str) else "object"
    raise _BadOutput(f"a {name[:40]}, not a number or an array of numbers")


def _to_reply(result, tools, max_numbers):
    budget = [max_numbers]
    try:
        clean = _sanitize(result, tools, budget)
    except _BadOutput as exc:
        msg = _str(exc.args[0])
        if msg == "too many numbers":
            msg = f"more than {max_numbers} numbers"
        return {"ok": False, "kind": "bad-output", "message": f"the function returned {msg}"}
    except RecursionError:
        return {"ok": False, "kind": "bad-output", "message": "the result is nested too deeply"}
    except OverflowError:
        return {"ok": False, "kind": "bad-output", "message": "a number too large for a float"}
    try:
        arr = tools["array"](clean, dtype=tools["float64"])
    except (ValueError, TypeError, OverflowError) as exc:
        first = (_str(exc).splitlines() or [""])[0][:200]
        return {
            "ok": False,
            "kind": "bad-output",
            "message": f"the result cannot be read as an array of numbers ({first})",
        }
    arr = tools["view"](arr, tools["ndarray"])
    if arr.size > max_numbers:
        return {
            "ok": False,
            "kind": "bad-output",
            "message": f"the function returned more than {max_numbers} numbers",
        }
    return {
        "ok": True,
        "shape": [int(n) for n in arr.shape],
        "data": tools["tolist"](tools["ravel"](arr)),
    }


def _decode_arg(arg, tools):
    if _isinstance(arg, dict):
        flat = tools["array"](arg["data"], dtype=tools["float64"])
        return tools["reshape"](flat, tuple(arg["shape"]))
    return arg


def _builtin_bases(exc) -> list:
    """The built-in classes among the exception's ancestors, e.g. a student's
    ``class GimbalLock(ValueError)`` gives ["ValueError", "Exception", "BaseException"];
    never raises."""
    try:
        return [c.__name__ for c in _type(exc).__mro__[1:]
                if _isinstance(c.__name__, str) and c.__module__ == "builtins"][:8]
    except BaseException:
        return []


def _describe(exc, limits):
    """(exc_type, message) for an exception raised by student code; never raises."""
    try:
        name = _type(exc).__name__
        name = name if _isinstance(name, str) else "Exception"
    except BaseException:
        name = "Exception"
    name = name[:80]
    try:
        text = _str(exc)[:2000]
    except BaseException:
        text = ""
    first = (text.strip().splitlines() or [""])[0][:300]
    if _isinstance(exc, SystemExit):
        message = f"SystemExit: {first or 'None'} (the code called sys.exit)"
    elif _isinstance(exc, MemoryError):
        gb = limits["memory_bytes"] / 1024**3
        message = f"MemoryError (a submission may use at most {gb:g} GB of memory)"
    else:
        message = f"{name}: {first}" if first else name
    return name, message


# -- main ----------------------------------------------------------------------------------------


def main():
    global _IN_FD, _OUT_FD
    _IN_FD, _OUT_FD = os.dup(0), os.dup(1)  # private, non-inheritable copies of the pipes
    devnull = os.open(os.devnull, os.O_RDWR)
    os.dup2(devnull, 0)
    os.dup2(devnull, 1)  # fd 2 stays the setup log until the student's code is loaded
    reader = os.fdopen(_IN_FD, "rb", buffering=1 << 16, closefd=False)

    measures = []
    try:
        init = _loads(reader.readline())
        limits = init["limits"]
        landlock = _load_sibling("landlock") if init.get("landlock") else None
        seccomp = _load_sibling("seccomp") if init.get("seccomp") else None
        if _set_limits(limits, init.get("nproc")):
            measures.append("rlimits")
        root = init.get("uid") is not None
        scratch, parent = os.getcwd(), init["parent"]
        if root and init.get("namespaces"):
            global _NAMESPACES
            _NAMESPACES = _load_sibling("namespaces")
            new = _NAMESPACES.isolate(init.get("hide", []), init["uid"], init["gid"], measures,
                                      lambda child: _outside_pid_namespace(init, child),
                                      limits.get("disk_bytes", 64 * 1024**2),
                                      keep=[*init["paths"], *init.get("runtime", []),
                                            sys.executable])
            if "pid_namespace" in measures:
                global _MAIN_PID
                _MAIN_PID, parent = _getpid(), 0
            if new is not None:
                scratch = new
                os.chdir(new)
                os.environ["HOME"] = os.environ["TMPDIR"] = new
        _no_new_privs(measures)
        aliases = _extend_path(init["paths"], init.get("runtime", []))
        import numpy as np

        tools = _numpy_tools(np)
        _alias_packages(aliases)
        _forget_paths(init["paths"], init.get("runtime", []))
        keep = {0, 1, 2, _IN_FD, _OUT_FD, devnull}
        keep |= {int(a.rsplit("/", 1)[1]) for a in aliases.values()}
        _close_inherited(keep)
        if landlock is not None:
            reads = _allowed_reads(init.get("runtime", []), init.get("deny", []))
            devices = ["/dev/null", "/dev/zero", "/dev/urandom", "/dev/random"]
            try:
                abi = landlock.restrict(read=reads, write=[scratch, *devices],
                                        abi=init.get("landlock_abi"))
                measures.append(f"landlock(abi={abi})")
            except landlock.LandlockError as exc:  # the probe tells whether that matters
                print(f"Landlock not applied: {exc}", file=sys.stderr)
        if root:
            _drop(init["uid"], init["gid"], measures)
        _parent_death_signal(parent, measures)
        os.register_at_fork(after_in_child=_close_protocol_in_child)
        if init.get("open_files") and resource is not None:
            resource.setrlimit(resource.RLIMIT_NOFILE, (init["open_files"], init["open_files"]))
        if seccomp is not None:
            try:
                seccomp.restrict()
                measures.append("seccomp")
            except seccomp.SeccompError as exc:  # the probe tells whether that matters
                print(f"seccomp not applied: {exc}", file=sys.stderr)
    except BaseException:
        import traceback

        traceback.print_exc()
        sys.stderr.flush()
        _exit(SETUP_FAILED)

    _send({"phase": "setup", "measures": measures, "uid": os.getuid()})
    os.dup2(devnull, 2)  # sys.stdout and sys.stderr now write to /dev/null too
    max_numbers = int(init["max_numbers"])

    module = types.ModuleType("submission")
    module.__file__ = "<submission>"
    sys.modules["submission"] = module
    try:
        code = compile(init["source"], "<submission>", "exec")
        exec(code, module.__dict__)
    except BaseException as exc:
        exc_type, message = _describe(exc, limits)
        _send({"phase": "import", "ok": False, "exc_type": exc_type, "message": message})
        _exit(0)
    names = []
    for name, value in list(module.__dict__.items()):
        if _isinstance(name, str) and not name.startswith("__") and callable(value):
            if not _isinstance(value, types.ModuleType):
                names.append(name)
    _send({"phase": "import", "ok": True, "functions": sorted(names)[:1000]})

    while True:
        line = reader.readline()
        if not line:
            _exit(0)
        request = _loads(line)
        if request.get("op") != "call":
            _exit(0)
        rid = request["id"]
        func = module.__dict__.get(request["func"])
        if func is None or not callable(func):
            _send(
                {
                    "id": rid,
                    "ok": False,
                    "kind": "missing",
                    "message": f"the submission defines no function {request['func']}()",
                }
            )
            continue
        try:
            args = [_decode_arg(a, tools) for a in request["args"]]
            result = func(*args)
            reply = _to_reply(result, tools, max_numbers)
        except BaseException as exc:
            exc_type, message = _describe(exc, limits)
            reply = {"ok": False, "kind": "exception", "exc_type": exc_type, "message": message,
                     "exc_bases": _builtin_bases(exc)}
        reply["id"] = rid
        result = None
        try:
            _send(reply)
        except MemoryError:
            _send({"id": rid, "ok": False, "kind": "bad-output", "message": "MemoryError"})


if __name__ == "__main__":
    main()
