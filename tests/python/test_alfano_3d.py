"""The 3D Pc under every model (issue 15): Yamanaka-Ankersen and Schweighart-Sedwick reduce to CW
(e = 0, J2 = 0); about Alfano's (2009) HEO chief the Yamanaka-Ankersen 3D Pc agrees with the
Yamanaka-Ankersen Monte Carlo; and CARA's convention (entries over the window only, docs/monte-carlo.md,
"Alfano (2009) cases 1-12") reproduces CARA's published 3D-Nc on cases 9, 11 and 12."""

import numpy as np
import pytest

import cwpy

import alfano_2009

CASES = alfano_2009.load()

N = cwpy.mean_motion(7000.0)
X0 = np.array([0.03, 0.0, 0.01, 0.0, 0.001, 0.0])   # the slow 1 m/s pass of test_monte_carlo.py
P = np.diag([0.05 ** 2, 0.1 ** 2, 0.04 ** 2, 1e-8, 1e-8, 1e-8])
P[0, 1] = P[1, 0] = 0.3 * 0.05 * 0.1
WINDOW = (-1500.0, 1500.0)

# Relative agreement of our Yamanaka-Ankersen `entries` with CARA's Pc3D_Hall (measured: 1.6e-7 on
# case 10, 1.5e-6 on 9, 4.2e-6 on 11, 1.7e-5 on 12; bench/alfano_2009_table.py), with a 3x margin.
MEASURED_CARA = {9: 5e-6, 10: 5e-7, 11: 1.5e-5, 12: 5e-5}


def test_eccentric_3d_at_e_0_and_ss_3d_at_j2_0_are_the_cw_3d():
    cw3 = cwpy.pc_3d(X0, P, WINDOW, 0.02, n=N)
    ya3 = cwpy.eccentric_pc_3d(X0, P, WINDOW, 0.02, n=N, e=0.0, nu0=0.7)
    ss = cwpy.SchweighartSedwick(7000.0, 0.9, j2=0.0)
    ss3 = cwpy.pc_3d(X0, P, WINDOW, 0.02, model=ss)
    assert cw3.converged and ya3.converged and ss3.converged
    # Different partitions of the time integral (the YA closest approach is sampled, the CW and SS
    # ones certified): equal to the quadrature error estimates.
    assert abs(ya3.entries - cw3.entries) <= cw3.error + ya3.error
    assert abs(ss3.entries - cw3.entries) <= cw3.error + ss3.error
    assert ya3.initial == pytest.approx(cw3.initial, rel=1e-9)
    assert cw3.nc == cw3.initial + cw3.entries
    with pytest.raises(ValueError, match="^n, model:"):
        cwpy.pc_3d(X0, P, WINDOW, 0.02, n=N, model=ss)
    with pytest.raises(ValueError, match="^e:"):
        cwpy.eccentric_pc_3d(X0, P, WINDOW, 0.02, n=N, e=1.0, nu0=0.0)


def test_alfano_heo_3d_needs_the_eccentric_model():
    # Case 10 (HEO, e = 0.74, +- 21600 s): the YA 3D Pc lies in the YA Monte Carlo's 99.9 %
    # interval and in CARA's (two-body, 1e8 samples, 95 %); the CW 3D (0.35749) in neither.
    c = CASES[10]
    ya3 = cwpy.conjunction_eccentric_pc_3d(c.conjunction, window=c.window)
    assert ya3.converged
    mc = cwpy.conjunction_eccentric_monte_carlo_pc(c.conjunction, 100_000, window=c.window, seed=0)
    assert mc.interval[0] <= ya3.pc <= mc.interval[1], (ya3, mc)
    assert c.cara_interval_95[0] <= ya3.pc <= c.cara_interval_95[1]
    assert ya3.pc == pytest.approx(c.cara_pc_3d, rel=MEASURED_CARA[10])
    cw3 = cwpy.conjunction_pc_3d(c.conjunction, window=c.window)
    assert not mc.interval[0] <= cw3.pc <= mc.interval[1]
    assert not c.cara_interval_95[0] <= cw3.pc <= c.cara_interval_95[1]


@pytest.mark.parametrize("k", [9, 11, 12])
def test_cara_counts_entries_only(k):
    # CARA's Pc3D_Hall integrates the entry rate alone, and its Monte Carlo drops the samples that
    # are inside the sphere at the window's start: with the window starting in dense probability
    # (case 9: P(inside at -10800 s) = 0.084, Alfano's instantaneous value; 11, 12: 0.002) that
    # is our `entries`, not our `nc`.
    c = CASES[k]
    p3 = cwpy.conjunction_eccentric_pc_3d(c.conjunction, window=c.window)
    assert p3.converged
    assert p3.entries == pytest.approx(c.cara_pc_3d, rel=MEASURED_CARA[k])
    assert not p3.nc == pytest.approx(c.cara_pc_3d, rel=0.1)
    if k == 9:  # ... while `nc` is Alfano's Monte Carlo, which counts every sample that is hit
        assert p3.initial == pytest.approx(0.08419863, rel=1e-3)  # his Table A9, at -10800 s
        assert p3.nc == pytest.approx(c.a09_pc_mc, rel=0.005)    # his 1e8 pairs: +- 0.3 %
