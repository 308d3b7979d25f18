"""Input conversion shared by the cwpy modules: real float64 arrays and scalars, or a TypeError
whose message names the parameter (ValueErrors for domain rules come from the C++ core).

astropy Quantities are handled here and nowhere else: converted to the package's unit of the
parameter (:data:`UNITS`: km, s, kg, kg/s, km/s, rad/s, deg or rad, ...), or rejected with a
TypeError naming the parameter when it has no single unit (a state mixes km and km/s). A unit is
never dropped."""

from __future__ import annotations

import math
from typing import Tuple

import numpy as np
import numpy.typing as npt

_F64 = npt.NDArray[np.float64]


def f64(a: object, name: str) -> _F64:
    """C-contiguous float64 view or copy of ``a``; complex input is a TypeError, not a cast."""
    if type(a) is float:  # the scalar-call fast path
        return np.array(a)
    if _has_quantity(a):
        a = _strip_unit(a, name)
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


def scalar(v: object, name: str) -> float:
    """A real scalar parameter (no silent float() of arrays, strings or complex numbers)."""
    if type(v) is float:  # the scalar-call fast path
        return v
    if isinstance(v, (str, bytes)):
        raise TypeError(f"{name}: expected a real number")
    a = _strip_unit(v, name) if _has_quantity(v) else np.asarray(v)
    if a.ndim != 0:
        raise TypeError(f"{name}: expected a scalar")
    if a.dtype.kind not in "fiub":
        raise TypeError(f"{name}: expected a real number")
    return float(a)


def vec(a: object, name: str, size: int) -> _F64:
    """A float64 vector of exactly ``size`` entries."""
    v = f64(a, name)
    if v.shape != (size,):
        raise TypeError(f"{name}: expected an array of shape ({size},)")
    return v


def broadcast_rows(x: _F64, tt: _F64, tname: str,
                   xname: str) -> Tuple[Tuple[int, ...], _F64, _F64]:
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


# ---- astropy Quantities ------------------------------------------------------------------------
# A Quantity is converted to the package's unit when the parameter's unit is known, else rejected
# with a TypeError naming the parameter: never read as a bare number (6598000 m is not 6598000 km).

_KM, _S, _KG, _KM_S = "km", "s", "kg", "km / s"
#: The unit of every parameter name that carries a single one (the names the modules pass here).
UNITS = {
    **dict.fromkeys(("a", "R", "r0", "rf", "r", "r1", "r2", "r3", "z0", "c", "hbr", "miss",
                     "required_miss", "r_max_limit", "dr", "radii", "atol_position", "G"), _KM),
    **dict.fromkeys(("t", "t0", "t1", "tc", "times", "period", "start", "duration", "start_min",
                     "end_max", "t_ca", "window", "isp"), _S),
    **dict.fromkeys(("m0", "M0", "m1", "dry_mass", "atol_mass"), _KG),
    **dict.fromkeys(("mdot", "mdot_range"), "kg / s"),
    **dict.fromkeys(("ve", "v", "vz0", "dv", "threshold", "edges", "atol_velocity"), _KM_S),
    "n": "rad / s", "mu": "km3 / s2", "g0": "km / s2", "gamma": "1 / s",
    **dict.fromkeys(("theta_deg", "phi_deg", "inc", "raan", "u0"), "deg"),
    "nu0": "rad",
    **dict.fromkeys(("e", "chi", "rtol", "coplanar_tol"), ""),
}


def hard_body_radii(hbr: object) -> Tuple[float, float]:
    """(r_vehicle, r_debris) from the combined hard-body radius or from a pair of radii (the
    message names what was given: ``hbr`` for one radius, ``radii`` for the pair)."""
    pair = np.ndim(hbr) != 0
    if pair:
        rv, rd = (float(r) for r in vec(hbr, "radii", 2))
    else:
        rv, rd = scalar(hbr, "hbr"), 0.0
    if not (math.isfinite(rv) and math.isfinite(rd) and rv >= 0.0 and rd >= 0.0):
        raise ValueError(f"{'radii' if pair else 'hbr'}: hard-body radii must be finite and >= 0 (km)")
    return rv, rd


def _is_quantity(a) -> bool:
    return hasattr(a, "unit") and hasattr(a, "to_value")


def _has_quantity(a) -> bool:
    if _is_quantity(a):
        return True
    return isinstance(a, (list, tuple)) and any(_has_quantity(v) for v in a)


def _strip_unit(a, name: str):
    """The value of a Quantity (or of a list of them) in the unit of ``name``, as a float array."""
    from astropy import units as u  # a Quantity exists, so astropy is importable
    unit = UNITS.get(name)
    if unit is None:
        got = a.unit if _is_quantity(a) else "a list of Quantities"
        raise TypeError(f"{name}: got an astropy Quantity ({got}), but this parameter has no single "
                        "unit (e.g. a state in km and km/s); pass plain floats in the package's "
                        "units (km, s, kg, km/s, rad/s)")
    try:
        q = a if _is_quantity(a) else u.Quantity(a)
        # rad/s and 1/s, deg and rad are interchangeable only through the angle equivalency
        return np.asarray(q.to_value(u.Unit(unit), equivalencies=u.dimensionless_angles()))
    except u.UnitsError as exc:
        raise TypeError(f"{name}: expected a quantity in {unit or 'dimensionless units'} "
                        f"(got {getattr(a, 'unit', a)})") from exc
