"""Deprecated: the old home of :mod:`cwpy.collision` (collision conditions, coast extrema) and
:mod:`cwpy.inertial` (inertial states, Gibbs, orbital elements); kept for one release."""

import warnings

from . import collision as _collision, inertial as _inertial
from .collision import *  # noqa: F401,F403 (the old public names)
from .inertial import *  # noqa: F401,F403

__all__ = list(_collision.__all__) + list(_inertial.__all__)

warnings.warn("cwpy.study is deprecated; use cwpy.collision and cwpy.inertial", DeprecationWarning,
              stacklevel=2)
