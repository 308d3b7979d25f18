"""Monte Carlo probability of collision of a CW or Schweighart-Sedwick encounter, on one core, all
cores or a Dask cluster.

Each sample is an initial relative state drawn from N(x0, P) (RSW, km, km/s, at t = 0), flown in
closed form (CW, or Schweighart-Sedwick with ``model=``; with an optional burn plan), and counted
as a hit when its certified continuous minimum range over the window is at most the hard-body
radius (``cw/monte_carlo.hpp``). The random numbers are Philox4x32-10 keyed by ``(seed, sample
index)``: a sample's outcome depends on nothing else, so the hit count of a seed is the same, bit
for bit, on 1 thread, N threads or any number of Dask workers, and whatever the chunk size. The interval is Clopper-Pearson
(``cw/binomial_interval.hpp``).

Dask is optional (``pip install cwpy[dask]``): only ``client=`` needs it.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import sys
import time
from typing import Any, Callable, Dict, Iterable, NamedTuple, Optional, Tuple, Union

import numpy as np

from . import _checks, _core
from . import limits as _limits
from .schweighart_sedwick import model_argument

__all__ = ["MonteCarloPc", "MonteCarloProgress", "MonteCarloTruth", "monte_carlo_pc",
           "conjunction_monte_carlo_pc", "monte_carlo_truth", "circular_chief", "run_chunks",
           "clopper_pearson", "samples_for_precision", "conjunction_cw_state",
           "default_conjunction_window", "conjunction_encounter", "DEFAULT_CHUNK"]

#: Samples per chunk (one C++ call, one Dask task): ~0.1 s of coast work on one core. The chunk
#: size changes nothing in the result (the stream is keyed by the global sample index).
DEFAULT_CHUNK = 1 << 18


@dataclasses.dataclass(frozen=True)
class MonteCarloProgress:
    """Where a Monte Carlo run stands, passed to the ``progress`` callback after each chunk.

    Attributes
    ----------
    samples_done, samples : int
        Samples counted so far, and requested.
    hits : int
    pc : float
        Running ``hits / samples_done``.
    interval : tuple of float
        Running Clopper-Pearson interval (low, high) at the run's confidence.
    rate : float
        Samples per second (wall clock) so far.
    """

    samples_done: int
    samples: int
    hits: int
    pc: float
    interval: Tuple[float, float]
    rate: float

    def __str__(self) -> str:
        frac = self.samples_done / self.samples if self.samples else 1.0
        bar = "#" * int(24 * frac)
        return (f"[{bar:<24}] {self.samples_done:.3g}/{self.samples:.3g} samples, Pc "
                f"{self.pc:.3e} [{self.interval[0]:.3e}, {self.interval[1]:.3e}], "
                f"{self.rate:.3g} samples/s")


@dataclasses.dataclass(frozen=True)
class MonteCarloPc:
    """Monte Carlo Pc of an encounter.

    Attributes
    ----------
    pc : float
        ``hits / samples``.
    interval : tuple of float
        Clopper-Pearson interval (low, high) at ``confidence``.
    hits, samples, seed : int
    confidence : float
    window : tuple of float
        The window (s) on the axis of ``x0`` (t = 0).
    elapsed : float
        Wall-clock seconds.
    states : ndarray or None
        The sampled initial states, shape (samples, 6), when ``keep_states`` was asked.
    truth : MonteCarloTruth or None
        The two-body truth of a subsample (``truth_samples``).
    """

    pc: float
    interval: Tuple[float, float]
    hits: int
    samples: int
    seed: int
    confidence: float
    window: Tuple[float, float]
    # Two runs of one seed are equal whatever their timing; the states are an array (and follow
    # from the seed).
    elapsed: float = dataclasses.field(compare=False)
    states: Optional[np.ndarray] = dataclasses.field(default=None, compare=False)
    truth: Optional["MonteCarloTruth"] = dataclasses.field(default=None, compare=False)

    @property
    def samples_per_second(self) -> float:
        """Throughput of the run (samples / wall-clock s)."""
        return self.samples / self.elapsed if self.elapsed > 0.0 else math.inf

    def __str__(self) -> str:
        lo, hi = self.interval
        return (f"Monte Carlo Pc {self.pc:.4e} ({self.hits} hits / {self.samples} samples, seed "
                f"{self.seed}); {100 * self.confidence:g} % interval [{lo:.4e}, {hi:.4e}]")


def clopper_pearson(hits: int, samples: int, confidence: float = 0.999) -> Tuple[float, float]:
    """Clopper-Pearson interval (low, high) of ``hits`` successes in ``samples`` trials.

    Raises
    ------
    ValueError
        ``samples`` = 0, ``hits`` > ``samples``, ``confidence`` outside (0, 1).
    """
    low, high = _core.clopper_pearson(int(hits), int(samples), float(confidence))
    return float(low), float(high)


def samples_for_precision(pc: float, relative: float, confidence: float = 0.999) -> int:
    """Fewest samples whose Clopper-Pearson interval around ``pc`` (with the expected ``pc N``
    hits) lies within ``pc (1 -+ relative)`` at ``confidence``.

    For small Pc it is a little above the normal-theory ``z^2 / (pc relative^2)`` (z = 3.29 at
    99.9 %): ``samples_for_precision(1e-6, 0.1)`` = 1.17e9 samples.
    """
    return int(_core.samples_for_precision(float(pc), float(relative), float(confidence)))


def _window(window: Any) -> Tuple[float, float]:
    a, b = _checks.pair(window, "window", "(t0, t1) in seconds")
    t0, t1 = _checks.scalar(a, "window"), _checks.scalar(b, "window")
    if not (math.isfinite(t0) and math.isfinite(t1) and t0 < t1):
        raise ValueError("window: must be finite with t0 < t1 (s)")
    return t0, t1


#: Largest chunk: one C++ call counts at most 2^62 samples (its counters are 64-bit).
MAX_CHUNK = 2 ** 62


def _samples(samples: Any) -> int:
    """The sample count, bounded by ``cwpy.limits`` ``max_monte_carlo_samples`` (a work bound:
    2^31 - 1 by default, about ten minutes of one core)."""
    bound = _limits.get()["max_monte_carlo_samples"]
    k = _checks.integer(samples, "samples", 1, MAX_CHUNK)
    if not k <= bound:
        raise ValueError(f"samples: {k} is above max_monte_carlo_samples = {bound:.6g} (raise it "
                         "with cwpy.limits.set(max_monte_carlo_samples=...))")
    return k


class _RunOptions(NamedTuple):
    """The checked arguments every Monte Carlo run shares (CW, SS and eccentric)."""

    samples: int
    window: Tuple[float, float]
    seed: int
    chunk: int
    confidence: float


def _run_options(samples: Any, window: Any, seed: Any, chunk_size: Any,
                 confidence: Any) -> _RunOptions:
    """``samples``, ``window``, ``seed``, ``chunk_size`` and ``confidence`` checked, in that order
    (ValueError / TypeError naming the first bad one)."""
    total = _samples(samples)
    win = _window(window)
    seed = _checks.integer(seed, "seed", 0)
    chunk = _checks.integer(chunk_size, "chunk_size", 1)
    confidence = _checks.scalar(confidence, "confidence")
    if not 0.0 < confidence < 1.0:
        raise ValueError("confidence: must be in (0, 1)")
    return _RunOptions(total, win, seed, chunk, confidence)


def _state_and_covariance(x0: Any, covariance: Any) -> Tuple[np.ndarray, np.ndarray]:
    """The mean state (6,) and its covariance (6, 6) as float64 arrays (ValueError on a covariance
    of another shape)."""
    x = _checks.vec(x0, "x0", 6)
    p = _checks.f64(covariance, "covariance")
    if p.shape != (6, 6):
        raise ValueError(f"covariance: expected shape (6, 6), got {p.shape}")
    return x, p


def _conjunction_hbr(conj: Any, hbr: Any) -> float:
    """The hard-body radius of a run on a conjunction: ``hbr`` (km) if given, else the message's."""
    if hbr is None:
        hbr = conj.hbr
        if hbr is None:
            raise ValueError("hbr: the conjunction gives no hard-body radius; pass hbr (km)")
    return _checks.scalar(hbr, "hbr")


