"""Sine and cosine integrals (binding ``wrap_sici.cpp``, header ``cw/sici.hpp``), the special
functions of the linear-mass closed form."""

from __future__ import annotations

from typing import Tuple

import numpy as np

from . import _core
from ._checks import f64 as _f64

__all__ = ["sici"]


def sici(x) -> Tuple[np.ndarray, np.ndarray]:
    """Sine and cosine integrals ``Si(x)``, ``Ci(x)``, elementwise (like ``scipy.special.sici``).

    For ``x < 0``, ``ci`` is the real part ``Ci(|x|)``; ``Ci(0) = -inf``.
    """
    xx = _f64(x, "x")
    si, ci = _core.sici_batch(xx.reshape(-1))
    if xx.ndim == 0:
        return float(si[0]), float(ci[0])
    return si.reshape(xx.shape), ci.reshape(xx.shape)
