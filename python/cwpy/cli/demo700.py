"""`cwpy demo --scenario leo700`: the dissertation's 700-km study (sec. 6.1-6.3) for the three
debris distances r0 = 100, 300 and 500 km: the Strategy II counts (Figs 10-12), Table 4, the
theta-phi maps (Figs 14-16), the debris orbits by Gibbs (Figs 25-27), Tables 9, 11 and 13, the
maneuvers of every vehicle and their r(t) curves (Figs 28-33 and appendix A, Figs 35-58)."""

from __future__ import annotations

import argparse
import os
import time
from typing import Dict, List

import numpy as np

from .. import scenarios
from ..inertial import inertial_from_relative
from ..scenarios import MU, R_E, Scenario, geometry, initial_state, make_burn, orbit
from ..stm import propagate
from .demo import maneuver_row
from .map import fixed_tc_map, scan, scan_summary
from .output import Progress, dump_json, fmt, table, write_csv

__all__ = ["study", "run"]

#: Strategy II grid of sec. 6.1 (ends included): 73 x 37 x 361 = 975061 cases.
_THETA = np.arange(0.0, 360.1, 5.0)
_PHI = np.arange(0.0, 180.1, 5.0)
_TC = np.arange(1200.0, 3000.1, 5.0)


def _scenario_study(sc: Scenario, radii, threads, with_cvode: bool, step) -> dict:
    """Counts, Table 4, fixed-t_c map, debris orbit and the ten maneuvers of one r0."""
    R, _ = orbit(sc)
    s = scan(sc.altitude, sc.r0, _THETA, _PHI, _TC, limits=(2000.0,), fast=1.0, threads=threads)
    step()
    fixed = fixed_tc_map(sc.altitude, sc.r0, _THETA, _PHI, sc.tc, 2000.0, threads=threads)
    geo = geometry(sc)
    rows = [maneuver_row(sc, v, radii, with_cvode=with_cvode) for v in scenarios.VEHICLES]
    step()
    printed = scenarios.PRINTED_COUNTS_700[sc.name]
    return {
        "geometry": geo, "scan": s, "v0_map_fixed_tc": fixed,
        "counts": {"r_max<=2000": s["counts"]["r_max<=2000"], "V0>=1": s["fast"],
                   "printed_r_max<=2000": printed[0], "printed_V0>=1": printed[1]},
        "table4": {"r0_km": sc.r0, "theta_deg": sc.theta_deg, "phi_deg": sc.phi_deg,
                   "y_max_km": geo["y_max_km"], "radial_ratio": geo["radial_ratio"],
                   "y_max_printed_km": scenarios.PRINTED_YMAX_HOMOGENEOUS[sc.name],
                   "radial_ratio_printed": scenarios.PRINTED_RADIAL_RATIO[sc.name]},
        "maneuvers": rows,
    }


def _table9(sc: Scenario) -> List[dict]:
    """Table 9: eq. (112) Delta v_x, v_xf and M(t_c) per vehicle, beside the printed values."""
    rows = []
    for v, (dv_p, vxf_p, m_p) in zip(scenarios.VEHICLES, scenarios.PRINTED_TABLE9):
        a = scenarios.burn_arithmetic(sc, v)
        rows.append({"vehicle": v.name, "mdot_kg_s": sc.mdot[v.name], **a,
                     "dv_x_printed_km_s": dv_p, "v_xf_printed_km_s": vxf_p,
                     "M_tc_printed_kg": m_p})
    return rows


def _table11(res: dict) -> List[dict]:
    """Table 11 (r0 = 300 km): y_max with thrust over [0, t_c] and 2 y_max / R."""
    R = res["geometry"]["R_km"]
    return [{"vehicle": r["vehicle"], "y_max_km": r["y_max_km"], "radial_ratio": 2 * r["y_max_km"] / R,
             "y_max_printed_km": p}
            for r, p in zip(res["maneuvers"], scenarios.PRINTED_YMAX_700_R300)]


