"""`cwpy cam [FILE]`: from a conjunction data message to the least-propellant finite burn that
brings the collision probability under the threshold (issue 12).

It reads a CCSDS CDM (KVN or XML, :func:`cwpy.read_cdm`; ``-`` reads standard input; no FILE: the
embedded sample message ``cwpy/data/sample_cdm.kvn``, made by ``tools/gen_sample_cdm.py``) and
prints the conjunction, its 2D Pc and whether the short-encounter assumption holds
(:func:`cwpy.conjunction_pc`), the designed maneuver of object 1 and its impulsive limit
(``cwpy.cam.design_cam``), the design flown in the nonlinear two-body truth
(``cwpy.reference_encounter.verify_cam``) and the trade of propellant against lead time
(``cwpy.cam.cam_trade``). ``--json``: the same as one report; ``--csv``: the trade table;
``--out DIR``: the encounter-plane and trade figures.

Object 1 is the maneuvering vehicle; vectors are in its RTN (= RSW) frame at TCA; km, s, kg,
km/s inside, m and m/s where the text says so.
"""

from __future__ import annotations

import argparse
import dataclasses
import datetime as _dt
import importlib
import importlib.resources
import math
import os
import sys
import warnings
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from .. import scenarios
from .._core import G0, HAS_CVODE, MU_EARTH
from ..cdm import read_cdm
from ..conjunction import Conjunction, PcResult, conjunction_pc
from ..diagnostics import LinearizationWarning
from ..typing import VehicleName
from .output import Progress, dump_json, fmt, outdir, table, write_csv
from .parser import nonnegative, output_args, positive, vehicle_arg

__all__ = ["SAMPLE_RESOURCE", "DEFAULT_VEHICLE", "CAM_DIRECTIONS", "Backend", "load_backend",
           "sample_text", "read_conjunction", "resolve_vehicle", "report", "run", "add_parser"]

#: The embedded sample message, inside the package (shipped by the wheel).
SAMPLE_RESOURCE: Tuple[str, ...] = ("data", "sample_cdm.kvn")
#: The vehicle when none is named: the dissertation's first (m0 780 kg, 650 kg dry).
DEFAULT_VEHICLE: VehicleName = "Marte 1M"
#: The catalog vehicles' exhaust speed (km/s) and mass flows: the 220-km study's (Tables 5, 8).
CATALOG_SCENARIO = "leo220"
CAM_DIRECTIONS = ("free", "radial", "along-track", "normal", "best-axis")
#: Earliest default burn start, s before TCA (the contract's default); latest: one orbit period.
DEFAULT_EARLIEST = 600.0


# --- the CAM library (branches `cam` and `truth`), imported when the command runs ---------------

@dataclasses.dataclass(frozen=True)
class Backend:
    """What `cwpy cam` calls: ``cwpy.cam`` (Vehicle, design_cam, cam_trade) and
    ``cwpy.reference_encounter.verify_cam`` (None when not wanted). Tests inject a stand-in."""

    Vehicle: Any
    design_cam: Callable[..., Any]
    cam_trade: Callable[..., Any]
    verify_cam: Optional[Callable[..., Any]]


def _module(name: str, what: str) -> Any:
    try:
        return importlib.import_module(f"cwpy.{name}")
    except ModuleNotFoundError as exc:
        if exc.name != f"cwpy.{name}":
            raise
        raise ModuleNotFoundError(f"cam: this cwpy has no cwpy.{name} ({what}); `cwpy cam` "
                                  "needs it", name=exc.name) from None


def load_backend(verify: bool = True) -> Backend:
    """The CAM functions, imported now (``import cwpy`` stays light and this module imports
    without them)."""
    cam = _module("cam", "design_cam, cam_trade")
    truth = _module("reference_encounter", "verify_cam") if verify else None
    return Backend(cam.Vehicle, cam.design_cam, cam.cam_trade,
                   None if truth is None else truth.verify_cam)


# --- input -------------------------------------------------------------------------------------

def sample_text() -> str:
    """The embedded sample message (KVN)."""
    res = importlib.resources.files("cwpy")
    for part in SAMPLE_RESOURCE:
        res = res / part
    return res.read_text(encoding="utf-8")


