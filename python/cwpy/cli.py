"""Command line of cwpy: ``cwpy <command>`` or ``python -m cwpy <command>``.

Commands
--------
demo        the main job: the 220-km evasive-maneuver study over the vehicle catalog (collision
            geometry, Strategy II scan, maneuvers, Table 12 recomputed), figures to --out
map         a Strategy II scan: counts, V0 histogram and theta-phi map
evade       one maneuver: r(t) with and without thrust, closest approach, propellant, checks
rendezvous  the homework's two-impulse rendezvous (seed 001)
design      the minimum-propellant evasive burn (burn, then coast) and the Pareto front

Frame RSW, units km, s, kg, km/s. Text tables go to stdout (``--json`` / ``--csv`` instead);
figures (PNG) to ``--out DIR``; progress on stderr when it is a terminal (``--quiet``: never).
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import os
import sys
import time
from typing import Dict, List, Optional, Sequence

import numpy as np

import cwpy
from cwpy import catalog, evasion, study

MU = cwpy.MU_EARTH
R_E = cwpy.R_EARTH_DISSERTATION

#: Figures 20-24 of the dissertation: the vehicles drawn together.
FIGURE_PAIRS = ((20, ("Marte 1M", "SOHO")), (21, ("CBERS 2B", "SCD-1")),
                (22, ("Mariner 3", "MAVEN")), (23, ("Voyager 1", "Mariner 6")),
                (24, ("Sputnik 22", "Zond 3")))
#: Fig 19's debris elements as printed (a km, e, i, node, perigee, true anomaly in degrees).
PRINTED_FIG19 = {"a": 6479.6, "e": 0.06, "i": 15.6, "raan": 180.0, "argp": 94.0, "nu": 154.5}
#: Printed Strategy II counts at 220 km, r0 = 3 km (sec. 6.1).
PRINTED_COUNTS_220 = {"r_max<=610": 971849, "r_max<=2000": 975061, "V0>=1": 1606}


# ---- progress bar -------------------------------------------------------------------------------

class Progress:
    """A one-line progress bar on stderr; silent when stderr is not a terminal or ``quiet``."""

    def __init__(self, label: str, total: int, quiet: bool = False, stream=None):
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = (not quiet) and hasattr(self.stream, "isatty") and self.stream.isatty()
        self.label, self.total, self.done = label, max(int(total), 1), 0
        self._draw()

    def _draw(self) -> None:
        if not self.enabled:
            return
        w = 30
        k = int(w * self.done / self.total)
        self.stream.write(f"\r{self.label:<28} [{'#' * k}{'.' * (w - k)}] {self.done}/{self.total}")
        self.stream.flush()

    def step(self, k: int = 1) -> None:
        self.done = min(self.done + k, self.total)
        self._draw()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\r" + " " * 72 + "\r")
            self.stream.flush()

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


# ---- argument types (errors name the option through argparse) ----------------------------------

def _positive(s: str) -> float:
    v = _finite(s)
    if not v > 0.0:
        raise argparse.ArgumentTypeError(f"must be > 0 (got {s})")
    return v


def _nonnegative(s: str) -> float:
    v = _finite(s)
    if v < 0.0:
        raise argparse.ArgumentTypeError(f"must be >= 0 (got {s})")
    return v


def _finite(s: str) -> float:
    try:
        v = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number (got {s!r})") from None
    if not math.isfinite(v):
        raise argparse.ArgumentTypeError(f"must be finite (got {s})")
    return v


def _count(s: str) -> int:
    try:
        v = int(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer (got {s!r})") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be >= 1 (got {s})")
    return v


def _vehicle_arg(s: str) -> catalog.Vehicle:
    key = s.replace(" ", "").replace("-", "").lower()
    for v in catalog.VEHICLES:
        if v.name.replace(" ", "").replace("-", "").lower() == key:
            return v
    raise argparse.ArgumentTypeError(
        f"unknown vehicle {s!r} (known: {', '.join(v.name for v in catalog.VEHICLES)})")


def _scenario_arg(s: str) -> catalog.Scenario:
    if s not in catalog.SCENARIOS:
        raise argparse.ArgumentTypeError(f"unknown scenario {s!r} (known: {', '.join(catalog.SCENARIOS)})")
    return catalog.SCENARIOS[s]


# ---- output helpers ----------------------------------------------------------------------------

def _dump_json(obj) -> None:
    def default(o):
        if isinstance(o, np.generic):
            return o.item()
        if isinstance(o, np.ndarray):
            return o.tolist()
        raise TypeError(type(o).__name__)

    def clean(o):  # JSON has no NaN/inf: write null
        if isinstance(o, float) and not math.isfinite(o):
            return None
        if isinstance(o, dict):
            return {k: clean(v) for k, v in o.items()}
        if isinstance(o, (list, tuple)):
            return [clean(v) for v in o]
        return o

    json.dump(clean(json.loads(json.dumps(obj, default=default))), sys.stdout, indent=2,
              allow_nan=False)
    print()


def _write_csv(rows: Sequence[dict]) -> None:
    buf = io.StringIO()
    if rows:
        w = csv.DictWriter(buf, fieldnames=list(rows[0].keys()), lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: ("" if v is None else v) for k, v in r.items()})
    sys.stdout.write(buf.getvalue())


def _table(headers: Sequence[str], rows: Sequence[Sequence[str]], indent: str = "  ",
           left: bool = False) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h)
              for i, h in enumerate(headers)]
    line = lambda cells: indent + "  ".join(  # noqa: E731
        c.ljust(w) if i == 0 or left else c.rjust(w) for i, (c, w) in enumerate(zip(cells, widths)))
    out = [line(headers).rstrip(), indent + "  ".join("-" * w for w in widths)]
    out += [line(r).rstrip() for r in rows]
    return "\n".join(out)


def _f(x: Optional[float], spec: str) -> str:
    return "-" if x is None or (isinstance(x, float) and not math.isfinite(x)) else format(x, spec)


def _outdir(path: Optional[str]) -> Optional[str]:
    if path is None:
        return None
    if os.path.exists(path) and not os.path.isdir(path):
        raise ValueError(f"--out: {path!r} exists and is not a directory")
    os.makedirs(path, exist_ok=True)
    return path


# ---- the study's building blocks ---------------------------------------------------------------

def _setup(sc: catalog.Scenario):
    R = R_E + sc.altitude
    n = cwpy.mean_motion(R, MU)
    return R, n


def _initial_state(sc: catalog.Scenario, r0: Optional[float] = None, theta: Optional[float] = None,
                   phi: Optional[float] = None, tc: Optional[float] = None) -> np.ndarray:
    R, n = _setup(sc)
    r = study.sphere_point(sc.r0 if r0 is None else r0, sc.theta_deg if theta is None else theta,
                           sc.phi_deg if phi is None else phi)
    return np.r_[r, cwpy.collision_velocity(r, sc.tc if tc is None else tc, n)]


def _exhaust(sc_ve: float) -> np.ndarray:
    return cwpy.convert_frame(np.full(3, sc_ve / math.sqrt(3.0)), "cw1960", "rsw")


def make_burn(sc: catalog.Scenario, v: catalog.Vehicle, mdot: Optional[float] = None,
              ve: Optional[float] = None, start: float = 0.0,
              duration: Optional[float] = None, tc: Optional[float] = None) -> cwpy.LinearMassBurn:
    """The vehicle's linear-mass burn: the dissertation's (thrust over [0, t_c], equal CW1960
    components of ve) unless overridden; burnout at the dry mass."""
    tc = sc.tc if tc is None else tc
    return cwpy.LinearMassBurn(m0=v.m0, mdot=sc.mdot[v.name] if mdot is None else mdot,
                               ve=_exhaust(sc.ve if ve is None else ve), on="chief", start=start,
                               duration=(tc - start) if duration is None else duration,
                               dry_mass=v.dry_mass)


def encounter_window(tc: float, n: float) -> tuple:
    """Default closest-approach window: a quarter period either side of ``tc`` (from t >= 0)."""
    q = 0.5 * math.pi / n
    return max(0.0, tc - q), tc + q


def geometry(sc: catalog.Scenario) -> dict:
    """Collision geometry of a scenario: initial state, V0, coast extrema, debris elements."""
    R, n = _setup(sc)
    x0 = _initial_state(sc)
    c = study.collision_case(x0[:3], sc.tc, n)
    pos = [cwpy.inertial_from_relative(cwpy.propagate(x0, t, n), R, t, mu=MU)[1][:3]
           for t in (1000.0, 1001.0, 1002.0)]
    el = cwpy.orbital_elements(pos[1], cwpy.gibbs(*pos, mu=MU), mu=MU)
    return {
        "scenario": sc.name, "altitude_km": sc.altitude, "R_km": R, "n_rad_s": n,
        "period_s": 2 * math.pi / n, "r0_km": sc.r0, "theta_deg": sc.theta_deg,
        "phi_deg": sc.phi_deg, "tc_s": sc.tc, "x0_rsw": x0.tolist(), "V0_km_s": c.speed,
        "r_max_km": c.r_max, "t_r_max_s": c.t_r_max, "range_ratio": (c.r_max / R) ** 2,
        "y_max_km": c.y_max, "t_y_max_s": c.t_y_max, "radial_ratio": 2 * c.y_max / R,
        "debris_elements": {k: getattr(el, k) for k in ("a", "e", "i", "raan", "argp", "nu")},
        "debris_elements_printed": PRINTED_FIG19 if sc.name.startswith("leo220") else None,
    }


def scan(altitude: float, r0: float, theta: np.ndarray, phi: np.ndarray, tc: np.ndarray,
         limits: Sequence[float] = (2000.0,), fast: float = 1.0, bin_width: float = 0.05,
         threads: Optional[int] = None, progress: Optional[Progress] = None) -> dict:
    """Strategy II over the grid, in chunks of t_c (for the progress bar): counts per r_max limit,
    fast counts, the V0 histogram and the theta-phi map of max V0 (over the last limit)."""
    R = R_E + altitude
    n = cwpy.mean_motion(R, MU)
    limit = float(limits[-1])
    chunks = np.array_split(tc, min(len(tc), 20))
    counts = {float(l): 0 for l in limits}
    nfast, valid, total = 0, 0, 0
    v0_keep: List[np.ndarray] = []
    vmap = np.full((len(theta), len(phi)), -np.inf)
    for ch in chunks:
        m = study.collision_map(r0, theta, phi, ch, n, R, threads=threads)
        for l in limits:
            counts[float(l)] += m.count(l)
        nfast += m.count_fast(fast, limit)
        ok = m.valid & (m.r_max <= limit)
        valid += int(m.valid.sum())
        total += m.v0.size
        v0_keep.append(m.v0[ok])
        vmap = np.maximum(vmap, np.where(ok, m.v0, -np.inf).max(axis=2))
        if progress is not None:
            progress.step()
    v0 = np.concatenate(v0_keep) if v0_keep else np.zeros(0)
    top = max(bin_width, math.ceil((v0.max() if v0.size else 1.0) / bin_width) * bin_width)
    edges = np.arange(0.0, top + 0.5 * bin_width, bin_width)
    hist, _ = np.histogram(v0, edges)
    vmap[~np.isfinite(vmap)] = np.nan
    return {"altitude_km": altitude, "R_km": R, "n_rad_s": n, "r0_km": r0,
            "grid": [len(theta), len(phi), len(tc)], "cases": total, "non_singular": valid,
            "counts": {f"r_max<={l:g}": c for l, c in counts.items()},
            "fast_threshold_km_s": fast, "fast": nfast, "r_max_limit_km": limit,
            "v0_max_km_s": float(v0.max()) if v0.size else None,
            "hist_edges": edges, "hist_counts": hist, "theta": theta, "phi": phi, "v0_map": vmap}


def maneuver_row(sc: catalog.Scenario, v: catalog.Vehicle, radii, window=None,
                 with_cvode: bool = True, **burn_kw) -> dict:
    """Everything the demo prints for one vehicle."""
    R, n = _setup(sc)
    x0 = _initial_state(sc)
    b = make_burn(sc, v, **burn_kw)
    w = encounter_window(sc.tc, n) if window is None else window
    e = evasion.evaluate(x0, n, [b], sc.tc, R, window=w, radii=radii)
    e_full = evasion.closest_approach(x0, n, 0.0, sc.tc, [b])
    row = {"vehicle": v.name, "dry_mass_kg": v.dry_mass, "M0_kg": v.m0, "mdot_kg_s": b.mdot,
           "thrust_N": b.mdot * float(np.linalg.norm(b.ve)) * 1e3,
           "burn_start_s": b.start, "burn_end_s": b.end, "burns_out": b.burns_out,
           "delta_v_km_s": cwpy.delta_v(float(np.linalg.norm(b.ve)), b.m0, b.end_mass),
           "propellant_used_kg": e.propellant_used, "propellant_left_kg": e.propellant_left,
           "r_tc_km": e.miss_tc, "r_tc_coast_km": e.miss_tc_coast,
           "t_closest_s": e.t_closest, "d_closest_km": e.d_closest,
           "window_s": [e.t0, e.t1], "t_closest_0_tc_s": e_full[0], "d_closest_0_tc_km": e_full[1],
           "margin_km": e.margin, "success": e.success, "r_max_km": e.r_max,
           "range_ratio": e.range_ratio, "y_max_km": e.y_max, "radial_ratio": e.radial_ratio}
    if with_cvode and cwpy.HAS_CVODE:
        ref = cwpy.integrate(x0, [sc.tc], n, burns=[b])[0]
        row["r_tc_cvode_km"] = float(np.linalg.norm(ref[:3]))
    return row


def _curves(sc: catalog.Scenario, names: Sequence[str], t: np.ndarray) -> Dict[str, np.ndarray]:
    R, n = _setup(sc)
    x0 = _initial_state(sc)
    out = {"no thrust (collision)": np.linalg.norm(cwpy.propagate(x0, t, n)[:, :3], axis=1)}
    for name in names:
        b = make_burn(sc, catalog.vehicle(name))
        out[f"{name} (mdot = {b.mdot:g} kg/s)"] = np.linalg.norm(
            cwpy.propagate(x0, t, n, burns=[b])[:, :3], axis=1)
    return out


def _fig19(out: str, sc: catalog.Scenario, vehicle_name: str = "Marte 1M") -> str:
    from cwpy import plotting
    R, n = _setup(sc)
    x0 = _initial_state(sc)
    b = make_burn(sc, catalog.vehicle(vehicle_name))
    t = np.unique(np.r_[np.linspace(0.0, sc.tc, 1201), np.linspace(sc.tc - 20.0, sc.tc, 401)])
    chief = np.array([cwpy.inertial_from_relative(np.zeros(6), R, s, mu=MU)[0][:3] for s in t])
    rel = cwpy.propagate(x0, t, n)
    deb = np.array([cwpy.inertial_from_relative(x, R, s, mu=MU)[1][:3] for x, s in zip(rel, t)])
    # the debris seen from the thrusting vehicle: the vehicle is at debris - relative(with thrust)
    rel_b = cwpy.propagate(x0, t, n, burns=[b])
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


# ---- demo --------------------------------------------------------------------------------------

def _cmd_demo(args: argparse.Namespace) -> int:
    t_start = time.perf_counter()
    sc = catalog.SCENARIOS["leo220"]
    out = _outdir(None if args.no_figures else args.out)
    radii = (args.vehicle_radius, args.debris_radius)
    geo = geometry(sc)
    th, ph, tcs = np.arange(0.0, 360.1, 5.0), np.arange(0.0, 180.1, 5.0), np.arange(1200.0, 3000.1, 5.0)
    with Progress("Strategy II scan (975061)", 20, args.quiet) as p:
        sc_res = scan(sc.altitude, sc.r0, th, ph, tcs, limits=(610.0, 2000.0), fast=1.0,
                      threads=args.threads, progress=p)
    with Progress("maneuvers", len(catalog.VEHICLES), args.quiet) as p:
        rows = []
        for v in catalog.VEHICLES:
            rows.append(maneuver_row(sc, v, radii))
            p.step()
    for r, printed in zip(rows, catalog.PRINTED_TABLE12):
        r["r_tc_printed_km"], r["thrust_printed_N"] = printed
    figures: List[str] = []
    if out is not None:
        figures = _demo_figures(out, sc, sc_res, args.quiet)
    elapsed = time.perf_counter() - t_start
    if args.json:
        _dump_json({"geometry": geo, "scan": _scan_summary(sc_res), "maneuvers": rows,
                    "figures": figures, "elapsed_s": elapsed})
    elif args.csv:
        _write_csv([{k: v for k, v in r.items() if k != "window_s"} for r in rows])
    else:
        _print_demo(geo, sc_res, rows, figures, radii, sc, elapsed)
    return 0


def _scan_summary(s: dict) -> dict:
    return {k: v for k, v in s.items() if k not in ("v0_map", "theta", "phi")}


def _demo_figures(out: str, sc: catalog.Scenario, s: dict, quiet: bool) -> List[str]:
    from cwpy import plotting
    R, n = _setup(sc)
    figs: List[str] = []
    with Progress("figures", 4 + 2 * len(FIGURE_PAIRS), quiet) as p:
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
        figs.append(plotting.theta_phi_map(
            os.path.join(out, "fig13_theta_phi_220km.png"), s["theta"], s["phi"], s["v0_map"],
            title="Fig 13: directions (109) with r_max <= 2000 km, h = 220 km, r0 = 3 km",
            label="max V0 over t_c in [1200, 3000] s (km/s)"))
        p.step()
        figs.append(_fig19(out, sc))
        p.step()
        t = np.linspace(0.0, sc.tc + 300.0, 2968)
        t = np.unique(np.r_[t, sc.tc])
        for fig, names in FIGURE_PAIRS:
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
    print(_table(["", "a (km)", "e", "i (deg)", "node (deg)", "perigee (deg)", "true anom. (deg)"],
                 [["cw"] + [_f(el["a"], ".1f"), _f(el["e"], ".4f"), _f(el["i"], ".2f"),
                            _f(el["raan"], ".2f"), _f(el["argp"], ".2f"), _f(el["nu"], ".2f")],
                  ["printed"] + [f"{pe[k]:g}" for k in ("a", "e", "i", "raan", "argp", "nu")]],
                 indent="    "))
    print()
    c = s["counts"]
    print(f"Strategy II scan, r0 = 3 km: 73 theta x 37 phi x 361 t_c = {s['cases']} cases, "
          f"{s['non_singular']} non-singular")
    print(_table(["condition", "cw", "printed"],
                 [["r_max <= 610 km", str(c["r_max<=610"]), str(PRINTED_COUNTS_220["r_max<=610"])],
                  ["r_max <= 2000 km", str(c["r_max<=2000"]), str(PRINTED_COUNTS_220["r_max<=2000"])],
                  ["  and V0 >= 1 km/s", str(s["fast"]), "1606 (and 1601)"]]))
    print(f"  largest V0 with r_max <= 2000 km: {s['v0_max_km_s']:.3f} km/s")
    print()
    w = rows[0]["window_s"]
    print(f"Maneuvers: each vehicle thrusts over [0, t_c] with M(t) = M0 - mdot t, M0 = 1.2 M_V, "
          f"ve = {sc.ve:g} km/s with equal CW1960 components;")
    print(f"closest approach over the encounter window [{w[0]:.0f}, {w[1]:.0f}] s "
          f"(t_c -+ T/4); hard-body radii {radii[0] * 1e3:g} m + {radii[1] * 1e3:g} m (Fig 34)")
    print(_table(
        ["vehicle", "mdot kg/s", "dv km/s", "prop used kg", "left kg", "r(t_c) km", "t_ca s",
         "d_ca km", "evades", "(r_max/R)^2", "2y_max/R"],
        [[r["vehicle"], f"{r['mdot_kg_s']:g}", f"{r['delta_v_km_s']:.4f}",
          _f(r["propellant_used_kg"], ".2f"), _f(r["propellant_left_kg"], ".2f"),
          f"{r['r_tc_km']:.2f}", f"{r['t_closest_s']:.1f}", f"{r['d_closest_km']:.2f}",
          "yes" if r["success"] else "NO", f"{r['range_ratio']:.4f}", f"{r['radial_ratio']:.2e}"]
         for r in rows]))
    r0 = rows[0]
    print(f"  over [0, t_c] the closest approach is at the start: {r0['d_closest_0_tc_km']:.3f} km "
          f"at t = {r0['t_closest_0_tc_s']:.3f} s (the debris starts 3 km away, closing)")
    print()
    print("Table 12 (220 km): miss distance r(t_c) in km, printed vs recomputed")
    print(_table(["vehicle", "T printed N", "T cw N", "printed", "cw closed form", "CVODE",
                  "printed/cw"],
                 [[r["vehicle"], f"{r['thrust_printed_N']:g}", f"{r['thrust_N']:.2f}",
                   f"{r['r_tc_printed_km']:.2f}", f"{r['r_tc_km']:.2f}",
                   _f(r.get("r_tc_cvode_km"), ".2f"), f"{r['r_tc_printed_km'] / r['r_tc_km']:.3f}"]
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


# ---- map ---------------------------------------------------------------------------------------

def _grid(start: float, stop: float, step: float, name: str) -> np.ndarray:
    if stop < start:
        raise ValueError(f"{name}: the end must be >= the start")
    return np.arange(start, stop + 1e-9 * max(1.0, abs(stop)), step)


def _cmd_map(args: argparse.Namespace) -> int:
    out = _outdir(args.out)
    th = _grid(0.0, 360.0, args.theta_step, "--theta-step")
    ph = _grid(0.0, 180.0, args.phi_step, "--phi-step")
    if args.tc_max < args.tc_min:
        raise ValueError("--tc-max: must be >= --tc-min")
    tcs = _grid(args.tc_min, args.tc_max, args.tc_step, "--tc-step")
    total = th.size * ph.size * tcs.size
    if total > 5e7:
        raise ValueError(f"--tc-step: the grid has {total} cases (limit 5e7); use coarser steps")
    with Progress(f"Strategy II scan ({total})", min(len(tcs), 20), args.quiet) as p:
        s = scan(args.altitude, args.r0, th, ph, tcs, limits=(args.r_max_limit,), fast=args.fast,
                 bin_width=args.bin_width, threads=args.threads, progress=p)
    figs: List[str] = []
    if out is not None:
        from cwpy import plotting
        tag = f"h{args.altitude:g}_r{args.r0:g}"
        note = (f"h = {args.altitude:g} km, r0 = {args.r0:g} km\n"
                f"r_max <= {args.r_max_limit:g} km: {s['counts'][f'r_max<={args.r_max_limit:g}']}\n"
                f"V0 >= {args.fast:g} km/s: {s['fast']}")
        figs.append(plotting.speed_histogram(
            os.path.join(out, f"v0_histogram_{tag}.png"), s["hist_edges"], s["hist_counts"],
            title=f"Initial conditions vs collision speed (r_max <= {args.r_max_limit:g} km)",
            note=note, log=args.log, threshold=args.fast))
        figs.append(plotting.theta_phi_map(
            os.path.join(out, f"theta_phi_{tag}.png"), th, ph, s["v0_map"],
            title=f"Directions (109) with r_max <= {args.r_max_limit:g} km, h = {args.altitude:g} km, "
                  f"r0 = {args.r0:g} km",
            label=f"max V0 over t_c in [{tcs[0]:g}, {tcs[-1]:g}] s (km/s)"))
    if args.json:
        d = _scan_summary(s)
        d["figures"] = figs
        _dump_json(d)
    elif args.csv:
        e, h = s["hist_edges"], s["hist_counts"]
        _write_csv([{"v0_low_km_s": round(float(e[i]), 12), "v0_high_km_s": round(float(e[i + 1]), 12),
                     "count": int(h[i])} for i in range(len(h))])
    else:
        c = s["counts"]
        print(f"Strategy II scan: h = {args.altitude:g} km (R = {s['R_km']:g} km), r0 = {args.r0:g} km, "
              f"grid {th.size} theta x {ph.size} phi x {tcs.size} t_c = {s['cases']} cases "
              f"({s['non_singular']} non-singular)")
        for k, v in c.items():
            print(f"  {k.replace('<=', ' <= ')} km: {v}")
        print(f"  r_max <= {args.r_max_limit:g} km and V0 >= {args.fast:g} km/s: {s['fast']}")
        e, h = s["hist_edges"], s["hist_counts"]
        nz = np.nonzero(h)[0]
        print("  V0 histogram (non-empty bins):")
        rows = [[f"{e[i]:.3f} - {e[i + 1]:.3f}", str(int(h[i]))] for i in nz]
        print(_table(["V0 km/s", "count"], rows, indent="    "))
        for f in figs:
            print(f"  wrote {f}")
    return 0


# ---- evade -------------------------------------------------------------------------------------

def _cmd_evade(args: argparse.Namespace) -> int:
    out = _outdir(args.out)
    sc, v = args.scenario, args.vehicle
    tc = sc.tc if args.tc is None else args.tc
    R, n = _setup(sc)
    x0 = _initial_state(sc, r0=args.r0, theta=args.theta, phi=args.phi, tc=tc)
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
    e = evasion.evaluate(x0, n, [b], tc, R, window=window,
                         radii=(args.vehicle_radius, args.debris_radius))
    t_end = max(tc + 300.0, window[1])
    # zoom of the figures: around t_c and the closest approach, scaled to the crossing time
    v_rel = max(float(np.linalg.norm(x0[3:])), 1e-6)
    mid = 0.5 * (tc + e.t_closest)
    hw = min(150.0, max(1.0, 10.0 * e.d_closest / v_rel, 1.5 * abs(tc - e.t_closest)))
    zoom = (max(0.0, mid - hw), mid + hw)
    t = np.unique(np.r_[np.linspace(0.0, t_end, args.samples), tc, b.start, b.end,
                        np.linspace(zoom[0], zoom[1], 401) if out is not None else []])
    r_coast = np.linalg.norm(cwpy.propagate(x0, t, n)[:, :3], axis=1)
    r_burn = np.linalg.norm(cwpy.propagate(x0, t, n, burns=[b])[:, :3], axis=1)
    figs: List[str] = []
    if out is not None:
        from cwpy import plotting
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
              "delta_v_km_s": cwpy.delta_v(float(np.linalg.norm(b.ve)), b.m0, b.end_mass),
              "x0_rsw": x0.tolist(), "figures": figs})
    if args.json:
        _dump_json(d)
    elif args.csv:
        _write_csv([{"t_s": float(a), "r_coast_km": float(c), "r_thrust_km": float(r)}
                    for a, c, r in zip(t, r_coast, r_burn)])
    else:
        print(f"Evasive maneuver: {v.name} in scenario {sc.name} (h = {sc.altitude:g} km, "
              f"debris collides at t_c = {tc:g} s without thrust); frame RSW")
        rows = [
            ["burn", f"[{b.start:g}, {b.end:g}] s, mdot = {b.mdot:g} kg/s, ve = "
                     f"{np.linalg.norm(b.ve):g} km/s (equal CW1960 components)"
                     + (", burnout" if b.burns_out else "")],
            ["thrust, delta v", f"{d['thrust_N']:.2f} N, {d['delta_v_km_s']:.5f} km/s"],
            ["propellant used / left", f"{_f(e.propellant_used, '.3f')} / "
                                       f"{_f(e.propellant_left, '.3f')} kg (mass {_f(e.mass_end, '.3f')} kg)"],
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
        print(_table(["quantity", "value"], rows, left=True))
        for f in figs:
            print(f"  wrote {f}")
    return 0


# ---- rendezvous (the homework) -----------------------------------------------------------------

def homework_rendezvous(period: float = 6000.0, plane_offset_deg: float = 0.01,
                        r0=(0.0, -1.0, 1.0), mu: float = cwpy.MU_EARTH,
                        position_error: float = 1e-3, velocity_error: float = 1e-5) -> dict:
    """Solve the homework (seed 001): rendezvous at one period, z by coast-then-burn, part D."""
    n = cwpy.mean_motion_from_period(period)
    a = cwpy.semi_major_axis_from_period(period, mu)
    z_max = a * math.tan(math.radians(plane_offset_deg))
    z0 = float(r0[2])
    if z_max <= abs(z0):
        raise ValueError("plane_offset_deg: the plane offset must give z_max = a tan(alpha) > |z0|")
    vz0 = -math.sqrt(z_max ** 2 - z0 ** 2) * n  # z'(0) < 0 (homework eq. (6))
    x0 = np.array([r0[0], r0[1], z0, 0.0, 0.0, vz0])
    dv1, dv2 = cwpy.rendezvous(x0, period, n, radial_impulse=False, out_of_plane=False)
    t_node, dvz = cwpy.null_out_of_plane(z0, vz0, n)
    miss = cwpy.worst_case_miss(period, n, position_error, velocity_error)
    return {
        "period_s": period, "n_rad_s": n, "a_km": a, "vz0_over_n_km": vz0 / n,
        "x0_rsw": x0.tolist(),
        "dv_depart_km_s": dv1.tolist(), "dv_arrive_km_s": dv2.tolist(),
        "t_node_s": t_node, "dvz_km_s": dvz, "worst_case_miss_km": miss.tolist(),
    }


def _print_rendezvous(r: dict) -> None:
    print("Two-impulse rendezvous at one period (homework, seed 001), RSW frame")
    print(f"  period                 {r['period_s']:.1f} s   n = {r['n_rad_s']:.9e} rad/s")
    print(f"  semi-major axis        {r['a_km']:.4f} km")
    print(f"  z'(0)/n                {r['vz0_over_n_km']:.6f} km")
    d1, d2 = r["dv_depart_km_s"], r["dv_arrive_km_s"]
    print(f"  dv at t = 0            ({d1[0]:.4e}, {d1[1]:.4e}, {d1[2]:.4e}) km/s")
    print(f"  dv at t = {r['period_s']:.0f}        ({d2[0]:.4e}, {d2[1]:.4e}, {d2[2]:.4e}) km/s")
    print(f"  z = 0 first at         {r['t_node_s']:.4f} s (the homework's 889.9874 s used a rounded phase)")
    print(f"  dv_z there             {r['dvz_km_s']:.5e} km/s")
    m = r["worst_case_miss_km"]
    print(f"  worst-case miss        ({m[0]:.6f}, {m[1]:.6f}, {m[2]:.6f}) km "
          "for +-1 m, +-1 cm/s per axis")


def _homework_figure(out: str, r: dict) -> str:
    """Homework Fig 1: both satellites' orbits over one period with the Earth (inertial)."""
    from cwpy import plotting
    a, n, T = r["a_km"], r["n_rad_s"], r["period_s"]
    x0 = np.array(r["x0_rsw"])
    t = np.unique(np.r_[np.linspace(0.0, T, 721), np.linspace(0.0, 2.0, 201)])  # dense for the zoom
    rel = cwpy.propagate(x0, t, n)
    s1, s2 = [], []
    for x, s in zip(rel, t):
        c, d = cwpy.inertial_from_relative(x, a, s)
        s1.append(c[:3])
        s2.append(d[:3])
    s1, s2 = np.array(s1), np.array(s2)
    return plotting.inertial_trajectories(
        os.path.join(out, "fig01_homework_orbits.png"),
        {"satellite 1 (chief, circular)": s1, "satellite 2 (plane offset 0.01 deg)": s2},
        earth_radius=cwpy.R_EARTH, points={"t = 0": s1[0]},
        title=f"Homework Fig 1: orbits over one period T = {T:g} s, a = {a:.1f} km\n"
              "(geocentric inertial, Earth to scale)", zoom=(s1[0], 3.0))


