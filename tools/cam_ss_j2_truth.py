"""The CAM designed with Schweighart-Sedwick and with CW, each flown in the two-body and in the J2
truth (cwpy.verify_cam(gravity=...)): the Pc and miss each reaches against pc_max (docs/j2.md,
"The CAM under SS, flown in the J2 truth").

Conjunctions: the embedded sample message (object 1 at 713 km, 98 deg) and two built ones (400 km
at 51.6 deg, 550 km at 97.6 deg; object 2 crossing at 80 deg, ~10 km/s, 60 m away in the encounter
plane).
Usage:

    PYTHONPATH=build/dev/python python tools/cam_ss_j2_truth.py
"""
from __future__ import annotations

import datetime
import math
import sys
from pathlib import Path

import numpy as np

import cwpy
from cwpy.conjunction import Conjunction, ConjunctionObject, relative_state_rtn

VEHICLE = cwpy.Vehicle(m0=1000.0, dry_mass=900.0, ve=2.2, mdot_range=(0.005, 0.05))
COV = np.diag([4e-3, 4e-2, 2.5e-3, 1e-10, 1e-10, 1e-10])  # km^2 RTN: sigmas 63, 200, 50 m


def circular(radius, inc, raan, u):
    node = np.array([math.cos(raan), math.sin(raan), 0.0])
    w = np.array([math.sin(raan) * math.sin(inc), -math.cos(raan) * math.sin(inc), math.cos(inc)])
    along = np.cross(w, node)
    v = math.sqrt(cwpy.MU_EARTH / radius)
    return np.concatenate([radius * (math.cos(u) * node + math.sin(u) * along),
                           v * (-math.sin(u) * node + math.cos(u) * along)])


def built(alt, inc_deg, crossing=1.4):
    """Object 1 circular at alt km, inc; object 2 at the same place with its velocity turned by
    `crossing` rad about the radius, 60 m off in the encounter plane at TCA."""
    r = cwpy.R_EARTH + alt
    x1 = circular(r, math.radians(inc_deg), 0.4, 1.0)
    rh = x1[:3] / np.linalg.norm(x1[:3])
    v1 = x1[3:]
    v2 = math.cos(crossing) * v1 + math.sin(crossing) * np.cross(rh, v1)
    off = np.cross(v2 - v1, rh)
    x2 = np.concatenate([x1[:3] + 0.06 * off / np.linalg.norm(off), v2])
    o1 = ConjunctionObject("SAT", "1", "EME2000", x1, COV, "CALCULATED")
    o2 = ConjunctionObject("DEB", "2", "EME2000", x2, COV, "CALCULATED")
    rel = relative_state_rtn(o1, o2)
    return Conjunction(datetime.datetime(2026, 12, 16, tzinfo=datetime.timezone.utc),
                       float(np.linalg.norm(rel[:3])), float(np.linalg.norm(rel[3:])), rel, o1,
                       o2, hbr=0.02)


def main() -> None:
    sample = Path(cwpy.__file__).resolve().parent / "data" / "sample_cdm.kvn"
    cases = {"sample CDM (713 km, 98 deg)": cwpy.read_cdm(sample),
             "built 400 km, 51.6 deg": built(400.0, 51.6),
             "built 550 km, 97.6 deg": built(550.0, 97.6)}
    only = sys.argv[1:]
    for label, conj in cases.items():
        if only and not any(o in label for o in only):
            continue
        for pc_max in (1e-4, 1e-6):
            print(f"{label}, pc_max {pc_max:g}:")
            for model in ("schweighart-sedwick", "cw"):
                d = cwpy.design_cam(conj, VEHICLE, pc_max, model=model)
                line = (f"  {d.model} design: start {d.start_before_tca:7.1f} s before TCA, "
                        f"{d.propellant * 1e3:7.2f} g, linear Pc {d.pc_after:.3e}, miss "
                        f"{d.miss_after * 1e3:7.2f} m")
                print(line)
                for gravity in ("two-body", "j2", "j2-j4"):
                    v = cwpy.verify_cam(conj, d, gravity=gravity, window=300.0)
                    print(f"      {gravity:>8s} truth: Pc {v.pc:.4e} ({v.pc / pc_max:.3f} pc_max), "
                          f"miss {v.miss * 1e3:7.3f} m, linearization error "
                          f"{v.linearization_error * 1e3:6.3f} m, meets {v.meets}")


if __name__ == "__main__":
    main()
