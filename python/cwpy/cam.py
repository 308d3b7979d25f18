"""Collision-avoidance maneuver (CAM) of a conjunction: the least-propellant finite burn of
object 1 that brings the Pc at TCA under a threshold, its impulsive limit, and the lead-time trade.

Object 1 (the chief) maneuvers; object 2 is the debris; relative = object 2 - object 1. Vectors are
in object 1's RTN (= RSW) axes at TCA. Units: km, s, kg, km/s, km^2.

The burn only moves object 1: its deviation from its own unburned orbit follows the CW model about
object 1 (mean motion from its osculating semi-major axis) from the burn start, and the relative
position at TCA becomes ``r - delta_r(TCA)``. The new closest approach is the rectilinear one
(projection on the encounter plane of the relative velocity), the combined covariance is the
CDM's, and the Pc is the 2D short-encounter one (:func:`cwpy.conjunction_pc`). The search, the
Pc requirement (Mahalanobis form, then the exact Pc) and the impulsive limit (secular equation)
are in C++: ``include/cw/cam.hpp``.

Model choice (``model="auto"``): CW about object 1 for eccentricity ``e < ECCENTRICITY_BOUND``;
from it on the Yamanaka-Ankersen model about object 1's ellipse (the Duhamel integral of its STM
with the falling mass, ``include/cw/eccentric_burn.hpp``). ``model="schweighart-sedwick"`` (or a
:class:`cwpy.SchweighartSedwick`) designs with the Schweighart-Sedwick J2 model of object 1's orbit
instead, for a near-circular object 1; ``"cw"`` and ``"yamanaka-ankersen"`` force those. The
design's ``model`` and ``model_reason`` say which and why. A pass where the short-encounter (2D) Pc
assumption fails gets a :class:`cwpy.LinearizationWarning`.
"""

from __future__ import annotations

import dataclasses
import math
import warnings
from typing import Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._checks import pair as _pair, scalar as _num, vec as _vec
from ._core import MU_EARTH
from .burns import LinearMassBurn
from .cam_vehicle import Vehicle
from .conjunction import Conjunction, check_conjunction, conjunction_pc, relative_state_rtn
from .diagnostics import LinearizationWarning
from .schweighart_sedwick import ClohessyWiltshire, SchweighartSedwick

__all__ = ["Vehicle", "CamDesign", "ImpulsiveCam", "CamTrade", "CamInfeasibility", "design_cam",
           "cam_trade", "ECCENTRICITY_BOUND", "CAM_MODELS"]

#: Why a CAM is infeasible (``cw::CamInfeasibility``): NONE, PROPELLANT, TIME.
CamInfeasibility = _core.CamInfeasibility

#: Largest eccentricity of object 1 for which the circular CW model of the burn's deviation is
#: used; from it on design_cam uses the Yamanaka-Ankersen model. Measured (tests/python/test_cam.py::test_eccentricity_bound): over one
#: orbit the CW impulse response Phi_rv differs from the Yamanaka-Ankersen one by ~2.4 e relative
#: (max over the start anomaly), so e < 0.01 keeps the designed miss within ~2.5 %.
ECCENTRICITY_BOUND = 0.01
#: Default relative design margin on pc_max against the linearization (design_cam's pc_margin):
#: the truth/linear Pc ratio of designs at pc_max = 1e-4 and 1e-6 on the eight CARA conjunctions
#: and the sample message reaches 1.029 (tests/python/test_cam_truth.py measures it).
PC_MARGIN = 0.05

_AXES = ("free", "radial", "along-track", "normal", "best-axis")

#: The deviation models :func:`design_cam` takes by name: ``"auto"`` (CW below
#: :data:`ECCENTRICITY_BOUND`, Yamanaka-Ankersen from it on), or the one named.
CAM_MODELS = ("auto", "cw", "yamanaka-ankersen", "schweighart-sedwick")
#: The core's eccentricity bound that makes "cw" never switch to Yamanaka-Ankersen (e < 1 always).
_NEVER_ECCENTRIC = 1.0
CamModelArg = Union[str, SchweighartSedwick, ClohessyWiltshire]


