"""Inertial states and orbit determination (binding ``wrap_inertial.cpp``, headers
``cw/inertial.hpp``, ``cw/orbit_determination.hpp``): relative <-> inertial states and the Gibbs
method / orbital elements used for the debris of Figs 19 and 25-27 (dissertation sec. 6.2.1).

Frame of relative states: RSW; inertial states geocentric. Units: km, s, km/s; angles in degrees
unless the parameter name says otherwise.
"""

from __future__ import annotations

import math
from typing import Literal, NamedTuple, Optional, Tuple, Union, overload

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._deprecation import old_spellings
from ._checks import scalar as _scalar, vec as _vec
from ._core import MU_EARTH
from .typing import FloatArray, Scalar

__all__ = [
    "gibbs", "gibbs_coplanarity", "GibbsResult", "OrbitalElements", "orbital_elements", "inertial_from_relative",
    "relative_from_inertial", "relative_state_from_inertial", "inertial_state_from_relative",
]


class GibbsResult(NamedTuple):
    """The Gibbs velocity at ``r2`` (km/s, shape (3,)) and the coplanarity of the three positions
    (:func:`gibbs_coplanarity`, dimensionless)."""

    v2: FloatArray
    coplanarity: float


def gibbs_coplanarity(r1: ArrayLike, r2: ArrayLike, r3: ArrayLike) -> float:
    """Coplanarity of three positions with the centre, ``dot(u_r1, r2 x r3) / |r2 x r3|``.

    The sine of the angle between ``r1`` and the plane of ``r2``, ``r3`` (signed): 0 for points of
    one orbit, ~1e-16 for exact ones, ~1e-5 for positions printed to 5 significant digits.

    Parameters
    ----------
    r1, r2, r3 : array_like, shape (3,)
        Geocentric positions, km.

    Returns
    -------
    float

    Raises
    ------
    ValueError
        A position is zero or not finite, or ``r2`` and ``r3`` are parallel.
    """
    return _core.gibbs_coplanarity(_vec(r1, "r1", 3), _vec(r2, "r2", 3), _vec(r3, "r3", 3))


@overload
def gibbs(r1: ArrayLike, r2: ArrayLike, r3: ArrayLike, mu: Scalar = ...,
          coplanar_tol: Optional[Scalar] = ..., full_output: Literal[False] = ...) -> FloatArray: ...
@overload
def gibbs(r1: ArrayLike, r2: ArrayLike, r3: ArrayLike, mu: Scalar = ...,
          coplanar_tol: Optional[Scalar] = ..., *, full_output: Literal[True]) -> GibbsResult: ...
def gibbs(r1: ArrayLike, r2: ArrayLike, r3: ArrayLike, mu: Scalar = MU_EARTH,
          coplanar_tol: Optional[Scalar] = None,
          full_output: bool = False) -> Union[FloatArray, GibbsResult]:
    """Gibbs method (Curtis 2013, Alg. 5.1): velocity at ``r2`` from three positions of one orbit.

    Rounded data are accepted: the default tolerance (``cw::GibbsOptions``, 1e-4) admits
    textbook positions printed to 5 significant digits (Curtis Example 5.1 measures 6.1e-6);
    ``full_output=True`` reports how coplanar the positions were.

    Parameters
    ----------
    r1, r2, r3 : array_like, shape (3,)
        Geocentric inertial positions, km, in time order.
    mu : float, optional
        Gravitational parameter, km^3/s^2.
    coplanar_tol : float, optional
        Largest accepted ``|gibbs_coplanarity(r1, r2, r3)|`` (default 1e-4, the C++ default).
    full_output : bool, optional
        Return a :class:`GibbsResult` (velocity and coplanarity) instead of the velocity alone.

    Returns
    -------
    ndarray, shape (3,), or GibbsResult
        Velocity at ``r2``, km/s (with the coplanarity when ``full_output``).

    Raises
    ------
    ValueError
        Positions not coplanar with the centre within ``coplanar_tol``, collinear, or not on one
        conic.
    """
    tol = _core.GIBBS_COPLANAR_TOL if coplanar_tol is None else _scalar(coplanar_tol, "coplanar_tol")
    a, b, c = _vec(r1, "r1", 3), _vec(r2, "r2", 3), _vec(r3, "r3", 3)
    v2 = _core.gibbs(a, b, c, _scalar(mu, "mu"), tol)
    return GibbsResult(v2, _core.gibbs_coplanarity(a, b, c)) if full_output else v2


class OrbitalElements(NamedTuple):
    """Classical elements: a (km), e, i, raan, argp, nu (degrees), p (km) and the convention flags.

    Equatorial orbits: raan = 0 and argp is the longitude of periapsis from X. Circular orbits:
    argp = 0 and nu is the argument of latitude (true longitude if also equatorial).
    """

    a: float
    e: float
    i: float
    raan: float
    argp: float
    nu: float
    p: float
    equatorial: bool
    circular: bool


