"""`cwpy pc [FILE]`: the collision probability of a conjunction data message: the 2D
(short-encounter) Pc with its validity check; ``--3d`` the 3D Pc
(:func:`cwpy.conjunction_pc_3d`); ``--monte-carlo`` the 3D Pc and the exact Monte Carlo Pc
with its Clopper-Pearson interval (issue 15), on this machine's cores, a LocalCluster of
``--workers N`` processes, or the Dask scheduler at ``--scheduler ADDRESS``.

FILE is a CCSDS CDM (KVN or XML; ``-``: standard input; none: the embedded sample message).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from typing import Any, Dict, Optional

from ..collision_probability_3d import conjunction_pc_3d
from ..conjunction import conjunction_pc
from ..monte_carlo import MonteCarloProgress, conjunction_monte_carlo_pc
from ..monte_carlo_eccentric import conjunction_eccentric_monte_carlo_pc
from .cam import read_conjunction
from .output import dump_json
from .parser import count, nonnegative, positive

__all__ = ["add_parser", "run", "DEFAULT_SAMPLES"]

#: Samples of ``--monte-carlo`` when ``--samples`` is not given.
DEFAULT_SAMPLES = 1_000_000


def _samples(s: str) -> int:
    """A sample count: a positive integer, also written like 1e8 (at most 1e15)."""
    try:
        v = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {s!r}") from None
    if not (v.is_integer() and 1 <= v <= 1e15):
        raise argparse.ArgumentTypeError(f"expected an integer in [1, 1e15], got {s!r}")
    return int(v)


def _client(args: argparse.Namespace) -> Any:
    """The Dask client of --workers / --scheduler (None: this process)."""
    if args.workers is None and args.scheduler is None:
        return None
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise ValueError("--workers/--scheduler: dask.distributed is not installed "
                         "(pip install cwpy[dask])") from None
    if args.scheduler is not None:
        return Client(args.scheduler)
    return Client(LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True))


def run(args: argparse.Namespace) -> int:
    conj, label = read_conjunction(args.file)
    hbr = args.hbr / 1e3 if args.hbr is not None else None
    two_d = conjunction_pc(conj, hbr=hbr)
    report: Dict[str, Any] = {"source": label, "pc_2d": two_d.pc, "hbr_km": two_d.hbr,
                              "valid_2d": two_d.valid, "validity": str(two_d.validity)}
    if args.monte_carlo or args.three_d:
        p3 = conjunction_pc_3d(conj, hbr=two_d.hbr)
        report.update({"pc_3d": p3.pc, "nc_3d": p3.nc})
    if args.monte_carlo:
        client = _client(args)
        show = not args.quiet and not args.json and sys.stderr.isatty()

        def progress(p: MonteCarloProgress) -> None:
            end = "\n" if p.samples_done >= p.samples else ""
            sys.stderr.write("\r" + str(p) + end)

        run = conjunction_eccentric_monte_carlo_pc if args.eccentric else conjunction_monte_carlo_pc
        try:
            mc = run(conj, args.samples, hbr=two_d.hbr, seed=args.seed, client=client,
                     progress=progress if show else None,
                     truth_samples=min(args.truth, args.samples))
        finally:
            if client is not None:
                client.close()
        report.update({"pc_monte_carlo": mc.pc, "interval": list(mc.interval), "hits": mc.hits,
                       "samples": mc.samples, "seed": mc.seed, "confidence": mc.confidence,
                       "window_s": list(mc.window), "samples_per_second": mc.samples_per_second,
                       "model": "yamanaka-ankersen" if args.eccentric else "cw"})
        if mc.truth is not None:
            t = mc.truth
            report.update({"truth_samples": t.samples, "truth_hits": t.truth_hits,
                           "truth_pc": t.truth_pc, "truth_interval": list(t.truth_interval),
                           "truth_flips": t.flips, "truth_linear_only": t.linear_only,
                           "truth_truth_only": t.truth_only})
    if args.json:
        dump_json(report)
        return 0
    print(f"conjunction: {label}")
    print(f"2D Pc {two_d.pc:.4e} (HBR {two_d.hbr * 1e3:.4g} m)"
          f"{'' if two_d.valid else ' (2D NOT VALID)'}; {two_d.validity}")
    if args.monte_carlo or args.three_d:
        print(f"3D Pc {p3.pc:.4e} (Hall 3D-Nc / Coppola entry rate in CW; Nc {p3.nc:.4e})")
    if args.monte_carlo:
        print(f"{mc}; window {mc.window[0]:.4g} .. {mc.window[1]:.4g} s from TCA; "
              f"{mc.samples_per_second:.3g} samples/s"
              f"{' (Yamanaka-Ankersen)' if args.eccentric else ''}")
        if mc.truth is not None:
            print(mc.truth)
    return 0


def add_parser(sub: "argparse._SubParsersAction[argparse.ArgumentParser]") -> None:
    """Register `pc` and its options."""
    s = sub.add_parser("pc", help="a conjunction message: 2D Pc and its validity; "
                                  "--monte-carlo: the exact Monte Carlo Pc (Dask optional)",
                       description=__doc__.split("\n\n")[0])
    s.add_argument("file", nargs="?", default=None, metavar="FILE",
                   help="the CDM (KVN or XML; '-': standard input; default: the embedded sample)")
    s.add_argument("--hbr", type=positive, default=None, metavar="M",
                   help="combined hard-body radius, m (default the message's)")
    s.add_argument("--monte-carlo", action="store_true",
                   help="also the Monte Carlo Pc (and the 3D Pc)")
    s.add_argument("--3d", dest="three_d", action="store_true",
                   help="also the 3D Pc (Hall 2021 3D-Nc / Coppola 2012, CW model)")
    s.add_argument("--samples", type=_samples, default=DEFAULT_SAMPLES, metavar="N",
                   help=f"Monte Carlo samples (default {DEFAULT_SAMPLES:.0e})")
    s.add_argument("--seed", type=lambda v: int(nonnegative(v)), default=0, metavar="S",
                   help="generator seed (default 0)")
    s.add_argument("--eccentric", action="store_true",
                   help="Monte Carlo with the Yamanaka-Ankersen model about object 1's ellipse")
    s.add_argument("--truth", type=lambda v: int(nonnegative(v)), default=0, metavar="K",
                   help="also fly the first K samples in the two-body CVODE truth (flips)")
    where = s.add_mutually_exclusive_group()
    where.add_argument("--workers", type=count, default=None, metavar="N",
                       help="run on a Dask LocalCluster of N worker processes")
    where.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="run on the Dask scheduler at ADDRESS (tcp://host:port)")
    s.add_argument("--json", action="store_true", help="print JSON instead of text")
    s.add_argument("--quiet", "-q", action="store_true", help="no progress bar")
    s.add_argument("--strict", action="store_true", help="treat cwpy's warnings as errors")
    s.set_defaults(func=run)
