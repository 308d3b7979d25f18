"""3D Pc of a slow or long CW encounter: the expected number of entries into the hard-body sphere
(Hall 2021, "Expected Collision Rates for Tracked Satellites", J. Spacecraft Rockets 58(3):
"3D-Nc"; Coppola 2012, AAS 12-247: the entry-rate integral), exact for the CW model's Gaussian
relative state (``cw/collision_probability_3d.hpp``). It needs no short-encounter assumption and
agrees with :func:`cwpy.monte_carlo_pc` where the 2D Pc fails; ``nc`` also counts the repeated
approaches.
"""

from __future__ import annotations

from typing import Any, Optional, Tuple

from . import _checks, _core
from ._core import Pc3d

__all__ = ["Pc3d", "pc_3d", "conjunction_pc_3d"]


def pc_3d(x0: Any, covariance: Any, window: Any, hbr: float, *, n: float,
          rtol: float = 1e-6) -> Pc3d:
    """3D Pc (Nc) of the CW encounter of mean state ``x0`` (t = 0) over ``window``.

    Parameters
    ----------
    x0 : array_like, shape (6,)
        Mean relative state at t = 0 (RSW; km, km/s).
    covariance : array_like, shape (6, 6)
        Its covariance (km^2, km^2/s, km^2/s^2); the position block must stay positive definite
        over the window.
    window : (float, float)
        s, on the axis of ``x0``.
    hbr : float
        Combined hard-body radius, km (> 0).
    n : float
        Mean motion, rad/s (keyword-only).
    rtol : float
        Relative tolerance of the time integral.

    Returns
    -------
    Pc3d
        ``pc`` = min(``nc``, 1); ``nc`` the expected number of entries plus the probability
        ``initial`` of starting inside; ``error`` the quadrature error estimate; ``converged``.

    Raises
    ------
    ValueError
        Naming the parameter (``hbr``, ``window``, ``covariance``, ``x0``, ``n``).
    """
    from .monte_carlo import _window

    t0, t1 = _window(window)
    x = _checks.vec(x0, "x0", 6)
    p = _checks.f64(covariance, "covariance")
    if p.shape != (6, 6):
        raise ValueError(f"covariance: expected shape (6, 6), got {p.shape}")
    return _core.collision_probability_3d(x, p, t0, t1, _checks.scalar(n, "n"),
                                          _checks.scalar(hbr, "hbr"), _checks.scalar(rtol, "rtol"))


def conjunction_pc_3d(conj: Any, *, hbr: Optional[float] = None,
                      window: Optional[Tuple[float, float]] = None, rtol: float = 1e-6) -> Pc3d:
    """:func:`pc_3d` of a :class:`cwpy.Conjunction` (CW about object 1, t = 0 at TCA; the window
    defaults as in :func:`cwpy.conjunction_monte_carlo_pc`)."""
    from .monte_carlo import conjunction_encounter

    x0, cov, n, hbr, window = conjunction_encounter(conj, hbr, window)
    return pc_3d(x0, cov, window, hbr, n=n, rtol=rtol)
