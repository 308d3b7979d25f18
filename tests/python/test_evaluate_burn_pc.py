"""Regression (issue 12, item 6): ``evaluate_burn(P0=...)`` computed its Pc with a zero hard-body
radius and always raised "hbr: ..."; it now takes ``hbr`` like ``min_propellant_burn``.

Independent reference: the closest approach refined by a bounded scalar minimization of |r(t)|
over the window, the covariance mapped by scipy's matrix exponential of the CW system matrix
(not the closed-form STM), and the Pc as the 2D Gaussian integral over the hard-body disk in the
encounter plane by adaptive quadrature (scipy.integrate.dblquad, not Foster's series).
"""
import math

import numpy as np
import pytest

import cwpy

scipy = pytest.importorskip("scipy")
from scipy import integrate, linalg, optimize  # noqa: E402

N = math.sqrt(cwpy.MU_EARTH / 6778.0 ** 3)
TC = 1500.0
HBR = 0.02  # km


def _geometry():
    """Debris passing 30 m from the vehicle at TC (RSW), its covariance at t = 0."""
    x_tc = np.array([0.03, 0.0, 0.0, 0.0, -0.004, 0.003])
    x0 = cwpy.propagate(x_tc, -TC, n=N)
    P0 = np.diag([4e-4, 9e-4, 1e-4, 1e-10, 4e-10, 1e-10])  # km^2, km^2/s^2
    return x0, P0


def _system(n):
    a = np.zeros((6, 6))
    a[:3, 3:] = np.eye(3)
    a[3, 0], a[3, 4], a[4, 3], a[5, 2] = 3 * n * n, 2 * n, -2 * n, -n * n
    return a


def _pc_disk(r, v, cov, hbr):
    """2D Gaussian integral over the disk |m| <= hbr in the plane normal to v."""
    e3 = v / np.linalg.norm(v)
    e1 = np.cross(e3, [0.0, 0.0, 1.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(e3, e1)
    b = np.stack([e1, e2])
    m, c2 = b @ r, b @ cov @ b.T
    ci = np.linalg.inv(c2)
    k = 1.0 / (2 * math.pi * math.sqrt(np.linalg.det(c2)))

    def density(rho, phi):
        d = np.array([rho * math.cos(phi), rho * math.sin(phi)]) - m
        return k * math.exp(-0.5 * d @ ci @ d) * rho

    return integrate.dblquad(density, 0.0, 2 * math.pi, 0.0, hbr, epsabs=0, epsrel=1e-10)[0]


def test_evaluate_burn_with_P0_gives_the_pc():
    x0, P0 = _geometry()
    kw = dict(n=N, m0=800.0, dry_mass=700.0, ve=2.0, start=200.0, duration=60.0, mdot=0.05,
              direction="radial")
    d = cwpy.evaluate_burn(x0, TC, P0=P0, hbr=HBR, **kw)
    burns = [d.burn()] if hasattr(d, "burn") else []
    assert burns and burns[0] is not None
    w = d.window

    def dist(t, b):
        return float(np.linalg.norm(cwpy.propagate(x0, t, n=N, burns=b)[:3]))

    for b, pc in ((burns, d.pc_after), ([], d.pc_before)):
        ts = np.linspace(w[0], w[1], 2001)
        i = int(np.argmin([dist(t, b) for t in ts]))
        t_ca = optimize.minimize_scalar(lambda t: dist(t, b), bounds=(ts[max(i - 1, 0)],
                                        ts[min(i + 1, len(ts) - 1)]), method="bounded",
                                        options={"xatol": 1e-9}).x
        x = cwpy.propagate(x0, t_ca, n=N, burns=b)
        phi = linalg.expm(_system(N) * t_ca)
        cov = (phi @ P0 @ phi.T)[:3, :3]
        ref = _pc_disk(x[:3], x[3:], cov, HBR)
        print(f"pc {pc:.10e} ref {ref:.10e}")
        assert pc == pytest.approx(ref, rel=1e-6)
    assert d.pc_after < d.pc_before


def test_evaluate_burn_with_P0_and_no_hbr_names_hbr():
    x0, P0 = _geometry()
    with pytest.raises(ValueError, match="^hbr: the Pc with P0 needs"):
        cwpy.evaluate_burn(x0, TC, n=N, m0=800.0, dry_mass=700.0, ve=2.0, start=200.0,
                           duration=60.0, mdot=0.05, P0=P0)
