"""Issue 15, the rest: Alfano's (2009) cases against the published Monte Carlo and 3D-Nc values, the
two-body truth of a subsample (flips of the linear hit decision), the Yamanaka-Ankersen Monte Carlo
against that truth at e = 0.05-0.2, and burns on a Dask LocalCluster."""

import numpy as np
import pytest

import cwpy
from cwpy import monte_carlo as mc

import alfano_2009

CASES = alfano_2009.load()
needs_cvode = pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without SUNDIALS CVODE")


def widened(res, margin):
    """The run's interval widened by a relative model margin."""
    lo, hi = res.interval
    return lo * (1.0 - margin), hi * (1.0 + margin)


# Model margins (relative), measured by bench/alfano_2009_table.py at 1e6 samples
# (docs/monte-carlo.md): our MC - CARA's two-body MC is -0.1 % to -1.2 % with CW about object 1 on
# cases 1-8 (case 2, GEO e = 0.012: -1.2 %; case 10, HEO: -1.7 %), and -0.15 % to +0.06 % with
# Yamanaka-Ankersen on cases 2 and 10 (our 99.9 % half-widths are 0.5-2.7 % there).
CW_MARGIN = 0.02
YA_MARGIN = 0.01


@pytest.mark.parametrize("k, with_3d", [(2, False), (4, True), (8, False)])
def test_alfano_slow_cases_cw_monte_carlo_and_3d_agree_with_cara(k, with_3d):
    # 2D off by -60 % (case 2), -33 % (4) and +5 % (8: inside 2e5 samples' interval).
    c = CASES[k]
    two_d = cwpy.conjunction_pc(c.conjunction)
    assert not two_d.valid
    assert two_d.pc == pytest.approx(c.cara_pc_2d, rel=1e-6)  # the same Foster value as CARA's
    res = cwpy.conjunction_monte_carlo_pc(c.conjunction, 200_000, window=c.window, seed=k)
    lo, hi = widened(res, CW_MARGIN)
    assert lo <= c.cara_pc_mc <= hi, (res, c.cara_pc_mc)
    if k != 8:  # the 2D value is outside the interval: that is what the flag says
        assert not res.interval[0] <= two_d.pc <= res.interval[1]
    if with_3d:  # ~2 s a case
        p3 = cwpy.conjunction_pc_3d(c.conjunction, window=c.window)
        assert lo <= p3.pc <= hi
        assert p3.pc == pytest.approx(c.cara_pc_3d, rel=CW_MARGIN)


def test_alfano_heo_case_needs_the_eccentric_model():
    # Case 10: HEO, e = 0.74: CW about object 1 gives 0.3598 [0.3562, 0.3633] (2e5 samples), off
    # CARA's 0.36405 by 1.2 %; Yamanaka-Ankersen about object 1's ellipse agrees.
    c = CASES[10]
    res = cwpy.conjunction_eccentric_monte_carlo_pc(c.conjunction, 50_000, window=c.window,
                                                    seed=10)
    lo, hi = widened(res, YA_MARGIN)
    assert lo <= c.cara_pc_mc <= hi, (res, c.cara_pc_mc)


@needs_cvode
def test_truth_subsample_counts_the_flips_of_the_cw_decision():
    # Alfano case 2 (GEO, 1.4 cm/s, HBR 4 m): 400 samples flown in the two-body truth.
    c = CASES[2]
    res = cwpy.conjunction_monte_carlo_pc(c.conjunction, 200, window=c.window, seed=0,
                                          truth_samples=200)
    t = res.truth
    assert t.samples == 200 and t.linear_hits == res.hits
    assert t.linear_hits - t.linear_only + t.truth_only == t.truth_hits
    # Independent check of the truth's decision: the same samples' inertial states flown one by
    # one with cwpy.reference_encounter.fly_encounter.
    from cwpy.reference_encounter import fly_encounter

    enc = _core_encounter(res, c)
    states = cwpy._core.monte_carlo_states(enc, 0, 0, 5)
    chief = c.conjunction.object1.inertial_state()
    for i, x in enumerate(states):
        deputy = cwpy.inertial.inertial_state_from_relative(chief, x)
        miss = fly_encounter(chief, deputy, c.window).nominal.miss
        assert miss == pytest.approx(t.truth_miss[i], rel=1e-9, abs=1e-12)


def _core_encounter(res, c):
    x0, cov, n, hbr, _ = mc.conjunction_encounter(c.conjunction, None, c.window)
    return cwpy._core.monte_carlo_encounter(x0, cov, c.window[0], c.window[1], n, hbr)


def eccentric_case(e):
    """A slow encounter at perigee of a chief of eccentricity e (a = 8000 km): mean miss 15 m,
    0.3 m/s, sigmas 40-120 m and 0.05 m/s, HBR 20 m; window +- 600 s."""
    a = 8000.0
    n = cwpy.mean_motion(a)
    x0 = np.array([0.012, -0.18, 0.009, 0.0, 0.0003, 0.0])
    p = np.diag([0.04 ** 2, 0.12 ** 2, 0.05 ** 2, 5e-5 ** 2, 5e-5 ** 2, 5e-5 ** 2])
    rp = a * (1 - e)
    vp = np.sqrt(cwpy.MU_EARTH * (1 + e) / rp)
    chief = np.array([rp, 0.0, 0.0, 0.0, vp, 0.0])
    return x0, p, n, chief