def _threads(threads: Optional[int], default: int) -> int:
    if threads is None:
        return default
    t = _checks.integer(threads, "threads", 1, _core.MAX_THREADS)
    return t


def _encounter(x0: Any, covariance: Any, window: Tuple[float, float], n: Any, hbr: Any,
               burns: Any, max_step: Any) -> Any:
    """The ``_core`` encounter; ``n`` is a resolved model (:func:`model_argument`): the mean motion
    (float) or the bound Schweighart-Sedwick model (the binding's overload)."""
    x, p = _state_and_covariance(x0, covariance)
    plan = None if burns is None or (isinstance(burns, (tuple, list)) and not burns) else burns
    model = n if isinstance(n, _core.SchweighartSedwick) else _checks.scalar(n, "n")
    return _core.monte_carlo_encounter(x, p, window[0], window[1], model,
                                       _checks.scalar(hbr, "hbr"), plan,
                                       _checks.scalar(max_step, "max_step"))


def _chunk_hits(build: Callable[[], Any], count_fn: str, seed: int, first: int,
                count: int, threads: int) -> int:
    """One chunk on a Dask worker: rebuilds the encounter (cheap: ``build`` is a picklable
    partial of the encounter's constructor and its inputs) and counts its hits with the
    ``_core`` function named ``count_fn``."""
    return int(getattr(_core, count_fn)(build(), seed, first, count, threads))


