"""Clohessy-Wiltshire state transition (binding ``wrap_stm.cpp``, header ``cw/stm.hpp``): the STM,
closed-form propagation (coast; thrust arcs through ``wrap_burns.cpp``) and covariance propagation.
Frame RSW, state ``[x, y, z, vx, vy, vz]``, km, s, km/s, rad/s.
"""

from __future__ import annotations

from typing import Optional

from numpy.typing import ArrayLike

from . import _core
from ._checks import broadcast_rows as _broadcast_rows, f64 as _f64
from ._deprecation import old_spellings
from .schweighart_sedwick import model_argument as _model_argument
from .typing import Burns, FloatArray, Scalar

__all__ = ["stm", "propagate", "propagate_covariance"]


@old_spellings(positional=("n", "t"), new_positional=1, new_call="stm(t, n=n)")
def stm(t: ArrayLike, *, n: Optional[Scalar] = None, model: object = None) -> FloatArray:
    """Clohessy-Wiltshire state-transition matrix in RSW.

    Parameters
    ----------
    t : float or array_like
        Time(s) since the initial state, s; negative times propagate backward.
    n : float
        Mean motion of the circular reference orbit, rad/s (> 0); keyword-only (the old order
        ``stm(n, t)`` still works, with a DeprecationWarning: docs/conventions.md).
    model : SchweighartSedwick or ClohessyWiltshire, optional
        The dynamics in place of ``n`` (docs/j2.md, "One model argument"); give one of the two.

    Returns
    -------
    ndarray
        ``(6, 6)`` for a scalar ``t``, else ``t.shape + (6, 6)``.
    """
    m = _model_argument(n, model)
    tt = _f64(t, "t")
    if isinstance(m, float):
        out = _core.stm_batch(m, tt.reshape(-1))
    else:
        out = _core.ss_stm_batch(m, tt.reshape(-1))
    return out.reshape(tt.shape + (6, 6))


def propagate(x0: ArrayLike, t: ArrayLike, n: Optional[Scalar] = None, burns: Optional[Burns] = None,
              *, model: object = None, out: Optional[FloatArray] = None) -> FloatArray:
    """Propagate relative states in closed form: a coast, or a sequence of thrust arcs.

    Parameters
    ----------
    x0 : array_like, shape (..., 6)
        Initial states ``[x, y, z, vx, vy, vz]`` (deputy minus chief), km and km/s, at ``t = 0``.
    t : float or array_like, shape (...)
        Times since ``x0``, s. Broadcast against ``x0.shape[:-1]``. With burns, the burns'
        ``start`` times are on this same axis; times before 0 coast backward.
    n : float, optional
        Mean motion, rad/s (or give ``model=``).
    burns : burn or sequence of burns, optional
        :class:`LinearMassBurn`, :class:`ExponentialMassBurn`, :class:`ConstantAccelerationBurn`
        objects (any order: sorted by start; they must not overlap), or a plan built once with
        :func:`cwpy.burns.burn_plan`. Between and after them the states coast;
        a time inside a burn gives the state part-way through it. ``None``: coast only.
    model : SchweighartSedwick or ClohessyWiltshire, optional, keyword-only
        The dynamics in place of ``n`` (give one of the two): with a
        :class:`cwpy.SchweighartSedwick` the coasts and the arcs take the J2 closed forms.
    out : ndarray, optional
        CW coast only (``burns=None``, no Schweighart-Sedwick model): a C-contiguous, writeable
        float64 array of the result's shape, sharing no memory with ``x0`` or ``t``, that receives
        the states and is returned (no allocation: the fastest batch call when it is repeated,
        docs/simd.md).

    Returns
    -------
    ndarray, shape (broadcast(...), 6)
        ``out`` when given. Otherwise a new C-contiguous float64 array; a coast batch of 4 MiB or
        more gets its memory from the extension (huge pages, reused once freed: docs/performance.md),
        held alive by its ``base``.

    Examples
    --------
    >>> burn = cwpy.LinearMassBurn(m0=780.0, mdot=0.05, ve=[0.0, 0.0, 1.0], on="chief",
    ...                            start=100.0, duration=600.0, dry_mass=650.0)
    >>> x = cwpy.propagate(x0, np.linspace(0.0, 3000.0, 301), n, burns=[burn])
    """
    if out is not None:
        return _propagate_into(x0, t, n, model, burns, out)
    # one float64 state, float t and n: converted and checked in C++, the burns read there from
    # their bound arcs (None: any other input, converted below)
    if model is None:
        one = _core.propagate_one(x0, t, n, burns)
        if one is not None:
            return one
    m = _model_argument(n, model)
    shape, xb, tb = _state_rows(x0, t)
    if burns is not None:
        return _core.propagate_burns_batch(xb, tb, m, burns).reshape(shape + (6,))
    if not isinstance(m, float):
        return _core.ss_propagate_batch(m, xb, tb).reshape(shape + (6,))
    return _core.propagate_batch(xb, tb, m).reshape(shape + (6,))


def _state_rows(x0: ArrayLike, t: ArrayLike):
    """``x0`` (..., 6) and ``t`` (...) as float64, broadcast: (shape, rows (N, 6), times (N,))."""
    x = _f64(x0, "x0")
    if x.ndim == 0 or x.shape[-1] != 6:
        raise TypeError("x0: expected an array of shape (..., 6)")
    return _broadcast_rows(x, _f64(t, "t"), "t", "x0")


def _propagate_into(x0: ArrayLike, t: ArrayLike, n: Optional[Scalar], model: object,
                    burns: Optional[Burns], out: FloatArray) -> FloatArray:
    """``propagate(x0, t, n, out=out)``: the coast batch written into ``out`` (checked in C++)."""
    if burns is not None:
        raise TypeError("out: supported for a coast only (burns=None)")
    m = _model_argument(n, model)
    if not isinstance(m, float):
        raise TypeError("out: supported for the CW model only (no Schweighart-Sedwick model)")
    shape, xb, tb = _state_rows(x0, t)
    if getattr(out, "shape", None) != shape + (6,):
        raise ValueError(f"out: expected shape {shape + (6,)}, got {getattr(out, 'shape', type(out).__name__)}")
    _core.propagate_batch(xb, tb, m, out)
    return out


def propagate_covariance(P0: ArrayLike, t: ArrayLike, n: Optional[Scalar] = None, *,
                         model: object = None) -> FloatArray:
    """Covariance at time ``t``: ``P(t) = Phi(t) P0 Phi(t)^T`` (exact for linear dynamics).

    Parameters
    ----------
    P0 : array_like, shape (6, 6)
        Symmetric covariance of ``[r; v]``, km^2, km^2/s, km^2/s^2.
    t : float or array_like
        Time(s), s.
    n : float
        Mean motion, rad/s.
    model : SchweighartSedwick or ClohessyWiltshire, optional, keyword-only
        The dynamics in place of ``n`` (give one of the two).

    Returns
    -------
    ndarray
        ``(6, 6)`` for a scalar ``t``, else ``t.shape + (6, 6)``.
    """
    m = _model_argument(n, model)
    tt = _f64(t, "t")
    out = _core.propagate_covariance_batch(_f64(P0, "P0"), tt.reshape(-1), m)
    return out.reshape(tt.shape + (6, 6))
