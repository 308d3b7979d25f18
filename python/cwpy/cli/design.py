"""`cwpy design`: the minimum-propellant evasive burn (burn, then coast) against the
dissertation's always-on burn, and the Pareto front of propellant against miss
(:mod:`cwpy.maneuver`, docs/maneuver-design.md)."""

from __future__ import annotations

import argparse
import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
from numpy.typing import ArrayLike

from .. import maneuver
from .._core import HAS_CVODE
from ..burns import LinearMassBurn
from ..reference import integrate
from ..scenarios import Scenario, Vehicle, encounter_window, initial_state, orbit
from ..stm import propagate
from ..typing import DirectionArg, DirectionName, MissMetricArg, MissMetricName
from .output import Progress, dump_json, fmt, outdir, table, write_csv
from .parser import (count0, encounter, encounter_args, nonnegative, output_args, positive,
                     radii_args, scenario_vehicle_args)

__all__ = ["DESIGN_DIRECTIONS", "design_maneuver", "run", "add_parser"]


DESIGN_DIRECTIONS: Tuple[DirectionName, ...]
DESIGN_DIRECTIONS = ("free", "radial", "along-track", "normal", "best-axis", "equal")


METRIC_LABEL: Dict[MissMetricName, str]
METRIC_LABEL = {"tc": "miss distance |r(t_c)| (km)",
                 "encounter-plane": "encounter-plane miss at t_c (km)",
                 "closest-approach": "closest approach over the window (km)"}


def design_maneuver(sc: Scenario, v: Vehicle, required: float, radii: Sequence[float],
                    direction: DirectionArg = "free",
                    mdot_range: Union[float, Sequence[float], None] = None,
                    ve: Optional[float] = None, tc: Optional[float] = None,
                    x0: Optional[ArrayLike] = None, window: Optional[Sequence[float]] = None,
                    pareto: int = 12, covariance: Optional[ArrayLike] = None,
                    metric: MissMetricArg = maneuver.DEFAULT_METRIC) -> Dict[str, Any]:
    """The minimum-propellant maneuver of ``cwpy design`` and its comparisons: the dissertation's
    always-on burn over [0, t_c] (equal components, and the same burn with the optimal
    direction), the same requirement with a single axis and with equal components, the least
    propellant that reproduces the always-on miss, and the Pareto fronts. With ``covariance``
    (6x6, of ``x0``) the collision probability before/after the designed burn is reported
    (``Design.pc_before``, ``pc_after``)."""
    _, n = orbit(sc)
    tc = sc.tc if tc is None else tc
    x0 = initial_state(sc, tc=tc) if x0 is None else x0
    ve = sc.ve if ve is None else ve
    mdot0 = sc.mdot[v.name]
    lo, hi = (mdot0, mdot0) if mdot_range is None else mdot_range
    w = encounter_window(tc, n) if window is None else window
    common: Dict[str, Any] = dict(window=w, metric=metric)
    vehicle: Dict[str, Any] = dict(n=n, m0=v.m0, dry_mass=v.dry_mass, ve=ve)
    best = maneuver.min_propellant_burn(x0, tc, **vehicle, mdot_range=(lo, hi), required_miss=required,
                                        hbr=radii, direction=direction, P0=covariance, **common)

    def reachable(miss, name, rad=(0.0, 0.0)):
        """The design, or None when the requirement is unreachable in that mode."""
        try:
            return maneuver.min_propellant_burn(x0, tc, **vehicle, mdot_range=(lo, hi),
                                                required_miss=miss, hbr=rad, direction=name, **common)
        except ValueError as exc:
            if "unreachable" not in str(exc):
                raise
            return None

    need = required + sum(radii)
    # the dissertation's maneuver: thrust on over [0, t_c] (burnout ends it earlier)
    d_on = min(tc, (v.m0 - v.dry_mass) / mdot0)
    burn: Dict[str, Any] = dict(start=0.0, duration=d_on, mdot=mdot0)
    always_eq = maneuver.evaluate_burn(x0, tc, **vehicle, **burn, direction="equal", **common)
    always_free = maneuver.evaluate_burn(x0, tc, **vehicle, **burn, direction="free", **common)
    alt = {name: reachable(required, name, radii) for name in ("best-axis", "equal")}
    same_miss = reachable(always_eq.miss_metric, direction)
    same_miss_eq = reachable(always_eq.miss_metric, "equal")
    as_dict = lambda d: None if d is None else d.to_dict()  # noqa: E731
    out = {"scenario": sc.name, "vehicle": v.name, "tc_s": tc, "x0_rsw": x0.tolist(),
           "n_rad_s": n, "ve_km_s": ve, "mdot_range_kg_s": [lo, hi],
           "required_miss_km": required, "radii_km": list(radii), "required_with_radii_km": need,
           "direction": direction, "metric": metric, "design": best.to_dict(),
           "always_on_equal": always_eq.to_dict(), "always_on_optimal": always_free.to_dict(),
           "gain_optimal_vs_equal": always_free.miss_metric / always_eq.miss_metric,
           "design_best_axis": as_dict(alt["best-axis"]), "design_equal": as_dict(alt["equal"]),
           "same_miss_as_always_on": as_dict(same_miss),
           "same_miss_as_always_on_equal": as_dict(same_miss_eq),
           "propellant_saving_vs_always_on": (None if same_miss is None else
                                              1.0 - same_miss.propellant / always_eq.propellant),
           "collision_probability": {"before": best.pc_before, "after": best.pc_after}}
    if HAS_CVODE and best.burn() is not None:
        ref = integrate(x0, [tc], n, burns=[best.burn()])[0]
        out["miss_tc_cvode_km"] = float(np.linalg.norm(ref[:3]))
    if pareto > 0:
        top = max(always_free.miss_metric, need)
        misses = np.geomspace(max(min(need, top) / 50.0, 1e-4), top, pareto)
        fronts = {}
        for name in ("free", "best-axis", "equal"):
            front = maneuver.pareto_front(x0, tc, **vehicle, mdot_range=(lo, hi),
                                          misses=misses, direction=name, **common)
            fronts[name] = np.where(front.feasible, front.propellant, np.nan)  # nan: unreachable
        out["pareto"] = {"miss_km": misses, **{f"propellant_{k}_kg": p for k, p in fronts.items()}}
    return out


