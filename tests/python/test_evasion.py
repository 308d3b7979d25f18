"""Evasive-maneuver evaluation (cwpy.evasion): closest approach with burns vs dense sampling,
window splitting, propellant, hard-body test, linearization checks."""
import math

import numpy as np
import pytest

import cwpy
from cwpy import evasion, scenarios, tables

SC = scenarios.SCENARIOS["leo220"]
R = scenarios.R_E + SC.altitude
N = cwpy.mean_motion(R, scenarios.MU)
X0 = scenarios.initial_state(SC)


def _dense_min(x0, n, t0, t1, burns, step=0.01):
    """Reference: sample at `step` s, then refine the best sample by golden section on the
    closed form (the bracket [t_k - step, t_k + step])."""
    ts = np.arange(t0, t1 + 0.5 * step, step)
    ts[-1] = min(ts[-1], t1)
    d = np.linalg.norm(cwpy.propagate(x0, ts, n, burns=burns)[:, :3], axis=1)
    k = int(np.argmin(d))
    a, b = ts[max(k - 1, 0)], ts[min(k + 1, len(ts) - 1)]
    f = lambda t: float(np.linalg.norm(cwpy.propagate(x0, t, n, burns=burns)[:3]))  # noqa: E731
    g = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(80):
        c, e = b - g * (b - a), a + g * (b - a)
        if f(c) <= f(e):
            b = e
        else:
            a = c
    tm = 0.5 * (a + b)
    return (tm, f(tm)) if f(tm) < d[k] else (float(ts[k]), float(d[k]))


def _plans():
    v = scenarios.vehicle("Marte 1M")
    ve = scenarios.exhaust_velocity(SC.ve)
    return [
        [scenarios.make_burn(SC, v)],                                                    # whole [0, t_c]
        [cwpy.LinearMassBurn(v.m0, 0.05, ve, "chief", start=2500.0, duration=150.0,
                             dry_mass=v.dry_mass)],                          # ends before t_c
        [cwpy.LinearMassBurn(v.m0, 0.5, ve, "chief", start=2600.0, dry_mass=v.dry_mass)],  # burnout
        [cwpy.ConstantAccelerationBurn([1e-5, -2e-5, 3e-5], "chief", start=2640.0, duration=20.0),
         cwpy.LinearMassBurn(v.m0, 0.2, -ve, "chief", start=2662.0, duration=10.0,
                             dry_mass=v.dry_mass)],                          # two arcs around t_c
    ]


@pytest.mark.parametrize("k", range(4))
def test_closest_approach_with_burns_vs_dense(k):
    burns = _plans()[k]
    t0, t1 = 2450.0, 2800.0
    t, d = evasion.closest_approach(X0, t0, t1, n=N, burns=burns)
    tr, dr = _dense_min(X0, N, t0, t1, burns)
    assert d <= dr + 1e-9                      # never worse than the refined dense reference
    assert d == pytest.approx(dr, abs=1e-8)
    assert t == pytest.approx(tr, abs=1e-3)
    assert np.linalg.norm(cwpy.propagate(X0, t, N, burns=burns)[:3]) == pytest.approx(d, rel=1e-12)


def test_closest_approach_random_plans(rng):
    n = cwpy.mean_motion(7000.0)
    for _ in range(6):
        x0 = np.r_[rng.uniform(-20, 20, 3), rng.uniform(-0.02, 0.02, 3)]
        s = rng.uniform(0.0, 800.0)
        b = cwpy.LinearMassBurn(500.0, rng.uniform(0.01, 0.3), rng.normal(size=3), "chief",
                                start=s, duration=rng.uniform(50.0, 1500.0), dry_mass=400.0)
        t, d = evasion.closest_approach(x0, 0.0, 3000.0, n=n, burns=[b])
        tr, dr = _dense_min(x0, n, 0.0, 3000.0, [b], step=0.05)
        assert d <= dr + 1e-9 and d == pytest.approx(dr, abs=1e-7)


