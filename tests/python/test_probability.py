"""cwpy.collision_probability & co.: published cases, independent integrals, broadcasting, errors.

Published values (see tests/cw/test_collision_probability.cpp for the full discussion):
  * Chan (2008) test cases in the encounter plane, exact Pc and Chan's series Pc to 4 digits, as
    transcribed in CS-SI/Orekit src/test/java/org/orekit/ssa/collision/shorttermencounter/
    probability/twod/{Patera2005Test,Chan1997Test}.java.
  * NASA CARA Analysis Tools, DistributedMatlab/ProbabilityOfCollision/UnitTests/
    PcCircle_UnitTest.m, Omitron case 2 (16 digits; CARA's miss convention |r|).
Independent values: scipy.integrate.dblquad of the 2D Gaussian density over the disk (a third
route: Cartesian, no principal axes, no erf), where its ~1e-10 accuracy suffices.
"""

import math

import numpy as np
import pytest
from scipy import integrate

import cwpy

# (xm, ym, sigma_x, sigma_y, R, exact, chan), 4 printed digits; Chan case 1's exact value is
# printed one unit low (9.741e-3; mpmath 9.7415116e-3) and is left out here.
CHAN_CASES = [
    (10, 0, 25, 50, 5, 9.181e-3, 9.189e-3),
    (0, 10, 25, 75, 5, 6.571e-3, 6.586e-3),
    (10, 0, 25, 75, 5, 6.125e-3, 6.135e-3),
    (0, 1000, 1000, 3000, 10, 1.577e-5, 1.577e-5),
    (1000, 0, 1000, 3000, 10, 1.011e-5, 1.011e-5),
    (0, 10000, 1000, 3000, 10, 6.443e-8, 6.443e-8),
    (10000, 0, 1000, 3000, 10, 3.219e-27, 3.216e-27),
    (0, 10000, 1000, 10000, 10, 3.033e-6, 3.033e-6),
    (10000, 0, 1000, 10000, 10, 9.656e-28, 9.645e-28),
    (0, 5000, 1000, 3000, 50, 1.039e-4, 1.039e-4),
    (5000, 0, 1000, 3000, 50, 1.564e-9, 1.556e-9),
]


def rounds_to(value, printed, digits=4):
    unit = 10.0 ** (math.floor(math.log10(abs(printed))) - digits + 1)
    return abs(value - printed) <= 0.5 * unit * (1 + 1e-9)


def test_chan_cases_to_printed_precision():
    xm, ym, sx, sy, r, exact, chan = np.array(CHAN_CASES).T
    miss = np.stack([xm, ym], axis=-1)
    cov = np.zeros((len(xm), 2, 2))
    cov[:, 0, 0], cov[:, 1, 1] = sx**2, sy**2
    foster = cwpy.collision_probability_2d(miss, cov, r)
    series = cwpy.collision_probability_2d(miss, cov, r, method="chan")
    assert foster.shape == (len(CHAN_CASES),)
    for f, c, e, ch in zip(foster, series, exact, chan):
        assert rounds_to(f, e), (f, e)
        assert rounds_to(c, ch), (c, ch)


def test_cara_omitron2_all_digits():
    r1 = np.array([-3239.128337196251, 2404.575152356222, 5703.228541709001])
    v1 = np.array([-3.745768373154199, 5.012339015927846, -4.231864565717194])
    r2 = np.array([-3239.138264917246, 2404.568320465936, 5703.235605231182])
    v2 = np.array([6.110192790100711, -1.767321407894830, 4.140369261741708])
    c1 = 1e-3 * np.array([[0.342072996423899, -0.412677096778269, 0.371500417511149],
                          [-0.412677096778269, 0.609905946319294, -0.540401385544286],
                          [0.371500417511149, -0.540401385544286, 0.521238634755377]])
    c2 = np.array([[0.028351300975134, -0.008204103437377, 0.019253747960155],
                   [-0.008204103437377, 0.002404377774847, -0.005586512197914],
                   [0.019253747960155, -0.005586512197914, 0.013289250260317]])
    r, v, c = r2 - r1, v2 - v1, c1 + c2
    # encounter plane basis, CARA's miss |r| (r is 1.4e-4 rad off the plane in this file)
    e3 = v / np.linalg.norm(v)
    rp = r - e3 * (e3 @ r)
    e1 = rp / np.linalg.norm(rp)
    e2 = np.cross(e3, e1)
    basis = np.stack([e1, e2], axis=1)
    pc = cwpy.collision_probability_2d([np.linalg.norm(r), 0.0], basis.T @ c @ basis, 0.020)
    assert pc == pytest.approx(1.807363058494765e-01, rel=1e-13)  # measured 1.1e-15
    ours = cwpy.collision_probability(r, v, c, 0.020)
    assert ours == pytest.approx(pc, rel=1e-3) and ours != pc


