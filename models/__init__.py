"""The lab's MJCF models, shipped inside the package as ``lab.models``.

This folder stays at the top of the repository; ``pyproject.toml`` maps it onto the package
``lab.models`` (setuptools ``package-dir``), so that a wheel and the editable install hold the
same files. Code finds them through :data:`lab.robots.MODELS_DIR` and
:func:`lab.robots.model_file` (``importlib.resources``), never by a path relative to the
source tree. ``generate.py`` rewrites the generated ones (``python models/generate.py``, or
``python -m lab.models.generate`` where the lab is installed; ``--check`` only compares).
"""
