"""3D Pc of a slow or long encounter: the expected number of entries into the hard-body sphere
(Hall 2021, "Expected Collision Rates for Tracked Satellites", J. Spacecraft Rockets 58(3):
"3D-Nc"; Coppola 2012, AAS 12-247: the entry-rate integral), exact for the Gaussian relative state
of a linear model (``cw/collision_probability_3d.hpp``): Clohessy-Wiltshire (``n=``),
Schweighart-Sedwick (``model=``) or Yamanaka-Ankersen about an eccentric chief
(:func:`eccentric_pc_3d`). It needs no short-encounter assumption and agrees with
:func:`cwpy.monte_carlo_pc` / :func:`cwpy.eccentric_monte_carlo_pc` under the same model where the
2D Pc fails; ``nc`` also counts the repeated approaches.

Frame: RSW of the reference orbit (of the chief for Yamanaka-Ankersen), state at t = 0 with the
velocity relative to the rotating frame; km, s, km/s, rad/s.
"""

from __future__ import annotations

from typing import Any, Optional, Tuple

from . import _checks, _core
from ._core import Pc3d
from .schweighart_sedwick import model_argument

__all__ = ["Pc3d", "pc_3d", "eccentric_pc_3d", "conjunction_pc_3d", "conjunction_eccentric_pc_3d"]


def _inputs(x0: Any, covariance: Any, window: Any) -> Tuple[Any, Any, float, float]:
    from .monte_carlo import _window

    t0, t1 = _window(window)
    x = _checks.vec(x0, "x0", 6)
    p = _checks.f64(covariance, "covariance")
    if p.shape != (6, 6):
        raise ValueError(f"covariance: expected shape (6, 6), got {p.shape}")
    return x, p, t0, t1


def pc_3d(x0: Any, covariance: Any, window: Any, hbr: float, *, n: Optional[float] = None,
          model: Any = None, rtol: float = 1e-6) -> Pc3d:
    """3D Pc (Nc) of the CW or Schweighart-Sedwick encounter of mean state ``x0`` (t = 0) over
    ``window``.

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
    n : float, optional
        Mean motion, rad/s: the CW model (keyword-only).
    model : SchweighartSedwick, optional
        The J2 model instead of ``n`` (one of the two; docs/j2.md, "One model argument").
    rtol : float
        Relative tolerance of the time integral.

    Returns
    -------
    Pc3d
        ``pc`` = min(``nc``, 1); ``nc`` = ``initial`` + ``entries``: the probability of starting
        inside the sphere at the window's start and the expected number of entries over the
        window (``entries`` alone is NASA CARA's 3D-Nc convention); ``error`` the quadrature error
        estimate of ``entries``; ``converged``.

    Raises
    ------
    ValueError
        Naming the parameter (``hbr``, ``window``, ``covariance``, ``x0``, ``n``, ``model``).
    TypeError
        When neither ``n`` nor ``model`` is given.
    """
    dynamics = model_argument(n, model)
    x, p, t0, t1 = _inputs(x0, covariance, window)
    return _core.collision_probability_3d(x, p, t0, t1, dynamics, _checks.scalar(hbr, "hbr"),
                                          _checks.scalar(rtol, "rtol"))


def eccentric_pc_3d(x0: Any, covariance: Any, window: Any, hbr: float, *, n: float, e: float,
                    nu0: float, rtol: float = 1e-6) -> Pc3d:
    """3D Pc (Nc) about an eccentric chief: :func:`pc_3d` with the mean and covariance propagated
    by the Yamanaka-Ankersen state-transition matrix (``cw/yamanaka_ankersen.hpp``), the model of
    :func:`cwpy.eccentric_monte_carlo_pc`. At ``e = 0`` it is the CW value to rounding.

    Parameters
    ----------
    x0, covariance, window, hbr, rtol
        As :func:`pc_3d` (chief RSW, velocity relative to the frame rotating with the chief's
        true anomaly).
    n, e, nu0 : float
        Chief mean motion (rad/s), eccentricity in [0, 1) and true anomaly at t = 0 (rad);
        keyword-only.

    Returns
    -------
    Pc3d

    Raises
    ------
    ValueError
        Naming the parameter (``hbr``, ``window``, ``covariance``, ``x0``, ``n``, ``e``, ``nu0``).
    """
    x, p, t0, t1 = _inputs(x0, covariance, window)
    return _core.eccentric_collision_probability_3d(
        x, p, t0, t1, _checks.scalar(n, "n"), _checks.scalar(e, "e"), _checks.scalar(nu0, "nu0"),
        _checks.scalar(hbr, "hbr"), _checks.scalar(rtol, "rtol"))


def conjunction_pc_3d(conj: Any, *, hbr: Optional[float] = None,
                      window: Optional[Tuple[float, float]] = None, model: Any = None,
                      rtol: float = 1e-6) -> Pc3d:
    """:func:`pc_3d` of a :class:`cwpy.Conjunction` (CW about object 1, t = 0 at TCA; the state,
    the HBR and the default window as in :func:`cwpy.conjunction_monte_carlo_pc`).

    Parameters
    ----------
    conj : Conjunction
    hbr : float, optional
        km; default the message's.
    window : (float, float), optional
        s from TCA.
    model : SchweighartSedwick, optional
        Propagate under Schweighart-Sedwick instead of CW of object 1's rate (same state and
        covariance).
    rtol : float
    """
    from .monte_carlo import conjunction_encounter

    x0, cov, n, hbr, window = conjunction_encounter(conj, hbr, window)
    if model is not None:
        return pc_3d(x0, cov, window, hbr, model=model, rtol=rtol)
    return pc_3d(x0, cov, window, hbr, n=n, rtol=rtol)


def conjunction_eccentric_pc_3d(conj: Any, *, hbr: Optional[float] = None,
                                window: Optional[Tuple[float, float]] = None,
                                rtol: float = 1e-6) -> Pc3d:
    """:func:`eccentric_pc_3d` of a :class:`cwpy.Conjunction`: Yamanaka-Ankersen about object 1's
    osculating ellipse, with the state, covariance, chief and default window of
    :func:`cwpy.conjunction_eccentric_monte_carlo_pc` (t = 0 at TCA).

    Parameters
    ----------
    conj : Conjunction
    hbr : float, optional
        km; default the message's.
    window : (float, float), optional
        s from TCA.
    rtol : float
    """
    from .conjunction import check_conjunction
    from .monte_carlo import conjunction_cw_state, default_conjunction_window
    from .monte_carlo_eccentric import chief_elements

    check_conjunction(conj)
    if hbr is None:
        hbr = conj.hbr
        if hbr is None:
            raise ValueError("hbr: the conjunction gives no hard-body radius; pass hbr (km)")
    hbr = _checks.scalar(hbr, "hbr")
    x0, cov, _ = conjunction_cw_state(conj)
    n, e, nu0 = chief_elements(conj.object1.inertial_state())
    if window is None:
        window = default_conjunction_window(conj, hbr, n)
    return eccentric_pc_3d(x0, cov, window, hbr, n=n, e=e, nu0=nu0, rtol=rtol)
