"""`cwpy rendezvous`: the homework's two-impulse rendezvous (seed 001) at one period, z by
coast-then-burn, and the worst-case miss."""

from __future__ import annotations

import argparse
import os
from typing import Any, Dict, Optional, Sequence

import numpy as np

from .._core import MU_EARTH, R_EARTH
from ..inertial import inertial_from_relative
from ..scenarios import (HOMEWORK_PERIOD, HOMEWORK_PLANE_OFFSET_DEG, HOMEWORK_POSITION_ERROR,
                         HOMEWORK_R0, HOMEWORK_VELOCITY_ERROR, homework_setup)
from ..stm import propagate
from ..targeting import null_out_of_plane, radial_free_transfer_time, rendezvous
from ..uncertainty import worst_case_miss
from .output import dump_json, outdir, write_csv
from .parser import finite, output_args, positive

__all__ = ["homework_rendezvous", "run", "add_parser"]


def homework_rendezvous(period: float = HOMEWORK_PERIOD,
                        plane_offset_deg: float = HOMEWORK_PLANE_OFFSET_DEG,
                        r0: Sequence[float] = HOMEWORK_R0, mu: float = MU_EARTH,
                        position_error: float = HOMEWORK_POSITION_ERROR,
                        velocity_error: float = HOMEWORK_VELOCITY_ERROR,
                        search: Optional[Sequence[float]] = None) -> Dict[str, Any]:
    """Solve the homework (seed 001): the transfer time from eq. (16), the two-impulse rendezvous
    with no radial impulse, z by coast-then-burn, part D.

    Part A: the transfer time t1 is the first root of eq. (16), the radial component of the
    required velocity ``-Phi12^-1 Phi11 r0`` equated to the current one (no radial impulse), found
    in ``search`` (C++ root search, :func:`cwpy.radial_free_transfer_time`): one period, 6000 s.

    Parameters
    ----------
    period, plane_offset_deg, r0, mu
        The set-up, see :func:`cwpy.scenarios.homework_setup` (s, degrees, km, km^3/s^2).
    position_error, velocity_error : float, optional
        Part D's half-widths of the initial error per axis, km and km/s.
    search : (float, float), optional
        Interval of the eq. (16) root, s (default: 1 % of a period to two periods).

    Returns
    -------
    dict
        JSON-ready results, keys suffixed with their units.
    """
    n, a, x0 = homework_setup(period, plane_offset_deg, r0, mu)
    z0, vz0 = float(x0[2]), float(x0[5])
    lo, hi = (0.01 * period, 2.0 * period) if search is None else search
    t1, vy_req = radial_free_transfer_time(x0[:3], lo, hi, n=n, v0x=float(x0[3]))
    dv1, dv2 = rendezvous(x0, t1, n, radial_impulse=False, out_of_plane=False)
    t_node, dvz = null_out_of_plane(z0, vz0, n)
    miss = worst_case_miss(position_error, velocity_error, t1, n=n)
    return {
        "period_s": period, "n_rad_s": n, "a_km": a, "vz0_over_n_km": vz0 / n,
        "x0_rsw": x0.tolist(), "transfer_time_s": t1, "transfer_search_s": [lo, hi],
        "vy_required_km_s": vy_req,
        "dv_depart_km_s": dv1.tolist(), "dv_arrive_km_s": dv2.tolist(),
        "t_node_s": t_node, "dvz_km_s": dvz, "worst_case_miss_km": miss.tolist(),
    }


