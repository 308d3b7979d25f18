"""Input conversion shared by the cwpy modules: real float64 arrays and scalars, or a TypeError
whose message names the parameter (ValueErrors for domain rules come from the C++ core)."""

from __future__ import annotations

import math
from typing import Tuple

import numpy as np


def f64(a, name: str) -> np.ndarray:
    """C-contiguous float64 view or copy of ``a``; complex input is a TypeError, not a cast."""
    if type(a) is float:  # the scalar-call fast path
        return np.array(a)
    try:
        arr = np.asarray(a)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name}: expected a real number or array of real numbers") from exc
    if arr.dtype.kind == "c":
        raise TypeError(f"{name}: expected real numbers, got complex")
    if arr.dtype.kind not in "fiub":
        raise TypeError(f"{name}: expected a real number or array of real numbers")
    # order="C" copies only when needed and, unlike ascontiguousarray, keeps 0-d arrays 0-d
    return np.asarray(arr, dtype=np.float64, order="C")


def scalar(v, name: str) -> float:
    """A real scalar parameter (no silent float() of arrays, strings or complex numbers)."""
    if type(v) is float:  # the scalar-call fast path
        return v
    if isinstance(v, (str, bytes)):
        raise TypeError(f"{name}: expected a real number")
    a = np.asarray(v)
    if a.ndim != 0:
        raise TypeError(f"{name}: expected a scalar")
    if a.dtype.kind not in "fiub":
        raise TypeError(f"{name}: expected a real number")
    return float(a)


def vec(a, name: str, size: int) -> np.ndarray:
    """A float64 vector of exactly ``size`` entries."""
    v = f64(a, name)
    if v.shape != (size,):
        raise TypeError(f"{name}: expected an array of shape ({size},)")
    return v


def broadcast_rows(x: np.ndarray, tt: np.ndarray, tname: str, xname: str):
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



def encounter_window(tc: float, n: float) -> Tuple[float, float]:
    """Default closest-approach window (s): a quarter period either side of ``tc``, from t >= 0."""
    q = 0.5 * math.pi / n
    return max(0.0, tc - q), tc + q