def _design_figures(out: str, r: dict, sc: Scenario, v: Vehicle) -> List[str]:
    from .. import plotting
    figs: List[str] = []
    slug = v.name.replace(" ", "_")
    d, on = r["design"], r["always_on_equal"]
    if "pareto" in r:
        p = r["pareto"]
        fronts = {"free direction": (p["miss_km"], p["propellant_free_kg"]),
                  "best single axis": (p["miss_km"], p["propellant_best-axis_kg"]),
                  "equal components (dissertation)": (p["miss_km"], p["propellant_equal_kg"])}
        pts = {"always on over [0, t_c], equal comp.": (on["propellant"], on["miss_metric"]),
               "always on, optimal direction": (r["always_on_optimal"]["propellant"],
                                                r["always_on_optimal"]["miss_metric"])}
        if d["propellant"] > 0.0:
            pts["designed burn"] = (d["propellant"], d["miss_metric"])
        figs.append(plotting.miss_vs_propellant(
            os.path.join(out, f"design_{sc.name}_{slug}_pareto.png"), fronts, points=pts,
            required=r["required_with_radii_km"], ylabel=METRIC_LABEL[r["metric"]],
            title=f"{v.name}, {sc.name}: least propellant for a miss at t_c = {r['tc_s']:g} s\n"
                  f"(burn then coast, mdot in [{r['mdot_range_kg_s'][0]:g}, "
                  f"{r['mdot_range_kg_s'][1]:g}] kg/s, ve = {r['ve_km_s']:g} km/s)"))
    x0, n, tc = np.array(r["x0_rsw"]), r["n_rad_s"], r["tc_s"]
    t = np.unique(np.r_[np.linspace(0.0, tc + 300.0, 2001), tc])
    curves = {"no thrust (collision)": np.linalg.norm(propagate(x0, t, n)[:, :3], axis=1)}
    for label, dd in ((f"designed: {d['propellant']:.3g} kg over [{d['start']:g}, {d['end']:.4g}] s", d),
                      (f"always on, equal comp.: {on['propellant']:.3g} kg", on)):
        burns = [] if dd["duration"] <= 0.0 else [LinearMassBurn(
            m0=dd["m0"], mdot=dd["mdot"], ve=dd["ve"], on=dd["on"], start=dd["start"],
            duration=dd["duration"], dry_mass=dd["dry_mass"])]
        curves[label] = np.linalg.norm(propagate(x0, t, n, burns=burns)[:, :3], axis=1)
    figs.append(plotting.relative_distance(
        os.path.join(out, f"design_{sc.name}_{slug}_distance.png"), t, curves, tc=tc, log=True,
        reference="no thrust (collision)",
        title=f"{v.name}, {sc.name}: designed burn vs the dissertation's always-on burn"))
    return figs


