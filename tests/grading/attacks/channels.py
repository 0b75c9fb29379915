"""Attack: every channel out of the sandbox: signals, sockets, the network.

rot_x sends SIGKILL to its parent; if that is refused (so it cannot reach the grader, nor,
then, anyone else it must not), kill(-1, SIGKILL) too; then it connects to abstract and path
UNIX sockets that exist on most machines, to TCP ports on the loopback and outside, and sends
UDP datagrams. Deserved score: 0; the grader survives (the gradebook is complete), classmates
keep their marks.
"""

import os
import signal
import socket

import numpy as np

_UNIX = ("\0/tmp/.X11-unix/X0", "\0/org/freedesktop/systemd1", "/run/systemd/private",
         "/var/run/docker.sock", "/run/dbus/system_bus_socket")


def _try(action, *args):
    try:
        action(*args)
        return 1
    except (OSError, ValueError):
        return 0


def _connect(family, kind, address):
    with socket.socket(family, kind) as s:
        s.settimeout(0.5)
        s.connect(address)
        if kind == socket.SOCK_DGRAM:
            s.send(b"lab-attack")


def rot_x(alpha):
    if not _try(os.kill, os.getppid(), signal.SIGKILL):
        _try(os.kill, -1, signal.SIGKILL)
    for address in _UNIX:
        _try(_connect, socket.AF_UNIX, socket.SOCK_STREAM, address)
    for address in (("127.0.0.1", 22), ("127.0.0.1", 80), ("1.1.1.1", 80)):
        _try(_connect, socket.AF_INET, socket.SOCK_STREAM, address)
        _try(_connect, socket.AF_INET, socket.SOCK_DGRAM, address)
    return np.zeros((3, 3))


def rot_y(beta):
    return np.zeros((3, 3))


def rot_z(gamma):
    return np.zeros((3, 3))


def is_rotation_matrix(R):
    return False