def run_chunks(enc: Any, build: Callable[[], Any], count_fn: str, total: int,
               seed: int, chunk: int, confidence: float, client: Any, threads: Optional[int],
               progress: ProgressArg) -> Tuple[int, float]:
    """The hits of samples [0, total) of ``seed``, chunk by chunk, here (``enc``, ``threads``
    threads, default all cores) or as Dask tasks (each rebuilding the encounter with ``build``,
    ``threads`` threads, default 1); (hits, elapsed s). Shared by the CW and eccentric runs."""
    report = _reporter(progress)
    start = time.perf_counter()
    hits = done = 0

    def tick() -> None:
        if report is not None:
            lo, hi = clopper_pearson(hits, done, confidence)
            rate = done / max(time.perf_counter() - start, 1e-12)
            report(MonteCarloProgress(done, total, hits, hits / done, (lo, hi), rate))

    if client is None:
        t = _threads(threads, 0)  # 0: all cores
        for first, count in _chunks(total, chunk):
            hits += int(getattr(_core, count_fn)(enc, seed, first, count, t))
            done += count
            tick()
        return hits, time.perf_counter() - start
    try:
        from distributed import as_completed
    except ImportError as exc:  # pragma: no cover - exercised only without dask
        raise ImportError("client: dask.distributed is not installed "
                          "(pip install cwpy[dask])") from exc
    t = _threads(threads, 1)
    futures = {client.submit(_chunk_hits, build, count_fn, seed, first, count, t,
                             key=f"cwpy-mc-{seed}-{first}-{count}-{id(enc)}"): count
               for first, count in _chunks(total, chunk)}
    for fut in as_completed(list(futures)):
        hits += int(fut.result())
        done += futures[fut]
        tick()
    return hits, time.perf_counter() - start


ProgressArg = Union[None, bool, Callable[[MonteCarloProgress], Any]]


def _reporter(progress: ProgressArg) -> Optional[Callable[[MonteCarloProgress], Any]]:
    if progress is None or progress is False:
        return None
    if progress is True:
        def bar(p: MonteCarloProgress) -> None:
            end = "\n" if p.samples_done >= p.samples else ""
            sys.stderr.write("\r" + str(p) + end)
            sys.stderr.flush()
        return bar
    if not callable(progress):
        raise TypeError("progress: expected None, a bool or a callable taking MonteCarloProgress")
    return progress


def _chunks(samples: int, chunk: int) -> Iterable[Tuple[int, int]]:
    for first in range(0, samples, chunk):
        yield first, min(chunk, samples - first)


