"""cwpy: Clohessy-Wiltshire relative motion under variable-mass thrust.

Python front end of the C++ library ``cw``. Frame: RSW (x radial outward, y along-track,
z orbit normal) unless a ``frame`` argument says otherwise. State order ``[x, y, z, vx, vy, vz]``.
Units: km, s, kg, km/s; mean motion ``n`` in rad/s.

Every function accepts numpy arrays (any float dtype, any memory layout) and returns float64
arrays. Invalid input raises ``ValueError`` (or ``TypeError`` for a wrong shape) whose message
names the parameter and the rule it broke.
"""

from __future__ import annotations

from typing import Optional, Tuple

import numpy as np

from . import _core
from ._checks import f64 as _f64, scalar as _scalar
from ._core import G0, HAS_CVODE, MU_EARTH, R_EARTH, R_EARTH_DISSERTATION
from .burns import (ConstantAccelerationBurn, ExponentialMassBurn, LinearMassBurn,
                    check_log_existence, delta_v, exhaust_velocity_from_isp,
                    isp_from_exhaust_velocity, plan_rows as _plan_rows, propellant_used, thrust,
                    time_to_depletion, vehicle_mass)
from .probability import (collision_probability, collision_probability_2d,
                          pc_at_closest_approach)
from .study import (CollisionMap, closest_approach, collision_map, gibbs, inertial_from_relative,
                    inertial_state_from_relative, max_radial, max_range, orbital_elements,
                    relative_from_inertial, relative_state_from_inertial)
from .eccentric import (eccentric_from_mean, eccentric_from_true, integrate_eccentric,
                        mean_from_eccentric, mean_from_true, propagate_eccentric, true_anomaly_at,
                        true_from_eccentric, true_from_mean, ya_stm)
from .eccentric import __all__ as _eccentric_all
from .design import (DIRECTIONS, METRICS, Design, burn_response, equal_components_direction,
                     evaluate_burn, max_min_direction, min_propellant_burn, optimal_direction,
                     pareto_front)

__all__ = [
    "MU_EARTH", "R_EARTH", "R_EARTH_DISSERTATION", "G0", "HAS_CVODE",
    "mean_motion", "mean_motion_from_period", "semi_major_axis_from_period",
    "stm", "propagate", "propagate_covariance", "convert_frame", "FRAMES",
    "collision_velocity", "targeting_velocity", "rendezvous", "null_out_of_plane",
    "worst_case_miss", "worst_case_deviation", "sici", "integrate",
    "LinearMassBurn", "ExponentialMassBurn", "ConstantAccelerationBurn", "vehicle_mass",
    "delta_v", "exhaust_velocity_from_isp", "isp_from_exhaust_velocity", "thrust",
    "time_to_depletion", "propellant_used", "check_log_existence",
    "CollisionMap", "collision_map", "closest_approach", "max_range", "max_radial", "gibbs",
    "orbital_elements", "inertial_from_relative", "relative_from_inertial",
    "relative_state_from_inertial", "inertial_state_from_relative",
    # maneuver design (cwpy.design)
    "DIRECTIONS", "METRICS", "Design", "burn_response", "equal_components_direction",
    "evaluate_burn", "max_min_direction", "min_propellant_burn", "optimal_direction", "pareto_front",
    # collision probability (cwpy.probability)
    "collision_probability", "collision_probability_2d", "pc_at_closest_approach",
]
__all__ += _eccentric_all  # eccentric chief orbits (cwpy.eccentric)

__version__ = "0.1.0"

FRAMES = ("rsw", "cw1960", "lvlh")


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


def stm(n, t) -> np.ndarray:
    """Clohessy-Wiltshire state-transition matrix in RSW.

    Parameters
    ----------
    n : float
        Mean motion of the circular reference orbit, rad/s (> 0).
    t : float or array_like
        Time(s) since the initial state, s; negative times propagate backward.

    Returns
    -------
    ndarray
        ``(6, 6)`` for a scalar ``t``, else ``t.shape + (6, 6)``.
    """
    tt = _f64(t, "t")
    out = _core.stm_batch(_scalar(n, "n"), tt.reshape(-1))
    return out.reshape(tt.shape + (6, 6))


