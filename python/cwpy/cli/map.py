"""`cwpy map`: a Strategy II scan (dissertation sec. 6.1): counts, the V0 histogram and the
theta-phi map."""

from __future__ import annotations

import argparse
import math
import os
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence

import numpy as np

from ..collision import collision_map
from ..limits import check_output
from ..orbit import mean_motion
from ..scenarios import MU, R_E, STRATEGY_I, STRATEGY_II
from .output import Progress, dump_json, outdir, table, write_csv
from ..typing import FloatArray
from .parser import count, initial_distance, nonnegative, output_args, positive

__all__ = ["scan", "fixed_tc_map", "run", "add_parser"]


def _grid(start: float, stop: float, step: float, name: str,
          include_end: bool = True) -> FloatArray:
    if stop < start:
        raise ValueError(f"{name}: the end must be >= the start")
    slack = 1e-9 * max(1.0, abs(stop))
    # the size first, so that a tiny step is refused before numpy allocates it (cwpy.limits)
    check_output(name, (stop - start) / step + 1.0, 8.0)
    return np.arange(start, stop + slack if include_end else stop - slack, step)


def fixed_tc_map(altitude: float, r0: float, theta: np.ndarray, phi: np.ndarray, tc: float,
                 r_max_limit: float, threads: Optional[int] = None) -> np.ndarray:
    """Collision speed over the theta-phi grid at one collision time, as the dissertation's
    captions define its colour maps (Figs 13-16: "r_max <= 2000 km ... t_c = 2667 s").

    Parameters
    ----------
    altitude, r0 : float
        Chief altitude over R_E = 6378 km and sphere radius (109), km.
    theta, phi : ndarray
        Angles of (109), degrees.
    tc : float
        Collision time, s.
    r_max_limit : float
        Directions whose r_max over [0, tc] exceeds this (km) are left out.
    threads : int, optional

    Returns
    -------
    ndarray, shape (len(theta), len(phi))
        V0 (km/s); NaN where r_max exceeds the limit or the case is singular.
    """
    R = R_E + altitude
    m = collision_map(r0, theta, phi, [tc], mean_motion(R, MU), R, threads=threads)
    return np.where(m.valid & (m.r_max <= r_max_limit), m.v0, np.nan)[:, :, 0]


def _strategy_grid(args: argparse.Namespace):
    """The scan grid and r_max limit of ``--strategy``, each overridden by an explicit option."""
    st = STRATEGY_I if args.strategy == "I" else STRATEGY_II
    R = R_E + args.altitude
    th = _grid(0.0, 360.0, st.angle_step if args.theta_step is None else args.theta_step,
               "--theta-step", st.include_ends)
    ph = _grid(0.0, 180.0, st.angle_step if args.phi_step is None else args.phi_step,
               "--phi-step", st.include_ends)
    tc_min = st.tc_min if args.tc_min is None else args.tc_min
    tc_step = st.tc_step if args.tc_step is None else args.tc_step
    if args.tc_max is not None:
        tc_max, tc_end = args.tc_max, True
    elif st.tc_max is not None:
        tc_max, tc_end = st.tc_max, True
    else:  # Strategy I: up to the orbital period, not beyond
        tc_max, tc_end = 2.0 * math.pi / mean_motion(R, MU), False
    if tc_max < tc_min:
        raise ValueError("--tc-max: must be >= --tc-min")
    tcs = _grid(tc_min, tc_max, tc_step, "--tc-step", tc_end)
    limit = args.r_max_limit if args.r_max_limit is not None else (
        st.r_max_limit if st.r_max_limit is not None else R)
    return st, th, ph, tcs, limit


