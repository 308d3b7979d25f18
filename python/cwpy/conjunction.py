"""A conjunction of two Earth orbiters at their time of closest approach, and its Pc.

:class:`Conjunction` is what :func:`cwpy.read_cdm` returns and what
:meth:`cwpy.tle.TleApproach.to_conjunction` builds: the TCA, the miss, the relative state in
object 1's RTN frame and, per object, the state and the 6x6 RTN covariance. Units: km, km/s,
km^2, km^2/s, km^2/s^2; times UTC.

Frames. RTN of an object (radial, transverse, normal; the package's RSW): ``R = r / |r|``,
``N = r x v / |r x v|``, ``T = N x R``, from its position and *inertial* velocity. States in ``EME2000``,
``GCRF`` or ``TEME`` are taken as inertial (TEME's slow precession is immaterial over an
encounter); an ``ITRF`` state is turned into the instantaneous inertial frame aligned with ITRF
at TCA, v_inertial = v_ITRF + w x r, w = 7.292115e-5 rad/s about ITRF z (polar motion, < 1.5e-6
rad, neglected). Both objects must be in the same frame. The relative state is
[Q1^T (r2 - r1), Q1^T (v2 - v1)], Q1 = [R T N] of object 1: the inertial relative velocity in
object 1's axes, as the CDM prints it (for the CW state, whose velocity is the derivative in the
rotating frame, subtract ``w1 x rho``, ``w1 = |r1 x v1| / |r1|^2`` along N).

:func:`conjunction_pc` gives the short-encounter (2D) Pc at TCA, its maximum over covariance
scaling (Alfano's dilution, ``cw/pc_dilution.hpp``) and a report of whether the short-encounter
assumption holds (:class:`ShortEncounterValidity`).
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import math
import types
from typing import Any, Mapping, Optional, Tuple

import numpy as np

from . import _core
from ._core import MU_EARTH
from .collision_probability import _method, collision_probability
from .typing import PcMethodArg, PcMethodName

__all__ = ["Conjunction", "ConjunctionObject", "PcResult", "ShortEncounterValidity",
           "conjunction_pc", "relative_state_rtn", "rtn_basis", "EARTH_ROTATION_RATE",
           "ENCOUNTER_SIGMAS", "MAX_DURATION_FRACTION", "MAX_PATH_DEVIATION"]

#: Earth's rotation rate (IERS conventions), rad/s.
EARTH_ROTATION_RATE = 7.292115e-5
_INERTIAL_FRAMES = ("EME2000", "GCRF", "TEME")
_FRAMES = _INERTIAL_FRAMES + ("ITRF",)

#: Half-width of the encounter window in conditional sigmas of the collision time (a normal
#: tail of 5.7e-7: the window holds all but that fraction of the Pc).
ENCOUNTER_SIGMAS = 5.0
#: Largest encounter duration, as a fraction of the shorter orbit period, for which the 2D
#: (rectilinear, short-encounter) Pc is trusted. NASA CARA's usage-violation check recommends a
#: cutoff of 0.01 to 0.05 for its conjunction-duration indicator (CARA Analysis Tools,
#: UsageViolationPc2D.m); 0.02 is its "unacceptable" mark.
MAX_DURATION_FRACTION = 0.02
#: Largest change of the log density at the miss point that the departure of the relative path
#: from a straight line may cause over the encounter window (1: a factor e in the Pc). On CARA's
#: 53 published conjunctions this flags all 29 that CARA marks as 2D-Pc usage violations and 5 of
#: the 24 it does not (whose 2D Pc is within 0.6 % of CARA's 3D Nc), see test_conjunction.py.
MAX_PATH_DEVIATION = 1.0


def _readonly(a: Any, shape: Tuple[int, ...], name: str) -> np.ndarray:
    arr = np.array(a, dtype=np.float64, copy=True)
    if arr.shape != shape:
        raise ValueError(f"{name}: expected shape {shape}, got {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name}: must be finite")
    arr.setflags(write=False)
    return arr


@dataclasses.dataclass(frozen=True)
class ConjunctionObject:
    """One object of a conjunction, at TCA.

    Attributes
    ----------
    name, designator : str
        ``OBJECT_NAME`` and ``OBJECT_DESIGNATOR`` (the catalogue number) of the CDM.
    frame : {"EME2000", "GCRF", "ITRF", "TEME"}
        Frame of ``state``.
    state : ndarray, shape (6,)
        Position (km) and velocity (km/s) in ``frame``.
    covariance : ndarray, shape (6, 6)
        Position-velocity covariance in the object's RTN frame (order R, T, N, Rdot, Tdot, Ndot),
        km^2, km^2/s, km^2/s^2; symmetric positive semi-definite.
    covariance_method : str
        ``"CALCULATED"``, ``"DEFAULT"`` (CDM), or ``"USER"`` (given for a TLE conjunction).
    maneuverable : bool or None
        None when the message says ``N/A``.
    international_designator, catalog_name, ephemeris_name : str
    object_type : str or None
        ``PAYLOAD``, ``ROCKET BODY``, ``DEBRIS``, ``UNKNOWN``, ``OTHER`` when given.
    keywords : Mapping
        Every other keyword of the object's metadata, OD and additional-parameter blocks and the
        optional covariance rows (DRG, SRP, THR), in the standard's units as printed.
    """

    name: str
    designator: str
    frame: str
    state: np.ndarray
    covariance: np.ndarray
    covariance_method: str
    maneuverable: Optional[bool] = None
    international_designator: str = ""
    catalog_name: str = ""
    object_type: Optional[str] = None
    ephemeris_name: str = ""
    keywords: Mapping[str, object] = dataclasses.field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.frame not in _FRAMES:
            raise ValueError(f"frame: {self.frame!r} is not one of {', '.join(_FRAMES)}")
        object.__setattr__(self, "state", _readonly(self.state, (6,), "state"))
        cov = _readonly(self.covariance, (6, 6), "covariance")
        if not np.allclose(cov, cov.T, rtol=1e-12, atol=0.0):
            raise ValueError("covariance: must be symmetric")
        object.__setattr__(self, "covariance", cov)
        object.__setattr__(self, "keywords", types.MappingProxyType(dict(self.keywords)))

    def inertial_state(self) -> np.ndarray:
        """Position and inertial velocity (km, km/s), in the frame's inertial counterpart."""
        r, v = self.state[:3], self.state[3:]
        if self.frame == "ITRF":
            v = v + np.cross([0.0, 0.0, EARTH_ROTATION_RATE], r)
        return np.concatenate([r, v])


