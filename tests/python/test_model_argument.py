"""One model argument (docs/j2.md): every function that takes the mean motion ``n`` takes
``model=`` too. The Schweighart-Sedwick results are checked against independent computations
(scipy's expm of the SS system matrix, a tight DOP853 integration of the SS equations with the
thrust, dense sampling around the certified extrema), and ``SchweighartSedwick(j2=0)`` against the
CW result."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

import cwpy

RADIUS = 6378.137 + 400.0
SS = cwpy.SchweighartSedwick(RADIUS, np.radians(51.6))
CW0 = cwpy.SchweighartSedwick(RADIUS, np.radians(51.6), j2=0.0)
N = CW0.n
X0 = np.array([0.8, -1.5, 0.4, 3e-4, -1.2e-3, 6e-4])


def system_matrix(m) -> np.ndarray:
    """A of the SS equations (cw/schweighart_sedwick.hpp): x'' = 2 n c y' + (5 c^2 - 2) n^2 x,
    y'' = -2 n c x', z'' = -q^2 z."""
    n, c, q = m.n, m.c, m.cross_track_frequency
    a = np.zeros((6, 6))
    a[:3, 3:] = np.eye(3)
    a[3, 0] = (5.0 * c * c - 2.0) * n * n
    a[3, 4] = 2.0 * n * c
    a[4, 3] = -2.0 * n * c
    a[5, 2] = -q * q
    return a


def rel(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(b)))


# --- argument rules -----------------------------------------------------------------------------

def test_n_and_model_are_exclusive():
    with pytest.raises(ValueError, match=r"^n, model: "):
        cwpy.propagate(X0, 100.0, N, model=SS)
    with pytest.raises(ValueError, match=r"^n, model: "):
        cwpy.stm(100.0, n=N, model=SS)
    with pytest.raises(ValueError, match=r"^n, model: "):
        cwpy.closest_approach(X0, 0.0, 100.0, n=N, model=SS)
    with pytest.raises(TypeError, match=r"^n: "):
        cwpy.propagate(X0, 100.0)
    with pytest.raises(TypeError, match=r"^model: "):
        cwpy.propagate(X0, 100.0, model="ss")
    with pytest.raises(ValueError, match=r"^n: "):
        cwpy.ClohessyWiltshire(-1.0)


def test_clohessy_wiltshire_model_is_n():
    cw = cwpy.ClohessyWiltshire(N)
    t = np.linspace(-500.0, 3000.0, 7)
    assert np.array_equal(cwpy.propagate(X0, t, model=cw), cwpy.propagate(X0, t, N))
    assert np.array_equal(cwpy.stm(t, model=cw), cwpy.stm(t, n=N))
    assert cwpy.closest_approach(X0, 0.0, 3000.0, model=cw) == cwpy.closest_approach(X0, 0.0, 3000.0, n=N)


# --- propagate, stm, covariance -----------------------------------------------------------------

def test_stm_against_expm():
    t = np.array([[-900.0, 0.0, 10.0], [1500.0, 5400.0, 16000.0]])
    phi = cwpy.stm(t, model=SS)
    assert phi.shape == (2, 3, 6, 6)
    a = system_matrix(SS)
    for tt, p in zip(t.ravel(), phi.reshape(-1, 6, 6)):
        ref = expm(a * tt)
        # measured 3.2e-15 worst (expm's own error grows with |A t|; the C++ test checks against a
        # long-double exp(A t) at 8e-16)
        assert rel(p, ref) < 1e-13, tt


def test_propagate_and_covariance_against_expm():
    t = np.linspace(0.0, 3.0 * 5554.0, 5)
    x = cwpy.propagate(np.broadcast_to(X0, (5, 6)), t, model=SS)
    a = system_matrix(SS)
    ref = np.array([expm(a * tt) @ X0 for tt in t])
    assert rel(x, ref) < 1e-12  # measured 2.6e-14 (3 orbits; expm's error)
    p0 = np.diag([1e-2, 2e-2, 3e-2, 1e-8, 2e-8, 3e-8])
    cov = cwpy.propagate_covariance(p0, t, model=SS)
    refc = np.array([expm(a * tt) @ p0 @ expm(a * tt).T for tt in t])
    assert rel(cov, refc) < 1e-12  # measured 3.7e-14


