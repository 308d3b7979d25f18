"""Monte Carlo probability of collision about an eccentric chief (Yamanaka-Ankersen), on one core,
all cores or a Dask cluster (``cw/monte_carlo_eccentric.hpp``).

The samples are those of :func:`cwpy.monte_carlo_pc` (same Philox keying by ``(seed, sample
index)``, same draw ``x0 + F z``: a seed gives the same initial states in both), flown with the
Yamanaka-Ankersen state-transition matrix about a chief of mean motion ``n``, eccentricity ``e``
and true anomaly ``nu0`` at t = 0, instead of CW. The hit decision is a branch and bound on a
rigorous Taylor bound of the linearized relative motion, certified except for paths whose minimum
range is within ~1e-12 km of the hard-body radius (the header's file comment). Hit counts are
bit-identical across threads, chunk sizes and Dask workers.

Frame: the chief's RSW (x radial, y along-track, z orbit normal), velocities relative to the frame
rotating at the chief's true-anomaly rate; km, s, km/s, rad/s.
"""

from __future__ import annotations

import functools
import math
from typing import Any, Optional, Tuple

import numpy as np

from . import _checks, _core
from .monte_carlo import (DEFAULT_CHUNK, MonteCarloPc, ProgressArg, _chief, _conjunction_hbr,
                          _run_options, _state_and_covariance, _truth_count, clopper_pearson,
                          conjunction_cw_state, default_conjunction_window, monte_carlo_truth,
                          run_chunks)

__all__ = ["eccentric_monte_carlo_pc", "conjunction_eccentric_monte_carlo_pc", "chief_elements"]


def _encounter(x0: Any, covariance: Any, window: Tuple[float, float], n: Any, e: Any, nu0: Any,
               hbr: Any) -> Any:
    x, p = _state_and_covariance(x0, covariance)
    return _core.eccentric_monte_carlo_encounter(x, p, window[0], window[1],
                                                 _checks.scalar(n, "n"), _checks.scalar(e, "e"),
                                                 _checks.scalar(nu0, "nu0"),
                                                 _checks.scalar(hbr, "hbr"))


def eccentric_monte_carlo_pc(x0: Any, covariance: Any, window: Any, hbr: float, samples: int, *,
                             n: float, e: float, nu0: float, seed: int = 0, client: Any = None,
                             threads: Optional[int] = None, confidence: float = 0.999,
                             chunk_size: int = DEFAULT_CHUNK, progress: ProgressArg = None,
                             truth_samples: int = 0, chief: Any = None) -> MonteCarloPc:
    """Monte Carlo Pc about an eccentric chief: the fraction of initial states drawn from
    N(x0, covariance) whose Yamanaka-Ankersen path comes within ``hbr`` over ``window``.

    Parameters
    ----------
    x0 : array_like, shape (6,)
        Mean relative state at t = 0 (chief RSW; km, km/s relative to the rotating frame).
    covariance : array_like, shape (6, 6)
        Its covariance (km^2, km^2/s, km^2/s^2), symmetric positive semi-definite.
    window : (float, float)
        s; must contain the mean closest approach, unless the mean range varies by at most
        ``hbr`` over it (a mean at rest: Alfano 2009 cases 11, 12).
    hbr : float
        Combined hard-body radius, km (>= 0).
    samples : int
        At most ``cwpy.limits`` ``max_monte_carlo_samples``.
    n, e, nu0 : float
        Chief mean motion (rad/s), eccentricity in [0, 1) and true anomaly at t = 0 (rad);
        keyword-only.
    seed, client, threads, confidence, chunk_size, progress
        As :func:`cwpy.monte_carlo_pc`.
    truth_samples : int
        Fly the first ``truth_samples`` samples in the two-body CVODE truth
        (``result.truth``); the window must contain t = 0.
    chief : array_like, shape (6,), optional
        The chief's inertial state at t = 0 (km, km/s) for the truth; needed with
        ``truth_samples`` (its elements should be ``n``, ``e``, ``nu0``).

    Returns
    -------
    MonteCarloPc

    Raises
    ------
    ValueError
        Naming the parameter (``covariance``, ``hbr``, ``window``, ``e``, ``n``, ``nu0``,
        ``samples``, ``truth_samples``, ``chief``).
    """
    total, win, seed, chunk, confidence = _run_options(samples, window, seed, chunk_size, confidence)
    x, p = _state_and_covariance(x0, covariance)
    build = functools.partial(_encounter, x, p, win, n, e, nu0, hbr)
    enc = build()
    k_truth = _truth_count(truth_samples, total)
    chief = None if chief is None else _chief(chief)
    if k_truth and chief is None:
        raise ValueError("chief: the truth subsample needs the chief's inertial state at t = 0")
    hits, elapsed = run_chunks(enc, build, "eccentric_monte_carlo_count", total, seed, chunk,
                               confidence, client, threads, progress)
    truth = monte_carlo_truth(enc, chief, seed, k_truth, confidence, threads) if k_truth else None
    return MonteCarloPc(pc=hits / total, interval=clopper_pearson(hits, total, confidence),
                        hits=hits, samples=total, seed=seed, confidence=confidence, window=win,
                        elapsed=elapsed, truth=truth)