@dataclasses.dataclass(frozen=True)
class Conjunction:
    """A conjunction at its time of closest approach (TCA).

    Attributes
    ----------
    tca : datetime.datetime
        Time of closest approach, UTC (timezone-aware).
    miss_distance : float
        km.
    relative_speed : float
        km/s.
    relative_state : ndarray, shape (6,)
        Object 2 relative to object 1 in object 1's RTN (= RSW) axes: position (km) and inertial
        relative velocity (km/s); see the module notes.
    hbr : float or None
        Combined hard-body radius, km, when the message gives one (``COMMENT HBR``).
    collision_probability : float or None
        The Pc the message prints, and the method it names.
    collision_probability_method : str or None
    object1, object2 : ConjunctionObject
    message_id, originator : str
    creation_date : datetime.datetime or None
    derived : tuple of str
        Fields computed from the object states because the message does not give them.
    source : str
        The file read, ``"<text>"``, or ``"TLE"``.
    keywords : Mapping
        The header and relative metadata/data keywords as read (standard units).
    """

    tca: _dt.datetime
    miss_distance: float
    relative_speed: float
    relative_state: np.ndarray
    object1: ConjunctionObject
    object2: ConjunctionObject
    hbr: Optional[float] = None
    collision_probability: Optional[float] = None
    collision_probability_method: Optional[str] = None
    message_id: str = ""
    originator: str = ""
    creation_date: Optional[_dt.datetime] = None
    derived: Tuple[str, ...] = ()
    source: str = ""
    keywords: Mapping[str, object] = dataclasses.field(default_factory=dict)

    def __post_init__(self) -> None:
        object.__setattr__(self, "relative_state",
                           _readonly(self.relative_state, (6,), "relative_state"))
        object.__setattr__(self, "keywords", types.MappingProxyType(dict(self.keywords)))
        if self.tca.tzinfo is None:
            raise ValueError("tca: must be timezone-aware (UTC)")


