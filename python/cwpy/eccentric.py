"""Eccentric chief orbits: Kepler's equation, the Yamanaka-Ankersen state-transition matrix and the
CVODE reference for eccentric relative motion (linearized and full two-body).

Frame: RSW of the chief (x radial outward, y along-track, z orbit normal), rotating with the
chief's true anomaly; state ``[x, y, z, vx, vy, vz]`` (deputy minus chief), km and km/s. The chief
is given by its mean motion ``n`` (rad/s, ``cwpy.mean_motion(a, mu)``), eccentricity ``e`` in
[0, 1) and true anomaly ``nu0`` (rad) at the initial time. At ``e = 0`` everything reduces to the
circular Clohessy-Wiltshire functions. See docs/eccentric.md for the model and measured accuracy.
"""

from __future__ import annotations

from typing import Optional, Tuple

from numpy.typing import ArrayLike

from . import _core
from ._deprecation import old_spellings
from ._checks import broadcast_rows as _broadcast_rows, enum as _enum, f64 as _f64, scalar as _scalar
from ._core import HAS_CVODE, MU_EARTH
from .typing import Burns, CvodeMethodArg, EccentricModelArg, FloatArray, Scalar

__all__ = ["ya_stm", "propagate_eccentric", "true_anomaly_at", "eccentric_from_mean",
           "mean_from_eccentric", "true_from_eccentric", "eccentric_from_true", "true_from_mean",
           "mean_from_true", "integrate_eccentric"]


def _chief(n: Scalar, e: Scalar, nu0: Scalar) -> Tuple[float, float, float]:
    return _scalar(n, "n"), _scalar(e, "e"), _scalar(nu0, "nu0")


@old_spellings(positional=("n", "e", "nu0", "t"), new_positional=1,
               new_call="ya_stm(t, n=n, e=e, nu0=nu0)")
def ya_stm(t: ArrayLike, *, n: Scalar, e: Scalar, nu0: Scalar) -> FloatArray:
    """Yamanaka-Ankersen state-transition matrix in RSW (Yamanaka & Ankersen 2002).

    The chief (``n``, ``e``, ``nu0``) is keyword-only; the old order ``ya_stm(n, e, nu0, t)``
    still works, with a DeprecationWarning (docs/conventions.md).

    Parameters
    ----------
    t : float or array_like
        Time(s) since the initial time, s (negative: backward).
    n : float
        Mean motion of the chief, rad/s (> 0).
    e : float
        Eccentricity of the chief orbit, in [0, 1).
    nu0 : float
        True anomaly of the chief at the initial time, rad.

    Returns
    -------
    ndarray
        ``(6, 6)`` for a scalar ``t``, else ``t.shape + (6, 6)``; equals :func:`cwpy.stm` at ``e = 0``.
    """
    nn, ee, nu = _chief(n, e, nu0)
    tt = _f64(t, "t")
    return _core.ya_stm_batch(nn, ee, nu, tt.reshape(-1)).reshape(tt.shape + (6, 6))


def propagate_eccentric(x0: ArrayLike, t: ArrayLike, n: Scalar, e: Scalar,
                        nu0: Scalar) -> FloatArray:
    """Propagate relative states about an eccentric chief with the Yamanaka-Ankersen STM (coast).

    Parameters
    ----------
    x0 : array_like, shape (..., 6)
        Relative states at the initial time (chief true anomaly ``nu0``), km and km/s.
    t : float or array_like, shape (...)
        Times since the initial time, s; broadcast against ``x0.shape[:-1]``.
    n, e, nu0 : float
        Chief mean motion (rad/s), eccentricity ([0, 1)) and initial true anomaly (rad).

    Returns
    -------
    ndarray, shape (broadcast(...), 6)
    """
    nn, ee, nu = _chief(n, e, nu0)
    x = _f64(x0, "x0")
    if x.ndim == 0 or x.shape[-1] != 6:
        raise TypeError("x0: expected an array of shape (..., 6)")
    tt = _f64(t, "t")
    shape, xb, tb = _broadcast_rows(x, tt, "t", "x0")
    return _core.propagate_eccentric_batch(xb, tb, nn, ee, nu).reshape(shape + (6,))


@old_spellings(positional=("n", "e", "nu0", "t"), new_positional=1,
               new_call="true_anomaly_at(t, n=n, e=e, nu0=nu0)")
def true_anomaly_at(t: ArrayLike, *, n: Scalar, e: Scalar, nu0: Scalar) -> FloatArray:
    """True anomaly of the chief (rad, revolutions counted) ``t`` seconds after it was ``nu0``.

    Parameters
    ----------
    t : float or array_like
        Times, s.
    n, e, nu0 : float
        Mean motion (rad/s), eccentricity ([0, 1)), true anomaly at ``t = 0`` (rad);
        keyword-only (the old order ``(n, e, nu0, t)`` still works, with a DeprecationWarning).

    Returns
    -------
    ndarray, shape of ``t``
    """
    nn, ee, nu = _chief(n, e, nu0)
    tt = _f64(t, "t")
    return _core.true_anomaly_at_batch(nn, ee, nu, tt.reshape(-1)).reshape(tt.shape)


