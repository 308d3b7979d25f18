"""Worst-case error bounds (binding ``wrap_uncertainty.cpp``, header ``cw/uncertainty.hpp``):
the deviation of the state at ``t`` from per-axis bounds on the initial error (homework eq. (38)).
Frame RSW; km, s, km/s, rad/s."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._checks import broadcast_copy as _broadcast_copy, f64 as _f64, scalar as _scalar
from ._deprecation import old_spellings
from .typing import FloatArray, Scalar

__all__ = ["worst_case_deviation", "worst_case_miss"]


def _bounds3(v: ArrayLike, name: str) -> FloatArray:
    a = _f64(v, name)
    return np.broadcast_to(a, (3,)) if a.ndim == 0 else a


@old_spellings(positional=("t", "n", "dr", "dv"), new_positional=3,
               new_call="worst_case_deviation(dr, dv, t, n=n)")
def worst_case_deviation(dr: ArrayLike, dv: ArrayLike, t: ArrayLike, *, n: Scalar) -> FloatArray:
    """Worst-case deviation of the full state at ``t`` from per-axis error bounds.

    ``sum_j |Phi_ij(t)| * bound_j`` over the six initial components (homework eq. (38)).

    Parameters
    ----------
    dr : float or array_like, shape (..., 3)
        Half-width of the initial position error per axis, km (>= 0); a float: the same on
        every axis.
    dv : float or array_like, shape (..., 3)
        Half-width of the initial velocity error per axis, km/s (>= 0).
    t : float or array_like, shape (...)
        Times, s; broadcast with the leading dimensions of ``dr`` and ``dv``.
    n : float
        Mean motion, rad/s; keyword-only (the old order ``(t, n, dr, dv)`` still works, with a
        DeprecationWarning: docs/conventions.md).

    Returns
    -------
    ndarray, shape (broadcast(...), 6)
        Bounds on ``|dx(t)|``, km and km/s.
    """
    r, v = _bounds3(dr, "dr"), _bounds3(dv, "dv")
    for a, name in ((r, "dr"), (v, "dv")):
        if a.shape[-1] != 3:
            raise TypeError(f"{name}: expected a float or an array of shape (..., 3)")
    tt = _f64(t, "t")
    try:
        shape = np.broadcast_shapes(r.shape[:-1], v.shape[:-1], tt.shape)
    except ValueError as exc:
        raise ValueError(f"t: shape {tt.shape} does not broadcast with dr {r.shape} and dv "
                         f"{v.shape}") from exc
    rb = _broadcast_copy(np.broadcast_to(r, shape + (3,)), "dr").reshape(-1, 3)
    vb = _broadcast_copy(np.broadcast_to(v, shape + (3,)), "dv").reshape(-1, 3)
    tb = _broadcast_copy(np.broadcast_to(tt, shape), "t").reshape(-1)
    out = _core.worst_case_deviation_batch(rb, vb, tb, _scalar(n, "n"))
    return out.reshape(shape + (6,))


@old_spellings(positional=("t", "n", "dr", "dv"), new_positional=3,
               new_call="worst_case_miss(dr, dv, t, n=n)")
def worst_case_miss(dr: ArrayLike, dv: ArrayLike, t: ArrayLike, *, n: Scalar) -> FloatArray:
    """Worst-case position miss at ``t`` (km, shape ``broadcast(...) + (3,)``); see
    :func:`worst_case_deviation`."""
    return worst_case_deviation(dr, dv, t, n=n)[..., :3]
