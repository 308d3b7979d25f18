"""Maneuver design beyond the dissertation (binding ``wrap_maneuver.cpp``, header
``cw/maneuver.hpp``): the thrust direction that maximizes the miss at ``t_c`` (free, single
axis, or the dissertation's equal components), the direction that maximizes the minimum distance
over a window, and the minimum-propellant burn-then-coast maneuver that reaches a required miss
distance, with the Pareto front of propellant against required miss.

Frame RSW (x radial outward, y along-track, z orbit normal); units km, s, kg, km/s, rad/s. Times
are on the axis of the initial state ``x0`` (``t = 0``). The burn is one linear-mass arc
(:class:`cwpy.LinearMassBurn`) of the vehicle (``on="chief"``: the relative state is pushed along
``+ve``). See docs/maneuver-design.md for the method and the derivatives.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any, Dict, List, Literal, Mapping, Optional, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._checks import (encounter_window, enum as _enum, f64 as _f64, hard_body_radii as _radii,
                      integer as _integer, pair as _pair, scalar as _num, sequence as _sequence,
                      vec as _vec)
from ._deprecation import old_spellings
from .burns import LinearMassBurn
from .collision_probability import collision_probability
from .evasion import closest_approach
from .schweighart_sedwick import (core_model as _core_model, mean_motion_of as _mean_motion_of,
                                  model_argument as _model_argument,
                                  model_keywords as _model_keywords)
from .stm import propagate, propagate_covariance
from .typing import (Burns, DirectionArg, DirectionName, FloatArray, MissMetricArg, MissMetricName,
                     Scalar, ThrusterArg, ThrusterName, Vector)

__all__ = ["DirectionMode", "MissMetric", "DIRECTIONS", "METRICS", "Design", "burn_response", "min_propellant_burn",
           "equal_components_direction", "evaluate_burn", "max_min_direction", "optimal_direction",
           "pareto_front", "ParetoFront"]

#: How the thrust direction is chosen (``cw::DirectionMode``); also given by name.
DirectionMode = _Mode = _core.DirectionMode
#: What the miss requirement constrains (``cw::MissMetric``); also given by name.
MissMetric = _core.MissMetric

#: Direction choices by name: each mode of the core (``DirectionMode``) but the fixed one, which
#: is chosen by giving the vector itself, and "equal", the fixed mode with the dissertation's
#: equal components.
DIRECTIONS: Dict[str, "_core.DirectionMode"] = {
    **{m.label: m for m in _Mode.__members__.values() if m != _Mode.FIXED}, "equal": _Mode.FIXED}


#: What the requirement constrains (by name, or as a ``MissMetric``): ``"closest-approach"`` (the
#: default) the closest approach ``min |r(t)|`` over the window with the burn, certified in C++
#: (the encounter-plane design is verified and tightened until it holds); ``"tc"`` the distance
#: ``|r(t_c)|`` (the dissertation's r(t_c), for reproducing it: a burn along the relative velocity
#: satisfies it without moving the closest approach); ``"encounter-plane"`` its part orthogonal to
#: the coast relative velocity at ``t_c``, the closest approach of a rectilinear encounter.
METRICS: Dict[str, "_core.MissMetric"] = {m.label: m for m in _core.MissMetric.__members__.values()}

#: The library's default metric: the safe one.
DEFAULT_METRIC: MissMetricName = "closest-approach"


#: How a design's direction was chosen: a :data:`DIRECTIONS` name, or "fixed" for a given vector.
_DirectionChoice = Union[DirectionName, Literal["fixed"]]


def _metric(metric) -> str:
    """The name of a miss metric given by name or as a ``MissMetric`` (ValueError otherwise)."""
    return _enum(metric, "metric", _core.MissMetric).label


def equal_components_direction() -> FloatArray:
    """The dissertation's direction (equal CW1960 components, sec. 6.3) in RSW: (1, -1, 1)/sqrt 3."""
    return _core.equal_components_direction()


