"""Input conversion shared by the cwpy modules, the one layer every public argument goes through:
real float64 arrays (:func:`f64`, :func:`vec`), scalars (:func:`scalar`), integers
(:func:`integer`), enumerations (:func:`enum`, :func:`name`), pairs and 1-D sequences
(:func:`pair`, :func:`sequence`). A wrong type is a TypeError whose message names the parameter
("<param>: expected ..."); ValueErrors for domain rules come from the C++ core.

Rules applied here once for every entry point: complex numbers, strings and bytes are TypeErrors
(never cast); a numpy masked array is accepted only when nothing is masked (ValueError otherwise:
its data under the mask is not the user's value); an integer is an int, a numpy integer or an
integral float, within the bounds the parameter states.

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
    a = _unmasked(a, name)
    try:
        arr = np.asarray(a)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name}: expected a real number or array of real numbers") from exc
    if arr.dtype.kind == "c":
        raise TypeError(f"{name}: expected real numbers, got complex")
    if arr.dtype.kind not in "fiub":
        raise TypeError(f"{name}: expected a real number or array of real numbers")
    if arr.size > _COPY_BLOCK and not (arr.dtype == np.float64 and arr.flags.c_contiguous):
        return contiguous_copy(arr, name)
    # order="C" copies only when needed and, unlike ascontiguousarray, keeps 0-d arrays 0-d
    return np.asarray(arr, dtype=np.float64, order="C")


#: Elements per block of the copies below (8 MB of float64: ~5 ms, so Ctrl-C answers between two).
_COPY_BLOCK = 1 << 20


def contiguous_copy(a: np.ndarray, name: str) -> _F64:
    """A C-contiguous float64 copy of a large array (a broadcast view, a strided slice, another
    dtype), sized first against ``max_output_bytes`` (:class:`MemoryError` naming ``name`` before
    anything is allocated) and made in blocks of rows, so that Ctrl-C stops it between two blocks
    (a single numpy copy of gigabytes holds the interpreter until it ends)."""
    from . import limits  # noqa: PLC0415 (limits imports the extension; _checks must not at import)
    limits.check_output(f"{name}: a float64 copy of shape {a.shape}", a.size, 8)
    out = np.empty(a.shape, dtype=np.float64)
    if a.ndim == 0:
        out[()] = a
        return out
    rows = max(1, _COPY_BLOCK // max(1, a.size // max(1, a.shape[0])))
    for i in range(0, a.shape[0], rows):
        out[i:i + rows] = a[i:i + rows]  # a pending SIGINT raises here, between two blocks
    return out


def scalar(v: object, name: str) -> float:
    """A real scalar parameter (no silent float() of arrays, strings or complex numbers)."""
    if type(v) is float:  # the scalar-call fast path
        return v
    if isinstance(v, (str, bytes)):
        raise TypeError(f"{name}: expected a real number")
    a = _strip_unit(v, name) if _has_quantity(v) else np.asarray(_unmasked(v, name))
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


#: Largest value of an integer argument: the C++ side takes an int.
INT_MAX = 2 ** 31 - 1


def integer(v: object, name: str, minimum: int, maximum: int = INT_MAX) -> int:
    """An integer argument in [minimum, maximum]: an int, a numpy integer or an integral float
    (3.0). TypeError for bool, non-integral or non-finite values, strings and anything else;
    ValueError naming the bounds when out of them (before anything is converted to a C int)."""
    if isinstance(v, (bool, np.bool_)):
        raise TypeError(f"{name}: expected an integer (got a bool)")
    if isinstance(v, (int, np.integer)):
        k = int(v)
    elif isinstance(v, (float, np.floating)) and math.isfinite(v) and float(v).is_integer():
        k = int(v)
    else:
        raise TypeError(f"{name}: expected an integer (got {v!r})")
    if not minimum <= k <= maximum:
        raise ValueError(f"{name}: must be an integer in [{minimum}, {maximum}] (got {k})")
    return k


def name(v: object, param: str) -> str:
    """A name given as a string (a frame, a mode): TypeError for bytes or anything else."""
    if not isinstance(v, str):
        raise TypeError(f"{param}: expected a name (str), got {type(v).__name__}")
    return v


def enum(v: object, param: str, kind, parse: bool = True):
    """The member of the bound enumeration ``kind`` given as a member or by its name (str).
    TypeError for a name in bytes (never decoded); ValueError from the core for anything else that
    is not a member or a member's name (``None``, ``0``, an unknown name). ``parse=False`` checks
    the type only and returns ``v`` (for enumerations whose names the core reads per function,
    e.g. the CVODE models)."""
    if isinstance(v, (bytes, bytearray, memoryview)):
        raise TypeError(f"{param}: expected a {kind.__name__} or its name (str), "
                        f"got {type(v).__name__}")
    return kind.parse(v) if parse else v


def pair(v: object, param: str, what: str) -> Tuple[object, object]:
    """(first, second) of a pair, or (v, v) for one scalar; the entries are left to
    :func:`scalar` (they may be Quantities of their own unit). TypeError "<param>: expected
    <what>" for any other length or shape."""
    if isinstance(v, (str, bytes)):
        raise TypeError(f"{param}: expected {what}")
    if isinstance(v, (tuple, list)) or np.ndim(v) == 1:
        if len(v) != 2:  # type: ignore[arg-type]
            raise TypeError(f"{param}: expected {what} (got {len(v)} entries)")  # type: ignore[arg-type]
        return v[0], v[1]  # type: ignore[index]
    if np.ndim(v) != 0:
        raise TypeError(f"{param}: expected {what}")
    return v, v


