"""The CVODE reference against the closed-form STM."""
import numpy as np
import pytest

import cwpy

pytestmark = pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without SUNDIALS CVODE")


@pytest.mark.parametrize("n", [1.2e-3, 7.2921e-5])
def test_cvode_matches_stm(n, rng):
    x0 = np.r_[rng.normal(size=3), n * rng.normal(size=3)]
    period = 2 * np.pi / n
    times = np.linspace(0.0, 3 * period, 31)[1:]
    ref = cwpy.propagate(x0, times, n)
    got = cwpy.integrate(x0, times, n)
    pos = np.linalg.norm(got[:, :3] - ref[:, :3], axis=1) / np.linalg.norm(ref[:, :3], axis=1)
    vel = np.linalg.norm(got[:, 3:] - ref[:, 3:], axis=1) / np.linalg.norm(ref[:, 3:], axis=1)
    assert max(pos.max(), vel.max()) <= 1e-10  # measured 4.4e-11 at the default rtol 1e-13
    back = cwpy.integrate(got[-1], [0.0], n, t0=times[-1])
    np.testing.assert_allclose(back[0], x0, rtol=1e-9, atol=1e-10 * np.abs(x0).max())


def test_cvode_bad_input():
    with pytest.raises(ValueError, match=r"^times:"):
        cwpy.integrate(np.zeros(6), [2.0, 1.0], 1e-3)
    with pytest.raises(ValueError, match=r"^method: unknown method"):
        cwpy.integrate(np.zeros(6), [1.0], 1e-3, method="rk4")
