"""Compatibility alias: the isolation lives in :mod:`lab.grading.isolation.probe`.

``import lab.grading.probe`` gives that very module (the same object: monkeypatching
either name patches both).
"""

import sys

from lab.grading.isolation import probe as _module

sys.modules[__name__] = _module