def monte_carlo_pc(x0: Any, covariance: Any, window: Any, hbr: float, samples: int, *,
                   n: Optional[float] = None, model: Any = None, seed: int = 0,
                   burns: Any = (), client: Any = None,
                   threads: Optional[int] = None, confidence: float = 0.999,
                   chunk_size: int = DEFAULT_CHUNK, progress: ProgressArg = None,
                   keep_states: bool = False, max_step: float = 1.0, truth_samples: int = 0,
                   chief: Any = None) -> MonteCarloPc:
    """Monte Carlo Pc: the fraction of initial states drawn from N(x0, covariance) whose certified
    minimum range over ``window`` is at most ``hbr``.

    Parameters
    ----------
    x0 : array_like, shape (6,)
        Mean relative state at t = 0 (RSW; km, km/s).
    covariance : array_like, shape (6, 6)
        Covariance of ``x0`` (km^2, km^2/s, km^2/s^2); symmetric positive semi-definite
        (singular is fine).
    window : (float, float)
        ``(t0, t1)``, s, on the axis of ``x0``; must contain the mean closest approach.
    hbr : float
        Combined hard-body radius, km (>= 0).
    samples : int
        At most ``cwpy.limits`` ``max_monte_carlo_samples`` (2^31 - 1 unless raised).
    n : float, optional
        Mean motion of the circular reference orbit, rad/s (keyword-only): the CW dynamics.
    model : SchweighartSedwick or ClohessyWiltshire, optional
        The relative dynamics instead of ``n`` (give one of the two; docs/j2.md, "One model
        argument"). Under Schweighart-Sedwick the samples are the same draw as under CW (same
        seed, same states); each is decided by the certified minimum of its SS path (scalar, about
        6x slower per sample than the CW block kernel). Not with ``truth_samples``.
    seed : int
        0 <= seed <= 2**31 - 1; with the sample index it keys the generator.
    burns : burn plan, optional
        Thrust arcs flown by every sample (cwpy burn objects, a ``BurnPlan``); with ``client`` too
        (each task rebuilds the plan: the hits are the same as in this process).
    client : dask.distributed.Client, optional
        Runs the chunks as tasks on the cluster's workers (each with ``threads`` threads, default
        1). A lost worker's chunk is rerun by Dask and gives the same count.
    threads : int, optional
        Threads per chunk in this process (default all cores; 1 per task with ``client``).
    confidence : float
        Of the Clopper-Pearson interval.
    chunk_size : int
        Samples per C++ call / Dask task (progress granularity; no effect on the result).
    progress : None, True or callable
        True prints a progress line to stderr; a callable receives a :class:`MonteCarloProgress`
        after each chunk.
    keep_states : bool
        Also return the sampled initial states (``samples x 48`` bytes, bounded by
        ``cwpy.limits`` ``max_output_bytes``). The default streams: memory does not grow with
        ``samples``.
    max_step : float
        Thrust-arc sampling step, s (with burns).
    truth_samples : int
        Also fly the first ``truth_samples`` samples in the two-body CVODE truth
        (:class:`MonteCarloTruth` in ``result.truth``: the flips of the linear hit decision); needs
        a window containing t = 0, no burns and the CW model. Runs in this process
        (``threads``), not on the Dask cluster; about 5-20 ms of CPU per sample.
    chief : array_like, shape (6,), optional
        Inertial state of the chief (object 1) at t = 0 for the truth, km and km/s; default the
        circular orbit of mean motion ``n`` (:func:`circular_chief`).

    Returns
    -------
    MonteCarloPc

    Raises
    ------
    ValueError
        Naming the parameter: a covariance not positive semi-definite, a negative ``hbr``, a
        window that does not contain the mean encounter, ``samples`` not a positive integer,
        ``keep_states`` with more samples than ``max_output_bytes`` allows, both ``n`` and
        ``model``, or ``truth_samples`` under Schweighart-Sedwick.
    TypeError
        Neither ``n`` nor ``model``, or ``model`` not a model object.
    ImportError
        ``client`` given without dask.distributed installed.
    KeyboardInterrupt
        Ctrl-C (within a few ms of a chunk's C++ loop).
    """
    dynamics = model_argument(n, model)
    total, win, seed, chunk, confidence = _run_options(samples, window, seed, chunk_size, confidence)
    if keep_states:
        need = 48.0 * total
        bound = _limits.get()["max_output_bytes"]
        if not need <= bound:
            raise ValueError(f"samples: keep_states needs {need:.3g} bytes for {total} states, above "
                             f"max_output_bytes = {bound:.3g} (stream without keep_states, or "
                             "raise it with cwpy.limits.set(max_output_bytes=...))")
    x, p = _state_and_covariance(x0, covariance)
    enc = _encounter(x, p, win, dynamics, hbr, _burn_list(burns), max_step)
    portable = client is not None
    build = functools.partial(_rebuilt_encounter, x, p, win,
                              _portable_model(dynamics) if portable else dynamics, hbr,
                              _portable_burns(burns) if portable else None, max_step)
    k_truth = _truth_count(truth_samples, total)
    chief = None if chief is None else _chief(chief)
    if k_truth and _has_burns(burns):
        raise ValueError("truth_samples: the two-body truth flies coasts only (no burns)")
    if k_truth and not isinstance(dynamics, float):
        raise ValueError("truth_samples: the two-body truth has no J2; it checks the CW model "
                         "only (use n= or model=ClohessyWiltshire(n))")
    hits, elapsed = run_chunks(enc, build, "monte_carlo_count", total, seed, chunk,
                               confidence, client, threads, progress)
    lo, hi = clopper_pearson(hits, total, confidence)
    states = _core.monte_carlo_states(enc, seed, 0, total) if keep_states else None
    truth = None
    if k_truth:
        truth = monte_carlo_truth(enc, circular_chief(dynamics) if chief is None else chief, seed,
                                  k_truth, confidence, threads)
    return MonteCarloPc(pc=hits / total, interval=(lo, hi), hits=hits, samples=total, seed=seed,
                        confidence=confidence, window=win, elapsed=elapsed, states=states,
                        truth=truth)