def read_conjunction(path: Optional[str]) -> Tuple[Conjunction, str]:
    """The conjunction of ``path`` (``-``: standard input; None: the sample) and its label."""
    if path is None:
        return read_cdm(sample_text()), "the embedded sample message (cwpy/data/sample_cdm.kvn)"
    if path == "-":
        return read_cdm(sys.stdin.read()), "<stdin>"
    if not os.path.isfile(path):
        raise FileNotFoundError(f"cam: no such file {path!r}")
    return read_cdm(path), path


def _catalog(v: scenarios.Vehicle) -> Tuple[float, float, float, float]:
    """(m0, dry mass, ve, mdot) of a catalog vehicle in the 220-km study."""
    sc = scenarios.SCENARIOS[CATALOG_SCENARIO]
    return v.m0, v.dry_mass, sc.ve, sc.mdot[v.name]


def resolve_vehicle(args: argparse.Namespace, vehicle_class: Any) -> Any:
    """The ``cwpy.cam.Vehicle`` of the flags: the catalog vehicle, then each given flag."""
    m0, dry, ve, mdot = _catalog(args.vehicle)
    name = args.vehicle.name
    custom = any(x is not None for x in (args.m0, args.dry_mass, args.ve, args.isp, args.mdot))
    m0 = m0 if args.m0 is None else args.m0
    dry = dry if args.dry_mass is None else args.dry_mass
    if args.isp is not None:
        ve = args.isp * G0  # G0 in km/s^2
    elif args.ve is not None:
        ve = args.ve
    lo, hi = (mdot, mdot) if args.mdot is None else tuple(args.mdot)
    if not dry < m0:
        raise ValueError(f"--dry-mass: must be < --m0 = {m0:g} kg (got {dry:g} kg)")
    if not lo <= hi:
        raise ValueError(f"--mdot: MIN {lo:g} must be <= MAX {hi:g} kg/s")
    return vehicle_class(m0=m0, dry_mass=dry, ve=ve, mdot_range=(lo, hi),
                         name=name + (" (modified)" if custom else ""))


def _points(s: str) -> int:
    try:
        k = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer (got {s!r})") from None
    if k < 0:
        raise argparse.ArgumentTypeError(f"must be >= 0 (got {s})")
    return k


def _direction(s: str) -> Union[str, np.ndarray]:
    if s in CAM_DIRECTIONS:
        return s
    try:
        v = np.array([float(x) for x in s.split(",")])
    except ValueError:
        v = np.zeros(0)
    if v.shape != (3,) or not np.all(np.isfinite(v)) or not np.linalg.norm(v) > 0.0:
        raise argparse.ArgumentTypeError(
            f"expected one of {', '.join(CAM_DIRECTIONS)} or a non-zero RSW vector X,Y,Z "
            f"(got {s!r})")
    return v / np.linalg.norm(v)


def _period(conj: Conjunction) -> float:
    """Object 1's orbit period (vis-viva), s."""
    x = conj.object1.inertial_state()
    inv_a = 2.0 / float(np.linalg.norm(x[:3])) - float(x[3:] @ x[3:]) / MU_EARTH
    if not inv_a > 0.0:
        raise ValueError("cam: object 1 is not on a closed orbit (vis-viva a <= 0)")
    return 2.0 * math.pi * math.sqrt(inv_a ** -3 / MU_EARTH)


def _lead_window(args: argparse.Namespace, conj: Conjunction) -> Tuple[float, float]:
    lo, hi = (DEFAULT_EARLIEST, _period(conj)) if args.lead_time is None else args.lead_time
    if not (0.0 < lo <= hi):
        raise ValueError(f"--lead-time: need 0 < MIN <= MAX (got {lo:g}, {hi:g} s)")
    if not lo > args.margin:
        raise ValueError(f"--lead-time: MIN {lo:g} s must exceed --margin {args.margin:g} s "
                         "(the burn must end a margin before TCA)")
    return lo, hi


# --- the report --------------------------------------------------------------------------------

def _utc(t: _dt.datetime) -> str:
    return t.astimezone(_dt.timezone.utc).strftime("%Y-%m-%dT%H:%M:%S.%f")[:-3] + "Z"


