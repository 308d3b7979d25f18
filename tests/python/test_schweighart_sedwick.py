"""cwpy.schweighart_sedwick (the SS J2 model) and cwpy.reference.integrate_j2 (the J2 truth).

Independent references: numpy from the defining formulas, the CW functions at J2 = 0, scipy's
DOP853 integration of the SS equations with thrust, and the CVODE J2 truth (values measured by
tools/j2_validity.cpp, docs/j2_validity.md)."""

import math

import numpy as np
import pytest

import cwpy
from cwpy import _core
from cwpy.schweighart_sedwick import J2_EARTH, SchweighartSedwick

R_E = 6378.137
MU = 398600.4418


def _model(alt=400.0, inc_deg=51.6, j2=J2_EARTH):
    return SchweighartSedwick(R_E + alt, math.radians(inc_deg), j2=j2)


def test_model_frequencies_from_the_formulas():
    m = _model()
    r, i = R_E + 400.0, math.radians(51.6)
    n = math.sqrt(MU / r**3)
    s = 3 * J2_EARTH * R_E**2 / (8 * r**2) * (1 + 3 * math.cos(2 * i))
    c = math.sqrt(1 + s)
    assert m.n == pytest.approx(n, rel=1e-15)
    assert m.s == pytest.approx(s, rel=1e-14)
    assert m.in_plane_frequency == pytest.approx(n * math.sqrt(2 - c * c), rel=1e-13)
    assert m.cross_track_frequency == pytest.approx(
        n * c + 1.5 * n * J2_EARTH * (R_E / r) ** 2 * math.cos(i) ** 2, rel=1e-15)
    assert m.mean_motion == m.n


def test_invalid_model_raises_value_error_naming_the_parameter():
    with pytest.raises(ValueError, match="radius"):
        SchweighartSedwick(-1.0, 0.0)
    with pytest.raises(ValueError, match="j2"):
        SchweighartSedwick(7000.0, 0.0, j2=5.0)


def test_j2_zero_is_cw():
    m = _model(j2=0.0)
    t = np.array([1.0, 500.0, 5000.0])
    np.testing.assert_allclose(m.stm(t), cwpy.stm(t, n=m.n), rtol=0, atol=1e-12 * 5000)
    x0 = np.array([1.0, -2.0, 0.5, 1e-3, -2e-3, 5e-4])
    np.testing.assert_allclose(m.propagate(x0, t), cwpy.propagate(x0, t, m.n), rtol=1e-14, atol=1e-15)


def test_propagate_broadcasts_and_matches_the_stm():
    m = _model()
    rng = np.random.default_rng(3)
    x0 = rng.normal(size=(4, 3, 6)) * np.array([1, 1, 1, 1e-3, 1e-3, 1e-3])
    t = np.linspace(100.0, 20000.0, 3)  # broadcast against (4, 3)
    got = m.propagate(x0, t)
    assert got.shape == (4, 3, 6)
    want = np.einsum("...ij,...j->...i", m.stm(np.broadcast_to(t, (4, 3))), x0)
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-12)
    assert m.stm(3.0).shape == (6, 6)
    assert m.cross_track(np.zeros((2, 5)), 1e-5, 2e-5, 0.3).shape == (2, 5, 2)


def test_linear_mass_burn_against_scipy_integration_of_the_ss_equations():
    from scipy.integrate import solve_ivp

    m = _model(220.0, 28.5)
    n, c2, q = m.n, 1 + m.s, m.cross_track_frequency
    x0 = np.array([0.3, -1.0, 0.2, 1e-4, -2e-4, 3e-4])
    m0, mdot, ve = 780.0, 0.029, np.array([0.29, -0.29, 0.29])
    t_end = 2667.0

    def rhs(t, y):
        a = ve * mdot / (m0 - mdot * t)
        return [y[3], y[4], y[5],
                2 * n * math.sqrt(c2) * y[4] + (5 * c2 - 2) * n * n * y[0] + a[0],
                -2 * n * math.sqrt(c2) * y[3] + a[1], -q * q * y[2] + a[2]]

    sol = solve_ivp(rhs, (0.0, t_end), x0, method="DOP853", rtol=1e-12, atol=1e-15)
    want = sol.y[:, -1]
    got = m.linear_mass_propagate(x0, t_end, m0, mdot, ve)
    assert np.linalg.norm(got[:3] - want[:3]) <= 1e-9 * np.linalg.norm(want[:3])
    assert np.linalg.norm(got[3:] - want[3:]) <= 1e-9 * np.linalg.norm(want[3:])
    # constant acceleration: the mdot -> 0 limit of the same arc
    # (burnt fraction 2.7e-6: the acceleration changes by that much over the arc)
    lim = m.linear_mass_propagate(np.zeros(6), t_end, 1e6, 1e-3, ve)
    const = m.constant_acceleration_particular(t_end, ve * 1e-9)
    for blk in (slice(0, 3), slice(3, 6)):  # normwise per block (a component may nearly vanish)
        assert np.linalg.norm(lim[blk] - const[blk]) <= 1e-5 * np.linalg.norm(const[blk])


@pytest.mark.skipif(not _core.HAS_CVODE, reason="built without SUNDIALS")
def test_j2_truth_ss_beats_cw_on_an_equatorial_formation():
    # docs/j2_validity.md, initialization (C), 400 km, i = 0, d = 0.1 km: after one orbit
    # SS 5.1 mm, CW 1.08 m (the truth computed by CVODE, the models in closed form)
    m = _model(400.0, 0.0)
    n, d = m.n, 0.1
    x0 = np.array([0.6 * d, 0.0, 0.0, 0.0, -2 * n * m.c * 0.6 * d, 0.0])
    period = 2 * math.pi / n
    truth = cwpy.reference.integrate_j2(x0, [period], n, 0.0, rtol=1e-12,
                                        chief_speed=m.radius * n * m.c)[0]
    err_ss = np.linalg.norm(m.propagate(x0, period)[:3] - truth[:3])
    err_cw = np.linalg.norm(cwpy.propagate(x0, period, n)[:3] - truth[:3])
    assert err_ss < 1e-5  # km
    assert err_cw > 100 * err_ss
    with pytest.raises(ValueError, match="j2"):
        cwpy.reference.integrate_j2(x0, [period], n, 0.0, j2=float("nan"))
