"""Eccentric chief orbits (cwpy.eccentric): Yamanaka-Ankersen STM against scipy's DOP853 on the
linearized eccentric equations (chief true anomaly integrated as a state: a formulation independent
of both the closed form and the C++ CVODE model), Kepler's equation against mpmath at 40 digits,
the CVODE reference through Python, broadcasting and error messages."""

import math

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import cwpy

MU = cwpy.MU_EARTH
A = 7000.0
N = cwpy.mean_motion(A)
PERIOD = 2 * math.pi / N


def scaled(x):
    """States with velocities in units of n km (both blocks weigh alike)."""
    y = np.array(x, dtype=float)
    y[..., 3:] /= N
    return y


def stm_by_scipy(e, nu0, times):
    """Phi(t) of x'' = 2 w y' + w' y + (w^2 + 2 mu/r^3) x, ... with nu' = h / r^2 integrated."""
    p = A * (1 - e) * (1 + e)
    h = math.sqrt(MU * p)

    def rhs(_t, y):
        nu = y[0]
        r = p / (1 + e * math.cos(nu))
        w = h / r**2
        rdot = math.sqrt(MU / p) * e * math.sin(nu)
        wdot = -2 * w * rdot / r
        k = MU / r**3
        phi = y[1:].reshape(6, 6)
        a = np.zeros((6, 6))
        a[0, 3] = a[1, 4] = a[2, 5] = 1
        a[3, 0], a[3, 1], a[3, 4] = w * w + 2 * k, wdot, 2 * w
        a[4, 0], a[4, 1], a[4, 3] = -wdot, w * w - k, -2 * w
        a[5, 2] = -k
        return np.concatenate(([w], (a @ phi).ravel()))

    y0 = np.concatenate(([nu0], np.eye(6).ravel()))
    sol = solve_ivp(rhs, (0, times[-1]), y0, method="DOP853", t_eval=times, rtol=1e-13, atol=1e-16)
    assert sol.success
    return sol.y[1:].T.reshape(-1, 6, 6)


def scaled_matrix(phi):
    d = np.diag([1, 1, 1, 1 / N, 1 / N, 1 / N])
    return d @ phi @ np.linalg.inv(d)


@pytest.mark.parametrize("e", [0.0, 0.1, 0.5, 0.7])
def test_ya_stm_matches_scipy(e):
    times = np.linspace(0.1, 2.0, 7) * PERIOD
    ref = stm_by_scipy(e, 0.8, times)
    ya = cwpy.ya_stm(times, n=N, e=e, nu0=0.8)
    err = max(np.abs(scaled_matrix(a) - scaled_matrix(b)).max() / np.abs(scaled_matrix(b)).max()
              for a, b in zip(ya, ref))
    assert err <= 1e-10  # measured 1.3e-12 (e = 0.7), 1.6e-14 (e = 0): DOP853's own error


def test_ya_stm_is_cw_at_zero_eccentricity():
    t = np.linspace(-3, 3, 13) * PERIOD
    ya = np.array([scaled_matrix(p) for p in cwpy.ya_stm(t, n=N, e=0.0, nu0=1.3)])
    cw = np.array([scaled_matrix(p) for p in cwpy.stm(t, n=N)])
    err = (np.abs(ya - cw).max(axis=(1, 2)) / np.abs(cw).max(axis=(1, 2))).max()
    assert err <= 1e-14  # measured 1.3e-15 (largest entry error / largest entry, scaled units)


def test_propagate_eccentric_broadcasts():
    rng = np.random.default_rng(3)
    x0 = rng.normal(size=(4, 6)) * [1, 1, 1, N, N, N]
    t = np.linspace(100, 4000, 4)
    out = cwpy.propagate_eccentric(x0, t, N, 0.3, 0.2)
    assert out.shape == (4, 6)
    for i in range(4):
        np.testing.assert_allclose(out[i], cwpy.ya_stm(t[i], n=N, e=0.3, nu0=0.2) @ x0[i], rtol=1e-14, atol=1e-14)
    assert cwpy.propagate_eccentric(x0[0], t, N, 0.3, 0.2).shape == (4, 6)
    assert cwpy.propagate_eccentric(x0[0], 10.0, N, 0.3, 0.2).shape == (6,)
    assert cwpy.ya_stm(np.zeros((2, 3)), n=N, e=0.3, nu0=0.2).shape == (2, 3, 6, 6)


