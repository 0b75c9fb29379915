"""Compatibility alias: the isolation lives in :mod:`lab.grading.isolation.landlock`.

``import lab.grading.landlock`` gives that very module (the same object: monkeypatching
either name patches both).
"""

import sys

from lab.grading.isolation import landlock as _module

sys.modules[__name__] = _module
