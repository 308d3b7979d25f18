"""A collision-avoidance maneuver flown in the nonlinear truth (binding
``wrap_reference_encounter.cpp``, header ``cw/reference_encounter.hpp``).

:func:`verify_cam` takes a conjunction and a designed burn (a ``cwpy.cam.CamDesign``) and flies
both objects under two-body gravity, or with ``gravity="j2"`` (``"j2-j4"``) two-body plus the
zonal harmonics, with SUNDIALS CVODE: back from the CDM's states at TCA to the burn start, then
forward with object 1 thrusting the linear-mass burn (its mass integrated, the exhaust direction
fixed in object 1's *actual* RSW frame) through a window about the TCA, where CVODE's root finding
locates the closest approach (the root of the range rate). It reports the new TCA, miss and Pc,
the linearization error of the design's CW (Yamanaka-Ankersen, Schweighart-Sedwick) prediction
and, as a check of the back-propagation, the unburned pair's miss in the same truth.

Frames: the conjunction's inertial frame (EME2000, GCRF, TEME; ITRF states are turned inertial
by :meth:`cwpy.ConjunctionObject.inertial_state`) for the integration; miss vectors in object 1's
RSW (= RTN) at the truth TCA. Units: km, s, kg, km/s; times UTC. The zonal field has its pole along
the frame's z axis. Not modelled: higher harmonics, drag, third bodies.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
import math
from typing import Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _core
from ._core import HAS_CVODE, J2_EARTH, MU_EARTH, R_EARTH
from ._checks import pair as _pair, scalar as _scalar, vec as _vec
from .collision_probability import collision_probability
from .conjunction import (Conjunction, ShortEncounterValidity, _period, _rotated_covariance,
                          _same_frame, _validity, check_conjunction)
from .typing import CvodeMethodArg

__all__ = ["CamVerification", "verify_cam", "fly_encounter", "encounter_burn", "GRAVITY_MODELS"]

Window = Union[None, float, Tuple[float, float]]

#: Earth's unnormalized zonal coefficients J3, J4 (EGM96), as cw/reference_integrator.hpp's.
J3_EARTH, J4_EARTH = -2.53265649e-6, -1.61962159e-6
#: The truth's gravity fields by name: the zonal coefficients (J2, J3, J4), None for the point mass.
GRAVITY_MODELS: Dict[str, Optional[Tuple[float, float, float]]] = {
    "two-body": None, "j2": (J2_EARTH, 0.0, 0.0), "j2-j4": (J2_EARTH, J3_EARTH, J4_EARTH)}


def _gravity(gravity: object, j2: Optional[float], j3: Optional[float],
             j4: Optional[float]) -> Tuple[str, Tuple[float, float, float]]:
    """(core gravity spelling, (J2, J3, J4)) of a gravity name and its coefficient overrides."""
    if not isinstance(gravity, str):
        raise TypeError(f"gravity: expected a name (str), got {type(gravity).__name__}")
    if gravity not in GRAVITY_MODELS:
        raise ValueError(f"gravity: {gravity!r} is not one of {', '.join(GRAVITY_MODELS)}")
    zonal = GRAVITY_MODELS[gravity]
    given = {"j2": j2, "j3": j3, "j4": j4}
    if zonal is None:
        extra = [k for k, v in given.items() if v is not None]
        if extra:
            raise ValueError(f"{extra[0]}: zonal coefficients need gravity='j2' or 'j2-j4'")
        return "two-body", (0.0, 0.0, 0.0)
    coefficients = tuple(zonal[i] if v is None else _scalar(v, k)
                         for i, (k, v) in enumerate(given.items()))
    return "zonal", coefficients  # type: ignore[return-value]


def _require_cvode(what: str) -> None:
    if not HAS_CVODE:
        raise RuntimeError(f"{what}: cwpy was built without SUNDIALS CVODE (cwpy.HAS_CVODE is False)")


def fly_encounter(object1: ArrayLike, object2: ArrayLike, window: Tuple[float, float], *,
                  burn: Optional["_core.EncounterBurn"] = None, rtol: float = 1e-12,
                  atol_position: float = 1e-15, atol_velocity: float = 1e-18,
                  atol_mass: float = 1e-12, method: CvodeMethodArg = "adams",
                  mu: float = MU_EARTH, gravity: str = "two-body", j2: Optional[float] = None,
                  j3: Optional[float] = None, j4: Optional[float] = None,
                  body_radius: float = R_EARTH) -> "_core.Encounter":
    """Both objects in the truth, object 1 flying ``burn``; closest approach by CVODE.

    Parameters
    ----------
    object1, object2 : array_like, shape (6,)
        Inertial states at ``t = 0`` (the epoch, e.g. the CDM's TCA), km and km/s.
    window : (float, float)
        Search interval of the closest approach, s from the epoch (``begin <= 0 <= end``).
    burn : _core.EncounterBurn, optional
        Object 1's burn on the same time axis (:func:`encounter_burn` builds it from a design).
    rtol, atol_position, atol_velocity, atol_mass : float
        CVODE tolerances (relative; km, km/s, kg).
    method : {"adams", "bdf"} or CvodeMethod
    mu : float
        Gravitational parameter, km^3/s^2.
    gravity : {"two-body", "j2", "j2-j4"}
        The field both objects fly in: the point mass, or with Earth's zonal J2 (J2 to J4), the
        accelerations of :func:`cwpy.reference.integrate_j2`, pole along the frame's z axis.
    j2, j3, j4 : float, optional
        Zonal coefficients in place of the ``gravity`` model's (dimensionless; 0 leaves one
        out); only with ``"j2"`` or ``"j2-j4"``.
    body_radius : float
        Equatorial radius of the zonal field, km.

    Returns
    -------
    _core.Encounter
        ``burned`` and ``nominal`` closest approaches (``time`` s, ``miss`` km, ``relative``
        inertial (6,), ``relative_rsw`` in object 1's RSW with the velocity relative to the
        rotating frame, ``local_minimum``), ``deviation_rsw`` (burned minus nominal object 1 at
        ``t = 0`` in the nominal object 1's RSW: the CW state of the maneuver),
        ``deviation_at_tca`` (inertial, at the burned TCA), ``object1_start``,
        ``object2_start`` (the states back-propagated to ``start_time``), ``final_mass``.

    Raises
    ------
    ValueError
        With the core's message naming the parameter (``"window: ..."``, ``"m0: ..."``); also
        before integrating when the span (back to ``min(burn.start, window[0])``, then forward to
        ``window[1]``) times object 1's mean motion is above ``cwpy.limits``'
        ``max_integration_phase`` (docs/contract.md).
    KeyboardInterrupt
        On Ctrl-C (the CVODE run polls for it; no partial result).
    """
    _require_cvode("fly_encounter")
    lo, hi = (_scalar(w, "window") for w in _pair(window, "window", "a pair (begin, end), s"))
    field, (c2, c3, c4) = _gravity(gravity, j2, j3, j4)
    return _core.integrate_encounter(
        _vec(object1, "object1", 6), _vec(object2, "object2", 6), burn, lo, hi,
        _scalar(rtol, "rtol"), _scalar(atol_position, "atol_position"),
        _scalar(atol_velocity, "atol_velocity"), _scalar(atol_mass, "atol_mass"), method,
        _scalar(mu, "mu"), field, c2, c3, c4, _scalar(body_radius, "body_radius"))


def encounter_burn(design: Any) -> Optional["_core.EncounterBurn"]:
    """Object 1's burn of a CAM design on the encounter axis (t = 0 at the CDM's TCA).

    The burn starts at ``-design.start_before_tca``, lasts ``design.duration`` at the flow
    ``design.mdot`` from the vehicle's ``m0`` (burnout at ``vehicle.dry_mass``), and expels its
    exhaust at ``vehicle.ve`` along ``design.direction`` (unit, object 1's RSW): object 1
    accelerates the other way. None when the design burns nothing (zero duration or flow).
    """
    duration, mdot = float(design.duration), float(design.mdot)
    if duration == 0.0 or mdot == 0.0:
        return None
    direction = _vec(design.direction, "design.direction", 3)
    norm = float(np.linalg.norm(direction))
    if not abs(norm - 1.0) <= 1e-9:
        raise ValueError(f"design.direction: must be a unit vector (|d| = {norm:.12g})")
    ve = float(design.vehicle.ve)
    return _core.EncounterBurn(start=-float(design.start_before_tca), duration=duration,
                               m0=float(design.vehicle.m0), mdot=mdot,
                               dry_mass=float(design.vehicle.dry_mass), ve=ve * direction)


@dataclasses.dataclass(frozen=True)
class CamVerification:
    """The designed burn flown in the CVODE nonlinear model of both objects (two-body, or with
    the zonal harmonics: ``gravity``).

    Attributes
    ----------
    tca : datetime.datetime
        TCA of the maneuvered pair in truth, UTC.
    tca_shift : float
        Truth TCA minus the CDM's TCA, s.
    miss : float
        Truth miss at the truth TCA, km.
    miss_vector : ndarray, shape (3,)
        Object 2 minus object 1 at the truth TCA, in object 1's RSW there, km.
    pc : float
        2D Pc at the truth TCA: the CDM's combined covariance (the objects' RTN covariances
        rotated into the inertial frame and summed, unchanged by a deterministic burn) in the
        encounter plane of the truth relative velocity.
    pc_max : float
        The design's threshold.
    meets : bool
        ``pc <= pc_max`` and ``miss >= hbr``.
    linear_miss : float
        The design's (linear-model) miss after the burn, km.
    linearization_error : float
        ``|miss_vector - design.miss_vector_after|``, km.
    miss_nominal_truth : float
        Closest approach of the unburned pair in the same truth, km: it reproduces the CDM's
        miss when the back-and-forth propagation is sound.
    sgp4_miss : float or None
        For a TLE conjunction with ``tles`` given: the miss with object 2 by SGP4 and object 1 by
        SGP4 plus the burn's deviation from the truth (see :func:`verify_cam`), km; else None.
    nominal_tca_shift : float
        TCA of the unburned pair in truth minus the CDM's TCA, s.
    deviation : ndarray, shape (6,)
        Burned minus nominal object 1 at the CDM's TCA, in the nominal object 1's RSW (km, km/s;
        velocity relative to the rotating frame): the truth of the design's CW deviation.
    final_mass : float
        Object 1's mass after the burn, kg (integrated).
    validity : ShortEncounterValidity
        Whether the 2D Pc holds at the truth TCA (:class:`cwpy.ShortEncounterValidity`).
    local_minimum : bool
        False when the smallest range over the window is at its edge (no root of the range
        rate there: widen ``window``).
    gravity : str
        The truth's field: ``"two-body"``, ``"j2"`` or ``"j2-j4"``.
    """

    tca: _dt.datetime
    tca_shift: float
    miss: float
    miss_vector: np.ndarray
    pc: float
    pc_max: float
    meets: bool
    linear_miss: float
    linearization_error: float
    miss_nominal_truth: float
    sgp4_miss: Optional[float]
    nominal_tca_shift: float
    deviation: np.ndarray
    final_mass: float
    validity: ShortEncounterValidity
    local_minimum: bool
    gravity: str = "two-body"

    def to_dict(self) -> Dict[str, Any]:
        """JSON-able dictionary; keys carry their units."""
        return {
            "tca_utc": self.tca.isoformat(), "tca_shift_s": self.tca_shift,
            "miss_km": self.miss, "miss_vector_rsw_km": [float(x) for x in self.miss_vector],
            "pc": self.pc, "pc_max": self.pc_max, "meets": self.meets,
            "linear_miss_km": self.linear_miss,
            "linearization_error_km": self.linearization_error,
            "miss_nominal_truth_km": self.miss_nominal_truth, "sgp4_miss_km": self.sgp4_miss,
            "nominal_tca_shift_s": self.nominal_tca_shift,
            "deviation_rsw_km_kms": [float(x) for x in self.deviation],
            "final_mass_kg": self.final_mass, "short_encounter_valid": self.validity.holds,
            "local_minimum": self.local_minimum, "gravity": self.gravity,
        }


def _window(window: Window, x1: np.ndarray) -> Tuple[float, float]:
    """The search window about TCA (s); default a quarter of object 1's period either side."""
    if window is None:
        half = _period(x1) / 4.0
        if not math.isfinite(half):
            raise ValueError("window: object 1 is not on an ellipse; give the window (s)")
        return -half, half
    if np.ndim(window) == 0:
        half = _scalar(window, "window")
        if not (math.isfinite(half) and half > 0.0):
            raise ValueError("window: half-width must be finite and > 0 (s)")
        return -half, half
    lo, hi = _pair(window, "window", "a half-width or a pair (begin, end), s")
    return _scalar(lo, "window"), _scalar(hi, "window")