def test_j2_zero_is_cw():
    t = np.linspace(-2000.0, 20000.0, 33)
    xs = np.broadcast_to(X0, (33, 6))
    # measured 0 (bit for bit) for the coast, the STM and the burn plan
    assert rel(cwpy.propagate(xs, t, model=CW0), cwpy.propagate(xs, t, N)) < 1e-15
    assert rel(cwpy.stm(t, model=CW0), cwpy.stm(t, n=N)) < 1e-15
    burn = cwpy.LinearMassBurn(m0=780.0, mdot=0.05, ve=[0.3, -1.0, 0.9], on="chief",
                               start=200.0, duration=600.0, dry_mass=700.0)
    x_ss = cwpy.propagate(X0, np.linspace(0.0, 4000.0, 9), model=CW0, burns=[burn])
    x_cw = cwpy.propagate(X0, np.linspace(0.0, 4000.0, 9), N, burns=[burn])
    assert rel(x_ss, x_cw) < 1e-14


# --- burn plans ---------------------------------------------------------------------------------

def _ss_thrust_ode(m, accel):
    a = system_matrix(m)
    return lambda t, x: a @ x + np.concatenate([np.zeros(3), accel(t)])


def test_burn_plan_against_integrated_ss_equations():
    lm = cwpy.LinearMassBurn(m0=780.0, mdot=0.05, ve=[0.3, -1.0, 0.9], on="chief",
                             start=300.0, duration=900.0, dry_mass=700.0)
    ex = cwpy.ExponentialMassBurn(chi=5.0, gamma=1e-3, ve=[-0.5, 0.2, 1.0], on="deputy",
                                  start=2500.0, duration=800.0)
    ca = cwpy.ConstantAccelerationBurn(accel=[1e-6, -2e-6, 5e-7], on="chief", start=4000.0,
                                       duration=500.0)
    ve_lm, ve_ex = np.array(lm.ve), np.array(ex.ve)

    def accel(t):
        if lm.start <= t < lm.end:
            return ve_lm * lm.mdot / (lm.m0 - lm.mdot * (t - lm.start))
        if ex.start <= t < ex.end:
            return -ve_ex * ex.gamma / (ex.chi * np.exp(ex.gamma * (t - ex.start)) + 1.0)
        if ca.start <= t < ca.end:
            return -np.array(ca.accel)
        return np.zeros(3)

    times = np.array([700.0, 1200.0, 3000.0, 4300.0, 6000.0])
    got = cwpy.propagate(X0, times, model=SS, burns=[lm, ex, ca])
    stops = sorted({0.0, lm.start, lm.end, ex.start, ex.end, ca.start, ca.end, *times})
    x, ref = X0.copy(), {}
    for a, b in zip(stops[:-1], stops[1:]):  # one integration per smooth piece
        sol = solve_ivp(_ss_thrust_ode(SS, accel), (a, b), x, method="DOP853", rtol=1e-12,
                        atol=1e-15)
        x = sol.y[:, -1]
        ref[b] = x
    refs = np.array([ref[t] for t in times])
    # measured 2.2e-12 (the integrator's tolerance); the closed forms themselves are checked
    # against mpmath quadrature in tests/cw/test_schweighart_sedwick_burns.cpp
    assert rel(got, refs) < 1e-10
    # and the J2 thrust really differs from CW's here (3.6e-4: the test is not vacuous)
    assert rel(cwpy.propagate(X0, times, N, burns=[lm, ex, ca]), refs) > 1e-4


# --- closest approach ---------------------------------------------------------------------------

#: A state whose closest approach, maximum range and maximum radial coordinate over three orbits
#: are all interior (the SS collision course of _collision_course below, velocity perturbed).
X1 = np.array([0.6, -1.8, 0.7, 5.73062947696232e-4, -1.4884319968891753e-3, 2.761052757866412e-4])


def _dense_min(m, t0, t1, count, burns=None):
    t = np.linspace(t0, t1, count)
    x = cwpy.propagate(np.broadcast_to(X1, (count, 6)), t, model=m, burns=burns)
    d = np.linalg.norm(x[:, :3], axis=1)
    return t[np.argmin(d)], float(d.min()), t[1] - t[0]


