"""Executing a notebook in a fresh Jupyter kernel for the tests, so that a run cannot hang or
collide with another one, whatever the machine's load.

Why each piece (issue 9, item 6):

- **A lost wake-up cannot stall a run.** At high load the kernel's ``execute_reply`` (or an
  IOPub message) can sit in the client's ZeroMQ socket while ``zmq.asyncio``'s poll waits for a
  wake-up that already passed: the socket's ``ZMQ_FD`` is edge-triggered, and a poll that missed
  the edge sleeps until its timeout, when pyzmq checks the socket level-triggered and finds the
  message at once. nbclient waits for a cell's reply with *one* poll as long as the cell's
  timeout, so a lost wake-up costs the whole timeout; with nbconvert's default (no timeout) it
  is a hang with both processes idle. Seen here on notebook 03's last cell (an ``interact``
  cell, which sends a burst of widget messages just before its reply): the reply was stamped
  by the kernel 4.7 s before the client noticed it, at the end of a 5 s poll. :class:`_Channel`
  therefore never polls longer than :data:`SLICE` seconds at a time: a message whose wake-up
  was lost is found within one slice, and the cell's own timeout still holds.
- **Every cell has a timeout** (:data:`CELL_TIMEOUT`): a cell that really hangs fails the test
  with ``CellTimeoutError`` naming the cell, instead of stopping the suite; startup and IOPub
  waits are bounded too, and a missing IOPub message is an error, not a silently shorter output.
- **Kernels cannot collide on ports**: each kernel talks over IPC sockets (files) in a private
  folder of its own, not TCP ports that two kernels started at once could both pick
  (``ZMQError: Address already in use``).
- **Nothing of the machine leaks in**: the kernel is this interpreter (a kernelspec written in
  the private folder, not whatever ``python3`` kernelspec the user has installed), with its own
  ``IPYTHONDIR`` and Jupyter folders (no profile, startup script or config of the user's), no
  ``PYTHONSTARTUP``/``PYTHONPATH``, history in memory; matplotlib and MuJoCo headless.
- **Widgets run headless**: ipywidgets never waits for a frontend; ``interact`` calls its
  function once with the defaults and the client records the widget state. Nothing else is
  needed once the reply cannot be lost.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
import time
from pathlib import Path
from queue import Empty

import nbformat
from jupyter_client.asynchronous.client import AsyncKernelClient
from jupyter_client.channels import AsyncZMQSocketChannel
from jupyter_client.kernelspec import KernelSpecManager
from jupyter_client.manager import AsyncKernelManager
from nbclient import NotebookClient
from traitlets import Type

#: Seconds one cell may take before the run fails (the slowest cell takes a few seconds).
CELL_TIMEOUT = 120
#: Seconds the kernel may take to start and answer, and to send a cell's last IOPub message.
STARTUP_TIMEOUT = 120
IOPUB_TIMEOUT = 60
#: The longest single poll of a kernel socket (s): a message whose wake-up was lost waits at
#: most this long.
SLICE = 0.25
#: The longest private folder path: an IPC socket's path has at most 107 bytes.
_MAX_DIR = 60
#: Variables of this environment the kernel does not get.
_DROPPED_ENV = ("PYTHONPATH", "PYTHONHOME", "PYTHONSTARTUP", "VIRTUAL_ENV", "IPYTHONDIR",
                "JUPYTER_CONFIG_DIR", "JUPYTER_DATA_DIR", "JUPYTER_RUNTIME_DIR", "JUPYTER_PATH",
                "JUPYTER_CONFIG_PATH")


class _Channel(AsyncZMQSocketChannel):
    """A kernel channel whose ``get_msg`` polls its socket in slices of :data:`SLICE` s, so
    that a message whose wake-up the edge-triggered poll missed is found at the end of the
    slice (pyzmq then checks the socket itself), not at the end of the whole timeout."""

    async def get_msg(self, timeout: float | None = None) -> dict:
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = SLICE if deadline is None else max(0.0, deadline - time.monotonic())
            if await self.socket.poll(int(min(SLICE, left) * 1000)):
                return await self._recv()
            if deadline is not None and time.monotonic() >= deadline:
                raise Empty


class _Client(AsyncKernelClient):
    shell_channel_class = Type(_Channel)
    iopub_channel_class = Type(_Channel)
    stdin_channel_class = Type(_Channel)
    control_channel_class = Type(_Channel)


def _private_dir() -> str:
    """A new folder of this run's own, with a path short enough for IPC sockets."""
    base = tempfile.gettempdir()
    if len(base) > _MAX_DIR - 20 and os.path.isdir("/tmp"):
        base = "/tmp"
    return tempfile.mkdtemp(prefix="lab-nb-", dir=base)


