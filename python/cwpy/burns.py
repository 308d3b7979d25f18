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
from typing import Iterable, List, Optional, Sequence

import numpy as np

from . import _core
from ._checks import f64 as _f64, scalar as _num, vec as _vec

__all__ = [
    "LinearMassBurn", "ExponentialMassBurn", "ConstantAccelerationBurn",
    "delta_v", "exhaust_velocity_from_isp", "isp_from_exhaust_velocity", "thrust",
    "time_to_depletion", "propellant_used", "check_log_existence",
]

_ON = {"chief": 0.0, "deputy": 1.0}
_ROW = 12  # [kind, thruster, start, duration, m0, mdot, dry_mass, chi, gamma, v0, v1, v2]


def _vec3(v, name: str) -> np.ndarray:
    return _vec(v, name, 3).copy()


def _on(on) -> float:
    if not isinstance(on, str) or on not in _ON:
        raise ValueError("on: who thrusts must be given explicitly: 'chief' or 'deputy'")
    return _ON[on]


class _Burn:
    """Common machinery: the core row, validation, effective end."""

    _kind = -1.0

    def _finish(self) -> None:
        info = _core.burn_plan_check(self._row()[None, :])[0]
        self._effective = float(info[0])
        self._burns_out = bool(info[1])
        self._end_mass = float(info[2])

    def _row(self) -> np.ndarray:  # pragma: no cover - overridden
        raise NotImplementedError

    @property
    def end(self) -> float:
        """Effective end time (s): ``start`` + cut-off, or the burnout if earlier."""
        return self.start + self._effective

    @property
    def effective_duration(self) -> float:
        """Length actually flown (s): the duration, or the time to burnout if shorter."""
        return self._effective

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
    on : {"chief", "deputy"}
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

    _kind = 0.0

    def __init__(self, m0, mdot, ve, on, start=0.0, duration=None, dry_mass=None):
        self.m0 = _num(m0, "m0")
        self.mdot = _num(mdot, "mdot")
        self.ve = _vec3(ve, "ve")
        self.on = on
        self._thruster = _on(on)
        self.start = _num(start, "start")
        self.duration = None if duration is None else _num(duration, "duration")
        self.dry_mass = None if dry_mass is None else _num(dry_mass, "dry_mass")
        if self.duration is None and (self.dry_mass is None or self.dry_mass == 0.0):
            raise ValueError("duration: required when no dry_mass is given "
                             "(the burn would run until the whole mass is gone)")
        self._finish()

    def _row(self) -> np.ndarray:
        r = np.zeros(_ROW)
        r[0], r[1], r[2] = self._kind, self._thruster, self.start
        r[3] = math.inf if self.duration is None else self.duration
        r[4], r[5] = self.m0, self.mdot
        r[6] = 0.0 if self.dry_mass is None else self.dry_mass
        r[9:12] = self.ve
        return r

    @property
    def burns_out(self) -> bool:
        """True when the burn ends by reaching the dry mass before its cut-off."""
        return self._burns_out

    @property
    def end_mass(self) -> float:
        """Mass at the end of the burn, kg (the dry mass after a burnout)."""
        return self._end_mass

    def mass(self, t) -> np.ndarray:
        """Mass of the thrusting vehicle (kg) at plan time(s) ``t`` (s): ``m0`` before the burn,
        ``m0 - mdot (t - start)`` during it, the end mass after it."""
        tt = _f64(t, "t")
        out = _core.vehicle_mass_batch(self._row()[None, :], tt.reshape(-1), int(self._thruster))
        return out.reshape(tt.shape) if tt.ndim else float(out[0])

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
    on : {"chief", "deputy"}
        Who thrusts. Required.
    start : float, optional
        Start time, s (>= 0).
    duration : float
        Burn length, s (finite, >= 0). Required (``None`` raises ``ValueError``).
    m0 : float, optional
        The dissertation's ``m0``: propellant mass at the start, kg (total mass ``m0 (chi + 1)``).
        Only used for masses (:meth:`mass`); the motion does not depend on it.
    """

    _kind = 1.0

    def __init__(self, chi, gamma, ve, on, start=0.0, duration=None, m0=None):
        self.chi = _num(chi, "chi")
        self.gamma = _num(gamma, "gamma")
        self.ve = _vec3(ve, "ve")
        self.on = on
        self._thruster = _on(on)
        self.start = _num(start, "start")
        if duration is None:
            raise ValueError("duration: required for an exponential-mass burn "
                             "(its mass never reaches the dry mass)")
        self.duration = _num(duration, "duration")
        self.m0 = None if m0 is None else _num(m0, "m0")
        self._finish()

    def _row(self) -> np.ndarray:
        r = np.zeros(_ROW)
        r[0], r[1], r[2], r[3] = self._kind, self._thruster, self.start, self.duration
        r[4] = 0.0 if self.m0 is None else self.m0
        r[7], r[8] = self.chi, self.gamma
        r[9:12] = self.ve
        return r

    def mass(self, t) -> np.ndarray:
        """Total mass (kg) at plan time(s) ``t``; needs ``m0``."""
        if not self.m0:
            raise ValueError("m0: needed for masses of an exponential-mass burn")
        tt = _f64(t, "t")
        out = _core.vehicle_mass_batch(self._row()[None, :], tt.reshape(-1), int(self._thruster))
        return out.reshape(tt.shape) if tt.ndim else float(out[0])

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
    on : {"chief", "deputy"}
        Who thrusts. Required.
    start : float, optional
        Start time, s (>= 0).
    duration : float
        Burn length, s (finite, >= 0). Required.
    """

    _kind = 2.0

    def __init__(self, accel, on, start=0.0, duration=None):
        self.accel = _vec3(accel, "accel")
        self.on = on
        self._thruster = _on(on)
        self.start = _num(start, "start")
        if duration is None:
            raise ValueError("duration: required for a constant-acceleration burn")
        self.duration = _num(duration, "duration")
        self._finish()

    def _row(self) -> np.ndarray:
        r = np.zeros(_ROW)
        r[0], r[1], r[2], r[3] = self._kind, self._thruster, self.start, self.duration
        r[9:12] = self.accel
        return r

    def _repr_fields(self):
        return [("accel", self.accel.tolist()), ("on", self.on), ("start", self.start),
                ("duration", self.duration)]