@pytest.mark.parametrize("t1", [14774.0, 3 * 5554.0])
def test_closest_approach_brackets_dense_sampling(t1):
    count = 100001
    t, d = cwpy.closest_approach(X1, 0.0, t1, model=SS)
    assert 0.0 < t < t1
    td, dd, h = _dense_min(SS, 0.0, t1, count)
    # certified: never above the dense minimum (to the rounding of the state), and within the
    # sampling error of it (a step of 0.17 s: measured 7e-8 relative; max range 1e-9)
    assert d <= dd * (1 + 1e-14)
    assert dd - d < 1e-6 * dd
    assert abs(t - td) <= h
    tt = np.linspace(0.0, t1, count)
    xs = cwpy.propagate(np.broadcast_to(X1, (count, 6)), tt, model=SS)
    ranges = np.linalg.norm(xs[:, :3], axis=1)
    tm, rm = cwpy.max_range(X1, 0.0, t1, model=SS)
    assert 0.0 < tm < t1
    assert rm >= ranges.max() * (1 - 1e-14) and rm - ranges.max() < 1e-6 * rm
    ty, ym = cwpy.max_radial(X1, 0.0, t1, model=SS)
    assert 0.0 < ty < t1
    assert ym >= xs[:, 0].max() - 1e-14 * abs(ym) and ym - xs[:, 0].max() < 1e-6 * abs(ym)


def test_closest_approach_with_burns_brackets_dense_sampling():
    # the closest approach falls inside the thrust arc (12799 s): the thrust-piece search
    burn = cwpy.LinearMassBurn(m0=780.0, mdot=1e-4, ve=[0.3, -1.0, 0.9], on="chief",
                               start=12000.0, duration=1500.0, dry_mass=700.0)
    t, d = cwpy.closest_approach(X1, 0.0, 16000.0, model=SS, burns=[burn])
    td, dd, h = _dense_min(SS, 0.0, 16000.0, 100001, burns=[burn])
    assert burn.start < t < burn.end  # dense minimum above it by 2.7e-8 relative (measured)
    assert d <= dd * (1 + 1e-14) and dd - d < 1e-6 * dd
    assert abs(t - td) <= h


def test_closest_approach_j2_zero_is_cw():
    for t1 in (700.0, 20000.0):
        a = cwpy.closest_approach(X1, 0.0, t1, model=CW0)
        b = cwpy.closest_approach(X1, 0.0, t1, n=N)
        assert abs(a[0] - b[0]) <= 1e-9 * t1 and abs(a[1] - b[1]) <= 1e-14 * b[1]


# --- maneuver design ----------------------------------------------------------------------------

VEHICLE = dict(m0=1000.0, dry_mass=900.0, ve=2.2, mdot_range=(0.005, 0.05))
TC = 2.3 * 5554.0  # not a half orbit: there the cross-track targeting is singular


def _collision_course(m):
    """A debris state that reaches the vehicle at TC under the model (SS targeting by its STM)."""
    r0 = np.array([0.6, -1.8, 0.7])
    phi = cwpy.stm(TC, model=m)
    return np.concatenate([r0, -np.linalg.solve(phi[:3, 3:], phi[:3, :3] @ r0)])


def test_min_propellant_burn_meets_the_requirement_under_ss():
    x0 = _collision_course(SS)
    assert np.linalg.norm(cwpy.propagate(x0, TC, model=SS)[:3]) < 1e-9
    d = cwpy.min_propellant_burn(x0, TC, model=SS, required_miss=0.5, **VEHICLE)
    assert d.burn() is not None and d.d_closest >= 0.5
    # independent: fly the burn with the SS burn plan and sample the window densely
    t = np.linspace(d.window[0], d.window[1], 20001)
    x = cwpy.propagate(np.broadcast_to(x0, (t.size, 6)), t, model=SS, burns=[d.burn()])
    dense = np.linalg.norm(x[:, :3], axis=1).min()
    assert d.d_closest <= dense + 1e-12 and dense - d.d_closest < 1e-6
    assert 0.5 <= dense < 0.5 * (1 + 1e-5)
    # the CW design for the same encounter misses the requirement under SS (not vacuous)
    dc = cwpy.min_propellant_burn(x0, TC, n=SS.n, required_miss=0.5, **VEHICLE)
    xc = cwpy.propagate(np.broadcast_to(x0, (t.size, 6)), t, model=SS,
                        burns=[dc.burn()] if dc.burn() is not None else None)
    assert abs(np.linalg.norm(xc[:, :3], axis=1).min() - 0.5) > 1e-3


