"""Monte Carlo Pc under the Schweighart-Sedwick model (issue 16, "one model argument"):
``monte_carlo_pc(..., model=ss)``.

The SS decisions are checked against an independent computation: each sample flown densely with
``cwpy.propagate(model=ss)`` (the SS state-transition matrix on a 1 s grid), its sampled minimum
range compared with the hard-body radius.
"""
from __future__ import annotations

import functools
import pickle

import numpy as np
import pytest

import cwpy
from cwpy import _core
from cwpy.monte_carlo import _chunk_hits, _portable_model, _rebuilt_encounter

#: Equatorial 400 km orbit, where the differential J2 is largest: the CW collision course from
#: (0.6, -1.8, 0.7) km at t_c = 2.3 orbits misses by 31 m under SS (so CW and SS counts differ).
RADIUS = 6778.0
SS = cwpy.SchweighartSedwick(RADIUS, 0.0)
SS_J2_ZERO = cwpy.SchweighartSedwick(RADIUS, 0.0, j2=0.0)
N = SS.mean_motion
TC = 2.3 * 2.0 * np.pi / N
R0 = np.array([0.6, -1.8, 0.7])
X0 = np.concatenate([R0, cwpy.collision_velocity(R0, TC, N)])
WINDOW = (TC - 900.0, TC + 900.0)
P = np.diag([0.03 ** 2, 0.05 ** 2, 0.02 ** 2, 2e-5 ** 2, 2e-5 ** 2, 1e-5 ** 2])
HBR = 0.05


def test_j2_zero_gives_the_cw_samples_and_hits():
    """At J2 = 0 the SS arc is the CW arc to the bit: same states, same hit count."""
    cw = cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 20000, n=N, seed=7, threads=1, keep_states=True)
    ss0 = cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 20000, model=SS_J2_ZERO, seed=7, threads=1,
                              keep_states=True)
    assert SS_J2_ZERO.n == N
    assert ss0.hits == cw.hits > 100
    np.testing.assert_array_equal(ss0.states, cw.states)
    # The J2 model draws the same states too (the draw does not depend on the model) ...
    ss = cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 20000, model=SS, seed=7, threads=1,
                             keep_states=True)
    np.testing.assert_array_equal(ss.states, cw.states)
    # ... and decides them on its own dynamics (the SS mean misses by 31 m, CW's by 0).
    assert ss.hits < cw.hits


def test_ss_hits_match_the_densely_sampled_ss_trajectory():
    count, hbr = 400, 0.3
    enc = _core.monte_carlo_encounter(X0, P, WINDOW[0], WINDOW[1], SS, hbr)
    states = _core.monte_carlo_states(enc, 11, 0, count)
    hit = np.array([_core.monte_carlo_count(enc, 11, i, 1, 1) for i in range(count)], dtype=bool)
    t = np.arange(WINDOW[0], WINDOW[1] + 0.5, 1.0)
    path = cwpy.propagate(states[:, None, :], t[None, :], model=SS)
    dense_min = np.linalg.norm(path[..., :3], axis=-1).min(axis=1)
    # The 1 s grid overestimates a minimum by at most (v dt / 2)^2 / (2 d) ~ 1e-5 km here (v <= 2
    # m/s): only a sample that close to hbr may be decided differently (none is).
    band = np.abs(dense_min - hbr) < 2e-5
    assert np.count_nonzero(band) == 0
    np.testing.assert_array_equal(hit, dense_min <= hbr)
    assert 20 < np.count_nonzero(hit) < count - 20


def test_ss_hits_do_not_depend_on_threads_or_chunks():
    one = cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 20000, model=SS, seed=3, threads=1)
    two = cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 20000, model=SS, seed=3, threads=2,
                              chunk_size=3001)
    assert one.hits == two.hits > 0