@pytest.mark.parametrize("e", [0.0, 1e-9, 0.3, 0.7, 0.99, 0.999999])
def test_kepler_against_mpmath(e):
    mpmath.mp.dps = 40
    worst = 0.0
    for m in [1e-12, 1e-5, 0.01, 0.5, 1.5, 3.0, 3.14159, -2.0, 7.5, -20.0]:
        ecc = float(cwpy.eccentric_from_mean(m, e))
        red = math.remainder(m, 2 * math.pi)
        turns = mpmath.mpf(m) - mpmath.mpf(red)
        ex = mpmath.findroot(lambda x: x - mpmath.mpf(e) * mpmath.sin(x) - mpmath.mpf(red),
                             mpmath.mpf(red) + (e if red > 0 else -e) / 2 if abs(red) > 1e-3 else mpmath.mpf(red) / (1 - e))
        worst = max(worst, float(abs(mpmath.mpf(ecc) - turns - ex) / max(abs(ex), mpmath.mpf(1e-300))))
    assert worst <= 1e-14  # measured 2.4e-16 relative to E (the revolutions add rounding of 2 pi k)


def test_anomaly_round_trips_and_time():
    nu = np.linspace(-10, 10, 41)
    for e in (0.0, 0.4, 0.8):
        np.testing.assert_allclose(cwpy.true_from_mean(cwpy.mean_from_true(nu, e), e), nu, rtol=0, atol=1e-13)
        np.testing.assert_allclose(cwpy.true_from_eccentric(cwpy.eccentric_from_true(nu, e), e), nu, rtol=0, atol=1e-13)
        np.testing.assert_allclose(cwpy.mean_from_eccentric(cwpy.eccentric_from_mean(nu, e), e), nu, rtol=0, atol=1e-13)
    # a full period adds exactly 2 pi to the true anomaly
    assert cwpy.true_anomaly_at(PERIOD, n=N, e=0.6, nu0=0.4) == pytest.approx(0.4 + 2 * math.pi, abs=1e-12)
    assert cwpy.true_anomaly_at([0.5 * PERIOD], n=N, e=0.6, nu0=0.0).shape == (1,)


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without SUNDIALS")
@pytest.mark.parametrize("e", [0.1, 0.7])
def test_integrate_eccentric_linear_matches_ya(e):
    x0 = np.array([0.4, -1.0, 0.3, 2e-4, -3e-4, 1e-4])
    t = np.linspace(0.2, 3.0, 8) * PERIOD
    cv = cwpy.integrate_eccentric(x0, t, N, e, 2.0, rtol=3e-14)
    ya = cwpy.propagate_eccentric(x0, t, N, e, 2.0)
    err = (np.linalg.norm(scaled(cv - ya), axis=1) / np.linalg.norm(scaled(cv), axis=1)).max()
    assert err <= 1e-9  # measured 4.8e-11 (e = 0.7), 6.7e-13 (e = 0.1)


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without SUNDIALS")
def test_integrate_eccentric_nonlinear_linearization_error_scales():
    unit = np.array([0.6, -1.0, 0.3, 0.2 * N, -0.5 * N, 0.1 * N])
    t = np.linspace(0.25, 2.0, 8) * PERIOD
    ratios = []
    for s in (1e-3, 1e-2, 1e-1):
        x0 = s * unit
        cv = cwpy.integrate_eccentric(x0, t, N, 0.5, 0.5, model="nonlinear", rtol=3e-14,
                                      atol_position=1e-25, atol_velocity=1e-28)
        ya = cwpy.propagate_eccentric(x0, t, N, 0.5, 0.5)
        err = (np.linalg.norm(scaled(cv - ya), axis=1) / np.linalg.norm(scaled(cv), axis=1)).max()
        ratios.append(err / (s * np.linalg.norm(unit[:3]) / A))
    assert max(ratios) <= 1.2 * min(ratios)  # err / |rho| = C |rho| / a, measured C = 178 (e = 0.5)


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without SUNDIALS")
def test_integrate_eccentric_burns_at_zero_eccentricity_match_closed_form():
    x0 = np.array([0.5, -1.0, 0.2, 1e-4, 2e-4, -1e-4])
    burn = cwpy.ConstantAccelerationBurn([1e-6, -2e-6, 5e-7], on="deputy", start=300.0, duration=900.0)
    t = np.array([200.0, 800.0, 1200.0, 5000.0])
    cv = cwpy.integrate_eccentric(x0, t, N, 0.0, 0.3, burns=[burn])
    closed = cwpy.propagate(x0, t, N, burns=[burn])
    err = (np.linalg.norm(scaled(cv - closed), axis=1) / np.linalg.norm(scaled(closed), axis=1)).max()
    assert err <= 1e-11  # measured 1.9e-13


