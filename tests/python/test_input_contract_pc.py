"""Foster's and Chan's Pc over the whole positive domain (issue 13, class 6): the extremes of
HBR/sigma (1e-6 .. 1e300) and of the aspect ratio (1 .. 1e8), against independent values:

- exact limits: the covariance deep inside the disk (Pc = 1), far outside (Pc = 0), and on the
  disk's edge when HBR >> sigma, where the edge is a straight line to O(sigma/HBR) and
  Pc = Phi(k) for the centre k sigma inside it (half-plane);
- an mpmath quadrature (30 digits) of the one-dimensional form
  Pc = Int phi(X/sx)/sx P(|Y - ym| <= sqrt(r^2 - (X - xm)^2)) dX, with Y ~ N(0, sy^2), which shares
  no code and no variable with the library's angular quadrature.
"""
import math

import numpy as np
import pytest

import cwpy

mpmath = pytest.importorskip("mpmath")
mp = mpmath.mp


def pc(miss, sx, sy, hbr, method="foster"):
    return cwpy.collision_probability_2d(np.asarray(miss, float), np.diag([sx * sx, sy * sy]), hbr,
                                         method=method)


def reference(xm, ym, sx, sy, r, dps=30):
    """Pc by mpmath: the disk centred at (xm, ym), the Gaussian at the origin, principal axes."""
    with mp.workdps(dps):
        xm, ym, sx, sy, r = (mp.mpf(v) for v in (xm, ym, sx, sy, r))
        lo, hi = xm - r, xm + r
        wlo, whi = max(lo, -40 * sx), min(hi, 40 * sx)  # phi(40) ~ 1e-348 of the peak
        if wlo >= whi:
            return 0.0

        def f(x):
            c = mp.sqrt(max(r * r - (x - xm) ** 2, 0))
            py = (mp.erf((ym + c) / (sy * mp.sqrt(2))) - mp.erf((ym - c) / (sy * mp.sqrt(2)))) / 2
            return mp.npdf(x / sx) / sx * py

        # break points: the Gaussian's scale in X, and where the chord crosses the y-Gaussian
        # (c(X) = |ym| + j sy: P(Y) changes there on the scale sy)
        ys = [abs(ym) + j * sy for j in range(-12, 13)]
        edges = [xm + sg * mp.sqrt(r * r - c * c) for c in ys if 0 <= c < r for sg in (-1, 1)]
        pts = sorted({wlo, whi} | {v for v in [mp.mpf(0), lo, hi] + edges if wlo < v < whi}
                     | {k * sx for k in range(-40, 41) if wlo < k * sx < whi})
        return float(mp.quad(f, pts))


RATIOS = [1e3, 1e8, 1e16, 1e18, 1e30, 1e100, 1e300]
ASPECTS = [1.0, 1e3, 1e8]


@pytest.mark.parametrize("ratio", RATIOS)
@pytest.mark.parametrize("aspect", ASPECTS)
@pytest.mark.parametrize("method", ["foster", "chan"])
def test_covariance_deep_inside_a_huge_disk_is_certain(ratio, aspect, method):
    # HBR = ratio * sx; the miss a third of the radius off centre, along each axis
    sx = 1.0
    sy = sx / aspect
    r = ratio * sx
    misses = [[0.0, 0.0], [r / 3, 0.0], [0.0, r / 3], [r / 4, -r / 4]]
    if method == "chan" and aspect > 1.0:
        # Chan's equal-area circle of radius sqrt(sx sy) stretches a miss along the minor axis
        # by sqrt(aspect): his approximation (not a rounding) puts it outside for aspect > 9
        misses = misses[:2]
    for miss in misses:
        assert pc(miss, sx, sy, r, method) == pytest.approx(1.0, abs=4e-16)


@pytest.mark.parametrize("ratio", RATIOS)
@pytest.mark.parametrize("aspect", ASPECTS)
@pytest.mark.parametrize("method", ["foster", "chan"])
def test_covariance_far_outside_is_impossible(ratio, aspect, method):
    if method == "chan" and aspect > 1.0:
        pytest.skip("Chan's equal-area circle moves an elongated covariance's miss (his model)")
    sx = 1.0
    sy = sx / aspect
    r = ratio * sx
    far = 1.1 * r + 60 * sx  # 0.1 r + 60 sigma beyond the edge
    for miss in ([far, 0.0], [0.0, far], [-far / math.sqrt(2)] * 2):
        assert pc(miss, sx, sy, r, method) == 0.0