def _table13(per: Dict[str, dict]) -> List[dict]:
    """Table 13: r(t_c) per vehicle for every r0 (closed form and CVODE) beside the printed
    column, which is the r0 = 300 km case (its Fig 47: SCD-1, r = 100.49 km)."""
    rows = []
    for i, (r_p, t_p) in enumerate(scenarios.PRINTED_TABLE13):
        first = per["leo700-r300"]["maneuvers"][i]
        row = {"vehicle": first["vehicle"], "thrust_N": first["thrust_N"], "thrust_printed_N": t_p,
               "r_tc_printed_km": r_p}
        for name, res in per.items():
            m = res["maneuvers"][i]
            key = name.split("-")[1]
            row[f"r_tc_{key}_km"] = m["r_tc_km"]
            if "r_tc_cvode_km" in m:
                row[f"r_tc_cvode_{key}_km"] = m["r_tc_cvode_km"]
        rows.append(row)
    return rows


def study(radii=(0.005, 0.0005), threads=None, with_cvode: bool = True, quiet: bool = True) -> dict:
    """The whole 700-km study, JSON-ready except the scans' arrays (see :func:`run`).

    Parameters
    ----------
    radii : (float, float), optional
        Hard-body radii of the vehicle and the debris, km (Fig 34).
    threads : int, optional
        Threads of the Strategy II scans (default: all cores).
    with_cvode : bool, optional
        Also integrate every maneuver with the CVODE reference (when compiled in).
    quiet : bool, optional
        No progress bar.

    Returns
    -------
    dict
        ``per_scenario`` (name -> counts, Table 4 row, geometry, scan, maneuvers), ``table9``,
        ``table11``, ``table13``.
    """
    names = scenarios.LEO700
    per: Dict[str, dict] = {}
    with Progress("700-km study (3 x 975061)", 2 * len(names), quiet) as p:
        for name in names:
            per[name] = _scenario_study(scenarios.SCENARIOS[name], radii, threads, with_cvode, p.step)
    return {"per_scenario": per, "table9": _table9(scenarios.SCENARIOS["leo700-r300"]),
            "table11": _table11(per["leo700-r300"]), "table13": _table13(per)}


# ---- figures -------------------------------------------------------------------------------------

def _tag(sc: Scenario) -> str:
    return f"700km_r{sc.r0:g}"


def _inertial_figure(out: str, sc: Scenario, geo: dict) -> str:
    """Figs 25-27: vehicle and debris over [0, t_c], geocentric inertial, with the Gibbs elements."""
    from .. import plotting
    R, n = orbit(sc)
    x0 = initial_state(sc)
    t = np.unique(np.r_[np.linspace(0.0, sc.tc, 601), np.linspace(sc.tc - 20.0, sc.tc, 201)])
    rel = propagate(x0, t, n)
    states = [inertial_from_relative(x, s, a=R, mu=MU) for x, s in zip(rel, t)]
    chief = np.array([c[:3] for c, _ in states])
    deb = np.array([d[:3] for _, d in states])
    el, pv, pr = geo["debris_elements"], geo["debris_elements_principal"], geo["debris_elements_printed"]
    fmt_el = lambda e: (f"a = {e['a']:.2f} km, e = {e['e']:.4f}, i = {e['i']:.2f}, "  # noqa: E731
                        f"node = {e['raan']:.2f}, perigee = {e['argp']:.2f}, f = {e['nu']:.2f} deg")
    note = (f"debris elements (Gibbs at 1000, 1001, 1002 s; coplanarity "
            f"{geo['gibbs_coplanarity']:.1e}):\n"
            f"cw (quadrants by atan2): {fmt_el(el)}\n"
            f"cw (bare arccos, as printed): {fmt_el(pv)}\n"
            f"printed (Fig {pr['figure']}): {fmt_el(pr)}")
    fig = pr["figure"]
    return plotting.inertial_trajectories(
        os.path.join(out, f"fig{fig}_inertial_{_tag(sc)}.png"),
        {f"vehicle (circular, h = {sc.altitude:g} km)": chief, "debris": deb},
        earth_radius=R_E, points={"collision at t_c": chief[-1], "debris at t = 0": deb[0]},
        title=f"Fig {fig}: collision trajectory over [0, t_c = {sc.tc:g} s], r0 = {sc.r0:g} km, "
              f"theta = {sc.theta_deg:g}, phi = {sc.phi_deg:g} deg (geocentric inertial, "
              "equatorial vehicle orbit, Phi0 = 0)",
        zoom=(chief[-1], 2.0 * sc.r0), note=note)


