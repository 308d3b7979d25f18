"""Thrust arcs (burns) for :func:`cwpy.propagate` and :func:`cwpy.integrate`, and rocket relations.

Frame RSW (x radial outward, y along-track, z orbit normal); units km, s, kg, km/s.

Time origin: every burn's ``start`` is an absolute time (s, >= 0) on the axis whose origin
``t = 0`` is the epoch of the initial state ``x0`` passed to :func:`cwpy.propagate`.

Who thrusts is explicit (``on="chief"`` or ``on="deputy"``, no default). The relative state is
deputy minus chief. A thrusting vehicle accelerates opposite its exhaust, so a thrusting chief
pushes the relative state along ``+ve``, a thrusting deputy along ``-ve``.

Burns may not overlap (whichever vehicle thrusts); a list of burns is sorted by start time.
Invalid input raises ``ValueError`` with the C++ core's message, which names the parameter.
"""

from __future__ import annotations

import math
from typing import Any, NoReturn, Optional, Tuple, Union, overload

from numpy.typing import ArrayLike

from . import _core
from ._checks import enum as _enum, f64 as _f64, scalar as _num, vec as _vec
from .typing import Burns, FloatArray, Scalar, ThrusterArg, ThrusterName

#: Who thrusts (``cw::Thruster``); ``on="chief"`` and ``on=Thruster.CHIEF`` are the same.
Thruster = _core.Thruster
#: A validated sequence of arcs (``cw::BurnPlan``); see :func:`burn_plan`.
BurnPlan = _core.BurnPlan

__all__ = [
    "LinearMassBurn", "ExponentialMassBurn", "ConstantAccelerationBurn", "Thruster", "BurnPlan",
    "burn_plan",
    "delta_v", "exhaust_velocity_from_isp", "isp_from_exhaust_velocity", "thrust",
    "time_to_depletion", "propellant_used", "check_log_existence",
]


def _vec3(v: ArrayLike, name: str) -> FloatArray:
    out = _vec(v, name, 3).copy()
    out.flags.writeable = False  # a burn is a value: its arc is built once, at construction
    return out


class _Burn:
    """Common machinery: the bound C++ arc, validation, effective end.

    A burn is immutable: its fields are checked once and its C++ arc (``_core.LinearMassArc``,
    ...) is built and validated at construction. The extension reads that arc directly (the
    ``_arc`` attribute) wherever burns are passed, so a call converts nothing in Python.
    """

    _arc: "_core.LinearMassArc | _core.ExponentialMassArc | _core.ConstantAccelerationArc"

    def _init(self, arc: Any, **fields: Any) -> None:
        for k, v in fields.items():
            object.__setattr__(self, k, v)
        object.__setattr__(self, "_arc", arc)
        object.__setattr__(self, "_plan", _core.BurnPlan(arc))  # validates: the core's message

    def __setattr__(self, name: str, value: object) -> NoReturn:
        raise AttributeError(f"{type(self).__name__} is immutable: build a new burn")

    @property
    def end(self) -> float:
        """Effective end time (s): ``start`` + cut-off, or the burnout if earlier."""
        return self.start + self._arc.effective_duration()

    @property
    def effective_duration(self) -> float:
        """Length actually flown (s): the duration, or the time to burnout if shorter."""
        return self._arc.effective_duration()

    def _mass(self, t: ArrayLike) -> Union[float, FloatArray]:
        tt = _f64(t, "t")
        out = self._plan.vehicle_mass(tt.reshape(-1), self._arc.thruster)
        return out.reshape(tt.shape) if tt.ndim else float(out[0])

    def __repr__(self) -> str:
        fields = ", ".join(f"{k}={v!r}" for k, v in self._repr_fields())
        return f"{type(self).__name__}({fields})"