def test_bad_input_names_the_parameter():
    with pytest.raises(ValueError, match=r"^e: eccentricity must be finite and in \[0, 1\)$"):
        cwpy.ya_stm(1.0, n=N, e=1.0, nu0=0.0)
    with pytest.raises(ValueError, match=r"^nu0: true anomaly must be finite \(rad\)$"):
        cwpy.propagate_eccentric(np.ones(6), 1.0, N, 0.1, float("nan"))
    with pytest.raises(ValueError, match=r"^n: mean motion must be finite and > 0 \(rad/s\)$"):
        cwpy.ya_stm(1.0, n=-N, e=0.1, nu0=0.0)
    with pytest.raises(ValueError, match=r"^t: time must be finite \(s\)$"):
        cwpy.ya_stm([1.0, float("inf")], n=N, e=0.1, nu0=0.0)
    with pytest.raises(ValueError, match=r"^M: mean anomaly must be finite \(rad\)$"):
        cwpy.eccentric_from_mean(float("nan"), 0.1)
    with pytest.raises(ValueError, match=r"^e: eccentricity"):
        cwpy.true_from_mean(1.0, -0.5)
    with pytest.raises(TypeError, match=r"^x0: expected an array of shape \(\.\.\., 6\)$"):
        cwpy.propagate_eccentric(np.ones(5), 1.0, N, 0.1, 0.0)
    if cwpy.HAS_CVODE:
        with pytest.raises(ValueError, match=r"^model: unknown model 'cw' \(expected 'linear' or 'nonlinear'\)$"):
            cwpy.integrate_eccentric(np.ones(6), [1.0], N, 0.1, 0.0, model="cw")
        with pytest.raises(ValueError, match=r"^e: eccentricity must be finite and in \[0, 1\)$"):
            cwpy.integrate_eccentric(np.ones(6), [1.0], N, 1.5, 0.0)


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without SUNDIALS")
def test_integrate_eccentric_checks_semi_major_axis():
    with pytest.raises(ValueError, match=r"^a: semi-major axis inconsistent with n and mu"):
        cwpy.integrate_eccentric(np.ones(6), [1.0], N, 0.1, 0.0, a=8000.0)
    x0 = np.array([0.1, 0.2, 0.0, 0.0, 0.0, 0.0])
    same = cwpy.integrate_eccentric(x0, [100.0], N, 0.2, 0.0, model="nonlinear", a=A)
    np.testing.assert_allclose(same, cwpy.integrate_eccentric(x0, [100.0], N, 0.2, 0.0, model="nonlinear"),
                               rtol=1e-12, atol=1e-15)


BAD = [math.nan, math.inf, -math.inf]
NONFINITE_CALLS = [
    (lambda v: cwpy.ya_stm(1.0, n=v, e=0.1, nu0=0.0), "n: "),
    (lambda v: cwpy.ya_stm(1.0, n=N, e=v, nu0=0.0), "e: "),
    (lambda v: cwpy.ya_stm(1.0, n=N, e=0.1, nu0=v), "nu0: "),
    (lambda v: cwpy.ya_stm(v, n=N, e=0.1, nu0=0.0), "t: "),
    (lambda v: cwpy.propagate_eccentric([v, 0, 0, 0, 0, 0], 1.0, N, 0.1, 0.0), "x0: "),
    (lambda v: cwpy.true_anomaly_at(v, n=N, e=0.1, nu0=0.0), "t: "),
    (lambda v: cwpy.eccentric_from_mean(v, 0.1), "M: "),
    (lambda v: cwpy.mean_from_eccentric(v, 0.1), "E: "),
    (lambda v: cwpy.true_from_eccentric(v, 0.1), "E: "),
    (lambda v: cwpy.eccentric_from_true(v, 0.1), "nu: "),
    (lambda v: cwpy.mean_from_true(v, 0.1), "nu: "),
    (lambda v: cwpy.true_from_mean(0.3, v), "e: "),
]


@pytest.mark.parametrize("call,prefix", NONFINITE_CALLS)
@pytest.mark.parametrize("bad", BAD)
def test_non_finite_inputs_raise_value_error_naming_the_parameter(call, prefix, bad):
    with pytest.raises(ValueError, match="^" + prefix):
        call(bad)
