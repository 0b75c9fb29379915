"""The autograder: exercise checks with points, MuJoCo as the answer key, student code isolated.

Floor 6 of the lab (nothing imports it but the CLI). The pieces, in the order a submission
meets them:

- :mod:`lab.grading.source`: the student's functions are extracted from a notebook or a ``.py``
  (imports, definitions and constants kept; magics and other top-level statements dropped and
  listed in the feedback);
- :mod:`lab.grading.isolation` (the security model in one folder): those functions run in a
  separate, isolated worker process (``lab/grading/isolation/worker.py``) that may read only
  an allow-list (the standard library, numpy, its scratch folder) and start no process, open
  no socket, signal no one, through layers each in its own module (Landlock, seccomp, an
  unprivileged uid, namespaces); only plain numbers cross back; before official grading a
  sandboxed probe proves that no canary (the lab, the checks, hidden checks, notebooks,
  classmates, the grader's /proc) and no channel (signals, sockets, the network, fork) is
  open, or grading refuses (all of it in :mod:`lab.grading.isolation`);
- :mod:`lab.grading.plugin` and ``lab/grading/checks/``: the checks are pytest tests with points,
  run in the trusted process, which computes every expected value from MuJoCo or mathematics;
- :mod:`lab.grading.diagnose`: a failed case is matched against the common mistakes
  (transposed matrix, degrees, reversed order, wrong Euler sequence, standard DH, a/d swapped,
  α's sign, missing tool offset, non-orthonormal result) so the feedback names the likely one;
- :mod:`lab.grading.grader` and :mod:`lab.grading.report`: the score, the terminal report and
  Gradescope's ``results.json``, written once, atomically, by the trusted process;
- :mod:`lab.grading.release` and :mod:`lab.grading.gradescope`: the student version of the
  exercise notebooks, and the Gradescope autograder bundle.
"""
