"""Strategy II counts, Fig 19 debris elements, closest approach (cwpy.collision)."""
import time

import numpy as np
import pytest

import cwpy
from cwpy import collision

THETA = np.arange(0.0, 360.0 + 1e-9, 5.0)   # 73
PHI = np.arange(0.0, 180.0 + 1e-9, 5.0)     # 37
TC = np.arange(1200.0, 3000.0 + 1e-9, 5.0)  # 361


def _map(h, r0, threads=None):
    R = cwpy.R_EARTH_DISSERTATION + h
    return cwpy.collision_map(r0, THETA, PHI, TC, cwpy.mean_motion(R), R, threads=threads)


def test_grid_size():
    assert THETA.size * PHI.size * TC.size == 975061


def test_counts_220km():
    t0 = time.perf_counter()
    m = _map(220.0, 3.0)
    print(f"full grid: {time.perf_counter() - t0:.3f} s")
    assert m.v0.shape == (73, 37, 361)
    assert m.v0_vec.shape == (73, 37, 361, 3)
    assert np.all(m.status == 0)
    assert m.count(610.0) == 971849
    assert m.count(2000.0) == 975061
    assert m.count_fast(1.0, 2000.0) == 1606  # the text's other figure, 1601, is a typo
    assert np.all(m.range_ratio <= (2000.0 / 6598.0) ** 2)


@pytest.mark.parametrize("r0, within, fast", [(100.0, 943087, 21608), (300.0, 906009, 56886),
                                              (500.0, 871529, 103376)])
def test_counts_700km(r0, within, fast):
    m = _map(700.0, r0)
    assert m.count(2000.0) == within
    assert m.count_fast(1.0, 2000.0) == fast
    h = m.histogram([0.0, 1.0, 2.0, 3.0, np.inf])
    assert h.sum() == within
    assert h[1:].sum() == fast


def test_threads_bit_identical():
    R = cwpy.R_EARTH_DISSERTATION + 700.0
    args = (300.0, THETA[::4], PHI[::3], TC[::9], cwpy.mean_motion(R), R)
    a, b = cwpy.collision_map(*args, threads=1), cwpy.collision_map(*args, threads=2)
    for f in ("v0", "v0_vec", "r_max", "t_r_max", "y_max", "status"):
        assert np.array_equal(getattr(a, f), getattr(b, f), equal_nan=True)


def test_singular_cases_flagged():
    n = cwpy.mean_motion(7000.0)
    m = cwpy.collision_map(10.0, [0.0], [0.0, 30.0], [np.pi / n, 1000.0], n, 7000.0)
    assert m.status[0, 0, 0] == 3 and np.isnan(m.r_max[0, 0, 0])
    assert m.status[0, 0, 1] == 0 and np.isfinite(m.r_max[0, 0, 1])


def test_tables_3_4_y_max():
    for h, r0, th, ph, tc, y in [(220, 3, 27, 84, 2667, 1.35451), (700, 100, 50, 80, 2980, 75.44065),
                                 (700, 300, 300, 96, 2980, 44.50896),
                                 (700, 500, 108, 86, 2980, 474.36989)]:
        R = cwpy.R_EARTH_DISSERTATION + h
        c = collision.collision_case(collision.sphere_point(r0, th, ph), tc, cwpy.mean_motion(R))
        assert abs(c.y_max - y) < 2e-5


def _debris_elements(h, r0, th, ph, tc, **kw):
    a = cwpy.R_EARTH_DISSERTATION + h
    n = cwpy.mean_motion(a)
    r = collision.sphere_point(r0, th, ph)
    x0 = np.r_[r, cwpy.collision_velocity(r, tc, n)]
    pos = [cwpy.inertial_from_relative(cwpy.propagate(x0, t, n), t, a=a)[1][:3]
           for t in (1000.0, 1001.0, 1002.0)]
    v2 = cwpy.gibbs(*pos)
    return cwpy.orbital_elements(pos[1], v2, **kw)


def test_fig19_elements():
    el = _debris_elements(220.0, 3.0, 27.0, 84.0, 2667.0)
    assert el.a == pytest.approx(6479.6, abs=0.05)
    assert el.e == pytest.approx(0.06, abs=0.005)
    assert el.i == pytest.approx(15.6, abs=0.05)
    assert el.raan == pytest.approx(180.0, abs=0.5)
    assert el.argp == pytest.approx(94.0, abs=0.5)
    assert el.nu == pytest.approx(154.5, abs=0.05)