def _burn_list(burns: Any) -> Any:
    """The plan as the binding takes it: None for no burns, else the arcs as given (a list, so
    that the partial sent to Dask pickles it)."""
    if not _has_burns(burns):
        return None
    return list(burns) if isinstance(burns, (tuple, list)) else burns


def _portable_burns(burns: Any) -> Optional[Tuple[Tuple[type, Dict[str, Any]], ...]]:
    """The burns as (class, constructor fields) pairs, which pickle (the bound C++ arcs inside a
    burn do not), for the Dask tasks to rebuild; None without burns."""
    from .burns import _Burn

    if not _has_burns(burns):
        return None
    arcs = burns if isinstance(burns, (tuple, list)) else [burns]
    out = []
    for b in arcs:
        if not isinstance(b, _Burn):
            raise TypeError("burns: with client=, give cwpy burn objects (LinearMassBurn, "
                            "ExponentialMassBurn, ConstantAccelerationBurn), got "
                            f"{type(b).__name__}")
        out.append((type(b), {k: v for k, v in vars(b).items() if not k.startswith("_")}))
    return tuple(out)


def _portable_model(dynamics: Any) -> Any:
    """A resolved model in a form that pickles for the Dask tasks: the mean motion as is, a
    Schweighart-Sedwick model as its constructor arguments (:func:`_rebuilt_model`)."""
    if isinstance(dynamics, float):
        return dynamics
    args = getattr(dynamics, "_arguments", None)
    if args is None:
        raise TypeError("model: with client=, give a cwpy.SchweighartSedwick (its constructor "
                        "arguments travel to the workers), got the bare _core model")
    return ("SchweighartSedwick", args)


def _rebuilt_model(portable: Any) -> Any:
    """The model on a Dask worker from :func:`_portable_model`."""
    if isinstance(portable, tuple):
        from .schweighart_sedwick import SchweighartSedwick

        return SchweighartSedwick(*portable[1])
    return portable


def _rebuilt_encounter(x0: np.ndarray, covariance: np.ndarray, window: Tuple[float, float],
                       n: Any, hbr: Any, burns: Optional[Tuple[Tuple[type, Dict[str, Any]], ...]],
                       max_step: Any) -> Any:
    """The encounter on a Dask worker, its model and burns rebuilt from :func:`_portable_model`
    and :func:`_portable_burns`."""
    plan = None if burns is None else [cls(**fields) for cls, fields in burns]
    return _encounter(x0, covariance, window, _rebuilt_model(n), hbr, plan, max_step)


def _truth_count(truth_samples: Any, total: int) -> int:
    k = _checks.integer(truth_samples, "truth_samples", 0, MAX_CHUNK)
    if k > total:
        raise ValueError(f"truth_samples: {k} is more than samples = {total}")
    if k and not _core.HAS_CVODE:
        raise RuntimeError("truth_samples: cwpy was built without SUNDIALS CVODE "
                           "(cwpy.HAS_CVODE is False)")
    return k


def _chief(chief: Any) -> np.ndarray:
    c = _checks.vec(chief, "chief", 6)
    if not np.all(np.isfinite(c)):
        raise ValueError("chief: the chief's inertial state must be finite (km, km/s)")
    if not (np.linalg.norm(np.cross(c[:3], c[3:])) > 0.0):
        raise ValueError("chief: position and velocity must be non-zero and not parallel")
    return c