def rtn_basis(r: Any, v: Any) -> np.ndarray:
    """Columns R, T, N of the RTN (RSW) frame of position r and (inertial) velocity v.

    Parameters
    ----------
    r, v : array_like, shape (3,)
        km, km/s.

    Returns
    -------
    ndarray, shape (3, 3)
        Q = [R T N]: a vector x in RTN components is Q @ x in the frame of r and v.
    """
    r, v = np.asarray(r, dtype=float), np.asarray(v, dtype=float)
    h = np.cross(r, v)
    if not (np.linalg.norm(r) > 0.0 and np.linalg.norm(h) > 0.0):
        raise ValueError("state: position and velocity must be non-zero and not parallel")
    radial, normal = r / np.linalg.norm(r), h / np.linalg.norm(h)
    return np.column_stack([radial, np.cross(normal, radial), normal])


def _same_frame(obj1: ConjunctionObject, obj2: ConjunctionObject) -> None:
    if obj1.frame != obj2.frame:
        raise ValueError(f"object2.frame: {obj2.frame} differs from object1's {obj1.frame}; "
                         "the frames' relation (precession, nutation, Earth rotation) is not "
                         "modelled here")


def relative_state_rtn(obj1: ConjunctionObject, obj2: ConjunctionObject) -> np.ndarray:
    """Object 2's state relative to object 1 in object 1's RTN axes (km, km/s).

    Position Q1^T (r2 - r1) and inertial relative velocity Q1^T (v2 - v1), the CDM's
    ``RELATIVE_POSITION/VELOCITY_R/T/N``.
    """
    _same_frame(obj1, obj2)
    x1, x2 = obj1.inertial_state(), obj2.inertial_state()
    q1 = rtn_basis(x1[:3], x1[3:])
    d = x2 - x1
    return np.concatenate([q1.T @ d[:3], q1.T @ d[3:]])


def _rotated_covariance(obj: ConjunctionObject) -> np.ndarray:
    """The object's 6x6 RTN covariance in its (inertial) frame: G P G^T, G = diag(Q, Q)."""
    x = obj.inertial_state()
    q = rtn_basis(x[:3], x[3:])
    g = np.zeros((6, 6))
    g[:3, :3] = g[3:, 3:] = q
    out: np.ndarray = g @ obj.covariance @ g.T
    return out


def _period(state: np.ndarray) -> float:
    r, v = np.linalg.norm(state[:3]), np.linalg.norm(state[3:])
    inv_a = 2.0 / r - v * v / MU_EARTH
    return 2.0 * math.pi / math.sqrt(MU_EARTH * inv_a ** 3) if inv_a > 0.0 else math.inf


@dataclasses.dataclass(frozen=True)
class ShortEncounterValidity:
    """Whether the short-encounter (2D, rectilinear) Pc can be trusted for this conjunction.

    With C the combined position covariance, v the relative velocity, m the miss in the encounter
    plane and C_pp, C_ap, C_aa the plane, cross and along-v blocks of C: conditional on a
    collision (the plane error cancelling the miss), the along-v error is normal with mean
    ``C_ap C_pp^-1 m`` and variance ``C_aa - C_ap C_pp^-1 C_pa``, so the collision happens at a time
    offset ``offset = |C_ap C_pp^-1 m| / |v|`` from TCA with sigma ``sigma_t`` (that variance's
    root over ``|v|``). The encounter window is ``T_h = offset + k sigma_t + hbr / |v|`` either side
    of TCA (k = ``ENCOUNTER_SIGMAS``); ``duration = 2 T_h``. The 2D Pc assumes that over it

    1. the orbits' curvature is negligible: ``duration / period`` at most
       ``MAX_DURATION_FRACTION``, period the shorter of the two orbits' (vis-viva);
    2. the relative path is the straight line: its bend under the gravity gradient,
       ``n^2 T_h^2 (|m| + |v| T_h / 3)`` (relative acceleration ``|Gamma dr| <= 2 n^2 |dr|``,
       ``n = 2 pi / period``), plus the drift sigma_vel T_h of the relative-velocity uncertainty
       (largest sigma of the combined velocity covariance in the encounter plane) moves the
       density at the miss point by a factor of at most e: ``deviation_index = path_deviation
       (|C_pp^-1 m| + 1 / sigma_min)`` at most ``MAX_PATH_DEVIATION``, ``|C_pp^-1 m|`` the gradient
       of the log density at the miss and sigma_min the minor plane sigma.

    Slow encounters, common in the CW regime, and offsets of long, correlated covariances fail
    these tests.

    Attributes
    ----------
    duration : float
        Encounter window, s.
    offset : float
        Expected time of the collision from TCA, given one, s.
    period : float
        Shorter orbit period, s.
    duration_fraction : float
    path_deviation : float
        Bend plus drift at the window's edge, km.
    deviation_index : float
    holds : bool
    reasons : tuple of str
        Why it fails (empty when it holds).
    """

    duration: float
    offset: float
    period: float
    duration_fraction: float
    path_deviation: float
    deviation_index: float
    holds: bool
    reasons: Tuple[str, ...]

    def __str__(self) -> str:
        head = "short-encounter assumption holds" if self.holds else \
            "short-encounter assumption FAILS: the 2D Pc is not to be trusted"
        detail = (f"encounter {self.duration:.4g} s = {self.duration_fraction:.3g} of the "
                  f"period {self.period:.5g} s; path off a line by {self.path_deviation:.3g} km "
                  f"(deviation index {self.deviation_index:.3g})")
        return "; ".join((head, detail) + self.reasons)


