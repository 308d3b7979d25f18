"""design_cam about an eccentric object 1 (issue 12): from e >= ECCENTRICITY_BOUND the burn's
deviation follows the Yamanaka-Ankersen model (include/cw/eccentric_burn.hpp), and the designed
plan flown in the nonlinear two-body truth (cwpy.verify_cam, CVODE: independent of the linear
model) meets pc_max. The same conjunction designed with the circular CW model (forced by raising
the bound) misses by far more than the YA design: the measured linearization errors are printed.
"""
from __future__ import annotations

import datetime
import math

import numpy as np
import pytest

import cwpy
from cwpy import cam as cam_module
from cwpy.conjunction import Conjunction, ConjunctionObject, relative_state_rtn

pytestmark = pytest.mark.skipif(not cwpy.HAS_CVODE, reason="the truth model needs CVODE")

VEHICLE = cwpy.Vehicle(m0=1000.0, dry_mass=900.0, ve=2.2, mdot_range=(0.005, 0.05))
COV = np.diag([5e-4, 2e-3, 4e-4, 1e-10, 1e-10, 1e-10])  # km^2 (RTN): sigmas 22, 45, 20 m


def _orbit_state(a, e, inc, raan, argp, nu):
    p = a * (1.0 - e * e)
    r_pf = p / (1.0 + e * math.cos(nu)) * np.array([math.cos(nu), math.sin(nu), 0.0])
    v_pf = math.sqrt(cwpy.MU_EARTH / p) * np.array([-math.sin(nu), e + math.cos(nu), 0.0])

    def rot(axis, ang):
        c, s = math.cos(ang), math.sin(ang)
        if axis == 3:
            return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])

    q = rot(3, raan) @ rot(1, inc) @ rot(3, argp)
    return np.concatenate([q @ r_pf, q @ v_pf])


def _conjunction(e, nu):
    """Object 1 on an orbit of eccentricity e at true anomaly nu at TCA; object 2 crossing at
    ~7 km/s, 40 m away in the encounter plane."""
    x1 = _orbit_state(7200.0, e, math.radians(50.0), 0.3, 1.1, nu)
    # object 2: same position + 40 m offset normal to the relative velocity, crossing velocity
    r1, v1 = x1[:3], x1[3:]
    h = np.cross(r1, v1)
    h /= np.linalg.norm(h)
    rh = r1 / np.linalg.norm(r1)
    speed = math.sqrt(cwpy.MU_EARTH / np.linalg.norm(r1))
    v2 = speed * (math.cos(1.2) * np.cross(h, rh) + math.sin(1.2) * h)
    rel_v = v2 - v1
    off = np.cross(rel_v, rh)
    off /= np.linalg.norm(off)
    x2 = np.concatenate([r1 + 0.04 * off, v2])
    o1 = ConjunctionObject("ECC", "1", "EME2000", x1, COV, "CALCULATED")
    o2 = ConjunctionObject("DEB", "2", "EME2000", x2, COV, "CALCULATED")
    rel = relative_state_rtn(o1, o2)
    return Conjunction(datetime.datetime(2026, 12, 16, tzinfo=datetime.timezone.utc),
                       float(np.linalg.norm(rel[:3])), float(np.linalg.norm(rel[3:])), rel, o1, o2,
                       hbr=0.02)


@pytest.mark.parametrize("e, nu", [(0.05, 2.0), (0.2, -1.0)])
def test_eccentric_design_meets_pc_max_in_truth(e, nu, monkeypatch):
    conj = _conjunction(e, nu)
    design = cwpy.design_cam(conj, VEHICLE, 1e-4, lead_time=(600.0, 4000.0))
    assert design.model == "YA" and "yamanaka-ankersen" in design.model_reason
    assert f"e = {e:.3g} >= 0.01" in design.model_reason
    assert design.feasible and design.duration > 0.0, design.reason
    truth = cwpy.verify_cam(conj, design)
    # the CW design of the same conjunction (the YA model switched off by the bound)
    monkeypatch.setattr(cam_module, "ECCENTRICITY_BOUND", 1.0)
    cw_design = cwpy.design_cam(conj, VEHICLE, 1e-4, lead_time=(600.0, 4000.0))
    assert cw_design.model == "CW"
    cw_truth = cwpy.verify_cam(conj, cw_design)
    print(f"e = {e}: YA truth Pc {truth.pc:.4e} (linearization error "
          f"{truth.linearization_error * 1e3:.3f} m), CW truth Pc {cw_truth.pc:.4e} "
          f"({cw_truth.linearization_error * 1e3:.3f} m)")
    assert truth.meets and truth.pc <= 1e-4
    assert truth.linearization_error < 0.2 * cw_truth.linearization_error