def _broadcast_rows(x: np.ndarray, tt: np.ndarray, tname: str, xname: str):
    """Broadcast (..., k) rows against (...) times; returns (shape, rows (N, k), times (N,)).

    The common cases (one row, or one time per row) skip numpy's general broadcasting, which
    dominates the cost of a scalar call.
    """
    k = x.shape[-1]
    if x.ndim == 1 and tt.ndim == 0:
        return (), x.reshape(1, k), tt.reshape(1)
    if x.ndim == 2 and tt.ndim == 1 and tt.shape[0] == x.shape[0]:
        return tt.shape, x, tt
    try:
        shape = np.broadcast_shapes(x.shape[:-1], tt.shape)
    except ValueError as exc:
        raise ValueError(f"{tname}: shape {tt.shape} does not broadcast with {xname} {x.shape}") from exc
    xb = np.ascontiguousarray(np.broadcast_to(x, shape + (k,))).reshape(-1, k)
    tb = np.ascontiguousarray(np.broadcast_to(tt, shape)).reshape(-1)
    return shape, xb, tb


def propagate(x0, t, n, burns=None) -> np.ndarray:
    """Propagate relative states in closed form: a coast, or a sequence of thrust arcs.

    Parameters
    ----------
    x0 : array_like, shape (..., 6)
        Initial states ``[x, y, z, vx, vy, vz]`` (deputy minus chief), km and km/s, at ``t = 0``.
    t : float or array_like, shape (...)
        Times since ``x0``, s. Broadcast against ``x0.shape[:-1]``. With burns, the burns'
        ``start`` times are on this same axis; times before 0 coast backward.
    n : float
        Mean motion, rad/s.
    burns : burn or sequence of burns, optional
        :class:`LinearMassBurn`, :class:`ExponentialMassBurn`, :class:`ConstantAccelerationBurn`
        objects (sorted by start; they must not overlap). Between and after them the states coast;
        a time inside a burn gives the state part-way through it. ``None``: coast only.

    Returns
    -------
    ndarray, shape (broadcast(...), 6)

    Examples
    --------
    >>> burn = cwpy.LinearMassBurn(m0=780.0, mdot=0.05, ve=[0.0, 0.0, 1.0], on="chief",
    ...                            start=100.0, duration=600.0, dry_mass=650.0)
    >>> x = cwpy.propagate(x0, np.linspace(0.0, 3000.0, 301), n, burns=[burn])
    """
    if burns is None:
        # one float64 state, float t and n: converted and checked in C++ (None: anything else)
        out = _core.propagate_one(x0, t, n)
        if out is not None:
            return out
    x = _f64(x0, "x0")
    if x.ndim == 0 or x.shape[-1] != 6:
        raise TypeError("x0: expected an array of shape (..., 6)")
    tt = _f64(t, "t")
    shape, xb, tb = _broadcast_rows(x, tt, "t", "x0")
    if burns is not None:
        rows = _plan_rows(burns)
        if len(rows):
            return _core.propagate_burns_batch(xb, tb, _scalar(n, "n"), rows).reshape(shape + (6,))
    return _core.propagate_batch(xb, tb, _scalar(n, "n")).reshape(shape + (6,))


def propagate_covariance(P0, t, n) -> np.ndarray:
    """Covariance at time ``t``: ``P(t) = Phi(t) P0 Phi(t)^T`` (exact for linear dynamics).

    Parameters
    ----------
    P0 : array_like, shape (6, 6)
        Symmetric covariance of ``[r; v]``, km^2, km^2/s, km^2/s^2.
    t : float or array_like
        Time(s), s.
    n : float
        Mean motion, rad/s.

    Returns
    -------
    ndarray
        ``(6, 6)`` for a scalar ``t``, else ``t.shape + (6, 6)``.
    """
    tt = _f64(t, "t")
    out = _core.propagate_covariance_batch(_f64(P0, "P0"), tt.reshape(-1), _scalar(n, "n"))
    return out.reshape(tt.shape + (6, 6))