def _mode(direction) -> Tuple["_core.DirectionMode", np.ndarray, str]:
    """(core mode, fixed direction, name) for a direction name, a mode or a vector."""
    if isinstance(direction, (str, _Mode)):
        if isinstance(direction, _Mode) and direction != _Mode.FIXED:
            return direction, np.zeros(3), direction.label
        if not (isinstance(direction, str) and direction in DIRECTIONS):
            raise ValueError(f"direction: expected one of {', '.join(DIRECTIONS)} or a 3-vector "
                             f"(got {direction!r})")
        fixed = equal_components_direction() if direction == "equal" else np.zeros(3)
        return DIRECTIONS[direction], fixed, direction
    u = _vec(direction, "direction", 3)
    if not (np.all(np.isfinite(u)) and np.linalg.norm(u) > 0.0):
        raise ValueError("direction: a fixed direction must be finite and non-zero")
    return _Mode.FIXED, u / np.linalg.norm(u), "fixed"


def _thruster(on: ThrusterArg) -> "_core.Thruster":
    return _enum(on, "on", _core.Thruster)


def _dynamics(n: Optional[Scalar], model: object):
    """The resolved model of the n / model pair (schweighart_sedwick.model_argument), with n
    converted as every other number here (Quantities in rad/s)."""
    return _model_argument(None if n is None else _num(n, "n"), model)


def _x0(x0: ArrayLike) -> FloatArray:
    return _vec(x0, "x0", 6).copy()


@old_spellings(positional=("n", "tc", "start", "duration", "m0", "mdot", "on"), new_positional=1,
               new_call="burn_response(tc, n=n, start=..., duration=..., m0=..., mdot=...)")