def test_ss_with_burns_matches_plan_extremum():
    """With a burn plan every sample's minimum is plan_extremum under SS (cwpy.closest_approach
    with burns= and model=)."""
    hbr = 0.3
    burn = cwpy.LinearMassBurn(m0=1000.0, mdot=0.0005, ve=[0.0, 2.2, 0.0], on="chief",
                               duration=20.0, start=TC - 300.0, dry_mass=900.0)
    enc = _core.monte_carlo_encounter(X0, P, WINDOW[0], WINDOW[1], SS, hbr, [burn])
    states = _core.monte_carlo_states(enc, 5, 0, 100)
    hits = 0
    for i, x in enumerate(states):
        t_min, d_min = cwpy.closest_approach(x, WINDOW[0], WINDOW[1], burns=[burn], model=SS)
        hit = bool(_core.monte_carlo_count(enc, 5, i, 1, 1))
        assert hit == (d_min <= hbr)
        hits += hit
    assert 3 < hits < 95


def test_the_model_travels_to_dask_workers_by_pickle():
    """client= rebuilds the encounter in each task from a pickled partial: the SS model pickles
    (its constructor arguments) and gives the same hits."""
    model = pickle.loads(pickle.dumps(SS))
    assert model.cross_track_frequency == SS.cross_track_frequency
    build = functools.partial(_rebuilt_encounter, X0, P, WINDOW, _portable_model(SS), HBR, None, 1.0)
    build = pickle.loads(pickle.dumps(build))
    here = cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 5000, model=SS, seed=2, threads=1)
    assert _chunk_hits(build, "monte_carlo_count", 2, 0, 5000, 1) == here.hits


def test_model_argument_rules():
    with pytest.raises(ValueError, match="^n, model:"):
        cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 100, n=N, model=SS)
    with pytest.raises(TypeError, match="^n:"):
        cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 100)
    with pytest.raises(TypeError, match="^model:"):
        cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 100, model=N)
    with pytest.raises(ValueError, match="^truth_samples:"):
        cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 100, model=SS, truth_samples=10)
    # ClohessyWiltshire(n) is exactly n=n.
    a = cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 3000, n=N, seed=1, threads=1)
    b = cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 3000, model=cwpy.ClohessyWiltshire(N), seed=1,
                            threads=1)
    assert a == b
    enc = _core.monte_carlo_encounter(X0, P, WINDOW[0], WINDOW[1], SS, HBR)
    assert enc.model.cross_track_frequency == SS.cross_track_frequency and enc.n == N
    assert _core.monte_carlo_encounter(X0, P, WINDOW[0], WINDOW[1], N, HBR).model is None


def test_conjunction_path_takes_the_model():
    """conjunction_monte_carlo_pc(model=): the CW state of the conjunction flown under SS; at
    J2 = 0 with the radius of the chief's rate w (mu / r^3 = w^2, n equal to w within 1 ulp) it
    gives the CW hits."""
    import pathlib

    conj = cwpy.read_cdm(pathlib.Path(__file__).parents[1] / "data" / "cdm" / "cara"
                         / "000025994_conj_000037558_20210324_151047_20210323_154356.cdm")
    _, _, w = cwpy.monte_carlo.conjunction_cw_state(conj)
    x1 = conj.object1.inertial_state()
    h = np.cross(x1[:3], x1[3:])
    inclination = float(np.arccos(h[2] / np.linalg.norm(h)))
    flat = cwpy.SchweighartSedwick((_core.MU_EARTH / w ** 2) ** (1.0 / 3.0), inclination, j2=0.0)
    cw = cwpy.conjunction_monte_carlo_pc(conj, 20000, seed=1, threads=1)
    ss0 = cwpy.conjunction_monte_carlo_pc(conj, 20000, seed=1, threads=1, model=flat)
    assert ss0.hits == cw.hits > 100
    with pytest.raises(ValueError, match="^n, model:"):
        cwpy.monte_carlo_pc(X0, P, WINDOW, HBR, 10, n=N, model=flat)
