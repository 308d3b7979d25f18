"""design_cam(model=...) (issue 16): the Schweighart-Sedwick J2 deviation model of object 1, and the
CW / Yamanaka-Ankersen models forced by name.

Independent checks: at J2 = 0 the SS design equals the CW design (the SS closed forms reduce to CW
through different code); the SS design's post-burn miss against the SS propagation of the designed
burn from the back-mapped state (SchweighartSedwick.propagate / linear_mass_propagate, not the
design's response matrices); an eccentric object 1 is refused SS. Measured values: pytest -s.
"""
from __future__ import annotations

import math
import warnings
from pathlib import Path

import numpy as np
import pytest

import cwpy
from cwpy.cam import CAM_MODELS, design_cam
from cwpy.cli import cam as cli_cam

PACKAGE = Path(cwpy.__file__).resolve().parent
SAMPLE = PACKAGE / "data" / "sample_cdm.kvn"
ALFANO = Path(__file__).resolve().parents[1] / "data" / "cdm" / "orekit" / "AlfanoTestCase01.cdm"
VEHICLE = cwpy.Vehicle(m0=1000.0, dry_mass=900.0, ve=2.2, mdot_range=(0.005, 0.05))
SEARCH = dict(start_samples=16, duration_samples=12)


def _orbit(conj):
    """Object 1's osculating semi-major axis (km) and inclination (rad), independently of cam.py."""
    x = conj.object1.inertial_state()
    r, v = x[:3], x[3:]
    a = 1.0 / (2.0 / np.linalg.norm(r) - v @ v / cwpy.MU_EARTH)
    h = np.cross(r, v)
    return float(a), math.acos(h[2] / np.linalg.norm(h))


def _design(conj, **kw):
    return design_cam(conj, VEHICLE, 1e-6, pc_margin=0.0, **SEARCH, **kw)


def test_ss_at_zero_j2_is_the_cw_design():
    conj = cwpy.read_cdm(SAMPLE)
    a, inc = _orbit(conj)
    ss = _design(conj, model=cwpy.SchweighartSedwick(a, inc, j2=0.0))
    cw = _design(conj, model="cw")
    assert ss.model == "SS" and cw.model == "CW"
    assert ss.feasible and cw.feasible and cw.duration > 0.0
    errors = {k: abs(getattr(ss, k) - getattr(cw, k)) / abs(getattr(cw, k))
              for k in ("propellant", "start_before_tca", "duration", "miss_after", "pc_after")}
    errors["direction"] = float(np.linalg.norm(ss.direction - cw.direction))
    print("SS(J2=0) vs CW design, relative:", {k: f"{v:.2g}" for k, v in errors.items()})
    # The two mean motions differ by rounding (sqrt(mu / a) / a vs sqrt(mu / a^3)). The minimum
    # propellant and its Pc agree to rounding (measured 8.8e-12, 1.5e-11); the start, and with it
    # the direction and the miss, sit on a flat minimum, where a rounding-size change of the
    # objective moves the minimizer by ~sqrt of it (measured 2.2e-8, 1.8e-8, 1.8e-8).
    assert max(errors["propellant"], errors["duration"], errors["pc_after"]) < 1e-10
    assert max(errors["start_before_tca"], errors["direction"], errors["miss_after"]) < 1e-7


def test_ss_design_is_the_ss_flight_of_its_burn():
    conj = cwpy.read_cdm(SAMPLE)
    d = _design(conj, model="schweighart-sedwick")
    a, inc = _orbit(conj)
    assert d.model == "SS"
    assert d.model_reason.startswith("requested: schweighart-sedwick")
    assert f"i = {math.degrees(inc):.2f} deg" in d.model_reason
    assert d.feasible and d.duration > 0.0 and d.pc_after <= 1e-6
    m = cwpy.SchweighartSedwick(a, inc)
    rel = cwpy.conjunction.relative_state_rtn(conj.object1, conj.object2)
    x1 = conj.object1.inertial_state()
    omega = np.linalg.norm(np.cross(x1[:3], x1[3:])) / (x1[:3] @ x1[:3])
    x = np.concatenate([rel[:3], rel[3:] - np.cross([0.0, 0.0, omega], rel[:3])])
    lead = d.start_before_tca
    xs = m.propagate(x, -lead)
    xs = m.linear_mass_propagate(xs, d.duration, VEHICLE.m0, d.mdot, VEHICLE.ve * d.direction)
    r_tca = m.propagate(xs, lead - d.duration)[:3]
    e = rel[3:] / np.linalg.norm(rel[3:])
    miss_ref = r_tca - e * (e @ r_tca)
    err = np.linalg.norm(miss_ref - d.miss_vector_after) / np.linalg.norm(miss_ref)
    # the same burn flown in CW lands elsewhere: the design is SS's
    xc = cwpy.propagate(x, -lead, n=d.n)
    xc = cwpy.propagate(xc, lead, n=d.n, burns=[cwpy.LinearMassBurn(
        VEHICLE.m0, d.mdot, VEHICLE.ve * d.direction, on="chief", start=0.0,
        duration=d.duration, dry_mass=VEHICLE.dry_mass)])
    shift = np.linalg.norm(xc[:3] - r_tca) / np.linalg.norm(r_tca)
    print(f"SS design: miss {d.miss_after * 1e3:.2f} m, err vs SS flight {err:.2g}, "
          f"CW flight of the same burn off by {shift:.2g}")
    assert err < 1e-8  # the back-mapped state's rounding, as test_cam.py (measured 6.1e-10)
    assert shift > 1e-5


def test_model_names_and_errors():
    conj = cwpy.read_cdm(SAMPLE)
    assert CAM_MODELS == cli_cam.CAM_MODELS
    ya = _design(conj, model="yamanaka-ankersen", lead_time=(600.0, 2000.0))
    assert ya.model == "YA" and ya.model_reason.startswith("requested: yamanaka-ankersen")
    cw = _design(conj, model="cw", lead_time=(600.0, 2000.0))
    given = _design(conj, model=cwpy.ClohessyWiltshire(cw.n), lead_time=(600.0, 2000.0))
    assert given.model == "CW" and given.n == cw.n and given.propellant == cw.propellant
    with pytest.raises(ValueError, match="^model: 'j2' is not one of auto, cw"):
        _design(conj, model="j2")
    with pytest.raises(TypeError, match="^model: expected"):
        _design(conj, model=1.0)
    alfano = cwpy.read_cdm(ALFANO)  # e = 0.012
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cwpy.LinearizationWarning)
        with pytest.raises(ValueError, match=r"^model: schweighart-sedwick .* e = 0.0119 >= "
                                             r"ECCENTRICITY_BOUND = 0.01 \(use model='auto'"):
            design_cam(alfano, VEHICLE, 1e-4, model="schweighart-sedwick")
        cw = design_cam(alfano, VEHICLE, 1e-4, model="cw", lead_time=(600.0, 2000.0), **SEARCH)
    assert cw.model == "CW" and "CW would err by" in cw.model_reason


def test_cam_trade_takes_the_model():
    conj = cwpy.read_cdm(SAMPLE)
    lead = 2000.0
    trade = cwpy.cam_trade(conj, VEHICLE, [lead], 1e-6, pc_margin=0.0,
                           model="schweighart-sedwick", **SEARCH)
    d = _design(conj, model="schweighart-sedwick", lead_time=(lead, lead))
    assert trade.designs[0].model == "SS"
    assert trade.propellant[0] == d.propellant
