"""Close-approach screening of two objects given by two-line elements (SGP4).

Needs the ``sgp4`` package (``pip install cwpy[tle]``), the standard SGP4 implementation
(Vallado et al. 2006, AIAA 2006-6753). States are in SGP4's TEME frame, km and km/s; times UTC.

:func:`screen_tle` samples the range-rate ``f(t) = dr . dv`` (``dr = r2 - r1``, ``dv = v2 - v1``,
so ``f = |dr| d|dr|/dt``) on a grid, keeps the intervals where f changes sign from - to + (a local
minimum of the range), and refines every one to the root of f with a bracketed Illinois
(modified regula falsi) iteration, all brackets at once through ``sgp4_array``: no Python loop
over the samples. The TCA is a root, not a sample. TLEs carry no covariance:
:meth:`TleApproach.to_conjunction` takes the user's.
"""

from __future__ import annotations

import dataclasses
import datetime as _dt
from typing import Any, Callable, List, Optional, Sequence, Tuple, Union

import numpy as np

from .conjunction import Conjunction, ConjunctionObject, relative_state_rtn

__all__ = ["TleApproach", "screen_tle"]

_J2000_JD = 2451545.0
_J2000 = _dt.datetime(2000, 1, 1, 12, tzinfo=_dt.timezone.utc)


def _satrec(tle: Any, name: str) -> Any:
    try:
        from sgp4.api import Satrec
    except ImportError:  # pragma: no cover - depends on the environment
        raise ImportError("TLE screening needs the sgp4 package: pip install cwpy[tle]") from None
    if isinstance(tle, Satrec):
        return tle
    if isinstance(tle, str):
        lines = [ln for ln in tle.strip().splitlines() if ln.strip()]
        tle = lines[-2:] if len(lines) >= 2 else lines
    if not (isinstance(tle, (tuple, list)) and len(tle) == 2 and all(isinstance(x, str) for x in tle)):
        raise ValueError(f"{name}: expected the two element lines (a pair of str, or a str "
                         "holding them), or an sgp4 Satrec")
    l1, l2 = tle[0].rstrip(), tle[1].rstrip()
    if not (l1.startswith("1 ") and l2.startswith("2 ")):
        raise ValueError(f"{name}: line 1 must start with '1 ' and line 2 with '2 '")
    for k, line in ((1, l1), (2, l2)):
        if len(line) != 69:
            raise ValueError(f"{name}: line {k} must have 69 characters, has {len(line)}")
        total = sum(int(c) if c.isdigit() else c == "-" for c in line[:68]) % 10
        if line[68] != str(total):
            raise ValueError(f"{name}: line {k} checksum is {line[68]}, the line sums to {total}")
    if l1[2:7] != l2[2:7]:
        raise ValueError(f"{name}: lines 1 and 2 name different satellites "
                         f"({l1[2:7].strip()}, {l2[2:7].strip()})")
    try:
        return Satrec.twoline2rv(l1, l2)
    except (ValueError, IndexError) as e:
        raise ValueError(f"{name}: malformed two-line elements ({e})") from None


def _utc(t: _dt.datetime, name: str) -> _dt.datetime:
    if not isinstance(t, _dt.datetime) or t.tzinfo is None:
        raise ValueError(f"{name}: expected a timezone-aware datetime (UTC)")
    return t.astimezone(_dt.timezone.utc)


