"""Schweighart-Sedwick J2 relative dynamics (binding ``wrap_schweighart_sedwick.cpp``, headers
``cw/schweighart_sedwick.hpp``, ``cw/schweighart_sedwick_burns.hpp``): the model of a circular
reference orbit under J2, its state-transition matrix, closed-form propagation, thrust arcs
(constant acceleration, linear mass, exponential mass) and the cross-track motion with the
differential nodal precession. Frame RSW of the reference orbit, state ``[x, y, z, vx, vy, vz]``,
km, s, kg, km/s, rad.

The model object carries everything the closed forms need, and its methods have the names and the
arguments of the CW functions (``stm``, ``propagate``, ``linear_mass_propagate``, ...) without the
mean motion. Every cwpy function that takes the mean motion ``n`` also takes ``model=`` (a
:class:`SchweighartSedwick`, or :class:`ClohessyWiltshire` for symmetry), mutually exclusive with
``n`` (docs/j2.md, "One model argument"); :func:`model_argument` is the one place that rule lives.
"""

from __future__ import annotations

from typing import Optional, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._checks import f64 as _f64, scalar as _scalar
from ._core import J2_EARTH, MU_EARTH, R_EARTH
from .typing import FloatArray, Scalar

__all__ = ["SchweighartSedwick", "ClohessyWiltshire", "J2_EARTH", "model_argument"]


def _broadcast(arrays, trailing) -> Tuple[Tuple[int, ...], list]:
    """Broadcast arrays over their leading dimensions (``trailing[i]`` is the core shape of
    ``arrays[i]``, 0 for a scalar per row); returns (leading shape, flat (N, ...) C arrays)."""
    lead = np.broadcast_shapes(*[a.shape[:a.ndim - k] if k else a.shape
                                 for a, k in zip(arrays, (len(t) for t in trailing))])
    flat = []
    for a, tr in zip(arrays, trailing):
        b = np.broadcast_to(a, lead + tuple(tr))
        flat.append(np.ascontiguousarray(b.reshape((-1,) + tuple(tr)), dtype=np.float64))
    return lead, flat


class SchweighartSedwick(_core.SchweighartSedwick):
    """Schweighart-Sedwick linearized J2 relative model of a circular reference orbit.

    Parameters
    ----------
    radius : float
        Reference orbit radius, km (> 0).
    inclination : float
        Reference orbit inclination, rad.
    j2 : float, optional
        Zonal coefficient J2 (dimensionless); default Earth's, ``cwpy.J2_EARTH``. ``j2=0`` gives the
        Clohessy-Wiltshire model of mean motion ``sqrt(mu / radius^3)``.
    r_earth : float, optional
        Equatorial radius of the central body, km.
    mu : float, optional
        Gravitational parameter, km^3/s^2.

    Attributes
    ----------
    n : float
        Keplerian mean motion ``sqrt(mu / r^3)``, rad/s.
    s, c : float
        ``s = 3 J2 R^2 / (8 r^2) (1 + 3 cos 2i)``, ``c = sqrt(1 + s)``.
    in_plane_frequency : float
        ``n sqrt(2 - c^2)``, rad/s.
    cross_track_frequency : float
        ``q = n c + 3/2 n J2 (R/r)^2 cos^2 i``, rad/s.
    nodal_rate : float
        Secular nodal rate ``-3/2 n J2 (R/r)^2 cos i``, rad/s.

    Raises
    ------
    ValueError
        On a non-finite or out-of-domain parameter (the message names it).
    """

    def __init__(self, radius: Scalar, inclination: Scalar, j2: Scalar = J2_EARTH,
                 r_earth: Scalar = R_EARTH, mu: Scalar = MU_EARTH) -> None:
        args = (_scalar(radius, "radius"), _scalar(inclination, "inclination"), _scalar(j2, "j2"),
                _scalar(r_earth, "r_earth"), _scalar(mu, "mu"))
        super().__init__(*args)
        # The constructor arguments, for pickling (Dask tasks of cwpy.monte_carlo_pc).
        self._arguments = args

    def __reduce__(self) -> Tuple[type, Tuple[float, ...]]:
        return (type(self), self._arguments)

    @property
    def mean_motion(self) -> float:
        """Keplerian mean motion ``n`` of the reference orbit, rad/s (the CW model's ``n``)."""
        return float(self.n)

    def stm(self, t: ArrayLike) -> FloatArray:
        """State-transition matrix ``Phi(t)``: ``(6, 6)`` for a scalar ``t`` (s), else
        ``t.shape + (6, 6)``."""
        tt = _f64(t, "t")
        return _core.ss_stm_batch(self, tt.reshape(-1)).reshape(tt.shape + (6, 6))

    def propagate(self, x0: ArrayLike, t: ArrayLike) -> FloatArray:
        """Coast: ``Phi(t) x0`` for states ``x0`` of shape ``(..., 6)`` (km, km/s) and times ``t``
        (s) broadcast against ``x0.shape[:-1]``; returns ``(..., 6)``."""
        lead, (x, tt) = _broadcast([_f64(x0, "x0"), _f64(t, "t")], [(6,), ()])
        return _core.ss_propagate_batch(self, x, tt).reshape(lead + (6,))

    def constant_acceleration_particular(self, t: ArrayLike, a: ArrayLike) -> FloatArray:
        """State reached from rest after a thrust arc of length ``t`` (s) with the constant
        acceleration ``a`` (km/s^2, RSW, shape ``(..., 3)``); returns ``(..., 6)``."""
        lead, (tt, av) = _broadcast([_f64(t, "t"), _f64(a, "a")], [(), (3,)])
        return _core.ss_constant_acceleration_batch(self, tt, av).reshape(lead + (6,))

    def linear_mass_propagate(self, x0: ArrayLike, t: ArrayLike, m0: ArrayLike, mdot: ArrayLike,
                              accel_dir_ve: ArrayLike) -> FloatArray:
        """State after a linear-mass thrust arc (mass ``m0 - mdot s``, kg and kg/s) of length
        ``t`` (s) from ``x0`` (``(..., 6)``); ``accel_dir_ve`` = sgn * exhaust velocity (km/s,
        ``(..., 3)``, sign +1 when the chief thrusts). All broadcast; returns ``(..., 6)``."""
        lead, flat = _broadcast([_f64(x0, "x0"), _f64(t, "t"), _f64(m0, "m0"), _f64(mdot, "mdot"),
                                 _f64(accel_dir_ve, "accel_dir_ve")], [(6,), (), (), (), (3,)])
        return _core.ss_linear_mass_batch(self, *flat).reshape(lead + (6,))

    def exponential_mass_propagate(self, x0: ArrayLike, t: ArrayLike, chi: ArrayLike,
                                   gamma: ArrayLike, accel_dir_ve: ArrayLike) -> FloatArray:
        """State after an exponential-mass thrust arc (mass ``m0 (chi + exp(-gamma s))``, gamma in
        1/s) of length ``t`` (s) from ``x0``; arguments as :meth:`linear_mass_propagate`."""
        lead, flat = _broadcast([_f64(x0, "x0"), _f64(t, "t"), _f64(chi, "chi"),
                                 _f64(gamma, "gamma"), _f64(accel_dir_ve, "accel_dir_ve")],
                                [(6,), (), (), (), (3,)])
        return _core.ss_exponential_mass_batch(self, *flat).reshape(lead + (6,))

    def cross_track(self, t: ArrayLike, di: Scalar, d_node: Scalar, u0: Scalar = 0.0) -> FloatArray:
        """Cross-track ``[z, vz]`` (km, km/s) of a deputy whose plane differs by the differential
        inclination ``di`` and node ``d_node`` (rad) at ``t = 0``, with the reference at argument
        of latitude ``u0`` (rad), including the differential nodal precession; ``t.shape + (2,)``."""
        tt = _f64(t, "t")
        out = _core.ss_cross_track_batch(self, tt.reshape(-1), _scalar(di, "di"),
                                         _scalar(d_node, "d_node"), _scalar(u0, "u0"))
        return out.reshape(tt.shape + (2,))