def burn_response(tc: Scalar, *, n: Optional[Scalar] = None, start: Scalar, duration: Scalar,
                  m0: Scalar, mdot: Scalar, on: ThrusterArg = "chief", model: object = None
                  ) -> Tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Response of the state at ``tc`` to the exhaust-velocity vector, and its derivatives.

    ``x(tc) = Phi(tc) x0 + M ve`` for one linear-mass burn over ``[start, start + duration]``
    (times s, ``n`` rad/s, ``m0`` kg, ``mdot`` kg/s; everything after ``tc`` keyword-only, the
    old order ``(n, tc, start, duration, m0, mdot)`` still works with a DeprecationWarning).
    ``model=`` (a :class:`cwpy.SchweighartSedwick`, in place of ``n``): the same under the
    Schweighart-Sedwick J2 model (Phi, A and the thrust kernels of the SS system, docs/j2.md).

    Returns
    -------
    (M, dM_dstart, dM_dduration, dM_dmdot) : tuple of ndarray, each (6, 3)
        Position rows in km per km/s, velocity rows dimensionless; derivatives per s, s, kg/s.
    """
    return _core.burn_response(_dynamics(n, model), _num(tc, "tc"), _num(start, "start"),
                               _num(duration, "duration"), _num(m0, "m0"), _num(mdot, "mdot"),
                               _thruster(on))


def optimal_direction(c: ArrayLike, G: ArrayLike,
                      direction: Union[DirectionArg, Vector] = "free") -> Tuple[FloatArray, float]:
    """The unit direction ``u`` maximizing ``|c + G u|`` (km) and that maximum.

    Parameters
    ----------
    c : array_like, shape (3,)
        Coast miss vector at ``t_c``, km (0 on an exact collision trajectory).
    G : array_like, shape (3, 3)
        ``|ve|`` times the position rows of :func:`burn_response`'s ``M``, km.
    direction : str or array_like
        One of :data:`DIRECTIONS` (single axes take the better sign) or a fixed vector.
    """
    mode, fixed, _ = _mode(direction)
    g = _f64(G, "G")
    return _core.best_direction(_vec(c, "c", 3), g, mode, fixed)


@dataclass(frozen=True)
class Design:
    """A designed (or evaluated) burn-then-coast maneuver. Distances km, times s, masses kg.

    Attributes
    ----------
    required_miss : float or None
        The miss asked for (km), hard-body radii included; None for an evaluated burn.
    radii : (float, float)
        Hard-body radii of the vehicle and the debris (km), included in ``required_miss``.
    direction : str
        How the direction was chosen (a :data:`DIRECTIONS` name, or "fixed").
    start, duration, end, mdot, propellant : float
        The burn; ``propellant = mdot duration``.
    u : list of float
        Unit exhaust direction (RSW).
    ve : list of float
        Exhaust-velocity vector ``|ve| u`` (km/s).
    miss_tc : float
        ``|r(t_c)|`` with the burn.
    metric, miss_metric, coast_miss_metric : str, float, float
        The miss the requirement constrains (:data:`METRICS`) and its value with and without
        the burn (``miss_metric = miss_tc`` for ``"tc"``; the certified closest approach over
        ``window`` for ``"closest-approach"``).
    dmiss_dstart, dmiss_dduration, dmiss_dmdot : float
        Gradient of ``miss_metric`` (km/s, km/s, km per kg/s).
    depletes : bool
        The burn ends at the dry mass.
    window : (float, float)
        Closest-approach window.
    t_closest, d_closest : float
        Closest approach over the window with the burn.
    thrust_N, delta_v : float
        Thrust (N) and Tsiolkovsky delta v (km/s) of the burn.
    m0, dry_mass, on : float, float, str
        The vehicle's mass before the burn, its dry mass, and who thrusts.
    pc_before, pc_after : float or None
        Short-encounter collision probability (Foster, :func:`cwpy.collision_probability`) at
        the closest approach over ``window`` without / with the maneuver, from the covariance
        of ``x0`` propagated with the STM, and the combined hard-body radius ``sum(radii)``;
        None when no ``P0`` was given.
    """

    required_miss: Optional[float]
    radii: Tuple[float, float]
    direction: _DirectionChoice
    start: float
    duration: float
    end: float
    mdot: float
    propellant: float
    u: List[float]
    ve: List[float]
    miss_tc: float
    metric: MissMetricName
    miss_metric: float
    coast_miss_metric: float
    dmiss_dstart: float
    dmiss_dduration: float
    dmiss_dmdot: float
    depletes: bool
    window: Tuple[float, float]
    t_closest: float
    d_closest: float
    thrust_N: float
    delta_v: float
    m0: float
    dry_mass: float
    on: ThrusterName
    pc_before: Optional[float] = None
    pc_after: Optional[float] = None

    def burn(self) -> Optional[LinearMassBurn]:
        """The designed burn as a :class:`cwpy.LinearMassBurn` (None when no burn is needed)."""
        if not self.duration > 0.0:
            return None
        return LinearMassBurn(m0=self.m0, mdot=self.mdot, ve=np.array(self.ve), on=self.on,
                              start=self.start, duration=self.duration, dry_mass=self.dry_mass)

    def to_dict(self) -> Dict[str, Any]:
        """Plain-Python dictionary (JSON-serialisable)."""
        d = asdict(self)
        d["radii"] = list(self.radii)
        d["window"] = list(self.window)
        return d


def _pc_with_burns(x0: FloatArray, P0: FloatArray, tc: float, n, hbr: float,
                   burns: Burns) -> float:
    """Short-encounter Pc at the closest approach ``tc`` of the trajectory flown with
    ``burns``: the burns are deterministic, so the covariance evolves with the STM alone,
    P(t) = Phi(t) P0 Phi(t)^T (exact for the linear dynamics). ``n``: a resolved model."""
    x = propagate(x0, tc, burns=burns, **_model_keywords(n))
    P = propagate_covariance(P0, tc, **_model_keywords(n))
    return float(collision_probability(x[:3], x[3:], P[:3, :3], hbr))


def _finish(raw: Mapping[str, Any], x0: FloatArray, n, tc: float, m0: float,
            dry_mass: float, ve: float, on: ThrusterArg, required: Optional[float],
            radii: Tuple[float, float], name: _DirectionChoice, window: Optional[Vector],
            P0: Optional[ArrayLike], metric: MissMetricArg) -> Design:
    u = np.asarray(raw["u"], dtype=np.float64)
    vev = float(ve) * u
    w = encounter_window(tc, _mean_motion_of(n)) if window is None else _window_arg(window)
    burns = []
    if raw["duration"] > 0.0:
        burns = [LinearMassBurn(m0=m0, mdot=raw["mdot"], ve=vev, on=on, start=raw["start"],
                                duration=raw["duration"], dry_mass=dry_mass)]
    t_ca, d_ca = closest_approach(x0, w[0], w[1], burns=burns, **_model_keywords(n))
    end = raw["start"] + raw["duration"]
    prop = raw["propellant"]
    dv = float(ve) * math.log(m0 / (m0 - prop)) if prop > 0.0 else 0.0
    hbr = float(sum(radii))
    pc_before = pc_after = None
    if P0 is not None:
        P0 = _covariance(P0)
        if not hbr > 0.0:
            raise ValueError("hbr: the Pc with P0 needs a hard-body radius > 0 (km)")
        t_cc, _ = closest_approach(x0, w[0], w[1], **_model_keywords(n))
        pc_before = _pc_with_burns(x0, P0, t_cc, n, hbr, [])
        pc_after = _pc_with_burns(x0, P0, t_ca, n, hbr, burns) if burns else pc_before
    return Design(required_miss=required, radii=(float(radii[0]), float(radii[1])), direction=name,
                  start=raw["start"], duration=raw["duration"], end=end, mdot=raw["mdot"],
                  propellant=prop, u=u.tolist(), ve=vev.tolist(), miss_tc=raw["miss_tc"],
                  metric=_metric(metric), miss_metric=raw["miss"], coast_miss_metric=raw["coast_miss"],
                  dmiss_dstart=raw["dmiss_dstart"],
                  dmiss_dduration=raw["dmiss_dduration"], dmiss_dmdot=raw["dmiss_dmdot"],
                  depletes=bool(raw["depletes"]), window=w, t_closest=t_ca, d_closest=d_ca,
                  thrust_N=raw["mdot"] * float(ve) * 1e3 if raw["duration"] > 0.0 else 0.0,
                  delta_v=dv, m0=float(m0), dry_mass=float(dry_mass), on=_core.Thruster.parse(on).label, pc_before=pc_before,
                  pc_after=pc_after)


def _covariance(P0: ArrayLike) -> FloatArray:
    P = _f64(P0, "P0")
    if P.shape != (6, 6):
        raise ValueError("P0, the covariance: must have shape (6, 6) (the covariance of x0)")
    if not np.all(np.isfinite(P)):
        raise ValueError("P0, the covariance: must be finite")
    return P


def _flow_range(mdot_range: Union[Scalar, Vector]) -> Tuple[object, object]:
    """(mdot_min, mdot_max) from one flow or a pair (entries may be Quantities of their own unit)."""
    return _pair(mdot_range, "mdot_range", "a mass flow or a pair (mdot_min, mdot_max), kg/s")


def _window_arg(window: Optional[Vector]) -> Tuple[float, float]:
    """(start, end) of the closest-approach window for the core; NaN: its default tc -+ T/4."""
    if window is None:
        return math.nan, math.nan
    w = _vec(window, "window", 2)
    return float(w[0]), float(w[1])


#: The old positional order of :func:`min_propellant_burn` (before cwpy 0.2).
_MIN_PROPELLANT_OLD = ("x0", "n", "tc", "m0", "dry_mass", "ve", "mdot_range", "required_miss",
                       "radii", "direction", "on", "start_min", "end_max", "window", "covariance",
                       "start_samples", "mdot_samples", "duration_samples", "metric")


@old_spellings(positional=_MIN_PROPELLANT_OLD, new_positional=2,
               renamed={"radii": "hbr", "covariance": "P0"},
               new_call="min_propellant_burn(x0, tc, n=n, m0=..., dry_mass=..., ve=..., "
                        "mdot_range=..., required_miss=...)")
def min_propellant_burn(x0: ArrayLike, tc: Scalar, *, n: Optional[Scalar] = None, m0: Scalar,
                        dry_mass: Scalar,
                        ve: Scalar, mdot_range: Union[Scalar, Vector], required_miss: Scalar,
                        hbr: Union[Scalar, Vector] = 0.0,
                        direction: Union[DirectionArg, Vector] = "free",
                        on: ThrusterArg = "chief", start_min: Scalar = 0.0,
                        end_max: Optional[Scalar] = None, window: Optional[Vector] = None,
                        P0: Optional[ArrayLike] = None, start_samples: int = 48,
                        mdot_samples: int = 7, duration_samples: int = 24,
                        metric: MissMetricArg = DEFAULT_METRIC, model: object = None) -> Design:
    """Minimum-propellant burn (then coast) that makes the miss at least
    ``required_miss + hbr``: by default the closest approach over ``window`` (certified),
    or with ``metric="tc"`` the dissertation's ``|r(tc)|``.

    Everything after ``tc`` is keyword-only; the old order ``(x0, n, tc, m0, ...)`` and the old
    keywords ``radii=``, ``covariance=`` still work, with a DeprecationWarning
    (docs/conventions.md).

    Parameters
    ----------
    x0 : array_like, shape (6,)
        Debris relative to the vehicle at ``t = 0`` (RSW), km and km/s (usually a collision
        geometry: the coast reaches the origin at ``tc``).
    tc : float
        Time of the (predicted) collision, where the miss is measured, s.
    n : float
        Mean motion, rad/s.
    m0, dry_mass : float
        Vehicle mass before the burn and without propellant, kg (``0 < dry_mass < m0``).
    ve : float
        Exhaust speed, km/s.
    mdot_range : float or (float, float)
        Admissible mass flows, kg/s (one value: fixed flow).
    required_miss : float
        Required distance between the centres without the radii, km (>= 0): the closest
        approach over ``window`` (default metric), or the distance at ``tc``.
    hbr : float or (float, float), optional
        Combined hard-body radius, km, added to the requirement (Fig 34); a pair
        ``(r_vehicle, r_debris)`` is summed (and kept in :attr:`Design.radii`).
    direction : str or array_like, optional
        "free" (default), "radial", "along-track", "normal", "best-axis", "equal" (the
        dissertation's equal components) or a fixed vector.
    on : {"chief", "deputy"}
        Who thrusts.
    start_min, end_max : float, optional
        Earliest burn start and latest burn end, s (default ``0`` and ``tc``).
    window : (t0, t1), optional
        Closest-approach window, s (default ``tc -+`` a quarter period, from ``t >= 0``): the
        requirement's window for the default metric, and the reported closest approach's.
    P0 : array_like (6, 6), optional
        Covariance of ``x0`` (km^2, km^2/s, km^2/s^2; symmetric positive semi-definite): with
        it, ``pc_before``/``pc_after`` are computed (see :class:`Design`).
    start_samples, mdot_samples, duration_samples : int, optional
        Grid sizes of the search (>= 2).
    metric : {"closest-approach", "tc", "encounter-plane"}, optional
        The miss the requirement constrains (:data:`METRICS`). The default, the closest
        approach, is the safe one; ``"tc"`` reproduces the dissertation (e.g. a normal-axis
        burn for ``|r(tc)| = 1 km`` at 220 km, t_c = 2667 s, passes 0.38 m from the vehicle).
    model : SchweighartSedwick or ClohessyWiltshire, optional
        The dynamics in place of ``n`` (give one of the two; docs/j2.md): with a
        :class:`cwpy.SchweighartSedwick` the burn response, the coast and the certified closest
        approach are the J2 ones (the default window still spans a quarter of ``2 pi / n``).

    Returns
    -------
    Design

    Raises
    ------
    ValueError
        Bad input (the message names the parameter), or "required: ... unreachable" when no
        admissible burn reaches the requirement.
    """
    x = _x0(x0)
    dyn = _dynamics(n, model)
    tc, m0, dry, ve = (_num(v, k) for v, k in ((tc, "tc"), (m0, "m0"),
                                               (dry_mass, "dry_mass"), (ve, "ve")))
    lo, hi = _flow_range(mdot_range)
    lo, hi = _num(lo, "mdot_range"), _num(hi, "mdot_range")
    rv, rd = _radii(hbr)
    req = _num(required_miss, "required_miss")
    if not (math.isfinite(req) and req >= 0.0):
        raise ValueError("required_miss: must be finite and >= 0 (km)")
    mode, fixed, name = _mode(direction)
    raw = _core.design_min_propellant(x, _mean_motion_of(dyn), tc, m0, dry, lo, hi, ve, _thruster(on),
                                      req + rv + rd, mode,
                                      fixed, _num(start_min, "start_min"),
                                      math.nan if end_max is None else _num(end_max, "end_max"),
                                      _integer(start_samples, "start_samples", 2),
                                      _integer(mdot_samples, "mdot_samples", 2),
                                      _integer(duration_samples, "duration_samples", 2),
                                      _metric(metric), *_window_arg(window),
                                      model=_core_model(dyn))
    return _finish(raw, x, dyn, tc, m0, dry, ve, on, req + rv + rd, (rv, rd), name, window,
                   P0, metric)


@old_spellings(positional=("x0", "n", "tc", "m0", "dry_mass", "ve", "start", "duration", "mdot",
                           "direction", "on", "window", "covariance", "metric"),
               new_positional=2, renamed={"covariance": "P0"},
               new_call="evaluate_burn(x0, tc, n=n, m0=..., dry_mass=..., ve=..., start=..., "
                        "duration=..., mdot=...)")
def evaluate_burn(x0: ArrayLike, tc: Scalar, *, n: Optional[Scalar] = None, m0: Scalar,
                  dry_mass: Scalar,
                  ve: Scalar, start: Scalar, duration: Scalar, mdot: Scalar,
                  direction: Union[DirectionArg, Vector] = "free", on: ThrusterArg = "chief",
                  window: Optional[Vector] = None, P0: Optional[ArrayLike] = None,
                  metric: MissMetricArg = DEFAULT_METRIC,
                  hbr: Union[Scalar, Vector] = 0.0, model: object = None) -> Design:
    """Miss of a given burn, the direction chosen by ``direction`` (e.g. the dissertation's
    always-on burn: ``start=0, duration=tc, direction="equal"``): by default the certified
    closest approach over ``window``, with ``metric="tc"`` the distance at ``tc``. Arguments as
    :func:`min_propellant_burn` (everything after ``tc`` keyword-only); ``hbr`` (km, a radius or
    the pair) is the hard-body radius of ``pc_before``/``pc_after``, needed (> 0) with ``P0``;
    ``model=`` in place of ``n`` as :func:`min_propellant_burn`."""
    x = _x0(x0)
    dyn = _dynamics(n, model)
    radii = _radii(hbr)
    mode, fixed, name = _mode(direction)
    raw = _core.evaluate_burn(x, _mean_motion_of(dyn), _num(tc, "tc"), _num(m0, "m0"),
                              _num(dry_mass, "dry_mass"), _num(ve, "ve"), _thruster(on),
                              _num(start, "start"),
                              _num(duration, "duration"), _num(mdot, "mdot"), mode, fixed,
                              _metric(metric), *_window_arg(window), model=_core_model(dyn))
    return _finish(raw, x, dyn, _num(tc, "tc"), _num(m0, "m0"), _num(dry_mass, "dry_mass"),
                   _num(ve, "ve"), on, None,
                   radii, name, window, P0, metric)


@old_spellings(positional=("x0", "n", "m0", "dry_mass", "ve", "start", "duration", "mdot",
                           "window", "on", "starts"),
               new_positional=2, new_call="max_min_direction(x0, window, n=n, m0=..., ...)")
def max_min_direction(x0: ArrayLike, window: Vector, *, n: Optional[Scalar] = None, m0: Scalar,
                      dry_mass: Scalar, ve: Scalar, start: Scalar, duration: Scalar, mdot: Scalar,
                      on: ThrusterArg = "chief", starts: int = 256,
                      model: object = None) -> Tuple[FloatArray, float, float]:
    """The direction maximizing ``min |r(t)|`` over ``window = (t_a, t_b)`` after the burn
    (``start + duration <= t_a``); everything after ``window`` keyword-only (the old order
    ``(x0, n, m0, ..., window)`` still works, with a DeprecationWarning); ``model=`` in place of
    ``n`` as :func:`min_propellant_burn`.

    Returns
    -------
    (u, distance, t) : unit direction (RSW), the max-min distance (km), where it is reached (s).
    """
    t_a, t_b = _window_arg(window)
    dyn = _dynamics(n, model)
    return _core.max_min_direction(_x0(x0), _mean_motion_of(dyn), _num(m0, "m0"),
                                   _num(dry_mass, "dry_mass"), _num(ve, "ve"), _thruster(on),
                                   _num(start, "start"), _num(duration, "duration"),
                                   _num(mdot, "mdot"), t_a, t_b, _integer(starts, "starts", 1),
                                   model=_core_model(dyn))


@dataclass(frozen=True)
class ParetoFront:
    """Least propellant against required miss (:func:`pareto_front`).

    A required miss that no admissible burn reaches (``feasible`` False) carries the whole
    propellant budget ``m0 - dry_mass``: every burn within the budget falls short, so the budget
    is a lower bound of what the miss would need, and the front stays finite and non-decreasing.
    (Before issue 13 these rows were NaN.)

    Attributes
    ----------
    misses : ndarray
        The required misses, km (as given: radii included by the caller).
    propellant : ndarray
        Least propellant reaching each miss, kg; ``m0 - dry_mass`` where infeasible.
    feasible : ndarray of bool
        True where a burn within the budget and the burn window reaches the miss.
    """

    misses: np.ndarray
    propellant: np.ndarray
    feasible: np.ndarray

    def rows(self) -> List[Dict[str, Any]]:
        """One dict per required miss, keys with units."""
        return [{"miss_km": float(m), "propellant_kg": float(p), "feasible": bool(f)}
                for m, p, f in zip(self.misses, self.propellant, self.feasible)]

    def to_dict(self) -> Dict[str, Any]:
        """JSON-able."""
        return {"rows": self.rows()}


@old_spellings(positional=("x0", "n", "tc", "m0", "dry_mass", "ve", "mdot_range", "misses",
                           "direction", "on"),
               new_positional=2, new_call="pareto_front(x0, tc, n=n, m0=..., ..., misses=...)")
def pareto_front(x0: ArrayLike, tc: Scalar, *, n: Optional[Scalar] = None, m0: Scalar,
                 dry_mass: Scalar, ve: Scalar, mdot_range: Union[Scalar, Vector], misses: Vector,
                 direction: Union[DirectionArg, Vector] = "free", on: ThrusterArg = "chief",
                 model: object = None, **kw: Any) -> ParetoFront:
    """Minimum propellant for each required miss in ``misses`` (km, radii included by the caller).

    Each point is one :func:`min_propellant_burn` search (``max_design_evaluations`` bounds each
    search; Ctrl-C stops the front). Arguments as :func:`min_propellant_burn`, ``model=`` (a
    :class:`cwpy.SchweighartSedwick`, in place of ``n``) included.

    Returns
    -------
    ParetoFront
        ``misses`` (km), ``propellant`` (kg) and ``feasible``: where no admissible burn reaches a
        miss, ``feasible`` is False and ``propellant`` the whole budget ``m0 - dry_mass`` (a lower
        bound of the need; every value is finite, docs/contract.md).
    """
    targets = _sequence(misses, "misses", "required misses (km)")
    dynamics = _model_keywords(_dynamics(n, model))
    budget = _num(m0, "m0") - _num(dry_mass, "dry_mass")
    out = np.empty(len(targets))
    feasible = np.ones(len(targets), dtype=bool)
    for i, r in enumerate(targets):
        try:
            out[i] = min_propellant_burn(x0, tc, m0=m0, dry_mass=dry_mass, ve=ve,
                                         mdot_range=mdot_range, required_miss=float(r),
                                         direction=direction, on=on, **dynamics,
                                         **kw).propellant
        except ValueError as exc:
            if "unreachable" not in str(exc):
                raise
            out[i], feasible[i] = budget, False
    return ParetoFront(misses=targets, propellant=out, feasible=feasible)