class _Pair:
    """The two satellites and the window's time origin; states at seconds from the origin."""

    def __init__(self, sat1: Any, sat2: Any, start: _dt.datetime):
        self.sats = (sat1, sat2)
        delta = start - _J2000
        days = delta.days + delta.seconds / 86400.0
        self.jd0 = _J2000_JD + np.floor(days)
        self.fr0 = days - np.floor(days) + delta.microseconds / 86400e6
        self.start = start

    def states(self, t: np.ndarray) -> List[np.ndarray]:
        """r1, v1, r2, v2 at seconds t (arrays (N, 3), TEME)."""
        fr = self.fr0 + np.asarray(t, dtype=float) / 86400.0
        jd = np.full_like(fr, self.jd0)
        out = []
        for k, sat in enumerate(self.sats, start=1):
            err, r, v = sat.sgp4_array(jd, fr)
            if np.any(err != 0):
                bad = int(np.flatnonzero(err)[0])
                raise ValueError(f"tle{k}: SGP4 failed at t = {float(np.ravel(t)[bad]):.3f} s "
                                 f"after start (sgp4 error code {int(err[bad])})")
            out += [r, v]
        return out

    def range_rate(self, t: np.ndarray) -> np.ndarray:
        r1, v1, r2, v2 = self.states(t)
        out: np.ndarray = np.einsum("ij,ij->i", r2 - r1, v2 - v1)
        return out


def _illinois(f: Callable[[np.ndarray], np.ndarray], a: np.ndarray, b: np.ndarray, fa: np.ndarray, fb: np.ndarray,
              xtol: float, max_iter: int = 100) -> np.ndarray:
    """Roots of f in the brackets [a, b] (fa < 0 < fb), all brackets per call of f."""
    a, b, fa, fb = (np.array(x, dtype=float) for x in (a, b, fa, fb))
    side = np.zeros(a.shape, dtype=int)
    for _ in range(max_iter):
        active = (b - a) > xtol
        if not np.any(active):
            break
        c = np.where(active, (a * fb - b * fa) / (fb - fa), a)
        # Guard the secant point against round-off at the ends: bisect if it is outside.
        c = np.where((c <= a) | (c >= b), 0.5 * (a + b), c)
        fc = np.zeros_like(c)
        fc[active] = f(c[active])
        left = active & (fc < 0.0)
        right = active & (fc >= 0.0)
        # Illinois: halve the stale end's value when the same side is kept twice in a row.
        fb = np.where(left & (side == -1), fb / 2.0, fb)
        fa = np.where(right & (side == 1), fa / 2.0, fa)
        a, fa = np.where(left, c, a), np.where(left, fc, fa)
        b, fb = np.where(right, c, b), np.where(right, fc, fb)
        side = np.where(left, -1, np.where(right, 1, side))
        exact = active & (fc == 0.0)
        a, b = np.where(exact, c, a), np.where(exact, c, b)
    return np.where(np.abs(fa) <= np.abs(fb), a, b)


@dataclasses.dataclass(frozen=True)
class TleApproach:
    """A local minimum of the range between two SGP4 objects.

    Attributes
    ----------
    tca : datetime.datetime
        Time of closest approach, UTC (to the microsecond; ``seconds`` is exact).
    seconds : float
        TCA in seconds after the screening window's start.
    miss : float
        Range at TCA, km.
    relative_speed : float
        km/s.
    relative_state : ndarray, shape (6,)
        Object 2 relative to object 1 in object 1's RTN (RSW) axes, km and km/s (inertial
        relative velocity, as :func:`cwpy.conjunction.relative_state_rtn`).
    state1, state2 : ndarray, shape (6,)
        TEME states of the objects at TCA, km and km/s.
    """

    tca: _dt.datetime
    seconds: float
    miss: float
    relative_speed: float
    relative_state: np.ndarray
    state1: np.ndarray
    state2: np.ndarray
    names: Tuple[str, str] = ("OBJECT1", "OBJECT2")

    def to_conjunction(self, covariance1: Any, covariance2: Any, hbr: Optional[float] = None,
                       names: Optional[Sequence[str]] = None) -> Conjunction:
        """The approach as a Conjunction, with covariances the TLEs do not carry.

        Parameters
        ----------
        covariance1, covariance2 : array_like, shape (6, 6)
            Each object's position-velocity covariance in its own RTN frame, km^2, km^2/s,
            km^2/s^2 (``covariance_method`` is recorded as ``"USER"``).
        hbr : float, optional
            Combined hard-body radius, km.
        names : pair of str, optional
            Object names (default those given to :func:`screen_tle`).
        """
        names = tuple(names) if names is not None else self.names
        objs = [ConjunctionObject(name=n, designator=n, frame="TEME", state=s,
                                  covariance=np.asarray(c, dtype=float), covariance_method="USER")
                for n, s, c in zip(names, (self.state1, self.state2), (covariance1, covariance2))]
        return Conjunction(tca=self.tca, miss_distance=self.miss,
                           relative_speed=self.relative_speed,
                           relative_state=relative_state_rtn(objs[0], objs[1]),
                           object1=objs[0], object2=objs[1], hbr=hbr, source="TLE")