@dataclasses.dataclass(frozen=True)
class ImpulsiveCam:
    """The impulsive limit: one delta-v of object 1 at the burn start.

    Attributes
    ----------
    feasible : bool
        The requirement is met and the delta-v fits the propellant.
    start_before_tca : float
        s.
    delta_v_vector : ndarray, shape (3,)
        Velocity change of object 1, km/s (RSW).
    delta_v : float
        km/s.
    propellant : float
        m0 (1 - exp(-dv / ve)), kg.
    pc_after : float
    miss_after : float
        km (encounter plane).
    position_after : ndarray, shape (3,)
        Relative position at the CDM TCA after the impulse, km (RSW). (Added to the contract.)
    """

    feasible: bool
    start_before_tca: float
    delta_v_vector: np.ndarray
    delta_v: float
    propellant: float
    pc_after: float
    miss_after: float
    position_after: np.ndarray

    def to_dict(self) -> Dict[str, Any]:
        """JSON-able, keys with units."""
        return {"feasible": self.feasible, "start_before_tca_s": self.start_before_tca,
                "delta_v_vector_km_s": self.delta_v_vector.tolist(), "delta_v_km_s": self.delta_v,
                "propellant_kg": self.propellant, "pc_after": self.pc_after,
                "miss_after_km": self.miss_after,
                "position_after_km": self.position_after.tolist()}


@dataclasses.dataclass(frozen=True)
class CamDesign:
    """A designed collision-avoidance maneuver (see :func:`design_cam`).

    Attributes
    ----------
    feasible : bool
    reason : str
        ``""``, or why infeasible (too little propellant / time).
    infeasibility : CamInfeasibility
        The same as an enum (NONE when feasible). (Added to the contract.)
    start_before_tca : float
        s (> 0): the burn starts at TCA - start_before_tca.
    duration : float
        s.
    mdot : float
        kg/s.
    propellant : float
        kg.
    delta_v : float
        ve ln(m0 / (m0 - propellant)), km/s.
    direction : ndarray, shape (3,)
        Unit exhaust-velocity direction, RSW of object 1.
    pc_before, pc_after, pc_max : float
    hbr : float
        km.
    method : str
        ``"foster"`` or ``"chan"``.
    best_pc : float
        Lowest Pc reachable (= pc_after when feasible).
    miss_before, miss_after : float
        Closest approach in the encounter plane, km.
    miss_vector_before, miss_vector_after : ndarray, shape (3,)
        km, RSW at TCA (encounter-plane components).
    tca_shift : float
        New TCA - CDM TCA, s (linear model).
    encounter_covariance : ndarray, shape (2, 2)
        km^2, in the encounter plane.
    encounter_basis : ndarray, shape (2, 3)
        Rows: the encounter-plane axes in RSW (first along the nominal miss).
    model : str
        ``"CW"``, ``"YA"`` (Yamanaka-Ankersen, for e >= ECCENTRICITY_BOUND) or ``"SS"``
        (Schweighart-Sedwick J2, when requested).
    model_reason : str
    n : float
        Mean motion used, rad/s.
    impulsive : ImpulsiveCam
    vehicle : Vehicle
    depletes : bool
        The burn ends at the dry mass. (Added.)
    window_before_tca : float
        s: the origin t = 0 of :meth:`burn` is TCA - window_before_tca (lead_time[1]). (Added.)
    short_encounter_valid : bool
        Whether the 2D Pc's short-encounter assumption holds for the nominal pass. (Added.)
    pc_target : float
        The Pc the linear design aims at: ``pc_max (1 - pc_margin)`` (see :func:`design_cam`).
    """

    feasible: bool
    reason: str
    start_before_tca: float
    duration: float
    mdot: float
    propellant: float
    delta_v: float
    direction: np.ndarray
    pc_before: float
    pc_after: float
    pc_max: float
    hbr: float
    method: str
    best_pc: float
    miss_before: float
    miss_after: float
    miss_vector_before: np.ndarray
    miss_vector_after: np.ndarray
    tca_shift: float
    encounter_covariance: np.ndarray
    encounter_basis: np.ndarray
    model: str
    model_reason: str
    n: float
    impulsive: ImpulsiveCam
    vehicle: Vehicle
    infeasibility: Any = None
    depletes: bool = False
    window_before_tca: float = 0.0
    short_encounter_valid: bool = True
    pc_target: float = math.nan

    def burn(self) -> Optional[LinearMassBurn]:
        """The burn on the chief, or None when infeasible or no burn is needed.

        Time axis: t = 0 at TCA - ``window_before_tca`` (the burn window's origin, the earliest
        start allowed), so ``start = window_before_tca - start_before_tca`` and TCA is at
        ``t = window_before_tca``.
        """
        if not self.feasible or self.duration <= 0.0:
            return None
        v = self.vehicle
        return LinearMassBurn(v.m0, self.mdot, v.ve * self.direction, on="chief",
                              start=self.window_before_tca - self.start_before_tca,
                              duration=self.duration, dry_mass=v.dry_mass)

    def to_dict(self) -> Dict[str, Any]:
        """JSON-able, keys with units."""
        return {
            "feasible": self.feasible, "reason": self.reason,
            "start_before_tca_s": self.start_before_tca, "duration_s": self.duration,
            "mdot_kg_s": self.mdot, "propellant_kg": self.propellant,
            "delta_v_km_s": self.delta_v, "direction_rsw": self.direction.tolist(),
            "pc_before": self.pc_before, "pc_after": self.pc_after, "pc_max": self.pc_max,
            "hbr_km": self.hbr, "method": self.method, "best_pc": self.best_pc,
            "miss_before_km": self.miss_before, "miss_after_km": self.miss_after,
            "miss_vector_before_km": self.miss_vector_before.tolist(),
            "miss_vector_after_km": self.miss_vector_after.tolist(),
            "tca_shift_s": self.tca_shift,
            "encounter_covariance_km2": self.encounter_covariance.tolist(),
            "encounter_basis_rsw": self.encounter_basis.tolist(),
            "model": self.model, "model_reason": self.model_reason, "n_rad_s": self.n,
            "depletes": self.depletes, "window_before_tca_s": self.window_before_tca,
            "short_encounter_valid": self.short_encounter_valid,
            "impulsive": self.impulsive.to_dict(), "vehicle": self.vehicle.to_dict(),
        }