def _plane_basis(e: np.ndarray) -> np.ndarray:
    """Two orthonormal columns perpendicular to the unit vector e."""
    k = int(np.argmin(np.abs(e)))
    a = np.cross(e, np.eye(3)[k])
    a /= np.linalg.norm(a)
    return np.column_stack([a, np.cross(e, a)])


def _validity(r: np.ndarray, v: np.ndarray, cov6: np.ndarray, hbr: float,
              periods: Tuple[float, float]) -> ShortEncounterValidity:
    speed = float(np.linalg.norm(v))
    e = v / speed
    basis = _plane_basis(e)
    c = cov6[:3, :3]
    m = basis.T @ r
    c_pp, c_ap, c_aa = basis.T @ c @ basis, e @ c @ basis, float(e @ c @ e)
    w = np.linalg.solve(c_pp, m)
    offset = abs(float(c_ap @ w)) / speed
    sigma_t = math.sqrt(max(c_aa - float(c_ap @ np.linalg.solve(c_pp, c_ap)), 0.0)) / speed
    half = offset + ENCOUNTER_SIGMAS * sigma_t + hbr / speed
    period = min(periods)
    n = 2.0 * math.pi / period
    miss = float(np.linalg.norm(m))
    bend = n * n * half * half * (miss + speed * half / 3.0)
    sigma_vel = math.sqrt(max(float(np.linalg.eigvalsh(basis.T @ cov6[3:, 3:] @ basis)[-1]), 0.0))
    deviation = bend + sigma_vel * half
    sigma_min = math.sqrt(float(np.linalg.eigvalsh(c_pp)[0]))
    index = deviation * (float(np.linalg.norm(w)) + 1.0 / sigma_min)
    fraction = 2.0 * half / period
    reasons = []
    if not fraction <= MAX_DURATION_FRACTION:
        reasons.append(f"the encounter lasts {fraction:.3g} of an orbit period "
                       f"(> {MAX_DURATION_FRACTION}): the relative motion is not rectilinear")
    if not index <= MAX_PATH_DEVIATION:
        reasons.append(f"the relative velocity is too slow for the covariance's extent: over the "
                       f"encounter the path leaves the straight line by {deviation:.3g} km, "
                       f"deviation index {index:.3g} (> {MAX_PATH_DEVIATION})")
    return ShortEncounterValidity(2.0 * half, offset, period, fraction, deviation, index,
                                  not reasons, tuple(reasons))