def dblquad_pc(miss, cov, r):
    inv = np.linalg.inv(cov)
    norm = 1.0 / (2 * np.pi * math.sqrt(np.linalg.det(cov)))
    mx, my = miss

    def density(y, x):
        d = np.array([x, y])
        return norm * math.exp(-0.5 * d @ inv @ d)

    value, _ = integrate.dblquad(density, mx - r, mx + r,
                                 lambda x: my - math.sqrt(max(r * r - (x - mx) ** 2, 0.0)),
                                 lambda x: my + math.sqrt(max(r * r - (x - mx) ** 2, 0.0)),
                                 epsabs=0, epsrel=1e-11)
    return value


@pytest.mark.parametrize("seed", range(6))
def test_against_dblquad(seed):
    rng = np.random.default_rng(seed)
    sx, sy = 10 ** rng.uniform(-0.5, 0.5, size=2)
    rot = rng.uniform(0, np.pi)
    q = np.array([[math.cos(rot), -math.sin(rot)], [math.sin(rot), math.cos(rot)]])
    cov = q @ np.diag([sx * sx, sy * sy]) @ q.T
    miss = rng.uniform(-2, 2, size=2)
    r = 10 ** rng.uniform(-1, 0.3)
    ref = dblquad_pc(miss, cov, r)
    assert cwpy.collision_probability_2d(miss, cov, r) == pytest.approx(ref, rel=1e-9)


def test_pc_at_closest_approach_matches_manual_propagation():
    n, t_ca = 0.0011, 900.0
    x_ca = np.array([0.012, 0.0, 0.009, 0.001, -0.01, 0.002])
    x0 = cwpy.stm(-t_ca, n=n) @ x_ca
    P0 = np.diag([1e-5, 4e-5, 1e-5, 1e-11, 1e-11, 1e-11])
    P0[0, 4] = P0[4, 0] = 5e-9
    phi = cwpy.stm(t_ca, n=n)
    x, P = phi @ x0, phi @ P0 @ phi.T
    direct = cwpy.collision_probability(x[:3], x[3:], P[:3, :3], 0.02)
    assert direct > 1e-3
    assert cwpy.pc_at_closest_approach(x0, P0, t_ca, n=n, hbr=0.02) == pytest.approx(direct, rel=1e-12)
    # batch: before/after a maneuver style call, several times at once
    out = cwpy.pc_at_closest_approach(x0, P0, [t_ca, t_ca + 50.0, t_ca - 50.0], n=n, hbr=0.02)
    assert out.shape == (3,) and out[0] == pytest.approx(direct, rel=1e-12)
    assert out[1] < out[0] and out[2] < out[0]  # away from TCA the pass is farther


def test_broadcasting_shapes():
    cov = np.eye(3) * 0.01
    r = np.zeros((4, 5, 3))
    r[..., 0] = np.linspace(0, 0.3, 5)
    out = cwpy.collision_probability(r, [0, 7, 0], cov, 0.02)
    assert out.shape == (4, 5)
    assert np.all(np.diff(out[0]) < 0)
    assert isinstance(cwpy.collision_probability([0.1, 0, 0], [0, 7, 0], cov, 0.02), float)
    with pytest.raises(TypeError, match="cov: expected an array of shape"):
        cwpy.collision_probability([0.1, 0, 0], [0, 7, 0], np.eye(2), 0.02)


@pytest.mark.parametrize("kwargs, message", [
    (dict(hbr=0.0), "hbr: hard-body radius must be finite and > 0"),
    (dict(hbr=np.inf), "hbr: hard-body radius must be finite and > 0"),
    (dict(v=[0, 0, 0]), "v: relative velocity must be finite and non-zero"),
    (dict(r=[np.nan, 0, 0]), "r: relative position must be finite"),
    (dict(cov=-np.eye(3)), "cov: covariance must be positive semi-definite"),
    (dict(cov=[[1, 0.5, 0], [0, 1, 0], [0, 0, 1]]), "cov: covariance must be finite and symmetric"),
    (dict(cov=np.diag([0.0, 1.0, 0.0])),
     "cov: covariance projected on the encounter plane must be positive definite"),
    (dict(method="patera"), "method: must be 'foster' or 'chan'"),
])
def test_bad_input_messages(kwargs, message):
    args = dict(r=[0.1, 0, 0], v=[0, 7, 0], cov=np.eye(3) * 0.01, hbr=0.02)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        cwpy.collision_probability(**args)


def test_bad_input_cw_helper():
    x0 = np.ones(6)
    with pytest.raises(ValueError, match="P0: relative covariance must be finite, symmetric"):
        cwpy.pc_at_closest_approach(x0, -np.eye(6), 10.0, n=0.001, hbr=0.02)
    with pytest.raises(ValueError, match="n: mean motion must be finite and > 0"):
        cwpy.pc_at_closest_approach(x0, np.eye(6), 10.0, n=0.0, hbr=0.02)