def _readonly(a: Any) -> np.ndarray:
    out = np.array(a, dtype=float)
    out.setflags(write=False)  # frozen dataclasses hold read-only arrays
    return out


def _chief_orbit(conj: Conjunction) -> Tuple[float, float, float, float]:
    """Object 1's osculating orbit at TCA: mean motion (rad/s), eccentricity, true anomaly (rad)
    and semi-major axis (km)."""
    x1 = conj.object1.inertial_state()
    r, v = x1[:3], x1[3:]
    rn = float(np.linalg.norm(r))
    inv_a = 2.0 / rn - float(v @ v) / MU_EARTH
    if not inv_a > 0.0:
        raise ValueError("conj.object1: the maneuvering object's orbit is not elliptic")
    a = 1.0 / inv_a
    evec = ((v @ v - MU_EARTH / rn) * r - (r @ v) * v) / MU_EARTH
    ecc = float(np.linalg.norm(evec))
    # true anomaly from e cos nu = p / r - 1 and e sin nu = (r . v) sqrt(p / mu) / r
    p = float(np.linalg.norm(np.cross(r, v))) ** 2 / MU_EARTH
    nu = math.atan2(float(r @ v) * math.sqrt(p / MU_EARTH) / rn, p / rn - 1.0)
    return math.sqrt(MU_EARTH / a ** 3), ecc, nu, a


def _model_reason(enc: Dict[str, Any], model: str, requested: str) -> str:
    """Why the deviation model was chosen (CamDesign.model_reason): the eccentricity rule, or the
    request."""
    ecc, a = enc["e"], enc["a"]
    cw_error = f"CW would err by ~{2.4 * ecc:.0%} in the designed miss"
    if model == "SS":
        ss = enc["ss"]
        return (f"requested: schweighart-sedwick J2 about object 1's orbit (r = "
                f"{float(ss.radius):.1f} km, i = {math.degrees(float(ss.inclination)):.2f} deg"
                f"{'' if requested == 'schweighart-sedwick' else ', the given model'}; "
                f"e = {ecc:.3g} < {ECCENTRICITY_BOUND})")
    if requested == "auto":
        if model == "CW":
            return (f"e = {ecc:.3g} < {ECCENTRICITY_BOUND}: circular CW about object 1 "
                    f"(a = {a:.1f} km)")
        return (f"e = {ecc:.3g} >= {ECCENTRICITY_BOUND}: yamanaka-ankersen about object 1's "
                f"ellipse (a = {a:.1f} km; {cw_error})")
    if model == "CW":
        warning = f"; {cw_error}" if ecc >= ECCENTRICITY_BOUND else ""
        return (f"requested: circular CW about object 1 (n = {enc['n']:.6g} rad/s, "
                f"e = {ecc:.3g}{warning})")
    return (f"requested: yamanaka-ankersen about object 1's ellipse (e = {ecc:.3g}, "
            f"a = {a:.1f} km)")


