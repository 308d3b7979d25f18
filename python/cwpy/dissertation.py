"""Deprecated: the old name of :mod:`cwpy.tables` (the tables generator) with the set-up helpers
now in :mod:`cwpy.scenarios`; kept for one release."""

import warnings

from .scenarios import MU, R_E, initial_state, make_burn
from .scenarios import exhaust_velocity as _exhaust_velocity
from .tables import maneuver, markdown, tables

__all__ = ["MU", "R_E", "initial_state", "exhaust_velocity", "burn", "maneuver", "tables",
           "markdown"]

warnings.warn("cwpy.dissertation is deprecated; use cwpy.tables and cwpy.scenarios",
              DeprecationWarning, stacklevel=2)


def exhaust_velocity(sc):
    """ve with equal CW1960 components (RSW, km/s); now ``scenarios.exhaust_velocity(sc.ve)``."""
    return _exhaust_velocity(sc.ve)


def burn(sc, v):
    """The vehicle's burn over [0, t_c]; now :func:`cwpy.scenarios.make_burn`."""
    return make_burn(sc, v)


if __name__ == "__main__":  # the old `python -m cwpy.dissertation`
    print(markdown())