@pytest.mark.parametrize("r0, th, ph, printed", [
    (100.0, 50.0, 80.0, (7098.5, 0.005, 8.0, 180.0, 51.51, 172.0)),
    (300.0, 300.0, 96.0, (6916.54, 0.06, 14.0, 0.92, 65.0, 127.0)),
    (500.0, 108.0, 86.0, (7240.34, 0.03, 15.46, 179.6, 34.0, 156.0))])
def test_figs_25_27_arccos_convention(r0, th, ph, printed):
    """Figs 25-27 print bare arccos values: compare in that convention (a within 2 km)."""
    el = _debris_elements(700.0, r0, th, ph, 2980.0, arccos_principal=True)
    a, e, i, raan, argp, nu = printed
    assert el.a == pytest.approx(a, abs=2.0)
    assert el.e == pytest.approx(e, abs=0.005)
    assert el.i == pytest.approx(i, abs=0.2)
    assert el.raan == pytest.approx(raan, abs=0.5)
    assert el.argp == pytest.approx(argp, abs=0.5)
    assert el.nu == pytest.approx(nu, abs=0.5)


def test_closest_approach_vs_dense(rng):
    n = cwpy.mean_motion(7000.0)
    for _ in range(30):
        x0 = np.r_[rng.uniform(-50, 50, 3), rng.uniform(-0.05, 0.05, 3)]
        t1 = rng.uniform(1000.0, 12000.0)
        t, d = cwpy.closest_approach(x0, 0.0, t1, n=n)
        ts = np.linspace(0.0, t1, 200001)
        dense = np.linalg.norm(cwpy.propagate(x0, ts, n)[:, :3], axis=1)
        assert d <= dense.min() + 1e-9
        assert d >= dense.min() - 1e-4 * max(1.0, np.abs(dense).max()) * (t1 / 200000) ** 2
        assert np.linalg.norm(cwpy.propagate(x0, t, n)[:3]) == pytest.approx(d, rel=1e-12)
        tm, rm = cwpy.max_range(x0, 0.0, t1, n=n)
        assert rm >= dense.max() - 1e-9


def test_collision_is_closest_approach():
    n = cwpy.mean_motion(6598.0)
    r = collision.sphere_point(3.0, 27.0, 84.0)
    x0 = np.r_[r, cwpy.collision_velocity(r, 2667.0, n)]
    t, d = cwpy.closest_approach(x0, 0.0, 2667.0, n=n)
    assert d < 1e-9 and t == pytest.approx(2667.0, abs=1e-3)


def test_closest_approach_rejects_non_burns():
    # burns are supported (cwpy.evasion; tests/python/test_evasion.py); non-burn objects are not
    with pytest.raises(TypeError, match="burns"):
        cwpy.closest_approach(np.zeros(6) + 1.0, 0.0, 10.0, n=1e-3, burns=[object()])


def test_inertial_round_trip():
    chief, dep = cwpy.inertial_from_relative([1, 2, 3, 1e-3, 0, 2e-3], 500.0, a=7000.0, inc_deg=51.6, raan_deg=30.0, u0_deg=10.0)
    rel = cwpy.relative_state_from_inertial(chief, dep)
    np.testing.assert_allclose(rel, [1, 2, 3, 1e-3, 0, 2e-3], atol=1e-11)
    np.testing.assert_allclose(cwpy.relative_from_inertial(dep, 500.0, a=7000.0, inc_deg=51.6, raan_deg=30.0, u0_deg=10.0), rel, atol=1e-11)
    np.testing.assert_allclose(cwpy.inertial_state_from_relative(chief, rel), dep, atol=1e-9)


def test_gibbs_errors():
    with pytest.raises(ValueError, match="coplanar"):
        cwpy.gibbs([7000, 0, 0], [0, 7000, 0], [-7000, 0, 10])


def test_gibbs_with_a_subnormal_position_matches_mpmath():
    # r3 = (-5e-324, 0, 0) km: |r3|^2 and N.D underflow in double while v2 fits (the hypothesis
    # contract test found inf). Reference: the Gibbs formula in 50-digit mpmath, -2.0084524837497e164.
    v2 = cwpy.gibbs([7000.0, 0, 0], [0, 7000.0, 0], [-5e-324, 0, 0])
    np.testing.assert_allclose(v2, [0.0, -2.008452483749734e164, 0.0], rtol=1e-14, atol=0)
