"""cwpy.design_cam / cam_trade (issue 12) on the public CDMs of tests/data/cdm.

Independent checks: the post-burn miss by propagating the back-mapped relative state through the
designed LinearMassBurn (cwpy.propagate), its Pc by cwpy.collision_probability (3D entry, its own
encounter plane); a brute-force grid over start, direction (sphere) and duration (bisection) with
the exact Pc; the impulsive limit against the first impulse of the CW two-impulse transfer
(cwpy.targeting_velocity); the CW-vs-Yamanaka-Ankersen error behind ECCENTRICITY_BOUND.
Tolerances are the measured errors (printed with -s) with a small factor.
"""

import json
import math
import warnings
from pathlib import Path

import numpy as np
import pytest

import cwpy
from cwpy import _core
from cwpy.cam import ECCENTRICITY_BOUND, Vehicle, cam_trade, design_cam

DATA = Path(__file__).resolve().parents[1] / "data" / "cdm"
CARA = sorted((DATA / "cara").glob("*_conj_*.cdm"))
ALFANO = DATA / "orekit" / "AlfanoTestCase01.cdm"
PC_MAX = 1e-4


def _vehicle(dry=900.0, mdot=(0.005, 0.05)):
    return Vehicle(m0=1000.0, dry_mass=dry, ve=2.2, mdot_range=mdot)


def _design(path, vehicle=None, **kw):
    # These tests check the linear optimizer against pc_max itself, so without the design margin
    # against the linearization (that margin is tested in truth, test_cam_truth.py).
    kw.setdefault("pc_margin", 0.0)
    conj = cwpy.read_cdm(path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cwpy.LinearizationWarning)
        return conj, design_cam(conj, vehicle or _vehicle(), kw.pop("pc_max", PC_MAX), **kw)


def _nominal(conj):
    rel = cwpy.conjunction.relative_state_rtn(conj.object1, conj.object2)
    x1 = conj.object1.inertial_state()
    omega = np.linalg.norm(np.cross(x1[:3], x1[3:])) / (x1[:3] @ x1[:3])
    return rel[:3], rel[3:], rel[3:] - np.cross([0.0, 0.0, omega], rel[:3])


def _fly_eccentric(x_tca, d, ecc, nu_tca):
    """The relative state at TCA after the design's burn in the linearized elliptic model."""
    w = d.window_before_tca
    x0 = cwpy.propagate_eccentric(x_tca, -w, d.n, ecc, nu_tca)
    nu0 = float(cwpy.true_anomaly_at(-w, n=d.n, e=ecc, nu0=nu_tca))
    return cwpy.integrate_eccentric(x0, [w], d.n, ecc, nu0, burns=[d.burn()])[0]


@pytest.mark.parametrize("path", CARA + [ALFANO], ids=lambda p: p.name[:24])
def test_feasible_designs_meet_the_requirement(path):
    conj, d = _design(path)
    assert d.feasible, d.reason
    assert d.pc_after <= PC_MAX
    assert d.miss_after >= d.hbr
    assert d.best_pc == d.pc_after
    r, v, v_rot = _nominal(conj)
    pc_ref = cwpy.conjunction_pc(conj).pc
    assert d.pc_before == pytest.approx(pc_ref, rel=1e-11)
    if d.duration == 0.0:
        assert d.pc_before <= PC_MAX and d.burn() is None
        return
    # The miss after the burn, flown independently: back-map [r, v_rot] by the window, propagate
    # it with the designed burn (cwpy.propagate, on the chief) to TCA, project on the plane.
    if d.model == "YA":  # eccentric object 1 (Alfano 1, e = 0.012): the linearized elliptic
        # equations, YA-mapped back and integrated by CVODE with the burn (cwpy.integrate_eccentric)
        _, ecc, nu, _ = cwpy.cam._chief_orbit(conj)
        x_tca = _fly_eccentric(np.concatenate([r, v_rot]), d, ecc, nu)
    else:
        x0 = cwpy.propagate(np.concatenate([r, v_rot]), -d.window_before_tca, n=d.n)
        x_tca = cwpy.propagate(x0, d.window_before_tca, n=d.n, burns=[d.burn()])
    e = v / np.linalg.norm(v)
    m_ref = x_tca[:3] - e * (e @ x_tca[:3])
    err = np.linalg.norm(m_ref - d.miss_vector_after) / np.linalg.norm(m_ref)
    pc3 = cwpy.collision_probability(x_tca[:3], v, cwpy.conjunction_pc(conj).covariance, d.hbr)
    print(f"{path.name[:24]}: miss {d.miss_before * 1e3:.1f} -> {d.miss_after * 1e3:.1f} m, "
          f"prop {d.propellant:.4g} kg, miss err {err:.2g}, pc {d.pc_after:.4e} vs {pc3:.4e}")
    assert err < 1e-8
    assert pc3 == pytest.approx(d.pc_after, rel=1e-6)
    assert d.start_before_tca - d.duration >= 60.0
    assert 600.0 <= d.start_before_tca <= d.window_before_tca
    assert d.delta_v == pytest.approx(2.2 * math.log(1000.0 / (1000.0 - d.propellant)), rel=1e-12)
    json.dumps(d.to_dict())