def circular_chief(n: float) -> np.ndarray:
    """Inertial state (km, km/s) at t = 0 of the circular chief of mean motion ``n`` whose RSW
    axes are the inertial axes at t = 0: radius (mu / n^2)^(1/3) on +x, moving along +y."""
    n = _checks.scalar(n, "n")
    a = (_core.MU_EARTH / (n * n)) ** (1.0 / 3.0)
    return np.array([a, 0.0, 0.0, 0.0, a * n, 0.0])


@dataclasses.dataclass(frozen=True)
class MonteCarloTruth:
    """The first ``samples`` samples of a Monte Carlo run flown again in the two-body CVODE truth
    (``cw/monte_carlo_truth.hpp``): how often the linearized hit decision flips.

    Attributes
    ----------
    samples : int
        Subsample size (sample indices 0 .. samples - 1 of the run's seed).
    linear_hits, truth_hits : int
        Hits of the run's model (CW or Yamanaka-Ankersen) and of the truth on the subsample.
    linear_only, truth_only : int
        Flips: hits of the model that miss in the truth, and the reverse.
    truth_pc : float
        ``truth_hits / samples``.
    truth_interval : tuple of float
        Its Clopper-Pearson interval at the run's confidence.
    flip_interval : tuple of float
        Clopper-Pearson interval of the flip rate ``(linear_only + truth_only) / samples``.
    retried : int
        Samples CVODE flew only with its fallback options (BDF, then a 10x looser rtol).
    truth_miss : ndarray
        Two-body minimum range of each sample over the window, km.
    linear_hit : ndarray of bool
    """

    samples: int
    linear_hits: int
    truth_hits: int
    linear_only: int
    truth_only: int
    truth_pc: float
    truth_interval: Tuple[float, float]
    flip_interval: Tuple[float, float]
    retried: int
    truth_miss: np.ndarray = dataclasses.field(compare=False, repr=False)
    linear_hit: np.ndarray = dataclasses.field(compare=False, repr=False)

    @property
    def flips(self) -> int:
        return self.linear_only + self.truth_only

    def __str__(self) -> str:
        lo, hi = self.truth_interval
        return (f"truth subsample: {self.truth_hits} two-body hits / {self.samples} "
                f"(Pc {self.truth_pc:.4e} [{lo:.4e}, {hi:.4e}]), {self.linear_hits} linear; "
                f"{self.flips} flips ({self.linear_only} linear-only, {self.truth_only} "
                "truth-only)")


def monte_carlo_truth(enc: Any, chief: Any, seed: int, count: int, confidence: float = 0.999,
                      threads: Optional[int] = None) -> MonteCarloTruth:
    """Samples 0 .. count - 1 of ``seed`` of a Monte Carlo encounter (``_core``
    MonteCarloEncounter or EccentricMonteCarloEncounter) flown in the two-body truth from the
    chief's inertial state ``chief`` (km, km/s at t = 0; the window must contain t = 0)."""
    c = _checks.vec(chief, "chief", 6)
    raw, miss, _, retried = _core.monte_carlo_truth(enc, c, seed, 0, count,
                                                    _threads(threads, 0))
    hit = raw.astype(bool)
    truth = miss <= enc.hbr
    linear_only = int(np.count_nonzero(hit & ~truth))
    truth_only = int(np.count_nonzero(truth & ~hit))
    k = int(np.count_nonzero(truth))
    return MonteCarloTruth(samples=count, linear_hits=int(np.count_nonzero(hit)), truth_hits=k,
                           linear_only=linear_only, truth_only=truth_only, truth_pc=k / count,
                           truth_interval=clopper_pearson(k, count, confidence),
                           flip_interval=clopper_pearson(linear_only + truth_only, count,
                                                         confidence),
                           retried=int(retried), truth_miss=miss, linear_hit=hit)


def _has_burns(burns: Any) -> bool:
    """Whether ``burns`` holds any arc (None and empty sequences do not)."""
    if burns is None:
        return False
    if isinstance(burns, (tuple, list)):
        return len(burns) > 0
    return True


