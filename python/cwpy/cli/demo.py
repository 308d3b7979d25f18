"""`cwpy demo`, the main job: the 220-km evasive-maneuver study over the vehicle catalog
(collision geometry and Fig 19, the Strategy II scan and Figs 9 and 13, the ten vehicles'
maneuvers and Figs 20-24, Table 12 recomputed beside the printed one)."""

from __future__ import annotations

import argparse
import os
import time
from typing import Any, Dict, List, Optional, Sequence

import numpy as np

from .. import evasion, scenarios
from .._core import HAS_CVODE
from ..burns import delta_v
from ..inertial import inertial_from_relative
from ..reference import integrate
from ..scenarios import (MU, R_E, Scenario, Vehicle, encounter_window, geometry, initial_state,
                         make_burn, orbit)
from ..stm import propagate
from .map import fixed_tc_map, scan, scan_summary
from .output import Progress, dump_json, fmt, outdir, table, write_csv
from .parser import count, output_args, radii_args

__all__ = ["maneuver_row", "run", "add_parser"]


def maneuver_row(sc: Scenario, v: Vehicle, radii: Sequence[float],
                 window: Optional[Sequence[float]] = None, with_cvode: bool = True,
                 **burn_kw: Any) -> Dict[str, Any]:
    """Everything the demo prints for one vehicle."""
    R, n = orbit(sc)
    x0 = initial_state(sc)
    b = make_burn(sc, v, **burn_kw)
    w = encounter_window(sc.tc, n) if window is None else window
    e = evasion.evaluate(x0, sc.tc, n=n, burns=[b], a=R, window=w, hbr=radii)
    e_full = evasion.closest_approach(x0, 0.0, sc.tc, n=n, burns=[b])
    row = {"vehicle": v.name, "dry_mass_kg": v.dry_mass, "M0_kg": v.m0, "mdot_kg_s": b.mdot,
           "thrust_N": b.mdot * float(np.linalg.norm(b.ve)) * 1e3,
           "burn_start_s": b.start, "burn_end_s": b.end, "burns_out": b.burns_out,
           "delta_v_km_s": delta_v(float(np.linalg.norm(b.ve)), b.m0, b.end_mass),
           "propellant_used_kg": e.propellant_used, "propellant_left_kg": e.propellant_left,
           "r_tc_km": e.miss_tc, "r_tc_coast_km": e.miss_tc_coast,
           "t_closest_s": e.t_closest, "d_closest_km": e.d_closest,
           "window_s": [e.t0, e.t1], "t_closest_0_tc_s": e_full[0], "d_closest_0_tc_km": e_full[1],
           "margin_km": e.margin, "success": e.success, "r_max_km": e.r_max,
           "range_ratio": e.range_ratio, "y_max_km": e.y_max, "radial_ratio": e.radial_ratio}
    if with_cvode and HAS_CVODE:
        ref = integrate(x0, [sc.tc], n, burns=[b])[0]
        row["r_tc_cvode_km"] = float(np.linalg.norm(ref[:3]))
    return row


def _curves(sc: Scenario, names: Sequence[str], t: np.ndarray) -> Dict[str, np.ndarray]:
    R, n = orbit(sc)
    x0 = initial_state(sc)
    out = {"no thrust (collision)": np.linalg.norm(propagate(x0, t, n)[:, :3], axis=1)}
    for name in names:
        b = make_burn(sc, scenarios.vehicle(name))
        out[f"{name} (mdot = {b.mdot:g} kg/s)"] = np.linalg.norm(
            propagate(x0, t, n, burns=[b])[:, :3], axis=1)
    return out


