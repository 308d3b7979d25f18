"""`cwpy map`: a Strategy II scan (dissertation sec. 6.1): counts, the V0 histogram and the
theta-phi map."""

from __future__ import annotations

import argparse
import math
import os
from typing import Callable, List, Optional, Sequence

import numpy as np

from ..collision import collision_map
from ..orbit import mean_motion
from ..scenarios import MU, R_E
from .output import Progress, dump_json, outdir, table, write_csv
from .parser import count, initial_distance, nonnegative, output_args, positive

__all__ = ["scan", "run", "add_parser"]


def _grid(start: float, stop: float, step: float, name: str) -> np.ndarray:
    if stop < start:
        raise ValueError(f"{name}: the end must be >= the start")
    return np.arange(start, stop + 1e-9 * max(1.0, abs(stop)), step)


def scan(altitude: float, r0: float, theta: np.ndarray, phi: np.ndarray, tc: np.ndarray,
         limits: Sequence[float] = (2000.0,), fast: float = 1.0, bin_width: float = 0.05,
         threads: Optional[int] = None, progress: Optional[Callable[[], None]] = None) -> dict:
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


def scan_summary(s: dict) -> dict:
    return {k: v for k, v in s.items() if k not in ("v0_map", "theta", "phi")}


def run(args: argparse.Namespace) -> int:
    """`cwpy map`: print (or write) the scan; returns the exit status."""
    out = outdir(args.out)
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
                 bin_width=args.bin_width, threads=args.threads, progress=p.step)
    figs: List[str] = []
    if out is not None:
        from .. import plotting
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
        d = scan_summary(s)
        d["figures"] = figs
        dump_json(d)
    elif args.csv:
        e, h = s["hist_edges"], s["hist_counts"]
        write_csv([{"v0_low_km_s": round(float(e[i]), 12), "v0_high_km_s": round(float(e[i + 1]), 12),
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
        print(table(["V0 km/s", "count"], rows, indent="    "))
        for f in figs:
            print(f"  wrote {f}")
    return 0


def add_parser(sub) -> None:
    """Register `map` and its options."""
    s = sub.add_parser("map", help="a Strategy II scan: counts, V0 histogram, theta-phi map",
                       description="Strategy II (dissertation sec. 6.1): debris on the sphere "
                                   "(109) of radius r0, every (theta, phi, t_c) of the grid, "
                                   "collision velocity and r_max over [0, t_c].")
    output_args(s, None, "write the histogram and the theta-phi map (PNG) to DIR")
    s.add_argument("--altitude", type=positive, default=220.0, metavar="KM",
                   help="altitude of the vehicle's circular orbit over R_E = 6378 km (default 220)")
    s.add_argument("--r0", type=initial_distance, default=3.0, metavar="KM",
                   help="initial distance of the debris, km (default 3)")
    s.add_argument("--theta-step", type=positive, default=5.0, metavar="DEG", help="default 5")
    s.add_argument("--phi-step", type=positive, default=5.0, metavar="DEG", help="default 5")
    s.add_argument("--tc-min", type=positive, default=1200.0, metavar="S", help="default 1200")
    s.add_argument("--tc-max", type=positive, default=3000.0, metavar="S", help="default 3000")
    s.add_argument("--tc-step", type=positive, default=5.0, metavar="S", help="default 5")
    s.add_argument("--r-max-limit", type=positive, default=2000.0, metavar="KM",
                   help="keep cases with r_max <= this, km (default 2000)")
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
