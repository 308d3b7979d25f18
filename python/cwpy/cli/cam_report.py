"""The report of `cwpy cam` (cwpy/cli/cam.py): the conjunction, its Pc, the designed maneuver, the
verification and the trade as one JSON-able dict, and their printed text.

Units as the command's: km, s, kg, km/s inside; m and m/s where the text says so. Vectors in
object 1's RTN (= RSW) frame at TCA.
"""

from __future__ import annotations

import datetime as _dt
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from .._core import G0
from ..conjunction import Conjunction, PcResult
from .output import fmt, table

__all__ = ["report", "print_report"]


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
    gravity = r["settings"].get("truth", "two-body")
    print(f"Verification in truth (CVODE, {gravity}, both objects): "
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


def print_report(r: Dict[str, Any], skipped: Optional[str]) -> None:
    """The report as text: conjunction and Pc, design, verification, trade."""
    _print_conjunction(r)
    _print_design(r)
    _print_verification(r, skipped)
    _print_trade(r["trade"])
