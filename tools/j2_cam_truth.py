"""One collision-avoidance burn designed with Schweighart-Sedwick and the same design with CW, both
flown in the J2 truth (CVODE, cwpy.reference.integrate_j2): the miss each achieves there.

The encounter: a debris on a collision course under the truth's own linear model at the start
(SS, the model closest to the truth), reaching the vehicle at t_c; each model designs the
minimum-propellant burn for a required closest approach over tc -+ T/4; both burns are then flown
in the J2 truth from the same initial state, and the closest approach over the same window is
found by dense sampling of the truth. Usage:

    PYTHONPATH=build/dev/python python tools/j2_cam_truth.py
"""
from __future__ import annotations

import numpy as np

import cwpy
from cwpy.reference import integrate_j2


def truth_closest(x0, t0, t1, burns, model, inclination, count=4001):
    t = np.linspace(0.0, t1, count)
    a = model.radius
    x = integrate_j2(x0, t, model.n, inclination, burns=burns, chief_speed=a * model.n * model.c,
                     mass0=1000.0)
    d = np.linalg.norm(x[:, :3], axis=1)
    inside = t >= t0
    k = np.argmin(np.where(inside, d, np.inf))
    return float(t[k]), float(d[k])


def main() -> None:
    required = 0.5  # km, closest approach over the window
    vehicle = dict(m0=1000.0, dry_mass=900.0, ve=2.2, mdot_range=(0.005, 0.05))
    for alt, inc_deg, tc in ((400.0, 51.6, 2.3 * 5554.0), (400.0, 0.0, 2.3 * 5554.0),
                             (700.0, 98.0, 2.3 * 5926.0)):
        inc = np.radians(inc_deg)
        ss = cwpy.SchweighartSedwick(cwpy.R_EARTH + alt, inc)
        r0 = np.array([0.6, -1.8, 0.7])
        phi = cwpy.stm(tc, model=ss)
        v0 = -np.linalg.solve(phi[:3, 3:], phi[:3, :3] @ r0)  # SS collision course
        x0 = np.concatenate([r0, v0])
        print(f"{alt:.0f} km, i = {inc_deg:.1f} deg, tc = {tc:.0f} s, required {required} km")
        for name, kw in (("SS", dict(model=ss)), ("CW", dict(n=ss.n))):
            d = cwpy.min_propellant_burn(x0, tc, required_miss=required, **vehicle, **kw)
            burn = d.burn()
            w = d.window
            t_ca, d_ca = truth_closest(x0, w[0], w[1], [burn] if burn else [], ss, inc)
            print(f"  designed with {name}: propellant {d.propellant:.3f} kg, start {d.start:.0f} s, "
                  f"model's closest {d.d_closest:.4f} km; in J2 truth {d_ca:.4f} km at {t_ca:.0f} s "
                  f"(error {d_ca - required:+.4f} km)")
        t_c0, d_c0 = truth_closest(x0, w[0], w[1], [], ss, inc)
        print(f"  no burn, in J2 truth: {d_c0:.4f} km")


if __name__ == "__main__":
    main()