def orbital_elements(r: ArrayLike, v: ArrayLike, mu: Scalar = MU_EARTH,
                     arccos_principal: bool = False) -> OrbitalElements:
    """Classical orbital elements from an inertial state, angles in degrees in their quadrants.

    Parameters
    ----------
    r, v : array_like, shape (3,)
        Position (km) and velocity (km/s).
    mu : float, optional
        km^3/s^2.
    arccos_principal : bool, optional
        Report raan, argp and nu as bare arccos principal values in ``[0, 180]`` (the
        dissertation's printed convention, without quadrant checks).

    Returns
    -------
    OrbitalElements
    """
    a, e, i, raan, argp, nu, p, eq, circ = _core.orbital_elements(_vec(r, "r", 3), _vec(v, "v", 3),
                                                                  _scalar(mu, "mu"))
    ang = [np.degrees(x) for x in (raan, argp, nu)]
    if arccos_principal:
        ang = [x if x <= 180.0 else 360.0 - x for x in ang]
    return OrbitalElements(a, e, float(np.degrees(i)), float(ang[0]), float(ang[1]), float(ang[2]),
                           p, bool(eq), bool(circ))


def _orbit_args(a: Scalar, t: Scalar, inc_deg: Scalar, raan_deg: Scalar, u0_deg: Scalar,
                mu: Scalar) -> Tuple[float, float, float, float, float, float]:
    """(a, inc, raan, u0, t, mu) for the core, angles converted from degrees to radians."""
    return (_scalar(a, "a"), math.radians(_scalar(inc_deg, "inc_deg")),
            math.radians(_scalar(raan_deg, "raan_deg")), math.radians(_scalar(u0_deg, "u0_deg")),
            _scalar(t, "t"), _scalar(mu, "mu"))


_ORBIT_OLD = ("a", "t", "inc", "raan", "u0", "mu")
_DEGREES = {"inc": "inc_deg", "raan": "raan_deg", "u0": "u0_deg"}


@old_spellings(positional=("rel",) + _ORBIT_OLD, new_positional=2, renamed=_DEGREES,
               new_call="inertial_from_relative(rel, t, a=a, inc_deg=..., raan_deg=..., u0_deg=...)")
def inertial_from_relative(rel: ArrayLike, t: Scalar, *, a: Scalar, inc_deg: Scalar = 0.0,
                           raan_deg: Scalar = 0.0, u0_deg: Scalar = 0.0,
                           mu: Scalar = MU_EARTH) -> Tuple[FloatArray, FloatArray]:
    """Inertial states of the chief (circular orbit) and the deputy from the relative RSW state.

    Exact, with the transport term ``omega x rho`` in the velocity. The defaults are the
    dissertation's (118)-(119): equatorial chief with ``Phi0 = 0``. The chief orbit is
    keyword-only; the old order ``(rel, a, t, inc, raan, u0)`` and the keywords ``inc``, ``raan``,
    ``u0`` still work, with a DeprecationWarning (docs/conventions.md).

    Parameters
    ----------
    rel : array_like, shape (6,)
        Relative state at time ``t`` (RSW), km and km/s.
    t : float
        Time, s (argument of latitude ``u0 + n t``).
    a : float
        Chief orbit radius, km.
    inc_deg, raan_deg, u0_deg : float, optional
        Inclination, node, argument of latitude at ``t = 0``, degrees.
    mu : float, optional
        km^3/s^2.

    Returns
    -------
    (chief, deputy) : tuple of ndarray, shape (6,)
        Inertial ``[r; v]``, km and km/s.
    """
    return _core.inertial_from_relative(_vec(rel, "rel", 6),
                                        *_orbit_args(a, t, inc_deg, raan_deg, u0_deg, mu))


@old_spellings(positional=("deputy",) + _ORBIT_OLD, new_positional=2, renamed=_DEGREES,
               new_call="relative_from_inertial(deputy, t, a=a, inc_deg=..., raan_deg=..., u0_deg=...)")
def relative_from_inertial(deputy: ArrayLike, t: Scalar, *, a: Scalar, inc_deg: Scalar = 0.0,
                           raan_deg: Scalar = 0.0, u0_deg: Scalar = 0.0,
                           mu: Scalar = MU_EARTH) -> FloatArray:
    """Relative RSW state (km, km/s) from the deputy's inertial state, chief on a circular orbit
    (inverse of :func:`inertial_from_relative`, same arguments; angles in degrees)."""
    return _core.relative_from_inertial(_vec(deputy, "deputy", 6),
                                        *_orbit_args(a, t, inc_deg, raan_deg, u0_deg, mu))


def relative_state_from_inertial(chief: ArrayLike, deputy: ArrayLike) -> FloatArray:
    """Exact nonlinear relative RSW state (km, km/s) from two inertial states ``[r; v]``
    (real ephemerides; the chief's frame rotates at ``h / r^2``)."""
    return _core.relative_state_from_inertial(_vec(chief, "chief", 6), _vec(deputy, "deputy", 6))


def inertial_state_from_relative(chief: ArrayLike, rel: ArrayLike) -> FloatArray:
    """The deputy's inertial state (km, km/s) from the chief's inertial state and the relative
    RSW state (inverse of :func:`relative_state_from_inertial`)."""
    return _core.inertial_state_from_relative(_vec(chief, "chief", 6), _vec(rel, "rel", 6))