def _print_rendezvous(r: dict) -> None:
    print("Two-impulse rendezvous without a radial impulse (homework, seed 001), RSW frame")
    print(f"  period                 {r['period_s']:.1f} s   n = {r['n_rad_s']:.9e} rad/s")
    s = r["transfer_search_s"]
    print(f"  transfer time (16)     {r['transfer_time_s']:.6f} s = "
          f"{r['transfer_time_s'] / r['period_s']:.9f} periods (root of eq. (16) in "
          f"[{s[0]:g}, {s[1]:g}] s)")
    print(f"  semi-major axis        {r['a_km']:.4f} km")
    print(f"  z'(0)/n                {r['vz0_over_n_km']:.6f} km")
    d1, d2 = r["dv_depart_km_s"], r["dv_arrive_km_s"]
    print(f"  dv at t = 0            ({d1[0]:.4e}, {d1[1]:.4e}, {d1[2]:.4e}) km/s")
    print(f"  dv at t = t1           ({d2[0]:.4e}, {d2[1]:.4e}, {d2[2]:.4e}) km/s")
    print(f"  z = 0 first at         {r['t_node_s']:.4f} s (the homework's 889.9874 s used a rounded phase)")
    print(f"  dv_z there             {r['dvz_km_s']:.5e} km/s")
    m = r["worst_case_miss_km"]
    print(f"  worst-case miss        ({m[0]:.6f}, {m[1]:.6f}, {m[2]:.6f}) km "
          "for +-1 m, +-1 cm/s per axis")


def _homework_figure(out: str, r: dict) -> str:
    """Homework Fig 1: both satellites' orbits over one period with the Earth (inertial)."""
    from .. import plotting
    a, n, T = r["a_km"], r["n_rad_s"], r["period_s"]
    x0 = np.array(r["x0_rsw"])
    t = np.unique(np.r_[np.linspace(0.0, T, 721), np.linspace(0.0, 2.0, 201)])  # dense for the zoom
    rel = propagate(x0, t, n)
    s1, s2 = [], []
    for x, s in zip(rel, t):
        c, d = inertial_from_relative(x, s, a=a)
        s1.append(c[:3])
        s2.append(d[:3])
    s1, s2 = np.array(s1), np.array(s2)
    return plotting.inertial_trajectories(
        os.path.join(out, "fig01_homework_orbits.png"),
        {"satellite 1 (chief, circular)": s1, "satellite 2 (plane offset 0.01 deg)": s2},
        earth_radius=R_EARTH, points={"t = 0": s1[0]},
        title=f"Homework Fig 1: orbits over one period T = {T:g} s, a = {a:.1f} km\n"
              "(geocentric inertial, Earth to scale)", zoom=(s1[0], 3.0))


def run(args: argparse.Namespace) -> int:
    """`cwpy rendezvous`: the homework; returns the exit status."""
    out = outdir(args.out)
    r = homework_rendezvous(args.period, args.plane_offset, tuple(args.r0),
                            search=None if args.search is None else tuple(args.search))
    figs = [_homework_figure(out, r)] if out is not None else []
    r["figures"] = figs
    if args.json:
        dump_json(r)
    elif args.csv:
        write_csv([{k: v for k, v in r.items() if k != "figures"}])  # vectors: one column each
    else:
        _print_rendezvous(r)
        for f in figs:
            print(f"  wrote {f}")
    return 0


def add_parser(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    """Register `rendezvous` and its options."""
    s = sub.add_parser("rendezvous", help="the homework's two-impulse rendezvous",
                       description="The homework (seed 001): the transfer time from eq. (16) "
                                   "(no radial impulse; one period), the two-impulse rendezvous, "
                                   "z by coast-then-burn, the worst-case miss.")
    output_args(s, None, "write the homework's Fig 1 (orbits with the Earth, PNG) to DIR")
    s.add_argument("--period", type=positive, default=HOMEWORK_PERIOD, help="orbital period, s")
    s.add_argument("--plane-offset", type=positive, default=HOMEWORK_PLANE_OFFSET_DEG, help="plane offset, deg")
    s.add_argument("--r0", type=finite, nargs=3, default=list(HOMEWORK_R0),
                   metavar=("X", "Y", "Z"), help="initial relative position (RSW), km")
    s.add_argument("--search", type=positive, nargs=2, default=None, metavar=("T0", "T1"),
                   help="interval of the eq. (16) root, s (default: 0.01 to 2 periods)")
    s.set_defaults(func=run)