def _cmd_rendezvous(args: argparse.Namespace) -> int:
    out = _outdir(args.out)
    r = homework_rendezvous(args.period, args.plane_offset, tuple(args.r0))
    figs = [_homework_figure(out, r)] if out is not None else []
    r["figures"] = figs
    if args.json:
        _dump_json(r)
    elif args.csv:
        _write_csv([{k: (json.dumps(v) if isinstance(v, list) else v) for k, v in r.items()
                     if k != "figures"}])
    else:
        _print_rendezvous(r)
        for f in figs:
            print(f"  wrote {f}")
    return 0


# ---- design (maneuver design beyond the dissertation: cwpy.design) ------------------------------

_DESIGN_DIRECTIONS = ("free", "radial", "along-track", "normal", "best-axis", "equal")
_METRIC_LABEL = {"tc": "miss distance |r(t_c)| (km)",
                 "encounter-plane": "encounter-plane miss at t_c (km)"}


def design_maneuver(sc: catalog.Scenario, v: catalog.Vehicle, required: float, radii,
                    direction: str = "free", mdot_range=None, ve: Optional[float] = None,
                    tc: Optional[float] = None, x0: Optional[np.ndarray] = None,
                    window=None, pareto: int = 12, covariance=None,
                    metric: str = "encounter-plane") -> dict:
    """The minimum-propellant maneuver of ``cwpy design`` and its comparisons: the dissertation's
    always-on burn over [0, t_c] (equal components, and the same burn with the optimal
    direction), the same requirement with a single axis and with equal components, the least
    propellant that reproduces the always-on miss, and the Pareto fronts. With ``covariance``
    (6x6, of ``x0``) the collision probability before/after the designed burn is reported
    (``Design.pc_before``, ``pc_after``)."""
    from cwpy import design as dz
    _, n = _setup(sc)
    tc = sc.tc if tc is None else tc
    x0 = _initial_state(sc, tc=tc) if x0 is None else x0
    ve = sc.ve if ve is None else ve
    mdot0 = sc.mdot[v.name]
    lo, hi = (mdot0, mdot0) if mdot_range is None else mdot_range
    w = encounter_window(tc, n) if window is None else window
    common = dict(window=w, metric=metric)
    best = dz.min_propellant_burn(x0, n, tc, v.m0, v.dry_mass, ve, (lo, hi), required, radii=radii,
                                  direction=direction, covariance=covariance, **common)

    def reachable(miss, name, rad=(0.0, 0.0)):
        """The design, or None when the requirement is unreachable in that mode."""
        try:
            return dz.min_propellant_burn(x0, n, tc, v.m0, v.dry_mass, ve, (lo, hi), miss,
                                          radii=rad, direction=name, **common)
        except ValueError as exc:
            if "unreachable" not in str(exc):
                raise
            return None

    need = required + sum(radii)
    # the dissertation's maneuver: thrust on over [0, t_c] (burnout ends it earlier)
    d_on = min(tc, (v.m0 - v.dry_mass) / mdot0)
    always_eq = dz.evaluate_burn(x0, n, tc, v.m0, v.dry_mass, ve, 0.0, d_on, mdot0, "equal", **common)
    always_free = dz.evaluate_burn(x0, n, tc, v.m0, v.dry_mass, ve, 0.0, d_on, mdot0, "free", **common)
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
    if cwpy.HAS_CVODE and best.burn() is not None:
        ref = cwpy.integrate(x0, [tc], n, burns=[best.burn()])[0]
        out["miss_tc_cvode_km"] = float(np.linalg.norm(ref[:3]))
    if pareto > 0:
        top = max(always_free.miss_metric, need)
        misses = np.geomspace(max(min(need, top) / 50.0, 1e-4), top, pareto)
        fronts = {}
        for name in ("free", "best-axis", "equal"):
            fronts[name] = dz.pareto_front(x0, n, tc, v.m0, v.dry_mass, ve, (lo, hi), misses,
                                           direction=name, **common)
        out["pareto"] = {"miss_km": misses, **{f"propellant_{k}_kg": p for k, p in fronts.items()}}
    return out


