"""cwpy.screen_tle against an independent search: dense SGP4 sampling (1 s) plus a bounded
minimisation of the range itself (scipy, scalar sgp4 calls), to 1 ms in TCA and 1 m in miss."""

import datetime as dt

import numpy as np
import pytest

import cwpy

sgp4_api = pytest.importorskip("sgp4.api")
optimize = pytest.importorskip("scipy.optimize")

UTC = dt.timezone.utc
# The ISS elements printed in the sgp4 package's documentation (epoch 2019-12-09).
ISS = ("1 25544U 98067A   19343.69339541  .00001764  00000-0  38792-4 0  9991",
       "2 25544  51.6439 211.2001 0007417  17.6667  85.6398 15.50103472202482")


def checksum(line):
    return str(sum(int(c) if c.isdigit() else c == "-" for c in line[:68]) % 10)


def crossing_tle(raan, inc, mean_anomaly, mean_motion):
    """A made-up debris TLE at the ISS's epoch and altitude in another plane."""
    l1 = "1 99999U 19999A   19343.69339541  .00000000  00000-0  00000-0 0  999"
    l2 = (f"2 99999 {inc:8.4f} {raan:8.4f} 0012000  90.0000 {mean_anomaly:8.4f} "
          f"{mean_motion:11.8f}    1")
    return l1 + checksum(l1), l2 + checksum(l2)


DEBRIS = crossing_tle(raan=231.2001, inc=71.6439, mean_anomaly=7.5, mean_motion=15.49)
START = dt.datetime(2019, 12, 9, 16, 38, 29, tzinfo=UTC)
STOP = START + dt.timedelta(days=1)


def reference_approaches(threshold):
    """Dense 1 s sampling of the range, then scipy's bounded minimisation of |r2 - r1|."""
    s1, s2 = (sgp4_api.Satrec.twoline2rv(*t) for t in (ISS, DEBRIS))
    jd0, fr0 = sgp4_api.jday(START.year, START.month, START.day, START.hour, START.minute,
                             START.second)
    t = np.arange(0.0, 86400.0 + 1.0, 1.0)
    fr = fr0 + t / 86400.0
    jd = np.full_like(fr, jd0)
    _, r1, _ = s1.sgp4_array(jd, fr)
    _, r2, _ = s2.sgp4_array(jd, fr)
    d = np.linalg.norm(r2 - r1, axis=1)
    minima = np.flatnonzero((d[1:-1] < d[:-2]) & (d[1:-1] <= d[2:])) + 1

    def rng(ts):
        a = s1.sgp4(jd0, fr0 + ts / 86400.0)[1]
        b = s2.sgp4(jd0, fr0 + ts / 86400.0)[1]
        return float(np.linalg.norm(np.subtract(b, a)))

    out = []
    for k in minima:
        res = optimize.minimize_scalar(rng, bounds=(t[k] - 1.0, t[k] + 1.0), method="bounded",
                                       options={"xatol": 1e-7})
        if res.fun <= threshold:
            out.append((res.x, res.fun))
    return out


def test_screening_matches_dense_sampling_and_refinement():
    threshold = 100.0
    found = cwpy.screen_tle(ISS, DEBRIS, START, STOP, threshold)
    ref = reference_approaches(threshold)
    assert len(ref) >= 4 and len(found) == len(ref)
    worst_t = worst_d = 0.0
    for a, (t_ref, d_ref) in zip(found, ref):
        worst_t = max(worst_t, abs(a.seconds - t_ref))
        worst_d = max(worst_d, abs(a.miss - d_ref))
        assert a.tca == START + dt.timedelta(seconds=a.seconds)
    # Measured: 2.7e-4 s and 4.4e-8 km; the reference's minimisation of the flat range limits
    # the first (where they differ, our miss is the smaller one).
    assert worst_t < 1e-3   # s
    assert worst_d < 1e-3   # km


def test_approach_record_is_consistent():
    a = cwpy.screen_tle(ISS, DEBRIS, START, STOP, 100.0)[0]
    d = a.state2 - a.state1
    assert a.miss == pytest.approx(np.linalg.norm(d[:3]), rel=1e-12)
    assert a.relative_speed == pytest.approx(np.linalg.norm(d[3:]), rel=1e-12)
    # At the TCA the range-rate vanishes: relative position perpendicular to relative velocity.
    assert abs(d[:3] @ d[3:]) / (a.miss * a.relative_speed) < 1e-9
    # RSW of object 1: rotation preserves lengths and the perpendicularity.
    assert np.linalg.norm(a.relative_state[:3]) == pytest.approx(a.miss, rel=1e-12)
    assert np.linalg.norm(a.relative_state[3:]) == pytest.approx(a.relative_speed, rel=1e-12)


def test_threshold_filters_and_satrec_input():
    all_ = cwpy.screen_tle(ISS, DEBRIS, START, STOP, 1e5)
    near = cwpy.screen_tle(sgp4_api.Satrec.twoline2rv(*ISS), "\n".join(DEBRIS), START, STOP, 100.0)
    assert [a.seconds for a in near] == [a.seconds for a in all_ if a.miss <= 100.0]
    assert len(all_) > len(near)


OTHER_NUMBER = DEBRIS[1][:2] + "99998" + DEBRIS[1][7:68]
OTHER_NUMBER += checksum(OTHER_NUMBER)


@pytest.mark.parametrize("kwargs, match", [
    (dict(tle1=("1 x", "2 y")), "tle1: line 1 must have 69 characters"),
    (dict(tle1=(ISS[0][:-1] + "0", ISS[1])), "tle1: line 1 checksum is 0, the line sums to 1"),
    (dict(tle2=(DEBRIS[0], OTHER_NUMBER)),
     "tle2: lines 1 and 2 name different satellites"),
    (dict(tle2=("2 a", "1 b")), "tle2: line 1 must start with '1 '"),
    (dict(tle1=42), "tle1: expected the two element lines"),
    (dict(start=dt.datetime(2019, 12, 9)), "start: expected a timezone-aware datetime"),
    (dict(stop=START), "stop: must be after start"),
    (dict(threshold=-1.0), "threshold: must be finite and > 0"),
    (dict(step=0.0), "step: must be finite and > 0"),
])
def test_bad_input(kwargs, match):
    args = dict(tle1=ISS, tle2=DEBRIS, start=START, stop=STOP, threshold=10.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        cwpy.screen_tle(**args)