def _conjunction_dict(conj: Conjunction, source: str) -> Dict[str, Any]:
    def obj(o: Any) -> Dict[str, Any]:
        return {"name": o.name, "designator": o.designator, "object_type": o.object_type,
                "maneuverable": o.maneuverable, "covariance_method": o.covariance_method,
                "frame": o.frame}
    rel = conj.relative_state
    return {"source": source, "message_id": conj.message_id, "originator": conj.originator,
            "tca_utc": _utc(conj.tca), "miss_distance_km": conj.miss_distance,
            "relative_speed_km_s": conj.relative_speed,
            "relative_position_rsw_km": rel[:3], "relative_velocity_rsw_km_s": rel[3:],
            "hbr_km": conj.hbr, "collision_probability_message": conj.collision_probability,
            "collision_probability_method_message": conj.collision_probability_method,
            "derived": list(conj.derived), "object1": obj(conj.object1),
            "object2": obj(conj.object2)}


def _pc_dict(pc: PcResult) -> Dict[str, Any]:
    v = pc.validity
    return {"pc": pc.pc, "method": pc.method, "hbr_km": pc.hbr, "miss_km": pc.miss,
            "relative_speed_km_s": pc.relative_speed, "pc_max_dilution": pc.pc_max,
            "dilution_scale": pc.dilution_scale, "diluted": pc.diluted,
            "short_encounter": {"holds": v.holds, "duration_s": v.duration, "offset_s": v.offset,
                                "period_s": v.period, "duration_fraction": v.duration_fraction,
                                "path_deviation_km": v.path_deviation,
                                "deviation_index": v.deviation_index, "reasons": list(v.reasons)}}


def _vehicle_dict(v: Any) -> Dict[str, Any]:
    return {"name": v.name, "m0_kg": v.m0, "dry_mass_kg": v.dry_mass, "ve_km_s": v.ve,
            "isp_s": v.ve / G0, "mdot_range_kg_s": list(v.mdot_range),
            "thrust_range_N": [m * v.ve * 1e3 for m in v.mdot_range]}


def _design_dict(d: Any, tca: _dt.datetime) -> Dict[str, Any]:
    start = tca - _dt.timedelta(seconds=float(d.start_before_tca))
    return {"feasible": d.feasible, "reason": d.reason,
            "start_before_tca_s": d.start_before_tca, "start_utc": _utc(start),
            "duration_s": d.duration, "end_before_tca_s": d.start_before_tca - d.duration,
            "mdot_kg_s": d.mdot, "thrust_N": d.mdot * d.vehicle.ve * 1e3,
            "propellant_kg": d.propellant, "delta_v_km_s": d.delta_v,
            "direction_rsw": d.direction, "pc_before": d.pc_before, "pc_after": d.pc_after,
            "pc_max": d.pc_max, "best_pc": d.best_pc, "hbr_km": d.hbr, "method": d.method,
            "miss_before_km": d.miss_before, "miss_after_km": d.miss_after,
            "miss_vector_before_rsw_km": d.miss_vector_before,
            "miss_vector_after_rsw_km": d.miss_vector_after, "tca_shift_s": d.tca_shift,
            "encounter_covariance_km2": d.encounter_covariance,
            "encounter_basis_rsw": d.encounter_basis, "model": d.model,
            "model_reason": d.model_reason, "n_rad_s": d.n}


def _impulsive_dict(i: Any) -> Dict[str, Any]:
    return {"feasible": i.feasible, "start_before_tca_s": i.start_before_tca,
            "delta_v_vector_rsw_km_s": i.delta_v_vector, "delta_v_km_s": i.delta_v,
            "propellant_kg": i.propellant, "pc_after": i.pc_after, "miss_after_km": i.miss_after}


def _verification_dict(v: Any) -> Dict[str, Any]:
    return {"tca_utc": _utc(v.tca), "tca_shift_s": v.tca_shift, "miss_km": v.miss,
            "miss_vector_rsw_km": v.miss_vector, "pc": v.pc, "pc_max": v.pc_max, "meets": v.meets,
            "linear_miss_km": v.linear_miss, "linearization_error_km": v.linearization_error,
            "miss_nominal_truth_km": v.miss_nominal_truth, "sgp4_miss_km": v.sgp4_miss}