TleInput = Union[str, Tuple[str, str], object]


def screen_tle(tle1: TleInput, tle2: TleInput, start: _dt.datetime, stop: _dt.datetime,
               threshold: float, step: Optional[float] = None,
               names: Sequence[str] = ("OBJECT1", "OBJECT2")) -> List[TleApproach]:
    """Every close approach of two TLE objects under a distance threshold in a time window.

    Parameters
    ----------
    tle1, tle2 : str, pair of str, or sgp4.api.Satrec
        The two-line elements (a string holding both lines, optionally after a name line).
    start, stop : datetime.datetime
        The window, timezone-aware (UTC), start < stop.
    threshold : float
        Largest miss reported, km, > 0.
    step : float, optional
        Sampling step of the range-rate, s; default 1/100 of the shorter orbit period (two
        minima of the range closer than a step apart could be merged; shorten it for nearly
        co-orbital pairs).
    names : pair of str
        Names carried into :meth:`TleApproach.to_conjunction`.

    Returns
    -------
    list of TleApproach
        In time order; every local minimum of the range inside the window with miss <=
        threshold, its TCA the root of the range-rate to 1 microsecond.

    Raises
    ------
    ValueError
        Malformed elements, a bad window, threshold or step, or an SGP4 failure (decay) in the
        window.
    """
    sat1, sat2 = _satrec(tle1, "tle1"), _satrec(tle2, "tle2")
    start, stop = _utc(start, "start"), _utc(stop, "stop")
    span = (stop - start).total_seconds()
    if not span > 0.0:
        raise ValueError("stop: must be after start")
    if not (np.isfinite(threshold) and threshold > 0.0):
        raise ValueError("threshold: must be finite and > 0 (km)")
    if step is None:
        period = 2.0 * np.pi / max(sat1.no_kozai, sat2.no_kozai) * 60.0  # no_kozai: rad/min
        step = period / 100.0
    if not (np.isfinite(step) and step > 0.0):
        raise ValueError("step: must be finite and > 0 (s)")
    pair = _Pair(sat1, sat2, start)
    t = np.linspace(0.0, span, int(np.ceil(span / step)) + 1)
    f = pair.range_rate(t)
    i = np.flatnonzero((f[:-1] < 0.0) & (f[1:] >= 0.0))
    if i.size == 0:
        return []
    roots = _illinois(pair.range_rate, t[i], t[i + 1], f[i], f[i + 1], xtol=1e-6)
    r1, v1, r2, v2 = pair.states(roots)
    miss = np.linalg.norm(r2 - r1, axis=1)
    keep = np.flatnonzero(miss <= threshold)
    out = []
    for k in keep:  # one record per reported approach (not per sample)
        s1 = np.concatenate([r1[k], v1[k]])
        s2 = np.concatenate([r2[k], v2[k]])
        o1 = ConjunctionObject(names[0], names[0], "TEME", s1, np.zeros((6, 6)), "USER")
        o2 = ConjunctionObject(names[1], names[1], "TEME", s2, np.zeros((6, 6)), "USER")
        rel = relative_state_rtn(o1, o2)
        out.append(TleApproach(
            tca=start + _dt.timedelta(seconds=float(roots[k])), seconds=float(roots[k]),
            miss=float(miss[k]), relative_speed=float(np.linalg.norm(v2[k] - v1[k])),
            relative_state=rel, state1=s1, state2=s2, names=(names[0], names[1])))
    return out