def _design_figures(out: str, r: dict, sc: catalog.Scenario, v: catalog.Vehicle) -> List[str]:
    from cwpy import plotting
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
            required=r["required_with_radii_km"], ylabel=_METRIC_LABEL[r["metric"]],
            title=f"{v.name}, {sc.name}: least propellant for a miss at t_c = {r['tc_s']:g} s\n"
                  f"(burn then coast, mdot in [{r['mdot_range_kg_s'][0]:g}, "
                  f"{r['mdot_range_kg_s'][1]:g}] kg/s, ve = {r['ve_km_s']:g} km/s)"))
    x0, n, tc = np.array(r["x0_rsw"]), r["n_rad_s"], r["tc_s"]
    t = np.unique(np.r_[np.linspace(0.0, tc + 300.0, 2001), tc])
    curves = {"no thrust (collision)": np.linalg.norm(cwpy.propagate(x0, t, n)[:, :3], axis=1)}
    for label, dd in ((f"designed: {d['propellant']:.3g} kg over [{d['start']:g}, {d['end']:.4g}] s", d),
                      (f"always on, equal comp.: {on['propellant']:.3g} kg", on)):
        burns = [] if dd["duration"] <= 0.0 else [cwpy.LinearMassBurn(
            m0=dd["m0"], mdot=dd["mdot"], ve=dd["ve"], on=dd["on"], start=dd["start"],
            duration=dd["duration"], dry_mass=dd["dry_mass"])]
        curves[label] = np.linalg.norm(cwpy.propagate(x0, t, n, burns=burns)[:, :3], axis=1)
    figs.append(plotting.relative_distance(
        os.path.join(out, f"design_{sc.name}_{slug}_distance.png"), t, curves, tc=tc, log=True,
        reference="no thrust (collision)",
        title=f"{v.name}, {sc.name}: designed burn vs the dissertation's always-on burn"))
    return figs