@dataclasses.dataclass(frozen=True)
class PcResult:
    """The short-encounter Pc of a conjunction, its dilution maximum and its validity.

    Attributes
    ----------
    pc : float
        2D Pc at TCA.
    method : str
        ``"foster"`` or ``"chan"``.
    hbr : float
        Combined hard-body radius used, km.
    pc_max : float
        Largest Pc over scalings k C of the combined covariance (Alfano's dilution).
    dilution_scale : float
        The k attaining it (on variances; sigmas scale by sqrt k).
    diluted : bool
        k < 1: a smaller (more trusted) covariance would give a larger Pc, so a small ``pc``
        here is not evidence of safety.
    miss : float
        Miss distance perpendicular to the relative velocity, km.
    relative_speed : float
        km/s.
    covariance : ndarray, shape (3, 3)
        Combined position covariance in object 1's RTN axes, km^2.
    validity : ShortEncounterValidity
    """

    pc: float
    method: PcMethodName
    hbr: float
    pc_max: float
    dilution_scale: float
    diluted: bool
    miss: float
    relative_speed: float
    covariance: np.ndarray
    validity: ShortEncounterValidity

    @property
    def valid(self) -> bool:
        """Whether the short-encounter assumption holds (see :attr:`validity`)."""
        return self.validity.holds

    def __str__(self) -> str:
        flag = "" if self.valid else " (2D NOT VALID)"
        return (f"Pc {self.pc:.4e} ({self.method}, HBR {self.hbr * 1e3:.4g} m){flag}; max over "
                f"covariance scaling {self.pc_max:.4e} at k = {self.dilution_scale:.3g}"
                f"{' (diluted)' if self.diluted else ''}; {self.validity}")


def check_conjunction(conj: object, name: str = "conj") -> Conjunction:
    """``conj`` itself when it is a :class:`Conjunction`, else TypeError naming the parameter."""
    if not isinstance(conj, Conjunction):
        raise TypeError(f"{name}: expected a cwpy.Conjunction (cwpy.read_cdm, "
                        f"TleApproach.to_conjunction), got {type(conj).__name__}")
    return conj


def conjunction_pc(conj: Conjunction, hbr: Optional[float] = None,
                   method: PcMethodArg = "foster") -> PcResult:
    """Short-encounter Pc of a conjunction at TCA, with dilution maximum and validity report.

    Each object's RTN covariance is rotated into the common frame of the states
    (P_i = G_i P G_i^T, G_i = diag(Q_i, Q_i), Q_i the object's [R T N]) and the two are summed;
    the relative position and velocity are r2 - r1 and v2 - v1 (inertial). The 2D Pc is
    :func:`cwpy.collision_probability` of those (the component of r along v is dropped: the
    rectilinear closest approach).

    Parameters
    ----------
    conj : Conjunction
    hbr : float, optional
        Combined hard-body radius, km; default the message's ``conj.hbr``.
    method : {"foster", "chan"}

    Returns
    -------
    PcResult

    Raises
    ------
    ValueError
        No HBR given or in the message; objects in different frames; a covariance singular in
        the encounter plane; any message of the core (naming the parameter).
    """
    check_conjunction(conj)
    if hbr is None:
        hbr = conj.hbr
        if hbr is None:
            raise ValueError("hbr: the conjunction gives no hard-body radius; pass hbr (km)")
    hbr = float(hbr)
    if not (math.isfinite(hbr) and hbr > 0.0):
        raise ValueError("hbr: hard-body radius must be finite and > 0")
    _same_frame(conj.object1, conj.object2)
    x1, x2 = conj.object1.inertial_state(), conj.object2.inertial_state()
    cov6 = _rotated_covariance(conj.object1) + _rotated_covariance(conj.object2)
    r, v = x2[:3] - x1[:3], x2[3:] - x1[3:]
    cov = np.ascontiguousarray(cov6[:3, :3])
    pc = collision_probability(r, v, cov, hbr, method)
    dilution = _core.pc_dilution(r, v, cov, hbr, _method(method))
    speed = float(np.linalg.norm(v))
    e3 = v / speed
    validity = _validity(r, v, cov6, hbr, (_period(x1), _period(x2)))
    q1 = rtn_basis(x1[:3], x1[3:])
    return PcResult(pc=float(pc), method=method, hbr=hbr, pc_max=float(dilution.pc_max),
                    dilution_scale=float(dilution.scale), diluted=bool(dilution.diluted),
                    miss=float(np.linalg.norm(r - e3 * (e3 @ r))), relative_speed=speed,
                    covariance=q1.T @ cov @ q1, validity=validity)