def _fig19(out: str, sc: Scenario, vehicle_name: str = "Marte 1M") -> str:
    from .. import plotting
    R, n = orbit(sc)
    x0 = initial_state(sc)
    b = make_burn(sc, scenarios.vehicle(vehicle_name))
    t = np.unique(np.r_[np.linspace(0.0, sc.tc, 1201), np.linspace(sc.tc - 20.0, sc.tc, 401)])
    chief = np.array([inertial_from_relative(np.zeros(6), s, a=R, mu=MU)[0][:3] for s in t])
    rel = propagate(x0, t, n)
    deb = np.array([inertial_from_relative(x, s, a=R, mu=MU)[1][:3] for x, s in zip(rel, t)])
    # the debris seen from the thrusting vehicle: the vehicle is at debris - relative(with thrust)
    rel_b = propagate(x0, t, n, burns=[b])
    veh_b = np.array([_vehicle_position(chief_i, deb_i, rb, rc)
                      for chief_i, deb_i, rb, rc in zip(chief, deb, rel_b, rel)])
    tc_point = chief[-1]
    return plotting.inertial_trajectories(
        os.path.join(out, "fig19_inertial_220km.png"),
        {"vehicle, no thrust (circular, h = 220 km)": chief, "debris (Gibbs: see table)": deb,
         f"vehicle with {vehicle_name}'s burn": veh_b},
        earth_radius=R_E, points={"collision at t_c": tc_point, "t = 0": chief[0]},
        title=f"Fig 19: collision trajectory over [0, t_c = {sc.tc:g} s], geocentric inertial\n"
              "(equatorial vehicle orbit, Phi0 = 0; Earth to scale, R_E = 6378 km)",
        zoom=(tc_point, 60.0))


def _vehicle_position(chief, deb, rel_burn, rel_coast):
    """Inertial vehicle position when it thrusts: the debris is unaffected, so the vehicle moved
    by -(rel_burn - rel_coast), expressed in the rotating frame at that instant. The rotating
    frame's axes follow from the unperturbed chief position (equatorial, radial = chief/|chief|)."""
    x = chief / np.linalg.norm(chief)
    z = np.array([0.0, 0.0, 1.0])
    y = np.cross(z, x)
    d = rel_burn[:3] - rel_coast[:3]
    return chief - (d[0] * x + d[1] * y + d[2] * z)


def run(args: argparse.Namespace) -> int:
    """`cwpy demo`: the whole 220-km study (or with ``--scenario leo700`` the 700-km one);
    returns the exit status."""
    t_start = time.perf_counter()
    out = outdir(None if args.no_figures else args.out)
    if args.scenario == "leo700":
        from . import demo700
        return demo700.run(args, out)
    sc = scenarios.SCENARIOS["leo220"]
    radii = (args.vehicle_radius, args.debris_radius)
    geo = geometry(sc)
    th, ph, tcs = np.arange(0.0, 360.1, 5.0), np.arange(0.0, 180.1, 5.0), np.arange(1200.0, 3000.1, 5.0)
    with Progress("Strategy II scan (975061)", 20, args.quiet) as p:
        sc_res = scan(sc.altitude, sc.r0, th, ph, tcs, limits=(610.0, 2000.0), fast=1.0,
                      threads=args.threads, progress=p.step)
    with Progress("maneuvers", len(scenarios.VEHICLES), args.quiet) as p:
        rows = []
        for v in scenarios.VEHICLES:
            rows.append(maneuver_row(sc, v, radii))
            p.step()
    for r, printed in zip(rows, scenarios.PRINTED_TABLE12):
        r["r_tc_printed_km"], r["thrust_printed_N"] = printed
    figures: List[str] = []
    if out is not None:
        figures = _demo_figures(out, sc, sc_res, args.quiet)
    elapsed = time.perf_counter() - t_start
    if args.json:
        dump_json({"geometry": geo, "scan": scan_summary(sc_res), "maneuvers": rows,
                    "figures": figures, "elapsed_s": elapsed})
    elif args.csv:
        write_csv(rows)  # the window's ends become window_0_s, window_1_s
    else:
        _print_demo(geo, sc_res, rows, figures, radii, sc, elapsed)
    return 0


