"""Evaluate an evasive maneuver (dissertation sec. 6.3, Fig 34): given the collision geometry and a
burn plan, the miss distance at ``t_c``, the time and distance of closest approach over any window,
the hard-body success test, the propellant used and left, and the linearization checks along the
thrusting trajectory.

Frame RSW (x radial outward, y along-track, z orbit normal); units km, s, kg, km/s, rad/s. Times
are on the axis of the initial state ``x0`` (``t = 0``), the same axis as the burns' ``start``.

Method of the extrema over a window with burns (C++ ``cw::plan_extremum``, cw/collision.hpp):
the window is split at every burn start and effective end (cut-off or burnout). On a coast
segment the extremum is exact (the core's certified scan of ``d|r|^2/dt`` plus safeguarded
Newton). On a thrust segment the closed form is sampled densely (step <= ``max_step``), every sign
change of ``r . v`` (of ``vx`` for the radial maximum) brackets a stationary point, and Brent's
method refines it on the closed form; the segment ends are candidates too.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from .schweighart_sedwick import model_argument as _model_argument
from ._deprecation import old_spellings
from ._checks import hard_body_radii, scalar as _scalar, vec as _vec
from .diagnostics import check_linearization
from .burns import (ConstantAccelerationBurn, ExponentialMassBurn, LinearMassBurn, BURN_TYPES,
                    burn_plan)
from .typing import Burn, Burns, Scalar, ThrusterArg

__all__ = ["closest_approach", "max_range", "max_radial", "segments", "Evasion", "evaluate",
           "miss_distance", "propellant"]

_KINDS = ("min_range", "max_range", "max_radial")


def _burn_list(burns: Optional[Burns]) -> List[Burn]:
    if burns is None:
        return []
    if isinstance(burns, BURN_TYPES):
        return [burns]
    items = list(burns)
    burn_plan(items)  # validates types, overlap and mass bookkeeping (raises TypeError/ValueError)
    return sorted(items, key=lambda b: b.start)


def _x0(x0) -> np.ndarray:
    return _vec(x0, "x0", 6)


def _window(t0, t1) -> Tuple[float, float]:
    a, b = _scalar(t0, "t0"), _scalar(t1, "t1")
    if not (math.isfinite(a) and math.isfinite(b)):
        raise ValueError("t0, t1: the window must be finite")
    if b < a:
        raise ValueError(f"t1: must be >= t0 (got t0 = {a}, t1 = {b})")
    return a, b


def segments(burns: Optional[Burns], t0: Scalar, t1: Scalar) -> List[Tuple[float, float, bool]]:
    """Split ``[t0, t1]`` at the burns' starts and effective ends.

    Returns
    -------
    list of (a, b, thrusting)
        Consecutive segments covering the window; ``thrusting`` is True inside a burn.
    """
    t0, t1 = _window(t0, t1)
    cuts = {t0, t1}
    arcs = []
    for b in _burn_list(burns):
        s, e = float(b.start), float(b.end)
        arcs.append((s, e))
        for c in (s, e):
            if t0 < c < t1:
                cuts.add(c)
    pts = sorted(cuts)
    if len(pts) == 1:
        pts = [t0, t1]
    out = []
    for a, b in zip(pts[:-1], pts[1:]):
        mid = 0.5 * (a + b)
        out.append((a, b, any(s <= mid < e for s, e in arcs)))
    return out


def _extremum(kind: str, x0, n, t0, t1, burns, max_step: float,
              model: object = None) -> Tuple[float, float]:
    if kind not in _KINDS:
        raise ValueError(f"kind: expected one of {_KINDS}")
    x = _x0(x0)
    n = _model_argument(n, model)  # the mean motion (float) or a SchweighartSedwick
    if not (max_step > 0.0):
        raise ValueError("max_step: must be > 0")
    plan = burn_plan(burns)  # validates types, overlap and mass bookkeeping
    t0, t1 = _window(t0, t1)
    if not len(plan):
        return _coast_extremum(kind, x, n, t0, t1)
    t, v = _core.plan_extremum(_core.PlanExtremumKind.__members__[kind], x, n, t0, t1, plan,
                               float(max_step))
    return float(t), float(v)


def _coast_extremum(kind: str, x: np.ndarray, n, t0: float, t1: float) -> Tuple[float, float]:
    if kind == "max_radial":
        t, v = _core.max_radial(x, n, t0, t1)
    else:
        t, v = _core.range_extremum(x, n, t0, t1, kind == "max_range")
    return float(t), float(v)


@old_spellings(positional=("x0", "n", "t0", "t1", "burns", "max_step"), new_positional=3,
               new_call="closest_approach(x0, t0, t1, n=n, burns=burns)")
def closest_approach(x0: ArrayLike, t0: Scalar, t1: Scalar, *, n: Optional[Scalar] = None,
                     burns: Optional[Burns] = None, max_step: Scalar = 1.0,
                     model: object = None) -> Tuple[float, float]:
    """Closest approach ``min |r(t)|`` over ``[t0, t1]``, with or without burns.

    Parameters
    ----------
    x0 : array_like, shape (6,)
        Relative state at ``t = 0`` (RSW), km and km/s.
    t0, t1 : float
        Window, s, ``t0 <= t1``, on the axis of ``x0`` (and of the burns' ``start``).
    n : float
        Mean motion, rad/s; keyword-only (the old order ``(x0, n, t0, t1, ...)`` still works,
        with a DeprecationWarning: docs/conventions.md).
    burns : burn or sequence of burns, optional
        Thrust arcs as for :func:`cwpy.propagate`. The window is split at their starts and
        effective ends; coast segments are solved exactly, thrust segments by dense sampling
        (step <= ``max_step``) and Brent refinement of ``r . v = 0`` on the closed form.
    max_step : float, optional
        Largest sampling step on thrust segments, s (at least 64 samples per segment).
    model : SchweighartSedwick or ClohessyWiltshire, optional
        The dynamics in place of ``n`` (give one of the two); under Schweighart-Sedwick the coast
        segments take the same certified scan on the two-frequency SS arc (docs/j2.md).

    Returns
    -------
    (t, distance) : tuple of float
        Time of closest approach (s) and the distance there (km).
    """
    return _extremum("min_range", x0, n, t0, t1, burns, max_step, model)


@old_spellings(positional=("x0", "n", "t0", "t1", "burns", "max_step"), new_positional=3,
               new_call="max_range(x0, t0, t1, n=n, burns=burns)")
def max_range(x0: ArrayLike, t0: Scalar, t1: Scalar, *, n: Optional[Scalar] = None,
              burns: Optional[Burns] = None, max_step: Scalar = 1.0,
              model: object = None) -> Tuple[float, float]:
    """Maximum ``|r(t)|`` over ``[t0, t1]`` with burns: ``(t, r_max)`` in s and km (``model=`` as
    :func:`closest_approach`)."""
    return _extremum("max_range", x0, n, t0, t1, burns, max_step, model)


@old_spellings(positional=("x0", "n", "t0", "t1", "burns", "max_step"), new_positional=3,
               new_call="max_radial(x0, t0, t1, n=n, burns=burns)")
def max_radial(x0: ArrayLike, t0: Scalar, t1: Scalar, *, n: Optional[Scalar] = None,
               burns: Optional[Burns] = None, max_step: Scalar = 1.0,
               model: object = None) -> Tuple[float, float]:
    """Maximum of the radial coordinate (RSW x; the dissertation's y) over ``[t0, t1]`` with
    burns: ``(t, y_max)`` in s and km (``model=`` as :func:`closest_approach`)."""
    return _extremum("max_radial", x0, n, t0, t1, burns, max_step, model)


@old_spellings(positional=("x0", "n", "t", "burns"), new_positional=2,
               new_call="miss_distance(x0, t, n=n, burns=burns)")
def miss_distance(x0: ArrayLike, t: Scalar, *, n: Optional[Scalar] = None,
                  burns: Optional[Burns] = None, model: object = None) -> float:
    """``|r(t)|`` (km) at time ``t`` (s) with the burn plan (the dissertation's r(t_c));
    ``model=`` in place of ``n`` as :func:`cwpy.propagate`."""
    from .stm import propagate
    return float(np.linalg.norm(propagate(_x0(x0), float(t), n, burns=burns, model=model)[:3]))


def _initial_mass(b) -> Optional[float]:
    if isinstance(b, LinearMassBurn):
        return b.m0
    if isinstance(b, ExponentialMassBurn) and b.m0:
        return b.m0 * (b.chi + 1.0)
    return None


def _dry_mass(b) -> Optional[float]:
    if isinstance(b, LinearMassBurn):
        return b.dry_mass if b.dry_mass else None
    if isinstance(b, ExponentialMassBurn) and b.m0:
        return b.m0 * b.chi
    return None


def propellant(burns: Optional[Burns], t: Scalar,
               on: ThrusterArg = "chief") -> Tuple[Optional[float], Optional[float],
                                                              Optional[float]]:
    """Propellant of one vehicle under a burn plan at time ``t``.

    Returns
    -------
    (used, left, mass) : tuple of float or None
        Propellant burnt since the start of its first mass-flow burn and propellant still aboard
        (kg; ``left`` is None without a dry mass), and the vehicle's mass at ``t`` (kg). All None
        when the vehicle has no mass-flow burn (constant-acceleration burns carry no mass).
    """
    items = [b for b in _burn_list(burns) if b.on == on and not isinstance(b, ConstantAccelerationBurn)]
    if not items or _initial_mass(items[0]) is None:
        return None, None, None
    mass = float(np.asarray(_vehicle_mass(items, t, on)))
    m0 = _initial_mass(items[0])
    dry = _dry_mass(items[-1])
    return m0 - mass, (None if dry is None else mass - dry), mass


def _vehicle_mass(items, t, on):
    from .burns import vehicle_mass
    return vehicle_mass(items, t, on)


@dataclass(frozen=True)
class Evasion:
    """The evaluation of one maneuver (:func:`evaluate`). Distances km, times s, masses kg.

    Attributes
    ----------
    tc : float
        Predicted collision time (the coast arc reaches the origin there).
    miss_tc : float
        ``|r(t_c)|`` with the burn plan (the dissertation's r(t_c)).
    miss_tc_coast : float
        ``|r(t_c)|`` without thrust (0 for a true collision geometry).
    t0, t1 : float
        Window of the closest-approach search.
    t_closest, d_closest : float
        Time and distance of closest approach over the window, with the burns.
    t_closest_coast, d_closest_coast : float
        The same without thrust.
    radii : (float, float)
        Hard-body radii of the vehicle and the debris (Fig 34).
    margin : float
        ``d_closest - sum(radii)``: the clearance between the two surfaces.
    success : bool
        ``margin > 0``.
    propellant_used, propellant_left, mass_end : float or None
        The thrusting vehicle's propellant burnt and left and its mass at ``t1``.
    r_max, t_r_max : float
        Maximum range with the burns over the check window (default ``[0, tc]``) and its time.
    range_ratio : float
        Linearization check (110), ``(r_max / R)^2``.
    y_max, t_y_max : float
        Maximum radial coordinate over the check window (and its time).
    radial_ratio : float
        Expansion check of Tables 3-4, ``2 y_max / R``.
    R : float
        Chief orbit radius used by the checks.
    """

    tc: float
    miss_tc: float
    miss_tc_coast: float
    t0: float
    t1: float
    t_closest: float
    d_closest: float
    t_closest_coast: float
    d_closest_coast: float
    radii: Tuple[float, float]
    margin: float
    success: bool
    propellant_used: Optional[float]
    propellant_left: Optional[float]
    mass_end: Optional[float]
    r_max: float
    t_r_max: float
    range_ratio: float
    y_max: float
    t_y_max: float
    radial_ratio: float
    R: float

    def to_dict(self) -> Dict[str, Any]:
        """Plain-Python dictionary (JSON-serialisable)."""
        d = asdict(self)
        d["radii"] = list(self.radii)
        return d


@old_spellings(positional=("x0", "n", "burns", "tc", "R", "window"), new_positional=2,
               renamed={"R": "a", "radii": "hbr"}, new_call="evaluate(x0, tc, n=n, burns=burns, a=a)")
def evaluate(x0: ArrayLike, tc: Scalar, *, n: Scalar, burns: Optional[Burns], a: Scalar,
             window: Optional[Sequence[float]] = None, hbr: Union[Scalar, Sequence[float]] = 0.0,
             on: ThrusterArg = "chief", max_step: Scalar = 1.0,
             check_window: Optional[Sequence[float]] = None) -> Evasion:
    """Evaluate an evasive maneuver.

    Parameters
    ----------
    x0 : array_like, shape (6,)
        Debris relative to the vehicle at ``t = 0`` (RSW), km and km/s (usually a collision
        geometry: the coast arc reaches the origin at ``tc``).
    tc : float
        Predicted collision time, s.
    n : float
        Mean motion of the vehicle's circular orbit, rad/s (keyword-only, as the rest; the old
        order ``(x0, n, burns, tc, R)`` still works, with a DeprecationWarning).
    burns : burn or sequence of burns
        The maneuver (may be empty: no maneuver).
    a : float
        Orbit radius of the vehicle, km (linearization checks); formerly ``R``.
    window : (t0, t1), optional
        Closest-approach window, s (default ``[0, tc]``).
    hbr : float or (float, float), optional
        Combined hard-body radius, km (>= 0), or the pair ``(r_vehicle, r_debris)`` (formerly
        ``radii=``; kept in :attr:`Evasion.radii`); success when the closest approach exceeds
        their sum.
    on : {"chief", "deputy"}, optional
        Whose propellant is reported.
    max_step : float, optional
        Sampling step on thrust segments, s.
    check_window : (t0, t1), optional
        Interval of the linearization checks r_max, y_max (default ``[0, tc]``, the
        dissertation's).

    Returns
    -------
    Evasion

    Warns
    -----
    LinearizationWarning
        When ``(r_max/R)^2 > 1e-4`` or ``2 y_max/R > 2e-2`` over the check window
        (:mod:`cwpy.diagnostics`: the linear model may then be off by more than 15 % of r_max).
    """
    x = _x0(x0)
    n, tc, a = _scalar(n, "n"), _scalar(tc, "tc"), _scalar(a, "a")
    if not (math.isfinite(tc) and tc > 0.0):
        raise ValueError("tc: must be finite and > 0")
    if not (a > 0.0):
        raise ValueError("a: must be > 0")
    t0, t1 = _window(*(window if window is not None else (0.0, tc)))
    rv, rd = hard_body_radii(hbr)
    items = _burn_list(burns)
    tca, dca = closest_approach(x, t0, t1, n=n, burns=items, max_step=max_step)
    tcc, dcc = closest_approach(x, t0, t1, n=n)
    c0, c1 = _window(*(check_window if check_window is not None else (0.0, tc)))
    trm, rm = max_range(x, c0, c1, n=n, burns=items, max_step=max_step)
    tym, ym = max_radial(x, c0, c1, n=n, burns=items, max_step=max_step)
    used, left, mass = propellant(items, t1, on)
    margin = dca - (rv + rd)
    check_linearization(rm, ym, a, f"trajectory over [{c0:g}, {c1:g}] s"
                        + (" with the burns" if items else " (coast)"))
    return Evasion(tc=tc, miss_tc=miss_distance(x, tc, n=n, burns=items),
                   miss_tc_coast=miss_distance(x, tc, n=n), t0=t0, t1=t1, t_closest=tca,
                   d_closest=dca, t_closest_coast=tcc, d_closest_coast=dcc, radii=(rv, rd),
                   margin=margin, success=bool(margin > 0.0), propellant_used=used,
                   propellant_left=left, mass_end=mass, r_max=rm, t_r_max=trm,
                   range_ratio=(rm / a) ** 2, y_max=ym, t_y_max=tym,
                   radial_ratio=2.0 * ym / a, R=a)
