"""Probability of collision (Pc) of short encounters, in the encounter plane.

Thin broadcasting layer over ``cw/collision_probability.hpp``. Short-encounter assumption: near
the time of closest approach (TCA) the relative motion is rectilinear and the velocity uncertainty
negligible; the Pc is the integral of the 2D Gaussian of the relative position, projected on the
plane perpendicular to the relative velocity, over the disk of the combined hard-body radius.
Methods: ``"foster"`` (adaptive quadrature of the exact integral, relative error ~1e-12) and
``"chan"`` (Chan's equivalent-area series: exact for an isotropic covariance, approximate
otherwise, poor for elongated covariances with a hard-body radius comparable to the minor sigma).

Units: km, km/s, km^2 (any consistent length unit for the 2D function). See
docs/collision-probability.md for the method, the published test cases and measured accuracy.
"""

from __future__ import annotations

from typing import List, Sequence, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._deprecation import old_spellings
from ._checks import broadcast_copy as _broadcast_copy, enum as _enum, f64 as _f64, scalar as _scalar
from .typing import FloatArray, PcMethodArg, Scalar

#: Evaluation of the encounter-plane integral (``cw::PcMethod``); also "foster" / "chan".
PcMethod = _core.PcMethod


def _method(method: PcMethodArg) -> "_core.PcMethod":
    """name or member -> member (ValueError "method: ..." from the core; TypeError for bytes)."""
    return _enum(method, "method", PcMethod)

__all__ = ["PcMethod", "collision_probability", "collision_probability_2d", "pc_at_closest_approach"]

def _trailing(a: FloatArray, name: str, tail: Tuple[int, ...]) -> Tuple[int, ...]:
    if a.ndim < len(tail) or a.shape[a.ndim - len(tail):] != tail:
        want = "(..., " + ", ".join(str(t) for t in tail) + ")"
        raise TypeError(f"{name}: expected an array of shape {want}")
    return a.shape[: a.ndim - len(tail)]


def _flat(arrays: Sequence[FloatArray], tails: Sequence[Tuple[int, ...]],
          names: Sequence[str]) -> Tuple[List[FloatArray], Tuple[int, ...]]:
    """Broadcasts the leading dimensions; returns the flat contiguous arrays and the batch shape."""
    leads = [_trailing(a, n, t) for a, t, n in zip(arrays, tails, names)]
    try:
        shape = np.broadcast_shapes(*leads)
    except ValueError:
        raise ValueError(
            "collision probability: the leading dimensions of "
            + ", ".join(names) + f" do not broadcast ({', '.join(map(str, leads))})") from None
    count = int(np.prod(shape, dtype=np.int64))
    flat = [_broadcast_copy(np.broadcast_to(a, shape + t), n).reshape((count,) + t)
            for a, t, n in zip(arrays, tails, names)]
    return flat, shape


def _result(out: FloatArray, shape: Tuple[int, ...]) -> Union[float, FloatArray]:
    out = out.reshape(shape)
    return float(out) if out.ndim == 0 else out


def collision_probability(r: ArrayLike, v: ArrayLike, cov: ArrayLike, hbr: ArrayLike,
                          method: PcMethodArg = "foster") -> Union[float, FloatArray]:
    """Pc of a short encounter from the relative state at TCA.

    Parameters
    ----------
    r : array_like, shape (..., 3)
        Relative position (secondary minus primary, or the reverse), km. Its component along
        ``v`` is dropped (rectilinear pass), so it need not be exactly at TCA.
    v : array_like, shape (..., 3)
        Relative velocity, km/s, finite and non-zero.
    cov : array_like, shape (..., 3, 3)
        Combined position covariance (the sum of both objects', or the relative one), km^2,
        symmetric positive semi-definite and positive definite in the encounter plane.
    hbr : float or array_like
        Combined hard-body radius (sum of both radii), km, finite and > 0.
    method : {"foster", "chan"} or PcMethod
        Exact quadrature (default) or Chan's series.

    Returns
    -------
    float or ndarray
        Pc in [0, 1], with the broadcast shape of the leading dimensions.

    Raises
    ------
    ValueError
        With the core's message naming the parameter, e.g. ``"hbr: hard-body radius must be
        finite and > 0"``.
    """
    m = _method(method)
    (rr, vv, cc, hh), shape = _flat(
        [_f64(r, "r"), _f64(v, "v"), _f64(cov, "cov"), _f64(hbr, "hbr")],
        [(3,), (3,), (3, 3), ()], ["r", "v", "cov", "hbr"])
    return _result(_core.collision_probability_batch(rr, vv, cc, hh, m), shape)