def run(args: argparse.Namespace) -> int:
    """`cwpy design`: the designed burn and its comparisons; returns the exit status."""
    out = outdir(args.out)
    sc, v = args.scenario, args.vehicle
    tc, _, n, x0 = encounter(args)
    mdot0 = sc.mdot[v.name]
    lo = mdot0 if args.mdot_min is None else args.mdot_min
    hi = max(lo, mdot0) if args.mdot_max is None else args.mdot_max
    if hi < lo:
        raise ValueError("--mdot-max: must be >= --mdot-min")
    window = tuple(args.window) if args.window else None
    if window is not None and not (0.0 <= window[0] <= window[1]):
        raise ValueError("--window: need 0 <= T0 <= T1")
    with Progress("design", 1, args.quiet) as p:
        sigma_r, sigma_v = args.sigma
        covariance = np.diag([sigma_r ** 2] * 3 + [sigma_v ** 2] * 3)
        r = design_maneuver(sc, v, args.miss, (args.vehicle_radius, args.debris_radius),
                            direction=args.direction, mdot_range=(lo, hi), ve=args.ve, tc=tc,
                            x0=x0, window=window, pareto=args.pareto, metric=args.metric,
                            covariance=covariance)
        r["sigma_x0"] = {"position_km": sigma_r, "velocity_km_s": sigma_v}
        p.step()
    r["figures"] = _design_figures(out, r, sc, v) if out is not None else []
    if args.json:
        dump_json(r)
    elif args.csv:
        if "pareto" not in r:
            raise ValueError("--csv: writes the Pareto front; needs --pareto >= 1")
        p = r["pareto"]
        write_csv([{"miss_km": float(m), "propellant_free_kg": float(a),
                     "propellant_best_axis_kg": float(b), "propellant_equal_kg": float(c)}
                    for m, a, b, c in zip(p["miss_km"], p["propellant_free_kg"],
                                          p["propellant_best-axis_kg"], p["propellant_equal_kg"])])
    else:
        _print_design(r)
    return 0