def convert_frame(x, frm: str, to: str) -> np.ndarray:
    """Convert states or 6x6 matrices between the rotating frames.

    Frames: ``"rsw"`` (x radial, y along-track, z normal), ``"cw1960"`` (the dissertation's:
    x along-track opposite to the motion, y radial, z normal), ``"lvlh"`` (CCSDS: z nadir,
    y opposite the orbit normal, x along-track). The frames differ by a constant signed
    permutation, so conversions are exact.

    Parameters
    ----------
    x : array_like, shape (..., 3), (..., 6) or (..., 6, 6)
        Vectors, states ``[r; v]`` or matrices acting on states (STM, covariance).
    frm, to : str
        Source and target frame names.
    """
    c = _core.frame_rotation(str(frm), str(to))
    a = _f64(x, "x")
    if a.ndim >= 2 and a.shape[-2:] == (6, 6):
        t = np.zeros((6, 6))
        t[:3, :3] = c
        t[3:, 3:] = c
        return t @ a @ t.T
    if a.ndim >= 1 and a.shape[-1] == 3:
        return a @ c.T
    if a.ndim >= 1 and a.shape[-1] == 6:
        out = np.empty_like(a)
        out[..., :3] = a[..., :3] @ c.T
        out[..., 3:] = a[..., 3:] @ c.T
        return out
    raise TypeError("x: expected an array of shape (..., 3), (..., 6) or (..., 6, 6)")


def collision_velocity(r0, tc, n) -> np.ndarray:
    """Initial relative velocity that brings ``r0`` to the origin at ``tc`` (a collision).

    ``v0 = -Phi_rv(tc)^-1 Phi_rr(tc) r0``: the dissertation's eqs. (32)-(34), in RSW.

    Parameters
    ----------
    r0 : array_like, shape (..., 3)
        Initial relative positions, km.
    tc : float or array_like, shape (...)
        Collision times, s (non-zero), broadcast against ``r0.shape[:-1]``.
    n : float
        Mean motion, rad/s.

    Returns
    -------
    ndarray, shape (broadcast(...), 3)
        Velocities, km/s.

    Raises
    ------
    ValueError
        At singular geometry: ``sin(n tc) = 0`` with ``z0 != 0`` (out of plane), or a singular
        in-plane block (whole periods), or bad input.
    """
    r = _f64(r0, "r0")
    if r.ndim == 0 or r.shape[-1] != 3:
        raise TypeError("r0: expected an array of shape (..., 3)")
    tt = _f64(tc, "tc")
    shape, rb, tb = _broadcast_rows(r, tt, "tc", "r0")
    return _core.collision_velocity_batch(rb, tb, _scalar(n, "n")).reshape(shape + (3,))


def targeting_velocity(r0, rf, t, n) -> np.ndarray:
    """Initial velocity (km/s) with ``r(t) = rf`` on a coast arc from ``r0`` (km, RSW)."""
    return _core.targeting_velocity(_f64(r0, "r0"), _f64(rf, "rf"), _scalar(t, "t"), _scalar(n, "n"))


def rendezvous(x0, t, n, target=None, radial_impulse: bool = True,
               out_of_plane: bool = True) -> Tuple[np.ndarray, np.ndarray]:
    """Two-impulse rendezvous from ``x0`` to ``target`` in time ``t``.

    Parameters
    ----------
    x0 : array_like, shape (6,)
        Initial relative state, km and km/s.
    t : float
        Transfer time, s.
    n : float
        Mean motion, rad/s.
    target : array_like, shape (6,), optional
        Final state to reach (default: the chief, the origin at rest).
    radial_impulse : bool, optional
        ``False`` forbids a radial departure impulse and solves the along-track row alone (the
        homework's way out at a whole period, where the in-plane block is singular).
    out_of_plane : bool, optional
        ``False`` leaves z alone (no z impulses); see :func:`null_out_of_plane`.

    Returns
    -------
    (dv_depart, dv_arrive) : tuple of ndarray, shape (3,)
        Impulses at departure and arrival, km/s.
    """
    tgt = np.zeros(6) if target is None else _f64(target, "target")
    return _core.rendezvous(_f64(x0, "x0"), tgt, _scalar(t, "t"), _scalar(n, "n"),
                            bool(radial_impulse), bool(out_of_plane))


def null_out_of_plane(z0, vz0, n) -> Tuple[float, float]:
    """Coast to the first ``z = 0`` crossing, then cancel ``vz`` (homework sec. 3.2).

    Returns
    -------
    (t, dvz) : tuple of float
        Time of the crossing (s, >= 0) and the impulse that cancels vz there (km/s).
    """
    return _core.null_out_of_plane(_scalar(z0, "z0"), _scalar(vz0, "vz0"), _scalar(n, "n"))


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


