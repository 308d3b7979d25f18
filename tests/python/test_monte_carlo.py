"""cwpy.monte_carlo_pc (issue 15): agreement with Foster's 2D Pc on a fast encounter, bit-identical
hit counts across threads, chunk sizes and Dask worker processes, the named errors, the progress
report, Clopper-Pearson against scipy, and the CLI."""

import json
import math

import numpy as np
import pytest
from sigint_child import sigint_default

import cwpy
from cwpy import monte_carlo as mc

N = cwpy.mean_motion(7000.0)


def fast_case():
    """At TCA (t = 0): miss (30 m radial, 10 m normal), 0.5 km/s along-track; window +- 10 s
    (+- 5 km of path against an along-track sigma of 100 m); velocity sigma 1 mm/s."""
    x0 = np.array([0.03, 0.0, 0.01, 0.0, 0.5, 0.0])
    p = np.zeros((6, 6))
    p[:3, :3] = [[0.05 ** 2, 0.3 * 0.05 * 0.1, 0.0],
                 [0.3 * 0.05 * 0.1, 0.1 ** 2, 0.0],
                 [0.0, 0.0, 0.04 ** 2]]
    p[3:, 3:] = np.eye(3) * 1e-6 ** 2
    return x0, p, (-10.0, 10.0), 0.02


def test_monte_carlo_agrees_with_foster_on_a_fast_encounter():
    x0, p, window, hbr = fast_case()
    foster = cwpy.collision_probability(x0[:3], x0[3:], p[:3, :3], hbr)
    res = cwpy.monte_carlo_pc(x0, p, window, hbr, 200_000, n=N, seed=1)
    assert res.samples == 200_000 and res.seed == 1
    assert res.pc == res.hits / res.samples
    lo, hi = res.interval
    assert lo <= foster <= hi, (foster, res)
    assert hi - lo < 0.1 * foster  # the interval is tight enough for the check to mean something
    assert (lo, hi) == mc.clopper_pearson(res.hits, res.samples, 0.999)


def test_hit_counts_are_identical_across_threads_and_chunks():
    x0, p, window, hbr = fast_case()
    runs = [cwpy.monte_carlo_pc(x0, p, window, hbr, 30_000, n=N, seed=7, threads=t, chunk_size=c)
            for t, c in ((1, 30_000), (2, 4096), (None, 10_001))]
    assert len({r.hits for r in runs}) == 1
    assert cwpy.monte_carlo_pc(x0, p, window, hbr, 30_000, n=N, seed=8).hits != runs[0].hits


def test_dask_local_cluster_gives_the_same_hits():
    distributed = pytest.importorskip("distributed")
    from test_monte_carlo_eccentric import burn_case

    x0, p, window, hbr = fast_case()
    one = cwpy.monte_carlo_pc(x0, p, window, hbr, 40_000, n=N, seed=3, threads=1)
    bx0, bp, bn, bhbr, bwindow, burns = burn_case()
    burned = cwpy.monte_carlo_pc(bx0, bp, bwindow, bhbr, 4_000, n=bn, seed=9, burns=burns,
                                 threads=1)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        res = cwpy.monte_carlo_pc(x0, p, window, hbr, 40_000, n=N, seed=3, client=client,
                                  chunk_size=5_000)
        res_burned = cwpy.monte_carlo_pc(bx0, bp, bwindow, bhbr, 4_000, n=bn, seed=9,
                                         burns=burns, client=client, chunk_size=1_000)
    assert res.hits == one.hits and res.interval == one.interval
    assert res_burned.hits == burned.hits  # burns go to the workers too


def test_states_have_the_requested_mean_and_covariance():
    x0, p, window, hbr = fast_case()
    res = cwpy.monte_carlo_pc(x0, p, window, hbr, 50_000, n=N, keep_states=True)
    s = res.states
    assert s.shape == (50_000, 6)
    sigma = np.sqrt(np.diag(p))
    # Sample mean within 5 standard errors; sample covariance within 5 of its standard errors
    # (var of s_ij ~ (p_ij^2 + p_ii p_jj) / m).
    assert np.all(np.abs(s.mean(axis=0) - x0) <= 5 * sigma / math.sqrt(len(s)))
    c = np.cov(s.T)
    se = np.sqrt((p ** 2 + np.outer(np.diag(p), np.diag(p))) / len(s))
    assert np.all(np.abs(c - p) <= 5 * se + 1e-30)