class LinearMassBurn(_Burn):
    """A thrust arc whose mass decreases linearly, ``m(s) = m0 - mdot s`` (dissertation eq. (64)).

    The relative state (deputy minus chief) receives ``sgn ve mdot / m(s)``, ``sgn = +1`` when the
    chief thrusts, ``-1`` when the deputy does (dissertation eq. (38), ``f = -ve d/dt ln M``).

    Parameters
    ----------
    m0 : float
        Total mass of the thrusting vehicle at the burn start, kg (> ``dry_mass``, > 0).
    mdot : float
        Propellant mass flow, kg/s (> 0). (The dissertation's ``mdot`` is the negative of this.)
    ve : array_like, shape (3,)
        Exhaust-velocity vector, km/s, fixed in RSW, non-zero.
    on : {"chief", "deputy"} or Thruster
        Who thrusts. Required.
    start : float, optional
        Start time, s (>= 0), on the axis of ``x0`` (``t = 0``).
    duration : float, optional
        Cut-off after ``duration`` s (>= 0). ``None``: burn until the dry mass is reached (needs
        ``dry_mass``).
    dry_mass : float, optional
        Mass at which the propellant is exhausted, kg (>= 0, < ``m0``). The burn then ends
        (burnout) and the vehicle coasts; burnout is an ordinary end of the arc. ``None`` (or 0):
        no dry-mass limit, the dissertation's convention; then ``m0 - mdot duration > 0`` is
        required (its log-existence condition (108)).

    Raises
    ------
    ValueError
        For ``mdot <= 0``, ``m0 <= dry_mass``, non-finite values, ``ve = 0``, a missing or
        invalid ``on``, or a burn that would exhaust the whole mass.

    Examples
    --------
    >>> b = LinearMassBurn(m0=780.0, mdot=0.05, ve=[0.0, -1.7, 0.0], on="chief",
    ...                    duration=3000.0, dry_mass=700.0)
    >>> b.end                       # burnout at (780 - 700) / 0.05 = 1600 s
    1600.0
    """

    on: ThrusterName
    start: float
    m0: float
    mdot: float
    ve: FloatArray
    duration: Optional[float]
    dry_mass: Optional[float]

    def __init__(self, m0: Scalar, mdot: Scalar, ve: ArrayLike, on: ThrusterArg,
                 start: Scalar = 0.0, duration: Optional[Scalar] = None,
                 dry_mass: Optional[Scalar] = None) -> None:
        m0, mdot, ve = _num(m0, "m0"), _num(mdot, "mdot"), _vec3(ve, "ve")
        who = _enum(on, "on", Thruster)
        start = _num(start, "start")
        duration = None if duration is None else _num(duration, "duration")
        dry_mass = None if dry_mass is None else _num(dry_mass, "dry_mass")
        if duration is None and (dry_mass is None or dry_mass == 0.0):
            raise ValueError("duration: required when no dry_mass is given "
                             "(the burn would run until the whole mass is gone)")
        arc = _core.LinearMassArc(m0, mdot, ve, who, start,
                                  math.inf if duration is None else duration,
                                  0.0 if dry_mass is None else dry_mass)
        self._init(arc, m0=m0, mdot=mdot, ve=ve, on=who.label, start=start, duration=duration,
                   dry_mass=dry_mass)

    @property
    def burns_out(self) -> bool:
        """True when the burn ends by reaching the dry mass before its cut-off."""
        return self._arc.burns_out()

    @property
    def end_mass(self) -> float:
        """Mass at the end of the burn, kg (the dry mass after a burnout)."""
        return self._arc.mass_at(self._arc.end())

    @overload
    def mass(self, t: Scalar) -> float: ...
    @overload
    def mass(self, t: ArrayLike) -> FloatArray: ...

    def mass(self, t: ArrayLike) -> Union[float, FloatArray]:
        """Mass of the thrusting vehicle (kg) at plan time(s) ``t`` (s): ``m0`` before the burn,
        ``m0 - mdot (t - start)`` during it, the end mass after it."""
        return self._mass(t)

    def _repr_fields(self):
        return [("m0", self.m0), ("mdot", self.mdot), ("ve", self.ve.tolist()), ("on", self.on),
                ("start", self.start), ("duration", self.duration), ("dry_mass", self.dry_mass)]