def _distance_figures(out: str, sc: Scenario, step, vehicles=None) -> List[str]:
    """r(t) of every vehicle with and without thrust: Figs 28-33 (Mariner 3, SOHO) and
    appendix A (the other eight vehicles; Figs 35-42, 43-50, 51-58 for r0 = 100, 300, 500)."""
    from .. import plotting
    R, n = orbit(sc)
    x0 = initial_state(sc)
    t = np.unique(np.r_[np.linspace(0.0, sc.tc, 2981), sc.tc])
    coast = np.linalg.norm(propagate(x0, t, n)[:, :3], axis=1)
    figs = []
    numbers = scenarios.FIGURES_700_DISTANCE[sc.name]
    appendix = scenarios.FIGURES_700_APPENDIX[sc.name]
    for v in scenarios.VEHICLES if vehicles is None else [scenarios.vehicle(n) for n in vehicles]:
        b = make_burn(sc, v)
        r = np.linalg.norm(propagate(x0, t, n, burns=[b])[:, :3], axis=1)
        label = f"Fig {numbers[v.name]}" if v.name in numbers else f"Appendix A (Figs {appendix})"
        slug = v.name.replace(" ", "_")
        stem = (f"fig{numbers[v.name]}" if v.name in numbers else "appendix") + \
            f"_distance_{_tag(sc)}_{slug}.png"
        figs.append(plotting.relative_distance(
            os.path.join(out, stem), t,
            {"no thrust (collision)": coast, f"{v.name} (mdot = {b.mdot:g} kg/s)": r},
            tc=sc.tc, reference="no thrust (collision)", inset=(sc.tc - 120.0, sc.tc),
            title=f"{label}: relative distance, {v.name}, h = {sc.altitude:g} km, r0 = "
                  f"{sc.r0:g} km, thrust over [0, t_c], ve = {sc.ve:g} km/s, r(t_c) = {r[-1]:.2f} km"))
        step()
    return figs


def figures(out: str, res: dict, quiet: bool = True, vehicles=None) -> List[str]:
    """Write every figure of the 700-km study into ``out`` (the r(t) figures of ``vehicles``,
    names, default all ten); returns the paths."""
    from .. import plotting
    figs: List[str] = []
    per = res["per_scenario"]
    with Progress("figures", len(per) * (4 + len(scenarios.VEHICLES)), quiet) as p:
        for name, r in per.items():
            sc = scenarios.SCENARIOS[name]
            s, c = r["scan"], r["counts"]
            num = scenarios.FIGURES_700_SCAN[name]
            note = (f"h = {sc.altitude:g} km, r0 = {sc.r0:g} km, 73 x 37 x 361 grid\n"
                    f"r_max <= 2000 km: {c['r_max<=2000']} (printed {c['printed_r_max<=2000']})\n"
                    f"V0 >= 1 km/s: {c['V0>=1']} (printed {c['printed_V0>=1']})")
            figs.append(plotting.speed_histogram(
                os.path.join(out, f"fig{num[0]}_v0_histogram_{_tag(sc)}.png"), s["hist_edges"],
                s["hist_counts"], note=note, log=True, threshold=1.0,
                title=f"Fig {num[0]}: initial conditions vs collision speed (Strategy II, "
                      f"r_max <= 2000 km), h = {sc.altitude:g} km, r0 = {sc.r0:g} km"))
            p.step()
            figs.append(plotting.theta_phi_map(
                os.path.join(out, f"fig{num[1]}_theta_phi_{_tag(sc)}_tc{sc.tc:g}.png"), _THETA,
                _PHI, r["v0_map_fixed_tc"], label=f"V0 at t_c = {sc.tc:g} s (km/s)",
                title=f"Fig {num[1]}: directions (109) with r_max <= 2000 km at t_c = {sc.tc:g} s, "
                      f"h = {sc.altitude:g} km, r0 = {sc.r0:g} km"))
            p.step()
            figs.append(plotting.theta_phi_map(
                os.path.join(out, f"fig{num[1]}b_theta_phi_{_tag(sc)}_max_over_tc.png"), _THETA,
                _PHI, s["v0_map"], label="max V0 over t_c in [1200, 3000] s (km/s)",
                title=f"Fig {num[1]} variant: max V0 over t_c in [1200, 3000] s, directions with "
                      f"r_max <= 2000 km, h = {sc.altitude:g} km, r0 = {sc.r0:g} km"))
            p.step()
            figs.append(_inertial_figure(out, sc, r["geometry"]))
            p.step()
            figs.extend(_distance_figures(out, sc, p.step, vehicles))
    return figs