def _anomaly(x: ArrayLike, e: Scalar, conversion: str, name: str) -> FloatArray:
    xx = _f64(x, name)
    return _core.anomaly_batch(xx.reshape(-1), _scalar(e, "e"), conversion).reshape(xx.shape)


def eccentric_from_mean(M: ArrayLike, e: Scalar) -> FloatArray:
    """Eccentric anomaly E (rad) solving Kepler's equation ``E - e sin E = M``; same revolution as M."""
    return _anomaly(M, e, "mean->eccentric", "M")


def mean_from_eccentric(E: ArrayLike, e: Scalar) -> FloatArray:
    """Mean anomaly ``M = E - e sin E`` (rad)."""
    return _anomaly(E, e, "eccentric->mean", "E")


def true_from_eccentric(E: ArrayLike, e: Scalar) -> FloatArray:
    """True anomaly (rad) from the eccentric anomaly E (rad)."""
    return _anomaly(E, e, "eccentric->true", "E")


def eccentric_from_true(nu: ArrayLike, e: Scalar) -> FloatArray:
    """Eccentric anomaly (rad) from the true anomaly nu (rad)."""
    return _anomaly(nu, e, "true->eccentric", "nu")


def true_from_mean(M: ArrayLike, e: Scalar) -> FloatArray:
    """True anomaly (rad) from the mean anomaly M (rad)."""
    return _anomaly(M, e, "mean->true", "M")


def mean_from_true(nu: ArrayLike, e: Scalar) -> FloatArray:
    """Mean anomaly (rad) from the true anomaly nu (rad)."""
    return _anomaly(nu, e, "true->mean", "nu")


@old_spellings(renamed={"times": "t"})
def integrate_eccentric(x0: ArrayLike, t: ArrayLike, n: Scalar, e: Scalar, nu0: Scalar,
                        t0: Scalar = 0.0, burns: Optional[Burns] = None,
                        model: EccentricModelArg = "linear", rtol: Scalar = 1e-13,
                        atol_position: Scalar = 1e-15, atol_velocity: Scalar = 1e-18,
                        atol_mass: Scalar = 1e-12, method: CvodeMethodArg = "adams",
                        a: Optional[Scalar] = None, mu: Scalar = MU_EARTH) -> FloatArray:
    """Numerical reference for eccentric chief orbits: the relative motion integrated with CVODE.

    Parameters
    ----------
    x0 : array_like, shape (6,)
        Relative state at ``t0`` (chief true anomaly ``nu0``), RSW, km and km/s.
    t : array_like, shape (N,)
        Output times, s, sorted in the direction of integration (formerly ``times``).
    n, e, nu0 : float
        Chief mean motion (rad/s), eccentricity ([0, 1)) and true anomaly at ``t0`` (rad).
    t0 : float, optional
        Initial time, s, on the burns' time axis.
    burns : burn or sequence of burns, optional
        Thrust arcs (:class:`cwpy.LinearMassBurn` etc.); accelerations in the chief's RSW frame.
    model : {"linear", "nonlinear"} or Model, optional
        ``"linear"``: the linearized equations about the Keplerian chief (what the
        Yamanaka-Ankersen STM solves). ``"nonlinear"``: both objects under full two-body gravity
        ``mu``, integrated in inertial space and expressed in the RSW frame of the unperturbed
        chief orbit (the truth the linear model approximates; the difference is about
        ``C |rho| / a`` relative with C ~ 20 at e = 0.1 and ~1000 at e = 0.7 over two orbits).
    rtol, atol_position, atol_velocity, atol_mass : float, optional
        CVODE tolerances (relative; absolute in km, km/s and kg).
    method : {"adams", "bdf"} or CvodeMethod, optional
        Linear multistep family.
    a : float, optional
        Chief semi-major axis, km. Default ``(mu / n^2)^(1/3)``; if given it must satisfy
        ``n^2 a^3 = mu`` to 1e-9.
    mu : float, optional
        Gravitational parameter, km^3/s^2.

    Returns
    -------
    ndarray, shape (N, 6)

    Raises
    ------
    RuntimeError
        When the extension was built without SUNDIALS (``cwpy.HAS_CVODE`` is False).
    """
    if not HAS_CVODE:
        raise RuntimeError("integrate_eccentric: cwpy was built without SUNDIALS CVODE "
                           "(cwpy.HAS_CVODE is False)")
    nn, ee, nu = _chief(n, e, nu0)
    tt = _f64(t, "t")
    if tt.ndim == 0:
        tt = tt.reshape(1)
    states, _ = _core.integrate_eccentric(
        _f64(x0, "x0"), tt, nn, ee, nu, _scalar(t0, "t0"), burns, _scalar(rtol, "rtol"),
        _scalar(atol_position, "atol_position"), _scalar(atol_velocity, "atol_velocity"),
        _scalar(atol_mass, "atol_mass"), _enum(method, "method", _core.CvodeMethod, parse=False),
        _enum(model, "model", _core.Model, parse=False),
        0.0 if a is None else _scalar(a, "a"), _scalar(mu, "mu"))
    return states