def _cmd_design(args: argparse.Namespace) -> int:
    out = _outdir(args.out)
    sc, v = args.scenario, args.vehicle
    tc = sc.tc if args.tc is None else args.tc
    _, n = _setup(sc)
    x0 = _initial_state(sc, r0=args.r0, theta=args.theta, phi=args.phi, tc=tc)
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
        _dump_json(r)
    elif args.csv:
        if "pareto" not in r:
            raise ValueError("--csv: writes the Pareto front; needs --pareto >= 1")
        p = r["pareto"]
        _write_csv([{"miss_km": float(m), "propellant_free_kg": float(a),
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
    print(f"  required miss at t_c {r['required_miss_km']:g} km + hard-body radii "
          f"{r['radii_km'][0] * 1e3:g} m + {r['radii_km'][1] * 1e3:g} m = "
          f"{r['required_with_radii_km']:.6g} km; mdot in [{r['mdot_range_kg_s'][0]:g}, "
          f"{r['mdot_range_kg_s'][1]:g}] kg/s, ve = {r['ve_km_s']:g} km/s, direction {r['direction']}")
    print(f"  miss constrained: {_METRIC_LABEL[r['metric']]}"
          + ("; orthogonal to the coast relative velocity at t_c" if r["metric"] != "tc" else ""))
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
        ["d miss / d(start, dur, mdot)", f"{d['dmiss_dstart']:.4g} km/s, {d['dmiss_dduration']:.4g} "
                                         f"km/s, {d['dmiss_dmdot']:.4g} km/(kg/s)"],
    ]
    print(_table(["designed burn", "value"], rows, left=True))
    print()
    cmp_rows = [["always on [0, t_c], equal comp. (dissertation)", _f(on["propellant"], ".4g"),
                 _f(on["miss_tc"], ".5g"), _f(on["miss_metric"], ".5g"), _f(on["d_closest"], ".5g")],
                ["always on [0, t_c], optimal direction", _f(of["propellant"], ".4g"),
                 _f(of["miss_tc"], ".5g"), _f(of["miss_metric"], ".5g"), _f(of["d_closest"], ".5g")]]
    for key, label in (("design_best_axis", "required miss, best single axis"),
                       ("design_equal", "required miss, equal components"),
                       ("same_miss_as_always_on", "always-on miss, designed (burn then coast)"),
                       ("same_miss_as_always_on_equal", "always-on miss, designed, equal comp.")):
        x = r[key]
        cmp_rows.append([label, "unreachable" if x is None else _f(x["propellant"], ".4g")]
                        + ["-" if x is None else _f(x[k], ".5g")
                           for k in ("miss_tc", "miss_metric", "d_closest")])
    print(_table(["comparison", "propellant kg", "|r(t_c)| km", "constrained km", "closest km"],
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
        print(_table(["miss km", "free kg", "best axis kg", "equal comp. kg"],
                     [[f"{m:.4g}", _f(float(a), ".4g"), _f(float(b), ".4g"), _f(float(c), ".4g")]
                      for m, a, b, c in zip(p["miss_km"], p["propellant_free_kg"],
                                            p["propellant_best-axis_kg"], p["propellant_equal_kg"])]))
    for f in r["figures"]:
        print(f"  wrote {f}")


# ---- parser ------------------------------------------------------------------------------------

def _common(s: argparse.ArgumentParser, out_default: Optional[str], out_help: str) -> None:
    g = s.add_mutually_exclusive_group()
    g.add_argument("--json", action="store_true", help="print JSON instead of tables")
    g.add_argument("--csv", action="store_true", help="print CSV instead of tables")
    s.add_argument("--out", metavar="DIR", default=out_default, help=out_help)
    s.add_argument("--quiet", "-q", action="store_true", help="no progress bar")


def _encounter_args(s: argparse.ArgumentParser, window_help: str) -> None:
    """The collision geometry overrides shared by `evade` and `design`."""
    s.add_argument("--tc", type=_positive, default=None, metavar="S",
                   help="collision time, s (default: the scenario's)")
    s.add_argument("--r0", type=_nonnegative, default=None, metavar="KM", help="override r0")
    s.add_argument("--theta", type=_finite, default=None, metavar="DEG", help="override theta")
    s.add_argument("--phi", type=_finite, default=None, metavar="DEG", help="override phi")
    s.add_argument("--window", type=_finite, nargs=2, default=None, metavar=("T0", "T1"),
                   help=f"{window_help} (default t_c -+ a quarter period)")


def _radii(s: argparse.ArgumentParser) -> None:
    s.add_argument("--vehicle-radius", type=_nonnegative, default=0.005, metavar="KM",
                   help="hard-body radius of the vehicle, km (default 0.005 = 5 m; Fig 34)")
    s.add_argument("--debris-radius", type=_nonnegative, default=0.0005, metavar="KM",
                   help="hard-body radius of the debris, km (default 0.0005 = 0.5 m)")


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="cwpy", description=__doc__.split("\n")[0],
                                epilog="Run 'cwpy COMMAND --help' for a command's options; "
                                       "without a command, 'cwpy' runs 'demo'.")
    p.add_argument("--version", action="version", version=f"cwpy {cwpy.__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND")

    s = sub.add_parser("demo", help="the main job: the 220-km study over the vehicle catalog",
                       description="The main job: collision geometry of the 220-km scenario "
                                   "(Fig 19, Gibbs), the Strategy II scan (Figs 9, 13), the ten "
                                   "vehicles' maneuvers (Figs 20-24) and Table 12 recomputed "
                                   "beside the printed one.")
    _common(s, "cwpy-demo", "write the figures (PNG) to DIR (default ./cwpy-demo)")
    s.add_argument("--no-figures", action="store_true", help="do not write figures")
    s.add_argument("--threads", type=_count, default=None, help="scan threads (default: all cores)")
    _radii(s)
    s.set_defaults(func=_cmd_demo)

    s = sub.add_parser("map", help="a Strategy II scan: counts, V0 histogram, theta-phi map",
                       description="Strategy II (dissertation sec. 6.1): debris on the sphere "
                                   "(109) of radius r0, every (theta, phi, t_c) of the grid, "
                                   "collision velocity and r_max over [0, t_c].")
    _common(s, None, "write the histogram and the theta-phi map (PNG) to DIR")
    s.add_argument("--altitude", type=_positive, default=220.0, metavar="KM",
                   help="altitude of the vehicle's circular orbit over R_E = 6378 km (default 220)")
    s.add_argument("--r0", type=_nonnegative, default=3.0, metavar="KM",
                   help="initial distance of the debris, km (default 3)")
    s.add_argument("--theta-step", type=_positive, default=5.0, metavar="DEG", help="default 5")
    s.add_argument("--phi-step", type=_positive, default=5.0, metavar="DEG", help="default 5")
    s.add_argument("--tc-min", type=_positive, default=1200.0, metavar="S", help="default 1200")
    s.add_argument("--tc-max", type=_positive, default=3000.0, metavar="S", help="default 3000")
    s.add_argument("--tc-step", type=_positive, default=5.0, metavar="S", help="default 5")
    s.add_argument("--r-max-limit", type=_positive, default=2000.0, metavar="KM",
                   help="keep cases with r_max <= this, km (default 2000)")
    s.add_argument("--fast", type=_nonnegative, default=1.0, metavar="KM_S",
                   help="count cases with V0 >= this, km/s (default 1)")
    s.add_argument("--bin-width", type=_positive, default=0.05, metavar="KM_S",
                   help="histogram bin width, km/s (default 0.05)")
    s.add_argument("--log", action="store_true", help="logarithmic histogram counts")
    s.add_argument("--threads", type=_count, default=None, help="scan threads (default: all cores)")
    s.set_defaults(func=_cmd_map)

    s = sub.add_parser("evade", help="one maneuver: r(t) with and without thrust (Figs 20-24)",
                       description="One evasive maneuver from a catalog scenario: the debris "
                                   "would hit the vehicle at t_c; the vehicle burns and the "
                                   "closest approach, propellant and linearization checks are "
                                   "reported.")
    _common(s, None, "write r(t) figures (linear and log, PNG) to DIR")
    s.add_argument("--scenario", type=_scenario_arg, default=catalog.SCENARIOS["leo220"],
                   metavar="NAME", help=f"one of {', '.join(catalog.SCENARIOS)} (default leo220)")
    s.add_argument("--vehicle", type=_vehicle_arg, default=catalog.vehicle("Marte 1M"),
                   metavar="NAME", help="catalog vehicle (default 'Marte 1M'; case and spaces "
                                        "ignored: marte1m, soho, cbers2b, ...)")
    s.add_argument("--mdot", type=_positive, default=None, metavar="KG_S",
                   help="mass flow, kg/s (default: the scenario's value for the vehicle)")
    s.add_argument("--ve", type=_positive, default=None, metavar="KM_S",
                   help="exhaust speed, km/s (default: the scenario's)")
    s.add_argument("--start", type=_nonnegative, default=0.0, metavar="S", help="burn start, s")
    s.add_argument("--duration", type=_nonnegative, default=None, metavar="S",
                   help="burn length, s (default: until t_c; burnout at the dry mass ends it earlier)")
    _encounter_args(s, "closest-approach window, s")
    s.add_argument("--samples", type=_count, default=2001, help="r(t) samples for CSV/figures")
    _radii(s)
    s.set_defaults(func=_cmd_evade)

    s = sub.add_parser("design", help="minimum-propellant evasive burn (burn, then coast)",
                       description="Design the least-propellant burn (start, duration, mass flow, "
                                   "direction) that makes the miss at t_c reach a required "
                                   "distance plus the hard-body radii; compare with the "
                                   "dissertation's always-on burn over [0, t_c] and its equal "
                                   "components, and draw the Pareto front of propellant against "
                                   "miss (cwpy.design, docs/maneuver-design.md).")
    _common(s, None, "write the Pareto front and the distance r(t) (PNG) to DIR")
    s.add_argument("--scenario", type=_scenario_arg, default=catalog.SCENARIOS["leo220"],
                   metavar="NAME", help=f"one of {', '.join(catalog.SCENARIOS)} (default leo220)")
    s.add_argument("--vehicle", type=_vehicle_arg, default=catalog.vehicle("Marte 1M"),
                   metavar="NAME", help="catalog vehicle (default 'Marte 1M')")
    s.add_argument("--miss", type=_nonnegative, default=1.0, metavar="KM",
                   help="required miss distance at t_c without the radii, km (default 1)")
    s.add_argument("--direction", choices=_DESIGN_DIRECTIONS, default="free",
                   help="thrust direction: free (default), a single axis with the better sign, "
                        "the best axis, or the dissertation's equal components")
    s.add_argument("--mdot-min", type=_positive, default=None, metavar="KG_S",
                   help="smallest mass flow, kg/s (default: the scenario's value for the vehicle)")
    s.add_argument("--mdot-max", type=_positive, default=None, metavar="KG_S",
                   help="largest mass flow, kg/s (default: max(--mdot-min, the scenario's value))")
    s.add_argument("--ve", type=_positive, default=None, metavar="KM_S",
                   help="exhaust speed, km/s (default: the scenario's)")
    _encounter_args(s, "closest-approach window reported, s")
    s.add_argument("--metric", choices=("encounter-plane", "tc"), default="encounter-plane",
                   help="the miss that must reach the requirement: encounter-plane (default: "
                        "|r(t_c)| without its part along the relative velocity, the closest "
                        "approach of a fast encounter) or tc (|r(t_c)|, the dissertation's)")
    s.add_argument("--pareto", type=int, default=12, metavar="N",
                   help="points on the Pareto fronts (0: none; default 12)")
    s.add_argument("--sigma", type=_positive, nargs=2, default=(0.05, 1e-5),
                   metavar=("KM", "KM_S"),
                   help="1-sigma uncertainty of the relative state at t = 0 per axis (position, "
                        "velocity), uncorrelated, for the collision probability before/after "
                        "(an assumption; default 0.05 km, 1e-5 km/s)")
    _radii(s)
    s.set_defaults(func=_cmd_design)

    s = sub.add_parser("rendezvous", help="the homework's two-impulse rendezvous",
                       description="The homework (seed 001): rendezvous at one period, z by "
                                   "coast-then-burn, the worst-case miss.")
    _common(s, None, "write the homework's Fig 1 (orbits with the Earth, PNG) to DIR")
    s.add_argument("--period", type=_positive, default=6000.0, help="orbital period, s")
    s.add_argument("--plane-offset", type=_positive, default=0.01, help="plane offset, deg")
    s.add_argument("--r0", type=_finite, nargs=3, default=[0.0, -1.0, 1.0],
                   metavar=("X", "Y", "Z"), help="initial relative position (RSW), km")
    s.set_defaults(func=_cmd_rendezvous)
    return p


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point of the ``cwpy`` console script; returns the exit status (2: bad arguments)."""
    parser = _parser()
    argv = list(sys.argv[1:] if argv is None else argv)
    if not argv or argv[0].startswith("-") and argv[0] not in ("-h", "--help", "--version"):
        argv = ["demo"] + argv
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:
        return int(exc.code or 0)
    try:
        return args.func(args)
    except ValueError as exc:
        print(f"cwpy: error: {exc}", file=sys.stderr)
        return 2
    except OSError as exc:
        print(f"cwpy: error: {exc}", file=sys.stderr)
        return 1