def kernel_env(private: Path, extra: dict[str, str] | None = None) -> dict[str, str]:
    """The kernel's whole environment: this one without what would bring in the user's Python
    set-up, with private IPython and Jupyter folders, headless matplotlib and MuJoCo."""
    env = {k: v for k, v in os.environ.items() if k not in _DROPPED_ENV}
    for name in ("ipython", "jupyter-config", "jupyter-data", "jupyter-runtime"):
        (private / name).mkdir(exist_ok=True)
    env.update(IPYTHONDIR=str(private / "ipython"),
               JUPYTER_CONFIG_DIR=str(private / "jupyter-config"),
               JUPYTER_DATA_DIR=str(private / "jupyter-data"),
               JUPYTER_RUNTIME_DIR=str(private / "jupyter-runtime"),
               JUPYTER_PLATFORM_DIRS="1", PYDEVD_DISABLE_FILE_VALIDATION="1",
               MPLBACKEND="Agg", MUJOCO_GL=os.environ.get("MUJOCO_GL", "egl"))
    env.update(extra or {})
    return env


def kernel_manager(private: Path, python: str = sys.executable) -> AsyncKernelManager:
    """A manager for one kernel of ``python``, its IPC sockets and connection file in
    ``private``; its clients are :class:`_Client`."""
    kernels = private / "kernels"
    (kernels / "python3").mkdir(parents=True, exist_ok=True)
    (kernels / "python3" / "kernel.json").write_text(json.dumps({
        "argv": [str(python), "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "Python 3 (lab tests)", "language": "python"}))
    specs = KernelSpecManager(kernel_dirs=[str(kernels)], ensure_native_kernel=False)
    transport = "tcp" if sys.platform == "win32" else "ipc"  # Windows has no IPC sockets
    return AsyncKernelManager(kernel_name="python3", kernel_spec_manager=specs,
                              transport=transport, ip=str(private / "k") if transport == "ipc"
                              else "127.0.0.1", connection_file=str(private / "kernel.json"),
                              client_factory=_Client)


def run_notebook(nb, cwd: Path, env: dict[str, str] | None = None, *,
                 cell_timeout: int = CELL_TIMEOUT, allow_errors: bool = False,
                 python: str = sys.executable):
    """Execute the ``nbformat`` notebook ``nb`` (a node, or a path to read) in place in a fresh
    kernel of ``python`` (it needs ipykernel) working in ``cwd``, with ``env`` added to the
    kernel's environment; return it.

    Raises nbclient's ``CellExecutionError`` for a cell that raised (unless ``allow_errors``),
    ``CellTimeoutError`` for a cell that took more than ``cell_timeout`` s, ``DeadKernelError``
    when the kernel died. The kernel is shut down and its folder removed whatever happens.
    """
    if isinstance(nb, str | os.PathLike):
        nb = nbformat.read(nb, as_version=4)
    private = Path(_private_dir())
    try:
        km = kernel_manager(private, python)
        client = NotebookClient(
            nb, km=km, timeout=cell_timeout, startup_timeout=STARTUP_TIMEOUT,
            iopub_timeout=IOPUB_TIMEOUT, raise_on_iopub_timeout=True,
            interrupt_on_timeout=False, shutdown_kernel="immediate", allow_errors=allow_errors,
            extra_arguments=["--HistoryManager.hist_file=:memory:"],
            resources={"metadata": {"path": str(cwd)}})
        try:
            client.execute(cleanup_kc=True, env=kernel_env(private, env))
        finally:
            if km.has_kernel:  # the client could not clean up (it failed while starting)
                from jupyter_core.utils import run_sync

                run_sync(km.shutdown_kernel)(now=True)
    finally:
        import shutil

        shutil.rmtree(private, ignore_errors=True)
    return nb


def errors(nb) -> list[dict]:
    """The error outputs of the notebook's code cells."""
    return [o for c in nb.cells if c.cell_type == "code" for o in c.get("outputs", [])
            if o.get("output_type") == "error"]