def test_model_and_reason():
    _, d = _design(CARA[0])
    assert d.model == "CW" and "< 0.01" in d.model_reason
    with pytest.warns(cwpy.LinearizationWarning):
        design_cam(cwpy.read_cdm(ALFANO), _vehicle())  # e = 0.012 (GEO, Alfano case 1)


def test_eccentricity_bound():
    """CW's impulse response Phi_rv vs Yamanaka-Ankersen over one orbit: ~2.43 e relative."""
    n = math.sqrt(cwpy.MU_EARTH / 7078.0 ** 3)
    t = np.linspace(600.0, 2.0 * math.pi / n, 40)
    cw_rv = cwpy.stm(t, n=n)[:, :3, 3:]
    worst = 0.0
    for nu0 in np.linspace(0.0, 2.0 * math.pi, 12, endpoint=False):
        ya_rv = cwpy.ya_stm(t, n=n, e=ECCENTRICITY_BOUND, nu0=nu0)[:, :3, 3:]
        err = (np.linalg.norm(ya_rv - cw_rv, ord=2, axis=(1, 2))
               / np.linalg.norm(ya_rv, ord=2, axis=(1, 2)))
        worst = max(worst, float(err.max()))
    print(f"CW vs YA Phi_rv at e = {ECCENTRICITY_BOUND}: {worst:.4f}")
    assert 2.3 * ECCENTRICITY_BOUND < worst < 2.5 * ECCENTRICITY_BOUND


def test_infeasible_cases_report_the_best_pc():
    conj, d = _design(CARA[2], _vehicle(dry=1000.0 - 1e-6))  # 1 mg of propellant
    assert not d.feasible
    assert "propellant" in d.reason
    assert d.infeasibility == cwpy.CamInfeasibility.PROPELLANT
    assert PC_MAX < d.best_pc <= d.pc_before
    assert d.burn() is None
    _, late = _design(CARA[2], lead_time=(60.5, 61.0), margin=60.0)
    assert not late.feasible and "time" in late.reason
    assert late.infeasibility == cwpy.CamInfeasibility.TIME
    assert PC_MAX < late.best_pc <= late.pc_before


def test_burn_ending_at_depletion():
    """A budget of exactly the propellant needed at a fixed start: the design burns it all; a
    budget 1e-6 smaller is infeasible, its best Pc just over pc_max (the burn to depletion)."""
    veh = _vehicle(mdot=(0.02, 0.02))
    _, first = _design(CARA[2], veh)
    lead = first.start_before_tca
    budget = Vehicle(1000.0, 1000.0 - first.propellant * (1 + 1e-9), 2.2, (0.02, 0.02))
    _, d = _design(CARA[2], budget, lead_time=(lead, lead))
    assert d.feasible and d.pc_after <= PC_MAX
    assert d.propellant <= budget.m0 - budget.dry_mass
    assert d.propellant == pytest.approx(budget.m0 - budget.dry_mass, rel=2e-9)
    short = Vehicle(1000.0, 1000.0 - first.propellant * (1 - 1e-6), 2.2, (0.02, 0.02))
    _, s = _design(CARA[2], short, lead_time=(lead, lead))
    assert not s.feasible and "propellant" in s.reason
    print(f"budget 1e-6 short: best Pc {s.best_pc:.8e}")
    assert PC_MAX < s.best_pc < PC_MAX * (1 + 1e-4)


def test_impulsive_limit_is_the_two_impulse_first_impulse():
    for path in CARA[:4]:
        conj, d = _design(path)
        imp = d.impulsive
        assert imp.feasible and imp.pc_after <= PC_MAX
        r, _, _ = _nominal(conj)
        # object 1's deviation goes from 0 at the impulse to r - r_after at TCA
        dv = cwpy.targeting_velocity(np.zeros(3), r - imp.position_after, imp.start_before_tca,
                                     n=d.n)
        err = np.linalg.norm(dv - imp.delta_v_vector) / imp.delta_v
        print(f"{path.name[:24]}: dv {imp.delta_v * 1e3:.5g} m/s, two-impulse err {err:.2g}, "
              f"finite/impulsive {d.delta_v / imp.delta_v:.6f}")
        assert err < 1e-9
        # the finite burn is barely longer than an impulse here: same delta-v to 1e-3
        assert d.delta_v == pytest.approx(imp.delta_v, rel=1e-3)


