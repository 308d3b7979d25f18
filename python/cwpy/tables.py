"""The dissertation tables generator: recompute the dissertation's Tables 5-13 (seed 000) with cw, beside the printed values.

The arithmetic columns (M0, M0/t_c, M(t_c), thrust, the Delta v of eq. (112)) reproduce. The
trajectory columns (y_max of Tables 10-11, r(t_c) of Tables 12-13) are recomputed twice, in closed
form and with the CVODE reference (independent: it integrates the mass as a state), and reported
next to the printed ones; see docs/dissertation-tables.md for the comparison and its reading.

Set-up of every maneuver (sec. 6.3): :mod:`cwpy.scenarios` (the vehicle thrusts over the whole
[0, t_c]). Run ``python -m cwpy.tables > docs/dissertation-tables.md``.
"""

from __future__ import annotations

from typing import Any, Dict, List, Optional

import numpy as np

from . import scenarios
from ._core import HAS_CVODE
from .orbit import mean_motion
from .evasion import max_radial
from .reference import integrate
from .scenarios import MU, R_E, Scenario, Vehicle, initial_state, make_burn
from .stm import propagate

__all__ = ["maneuver", "tables", "markdown"]


def maneuver(sc: Scenario, v: Vehicle, with_cvode: bool = True) -> Dict[str, Any]:
    """Everything the tables print for one vehicle in one scenario, recomputed."""
    n = mean_motion(R_E + sc.altitude, MU)
    x0 = initial_state(sc)
    b = make_burn(sc, v)
    arith = scenarios.burn_arithmetic(sc, v)
    row = {
        "vehicle": v.name, "mass": v.dry_mass, "M0": v.m0, "M0_over_tc": -v.m0 / sc.tc,
        "M_tc": arith["M_tc_kg"], "thrust_N": sc.mdot[v.name] * sc.ve * 1e3,
        "dv_x": arith["dv_x_km_s"], "v_orbit": arith["v_orbit_km_s"], "v_xf": arith["v_xf_km_s"],
    }
    # the dissertation's y is the radial RSW x: its maximum over the burn, in C++ (cw::plan_extremum)
    row["y_max"] = max_radial(x0, 0.0, sc.tc, n=n, burns=[b])[1]
    row["r_tc"] = float(np.linalg.norm(propagate(x0, sc.tc, n, burns=[b])[:3]))
    row["r_tc_coast"] = float(np.linalg.norm(propagate(x0, sc.tc, n)[:3]))
    if with_cvode and HAS_CVODE:
        ref = integrate(x0, [sc.tc], n, burns=[b])[0]
        row["r_tc_cvode"] = float(np.linalg.norm(ref[:3]))
    return row


def tables(with_cvode: bool = True) -> Dict[str, List[Dict[str, Any]]]:
    """All scenarios x all vehicles (rows in scenarios.VEHICLES order)."""
    return {name: [maneuver(sc, v, with_cvode) for v in scenarios.VEHICLES]
            for name, sc in scenarios.SCENARIOS.items()}


def _fmt(x: Optional[float], spec: str) -> str:
    return "—" if x is None else format(x, spec)


def markdown(results: Optional[Dict[str, List[Dict[str, Any]]]] = None) -> str:
    """The comparison as Markdown tables (docs/dissertation-tables.md)."""
    res = results if results is not None else tables()
    out: List[str] = []

    def head(title: str, cols: List[str]) -> None:
        out.extend(["", f"### {title}", "", "| " + " | ".join(cols) + " |",
                    "|" + "---|" * len(cols)])

    head("Tables 5-6: M0 and -M0/t_c (log-existence bound on mdot, eq. 108)",
         ["vehicle", "M0 printed", "M0 cw", "-M0/t_c 220 printed", "cw", "-M0/t_c 700 printed", "cw"])
    for i, (r2, r7) in enumerate(zip(res["leo220"], res["leo700-r300"])):
        out.append(f"| {r2['vehicle']} | {scenarios.PRINTED_M0[i]} | {r2['M0']:.2f} | "
                   f"{scenarios.PRINTED_M0_OVER_TC_220[i]} | {r2['M0_over_tc']:.8f} | "
                   f"{scenarios.PRINTED_M0_OVER_TC_700[i]} | {r7['M0_over_tc']:.9f} |")
    for title, key, printed in (("Table 7 (220 km, ve = 1.7 km/s)", "leo220-ve1.7", scenarios.PRINTED_TABLE7),
                                ("Table 8 (220 km, ve = 0.5 km/s)", "leo220", scenarios.PRINTED_TABLE8),
                                ("Table 9 (700 km, ve = 0.5 km/s)", "leo700-r300", scenarios.PRINTED_TABLE9)):
        head(title + ": eq. (112) and M(t_c)",
             ["vehicle", "dv_x printed", "dv_x cw", "v_xf printed", "v_xf cw", "M(t_c) printed", "M(t_c) cw"])
        for r, p in zip(res[key], printed):
            out.append(f"| {r['vehicle']} | {p[0]} | {r['dv_x']:.4f} | {p[1]} | {r['v_xf']:.4f} | "
                       f"{p[2]} | {r['M_tc']:.2f} |")
    for title, key, printed in (("Table 10 (220 km)", "leo220", scenarios.PRINTED_YMAX_220),
                                ("Table 11 (700 km, r0 = 300 km)", "leo700-r300",
                                 scenarios.PRINTED_YMAX_700_R300)):
        head(title + ": y_max, the maximum radial separation over [0, t_c] (km)",
             ["vehicle", "printed", "cw closed form", "2 y_max / R cw"])
        sc = scenarios.SCENARIOS[key]
        for r, p in zip(res[key], printed):
            out.append(f"| {r['vehicle']} | {p} | {r['y_max']:.5f} | "
                       f"{2 * r['y_max'] / (R_E + sc.altitude):.3e} |")
    for title, keys, printed in (("Table 12 (220 km)", ["leo220"], scenarios.PRINTED_TABLE12),
                                 ("Table 13 (700 km)", ["leo700-r100", "leo700-r300", "leo700-r500"],
                                  scenarios.PRINTED_TABLE13)):
        cols = ["vehicle", "T printed (N)", "T cw (N)", "r(t_c) printed"]
        for k in keys:
            cols += [f"r(t_c) cw {k}", f"CVODE {k}"]
        head(title + ": miss distance r(t_c) (km) with thrust on over [0, t_c]", cols)
        for i, p in enumerate(printed):
            r0 = res[keys[0]][i]
            cells = [r0["vehicle"], str(p[1]), f"{r0['thrust_N']:.2f}", str(p[0])]
            for k in keys:
                r = res[k][i]
                cells += [f"{r['r_tc']:.2f}", _fmt(r.get("r_tc_cvode"), ".2f")]
            out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out) + "\n"


if __name__ == "__main__":  # python -m cwpy.tables > docs/dissertation-tables.md
    print(markdown())