def _impulsive_propellant(dv: np.ndarray, vehicle: Any) -> np.ndarray:
    """Propellant of an impulse dv (km/s) from m0 (rocket equation), kg."""
    return vehicle.m0 * -np.expm1(-np.asarray(dv, dtype=float) / vehicle.ve)


def _trade_rows(t: Any, vehicle: Any) -> List[Dict[str, Any]]:
    imp_prop = _impulsive_propellant(t.impulsive_delta_v, vehicle)
    return [{"lead_time_s": float(a), "propellant_kg": float(p), "delta_v_km_s": float(dv),
             "impulsive_delta_v_km_s": float(idv), "impulsive_propellant_kg": float(ip),
             "pc_after": float(pc), "feasible": bool(f)}
            for a, p, dv, idv, ip, pc, f in zip(t.lead_time, t.propellant, t.delta_v,
                                                t.impulsive_delta_v, imp_prop, t.pc_after,
                                                t.feasible)]


def report(conj: Conjunction, source: str, pc: PcResult, vehicle: Any, design: Any,
           verification: Any, trade: Any, settings: Dict[str, Any]) -> Dict[str, Any]:
    """The whole run as one JSON-able dictionary (keys carry their units)."""
    return {"conjunction": _conjunction_dict(conj, source), "collision_probability": _pc_dict(pc),
            "vehicle": _vehicle_dict(vehicle), "settings": settings,
            "design": _design_dict(design, conj.tca),
            "impulsive": _impulsive_dict(design.impulsive),
            "verification": None if verification is None else _verification_dict(verification),
            "trade": None if trade is None else _trade_rows(trade, vehicle)}


# --- text ----------------------------------------------------------------------------------------

def _vec(v: Sequence[float], scale: float, spec: str) -> str:
    return "(" + ", ".join(format(scale * float(x), spec) for x in v) + ")"


def _print_conjunction(r: Dict[str, Any]) -> None:
    c = r["conjunction"]
    print(f"Conjunction: {c['source']}" + (f", message {c['message_id']}" if c["message_id"] else "")
          + (f" from {c['originator']}" if c["originator"] else ""))
    for k, role in (("object1", "maneuvering"), ("object2", "")):
        o = c[k]
        man = {True: "maneuverable", False: "not maneuverable", None: "maneuverable N/A"}[
            o["maneuverable"]]
        print(f"  {k}: {o['name']} ({o['designator']}, {o['object_type'] or 'type not given'}, "
              f"{man}; covariance {o['covariance_method']})" + (f"  <- {role}" if role else ""))
    print(f"  TCA {c['tca_utc']}, miss {c['miss_distance_km'] * 1e3:.1f} m, relative speed "
          f"{c['relative_speed_km_s']:.4f} km/s")
    print(f"  relative state at TCA (object 1's RSW): r = "
          f"{_vec(c['relative_position_rsw_km'], 1e3, '.1f')} m, v = "
          f"{_vec(c['relative_velocity_rsw_km_s'], 1e3, '.1f')} m/s")
    p, v = r["collision_probability"], r["collision_probability"]["short_encounter"]
    printed, method = c["collision_probability_message"], c["collision_probability_method_message"]
    printed = ("" if printed is None else
               f" (message: {printed:.4e}{' ' + method if method else ''})")
    print(f"Collision probability (2D, {p['method']}, HBR {p['hbr_km'] * 1e3:g} m): "
          f"{p['pc']:.4e}{printed}; max over covariance scaling {p['pc_max_dilution']:.4e} at "
          f"k = {p['dilution_scale']:.3g}{' (diluted)' if p['diluted'] else ''}")
    verdict = "holds" if v["holds"] else "FAILS: the 2D Pc is not to be trusted"
    print(f"  short-encounter assumption {verdict}: "
          f"encounter {v['duration_s']:.3g} s = {v['duration_fraction']:.2e} of the period "
          f"{v['period_s']:.1f} s; deviation index {v['deviation_index']:.2e}")
    for reason in v["reasons"]:
        print(f"    {reason}")