def sequence(v: object, param: str, what: str) -> _F64:
    """A 1-D float64 array from a sequence of real numbers (a scalar is a TypeError: "<param>:
    expected a 1-D sequence of <what>")."""
    if isinstance(v, (str, bytes)) or np.ndim(v) != 1:
        raise TypeError(f"{param}: expected a 1-D sequence of {what}")
    return f64(v, param)


def _unmasked(a: object, name: str) -> object:
    """The data of a masked array without masked elements (ValueError if any is masked); lists
    are scanned for ``np.ma.masked`` entries, which numpy would otherwise read as 0."""
    if isinstance(a, np.ma.MaskedArray):
        if np.ma.getmaskarray(a).any():
            raise ValueError(f"{name}: masked values are not accepted (fill or remove them first)")
        return np.ma.getdata(a)
    if isinstance(a, (list, tuple)) and _contains_masked(a):
        raise ValueError(f"{name}: masked values are not accepted (fill or remove them first)")
    return a


def _contains_masked(a) -> bool:
    return any(v is np.ma.masked or (isinstance(v, np.ma.MaskedArray) and
                                     np.ma.getmaskarray(v).any()) or
               (isinstance(v, (list, tuple)) and _contains_masked(v)) for v in a)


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
    xb = broadcast_copy(np.broadcast_to(x, shape + (k,)), xname).reshape(-1, k)
    tb = broadcast_copy(np.broadcast_to(tt, shape), tname).reshape(-1)
    return shape, xb, tb


def broadcast_copy(view: np.ndarray, name: str) -> _F64:
    """The contiguous copy of a broadcast view: in blocks (sized, interruptible) when large."""
    if view.size > _COPY_BLOCK:
        return contiguous_copy(view, name)
    return np.ascontiguousarray(view)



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
    is_pair = np.ndim(hbr) != 0
    if is_pair:
        v, d = pair(hbr, "hbr", "a radius or a pair (r_vehicle, r_debris), km")
        rv, rd = scalar(v, "hbr"), scalar(d, "hbr")
    else:
        rv, rd = scalar(hbr, "hbr"), 0.0
    if not (math.isfinite(rv) and math.isfinite(rd) and rv >= 0.0 and rd >= 0.0):
        raise ValueError(f"{'radii' if is_pair else 'hbr'}: hard-body radii must be finite and >= 0 (km)")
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
