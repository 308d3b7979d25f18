"""cwpy.maneuver: the Python API, the CLI, and the designed plan against CVODE."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

import cwpy
from cwpy import cli, evasion, scenarios

SC = scenarios.SCENARIOS["leo220"]
V = scenarios.vehicle("Marte 1M")


def _geometry():
    _, n = scenarios.orbit(SC)
    return scenarios.initial_state(SC), n


def test_min_propellant_burn_reaches_the_required_miss():
    x0, n = _geometry()
    d = cwpy.min_propellant_burn(x0, SC.tc, n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve, mdot_range=(0.01, 0.1), required_miss=1.0, hbr=(0.005, 0.0005), metric="tc")
    assert d.required_miss == pytest.approx(1.0055)
    assert d.miss_tc == pytest.approx(1.0055, rel=1e-10)
    assert d.propellant == pytest.approx(d.mdot * d.duration)
    assert 0.01 <= d.mdot <= 0.1 and d.start >= 0.0 and d.end <= SC.tc
    assert abs(np.linalg.norm(d.u) - 1.0) < 1e-14
    # the closed form of the designed burn (cwpy.propagate) gives the same miss
    r = cwpy.propagate(x0, SC.tc, n, burns=[d.burn()])
    assert np.linalg.norm(r[:3]) == pytest.approx(d.miss_tc, rel=1e-12)
    dd = d.to_dict()
    json.dumps(dd)
    assert dd["pc_before"] is None and dd["pc_after"] is None  # no covariance given


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without CVODE")
def test_designed_plan_matches_cvode():
    x0, n = _geometry()
    for direction in ("free", "along-track", "equal"):
        d = cwpy.min_propellant_burn(x0, SC.tc, n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve, mdot_range=(0.01, 0.1), required_miss=2.0, direction=direction, metric="tc")
        ref = cwpy.integrate(x0, [SC.tc], n, burns=[d.burn()])[0]
        # measured 2e-12 (CVODE at rtol 1e-13)
        assert np.linalg.norm(ref[:3]) == pytest.approx(d.miss_tc, rel=1e-9)


def test_gradient_matches_central_differences():
    x0, n = _geometry()
    args = (x0, SC.tc)
    kw = dict(n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve)
    s, dur, q = 100.0, 40.0, 0.05
    tc = dict(metric="tc")  # the gradient of |r(t_c)|
    d = cwpy.evaluate_burn(*args, start=s, duration=dur, mdot=q, **kw, **tc)
    h = 1e-3
    fd_s = (cwpy.evaluate_burn(*args, start=s + h, duration=dur, mdot=q, **kw, **tc).miss_tc -
            cwpy.evaluate_burn(*args, start=s - h, duration=dur, mdot=q, **kw, **tc).miss_tc) / (2 * h)
    fd_d = (cwpy.evaluate_burn(*args, start=s, duration=dur + h, mdot=q, **kw, **tc).miss_tc -
            cwpy.evaluate_burn(*args, start=s, duration=dur - h, mdot=q, **kw, **tc).miss_tc) / (2 * h)
    hq = 1e-6
    fd_q = (cwpy.evaluate_burn(*args, start=s, duration=dur, mdot=q + hq, **kw, **tc).miss_tc -
            cwpy.evaluate_burn(*args, start=s, duration=dur, mdot=q - hq, **kw, **tc).miss_tc) / (2 * hq)
    assert d.dmiss_dstart == pytest.approx(fd_s, rel=1e-5)
    assert d.dmiss_dduration == pytest.approx(fd_d, rel=1e-6)
    assert d.dmiss_dmdot == pytest.approx(fd_q, rel=1e-6)


def test_optimal_direction_and_single_axis():
    x0, n = _geometry()
    M = cwpy.burn_response(SC.tc, n=n, start=0.0, duration=SC.tc, m0=V.m0, mdot=0.029)[0]
    G = SC.ve * M[:3]
    u, best = cwpy.optimal_direction(np.zeros(3), G)
    assert best == pytest.approx(np.linalg.svd(G, compute_uv=False)[0], rel=1e-13)
    _, eq = cwpy.optimal_direction(np.zeros(3), G, "equal")
    assert eq == pytest.approx(np.linalg.norm(G @ cwpy.equal_components_direction()), rel=1e-14)
    for name, k in (("radial", 0), ("along-track", 1), ("normal", 2)):
        ua, m = cwpy.optimal_direction(np.zeros(3), G, name)
        assert abs(ua[k]) == 1.0 and m == pytest.approx(np.linalg.norm(G[:, k]), rel=1e-15)


def test_max_min_direction():
    x0, n = _geometry()
    q = 0.5 * math.pi / n
    u, dist, t = cwpy.max_min_direction(x0, (SC.tc - q, SC.tc + q), n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve, start=0.0, duration=300.0, mdot=0.05)
    assert SC.tc - q <= t <= SC.tc + q
    assert abs(np.linalg.norm(u) - 1.0) < 1e-12
    b = cwpy.LinearMassBurn(m0=V.m0, mdot=0.05, ve=SC.ve * u, on="chief", duration=300.0,
                            dry_mass=V.dry_mass)
    _, d_ca = cwpy.closest_approach(cwpy.propagate(x0, 300.0, n, burns=[b]), SC.tc - q - 300.0, SC.tc + q - 300.0, n=n)
    assert d_ca == pytest.approx(dist, rel=1e-12)


def test_pareto_front_is_monotone_and_marks_unreachable():
    x0, n = _geometry()
    front = cwpy.pareto_front(x0, SC.tc, n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve, mdot_range=0.029, misses=[0.1, 1.0, 10.0, 1e4], metric="tc")
    p = front.propellant
    # contract change of issue 13: an unreachable miss is flagged, and carries the whole budget
    assert np.all(np.diff(p[:3]) > 0.0) and front.feasible.tolist() == [True, True, True, False]
    assert p[3] == V.m0 - V.dry_mass and np.all(np.isfinite(p))


def test_errors_name_the_parameter():
    x0, n = _geometry()
    base = dict(x0=x0, n=n, tc=SC.tc, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve,
                mdot_range=(0.01, 0.1), required_miss=1.0)
    with pytest.raises(ValueError, match="^required: the required miss is unreachable"):
        cwpy.min_propellant_burn(**{**base, "required_miss": 1e4})
    with pytest.raises(ValueError, match="^dry_mass:"):
        cwpy.min_propellant_burn(**{**base, "dry_mass": 0.0})
    with pytest.raises(ValueError, match="^mdot_max:"):
        cwpy.min_propellant_burn(**{**base, "mdot_range": (0.1, 0.01)})
    with pytest.raises(ValueError, match="^direction:"):
        cwpy.min_propellant_burn(**{**base, "direction": "diagonal"})
    with pytest.raises(ValueError, match="^radii:"):
        cwpy.min_propellant_burn(**{**base, "hbr": (-1.0, 0.0)})
    with pytest.raises(ValueError, match="^required_miss:"):
        cwpy.min_propellant_burn(**{**base, "required_miss": -1.0})
    with pytest.raises(ValueError, match="^on:"):
        cwpy.min_propellant_burn(**{**base, "on": "both"})
    with pytest.raises(ValueError, match="^t_a, t_b:"):
        cwpy.max_min_direction(x0, (100.0, 200.0), n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve, start=0.0, duration=300.0, mdot=0.05)


def test_zero_requirement_needs_no_burn():
    x0, n = _geometry()
    d = cwpy.min_propellant_burn(x0, SC.tc, n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve, mdot_range=0.029, required_miss=0.0)
    assert d.propellant == 0.0 and d.burn() is None


def test_cli_design_json_smoke(capsys):
    assert cli.main(["design", "--json", "--pareto", "3", "--miss", "0.5",
                     "--metric", "encounter-plane"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["metric"] == "encounter-plane"
    assert r["design"]["miss_metric_km"] == pytest.approx(0.5055, rel=1e-9)
    assert r["design"]["d_closest_km"] == pytest.approx(0.5055, rel=1e-4)
    assert r["always_on_equal"]["propellant_kg"] == pytest.approx(0.029 * 2667.0)
    assert r["gain_optimal_vs_equal"] > 1.0
    assert 0.0 < r["propellant_saving_vs_always_on"] < 1.0
    assert len(r["pareto"]["miss_km"]) == 3
    pc = r["collision_probability"]
    assert 0.0 < pc["after"] < pc["before"] < 1.0
    if cwpy.HAS_CVODE:
        assert r["miss_tc_cvode_km"] == pytest.approx(r["design"]["miss_tc_km"], rel=1e-9)


def test_cli_design_csv_and_bad_option(capsys):
    assert cli.main(["design", "--csv", "--pareto", "2", "--direction", "along-track"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out[0] == "miss_km,propellant_free_kg,propellant_best_axis_kg,propellant_equal_kg"
    assert len(out) == 3
    assert cli.main(["design", "--mdot-min", "0.05", "--mdot-max", "0.01"]) == 2
    assert "--mdot-max" in capsys.readouterr().err


def test_collision_probability_before_and_after():
    """With a covariance, pc_before/after are the Foster Pc at the closest approaches. Checked
    against an independent route: pc_at_closest_approach propagates x0 and P0 itself, so for
    the coast it must agree with pc_before; after the burn, the state at the burn end (with its
    own STM-propagated covariance) coasts to the closest approach."""
    x0, n = _geometry()
    P0 = np.diag([0.01 ** 2] * 3 + [1e-5 ** 2] * 3)  # 10 m, 1 cm/s per axis at t = 0
    d = cwpy.min_propellant_burn(x0, SC.tc, n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve, mdot_range=0.029, required_miss=1.0, hbr=(0.005, 0.0005), P0=P0, metric="encounter-plane")
    t_cc, _ = evasion.closest_approach(x0, *d.window, n=n)
    before = cwpy.pc_at_closest_approach(x0, P0, t_cc, n=n, hbr=0.0055)
    assert d.pc_before == pytest.approx(before, rel=1e-13)  # measured 0 (same arithmetic)
    assert d.t_closest > d.end  # the closest approach is on the coast after the burn
    xe = cwpy.propagate(x0, d.end, n, burns=[d.burn()])
    after = cwpy.pc_at_closest_approach(xe, cwpy.propagate_covariance(P0, d.end, n), d.t_closest - d.end, n=n, hbr=0.0055)
    assert d.pc_after == pytest.approx(after, rel=1e-9)
    # 1 km of closest approach against ~0.2 km of position sigma at t_c (measured 5.2e-3 ->
    # 1.7e-7); with 10x larger sigmas a 1 km miss barely lowers Pc (5.3e-5 -> 4.8e-5)
    assert 0.0 <= d.pc_after < 1e-3 * d.pc_before
    with pytest.raises(ValueError, match="covariance: must have shape"):
        cwpy.min_propellant_burn(x0, SC.tc, n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve, mdot_range=0.029, required_miss=1.0, P0=np.eye(3))


def test_encounter_plane_metric_constrains_the_closest_approach():
    """leo220's relative velocity at t_c is along the orbit normal: a normal-axis burn moves
    r(t_c) by shifting the debris along its track, which leaves the closest approach ~0; the
    encounter-plane metric sees that (unreachable along the normal) and its designs keep the
    closest approach at the requirement."""
    x0, n = _geometry()
    args = (x0, SC.tc)
    kw = dict(n=n, m0=V.m0, dry_mass=V.dry_mass, ve=SC.ve, mdot_range=(0.01, 0.1), required_miss=1.0)
    at_tc = cwpy.min_propellant_burn(*args, **kw, direction="normal", metric="tc")
    assert at_tc.miss_tc == pytest.approx(1.0, rel=1e-10)
    assert at_tc.d_closest < 0.01  # measured 8e-4 km
    with pytest.raises(ValueError, match="^required: the required miss is unreachable"):
        cwpy.min_propellant_burn(*args, **kw, direction="normal", metric="encounter-plane")
    for direction in ("free", "along-track", "equal"):
        d = cwpy.min_propellant_burn(*args, **kw, direction=direction, metric="encounter-plane")
        assert d.miss_metric == pytest.approx(1.0, rel=1e-10)
        assert d.d_closest == pytest.approx(1.0, rel=1e-4)  # measured 1e-7 (short early burns)
    with pytest.raises(ValueError, match="^metric:"):
        cwpy.min_propellant_burn(*args, **kw, metric="b-plane")