def _sgp4_miss(conj: Conjunction, tles: Sequence[Any], enc: "_core.Encounter") -> float:
    """Closest approach of SGP4's object 2 and SGP4's object 1 displaced by the truth deviation.

    delta(t) = delta(t_c) + delta'(t_c) (t - t_c) about the truth TCA t_c (its curvature,
    ~n^2 |delta| (t - t_c)^2 / 2, is negligible over the ms-to-s between the two TCAs).
    """
    from .tle import _illinois, _Pair, _satrec
    if len(tles) != 2:
        raise ValueError("tles: expected the two objects' elements (tle1, tle2)")
    pair = _Pair(_satrec(tles[0], "tle1"), _satrec(tles[1], "tle2"), conj.tca)
    t_c = float(enc.burned.time)
    d = np.asarray(enc.deviation_at_tca)

    def relative(t: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        r1, v1, r2, v2 = pair.states(t)
        return r2 - r1 - (d[:3] + np.outer(t - t_c, d[3:])), v2 - v1 - d[3:]

    def range_rate(t: np.ndarray) -> np.ndarray:
        dr, dv = relative(np.asarray(t, dtype=float))
        out: np.ndarray = np.einsum("ij,ij->i", dr, dv)
        return out

    half = 1.0
    limit = _period(conj.object1.inertial_state()) / 8.0
    while True:
        a, b = np.array([t_c - half]), np.array([t_c + half])
        fa, fb = range_rate(a), range_rate(b)
        if fa[0] < 0.0 <= fb[0]:
            break
        half *= 2.0
        if half > limit:
            raise ValueError("tles: no SGP4 closest approach within an eighth of an orbit of the "
                             "truth TCA (are these the conjunction's elements?)")
    root = _illinois(range_rate, a, b, fa, fb, xtol=1e-7)
    dr, _ = relative(root)
    return float(np.linalg.norm(dr[0]))


def verify_cam(conj: Conjunction, design: Any, *, rtol: float = 1e-12, window: Window = None,
               tles: Optional[Sequence[Any]] = None, method: CvodeMethodArg = "adams",
               gravity: str = "two-body") -> CamVerification:
    """Fly a CAM design in the nonlinear truth; the miss and Pc at the new TCA.

    Both objects' CDM states at TCA are propagated back (CVODE, in the ``gravity`` field) to the
    burn start, then
    forward with object 1 flying the design's linear-mass burn, its mass a state and its exhaust
    direction fixed in object 1's actual RSW frame; the closest approach near TCA is the root of
    the range rate found by CVODE. The unburned pair is flown alongside (``miss_nominal_truth``).

    Parameters
    ----------
    conj : Conjunction
        From :func:`cwpy.read_cdm` or :meth:`cwpy.tle.TleApproach.to_conjunction`.
    design : cwpy.cam.CamDesign
        Read through ``start_before_tca``, ``duration``, ``mdot``, ``direction`` (unit exhaust
        direction, RSW of object 1), ``vehicle.m0``, ``vehicle.ve``, ``vehicle.dry_mass``,
        ``hbr``, ``pc_max``, ``method``, ``miss_vector_after`` and ``miss_after``.
    rtol : float
        CVODE relative tolerance.
    window : float or (float, float), optional
        Where to look for the closest approach, s from the CDM's TCA: a half-width or
        ``(begin, end)`` with ``begin <= 0 <= end``. Default: a quarter of object 1's period
        either side.
    tles : pair of TLE inputs, optional
        For a TLE conjunction, the two objects' elements (as for :func:`cwpy.screen_tle`): fills
        ``sgp4_miss``. SGP4 cannot fly a burn, so object 2 is SGP4's and object 1 is SGP4's
        nominal plus the burn's deviation from the truth (burned minus unburned object 1, which
        the perturbations SGP4 adds barely change over a few orbits); the closest approach is
        the root of that pair's range rate.
    method : {"adams", "bdf"} or CvodeMethod
    gravity : {"two-body", "j2", "j2-j4"}
        The truth's field for both objects, the backward coast included: the point mass, or with
        Earth's zonal J2 (J2, J3 and J4), pole along the frame's z axis (:func:`fly_encounter`).
        A design of any deviation model (``design.model``: CW, YA or SS) can be flown in either.

    Returns
    -------
    CamVerification

    Raises
    ------
    ValueError
        Objects in different frames, a non-unit direction, bad tolerances or window, a burn the
        core refuses (its message names the member), ``tles`` that do not reach the TCA.
    RuntimeError
        When cwpy was built without SUNDIALS.
    """
    _require_cvode("verify_cam")
    check_conjunction(conj)
    if not all(hasattr(design, k) for k in ("start_before_tca", "duration", "mdot", "direction",
                                            "vehicle", "hbr", "pc_max", "method")):
        raise TypeError("design: expected a cwpy.CamDesign (cwpy.design_cam), got "
                        f"{type(design).__name__}")
    _same_frame(conj.object1, conj.object2)
    x1, x2 = conj.object1.inertial_state(), conj.object2.inertial_state()
    enc = fly_encounter(x1, x2, _window(window, x1), burn=encounter_burn(design), rtol=rtol,
                        method=method, gravity=gravity)
    burned = enc.burned
    r, v = np.asarray(burned.relative[:3]), np.asarray(burned.relative[3:])
    cov6 = _rotated_covariance(conj.object1) + _rotated_covariance(conj.object2)
    hbr = float(design.hbr)
    pc = float(collision_probability(r, v, np.ascontiguousarray(cov6[:3, :3]), hbr,
                                     design.method))
    validity = _validity(r, v, cov6, hbr, (_period(x1), _period(x2)))
    miss_vector = np.array(burned.relative_rsw[:3])
    miss_vector.setflags(write=False)
    deviation = np.array(enc.deviation_rsw)
    deviation.setflags(write=False)
    linear = _vec(design.miss_vector_after, "design.miss_vector_after", 3)
    pc_max = float(design.pc_max)
    miss = float(burned.miss)
    return CamVerification(
        tca=conj.tca + _dt.timedelta(seconds=float(burned.time)), tca_shift=float(burned.time),
        miss=miss, miss_vector=miss_vector, pc=pc, pc_max=pc_max,
        meets=bool(pc <= pc_max and miss >= hbr), linear_miss=float(design.miss_after),
        linearization_error=float(np.linalg.norm(miss_vector - linear)),
        miss_nominal_truth=float(enc.nominal.miss),
        sgp4_miss=None if tles is None else _sgp4_miss(conj, tles, enc),
        nominal_tca_shift=float(enc.nominal.time), deviation=deviation,
        final_mass=float(enc.final_mass), validity=validity,
        local_minimum=bool(burned.local_minimum), gravity=gravity)
