"""Deprecated: the old name of :mod:`cwpy.scenarios` (kept for one release; import that instead)."""

import warnings

from .scenarios import *  # noqa: F401,F403 (the old public names)
from .scenarios import __all__  # noqa: F401

warnings.warn("cwpy.catalog is deprecated; use cwpy.scenarios", DeprecationWarning, stacklevel=2)