def _demo_figures(out: str, sc: Scenario, s: dict, quiet: bool) -> List[str]:
    from .. import plotting
    R, n = orbit(sc)
    figs: List[str] = []
    with Progress("figures", 4 + 2 * len(scenarios.FIGURE_PAIRS), quiet) as p:
        c = s["counts"]
        note = (f"h = {sc.altitude:g} km, r0 = {sc.r0:g} km, 73 x 37 x 361 grid\n"
                f"r_max <= 2000 km: {c['r_max<=2000']}\nV0 >= 1 km/s: {s['fast']}")
        figs.append(plotting.speed_histogram(
            os.path.join(out, "fig09_v0_histogram_220km.png"), s["hist_edges"], s["hist_counts"],
            title="Fig 9: initial conditions vs collision speed (Strategy II, r_max <= 2000 km)",
            note=note, log=True, threshold=1.0))
        p.step()
        fast = s["hist_edges"][:-1] >= 1.0 - 1e-12
        e = s["hist_edges"]
        k0 = int(np.argmax(fast))
        figs.append(plotting.speed_histogram(
            os.path.join(out, "fig09b_v0_histogram_fast_220km.png"), e[k0:], s["hist_counts"][k0:],
            title="Fig 9 (detail): the conditions with V0 >= 1 km/s",
            note=f"V0 >= 1 km/s: {s['fast']} (text: 1606 and 1601)"))
        p.step()
        tc_map = scenarios.TC_FIXED_MAP[sc.name]
        figs.append(plotting.theta_phi_map(
            os.path.join(out, "fig13_theta_phi_220km.png"), s["theta"], s["phi"],
            fixed_tc_map(sc.altitude, sc.r0, s["theta"], s["phi"], tc_map, 2000.0),
            title=f"Fig 13: directions (109) with r_max <= 2000 km at t_c = {tc_map:g} s, "
                  f"h = 220 km, r0 = 3 km (max over t_c: cwpy map)",
            label=f"V0 at t_c = {tc_map:g} s (km/s)"))
        p.step()
        figs.append(_fig19(out, sc))
        p.step()
        t = np.linspace(0.0, sc.tc + 300.0, 2968)
        t = np.unique(np.r_[t, sc.tc])
        for fig, names in scenarios.FIGURE_PAIRS:
            curves = _curves(sc, names, t)
            for log in (False, True):
                name = f"fig{fig}_distance_{'log' if log else 'linear'}.png"
                figs.append(plotting.relative_distance(
                    os.path.join(out, name), t, curves, tc=sc.tc, log=log,
                    reference="no thrust (collision)",
                    title=f"Fig {fig}: relative distance, h = 220 km, thrust over [0, t_c], "
                          f"ve = {sc.ve:g} km/s",
                    inset=None if log else (sc.tc - 120.0, sc.tc + 120.0)))
                p.step()
    return figs