def _print_design(r: Dict[str, Any]) -> None:
    d, i, veh, s = r["design"], r["impulsive"], r["vehicle"], r["settings"]
    lo, hi = veh["mdot_range_kg_s"]
    flow = f"{lo:g} kg/s" if lo == hi else f"{lo:g}-{hi:g} kg/s"
    print(f"Vehicle (object 1): {veh['name']}: m0 {veh['m0_kg']:g} kg, dry {veh['dry_mass_kg']:g} kg, "
          f"ve {veh['ve_km_s']:g} km/s (Isp {veh['isp_s']:.1f} s), mdot {flow} "
          f"(thrust {veh['thrust_range_N'][1]:.3g} N at the largest)")
    print(f"Designed maneuver: Pc <= {s['pc_max']:g} and miss >= HBR; burn start "
          f"[{s['lead_time_s'][0]:g}, {s['lead_time_s'][1]:.0f}] s before TCA, ending >= "
          f"{s['margin_s']:g} s before; direction {s['direction']}")
    print(f"  model {d['model']} about object 1: {d['model_reason']}")
    if not d["feasible"]:
        print(f"  INFEASIBLE: {d['reason']}; best Pc reachable {d['best_pc']:.3e} "
              f"(before {d['pc_before']:.3e})")
        return
    rows = [
        ["burn start", f"TCA - {d['start_before_tca_s']:.1f} s ({d['start_utc']})"],
        ["duration, mass flow", f"{d['duration_s']:.3f} s at {d['mdot_kg_s']:g} kg/s "
                                f"({d['thrust_N']:.3g} N); ends TCA - {d['end_before_tca_s']:.1f} s"],
        ["propellant, delta v", f"{d['propellant_kg']:.4g} kg, {d['delta_v_km_s'] * 1e3:.4g} m/s"],
        ["exhaust direction (RSW)", _vec(d["direction_rsw"], 1.0, "+.4f")],
        ["Pc before -> after", f"{d['pc_before']:.3e} -> {d['pc_after']:.3e} ({d['method']})"],
        ["miss before -> after", f"{d['miss_before_km'] * 1e3:.1f} -> {d['miss_after_km'] * 1e3:.1f} m "
                                 f"(encounter plane; HBR {d['hbr_km'] * 1e3:g} m)"],
        ["TCA shift (linear)", f"{d['tca_shift_s'] * 1e3:.3f} ms"],
        ["impulsive limit", ("infeasible" if not i["feasible"] else
                             f"{i['delta_v_km_s'] * 1e3:.4g} m/s, {i['propellant_kg']:.4g} kg at "
                             f"TCA - {i['start_before_tca_s']:.1f} s: Pc {i['pc_after']:.3e}, "
                             f"miss {i['miss_after_km'] * 1e3:.1f} m")],
    ]
    print(table(["designed burn", "value"], rows, left=True))


def _print_verification(r: Dict[str, Any], skipped: Optional[str]) -> None:
    v = r["verification"]
    if v is None:
        print(f"Verification in truth: skipped ({skipped})")
        return
    sgp4 = "" if v["sgp4_miss_km"] is None else f"; SGP4 miss {v['sgp4_miss_km'] * 1e3:.1f} m"
    print(f"Verification in truth (CVODE, two-body, both objects): "
          f"{'meets' if v['meets'] else 'DOES NOT MEET'} Pc <= {v['pc_max']:g}")
    print(f"  TCA {v['tca_utc']} (shift {v['tca_shift_s'] * 1e3:.3f} ms), miss "
          f"{v['miss_km'] * 1e3:.2f} m, Pc {v['pc']:.3e}")
    print(f"  linear miss {v['linear_miss_km'] * 1e3:.2f} m, linearization error "
          f"{v['linearization_error_km'] * 1e3:.3g} m; unburned pair in truth: miss "
          f"{v['miss_nominal_truth_km'] * 1e3:.2f} m{sgp4}")


def _print_trade(rows: Optional[List[Dict[str, Any]]]) -> None:
    if not rows:
        return
    print("Trade: propellant against lead time (earlier is cheaper)")
    print(table(["lead time s", "propellant kg", "delta v m/s", "impulsive m/s", "impulsive kg",
                 "Pc after"],
                [[f"{x['lead_time_s']:.0f}",
                  fmt(x["propellant_kg"], ".4g") if x["feasible"] else "infeasible",
                  fmt(x["delta_v_km_s"] * 1e3, ".4g"), fmt(x["impulsive_delta_v_km_s"] * 1e3, ".4g"),
                  fmt(x["impulsive_propellant_kg"], ".4g"), fmt(x["pc_after"], ".3e")]
                 for x in rows]))


