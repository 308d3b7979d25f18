"""STM and propagation against scipy's matrix exponential (an independent method)."""
import numpy as np
import pytest
from scipy.linalg import expm

import cwpy


def cw_matrix(n):
    a = np.zeros((6, 6))
    a[0:3, 3:6] = np.eye(3)
    a[3, 0] = 3 * n * n
    a[3, 4] = 2 * n
    a[4, 3] = -2 * n
    a[5, 2] = -n * n
    return a


@pytest.mark.parametrize("n", [1.2e-3, 7.2921e-5])
@pytest.mark.parametrize("phase", [-7.0, -0.5, 1e-4, 0.3, 1.0, 3.1, 6.3, 20.0])
def test_stm_matches_expm(n, phase):
    t = phase / n
    ref = expm(cw_matrix(n) * t)
    d = np.diag([1, 1, 1, 1 / n, 1 / n, 1 / n])  # nondimensional: entries O(phase)
    got = cwpy.stm(t, n=n)
    err = np.linalg.norm(d @ (got - ref) @ np.linalg.inv(d)) / np.linalg.norm(d @ ref @ np.linalg.inv(d))
    assert err <= 1e-13  # measured 4.1e-14; the long-double expm of the C++ tests gives 1.8e-14


def test_stm_shapes_and_group_property(n_leo):
    t = np.linspace(-3000, 3000, 7)
    phis = cwpy.stm(t, n=n_leo)
    assert phis.shape == (7, 6, 6)
    assert cwpy.stm(t.reshape(7, 1), n=n_leo).shape == (7, 1, 6, 6)
    np.testing.assert_allclose(cwpy.stm(1000.0, n=n_leo) @ cwpy.stm(500.0, n=n_leo),
                               cwpy.stm(1500.0, n=n_leo), rtol=1e-13, atol=1e-13)
    np.testing.assert_array_equal(cwpy.stm(0.0, n=n_leo), np.eye(6))


def test_propagate_broadcasts_and_composes(rng, n_leo):
    x0 = np.r_[rng.normal(size=3), 1e-3 * rng.normal(size=3)]
    t = np.array([0.0, 100.0, 2000.0])
    x = cwpy.propagate(x0, t, n_leo)
    assert x.shape == (3, 6)
    np.testing.assert_array_equal(x[0], x0)
    # propagate(propagate(x, a), b) == propagate(x, a + b)
    np.testing.assert_allclose(cwpy.propagate(cwpy.propagate(x0, 700.0, n_leo), 1300.0, n_leo), x[2],
                               rtol=1e-13, atol=1e-16)
    batch = np.tile(x0, (4, 2, 1))
    assert cwpy.propagate(batch, 5.0, n_leo).shape == (4, 2, 6)
    # non-contiguous and float32 input are accepted
    xs = np.asfortranarray(np.tile(x0, (3, 1)))[::2]
    np.testing.assert_allclose(cwpy.propagate(xs, 10.0, n_leo)[0], cwpy.propagate(x0, 10.0, n_leo))
    assert cwpy.propagate(x0.astype(np.float32), 10.0, n_leo).dtype == np.float64


def test_covariance(rng, n_leo):
    l = np.tril(rng.normal(size=(6, 6))) * np.r_[1e-3, 1e-3, 1e-3, 1e-6, 1e-6, 1e-6][:, None]
    p0 = l @ l.T
    phi = expm(cw_matrix(n_leo) * 1234.0)
    np.testing.assert_allclose(cwpy.propagate_covariance(p0, 1234.0, n_leo), phi @ p0 @ phi.T,
                               rtol=1e-10, atol=1e-22)
    assert cwpy.propagate_covariance(p0, [1.0, 2.0], n_leo).shape == (2, 6, 6)


@pytest.mark.parametrize("bad_n", [0.0, -1e-3, float("nan"), float("inf")])
def test_bad_mean_motion(bad_n):
    with pytest.raises(ValueError, match=r"^n: mean motion must be finite and > 0"):
        cwpy.stm(1.0, n=bad_n)
    with pytest.raises(ValueError, match=r"^n:"):
        cwpy.propagate(np.zeros(6), 1.0, bad_n)


def test_bad_shapes_and_values(n_leo):
    with pytest.raises(TypeError, match=r"^x0:"):
        cwpy.propagate(np.zeros(5), 1.0, n_leo)
    with pytest.raises(ValueError, match=r"^t:"):
        cwpy.propagate(np.zeros((3, 6)), np.zeros(4), n_leo)
    with pytest.raises(ValueError, match=r"^t: time must be finite"):
        cwpy.stm([1.0, np.nan], n=n_leo)
    with pytest.raises(ValueError, match=r"^x0: state must be finite"):
        cwpy.propagate(np.full(6, np.inf), 1.0, n_leo)
    with pytest.raises(ValueError, match=r"^P0: covariance must be symmetric"):
        cwpy.propagate_covariance(np.triu(np.ones((6, 6))), 1.0, n_leo)
    with pytest.raises(ValueError, match=r"^a:"):
        cwpy.mean_motion(-1.0)