# ---- output --------------------------------------------------------------------------------------

def _elements_rows(geo: dict) -> List[List[str]]:
    keys = ("a", "e", "i", "raan", "argp", "nu")
    specs = (".2f", ".4f", ".2f", ".2f", ".2f", ".2f")
    rows = []
    for label, el in (("cw (atan2 quadrants)", geo["debris_elements"]),
                      ("cw (bare arccos)", geo["debris_elements_principal"]),
                      (f"printed (Fig {geo['debris_elements_printed']['figure']})",
                       geo["debris_elements_printed"])):
        rows.append([label] + [fmt(el[k], s) if "printed" not in label else f"{el[k]:g}"
                               for k, s in zip(keys, specs)])
    return rows


def _print(res: dict, figs: List[str], radii, elapsed: float) -> None:
    per = res["per_scenario"]
    g0 = next(iter(per.values()))["geometry"]
    print("cwpy demo --scenario leo700: the 700-km study (dissertation sec. 6.1-6.3); frame RSW, "
          "km, s, kg")
    print(f"  h = {g0['altitude_km']:g} km, R = {g0['R_km']:g} km, n = {g0['n_rad_s']:.6e} rad/s, "
          f"T = {g0['period_s']:.1f} s; collision at t_c = {g0['tc_s']:g} s; r0 = 100, 300, 500 km")
    print()
    print("Strategy II counts (73 theta x 37 phi x 361 t_c = 975061 cases per r0), Figs 10-12:")
    print(table(["r0 km", "r_max <= 2000 km", "printed", "and V0 >= 1 km/s", "printed", "max V0 km/s"],
                [[f"{r['geometry']['r0_km']:g}", str(r["counts"]["r_max<=2000"]),
                  str(r["counts"]["printed_r_max<=2000"]), str(r["counts"]["V0>=1"]),
                  str(r["counts"]["printed_V0>=1"]), fmt(r["scan"]["v0_max_km_s"], ".3f")]
                 for r in per.values()]))
    print()
    print("Table 4 (homogeneous case): expansion check 2 y_max / R, y_max the largest radial "
          "separation over [0, t_c]")
    print(table(["r0 km", "theta", "phi", "y_max cw km", "printed", "2y_max/R cw", "printed"],
                [[f"{t['r0_km']:g}", f"{t['theta_deg']:g}", f"{t['phi_deg']:g}",
                  f"{t['y_max_km']:.5f}", f"{t['y_max_printed_km']:.5f}",
                  f"{t['radial_ratio']:.3e}", f"{t['radial_ratio_printed']:.2e}"]
                 for t in (r["table4"] for r in per.values())]))
    print()
    for r in per.values():
        g = r["geometry"]
        x0 = g["x0_rsw"]
        print(f"Collision geometry r0 = {g['r0_km']:g} km (theta {g['theta_deg']:g}, phi "
              f"{g['phi_deg']:g}): x0 = ({x0[0]:.3f}, {x0[1]:.3f}, {x0[2]:.3f}) km, V0 = "
              f"{g['V0_km_s']:.5f} km/s, coast r_max = {g['r_max_km']:.1f} km, "
              f"(r_max/R)^2 = {g['range_ratio']:.4f}")
        print(f"  debris orbit, Gibbs at 1000, 1001, 1002 s (coplanarity "
              f"{g['gibbs_coplanarity']:.1e}):")
        print(table(["", "a km", "e", "i deg", "node deg", "perigee deg", "true anom. deg"],
                    _elements_rows(g), indent="    "))
    print()
    print("Table 9 (ve = 0.5 km/s, t_c = 2980 s): eq. (112) and M(t_c), recomputed vs printed")
    print(table(["vehicle", "mdot kg/s", "dv_x km/s", "printed", "v_xf km/s", "printed",
                 "M(t_c) kg", "printed"],
                [[r["vehicle"], f"{r['mdot_kg_s']:g}", f"{r['dv_x_km_s']:.4f}",
                  f"{r['dv_x_printed_km_s']:g}", f"{r['v_xf_km_s']:.4f}",
                  f"{r['v_xf_printed_km_s']:g}", f"{r['M_tc_kg']:.2f}", f"{r['M_tc_printed_kg']:g}"]
                 for r in res["table9"]]))
    print()
    print("Table 11 (r0 = 300 km): y_max with thrust over [0, t_c], recomputed vs printed")
    print(table(["vehicle", "y_max cw km", "printed", "2y_max/R cw"],
                [[r["vehicle"], f"{r['y_max_km']:.5f}", str(r["y_max_printed_km"]),
                  f"{r['radial_ratio']:.3e}"] for r in res["table11"]]))
    print()
    w = next(iter(per.values()))["maneuvers"][0]["window_s"]
    print(f"Maneuvers of every vehicle: thrust over [0, t_c], M(t) = M0 - mdot t, equal CW1960 "
          f"components of ve; closest approach over [{w[0]:.0f}, {w[1]:.0f}] s; radii "
          f"{radii[0] * 1e3:g} m + {radii[1] * 1e3:g} m")
    for name, r in per.items():
        print(f"  r0 = {r['geometry']['r0_km']:g} km:")
        print(table(["vehicle", "r(t_c) km", "t_ca s", "d_ca km", "evades", "r_max km",
                     "(r_max/R)^2", "2y_max/R", "prop. used kg"],
                    [[m["vehicle"], f"{m['r_tc_km']:.2f}", f"{m['t_closest_s']:.1f}",
                      f"{m['d_closest_km']:.2f}", "yes" if m["success"] else "NO",
                      f"{m['r_max_km']:.1f}", f"{m['range_ratio']:.4f}", f"{m['radial_ratio']:.2e}",
                      fmt(m["propellant_used_kg"], ".2f")] for m in r["maneuvers"]], indent="    "))
    print()
    print("Table 13 (700 km): miss distance r(t_c) in km, printed vs recomputed (closed form; "
          "CVODE beside it)")
    keys = [n.split("-")[1] for n in per]
    head = ["vehicle", "T printed N", "T cw N", "printed"]
    for k in keys:
        head += [f"cw {k}", f"CVODE {k}"]
    print(table(head + ["printed/cw"],
                [[r["vehicle"], f"{r['thrust_printed_N']:g}", f"{r['thrust_N']:.2f}",
                  f"{r['r_tc_printed_km']:.2f}"]
                 + sum(([f"{r[f'r_tc_{k}_km']:.2f}", fmt(r.get(f"r_tc_cvode_{k}_km"), ".2f")]
                        for k in keys), [])
                 + [f"{r['r_tc_printed_km'] / r['r_tc_r300_km']:.3f}"] for r in res["table13"]]))
    print("  the printed column is the r0 = 300 km case (Fig 47: SCD-1, r = 100.49 km); r(t_c) "
          "cannot depend on r0 (linear dynamics, the coast part ends at the origin), and the "
          "printed values do not reproduce (docs/errata.md)")
    if figs:
        print()
        print(f"Figures ({len(figs)}) in {os.path.dirname(figs[0]) or '.'}:")
        for f in figs:
            print(f"  {os.path.basename(f)}")
    print()
    print(f"done in {elapsed:.1f} s")