def test_bad_inputs_name_their_parameter():
    x0, p, window, hbr = fast_case()
    bad = p.copy()
    bad[0, 2] = bad[2, 0] = 2.0 * 0.05 * 0.04  # correlation 2
    with pytest.raises(ValueError, match="^covariance: not positive semi-definite"):
        cwpy.monte_carlo_pc(x0, bad, window, hbr, 100, n=N)
    with pytest.raises(ValueError, match="^hbr:"):
        cwpy.monte_carlo_pc(x0, p, window, -0.01, 100, n=N)
    with pytest.raises(ValueError, match="^window: the mean trajectory's closest approach"):
        cwpy.monte_carlo_pc(x0, p, (1.0, 10.0), hbr, 100, n=N)
    with pytest.raises(ValueError, match="^window:"):
        cwpy.monte_carlo_pc(x0, p, (1.0, 1.0), hbr, 100, n=N)
    with pytest.raises(ValueError, match="^samples:"):
        cwpy.monte_carlo_pc(x0, p, window, hbr, 0, n=N)
    with cwpy.limits.override(max_output_bytes=1e6):
        with pytest.raises(ValueError, match="^samples: keep_states needs"):
            cwpy.monte_carlo_pc(x0, p, window, hbr, 1_000_000, n=N, keep_states=True)
        # streaming (the default) is not bounded by the output memory
        assert cwpy.monte_carlo_pc(x0, p, window, hbr, 1_000_000 // 20, n=N).samples == 50_000


def test_progress_reports_every_chunk():
    x0, p, window, hbr = fast_case()
    seen = []
    res = cwpy.monte_carlo_pc(x0, p, window, hbr, 10_000, n=N, chunk_size=2_500,
                              progress=seen.append)
    assert [s.samples_done for s in seen] == [2_500, 5_000, 7_500, 10_000]
    last = seen[-1]
    assert last.hits == res.hits and last.interval == res.interval and last.rate > 0
    assert "samples/s" in str(last)


def test_clopper_pearson_matches_scipy():
    stats = pytest.importorskip("scipy.stats")
    for k, n in ((0, 50), (3, 1000), (120, 10 ** 7), (49, 50)):
        lo, hi = mc.clopper_pearson(k, n, 0.95)
        ref_lo = stats.beta.ppf(0.025, k, n - k + 1) if k > 0 else 0.0
        ref_hi = stats.beta.isf(0.025, k + 1, n - k) if k < n else 1.0
        assert lo == pytest.approx(ref_lo, rel=1e-11, abs=0.0)
        assert hi == pytest.approx(ref_hi, rel=1e-11)
    with pytest.raises(ValueError, match="hits"):
        mc.clopper_pearson(5, 4)


def test_conjunction_monte_carlo_pc_on_the_sample_message():
    from cwpy.cli.cam import sample_text

    conj = cwpy.read_cdm(sample_text())
    two_d = cwpy.conjunction_pc(conj)
    assert two_d.valid
    res = cwpy.conjunction_monte_carlo_pc(conj, 100_000, seed=2)
    lo, hi = res.interval
    assert lo <= two_d.pc <= hi, (two_d.pc, res)


def test_cli_pc_monte_carlo_json(capsys):
    from cwpy.cli import main

    assert main(["pc", "--monte-carlo", "--samples", "2e4", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["samples"] == 20_000 and out["valid_2d"]
    assert out["interval"][0] <= out["pc_monte_carlo"] <= out["interval"][1]
    assert out["interval"][0] <= out["pc_3d"] <= out["interval"][1]


def test_alfano_case_1_slow_encounter():
    # Alfano (2009) case 1 (GEO, 0.014 m/s, HBR 15 m). Published Monte Carlo (NASA CARA Analysis
    # Tools, Pc3D_Hall_Utils/Output_AlfanoTestCases_Pc3D/A09TestCases_01_12_Distributed.csv):
    # Alfano's 1e8-sample A09_PcMC1e8 = 0.21746714, CARA's CARA_PcMC = 0.21686537 (95 %
    # [0.21678460, 0.21694616]) and Hall's 3D-Nc CARA_Pc3D = 0.21680836; the 2D Pc 0.14675 is
    # flagged invalid.
    from pathlib import Path

    conj = cwpy.read_cdm(Path(__file__).parent.parent / "data" / "cdm" / "orekit" /
                         "AlfanoTestCase01.cdm")
    assert not cwpy.conjunction_pc(conj).valid
    res = cwpy.conjunction_monte_carlo_pc(conj, 200_000, seed=0)
    lo, hi = res.interval
    assert lo <= 0.21686537 <= hi and lo <= 0.21746714 <= hi and lo <= 0.21680836 <= hi
    assert not lo <= 0.146749549 <= hi


def test_pc_3d_matches_monte_carlo_where_2d_fails():
    # A slow pass (1 m/s, +- 3000 s) with 0.1 m/s of velocity uncertainty: 2D is off by 14 %.
    x0, p, _, hbr = fast_case()
    x0 = x0.copy()
    x0[4] = 0.001
    p = p.copy()
    p[3:, 3:] = np.eye(3) * 1e-8
    res3 = cwpy.pc_3d(x0, p, (-3000.0, 3000.0), hbr, n=N)
    assert res3.converged and res3.pc == min(res3.nc, 1.0)
    mc_res = cwpy.monte_carlo_pc(x0, p, (-3000.0, 3000.0), hbr, 200_000, n=N, seed=4)
    lo, hi = mc_res.interval
    assert lo <= res3.pc <= hi
    foster = cwpy.collision_probability(x0[:3], x0[3:], p[:3, :3], hbr)
    assert not lo <= foster <= hi
    with pytest.raises(ValueError, match="^hbr:"):
        cwpy.pc_3d(x0, p, (-3000.0, 3000.0), 0.0, n=N)


def test_pc_3d_of_alfano_case_1():
    # CARA's 3D-Nc for Alfano (2009) case 1 is 0.21680836 (two-body, CARA csv above); ours is CW
    # about object 1: 0.21673, 3.6e-4 relative off (the azimuthal rule's h^2 error is ~1e-3 of
    # it, see cw/collision_probability_3d.hpp), and inside the 2e6-sample CW Monte Carlo's
    # 99.9 % interval [0.2157, 0.2176].
    from pathlib import Path

    conj = cwpy.read_cdm(Path(__file__).parent.parent / "data" / "cdm" / "orekit" /
                         "AlfanoTestCase01.cdm")
    res = cwpy.conjunction_pc_3d(conj)
    assert res.converged
    assert res.pc == pytest.approx(0.21680836, rel=1e-3)
    assert not cwpy.conjunction_pc(conj).valid


@pytest.mark.skipif(__import__("sys").platform == "win32", reason="SIGINT to a subprocess is POSIX")
def test_ctrl_c_stops_a_single_huge_chunk_within_half_a_second():
    # 1e10 samples (an hour of work, above the default max_monte_carlo_samples) in chunks of
    # 2^31 - 1 (ten minutes each): the stop must come from inside the C++ loop.
    import os
    import signal
    import subprocess
    import sys
    import time

    code = ("import numpy as np, cwpy\n"
            "x0 = np.array([0.03, 0.0, 0.01, 0.0, 0.5, 0.0]); p = np.diag([2.5e-3, 1e-2, 1.6e-3, 1e-12, 1e-12, 1e-12])\n"
            "cwpy.limits.set(max_monte_carlo_samples=float('inf'))\n"
            "print('ready', flush=True)\n"
            "cwpy.monte_carlo_pc(x0, p, (-10.0, 10.0), 0.02, 10**10, n=cwpy.mean_motion(7000.0),"
            " chunk_size=2**31 - 1)\n"
            "print('done', flush=True)\n")
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=dict(os.environ),
                            preexec_fn=sigint_default)
    assert proc.stdout.readline().strip() == "ready"
    time.sleep(0.5)
    assert proc.poll() is None
    sent = time.perf_counter()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    latency = time.perf_counter() - sent
    assert proc.returncode != 0 and "KeyboardInterrupt" in err, err
    assert "done" not in out
    assert latency < 0.5, latency