def test_study_closest_approach_delegates():
    burns = _plans()[0]
    assert cwpy.closest_approach(X0, 2000.0, 3000.0, n=N, burns=burns) == \
        evasion.closest_approach(X0, 2000.0, 3000.0, n=N, burns=burns)
    # no burns: the exact coast method, collision at t_c
    t, d = cwpy.closest_approach(X0, 2000.0, 3000.0, n=N)
    assert d < 1e-9 and t == pytest.approx(SC.tc, abs=1e-3)
    assert evasion.closest_approach(X0, 2000.0, 3000.0, n=N) == (t, d)


def test_segments():
    b = cwpy.LinearMassBurn(780.0, 0.5, [0, 0, 1.0], "chief", start=100.0, dry_mass=650.0)
    assert b.end == pytest.approx(360.0)
    seg = evasion.segments([b], 0.0, 1000.0)
    assert seg == [(0.0, 100.0, False), (100.0, pytest.approx(360.0), True),
                   (pytest.approx(360.0), 1000.0, False)]
    assert evasion.segments([b], 150.0, 200.0) == [(150.0, 200.0, True)]


def test_evaluate_scenario():
    v = scenarios.vehicle("SOHO")
    b = scenarios.make_burn(SC, v)
    e = evasion.evaluate(X0, SC.tc, n=N, burns=[b], a=R, window=(2000.0, 3500.0), hbr=(0.005, 0.001))
    assert e.miss_tc_coast < 1e-9
    assert e.miss_tc == pytest.approx(tables.maneuver(SC, v, with_cvode=False)["r_tc"], rel=1e-12)
    assert e.d_closest < e.miss_tc and 2000.0 < e.t_closest < SC.tc  # closer before t_c
    assert e.d_closest_coast < 1e-9
    assert e.success and e.margin == pytest.approx(e.d_closest - 0.006)
    used = SC.mdot[v.name] * SC.tc
    assert e.propellant_used == pytest.approx(used)
    assert e.propellant_left == pytest.approx(v.propellant - used)
    assert e.mass_end == pytest.approx(v.m0 - used)
    # linearization checks over [0, t_c]: y_max stays the coasting Table 3 value at 220 km
    assert e.y_max == pytest.approx(1.35451, abs=2e-5)
    assert e.radial_ratio == pytest.approx(2 * e.y_max / R)
    assert e.range_ratio == pytest.approx((e.r_max / R) ** 2) and e.r_max > 1800.0
    d = e.to_dict()
    assert d["radii"] == [0.005, 0.001]


def test_evaluate_hard_body_failure_and_burnout():
    v = scenarios.vehicle("SCD-1")
    b = cwpy.LinearMassBurn(v.m0, 1.0, scenarios.exhaust_velocity(SC.ve), "chief", start=2660.0,
                            dry_mass=v.dry_mass)
    assert b.burns_out
    e = evasion.evaluate(X0, SC.tc, n=N, burns=[b], a=R, window=(2600.0, 2700.0), hbr=(50.0, 0.0))
    assert not e.success and e.margin < 0.0
    assert e.propellant_left == pytest.approx(0.0, abs=1e-9)
    assert e.propellant_used == pytest.approx(v.propellant)


def test_evaluate_no_mass_model():
    b = cwpy.ConstantAccelerationBurn([0, 0, 1e-5], "chief", start=0.0, duration=100.0)
    e = evasion.evaluate(X0, SC.tc, n=N, burns=[b], a=R)
    assert e.propellant_used is None and e.propellant_left is None


def test_errors_name_the_parameter():
    with pytest.raises(ValueError, match="t1"):
        evasion.closest_approach(X0, 10.0, 5.0, n=N)
    with pytest.raises(TypeError, match="x0"):
        evasion.closest_approach([1.0, 2.0], 0.0, 5.0, n=N)
    with pytest.raises(ValueError, match="radii"):
        evasion.evaluate(X0, SC.tc, n=N, burns=[], a=R, hbr=(-1.0, 0.0))
    with pytest.raises(ValueError, match="tc"):
        evasion.evaluate(X0, -1.0, n=N, burns=[], a=R)
    with pytest.raises(TypeError, match="burns"):
        evasion.closest_approach(X0, 0.0, 5.0, n=N, burns=[object()])
