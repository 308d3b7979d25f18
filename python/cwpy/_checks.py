"""Input conversion shared by the cwpy modules: real float64 arrays and scalars, or a TypeError
whose message names the parameter (ValueErrors for domain rules come from the C++ core)."""

from __future__ import annotations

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
