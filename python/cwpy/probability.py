"""Deprecated: the old name of :mod:`cwpy.collision_probability` (kept for one release; import that instead)."""

import warnings

from .collision_probability import *  # noqa: F401,F403 (the old public names)
from .collision_probability import __all__  # noqa: F401

warnings.warn("cwpy.probability is deprecated; use cwpy.collision_probability", DeprecationWarning, stacklevel=2)