def scan(altitude: float, r0: float, theta: FloatArray, phi: FloatArray, tc: FloatArray,
         limits: Sequence[float] = (2000.0,), fast: float = 1.0, bin_width: float = 0.05,
         threads: Optional[int] = None,
         progress: Optional[Callable[[], None]] = None) -> Dict[str, Any]:
    """Strategy II over the grid, in chunks of t_c: counts per r_max limit, fast counts, the V0
    histogram and the theta-phi map of max V0 (over the last limit).

    ``progress`` (no arguments) is called after each of the (at most 20) chunks.
    """
    R = R_E + altitude
    n = mean_motion(R, MU)
    limit = float(limits[-1])
    chunks = np.array_split(tc, min(len(tc), 20))
    counts = {float(l): 0 for l in limits}
    nfast, valid, total = 0, 0, 0
    v0_keep: List[np.ndarray] = []
    vmap = np.full((len(theta), len(phi)), -np.inf)
    for ch in chunks:
        m = collision_map(r0, theta, phi, ch, n, a=R, threads=threads)
        for l in limits:
            counts[float(l)] += m.count(l)
        nfast += m.count_fast(fast, limit)
        ok = m.valid & (m.r_max <= limit)
        valid += int(m.valid.sum())
        total += m.v0.size
        v0_keep.append(m.v0[ok])
        vmap = np.maximum(vmap, np.where(ok, m.v0, -np.inf).max(axis=2))
        if progress is not None:
            progress()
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


def scan_summary(s: Mapping[str, Any]) -> Dict[str, Any]:
    return {k: v for k, v in s.items() if k not in ("v0_map", "theta", "phi")}