def chief_elements(state: Any) -> Tuple[float, float, float]:
    """Mean motion (rad/s), eccentricity and true anomaly (rad) of an inertial state (km, km/s)
    about the Earth (``cwpy.MU_EARTH``); the true anomaly is 0 for e = 0."""
    x = _checks.vec(state, "state", 6)
    r, v = x[:3], x[3:]
    mu = _core.MU_EARTH
    rn = float(np.linalg.norm(r))
    inv_a = 2.0 / rn - float(v @ v) / mu
    if not inv_a > 0.0:
        raise ValueError("state: not a bound (elliptic) orbit")
    h = np.cross(r, v)
    ecc = np.cross(v, h) / mu - r / rn
    e = float(np.linalg.norm(ecc))
    nu = 0.0
    if e > 0.0:
        nu = math.atan2(float(h @ np.cross(ecc, r)) / float(np.linalg.norm(h)), float(ecc @ r))
    return math.sqrt(mu * inv_a ** 3), e, nu


def conjunction_eccentric_monte_carlo_pc(conj: Any, samples: int, *, hbr: Optional[float] = None,
                                         window: Optional[Tuple[float, float]] = None,
                                         **options: Any) -> MonteCarloPc:
    """Monte Carlo Pc of a :class:`cwpy.Conjunction` with the Yamanaka-Ankersen model about
    object 1's osculating ellipse (t = 0 at TCA).

    The relative state and covariance are those of :func:`cwpy.monte_carlo.conjunction_cw_state`
    (object 1's RSW, velocity relative to the frame rotating at ``|r1 x v1| / |r1|^2``, the true
    anomaly rate); the chief is object 1's two-body orbit. The default window is that of
    :func:`cwpy.conjunction_monte_carlo_pc` (with n the chief's mean motion). The truth subsample
    (``truth_samples=``) flies from object 1's state.

    Parameters
    ----------
    conj : Conjunction
    samples : int
    hbr : float, optional
        km; default the message's.
    window : (float, float), optional
        s from TCA.
    **options
        Those of :func:`eccentric_monte_carlo_pc` (seed, client, threads, truth_samples, ...).
    """
    from .conjunction import check_conjunction

    check_conjunction(conj)
    hbr = _conjunction_hbr(conj, hbr)
    x0, cov, _ = conjunction_cw_state(conj)
    chief = conj.object1.inertial_state()
    n, e, nu0 = chief_elements(chief)
    if window is None:
        window = default_conjunction_window(conj, hbr, n)
    options.setdefault("chief", chief)
    return eccentric_monte_carlo_pc(x0, cov, window, hbr, samples, n=n, e=e, nu0=nu0, **options)