def conjunction_cw_state(conj: Any) -> Tuple[np.ndarray, np.ndarray, float]:
    """The CW relative state at TCA, its combined 6x6 covariance, and the mean motion of a
    :class:`cwpy.Conjunction`.

    The state is object 2 relative to object 1 in object 1's RSW axes, with the rotating-frame
    velocity ``v_rel - w x rho`` (``w = |r1 x v1| / |r1|^2`` along the orbit normal, also used as
    the mean motion n); the covariance is the sum of both objects' rotated into those axes and
    mapped by the same linear velocity change.
    """
    from .conjunction import _rotated_covariance, _same_frame, check_conjunction, rtn_basis

    check_conjunction(conj)
    _same_frame(conj.object1, conj.object2)
    x1, x2 = conj.object1.inertial_state(), conj.object2.inertial_state()
    q1 = rtn_basis(x1[:3], x1[3:])
    g = np.zeros((6, 6))
    g[:3, :3] = g[3:, 3:] = q1
    rel = g.T @ (x2 - x1)
    cov = g.T @ (_rotated_covariance(conj.object1) + _rotated_covariance(conj.object2)) @ g
    r1 = x1[:3]
    w = float(np.linalg.norm(np.cross(r1, x1[3:]))) / float(r1 @ r1)
    # v_cw = v - w e_z x rho = v - w (-rho_y, rho_x, 0)
    t = np.eye(6)
    t[3, 1], t[4, 0] = w, -w
    cw_cov = t @ cov @ t.T
    # Symmetric to the last bit: the rotations' rounding leaves |P_ij - P_ji| up to ~1e3 eps
    # sqrt(P_ii P_jj) on strongly correlated covariances (Alfano case 5), the factorization's limit.
    return t @ rel, 0.5 * (cw_cov + cw_cov.T), w


def default_conjunction_window(conj: Any, hbr: float, n: float) -> Tuple[float, float]:
    """The window (s from TCA) of :func:`conjunction_monte_carlo_pc` when none is given."""
    from .conjunction import conjunction_pc

    validity = conjunction_pc(conj, hbr=hbr).validity
    if not validity.holds:
        return (-math.pi / n, math.pi / n)
    half = min(max(validity.duration / 2.0, 10.0), math.pi / n)
    return (-half, half)


def conjunction_encounter(conj: Any, hbr: Any, window: Any
                          ) -> Tuple[np.ndarray, np.ndarray, float, float, Tuple[float, float]]:
    """(x0, covariance, n, hbr, window) of a :class:`cwpy.Conjunction` for the Pc of one CW
    encounter: the state of :func:`conjunction_cw_state`, the message's HBR unless one is given,
    and :func:`default_conjunction_window` unless a window is given."""
    hbr = _conjunction_hbr(conj, hbr)
    x0, cov, n = conjunction_cw_state(conj)
    if window is None:
        window = default_conjunction_window(conj, hbr, n)
    return x0, cov, n, hbr, window


def conjunction_monte_carlo_pc(conj: Any, samples: int, *, hbr: Optional[float] = None,
                               window: Optional[Tuple[float, float]] = None,
                               model: Any = None, **options: Any) -> MonteCarloPc:
    """Monte Carlo Pc of a :class:`cwpy.Conjunction` (CW about object 1, t = 0 at TCA).

    Parameters
    ----------
    conj : Conjunction
    samples : int
    hbr : float, optional
        Combined hard-body radius, km; default the message's.
    window : (float, float), optional
        s from TCA. Default: when the short-encounter assumption holds, +- half the encounter
        duration of :class:`cwpy.ShortEncounterValidity` (at least +- 10 s); when it fails, +- half
        an orbit period (2 pi / n): a slow encounter's samples keep approaching long after the
        mean's closest approach (Alfano 2009 case 1: 0.149 over +- 1777 s, the validity window;
        0.216 from +- 14400 s on, where the published Monte Carlo is 0.2169-0.2175).
    model : SchweighartSedwick, optional
        Fly the samples under Schweighart-Sedwick instead of CW of the chief's rate (typically
        ``cwpy.SchweighartSedwick(|r1|, inclination of object 1)``). The state and covariance are
        the same (:func:`conjunction_cw_state`); the truth subsample is CW-only.
    **options
        Those of :func:`monte_carlo_pc` (seed, client, threads, confidence, progress, ...).

    Returns
    -------
    MonteCarloPc
    """
    x0, cov, n, hbr, window = conjunction_encounter(conj, hbr, window)
    options.setdefault("chief", conj.object1.inertial_state())
    if model is not None:
        return monte_carlo_pc(x0, cov, window, hbr, samples, model=model, **options)
    return monte_carlo_pc(x0, cov, window, hbr, samples, n=n, **options)