_BURN_TYPES = (LinearMassBurn, ExponentialMassBurn, ConstantAccelerationBurn)


def plan_rows(burns) -> np.ndarray:
    """The (K, 12) core array of a burn or a sequence of burns, sorted by start, validated
    together (overlap, mass bookkeeping). ``None`` or ``[]`` gives an empty plan."""
    if burns is None:
        items: List[_Burn] = []
    elif isinstance(burns, _BURN_TYPES):
        items = [burns]
    else:
        try:
            items = list(burns)
        except TypeError as exc:
            raise TypeError("burns: expected a burn or a sequence of burns") from exc
    for b in items:
        if not isinstance(b, _BURN_TYPES):
            raise TypeError("burns: expected LinearMassBurn, ExponentialMassBurn or "
                            "ConstantAccelerationBurn objects")
    items.sort(key=lambda b: b.start)
    rows = np.zeros((len(items), _ROW))
    for i, b in enumerate(items):
        rows[i] = b._row()
    if len(items):
        _core.burn_plan_check(rows)
    return rows


def vehicle_mass(burns, t, on) -> np.ndarray:
    """Mass (kg) of one vehicle at plan time(s) ``t`` under a sequence of burns.

    Before its first mass-flow burn: that burn's start mass; afterwards the mass law of its latest
    burn started at or before ``t`` (its end mass between burns).
    """
    rows = plan_rows(burns)
    tt = _f64(t, "t")
    out = _core.vehicle_mass_batch(rows, tt.reshape(-1), int(_on(on)))
    return out.reshape(tt.shape) if tt.ndim else float(out[0])


# ---- rocket relations (C++ cw/rocket.hpp) -------------------------------------------------------

def delta_v(ve, m0, m1) -> float:
    """Tsiolkovsky: ``dv = ve ln(m0 / m1)`` (km/s) for exhaust speed ``ve`` (km/s), masses kg."""
    return _core.rocket_delta_v(_num(ve, "ve"), _num(m0, "m0"), _num(m1, "m1"))


def exhaust_velocity_from_isp(isp, g0: float = _core.G0) -> float:
    """``ve = Isp g0`` (km/s) from the specific impulse (s); ``g0`` in km/s^2."""
    return _core.rocket_exhaust_velocity_from_isp(_num(isp, "isp"), _num(g0, "g0"))


def isp_from_exhaust_velocity(ve, g0: float = _core.G0) -> float:
    """``Isp = ve / g0`` (s) from the exhaust speed (km/s)."""
    return _core.rocket_isp_from_exhaust_velocity(_num(ve, "ve"), _num(g0, "g0"))


def thrust(mdot, ve) -> float:
    """Thrust ``T = mdot ve`` in kN (mdot in kg/s, ve in km/s)."""
    return _core.rocket_thrust(_num(mdot, "mdot"), _num(ve, "ve"))


def time_to_depletion(m0, dry_mass, mdot) -> float:
    """Time (s) until the mass ``m0 - mdot t`` reaches ``dry_mass``: ``(m0 - dry_mass) / mdot``."""
    return _core.rocket_time_to_depletion(_num(m0, "m0"), _num(dry_mass, "dry_mass"),
                                          _num(mdot, "mdot"))


def propellant_used(m0, dry_mass, mdot, duration) -> float:
    """Propellant (kg) burnt in ``duration`` s, capped at burnout (``duration=inf``: all of it)."""
    return _core.rocket_propellant_used(_num(m0, "m0"), _num(dry_mass, "dry_mass"),
                                        _num(mdot, "mdot"), _num(duration, "duration"))


def check_log_existence(M0, mdot, t) -> None:
    """Dissertation condition (108): ``M0 + mdot t > 0``, in *its* sign convention (``mdot`` is
    dM/dt, negative while burning). Raises ``ValueError`` when violated."""
    _core.rocket_check_log_existence(_num(M0, "M0"), _num(mdot, "mdot"), _num(t, "t"))
