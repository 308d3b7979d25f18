"""Targeting on coast arcs (binding ``wrap_targeting.cpp``, header ``cw/targeting.hpp``): the
collision velocity (dissertation eqs. (32)-(34)), point-to-point targeting, the two-impulse
rendezvous and the out-of-plane null of the homework. Frame RSW; km, s, km/s, rad/s."""

from __future__ import annotations

from typing import List, Optional, Sequence, Tuple

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._checks import (broadcast_copy as _broadcast_copy, broadcast_rows as _broadcast_rows, f64 as _f64,
                      scalar as _scalar)
from ._deprecation import old_spellings
from .diagnostics import check_conditioning
from .typing import FloatArray, Scalar

__all__ = ["collision_velocity", "targeting_velocity", "rendezvous", "null_out_of_plane",
           "radial_free_transfer_time"]


def collision_velocity(r0: ArrayLike, tc: ArrayLike, n: Scalar) -> FloatArray:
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

    Warns
    -----
    IllConditionedWarning
        When a solve is near those singular times: its reciprocal condition number (from the C++
        core, ``cw::targeting_solve``) is below :data:`cwpy.diagnostics.RCOND_MIN` = 1e-2, where
        a relative error of ``tc`` is amplified more than a hundredfold in the velocity (e.g.
        ``tc`` within 28 s of half a period at 220 km with ``z0 != 0``). One warning per call,
        for the worst row.
    """
    r = _f64(r0, "r0")
    if r.ndim == 0 or r.shape[-1] != 3:
        raise TypeError("r0: expected an array of shape (..., 3)")
    tt = _f64(tc, "tc")
    shape, rb, tb = _broadcast_rows(r, tt, "tc", "r0")
    v, rcond = _core.collision_solve_batch(rb, tb, _scalar(n, "n"))
    if rcond.size:
        worst = int(np.argmin(rcond))
        check_conditioning(float(rcond[worst]), float(tb[worst]), "collision_velocity")
    return v.reshape(shape + (3,))


def _rows(a: FloatArray, name: str, k: int) -> FloatArray:
    if a.ndim == 0 or a.shape[-1] != k:
        raise TypeError(f"{name}: expected an array of shape (..., {k})")
    return a


def _broadcast(arrays: Sequence[FloatArray], tails: Sequence[Tuple[int, ...]],
               names: Sequence[str]) -> Tuple[Tuple[int, ...], List[FloatArray]]:
    """Broadcast the leading dimensions of arrays with trailing shapes `tails`; returns the shape
    and each array flattened to (N,) + tail (contiguous)."""
    try:
        shape = np.broadcast_shapes(*(a.shape[:a.ndim - len(t)] for a, t in zip(arrays, tails)))
    except ValueError as exc:
        raise ValueError(f"{', '.join(names)}: shapes {[a.shape for a in arrays]} do not "
                         "broadcast") from exc
    flat = [_broadcast_copy(np.broadcast_to(a, shape + t), n).reshape((-1,) + t)
            for a, t, n in zip(arrays, tails, names)]
    return shape, flat


def targeting_velocity(r0: ArrayLike, rf: ArrayLike, t: ArrayLike, n: Scalar) -> FloatArray:
    """Initial velocity with ``r(t) = rf`` on a coast arc from ``r0``.

    ``v0 = Phi_rv(t)^-1 (rf - Phi_rr(t) r0)``, RSW.

    Parameters
    ----------
    r0, rf : array_like, shape (..., 3)
        Start and target positions, km.
    t : float or array_like, shape (...)
        Transfer times, s (non-zero; negative: the arc ends at ``r0``).
    n : float
        Mean motion, rad/s.

    Returns
    -------
    ndarray, shape (broadcast(...), 3)
        Velocities at ``r0``, km/s.

    Raises
    ------
    ValueError
        At singular geometry or bad input (the first failing element is named by its flat
        index when there are several).
    """
    r = _rows(_f64(r0, "r0"), "r0", 3)
    f = _rows(_f64(rf, "rf"), "rf", 3)
    tt = _f64(t, "t")
    shape, (rb, fb, tb) = _broadcast([r, f, tt], [(3,), (3,), ()], ["r0", "rf", "t"])
    return _core.targeting_velocity_batch(rb, fb, tb, _scalar(n, "n")).reshape(shape + (3,))


def rendezvous(x0: ArrayLike, t: ArrayLike, n: Scalar, target: Optional[ArrayLike] = None,
               radial_impulse: bool = True,
               out_of_plane: bool = True) -> Tuple[FloatArray, FloatArray]:
    """Two-impulse rendezvous from ``x0`` to ``target`` in time ``t``.

    Parameters
    ----------
    x0 : array_like, shape (..., 6)
        Initial relative states, km and km/s.
    t : float or array_like, shape (...)
        Transfer times, s; broadcast with the leading dimensions of ``x0`` and ``target``.
    n : float
        Mean motion, rad/s.
    target : array_like, shape (..., 6), optional
        Final states to reach (default: the chief, the origin at rest).
    radial_impulse : bool, optional
        ``False`` forbids a radial departure impulse and solves the along-track row alone (the
        homework's way out at a whole period, where the in-plane block is singular).
    out_of_plane : bool, optional
        ``False`` leaves z alone (no z impulses); see :func:`null_out_of_plane`.

    Returns
    -------
    (dv_depart, dv_arrive) : tuple of ndarray, shape (broadcast(...), 3)
        Impulses at departure and arrival, km/s.
    """
    x = _rows(_f64(x0, "x0"), "x0", 6)
    g = np.zeros(6) if target is None else _rows(_f64(target, "target"), "target", 6)
    tt = _f64(t, "t")
    shape, (xb, gb, tb) = _broadcast([x, g, tt], [(6,), (6,), ()], ["x0", "target", "t"])
    depart, arrive = _core.rendezvous_batch(xb, gb, tb, _scalar(n, "n"), bool(radial_impulse),
                                            bool(out_of_plane))
    return depart.reshape(shape + (3,)), arrive.reshape(shape + (3,))


def null_out_of_plane(z0: Scalar, vz0: Scalar, n: Scalar) -> Tuple[float, float]:
    """Coast to the first ``z = 0`` crossing, then cancel ``vz`` (homework sec. 3.2).

    Returns
    -------
    (t, dvz) : tuple of float
        Time of the crossing (s, >= 0) and the impulse that cancels vz there (km/s).
    """
    return _core.null_out_of_plane(_scalar(z0, "z0"), _scalar(vz0, "vz0"), _scalar(n, "n"))


@old_spellings(positional=("r0", "n", "t_min", "t_max", "v0x", "rf"), new_positional=3,
               new_call="radial_free_transfer_time(r0, t_min, t_max, n=n)")
def radial_free_transfer_time(r0: ArrayLike, t_min: Scalar, t_max: Scalar, *, n: Scalar,
                              v0x: Scalar = 0.0,
                              rf: ArrayLike = (0.0, 0.0, 0.0)) -> Tuple[float, float]:
    """Homework eq. (16): the transfer time that reaches ``rf`` with no radial impulse.

    The first ``t`` in ``[t_min, t_max]`` where the radial component of the required velocity
    ``Phi_rv^-1 (rf - Phi_rr r0)`` equals the current ``v0x``; the root search runs in C++
    (``cw::radial_free_transfer_time``). For the homework (``r0 = (0, -1, 1)`` km, T = 6000 s)
    the root is one period, 6000 s, where ``Phi_rv`` is itself singular.

    Parameters
    ----------
    r0 : array_like, shape (3,)
        Initial relative position (RSW), km (only x, y matter).
    t_min, t_max : float
        Search interval, s, ``0 < t_min < t_max``.
    n : float
        Mean motion, rad/s (keyword-only).
    v0x : float, optional
        Radial velocity kept at departure, km/s.
    rf : array_like, shape (3,), optional
        In-plane target (RSW), km (default: the chief).

    Returns
    -------
    (t, vy) : tuple of float
        Transfer time (s) and the along-track velocity required at departure (km/s).

    Raises
    ------
    ValueError
        No such time in the interval (the message names ``t_min, t_max``), or bad input.
    """
    r = _core.radial_free_transfer_time(_f64(r0, "r0").reshape(3), _scalar(v0x, "v0x"),
                                        _f64(rf, "rf").reshape(3), _scalar(t_min, "t_min"),
                                        _scalar(t_max, "t_max"), _scalar(n, "n"))
    return float(r.t), float(r.v[1])