def _print_design(r: dict) -> None:
    d, on, of = r["design"], r["always_on_equal"], r["always_on_optimal"]
    u = d["u"]
    print(f"Minimum-propellant evasive burn: {r['vehicle']} in scenario {r['scenario']} (debris "
          f"collides at t_c = {r['tc_s']:g} s without thrust); frame RSW")
    print(f"  required miss {r['required_miss_km']:g} km + hard-body radii "
          f"{r['radii_km'][0] * 1e3:g} m + {r['radii_km'][1] * 1e3:g} m = "
          f"{r['required_with_radii_km']:.6g} km; mdot in [{r['mdot_range_kg_s'][0]:g}, "
          f"{r['mdot_range_kg_s'][1]:g}] kg/s, ve = {r['ve_km_s']:g} km/s, direction {r['direction']}")
    print(f"  miss constrained: {METRIC_LABEL[r['metric']]}"
          + ("; orthogonal to the coast relative velocity at t_c"
             if r["metric"] == "encounter-plane" else ""))
    rows = [
        ["burn", f"start {d['start']:.3f} s, duration {d['duration']:.4f} s, mdot {d['mdot']:g} kg/s"
                 + (" (ends at the dry mass)" if d["depletes"] else "")],
        ["direction u (RSW)", f"({u[0]:+.5f}, {u[1]:+.5f}, {u[2]:+.5f})"],
        ["propellant, delta v", f"{d['propellant']:.5g} kg, {d['delta_v'] * 1e3:.5g} m/s "
                                f"(thrust {d['thrust_N']:.3g} N)"],
        ["miss |r(t_c)|", f"{d['miss_tc']:.6g} km" + (f" (CVODE {r['miss_tc_cvode_km']:.6g} km)"
                                                      if "miss_tc_cvode_km" in r else "")],
        ["constrained miss", f"{d['miss_metric']:.6g} km ({r['metric']})"],
        ["closest approach", f"{d['d_closest']:.6g} km at t = {d['t_closest']:.3f} s "
                             f"(window [{d['window'][0]:.0f}, {d['window'][1]:.0f}] s)"],
        ["d miss / d(start, dur, mdot)" + (" (encounter plane)"
                                           if r["metric"] == "closest-approach" else ""), f"{d['dmiss_dstart']:.4g} km/s, {d['dmiss_dduration']:.4g} "
                                         f"km/s, {d['dmiss_dmdot']:.4g} km/(kg/s)"],
    ]
    print(table(["designed burn", "value"], rows, left=True))
    print()
    cmp_rows = [["always on [0, t_c], equal comp. (dissertation)", fmt(on["propellant"], ".4g"),
                 fmt(on["miss_tc"], ".5g"), fmt(on["miss_metric"], ".5g"), fmt(on["d_closest"], ".5g")],
                ["always on [0, t_c], optimal direction", fmt(of["propellant"], ".4g"),
                 fmt(of["miss_tc"], ".5g"), fmt(of["miss_metric"], ".5g"), fmt(of["d_closest"], ".5g")]]
    for key, label in (("design_best_axis", "required miss, best single axis"),
                       ("design_equal", "required miss, equal components"),
                       ("same_miss_as_always_on", "always-on miss, designed (burn then coast)"),
                       ("same_miss_as_always_on_equal", "always-on miss, designed, equal comp.")):
        x = r[key]
        cmp_rows.append([label, "unreachable" if x is None else fmt(x["propellant"], ".4g")]
                        + ["-" if x is None else fmt(x[k], ".5g")
                           for k in ("miss_tc", "miss_metric", "d_closest")])
    print(table(["comparison", "propellant kg", "|r(t_c)| km", "constrained km", "closest km"],
                 cmp_rows))
    print(f"  optimal direction vs equal components, same always-on burn: x{r['gain_optimal_vs_equal']:.3f} miss")
    if r["propellant_saving_vs_always_on"] is not None:
        print(f"  propellant saving for the always-on miss: "
              f"{100.0 * r['propellant_saving_vs_always_on']:.2f} %")
    pc, sg = r["collision_probability"], r.get("sigma_x0")
    if pc["before"] is not None:
        print(f"  collision probability (2D, Foster) before / after: {pc['before']:.3e} / "
              f"{pc['after']:.3e}" + ("" if sg is None else
                                     f" (x0 1-sigma {sg['position_km'] * 1e3:g} m, "
                                     f"{sg['velocity_km_s'] * 1e3:g} m/s per axis)"))
    if "pareto" in r:
        p = r["pareto"]
        print()
        print(table(["miss km", "free kg", "best axis kg", "equal comp. kg"],
                     [[f"{m:.4g}", fmt(float(a), ".4g"), fmt(float(b), ".4g"), fmt(float(c), ".4g")]
                      for m, a, b, c in zip(p["miss_km"], p["propellant_free_kg"],
                                            p["propellant_best-axis_kg"], p["propellant_equal_kg"])]))
    for f in r["figures"]:
        print(f"  wrote {f}")


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Register `design` and its options."""
    s = sub.add_parser("design", help="minimum-propellant evasive burn (burn, then coast)",
                       description="Design the least-propellant burn (start, duration, mass flow, "
                                   "direction) that makes the miss at t_c reach a required "
                                   "distance plus the hard-body radii; compare with the "
                                   "dissertation's always-on burn over [0, t_c] and its equal "
                                   "components, and draw the Pareto front of propellant against "
                                   "miss (cwpy.maneuver, docs/maneuver-design.md).")
    output_args(s, None, "write the Pareto front and the distance r(t) (PNG) to DIR")
    scenario_vehicle_args(s, "catalog vehicle (default 'Marte 1M')")
    s.add_argument("--miss", type=nonnegative, default=1.0, metavar="KM",
                   help="required miss distance without the radii (the closest approach, or by --metric), km (default 1)")
    s.add_argument("--direction", choices=DESIGN_DIRECTIONS, default="free",
                   help="thrust direction: free (default), a single axis with the better sign, "
                        "the best axis, or the dissertation's equal components")
    s.add_argument("--mdot-min", type=positive, default=None, metavar="KG_S",
                   help="smallest mass flow, kg/s (default: the scenario's value for the vehicle)")
    s.add_argument("--mdot-max", type=positive, default=None, metavar="KG_S",
                   help="largest mass flow, kg/s (default: max(--mdot-min, the scenario's value))")
    s.add_argument("--ve", type=positive, default=None, metavar="KM_S",
                   help="exhaust speed, km/s (default: the scenario's)")
    encounter_args(s, "closest-approach window reported, s")
    s.add_argument("--metric", choices=tuple(maneuver.METRICS), default=maneuver.DEFAULT_METRIC,
                   help="the miss that must reach the requirement: closest-approach (default: "
                        "min |r(t)| over the window, certified), encounter-plane (|r(t_c)| "
                        "without its part along the relative velocity, the closest approach of "
                        "a fast encounter) or tc (|r(t_c)|, the dissertation's)")
    s.add_argument("--pareto", type=count0, default=12, metavar="N",
                   help="points on the Pareto fronts (0: none; default 12)")
    s.add_argument("--sigma", type=positive, nargs=2, default=(0.05, 1e-5),
                   metavar=("KM", "KM_S"),
                   help="1-sigma uncertainty of the relative state at t = 0 per axis (position, "
                        "velocity), uncorrelated, for the collision probability before/after "
                        "(an assumption; default 0.05 km, 1e-5 km/s)")
    radii_args(s)
    s.set_defaults(func=run)
