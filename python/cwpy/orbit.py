"""Circular reference orbits (binding ``wrap_orbit.cpp``, header ``cw/orbit.hpp``): mean motion,
period and semi-major axis. Units: km, s, rad/s; ``mu`` in km^3/s^2."""

from __future__ import annotations

from . import _core
from ._checks import scalar as _scalar
from ._core import MU_EARTH

__all__ = ["mean_motion", "mean_motion_from_period", "semi_major_axis_from_period"]


def mean_motion(a, mu: float = MU_EARTH) -> float:
    """Mean motion of a circular orbit, ``n = sqrt(mu / a**3)``.

    Parameters
    ----------
    a : float
        Orbit radius (semi-major axis), km, finite and > 0.
    mu : float, optional
        Gravitational parameter, km^3/s^2 (default: Earth, 398600.4418).

    Returns
    -------
    float
        Mean motion, rad/s.
    """
    return _core.mean_motion(_scalar(a, "a"), _scalar(mu, "mu"))


def mean_motion_from_period(period) -> float:
    """Mean motion ``2 pi / T`` (rad/s) from the orbital period ``T`` (s)."""
    return _core.mean_motion_from_period(_scalar(period, "period"))


def semi_major_axis_from_period(period, mu: float = MU_EARTH) -> float:
    """Semi-major axis (km) of the orbit with period ``T`` (s): ``(mu T^2 / 4 pi^2)^(1/3)``."""
    return _core.semi_major_axis_from_period(_scalar(period, "period"), _scalar(mu, "mu"))
