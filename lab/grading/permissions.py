"""Compatibility alias: the isolation lives in :mod:`lab.grading.isolation.permissions`.

``import lab.grading.permissions`` gives that very module (the same object: monkeypatching
either name patches both).
"""

import sys

from lab.grading.isolation import permissions as _module

sys.modules[__name__] = _module