class ExponentialMassBurn(_Burn):
    """A thrust arc with exponentially decaying mass ``M(s) = m0 (chi + exp(-gamma s))``
    (dissertation eq. (39), from Jesus et al. 2012).

    The relative state receives ``sgn ve gamma / (chi exp(gamma s) + 1)``; the mass tends to the
    dry mass ``chi m0`` without reaching it, so there is no burnout.

    Parameters
    ----------
    chi : float
        Dry-to-propellant mass ratio ``M_V / m0`` (> 0; the dissertation uses 5).
    gamma : float
        Mass decay rate, 1/s (> 0).
    ve : array_like, shape (3,)
        Exhaust-velocity vector, km/s, fixed in RSW, non-zero.
    on : {"chief", "deputy"} or Thruster
        Who thrusts. Required.
    start : float, optional
        Start time, s (>= 0).
    duration : float
        Burn length, s (finite, >= 0). Required (``None`` raises ``ValueError``).
    m0 : float, optional
        The dissertation's ``m0``: propellant mass at the start, kg (total mass ``m0 (chi + 1)``).
        Only used for masses (:meth:`mass`); the motion does not depend on it.
    """

    on: ThrusterName
    start: float
    chi: float
    gamma: float
    ve: FloatArray
    duration: float
    m0: Optional[float]

    def __init__(self, chi: Scalar, gamma: Scalar, ve: ArrayLike, on: ThrusterArg,
                 start: Scalar = 0.0, duration: Optional[Scalar] = None,
                 m0: Optional[Scalar] = None) -> None:
        chi, gamma, ve = _num(chi, "chi"), _num(gamma, "gamma"), _vec3(ve, "ve")
        who = _enum(on, "on", Thruster)
        start = _num(start, "start")
        if duration is None:
            raise ValueError("duration: required for an exponential-mass burn "
                             "(its mass never reaches the dry mass)")
        duration = _num(duration, "duration")
        m0 = None if m0 is None else _num(m0, "m0")
        arc = _core.ExponentialMassArc(chi, gamma, ve, who, start, duration,
                                       0.0 if m0 is None else m0)
        self._init(arc, chi=chi, gamma=gamma, ve=ve, on=who.label, start=start,
                   duration=duration, m0=m0)

    @overload
    def mass(self, t: Scalar) -> float: ...
    @overload
    def mass(self, t: ArrayLike) -> FloatArray: ...

    def mass(self, t: ArrayLike) -> Union[float, FloatArray]:
        """Total mass (kg) at plan time(s) ``t``; needs ``m0``."""
        if not self.m0:
            raise ValueError("m0: needed for masses of an exponential-mass burn")
        return self._mass(t)

    def _repr_fields(self):
        return [("chi", self.chi), ("gamma", self.gamma), ("ve", self.ve.tolist()),
                ("on", self.on), ("start", self.start), ("duration", self.duration),
                ("m0", self.m0)]


class ConstantAccelerationBurn(_Burn):
    """A thrust arc of constant acceleration, fixed in RSW, without a mass model.

    Parameters
    ----------
    accel : array_like, shape (3,)
        The thrusting vehicle's own thrust acceleration, km/s^2 (finite). The relative state
        (deputy minus chief) receives ``-accel`` when the chief thrusts, ``+accel`` when the deputy
        does. (A linear-mass burn with ``mdot -> 0`` is this with ``accel = -ve mdot / m0``.)
    on : {"chief", "deputy"} or Thruster
        Who thrusts. Required.
    start : float, optional
        Start time, s (>= 0).
    duration : float
        Burn length, s (finite, >= 0). Required.
    """

    on: ThrusterName
    start: float
    accel: FloatArray
    duration: float

    def __init__(self, accel: ArrayLike, on: ThrusterArg, start: Scalar = 0.0,
                 duration: Optional[Scalar] = None) -> None:
        accel = _vec3(accel, "accel")
        who = _enum(on, "on", Thruster)
        start = _num(start, "start")
        if duration is None:
            raise ValueError("duration: required for a constant-acceleration burn")
        duration = _num(duration, "duration")
        arc = _core.ConstantAccelerationArc(accel, who, start, duration)
        self._init(arc, accel=accel, on=who.label, start=start, duration=duration)

    def _repr_fields(self):
        return [("accel", self.accel.tolist()), ("on", self.on), ("start", self.start),
                ("duration", self.duration)]