def sici(x) -> Tuple[np.ndarray, np.ndarray]:
    """Sine and cosine integrals ``Si(x)``, ``Ci(x)``, elementwise (like ``scipy.special.sici``).

    For ``x < 0``, ``ci`` is the real part ``Ci(|x|)``; ``Ci(0) = -inf``.
    """
    xx = _f64(x, "x")
    si, ci = _core.sici_batch(xx.reshape(-1))
    if xx.ndim == 0:
        return float(si[0]), float(ci[0])
    return si.reshape(xx.shape), ci.reshape(xx.shape)


def integrate(x0, times, n, t0: float = 0.0, rtol: float = 1e-13, atol_position: float = 1e-15,
              atol_velocity: float = 1e-18, method: str = "adams", burns=None, model: str = "cw",
              R: Optional[float] = None, mu: float = MU_EARTH,
              atol_mass: float = 1e-12) -> np.ndarray:
    """Numerical reference: integrate the relative motion with SUNDIALS CVODE.

    Parameters
    ----------
    x0 : array_like, shape (6,)
        State at ``t0`` (deputy minus chief), km and km/s.
    times : array_like, shape (N,)
        Output times, s, sorted in the direction of integration (all >= t0 or all <= t0). The
        result at each time is the integrator's own solution there (dense output at exactly
        these times, not an interpolant).
    n : float
        Mean motion, rad/s.
    t0 : float, optional
        Initial time, s, on the burns' time axis.
    rtol, atol_position, atol_velocity : float, optional
        CVODE tolerances (relative; absolute in km and km/s).
    method : {"adams", "bdf"}, optional
        Linear multistep family.
    burns : burn or sequence of burns, optional
        Thrust arcs, as for :func:`propagate`. The integrator carries the mass as a state and
        applies ``sgn ve mdot / m`` with the *integrated* mass (burnout when it reaches the dry
        mass), so it checks the closed forms independently.
    model : {"cw", "nonlinear"}, optional
        ``"cw"``: the linear Clohessy-Wiltshire equations. ``"nonlinear"``: both objects move under
        full two-body gravity ``mu`` (each with its own thrust), described in the frame rotating
        uniformly with the unperturbed circular reference orbit of radius ``R``; the chief starts
        on that orbit at ``t0``; the result is deputy minus chief in that frame (the "truth" the
        CW model linearizes; differences scale like ``|r|^2 / R``).
    R : float, optional
        Reference-orbit radius, km (``"nonlinear"`` only). Default ``(mu / n^2)^(1/3)``; if
        given it must satisfy ``n^2 R^3 = mu`` to 1e-9.
    mu : float, optional
        Gravitational parameter, km^3/s^2 (``"nonlinear"`` only).
    atol_mass : float, optional
        Absolute tolerance on the integrated mass, kg.

    Returns
    -------
    ndarray, shape (N, 6)

    Raises
    ------
    RuntimeError
        When the extension was built without SUNDIALS (``cwpy.HAS_CVODE`` is False).
    """
    if not HAS_CVODE:
        raise RuntimeError("integrate: cwpy was built without SUNDIALS CVODE (cwpy.HAS_CVODE is False)")
    tt = _f64(times, "times")
    if tt.ndim == 0:
        tt = tt.reshape(1)
    model = str(model)
    if burns is not None or model != "cw":
        rows = _plan_rows(burns)
        states, _ = _core.integrate_burns(
            _f64(x0, "x0"), tt, _scalar(n, "n"), _scalar(t0, "t0"), rows, _scalar(rtol, "rtol"),
            _scalar(atol_position, "atol_position"), _scalar(atol_velocity, "atol_velocity"),
            _scalar(atol_mass, "atol_mass"), str(method), model,
            0.0 if R is None else _scalar(R, "R"), _scalar(mu, "mu"))
        return states
    return _core.integrate(_f64(x0, "x0"), tt, _scalar(n, "n"), _scalar(t0, "t0"),
                           _scalar(rtol, "rtol"), _scalar(atol_position, "atol_position"),
                           _scalar(atol_velocity, "atol_velocity"), str(method))