def _deviation_model(model: object, enc: Dict[str, Any]) -> Tuple[str, float]:
    """The requested deviation model: its name and the core's eccentricity bound; the SS model
    (or the given CW mean motion) goes into ``enc``. SS is refused for an eccentric object 1."""
    if isinstance(model, ClohessyWiltshire):
        enc["n"] = model.n
        return "cw", _NEVER_ECCENTRIC
    if isinstance(model, _core.SchweighartSedwick):
        requested, enc["ss"] = "schweighart-sedwick (given)", model
    elif not isinstance(model, str):
        raise TypeError(f"model: expected one of {', '.join(CAM_MODELS)}, a "
                        f"cwpy.SchweighartSedwick or a cwpy.ClohessyWiltshire, got "
                        f"{type(model).__name__}")
    elif model not in CAM_MODELS:
        raise ValueError(f"model: {model!r} is not one of {', '.join(CAM_MODELS)}")
    elif model == "cw":
        return model, _NEVER_ECCENTRIC
    elif model == "yamanaka-ankersen":
        return model, 0.0
    elif model == "auto":
        return model, ECCENTRICITY_BOUND
    else:
        requested = model
    if enc["e"] >= ECCENTRICITY_BOUND:
        raise ValueError("model: schweighart-sedwick linearizes about a circular orbit, and "
                         f"object 1's e = {enc['e']:.3g} >= ECCENTRICITY_BOUND = "
                         f"{ECCENTRICITY_BOUND} (use model='auto' or 'yamanaka-ankersen')")
    if "ss" not in enc:
        enc["ss"] = SchweighartSedwick(enc["a"], enc["inclination"])
    return requested, ECCENTRICITY_BOUND


def _direction(direction: Union[str, Sequence[float], np.ndarray]) -> Tuple[str, np.ndarray]:
    if isinstance(direction, (bytes, bytearray)):
        raise TypeError("direction: expected a name (str) or a vector")
    if isinstance(direction, str):
        if direction not in _AXES:
            raise ValueError(f"direction: {direction!r} is not one of {', '.join(_AXES)} "
                             "or a vector")
        return direction, np.zeros(3)
    u = _vec(direction, "direction", 3)
    if not np.all(np.isfinite(u)) or not np.linalg.norm(u) > 0.0:
        raise ValueError("direction: a direction vector must be 3 finite, not all zero, values")
    return "fixed", u / np.linalg.norm(u)


def _check_vehicle(vehicle: object) -> None:
    if not isinstance(vehicle, Vehicle):
        raise TypeError(f"vehicle: expected a cwpy.Vehicle, got {type(vehicle).__name__}")


def _check_number(value: float, name: str, rule: str, ok: bool) -> None:
    if not (math.isfinite(value) and ok):
        raise ValueError(f"{name}: {rule}")


def _encounter(conj: Conjunction, hbr: Optional[float], method: str) -> Dict[str, Any]:
    """The inputs of the C++ design: r, v, v_rot, combined covariance (RSW), hbr, n, model."""
    pcr = conjunction_pc(conj, hbr=hbr, method=method)  # type: ignore[arg-type]
    rel = relative_state_rtn(conj.object1, conj.object2)
    x1 = conj.object1.inertial_state()
    omega = float(np.linalg.norm(np.cross(x1[:3], x1[3:]))) / float(x1[:3] @ x1[:3])
    v_rot = rel[3:] - np.cross([0.0, 0.0, omega], rel[:3])
    n, ecc, nu, a = _chief_orbit(conj)
    h = np.cross(x1[:3], x1[3:])
    inclination = math.acos(max(-1.0, min(1.0, float(h[2]) / float(np.linalg.norm(h)))))
    if not pcr.valid:
        warnings.warn("design_cam: the short-encounter (2D) Pc assumption fails for this pass",
                      LinearizationWarning, stacklevel=3)
    return {"r": rel[:3], "v": rel[3:], "v_rot": v_rot,
            "cov": np.ascontiguousarray(pcr.covariance), "hbr": pcr.hbr, "n": n, "e": ecc,
            "nu": nu, "a": a, "inclination": inclination, "valid": pcr.valid}


def _reason_for(req: "_Request", model: Any) -> Tuple[str, str]:
    """(model, model_reason) of a design from the C++ model used."""
    enc = req.enc
    name = model.label
    reason = _model_reason(enc, name, req.requested_model)
    if not enc["valid"]:
        reason += "; the short-encounter (2D) Pc assumption fails for this pass"
    return name, reason