BURN_TYPES: Tuple[type, ...] = (LinearMassBurn, ExponentialMassBurn, ConstantAccelerationBurn)


def burn_plan(burns: Optional[Burns]) -> "_core.BurnPlan":
    """The validated C++ plan of a burn or a sequence of burns (any order: sorted by start),
    checked together (overlap, mass bookkeeping). ``None`` or ``[]`` gives an empty plan.
    Build it once to reuse it: every function taking ``burns`` also takes a plan."""
    return _core.BurnPlan(burns)


@overload
def vehicle_mass(burns: Burns, t: Scalar, on: ThrusterArg) -> float: ...
@overload
def vehicle_mass(burns: Burns, t: ArrayLike, on: ThrusterArg) -> FloatArray: ...


def vehicle_mass(burns: Burns, t: ArrayLike, on: ThrusterArg) -> Union[float, FloatArray]:
    """Mass (kg) of one vehicle at plan time(s) ``t`` under a sequence of burns.

    Before its first mass-flow burn: that burn's start mass; afterwards the mass law of its latest
    burn started at or before ``t`` (its end mass between burns).
    """
    tt = _f64(t, "t")
    out = _core.vehicle_mass_batch(burns, tt.reshape(-1), _enum(on, "on", Thruster))
    return out.reshape(tt.shape) if tt.ndim else float(out[0])


# ---- rocket relations (C++ cw/rocket.hpp) -------------------------------------------------------

def delta_v(ve: Scalar, m0: Scalar, m1: Scalar) -> float:
    """Tsiolkovsky: ``dv = ve ln(m0 / m1)`` (km/s) for exhaust speed ``ve`` (km/s), masses kg."""
    return _core.rocket_delta_v(_num(ve, "ve"), _num(m0, "m0"), _num(m1, "m1"))


def exhaust_velocity_from_isp(isp: Scalar, g0: Scalar = _core.G0) -> float:
    """``ve = Isp g0`` (km/s) from the specific impulse (s); ``g0`` in km/s^2."""
    return _core.rocket_exhaust_velocity_from_isp(_num(isp, "isp"), _num(g0, "g0"))


def isp_from_exhaust_velocity(ve: Scalar, g0: Scalar = _core.G0) -> float:
    """``Isp = ve / g0`` (s) from the exhaust speed (km/s)."""
    return _core.rocket_isp_from_exhaust_velocity(_num(ve, "ve"), _num(g0, "g0"))


def thrust(mdot: Scalar, ve: Scalar) -> float:
    """Thrust ``T = mdot ve`` in kN (mdot in kg/s, ve in km/s)."""
    return _core.rocket_thrust(_num(mdot, "mdot"), _num(ve, "ve"))


def time_to_depletion(m0: Scalar, dry_mass: Scalar, mdot: Scalar) -> float:
    """Time (s) until the mass ``m0 - mdot t`` reaches ``dry_mass``: ``(m0 - dry_mass) / mdot``."""
    return _core.rocket_time_to_depletion(_num(m0, "m0"), _num(dry_mass, "dry_mass"),
                                          _num(mdot, "mdot"))


def propellant_used(m0: Scalar, dry_mass: Scalar, mdot: Scalar, duration: Scalar) -> float:
    """Propellant (kg) burnt in ``duration`` s, capped at burnout (``duration=inf``: all of it)."""
    return _core.rocket_propellant_used(_num(m0, "m0"), _num(dry_mass, "dry_mass"),
                                        _num(mdot, "mdot"), _num(duration, "duration"))


def check_log_existence(M0: Scalar, mdot: Scalar, t: Scalar) -> None:
    """Dissertation condition (108): ``M0 + mdot t > 0``, in *its* sign convention (``mdot`` is
    dM/dt, negative while burning). Raises ``ValueError`` when violated."""
    _core.rocket_check_log_existence(_num(M0, "M0"), _num(mdot, "mdot"), _num(t, "t"))
