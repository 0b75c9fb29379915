"""The isolation of a student's code: the whole security model in one folder.

The grading logic (:mod:`lab.grading.grader`, the checks) calls a student's functions through
:class:`~lab.grading.isolation.sandbox.StudentProcess` and nothing else; everything that keeps
the student's code from the grader, the classmates and the machine is here, one mechanism per
module:

- :mod:`.sandbox`: the trusted side; starts the worker, composes the mechanisms below, accounts
  the submission's disk use, kills and reaps every process of it, reports which mechanisms are
  active (:attr:`StudentProcess.measures`);
- :mod:`.worker`: the untrusted side, run by path (``python -I -S -B worker.py``); applies the
  mechanisms to itself before compiling the student's code;
- :mod:`.landlock`: the kernel's allow-list of files (and, by ABI, TCP, signals, abstract
  sockets);
- :mod:`.seccomp`: system calls refused: no new process or program (so one process holds the
  whole submission and ``RLIMIT_AS`` bounds it), no sockets, no signals to other processes;
- :mod:`.permissions`: the unprivileged uid (the grader is root) and the process table;
- :mod:`.namespaces`: mount, PID and network namespaces (root with ``CAP_SYS_ADMIN``);
- :mod:`.probe`: the proof: a worker started exactly like a student's tries every channel,
  and official grading refuses when one is open.

The worker loads :mod:`.landlock`, :mod:`.seccomp` and :mod:`.namespaces` by path (standard
library only); it never imports :mod:`lab`.
"""