def run(args: argparse.Namespace) -> int:
    """`cwpy map`: print (or write) the scan; returns the exit status."""
    out = outdir(args.out)
    st, th, ph, tcs, limit = _strategy_grid(args)
    args.r_max_limit = limit
    total = th.size * ph.size * tcs.size
    if total > 5e7:
        raise ValueError(f"--tc-step: the grid has {total} cases (limit 5e7); use coarser steps")
    with Progress(f"Strategy {st.name} scan ({total})", min(len(tcs), 20), args.quiet) as p:
        s = scan(args.altitude, args.r0, th, ph, tcs, limits=(args.r_max_limit,), fast=args.fast,
                 bin_width=args.bin_width, threads=args.threads, progress=p.step)
    # JSON keys carry units or are labels (cli.output): the strategy is the scan's "scenario",
    # the map's t_c is null for the maximum over the t_c grid
    s["scenario"] = f"strategy-{st.name}"
    s["theta_phi_map_tc_s"] = args.tc_fixed
    if args.tc_fixed is not None:
        s["v0_map"] = fixed_tc_map(args.altitude, args.r0, th, ph, args.tc_fixed, args.r_max_limit,
                                   threads=args.threads)
        kind = f"V0 at t_c = {args.tc_fixed:g} s"
    else:
        kind = f"max V0 over t_c in [{tcs[0]:g}, {tcs[-1]:g}] s"
    figs: List[str] = []
    if out is not None:
        from .. import plotting
        tag = f"h{args.altitude:g}_r{args.r0:g}"
        note = (f"h = {args.altitude:g} km, r0 = {args.r0:g} km\n"
                f"r_max <= {args.r_max_limit:g} km: {s['counts'][f'r_max<={args.r_max_limit:g}']}\n"
                f"V0 >= {args.fast:g} km/s: {s['fast']}")
        figs.append(plotting.speed_histogram(
            os.path.join(out, f"v0_histogram_{tag}.png"), s["hist_edges"], s["hist_counts"],
            title=f"Strategy {st.name}: initial conditions vs collision speed "
                  f"(r_max <= {args.r_max_limit:g} km)",
            note=note, log=args.log, threshold=args.fast))
        which = (f"tc{args.tc_fixed:g}" if args.tc_fixed is not None else "max_over_tc")
        figs.append(plotting.theta_phi_map(
            os.path.join(out, f"theta_phi_{tag}_{which}.png"), th, ph, s["v0_map"],
            title=f"Strategy {st.name}: {kind}, directions (109) with r_max <= "
                  f"{args.r_max_limit:g} km, h = {args.altitude:g} km, r0 = {args.r0:g} km",
            label=f"{kind} (km/s)"))
    if args.json:
        d = scan_summary(s)
        d["figures"] = figs
        dump_json(d)
    elif args.csv:
        e, h = s["hist_edges"], s["hist_counts"]
        write_csv([{"v0_low_km_s": round(float(e[i]), 12), "v0_high_km_s": round(float(e[i + 1]), 12),
                     "count": int(h[i])} for i in range(len(h))])
    else:
        c = s["counts"]
        print(f"Strategy {st.name} scan: h = {args.altitude:g} km (R = {s['R_km']:g} km), r0 = {args.r0:g} km, "
              f"grid {th.size} theta x {ph.size} phi x {tcs.size} t_c = {s['cases']} cases "
              f"({s['non_singular']} non-singular)")
        for k, v in c.items():
            print(f"  {k.replace('<=', ' <= ')} km: {v}")
        print(f"  r_max <= {args.r_max_limit:g} km and V0 >= {args.fast:g} km/s: {s['fast']}")
        e, h = s["hist_edges"], s["hist_counts"]
        nz = np.nonzero(h)[0]
        print("  V0 histogram (non-empty bins):")
        rows = [[f"{e[i]:.3f} - {e[i + 1]:.3f}", str(int(h[i]))] for i in nz]
        print(table(["V0 km/s", "count"], rows, indent="    "))
        print(f"  theta-phi map: {kind}")
        for f in figs:
            print(f"  wrote {f}")
    return 0


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Register `map` and its options."""
    s = sub.add_parser("map", help="a Strategy I/II scan: counts, V0 histogram, theta-phi map",
                       description="Strategy II (dissertation sec. 6.1) or I (sec. 4.3, Jesus et "
                                   "al. 2012): debris on the sphere (109) of radius r0, every "
                                   "(theta, phi, t_c) of the grid, collision velocity and r_max "
                                   "over [0, t_c]. The theta-phi map shows the largest V0 over "
                                   "the t_c grid, or with --tc-fixed the V0 at one t_c (the "
                                   "dissertation's Figs 13-16).")
    s.add_argument("--strategy", choices=("I", "II"), default="II",
                   help="grid and r_max rule: II (default; both angle ends, t_c 1200..3000 s "
                        "step 5, r_max <= 2000 km) or I (ends excluded, t_c from 1 s step 1 up to "
                        "the orbital period, r_max < R); the options below override it")
    s.add_argument("--tc-fixed", type=positive, default=None, metavar="S",
                   help="draw the theta-phi map at this collision time (the captions' maps, e.g. "
                        "2667 at 220 km, 2980 at 700 km) instead of the max over the t_c grid")
    output_args(s, None, "write the histogram and the theta-phi map (PNG) to DIR")
    s.add_argument("--altitude", type=positive, default=220.0, metavar="KM",
                   help="altitude of the vehicle's circular orbit over R_E = 6378 km (default 220)")
    s.add_argument("--r0", type=initial_distance, default=3.0, metavar="KM",
                   help="initial distance of the debris, km (default 3)")
    s.add_argument("--theta-step", type=positive, default=None, metavar="DEG", help="default 5")
    s.add_argument("--phi-step", type=positive, default=None, metavar="DEG", help="default 5")
    s.add_argument("--tc-min", type=positive, default=None, metavar="S",
                   help="default 1200 (Strategy I: 1)")
    s.add_argument("--tc-max", type=positive, default=None, metavar="S",
                   help="default 3000 (Strategy I: below the orbital period)")
    s.add_argument("--tc-step", type=positive, default=None, metavar="S",
                   help="default 5 (Strategy I: 1)")
    s.add_argument("--r-max-limit", type=positive, default=None, metavar="KM",
                   help="keep cases with r_max <= this, km (default 2000; Strategy I: R)")
    s.add_argument("--fast", type=nonnegative, default=1.0, metavar="KM_S",
                   help="count cases with V0 >= this, km/s (default 1)")
    s.add_argument("--bin-width", type=positive, default=0.05, metavar="KM_S",
                   help="histogram bin width, km/s (default 0.05)")
    counts = s.add_mutually_exclusive_group()
    counts.add_argument("--log", dest="log", action="store_true", default=True,
                        help="logarithmic histogram counts (the default)")
    counts.add_argument("--linear", dest="log", action="store_false",
                        help="linear histogram counts")
    s.add_argument("--threads", type=count, default=None, help="scan threads (default: all cores)")
    s.set_defaults(func=run)