def collision_probability_2d(miss: ArrayLike, cov: ArrayLike, hbr: ArrayLike,
                             method: PcMethodArg = "foster") -> Union[float, FloatArray]:
    """Pc from the miss vector and covariance already in the encounter plane.

    Parameters
    ----------
    miss : array_like, shape (..., 2)
        Miss vector in an orthonormal basis of the encounter plane (any length unit).
    cov : array_like, shape (..., 2, 2)
        Covariance in the same basis (unit^2), symmetric positive definite.
    hbr : float or array_like
        Combined hard-body radius (same unit), finite and > 0.
    method : {"foster", "chan"} or PcMethod

    Returns
    -------
    float or ndarray
        Pc in [0, 1].
    """
    m = _method(method)
    (mm, cc, hh), shape = _flat([_f64(miss, "miss"), _f64(cov, "cov"), _f64(hbr, "hbr")],
                                [(2,), (2, 2), ()], ["miss", "cov", "hbr"])
    return _result(_core.collision_probability_2d_batch(mm, cc, hh, m), shape)


@old_spellings(positional=("x0", "P0", "n", "t_ca", "hbr", "method"), new_positional=3,
               renamed={"t_ca": "tc"}, new_call="pc_at_closest_approach(x0, P0, tc, n=n, hbr=hbr)")
def pc_at_closest_approach(x0: ArrayLike, P0: ArrayLike, tc: ArrayLike, *, n: Scalar,
                           hbr: ArrayLike,
                           method: PcMethodArg = "foster") -> Union[float, FloatArray]:
    """Pc of a CW relative trajectory at a given time of closest approach.

    The relative state ``x0`` and its covariance ``P0`` at t = 0 are propagated with the CW
    state-transition matrix to ``tc`` (``x = Phi x0``, ``P = Phi P0 Phi^T``, exact for the
    linear dynamics) and the short-encounter Pc is evaluated with the position and velocity of
    ``x`` and the position block of ``P``. Use it for the Pc before and after a maneuver: pass the
    pre- and post-burn relative state (and covariance) with the respective closest-approach times
    (e.g. from :func:`cwpy.closest_approach`).

    Parameters
    ----------
    x0 : array_like, shape (..., 6)
        Relative state ``[x, y, z, vx, vy, vz]`` in RSW at t = 0, km and km/s.
    P0 : array_like, shape (..., 6, 6)
        Its covariance, km^2, km^2/s, km^2/s^2; symmetric positive semi-definite.
    tc : float or array_like
        Time of closest approach, s from the epoch of ``x0`` (formerly ``t_ca``).
    n : float
        Mean motion, rad/s; keyword-only, as ``hbr`` and ``method`` (the old order
        ``(x0, P0, n, t_ca, hbr)`` still works, with a DeprecationWarning).
    hbr : float or array_like
        Combined hard-body radius, km.
    method : {"foster", "chan"} or PcMethod

    Returns
    -------
    float or ndarray
        Pc in [0, 1].
    """
    m = _method(method)
    (xx, pp, tt, hh), shape = _flat(
        [_f64(x0, "x0"), _f64(P0, "P0"), _f64(tc, "tc"), _f64(hbr, "hbr")],
        [(6,), (6, 6), (), ()], ["x0", "P0", "tc", "hbr"])
    return _result(_core.collision_probability_cw_batch(xx, pp, _scalar(n, "n"), tt, hh, m), shape)