def test_design_beats_a_brute_force_grid():
    """Grid: 24 starts x 600 sphere directions, and per pair the shortest duration with
    Pc <= pc_max and miss >= HBR by bisection on the exact Pc (fixed mdot)."""
    path = CARA[3]
    mdot = 0.01
    conj, d = _design(path, _vehicle(mdot=(mdot, mdot)), lead_time=(600.0, 5400.0))
    assert d.feasible
    r, v, v_rot = _nominal(conj)
    cov = np.ascontiguousarray(cwpy.conjunction_pc(conj).covariance)
    k = 600
    i = np.arange(k) + 0.5
    z = 1.0 - 2.0 * i / k
    phi = math.pi * (3.0 - math.sqrt(5.0)) * i
    dirs = np.column_stack([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z])
    starts = np.linspace(600.0, 5400.0, 24)
    s_all = np.repeat(starts, k)
    u_all = np.tile(dirs, (len(starts), 1))
    lo = np.zeros(len(s_all))
    hi = np.full(len(s_all), 20.0 * d.duration)

    def ok(pairs, dur):
        pc, miss = _core.evaluate_cam_burns(r, v, v_rot, cov, d.hbr, d.n, 1000.0, 900.0, 2.2,
                                            PC_MAX, 60.0, "foster", s_all[pairs], dur,
                                            np.full(len(pairs), mdot), u_all[pairs])
        return (pc <= PC_MAX) & (miss >= d.hbr)

    every = np.arange(len(s_all))
    reach = ok(every, hi)
    # 40 bisection steps per pair (hi: shortest duration found that meets the requirement). A pair
    # whose lower end already exceeds the best hi cannot hold the grid's minimum (its hi stays
    # above its lo), so it is dropped: the minimum is the one of bisecting every pair, bit for bit.
    live = every[reach]
    for _ in range(40):
        live = live[lo[live] < hi[reach].min()]
        mid = 0.5 * (lo[live] + hi[live])
        good = ok(live, mid)
        hi[live] = np.where(good, mid, hi[live])
        lo[live] = np.where(good, lo[live], mid)
    grid_best = mdot * float(hi[reach].min())
    print(f"design {d.propellant:.6g} kg at {d.start_before_tca:.0f} s; grid best "
          f"{grid_best:.6g} kg at {s_all[reach][np.argmin(hi[reach])]:.0f} s "
          f"(ratio {d.propellant / grid_best:.5f})")
    assert d.propellant <= grid_best * (1.0 + 1e-6)
    # the grid's resolution (start step 209 s, direction spacing ~0.145 rad) costs it < 3 %
    assert d.propellant >= grid_best * 0.97


def test_trade_earlier_is_cheaper():
    conj = cwpy.read_cdm(CARA[2])
    leads = [700.0, 1500.0, 2900.0]
    t = cam_trade(conj, _vehicle(), leads)
    assert t.feasible.all()
    assert np.all(t.pc_after <= PC_MAX)
    assert t.propellant[2] < t.propellant[0]
    assert np.all(t.impulsive_delta_v <= t.delta_v * (1 + 1e-9))
    assert [row["lead_time_s"] for row in t.rows()] == leads
    json.dumps(t.to_dict())


@pytest.mark.parametrize("kwargs, name", [
    ({"pc_max": -1e-4}, "pc_max"), ({"pc_max": 1.0}, "pc_max"), ({"pc_max": 2.0}, "pc_max"),
    ({"margin": -1.0}, "margin"), ({"lead_time": (50.0, None)}, "lead_time"),
    ({"lead_time": (3000.0, 1000.0)}, "lead_time"), ({"direction": "sideways"}, "direction"),
    ({"direction": [0.0, 0.0, 0.0]}, "direction"), ({"hbr": -0.01}, "hbr"),
    ({"start_samples": 1}, "samples"), ({"bogus": 3}, "search"),
])
def test_bad_input_names_the_parameter(kwargs, name):
    conj = cwpy.read_cdm(CARA[0])
    pc_max = kwargs.pop("pc_max", PC_MAX)
    with pytest.raises(ValueError, match=f"^{name}"):
        design_cam(conj, _vehicle(), pc_max, **kwargs)


def test_vehicle_checks_and_constructors():
    with pytest.raises(ValueError, match="^dry_mass"):
        Vehicle(100.0, 100.0, 2.0, (0.1, 0.1))
    with pytest.raises(ValueError, match="^dry_mass"):
        Vehicle(100.0, 120.0, 2.0, (0.1, 0.1))
    v = Vehicle.from_isp(100.0, 80.0, 220.0, (0.01, 0.02))
    assert v.ve == pytest.approx(220.0 * 9.80665e-3, rel=1e-15)
    c = Vehicle.from_catalog("SCD-1")
    assert (c.m0, c.dry_mass, c.mdot_range) == (138.0, 115.0, (0.0048, 0.0048))


@pytest.mark.parametrize("direction", ["along-track", "best-axis", [0.0, 1.0, 0.2]])
def test_constrained_directions(direction):
    _, free = _design(CARA[2])
    _, d = _design(CARA[2], direction=direction)
    assert d.feasible and d.pc_after <= PC_MAX
    if isinstance(direction, str):
        assert np.count_nonzero(d.direction) == 1
    else:
        want = np.asarray(direction) / np.linalg.norm(direction)
        assert np.allclose(np.abs(d.direction @ want), 1.0, rtol=0, atol=1e-15)
    assert d.propellant >= free.propellant * (1 - 1e-9)  # free is the least