# --- figures -------------------------------------------------------------------------------------

def _figures(out: str, r: Dict[str, Any], design: Any, trade: Any) -> List[str]:
    from .. import plotting_cam
    c = r["conjunction"]
    tag = f"{c['object1']['designator']}_{c['object2']['designator']}".replace(" ", "_")
    title = f"{c['object1']['name']} / {c['object2']['name']} at TCA {c['tca_utc']}"
    figs = [plotting_cam.encounter_plane(
        os.path.join(out, f"cam_{tag}_encounter_plane.png"), design.encounter_covariance,
        design.encounter_basis @ design.miss_vector_before,
        design.encounter_basis @ design.miss_vector_after if design.feasible else None,
        design.hbr, pc_before=design.pc_before,
        pc_after=design.pc_after if design.feasible else None, title=title)]
    if trade is not None and len(trade.lead_time):
        rows = r["trade"]
        figs.append(plotting_cam.cam_trade(
            os.path.join(out, f"cam_{tag}_trade.png"), np.asarray(trade.lead_time, dtype=float),
            np.asarray(trade.propellant, dtype=float), np.asarray(trade.delta_v, dtype=float),
            np.array([x["impulsive_propellant_kg"] for x in rows]),
            np.asarray(trade.impulsive_delta_v, dtype=float),
            design=(design.start_before_tca, design.propellant, design.delta_v)
            if design.feasible else None,
            title=f"{title}: Pc <= {design.pc_max:g}, {r['vehicle']['name']}"))
    return figs


# --- the command ---------------------------------------------------------------------------------

def _warn_untrusted_pc(pc: PcResult) -> None:
    """A 2D Pc outside the short-encounter assumption must not look trusted: cwpy's warning
    (``--strict``: exit 3 before any design)."""
    if not pc.valid:
        warnings.warn(f"2D Pc: {pc.validity}", LinearizationWarning, stacklevel=2)


def _warn_truth_miss(verification: Any) -> None:
    """The linear design that fails in the truth model: the linearization failed."""
    if verification is not None and not verification.meets:
        warnings.warn(f"the designed burn flown in truth gives Pc {verification.pc:.3e} "
                      f"(> {verification.pc_max:g}) or a miss under the HBR; linearization "
                      f"error {verification.linearization_error * 1e3:.3g} m",
                      LinearizationWarning, stacklevel=2)