def _print_demo(geo, s, rows, figures, radii, sc, elapsed) -> None:
    el, pe = geo["debris_elements"], geo["debris_elements_printed"]
    x0 = geo["x0_rsw"]
    print("cwpy demo: the 220-km evasive-maneuver study (dissertation sec. 6.1-6.3); frame RSW, "
          "km, s, kg")
    print()
    print(f"Collision geometry (scenario {geo['scenario']}): h = {geo['altitude_km']:g} km, "
          f"R = {geo['R_km']:g} km, n = {geo['n_rad_s']:.6e} rad/s, T = {geo['period_s']:.1f} s")
    print(f"  debris at r0 = {geo['r0_km']:g} km, theta = {geo['theta_deg']:g}, phi = "
          f"{geo['phi_deg']:g} deg (CW1960, eq. 109) -> r0 = ({x0[0]:.5f}, {x0[1]:.5f}, "
          f"{x0[2]:.5f}) km")
    print(f"  collision at t_c = {geo['tc_s']:g} s needs v0 = ({x0[3]:.5e}, {x0[4]:.5e}, "
          f"{x0[5]:.5f}) km/s, V0 = {geo['V0_km_s']:.5f} km/s")
    print(f"  coast: r_max = {geo['r_max_km']:.2f} km at t = {geo['t_r_max_s']:.1f} s, "
          f"(r_max/R)^2 = {geo['range_ratio']:.4f}; y_max = {geo['y_max_km']:.5f} km "
          f"(Table 3: 1.35451), 2 y_max/R = {geo['radial_ratio']:.3e}")
    print("  debris orbit (Gibbs at 1000, 1001, 1002 s), cw vs Fig 19:")
    print(table(["", "a (km)", "e", "i (deg)", "node (deg)", "perigee (deg)", "true anom. (deg)"],
                 [["cw"] + [fmt(el["a"], ".1f"), fmt(el["e"], ".4f"), fmt(el["i"], ".2f"),
                            fmt(el["raan"], ".2f"), fmt(el["argp"], ".2f"), fmt(el["nu"], ".2f")],
                  ["printed"] + [f"{pe[k]:g}" for k in ("a", "e", "i", "raan", "argp", "nu")]],
                 indent="    "))
    print()
    c = s["counts"]
    print(f"Strategy II scan, r0 = 3 km: 73 theta x 37 phi x 361 t_c = {s['cases']} cases, "
          f"{s['non_singular']} non-singular")
    print(table(["condition", "cw", "printed"],
                 [["r_max <= 610 km", str(c["r_max<=610"]), str(scenarios.PRINTED_COUNTS_220["r_max<=610"])],
                  ["r_max <= 2000 km", str(c["r_max<=2000"]), str(scenarios.PRINTED_COUNTS_220["r_max<=2000"])],
                  ["  and V0 >= 1 km/s", str(s["fast"]), "1606 (and 1601)"]]))
    print(f"  largest V0 with r_max <= 2000 km: {s['v0_max_km_s']:.3f} km/s")
    print()
    w = rows[0]["window_s"]
    print(f"Maneuvers: each vehicle thrusts over [0, t_c] with M(t) = M0 - mdot t, M0 = 1.2 M_V, "
          f"ve = {sc.ve:g} km/s with equal CW1960 components;")
    print(f"closest approach over the encounter window [{w[0]:.0f}, {w[1]:.0f}] s "
          f"(t_c -+ T/4); hard-body radii {radii[0] * 1e3:g} m + {radii[1] * 1e3:g} m (Fig 34)")
    print(table(
        ["vehicle", "mdot kg/s", "dv km/s", "prop used kg", "left kg", "r(t_c) km", "t_ca s",
         "d_ca km", "evades", "(r_max/R)^2", "2y_max/R"],
        [[r["vehicle"], f"{r['mdot_kg_s']:g}", f"{r['delta_v_km_s']:.4f}",
          fmt(r["propellant_used_kg"], ".2f"), fmt(r["propellant_left_kg"], ".2f"),
          f"{r['r_tc_km']:.2f}", f"{r['t_closest_s']:.1f}", f"{r['d_closest_km']:.2f}",
          "yes" if r["success"] else "NO", f"{r['range_ratio']:.4f}", f"{r['radial_ratio']:.2e}"]
         for r in rows]))
    r0 = rows[0]
    print(f"  over [0, t_c] the closest approach is at the start: {r0['d_closest_0_tc_km']:.3f} km "
          f"at t = {r0['t_closest_0_tc_s']:.3f} s (the debris starts 3 km away, closing)")
    print()
    print("Table 12 (220 km): miss distance r(t_c) in km, printed vs recomputed")
    print(table(["vehicle", "T printed N", "T cw N", "printed", "cw closed form", "CVODE",
                  "printed/cw"],
                 [[r["vehicle"], f"{r['thrust_printed_N']:g}", f"{r['thrust_N']:.2f}",
                   f"{r['r_tc_printed_km']:.2f}", f"{r['r_tc_km']:.2f}",
                   fmt(r.get("r_tc_cvode_km"), ".2f"), f"{r['r_tc_printed_km'] / r['r_tc_km']:.3f}"]
                  for r in rows]))
    print("  the printed r(t_c) do not reproduce (see docs/dissertation-tables.md); closed form "
          "and CVODE agree")
    if figures:
        print()
        print(f"Figures ({len(figures)}) in {os.path.dirname(figures[0]) or '.'}:")
        for f in figures:
            print(f"  {os.path.basename(f)}")
    print()
    print(f"done in {elapsed:.1f} s")


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Register `demo` and its options."""
    s = sub.add_parser("demo", help="the main job: the 220-km study (or the 700-km one)",
                       description="The main job: collision geometry of the 220-km scenario "
                                   "(Fig 19, Gibbs), the Strategy II scan (Figs 9, 13), the ten "
                                   "vehicles' maneuvers (Figs 20-24) and Table 12 recomputed "
                                   "beside the printed one. With --scenario leo700: the 700-km "
                                   "study for r0 = 100, 300, 500 km (Strategy II counts, Table 4, "
                                   "Figs 10-12, 14-16, 25-33 and appendix A, Tables 9, 11, 13).")
    s.add_argument("--scenario", choices=("leo220", "leo700"), default="leo220",
                   help="the study: leo220 (default, h = 220 km, r0 = 3 km) or leo700 (h = 700 km, "
                        "r0 = 100, 300, 500 km)")
    output_args(s, "cwpy-demo", "write the figures (PNG) to DIR (default ./cwpy-demo)")
    s.add_argument("--no-figures", action="store_true", help="do not write figures")
    s.add_argument("--threads", type=count, default=None, help="scan threads (default: all cores)")
    radii_args(s)
    s.set_defaults(func=run)
