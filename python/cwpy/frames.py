"""Rotating frames (binding ``wrap_frames.cpp``, header ``cw/frames.hpp``): RSW, the
dissertation's CW1960 and CCSDS LVLH, related by constant signed permutations."""

from __future__ import annotations

from typing import Tuple

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._checks import f64 as _f64, name as _name
from .typing import FloatArray, FrameName

__all__ = ["FRAMES", "convert_frame"]

#: The frame names :func:`convert_frame` accepts.
FRAMES: Tuple[FrameName, ...] = ("rsw", "cw1960", "lvlh")


def convert_frame(x: ArrayLike, frm: FrameName, to: FrameName) -> FloatArray:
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
    c = _core.frame_rotation(_name(frm, "frm"), _name(to, "to"))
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