def _impulsive(d: Dict[str, Any]) -> ImpulsiveCam:
    return ImpulsiveCam(bool(d["feasible"]), float(d["start_before_tca"]),
                        _readonly(d["delta_v_vector"]), float(d["delta_v"]),
                        float(d["propellant"]), float(d["pc_after"]), float(d["miss_after"]),
                        _readonly(d["position_after"]))


def _reason(d: Dict[str, Any], pc_max: float) -> str:
    if d["feasible"]:
        return ""
    what = ("too little propellant" if d["reason"] == CamInfeasibility.PROPELLANT
            else "too little time")
    return (f"{what}: the lowest Pc reachable is {d['best_pc']:.3e} > the design target "
            f"{pc_max:.3g} "
            "(or the miss stays under the HBR)")


def design_cam(conj: Conjunction, vehicle: Vehicle, pc_max: float = 1e-4, *,
               hbr: Optional[float] = None,
               lead_time: Tuple[float, Optional[float]] = (600.0, None), margin: float = 60.0,
               direction: Union[str, Sequence[float], np.ndarray] = "free",
               method: str = "foster", pc_margin: float = PC_MARGIN,
               model: CamModelArg = "auto", **search: int) -> CamDesign:
    """Least-propellant finite burn of object 1 with Pc <= pc_max and miss >= HBR at TCA.

    Parameters
    ----------
    conj : Conjunction
        From :func:`cwpy.read_cdm` (object 1 maneuvers).
    vehicle : Vehicle
    pc_max : float, optional
        Pc threshold, 0 < pc_max < 1.
    hbr : float, optional
        Combined hard-body radius, km; default the message's.
    lead_time : (float, float or None), optional
        (earliest, latest) burn START, s BEFORE TCA: the start lies in
        [TCA - lead_time[1], TCA - lead_time[0]]; None: one orbit period of object 1.
    margin : float, optional
        The burn must END at least ``margin`` s before TCA (>= 0, < lead_time[0]).
    direction : str or array_like, optional
        ``"free"``, ``"radial"``, ``"along-track"``, ``"normal"``, ``"best-axis"`` or a vector
        (RSW, fixed exhaust direction).
    method : {"foster", "chan"}
    pc_margin : float, optional
        Relative design margin against the CW linearization, in [0, 1): the linear design aims
        at ``pc_max (1 - pc_margin)`` so that the plan flown in the nonlinear truth
        (:func:`cwpy.verify_cam`) stays under ``pc_max``. The default (:data:`PC_MARGIN`, 5 %)
        covers the largest truth/linear Pc ratio measured on the test conjunctions, 1.029.
    model : {"auto", "cw", "yamanaka-ankersen", "schweighart-sedwick"} or model object, optional
        The linear model of object 1's deviation under the burn. ``"auto"``: CW below
        :data:`ECCENTRICITY_BOUND`, Yamanaka-Ankersen from it on. ``"schweighart-sedwick"``: the
        Schweighart-Sedwick J2 model of object 1's osculating orbit (radius its semi-major axis,
        its inclination in the conjunction's inertial frame), or the given
        :class:`cwpy.SchweighartSedwick`; refused (ValueError) when object 1's eccentricity is
        at least :data:`ECCENTRICITY_BOUND`. ``"cw"`` / a :class:`cwpy.ClohessyWiltshire` (its
        mean motion) and ``"yamanaka-ankersen"`` force those models (docs/j2.md).
    **search : int
        ``start_samples`` (48), ``mdot_samples`` (7), ``duration_samples`` (24): the grids of the
        search (cw::DesignOptions).

    Returns
    -------
    CamDesign

    Raises
    ------
    ValueError
        Naming the parameter: pc_max outside (0, 1), margin < 0, a lead time ending after
        TCA - margin, dry_mass >= m0, no HBR, a bad direction, ...
    """
    req = _request(conj, vehicle, pc_max, hbr, margin, direction, method, pc_margin, search,
                   model)
    lo, hi = _pair(lead_time, "lead_time", "a pair (latest, earliest) of burn starts, s before TCA")
    lo = _num(lo, "lead_time")
    hi_f = math.nan if hi is None else _num(hi, "lead_time")
    _check_number(lo, "lead_time", "the latest start lead_time[0] must be finite and more than "
                  f"margin = {req.margin} s before TCA", lo > req.margin)
    d = _core.design_cam(*_core_problem(req), lo, hi_f, *_core_options(req),
                         **_core_keywords(req), model=req.enc.get("ss"))
    return _design_from(d, req)


