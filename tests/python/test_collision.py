"""Collision velocity against the dissertation's closed formulas (32)-(34), in mpmath."""
import mpmath as mp
import numpy as np
import pytest

import cwpy

mp.mp.dps = 40


def dissertation_v0(x0, y0, z0, w, tc):
    """Eqs. (32)-(34), CW1960 frame, at 40 digits."""
    x0, y0, z0, w, tc = map(mp.mpf, (x0, y0, z0, w, tc))
    s, c, wt = mp.sin(w * tc), mp.cos(w * tc), w * tc
    xd = ((6 * y0 * (s - wt) - x0) * w * s + 2 * w * y0 * (4 - 3 * c) * (1 - c)) / (
        (4 * s - 3 * wt) * s + 4 * (1 - c) ** 2)
    yd = (2 * xd * (1 - c) - w * y0 * (4 - 3 * c)) / s
    zd = -z0 * w * c / s
    return np.array([float(xd), float(yd), float(zd)])


def test_against_dissertation(rng):
    w = cwpy.mean_motion(cwpy.R_EARTH_DISSERTATION + 220.0)
    worst = 0.0
    for _ in range(300):
        th, ph = rng.uniform(0, 2 * np.pi), rng.uniform(0, np.pi)
        r_d = 3.0 * np.array([np.sin(ph) * np.cos(th), np.sin(ph) * np.sin(th), np.cos(ph)])
        tc = rng.uniform(1200.0, 3000.0)
        v = cwpy.collision_velocity(cwpy.convert_frame(r_d, "cw1960", "rsw"), tc, w)
        got = cwpy.convert_frame(v, "rsw", "cw1960")
        ref = dissertation_v0(*r_d, w, tc)
        worst = max(worst, np.linalg.norm(got - ref) / np.linalg.norm(ref))
    assert worst <= 1e-14  # measured 8.9e-16


def test_batch_broadcasting(n_leo):
    r0 = np.array([[1.0, 2.0, 3.0], [0.5, -1.0, 0.2]])
    tc = np.array([[1500.0], [2500.0]])  # (2, 1) with (2,) -> (2, 2)
    v = cwpy.collision_velocity(r0, tc, n_leo)
    assert v.shape == (2, 2, 3)
    np.testing.assert_array_equal(v[1, 0], cwpy.collision_velocity(r0[0], 2500.0, n_leo))
    # the velocity really collides
    x = np.r_[r0[1], v[0, 1]]
    np.testing.assert_allclose(cwpy.propagate(x, 1500.0, n_leo)[:3], 0, atol=1e-13)


def test_singular_geometry_is_an_error(n_leo):
    half = np.pi / n_leo
    with pytest.raises(ValueError, match=r"^t: sin\(n t\) = 0"):
        cwpy.collision_velocity([1.0, 2.0, 3.0], half, n_leo)
    with pytest.raises(ValueError, match=r"\[at index 1\]"):
        cwpy.collision_velocity([1.0, 2.0, 3.0], [1000.0, 2 * half], n_leo)
    with pytest.raises(ValueError, match=r"^t: transfer time must be finite and non-zero"):
        cwpy.collision_velocity([1.0, 2.0, 3.0], 0.0, n_leo)
