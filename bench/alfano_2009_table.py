#!/usr/bin/env python3
"""Alfano (2009) test cases 1-12: our 2D (Foster) Pc and its validity flag, our 3D Pc (Hall 3D-Nc
in CW), our Monte Carlo (CW about object 1, and Yamanaka-Ankersen about object 1's ellipse) with
its 99.9 % interval, the two-body truth of a subsample, and the published values (NASA CARA
Analysis Tools; tests/data/alfano_2009_cases.txt). Prints the markdown table of
docs/monte-carlo.md.

  PYTHONPATH=build/dev/python python bench/alfano_2009_table.py [--samples 2e6] [--truth 2000]
      [--cases 1,2,...]

Each case uses the encounter segment of Alfano's paper, +- A09_FinalTime_s from TCA (the bounds
CARA's 3D-Nc uses too). Run time: ~1 s per 1e6 coast samples on one core; the eccentric model is
~10x slower; the truth ~5 ms per sample (2 cores).
"""

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "python"))

import cwpy  # noqa: E402
import alfano_2009  # noqa: E402


def fmt(x: float) -> str:
    return f"{x:.5g}"


def interval(res) -> str:
    lo, hi = res.interval
    return f"{fmt(res.pc)} [{fmt(lo)}, {fmt(hi)}]"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=float, default=2e6)
    ap.add_argument("--truth", type=int, default=2000)
    ap.add_argument("--cases", default="1,2,3,4,5,6,7,8,9,10,11,12")
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    samples = int(args.samples)
    cases = alfano_2009.load()
    print(f"samples {samples:.3g}, truth subsample {args.truth}, seed {args.seed}", file=sys.stderr)
    print("| case | 2D (ours) | 2D valid | 3D (ours, CW) | MC CW (99.9 %) | MC YA (99.9 %) | "
          "truth subsample: Pc, flips CW / YA | CARA MC | CARA 3D-Nc | Alfano MC |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for k in (int(c) for c in args.cases.split(",")):
        c = cases[k]
        conj = c.conjunction
        t = time.perf_counter()
        try:
            two_d = cwpy.conjunction_pc(conj)
            d2, valid = fmt(two_d.pc), ("yes" if two_d.valid else "**no**")
        except ValueError as exc:
            d2, valid = "n/a", f"n/a ({str(exc).split(':')[0]})"
        d3 = fmt(cwpy.conjunction_pc_3d(conj, window=c.window).pc)
        try:
            cw_res = cwpy.conjunction_monte_carlo_pc(conj, samples, window=c.window,
                                                     seed=args.seed, truth_samples=args.truth)
            mc_cw, cw_flips = interval(cw_res), str(cw_res.truth.flips)
            truth = cw_res.truth
        except ValueError as exc:
            mc_cw, cw_flips, truth = f"refused ({str(exc).split(':')[0]})", "-", None
        ya = cwpy.conjunction_eccentric_monte_carlo_pc(conj, samples, window=c.window,
                                                       seed=args.seed, truth_samples=args.truth)
        truth = ya.truth
        lo, hi = truth.truth_interval
        if truth.retried:
            print(f"case {k}: {truth.retried} truth samples flown with the CVODE fallback",
                  file=sys.stderr)
        print(f"| {k} | {d2} | {valid} | {d3} | {mc_cw} | {interval(ya)} | "
              f"{fmt(truth.truth_pc)} [{fmt(lo)}, {fmt(hi)}], {cw_flips} / {truth.flips} | "
              f"{fmt(c.cara_pc_mc)} | {fmt(c.cara_pc_3d)} | {fmt(c.a09_pc_mc)} |", flush=True)
        print(f"case {k}: {time.perf_counter() - t:.1f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