@dataclasses.dataclass(frozen=True)
class _Request:
    """The validated inputs of a C++ CAM design (design_cam, cam_trade)."""

    conj: Conjunction
    vehicle: Vehicle
    pc_max: float
    target: float
    margin: float
    method: str
    mode: str
    fixed: np.ndarray
    search: Dict[str, int]
    enc: Dict[str, Any]
    requested_model: str = "auto"
    eccentricity_bound: float = ECCENTRICITY_BOUND


def _request(conj: Conjunction, vehicle: Vehicle, pc_max: float, hbr: Optional[float],
             margin: float, direction: Union[str, Sequence[float], np.ndarray], method: str,
             pc_margin: float, search: Dict[str, int], model: object = "auto") -> _Request:
    check_conjunction(conj)
    _check_vehicle(vehicle)
    pc_max, margin = _num(pc_max, "pc_max"), _num(margin, "margin")
    _check_number(pc_max, "pc_max", "the Pc threshold must satisfy 0 < pc_max < 1",
                  0.0 < pc_max < 1.0)
    _check_number(margin, "margin", "must be finite and >= 0 (s)", margin >= 0.0)
    pc_margin = _num(pc_margin, "pc_margin")
    _check_number(pc_margin, "pc_margin", "must satisfy 0 <= pc_margin < 1",
                  0.0 <= pc_margin < 1.0)
    if hbr is not None:
        hbr = _num(hbr, "hbr")
    mode, fixed = _direction(direction)
    unknown = set(search) - {"start_samples", "mdot_samples", "duration_samples"}
    if unknown:
        raise ValueError(f"search: unknown option(s) {', '.join(sorted(unknown))}")
    enc = _encounter(conj, hbr, method)
    requested, bound = _deviation_model(model, enc)
    return _Request(conj, vehicle, pc_max, pc_max * (1.0 - pc_margin), margin, method, mode,
                    fixed, dict(search), enc, requested, bound)


def _core_problem(req: _Request) -> Tuple[Any, ...]:
    """The leading positional arguments of _core.design_cam / cam_trade (up to pc_max)."""
    e, v = req.enc, req.vehicle
    return (e["r"], e["v"], e["v_rot"], e["cov"], e["hbr"], e["n"], v.m0, v.dry_mass,
            v.mdot_range[0], v.mdot_range[1], v.ve, req.target)


def _core_options(req: _Request) -> Tuple[Any, ...]:
    """The positional arguments after the lead times (margin to fixed)."""
    return (req.margin, req.method, req.mode, req.fixed)


def _core_keywords(req: _Request) -> Dict[str, Any]:
    return dict(req.search, e=req.enc["e"], nu=req.enc["nu"],
                eccentricity_bound=req.eccentricity_bound)


def _design_from(d: Dict[str, Any], req: _Request) -> CamDesign:
    """A CamDesign from the C++ plan dict."""
    enc, target = req.enc, req.target
    model, model_reason = _reason_for(req, d["model"])
    return CamDesign(
        feasible=bool(d["feasible"]), reason=_reason(d, target),
        start_before_tca=float(d["start_before_tca"]), duration=float(d["duration"]),
        mdot=float(d["mdot"]), propellant=float(d["propellant"]), delta_v=float(d["delta_v"]),
        direction=_readonly(d["direction"]), pc_before=float(d["pc_before"]),
        pc_after=float(d["pc_after"]), pc_max=req.pc_max, hbr=float(enc["hbr"]),
        method=req.method, best_pc=float(d["best_pc"]), miss_before=float(d["miss_before"]),
        miss_after=float(d["miss_after"]), miss_vector_before=_readonly(d["miss_vector_before"]),
        miss_vector_after=_readonly(d["miss_vector_after"]), tca_shift=float(d["tca_shift"]),
        encounter_covariance=_readonly(d["encounter_covariance"]),
        encounter_basis=_readonly(d["encounter_basis"]), model=model,
        model_reason=model_reason, n=float(enc["n"]), impulsive=_impulsive(d["impulsive"]),
        vehicle=req.vehicle, infeasibility=d["reason"], depletes=bool(d["depletes"]),
        window_before_tca=float(d["window_before_tca"]), short_encounter_valid=bool(enc["valid"]),
        pc_target=target)


from .cam_trade import CamTrade, cam_trade  # noqa: E402  (re-exported: cwpy.cam.cam_trade)
