#!/usr/bin/env python3
"""Alfano (2009) test cases 1-12: our 2D (Foster) Pc and its validity flag, our 3D Pc (Hall 3D-Nc
in CW and in Yamanaka-Ankersen), our Monte Carlo (CW about object 1, and Yamanaka-Ankersen about
object 1's ellipse) with its 99.9 % interval, the two-body truth of a subsample, and the published
values (NASA CARA Analysis Tools; tests/data/alfano_2009_cases.txt). Prints the markdown table of
docs/monte-carlo.md, then the table in CARA's convention (entries over the window only: the 3D
``entries``, and the YA Monte Carlo less the 3D probability ``initial`` of starting inside).

  PYTHONPATH=build/dev/python python bench/alfano_2009_table.py [--samples 2e6] [--truth 2000]
      [--cases 1,2,...] [--alfano-search 2e5]

``--alfano-search K`` also prints the Pc of K samples (numpy's generator, same Gaussian at TCA, the
Yamanaka-Ankersen paths on Alfano's time grid) decided the way Alfano (2009) describes his Monte
Carlo (sec. II.D): walk the sampled range downhill from TCA, one grid step at a time, and call a hit
when the first local minimum so found (a parabola through it and its neighbours) is within the HBR;
against our certified minimum over the whole window on the same samples.

Each case uses the encounter segment of Alfano's paper, +- A09_FinalTime_s from TCA (the bounds
CARA's 3D-Nc uses too). Run time: ~1 s per 1e6 coast samples on one core; the eccentric model is
~10x slower; the truth ~5 ms per sample (2 cores).
"""

import argparse
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests" / "python"))

import cwpy  # noqa: E402
import alfano_2009  # noqa: E402


def fmt(x: float) -> str:
    return f"{x:.5g}"


def interval(res) -> str:
    lo, hi = res.interval
    return f"{fmt(res.pc)} [{fmt(lo)}, {fmt(hi)}]"


# Alfano's ephemeris steps (his tables: "Maximum Time Step (seconds)"): GEO 10, HEO 5, LEO 3.
ALFANO_STEP = {1: 10.0, 2: 10.0, 3: 10.0, 4: 10.0, 5: 3.0, 6: 3.0, 7: 3.0, 8: 5.0, 9: 5.0,
               10: 5.0, 11: 3.0, 12: 3.0}


def parabola_min(d_minus, d0, d_plus):
    """Least value of the parabola through three equally spaced values (d0 the least of them)."""
    curvature = d_minus - 2.0 * d0 + d_plus
    with np.errstate(divide="ignore", invalid="ignore"):
        shift = np.where(curvature > 0, (d_minus - d_plus) / (2.0 * curvature), 0.0)
    return d0 - 0.25 * (d_minus - d_plus) * shift