def test_evaluate_burn_gradient_under_ss_matches_finite_differences():
    x0 = _collision_course(SS)
    kw = dict(model=SS, m0=1000.0, dry_mass=900.0, ve=2.2, direction=[0.3, -0.8, 0.5],
              metric="tc")
    s, dur, mdot = 3000.0, 400.0, 0.03
    d = cwpy.evaluate_burn(x0, TC, start=s, duration=dur, mdot=mdot, **kw)

    def miss(**p):
        q = dict(start=s, duration=dur, mdot=mdot)
        q.update(p)
        return cwpy.evaluate_burn(x0, TC, **q, **kw).miss_metric

    for name, h, grad in (("start", 1e-2, d.dmiss_dstart), ("duration", 1e-2, d.dmiss_dduration),
                          ("mdot", 1e-7, d.dmiss_dmdot)):
        v = {"start": s, "duration": dur, "mdot": mdot}[name]
        fd = (miss(**{name: v + h}) - miss(**{name: v - h})) / (2 * h)
        assert abs(fd - grad) <= 1e-8 * abs(grad), name  # measured 3e-11 relative


def test_min_propellant_burn_j2_zero_is_cw():
    x0 = _collision_course(CW0)
    a = cwpy.min_propellant_burn(x0, TC, model=CW0, required_miss=0.5, **VEHICLE)
    b = cwpy.min_propellant_burn(x0, TC, n=N, required_miss=0.5, **VEHICLE)
    # measured 0 (the same search on the same responses)
    assert abs(a.propellant - b.propellant) <= 1e-12 * b.propellant
    assert abs(a.d_closest - b.d_closest) <= 1e-14


# --- collision maps -----------------------------------------------------------------------------

def test_collision_case_under_ss_reaches_the_origin_and_brackets_dense_sampling():
    r0, tc = np.array([1.0, -2.0, 0.5]), 4000.0
    c = cwpy.collision.collision_case(r0, tc, model=SS)
    x0 = np.concatenate([r0, c.v0])
    t = np.linspace(0.0, tc, 40001)
    x = cwpy.propagate(np.broadcast_to(x0, (t.size, 6)), t, model=SS)
    assert np.linalg.norm(x[-1, :3]) < 1e-12  # the SS collision course
    ranges = np.linalg.norm(x[:, :3], axis=1)
    assert c.r_max >= ranges.max() * (1 - 1e-14) and c.r_max - ranges.max() < 1e-6 * c.r_max
    assert c.y_max >= x[:, 0].max() - 1e-14 and c.y_max - x[:, 0].max() < 1e-6 * abs(c.y_max)


def test_collision_map_under_ss_is_its_cases_and_j2_zero_is_cw():
    th, ph, tc = np.array([0.0, 120.0]), np.array([30.0, 100.0]), np.array([1500.0, 4000.0])
    m = cwpy.collision_map(1.0, th, ph, tc, model=SS, a=SS.radius, threads=1)
    for i, t_ in enumerate(th):
        for j, p_ in enumerate(ph):
            for k, c_ in enumerate(tc):
                case = cwpy.collision.collision_case(cwpy.collision.sphere_point(1.0, t_, p_), c_, model=SS)
                assert m.r_max[i, j, k] == case.r_max and m.v0[i, j, k] == case.speed
    m0 = cwpy.collision_map(1.0, th, ph, tc, model=CW0, a=SS.radius, threads=1)
    mc = cwpy.collision_map(1.0, th, ph, tc, N, SS.radius, threads=1)
    assert np.array_equal(m0.status, mc.status)
    # measured 1.4e-16 (the per-case SS scan against the CW grid engine)
    assert rel(m0.r_max, mc.r_max) < 1e-14 and rel(m0.v0_vec, mc.v0_vec) < 1e-14
    assert rel(m0.y_max, mc.y_max) < 1e-14
