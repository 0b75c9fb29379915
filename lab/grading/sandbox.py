"""Compatibility alias: the isolation lives in :mod:`lab.grading.isolation.sandbox`.

``import lab.grading.sandbox`` gives that very module (the same object: monkeypatching
either name patches both).
"""

import sys

from lab.grading.isolation import sandbox as _module

sys.modules[__name__] = _module