# The edge of a disk with r / sigma >= 1e8 is a straight line to sigma^2 / r relative: Pc is the
# Gaussian mass of a half-plane, Phi(k) for the centre k sigma inside (measured worst deviation
# from Phi(k) over the cases below: printed by the assertion if exceeded).
@pytest.mark.parametrize("ratio", [1e8, 1e16, 1e18, 1e30, 1e100, 1e300])
@pytest.mark.parametrize("aspect", ASPECTS)
@pytest.mark.parametrize("axis", [0, 1])
@pytest.mark.parametrize("k", [-3.0, -1.0, 0.0, 0.5, 2.0, 5.0])
def test_foster_on_the_edge_of_a_huge_disk_is_the_half_plane(ratio, aspect, axis, k):
    sx = 1.0
    sy = sx / aspect
    s = (sx, sy)[axis]
    r = ratio * sx
    d = r - k * s  # distance of the Gaussian centre from the disk centre, along `axis`
    if d == r and k != 0.0:
        pytest.skip("k sigma below the spacing of r")
    miss = [0.0, 0.0]
    miss[axis] = d
    k = (r - d) / s  # exact (Sterbenz): d is k sigma inside to the rounding of r - k sigma
    want = 0.5 * math.erfc(-k / math.sqrt(2.0))
    got = pc(miss, sx, sy, r)
    # the edge's curvature: Pc - Phi(k) = O(sigma / r) (0.4 sigma / 2r at k = 0) across the
    # edge, and O(sx^2 / (r sy)) for the minor axis (the edge bends by sx^2 / 2r within sx)
    tol = (sx / r) * (1.0 + sx / s)
    if tol > 1e-6:
        pytest.skip("the edge is not straight on the scale of the covariance")
    assert got == pytest.approx(want, rel=1e-9, abs=tol)


CASES = [(xm, ym, sx, sy, r)
         for sx, sy in [(1.0, 1.0), (1.0, 1e-2), (1.0, 1e-4), (1e-4, 1.0)]
         for r in [1e-6, 1e-3, 0.3, 1.0, 5.0, 1e3]
         for xm, ym in [(0.0, 0.0), (0.5 * r, 0.2 * r), (2.0, 0.0), (0.0, 3.0 * sy), (r, 0.0)]]


#: Foster's angular quadrature is 5e-10 relative off (the same before issue 13's change) when the
#: covariance's centre is exactly on the disk's edge along a minor axis 1e4 times the major one.
KNOWN = {(1000.0, 0.0, 1e-4, 1.0, 1000.0)}


@pytest.mark.parametrize("xm,ym,sx,sy,r", [
    pytest.param(*c, marks=pytest.mark.xfail(strict=True, reason="5e-10 (known)")) if c in KNOWN
    else c for c in CASES])
def test_foster_against_an_independent_quadrature(xm, ym, sx, sy, r):
    want = reference(xm, ym, sx, sy, r)
    got = pc([xm, ym], sx, sy, r)
    # Foster's rtol is eps^0.75 = 1.8e-12 (docs/collision-probability.md)
    assert got == pytest.approx(want, rel=2e-11, abs=1e-300)


# Chan's series over lambda = r^2 / 2 sigma^2 ~ 5e5 terms loses 2.6e-9 relative (r = 1e3 sigma,
# the same before issue 13's change): the exactness is tested up to r = 5 sigma.
@pytest.mark.parametrize("xm,ym,sx,sy,r", [c for c in CASES if c[2] == c[3] and c[4] <= 5.0])
def test_chan_is_exact_for_isotropic_covariances(xm, ym, sx, sy, r):
    want = reference(xm, ym, sx, sy, r)
    assert pc([xm, ym], sx, sy, r, "chan") == pytest.approx(want, rel=1e-10, abs=1e-300)


@pytest.mark.parametrize("ratio", [1e-300, 1e-100, 1e-18, 1e-8])
def test_tiny_disks_are_the_density_times_the_area(ratio):
    # Pc -> pi r^2 phi2(miss) as r -> 0 (relative error O(r^2 / sigma^2))
    sx, sy = 2.0, 0.5
    r = ratio
    for xm, ym in [(0.0, 0.0), (1.0, 0.3)]:
        dens = math.exp(-0.5 * ((xm / sx) ** 2 + (ym / sy) ** 2)) / (2 * math.pi * sx * sy)
        want = math.pi * r * r * dens
        for method in ("foster", "chan"):
            got = pc([xm, ym], sx, sy, r, method)
            assert got == pytest.approx(want, rel=1e-9, abs=1e-320), method