@needs_cvode
@pytest.mark.parametrize("e", [0.05, 0.2])
def test_yamanaka_ankersen_monte_carlo_against_the_two_body_truth(e):
    x0, p, n, chief = eccentric_case(e)
    window, hbr, k = (-600.0, 600.0), 0.02, 300
    res = cwpy.eccentric_monte_carlo_pc(x0, p, window, hbr, k, n=n, e=e, nu0=0.0, seed=1,
                                        truth_samples=k, chief=chief)
    t = res.truth
    assert t.truth_hits > 10  # 12 and 13
    assert t.flips == 0, t
    # The minimum ranges themselves, on 40 of the samples: Yamanaka-Ankersen on a 0.05 s grid is
    # within 3.6 mm of the truth (measured 3.3 and 3.6 mm, grid included); CW about the same
    # chief (n = its angular rate at perigee) is off by 3.9 m at e = 0.05 and 26 m at e = 0.2.
    enc = cwpy._core.monte_carlo_encounter(x0, p, window[0], window[1], n, hbr)
    states = cwpy._core.monte_carlo_states(enc, 1, 0, 40)
    grid = np.linspace(window[0], window[1], 24_001)
    ya = np.array([np.linalg.norm(cwpy.propagate_eccentric(s, grid, n=n, e=e, nu0=0.0)[:, :3],
                                  axis=1).min() for s in states])
    assert np.abs(ya - t.truth_miss[:40]).max() < 5e-6
    w = np.linalg.norm(np.cross(chief[:3], chief[3:])) / (chief[:3] @ chief[:3])
    cw = np.array([np.linalg.norm(cwpy.propagate(s, grid, w)[:, :3], axis=1).min()
                   for s in states])
    assert np.abs(cw - t.truth_miss[:40]).max() > 1e-3


def slow_case():
    """1 m/s pass at TCA (t = 0), miss 30 m radial / 10 m normal, sigmas 50/100/40 m and 0.1 m/s,
    HBR 20 m, LEO (7000 km)."""
    x0 = np.array([0.03, 0.0, 0.01, 0.0, 0.001, 0.0])
    p = np.diag([0.05 ** 2, 0.1 ** 2, 0.04 ** 2, 1e-8, 1e-8, 1e-8])
    return x0, p, cwpy.mean_motion(7000.0), 0.02


def test_eccentric_kernel_at_e0_decides_as_cw_with_the_same_draw():
    x0, p, n, hbr = slow_case()
    window = (-3000.0, 3000.0)
    cw_res = cwpy.monte_carlo_pc(x0, p, window, hbr, 20_000, n=n, seed=5)
    ya = cwpy.eccentric_monte_carlo_pc(x0, p, window, hbr, 20_000, n=n, e=0.0, nu0=0.0, seed=5)
    assert ya.hits == cw_res.hits  # both decisions are the exact continuous minimum's
    runs = [cwpy.eccentric_monte_carlo_pc(x0, p, window, hbr, 6_000, n=n, e=0.1, nu0=1.0, seed=2,
                                          threads=t, chunk_size=c)
            for t, c in ((1, 6_000), (2, 1_000), (None, 2_501))]
    assert len({r.hits for r in runs}) == 1


def test_eccentric_errors_name_their_parameter():
    x0, p, n, hbr = slow_case()
    with pytest.raises(ValueError, match="^e:"):
        cwpy.eccentric_monte_carlo_pc(x0, p, (-10.0, 10.0), hbr, 10, n=n, e=1.0, nu0=0.0)
    with pytest.raises(ValueError, match="^window: the mean trajectory"):
        cwpy.eccentric_monte_carlo_pc(x0, p, (100.0, 200.0), hbr, 10, n=n, e=0.1, nu0=0.0)
    with pytest.raises(ValueError, match="^hbr:"):
        cwpy.eccentric_monte_carlo_pc(x0, p, (-10.0, 10.0), -1.0, 10, n=n, e=0.1, nu0=0.0)
    with pytest.raises(ValueError, match="^chief:"):
        cwpy.eccentric_monte_carlo_pc(x0, p, (-10.0, 10.0), hbr, 10, n=n, e=0.1, nu0=0.0,
                                      truth_samples=5)
    with pytest.raises(ValueError, match="^truth_samples:"):
        cwpy.monte_carlo_pc(x0, p, (-10.0, 10.0), hbr, 10, n=n, truth_samples=11)


def burn_case():
    """The slow case with a 20 s burn of the chief (object 1) 100 s after t = 0: the window
    (-500, 1500) s holds the TCA and the burn."""
    x0, p, n, hbr = slow_case()
    burn = cwpy.LinearMassBurn(m0=780.0, mdot=0.1, ve=[0.0, -1.0, 0.0], on="chief", start=100.0,
                               duration=20.0, dry_mass=650.0)
    return x0, p, n, hbr, (-500.0, 1500.0), [burn]


def test_burns_give_the_same_hits_on_1_and_2_threads():
    # (The 2-process LocalCluster run of the same burn is in test_monte_carlo.py's cluster test.)
    x0, p, n, hbr, window, burns = burn_case()
    one = cwpy.monte_carlo_pc(x0, p, window, hbr, 4_000, n=n, seed=9, burns=burns, threads=1)
    two = cwpy.monte_carlo_pc(x0, p, window, hbr, 4_000, n=n, seed=9, burns=burns, threads=2,
                              chunk_size=1_500)
    coast = cwpy.monte_carlo_pc(x0, p, window, hbr, 4_000, n=n, seed=9, threads=1)
    assert one.hits == two.hits
    assert one.hits != coast.hits  # the burn changes the outcome


@needs_cvode
def test_cli_pc_eccentric_with_truth(capsys):
    import json

    from cwpy.cli import main

    assert main(["pc", "--monte-carlo", "--eccentric", "--samples", "2e4", "--truth", "30",
                 "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["model"] == "yamanaka-ankersen" and out["truth_samples"] == 30
    assert out["interval"][0] <= out["pc_monte_carlo"] <= out["interval"][1]
    assert out["truth_flips"] == 0
