"""Command line of cwpy: ``cwpy <command>`` or ``python -m cwpy <command>``.

Commands
--------
demo        the main job (for now the homework's rendezvous, solved end to end)
rendezvous  the homework's two-impulse rendezvous with configurable inputs
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from typing import List, Optional

import numpy as np

import cwpy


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


def _cmd_rendezvous(args: argparse.Namespace) -> int:
    r = homework_rendezvous(args.period, args.plane_offset, tuple(args.r0))
    if args.json:
        json.dump(r, sys.stdout, indent=2)
        print()
    else:
        _print_rendezvous(r)
    return 0


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="cwpy", description=__doc__.split("\n")[0])
    p.add_argument("--version", action="version", version=f"cwpy {cwpy.__version__}")
    sub = p.add_subparsers(dest="command")
    for name, help_ in (("demo", "the main job on the embedded default scenario"),
                        ("rendezvous", "the homework's two-impulse rendezvous")):
        s = sub.add_parser(name, help=help_)
        s.add_argument("--period", type=float, default=6000.0, help="orbital period, s")
        s.add_argument("--plane-offset", type=float, default=0.01, help="plane offset, deg")
        s.add_argument("--r0", type=float, nargs=3, default=[0.0, -1.0, 1.0],
                       metavar=("X", "Y", "Z"), help="initial relative position (RSW), km")
        s.add_argument("--json", action="store_true", help="print JSON instead of a table")
        s.set_defaults(func=_cmd_rendezvous)
    return p


def main(argv: Optional[List[str]] = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    if args.command is None:
        args = parser.parse_args(["demo"] + list(argv or []))
    try:
        return args.func(args)
    except ValueError as exc:
        print(f"cwpy: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
