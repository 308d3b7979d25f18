"""Worst-case error bounds (binding ``wrap_uncertainty.cpp``, header ``cw/uncertainty.hpp``):
the deviation of the state at ``t`` from per-axis bounds on the initial error (homework eq. (38)).
Frame RSW; km, s, km/s, rad/s."""

from __future__ import annotations

import numpy as np

from . import _core
from ._checks import f64 as _f64, scalar as _scalar

__all__ = ["worst_case_deviation", "worst_case_miss"]


def _bounds3(v, name: str) -> np.ndarray:
    a = _f64(v, name)
    if a.ndim == 0:
        a = np.full(3, float(a))
    return a


def worst_case_deviation(t, n, dr, dv) -> np.ndarray:
    """Worst-case deviation of the full state at ``t`` from per-axis error bounds.

    ``sum_j |Phi_ij(t)| * bound_j`` over the six initial components (homework eq. (38)).

    Parameters
    ----------
    t : float
        Time, s.
    n : float
        Mean motion, rad/s.
    dr : float or array_like, shape (3,)
        Half-width of the initial position error per axis, km (>= 0).
    dv : float or array_like, shape (3,)
        Half-width of the initial velocity error per axis, km/s (>= 0).

    Returns
    -------
    ndarray, shape (6,)
        Bounds on ``|dx(t)|``, km and km/s.
    """
    return _core.worst_case_deviation(_scalar(t, "t"), _scalar(n, "n"), _bounds3(dr, "dr"),
                                      _bounds3(dv, "dv"))


def worst_case_miss(t, n, dr, dv) -> np.ndarray:
    """Worst-case position miss at ``t`` (km, shape (3,)); see :func:`worst_case_deviation`."""
    return worst_case_deviation(t, n, dr, dv)[:3]
