"""Deprecated: the old name of :mod:`cwpy.maneuver` (kept for one release; import that instead)."""

import warnings

from .maneuver import *  # noqa: F401,F403 (the old public names)
from .maneuver import __all__  # noqa: F401

warnings.warn("cwpy.design is deprecated; use cwpy.maneuver", DeprecationWarning, stacklevel=2)