class ClohessyWiltshire:
    """The Clohessy-Wiltshire model of mean motion ``n`` (rad/s, finite and > 0): ``model=
    ClohessyWiltshire(n)`` is the same call as ``n=n``.

    Raises
    ------
    ValueError
        On a non-finite or non-positive ``n``.
    """

    __slots__ = ("_n",)

    def __init__(self, n: Scalar) -> None:
        value = _scalar(n, "n")
        if not (np.isfinite(value) and value > 0.0):
            raise ValueError("n: mean motion must be finite and > 0 (rad/s)")
        object.__setattr__(self, "_n", value)

    @property
    def n(self) -> float:
        """Mean motion, rad/s."""
        return self._n

    mean_motion = n

    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError("ClohessyWiltshire is immutable")

    def __repr__(self) -> str:
        return f"ClohessyWiltshire(n={self._n!r})"


Model = Union[float, "_core.SchweighartSedwick"]


def model_argument(n: Optional[Scalar], model: object) -> Model:
    """The dynamics selected by the ``n`` / ``model`` pair of a cwpy function.

    Returns the mean motion as a float for CW (``n`` given, or ``model`` a
    :class:`ClohessyWiltshire`), or the bound :class:`SchweighartSedwick` model.

    Raises
    ------
    ValueError
        When both are given (``n, model: ...``).
    TypeError
        When neither is given, or ``model`` is not a model object.
    """
    if model is None:
        if n is None:
            raise TypeError("n: the mean motion n (rad/s) or model= is required")
        return _scalar(n, "n")
    if n is not None:
        raise ValueError("n, model: give the mean motion n or model=, not both")
    if isinstance(model, ClohessyWiltshire):
        return model.n
    if isinstance(model, _core.SchweighartSedwick):
        return model
    raise TypeError("model: expected a cwpy.SchweighartSedwick or cwpy.ClohessyWiltshire, got "
                    f"{type(model).__name__}")


def in_plane_frequency(m: Model) -> float:
    """The frequency of the in-plane phase of a resolved model (rad/s): n, or the SS w."""
    return float(m) if isinstance(m, float) else float(m.in_plane_frequency)


def model_keywords(m: Model) -> dict:
    """The keyword that passes a resolved model on to another cwpy function: ``{"n": m}`` for
    CW, ``{"model": m}`` for SS."""
    return {"n": m} if isinstance(m, float) else {"model": m}


def mean_motion_of(m: Model) -> float:
    """The Keplerian mean motion of a resolved model (rad/s): the CW ``n``, or the SS model's."""
    return m if isinstance(m, float) else float(m.n)


def core_model(m: Model) -> object:
    """The ``model`` argument of the core's design functions: None for CW, the bound model."""
    return None if isinstance(m, float) else m
