"""`cwpy evade`: one evasive maneuver from a catalog scenario: r(t) with and without thrust,
the closest approach, the propellant and the linearization checks (Figs 20-24)."""

from __future__ import annotations

import argparse
import os
from typing import List

import numpy as np

from .. import evasion
from ..burns import delta_v
from ..scenarios import encounter_window, make_burn
from ..stm import propagate
from .output import dump_json, fmt, outdir, table, write_csv
from .parser import (count, encounter, encounter_args, nonnegative, output_args, positive,
                     radii_args, scenario_vehicle_args)

__all__ = ["run", "add_parser"]


def run(args: argparse.Namespace) -> int:
    """`cwpy evade`: one maneuver; returns the exit status."""
    out = outdir(args.out)
    sc, v = args.scenario, args.vehicle
    tc, R, n, x0 = encounter(args)
    start = args.start
    if start >= tc:
        raise ValueError(f"--start: the burn must start before t_c = {tc:g} s")
    duration = args.duration if args.duration is not None else tc - start
    b = make_burn(sc, v, mdot=args.mdot, ve=args.ve, start=start, duration=duration, tc=tc)
    window = tuple(args.window) if args.window else encounter_window(tc, n)
    if window[1] < window[0]:
        raise ValueError("--window: T1 must be >= T0")
    if window[0] < 0.0:
        raise ValueError("--window: T0 must be >= 0")
    e = evasion.evaluate(x0, tc, n=n, burns=[b], a=R, window=window,
                         hbr=(args.vehicle_radius, args.debris_radius))
    t_end = max(tc + 300.0, window[1])
    # zoom of the figures: around t_c and the closest approach, scaled to the crossing time
    v_rel = max(float(np.linalg.norm(x0[3:])), 1e-6)
    mid = 0.5 * (tc + e.t_closest)
    hw = min(150.0, max(1.0, 10.0 * e.d_closest / v_rel, 1.5 * abs(tc - e.t_closest)))
    zoom = (max(0.0, mid - hw), mid + hw)
    t = np.unique(np.r_[np.linspace(0.0, t_end, args.samples), tc, b.start, b.end,
                        np.linspace(zoom[0], zoom[1], 401) if out is not None else []])
    r_coast = np.linalg.norm(propagate(x0, t, n)[:, :3], axis=1)
    r_burn = np.linalg.norm(propagate(x0, t, n, burns=[b])[:, :3], axis=1)
    figs: List[str] = []
    if out is not None:
        from .. import plotting
        slug = v.name.replace(" ", "_")
        curves = {"no thrust (collision)": r_coast,
                  f"{v.name}, thrust over [{b.start:g}, {b.end:g}] s": r_burn}
        for log in (False, True):
            figs.append(plotting.relative_distance(
                os.path.join(out, f"evade_{sc.name}_{slug}_{'log' if log else 'linear'}.png"), t,
                curves, tc=tc, log=log, reference="no thrust (collision)",
                title=f"{v.name}: relative distance, {sc.name} (h = {sc.altitude:g} km), "
                      f"mdot = {b.mdot:g} kg/s, ve = {np.linalg.norm(b.ve):g} km/s",
                inset=None if log else zoom))
    d = e.to_dict()
    d.update({"scenario": sc.name, "vehicle": v.name, "mdot_kg_s": b.mdot,
              "ve_km_s": float(np.linalg.norm(b.ve)), "burn_start_s": b.start, "burn_end_s": b.end,
              "burns_out": b.burns_out, "thrust_N": b.mdot * float(np.linalg.norm(b.ve)) * 1e3,
              "delta_v_km_s": delta_v(float(np.linalg.norm(b.ve)), b.m0, b.end_mass),
              "x0_rsw": x0.tolist(), "figures": figs})
    if args.json:
        dump_json(d)
    elif args.csv:
        write_csv([{"t_s": float(a), "r_coast_km": float(c), "r_thrust_km": float(r)}
                    for a, c, r in zip(t, r_coast, r_burn)])
    else:
        print(f"Evasive maneuver: {v.name} in scenario {sc.name} (h = {sc.altitude:g} km, "
              f"debris collides at t_c = {tc:g} s without thrust); frame RSW")
        rows = [
            ["burn", f"[{b.start:g}, {b.end:g}] s, mdot = {b.mdot:g} kg/s, ve = "
                     f"{np.linalg.norm(b.ve):g} km/s (equal CW1960 components)"
                     + (", burnout" if b.burns_out else "")],
            ["thrust, delta v", f"{d['thrust_N']:.2f} N, {d['delta_v_km_s']:.5f} km/s"],
            ["propellant used / left", f"{fmt(e.propellant_used, '.3f')} / "
                                       f"{fmt(e.propellant_left, '.3f')} kg (mass {fmt(e.mass_end, '.3f')} kg)"],
            ["r(t_c) with / without thrust", f"{e.miss_tc:.4f} / {e.miss_tc_coast:.2e} km"],
            ["closest approach window", f"[{e.t0:g}, {e.t1:g}] s"],
            ["closest approach, thrust", f"{e.d_closest:.4f} km at t = {e.t_closest:.3f} s"],
            ["closest approach, coast", f"{e.d_closest_coast:.3e} km at t = {e.t_closest_coast:.3f} s"],
            ["hard-body radii (Fig 34)", f"{e.radii[0] * 1e3:g} m + {e.radii[1] * 1e3:g} m: "
                                         f"margin {e.margin:.4f} km -> "
                                         + ("evades" if e.success else "COLLIDES")],
            ["max range, (r_max/R)^2", f"{e.r_max:.2f} km at t = {e.t_r_max:.1f} s, {e.range_ratio:.4f}"],
            ["y_max (radial), 2 y_max/R", f"{e.y_max:.5f} km at t = {e.t_y_max:.1f} s, "
                                          f"{e.radial_ratio:.3e}"],
        ]
        print(table(["quantity", "value"], rows, left=True))
        for f in figs:
            print(f"  wrote {f}")
    return 0


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Register `evade` and its options."""
    s = sub.add_parser("evade", help="one maneuver: r(t) with and without thrust (Figs 20-24)",
                       description="One evasive maneuver from a catalog scenario: the debris "
                                   "would hit the vehicle at t_c; the vehicle burns and the "
                                   "closest approach, propellant and linearization checks are "
                                   "reported.")
    output_args(s, None, "write r(t) figures (linear and log, PNG) to DIR")
    scenario_vehicle_args(s, "catalog vehicle (default 'Marte 1M'; case and spaces "
                          "ignored: marte1m, soho, cbers2b, ...)")
    s.add_argument("--mdot", type=positive, default=None, metavar="KG_S",
                   help="mass flow, kg/s (default: the scenario's value for the vehicle)")
    s.add_argument("--ve", type=positive, default=None, metavar="KM_S",
                   help="exhaust speed, km/s (default: the scenario's)")
    s.add_argument("--start", type=nonnegative, default=0.0, metavar="S", help="burn start, s")
    s.add_argument("--duration", type=nonnegative, default=None, metavar="S",
                   help="burn length, s (default: until t_c; burnout at the dry mass ends it earlier)")
    encounter_args(s, "closest-approach window, s")
    s.add_argument("--samples", type=count, default=2001, help="r(t) samples for CSV/figures")
    radii_args(s)
    s.set_defaults(func=run)