def run(args: argparse.Namespace) -> int:
    """`cwpy cam`: read, assess, design, verify, trade; returns the exit status."""
    conj, source = read_conjunction(args.file)
    if args.hbr is None and conj.hbr is None:
        raise ValueError("--hbr: the message gives no hard-body radius (no COMMENT HBR line); "
                         "pass --hbr KM")
    lead = _lead_window(args, conj)
    out = outdir(args.out)
    try:
        backend = load_backend(verify=not args.no_verify and HAS_CVODE)
    except ModuleNotFoundError as exc:
        print(f"cwpy: error: {exc}", file=sys.stderr)
        return 1
    vehicle = resolve_vehicle(args, backend.Vehicle)
    pc = conjunction_pc(conj, hbr=args.hbr, method=args.method)
    _warn_untrusted_pc(pc)
    common: Dict[str, Any] = dict(hbr=args.hbr, margin=args.margin, direction=args.direction,
                                  method=args.method)
    with Progress("cam: design, truth, trade", 3, args.quiet) as bar:
        design = backend.design_cam(conj, vehicle, args.pc_max, lead_time=lead, **common)
        bar.step()
        skipped = ("--no-verify" if args.no_verify else "cwpy built without CVODE"
                   if not HAS_CVODE else "no feasible design" if not design.feasible else None)
        verification = (backend.verify_cam(conj, design)
                        if skipped is None and backend.verify_cam is not None else None)
        _warn_truth_miss(verification)
        bar.step()
        trade = None
        if args.trade_points > 0:
            trade = backend.cam_trade(conj, vehicle,
                                      np.linspace(lead[0], lead[1], args.trade_points),
                                      args.pc_max, **common)
        bar.step()
    direction = args.direction if isinstance(args.direction, str) else list(args.direction)
    settings = {"pc_max": args.pc_max, "lead_time_s": list(lead), "margin_s": args.margin,
                "direction": direction, "method": args.method, "hbr_km": pc.hbr,
                "verification_skipped": skipped}
    r = report(conj, source, pc, vehicle, design, verification, trade, settings)
    r["figures"] = _figures(out, r, design, trade) if out is not None else []
    if args.json:
        dump_json(r)
    elif args.csv:
        if not r["trade"]:
            raise ValueError("--csv: writes the trade table; needs --trade-points >= 1")
        write_csv(r["trade"])
    else:
        _print_conjunction(r)
        _print_design(r)
        _print_verification(r, skipped)
        _print_trade(r["trade"])
        for f in r["figures"]:
            print(f"  wrote {f}")
    return 0


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Register `cam` and its options."""
    s = sub.add_parser(
        "cam", help="a conjunction message: Pc, the least-propellant avoidance burn, its check "
                    "in truth, the lead-time trade",
        description="Read a CCSDS conjunction data message (KVN or XML; no FILE: the embedded "
                    "sample, a fast LEO conjunction with Pc ~ 2.5e-3), assess its 2D Pc and "
                    "whether the short-encounter assumption holds, design the least-propellant "
                    "finite burn of object 1 (the maneuverable one) that brings the Pc under "
                    "--pc-max, fly it in the nonlinear two-body truth, and tabulate propellant "
                    "against lead time.")
    s.add_argument("file", nargs="?", default=None, metavar="FILE",
                   help="the CDM (KVN or XML; '-': standard input; default: the embedded sample)")
    output_args(s, None, "write the encounter-plane and trade figures (PNG) to DIR")
    g = s.add_argument_group("vehicle (object 1)")
    g.add_argument("--vehicle", type=vehicle_arg, default=scenarios.vehicle(DEFAULT_VEHICLE),
                   metavar="NAME",
                   help=f"the dissertation's catalog vehicle (default {DEFAULT_VEHICLE!r}: m0 "
                        "780 kg, 650 kg dry, mdot 0.029 kg/s, ve 0.5 km/s; case and spaces "
                        "ignored); the flags below override its values")
    g.add_argument("--m0", type=positive, default=None, metavar="KG", help="mass now, kg")
    g.add_argument("--dry-mass", type=positive, default=None, metavar="KG", help="dry mass, kg")
    ve = g.add_mutually_exclusive_group()
    ve.add_argument("--ve", type=positive, default=None, metavar="KM_S", help="exhaust speed, km/s")
    ve.add_argument("--isp", type=positive, default=None, metavar="S",
                    help="specific impulse, s (ve = Isp g0)")
    g.add_argument("--mdot", type=positive, nargs=2, default=None, metavar=("MIN", "MAX"),
                   help="mass-flow range, kg/s (equal: a fixed flow; default the vehicle's)")
    d = s.add_argument_group("design")
    d.add_argument("--pc-max", type=positive, default=1e-4, metavar="PC",
                   help="largest acceptable Pc after the burn (default 1e-4)")
    d.add_argument("--hbr", type=positive, default=None, metavar="KM",
                   help="combined hard-body radius, km (default: the message's COMMENT HBR)")
    d.add_argument("--lead-time", type=positive, nargs=2, default=None, metavar=("MIN", "MAX"),
                   help=f"burn start window, s before TCA (default {DEFAULT_EARLIEST:g} s to one "
                        "orbit period of object 1); also the trade's range")
    d.add_argument("--margin", type=nonnegative, default=60.0, metavar="S",
                   help="the burn ends at least this long before TCA, s (default 60)")
    d.add_argument("--direction", type=_direction, default="free", metavar="DIR",
                   help=f"exhaust direction: {', '.join(CAM_DIRECTIONS)} or an RSW vector "
                        "X,Y,Z (default free)")
    d.add_argument("--method", choices=("foster", "chan"), default="foster",
                   help="2D Pc method (default foster)")
    d.add_argument("--trade-points", type=_points, default=12, metavar="N",
                   help="lead times in the trade table (0: no trade; default 12)")
    d.add_argument("--no-verify", action="store_true",
                   help="skip the verification in the CVODE two-body truth")
    s.set_defaults(func=run)