def alfano_search_pc(conj, window, hbr, step, samples, seed):
    """(Pc by the first local minimum downhill from TCA, Pc by the grid's global minimum) of
    ``samples`` draws from the YA encounter's Gaussian at TCA."""
    from cwpy.monte_carlo import conjunction_cw_state
    from cwpy.monte_carlo_eccentric import chief_elements

    x0, cov, _ = conjunction_cw_state(conj)
    n, e, nu0 = chief_elements(conj.object1.inertial_state())
    k = int(round(window[1] / step))
    t = step * np.arange(-k, k + 1)
    phi = cwpy.ya_stm(t, n=n, e=e, nu0=nu0)[:, :3, :]           # (T, 3, 6)
    w, v = np.linalg.eigh(cov)
    factor = v * np.sqrt(np.maximum(w, 0.0))
    rng = np.random.default_rng(seed)
    local_hits = global_hits = 0
    for first in range(0, samples, 4096):
        m = min(4096, samples - first)
        x = x0 + rng.standard_normal((m, 6)) @ factor.T
        d = np.linalg.norm(np.einsum("tij,sj->sti", phi, x), axis=2)   # (m, T)
        back = d[:, k - 1] < d[:, k]
        idx = np.empty(m, dtype=int)
        for direction, rows in ((-1, back), (1, ~back)):
            path = d[rows][:, k::direction] if direction == 1 else d[rows][:, k::-1]
            rising = np.diff(path, axis=1) > 0
            stop = np.where(rising.any(axis=1), rising.argmax(axis=1), path.shape[1] - 1)
            idx[rows] = k + direction * stop
        inner = np.clip(idx, 1, 2 * k - 1)
        rows = np.arange(m)
        local = parabola_min(d[rows, inner - 1], d[rows, inner], d[rows, inner + 1])
        local = np.where((idx == 0) | (idx == 2 * k), d[rows, idx], local)
        local_hits += int(np.count_nonzero(local <= hbr))
        g = d.argmin(axis=1)
        gi = np.clip(g, 1, 2 * k - 1)
        best = parabola_min(d[rows, gi - 1], d[rows, gi], d[rows, gi + 1])
        best = np.where((g == 0) | (g == 2 * k), d[rows, g], best)
        global_hits += int(np.count_nonzero(best <= hbr))
    return local_hits / samples, global_hits / samples


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=float, default=2e6)
    ap.add_argument("--truth", type=int, default=2000)
    ap.add_argument("--cases", default="1,2,3,4,5,6,7,8,9,10,11,12")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--alfano-search", type=float, default=0,
                    help="samples of the emulated Alfano (2009) local-minimum search")
    args = ap.parse_args()
    samples = int(args.samples)
    cases = alfano_2009.load()
    print(f"samples {samples:.3g}, truth subsample {args.truth}, seed {args.seed}", file=sys.stderr)
    print("| case | 2D (ours) | 2D valid | 3D (ours, CW) | 3D (ours, YA) | MC CW (99.9 %) | "
          "MC YA (99.9 %) | truth subsample: Pc, flips CW / YA | CARA MC | CARA 3D-Nc | Alfano MC |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    entries = []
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
        ya3 = cwpy.conjunction_eccentric_pc_3d(conj, window=c.window)
        try:
            cw_res = cwpy.conjunction_monte_carlo_pc(conj, samples, window=c.window,
                                                     seed=args.seed, truth_samples=args.truth)
            mc_cw = interval(cw_res)
            cw_flips = str(cw_res.truth.flips) if args.truth else "-"
        except ValueError as exc:
            mc_cw, cw_flips = f"refused ({str(exc).split(':')[0]})", "-"
        ya = cwpy.conjunction_eccentric_monte_carlo_pc(conj, samples, window=c.window,
                                                       seed=args.seed, truth_samples=args.truth)
        truth_cell = "-"
        if ya.truth is not None:
            truth = ya.truth
            lo, hi = truth.truth_interval
            truth_cell = (f"{fmt(truth.truth_pc)} [{fmt(lo)}, {fmt(hi)}], {cw_flips} / "
                          f"{truth.flips}")
            if truth.retried:
                print(f"case {k}: {truth.retried} truth samples flown with the CVODE fallback",
                      file=sys.stderr)
        print(f"| {k} | {d2} | {valid} | {d3} | {fmt(ya3.pc)} | {mc_cw} | {interval(ya)} | "
              f"{truth_cell} | "
              f"{fmt(c.cara_pc_mc)} | {fmt(c.cara_pc_3d)} | {fmt(c.a09_pc_mc)} |", flush=True)
        print(f"case {k}: {time.perf_counter() - t:.1f} s", file=sys.stderr)
        lo, hi = ya.interval
        entries.append(f"| {k} | {fmt(ya3.initial)} | {fmt(ya3.entries)} | "
                       f"{fmt(ya.pc - ya3.initial)} [{fmt(lo - ya3.initial)}, "
                       f"{fmt(hi - ya3.initial)}] | {fmt(c.cara_pc_3d)} | {fmt(c.cara_pc_mc)} |")
    print()
    print("| case | P(inside at t0), YA | 3D entries, YA | MC YA - P(inside at t0) | CARA 3D-Nc | "
          "CARA MC |")
    print("|---|---|---|---|---|---|")
    print("\n".join(entries))
    if args.alfano_search:
        k_samples = int(args.alfano_search)
        print()
        print(f"| case | first local min downhill from TCA ({k_samples:.3g} samples) | "
              "global min, same samples | Alfano MC |")
        print("|---|---|---|---|")
        for k in (int(c) for c in args.cases.split(",")):
            c = cases[k]
            local, best = alfano_search_pc(c.conjunction, c.window, c.conjunction.hbr,
                                           ALFANO_STEP[k], k_samples, args.seed)
            print(f"| {k} | {fmt(local)} | {fmt(best)} | {fmt(c.a09_pc_mc)} |", flush=True)


if __name__ == "__main__":
    main()