def _json(res: dict, figs: List[str], elapsed: float) -> dict:
    per = {}
    for name, r in res["per_scenario"].items():
        per[name] = {"geometry": r["geometry"], "counts": r["counts"], "table4": r["table4"],
                     "scan": scan_summary(r["scan"]), "maneuvers": r["maneuvers"],
                     "v0_map_fixed_tc": {"tc_s": scenarios.SCENARIOS[name].tc,
                                         "theta_deg": _THETA, "phi_deg": _PHI,
                                         "v0_km_s": r["v0_map_fixed_tc"]}}
    return {"scenarios": per, "table9": res["table9"], "table11": res["table11"],
            "table13": res["table13"], "figures": figs, "elapsed_s": elapsed}


def run(args: argparse.Namespace, outdir_path) -> int:
    """The 700-km demo for the parsed `cwpy demo` arguments (``outdir_path``: figures or None)."""
    t_start = time.perf_counter()
    radii = (args.vehicle_radius, args.debris_radius)
    res = study(radii, threads=args.threads, quiet=args.quiet)
    figs = figures(outdir_path, res, args.quiet) if outdir_path is not None else []
    elapsed = time.perf_counter() - t_start
    if args.json:
        dump_json(_json(res, figs, elapsed))
    elif args.csv:
        write_csv([{k: v for k, v in r.items()} for r in res["table13"]])
    else:
        _print(res, figs, radii, elapsed)
    return 0
