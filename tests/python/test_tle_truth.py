"""TLE acceptance (issue 12): cwpy.screen_tle finds the TCAs that dense SGP4 sampling plus an
independent refinement finds (scipy's brentq on the range rate of scalar sgp4 states), to 1 ms
and 1 m; and cwpy.verify_cam's SGP4 re-evaluation of the miss for a TLE conjunction."""

import dataclasses
import datetime as dt

import numpy as np
import pytest

import cwpy
from test_tle import DEBRIS, ISS, START, STOP

sgp4_api = pytest.importorskip("sgp4.api")
optimize = pytest.importorskip("scipy.optimize")


def report(what, value):
    print(f"measured {what:<70s} {value:.3e}")


def brentq_approaches(tle1, tle2, start, span, step=1.0):
    """Range-rate sign changes (- to +) on a dense grid, each refined by brentq (scalar sgp4)."""
    s1, s2 = (sgp4_api.Satrec.twoline2rv(*t) for t in (tle1, tle2))
    jd0, fr0 = sgp4_api.jday(start.year, start.month, start.day, start.hour, start.minute,
                             start.second + start.microsecond * 1e-6)

    def states(ts):
        _, r1, v1 = s1.sgp4(jd0, fr0 + ts / 86400.0)
        _, r2, v2 = s2.sgp4(jd0, fr0 + ts / 86400.0)
        return np.subtract(r2, r1), np.subtract(v2, v1)

    def range_rate(ts):
        dr, dv = states(ts)
        return float(dr @ dv)

    t = np.arange(0.0, span + step, step)
    fr = fr0 + t / 86400.0
    jd = np.full_like(fr, jd0)
    _, r1, v1 = s1.sgp4_array(jd, fr)
    _, r2, v2 = s2.sgp4_array(jd, fr)
    f = np.einsum("ij,ij->i", r2 - r1, v2 - v1)
    out = []
    for k in np.flatnonzero((f[:-1] < 0.0) & (f[1:] >= 0.0)):
        root = optimize.brentq(range_rate, t[k], t[k + 1], xtol=1e-9, rtol=1e-15)
        out.append((root, float(np.linalg.norm(states(root)[0]))))
    return out


def test_screening_matches_sampling_plus_brentq_to_1_ms_and_1_m():
    span = (STOP - START).total_seconds()
    threshold = 1e5  # every local minimum of the range in the day
    found = cwpy.screen_tle(ISS, DEBRIS, START, STOP, threshold)
    ref = [(t, d) for t, d in brentq_approaches(ISS, DEBRIS, START, span) if d <= threshold]
    assert len(ref) >= 20 and len(found) == len(ref)
    dt_worst = max(abs(a.seconds - t) for a, (t, _) in zip(found, ref))
    dd_worst = max(abs(a.miss - d) for a, (_, d) in zip(found, ref))
    report("screen_tle vs sampling + brentq: worst TCA difference (s)", dt_worst)
    report("screen_tle vs sampling + brentq: worst miss difference (km)", dd_worst)
    # Measured 1.4e-8 s and 9.7e-11 km over the 31 minima of the day (screen_tle refines to
    # 1 us; the sgp4 states are the same).
    assert dt_worst < 1e-3
    assert dd_worst < 1e-3


@dataclasses.dataclass(frozen=True)
class StandInVehicle:
    """Stand-in for cwpy.cam.Vehicle."""

    m0: float
    ve: float
    dry_mass: float


@dataclasses.dataclass(frozen=True)
class StandInCamDesign:
    """Stand-in for cwpy.cam.CamDesign (branch cam): exactly the attributes verify_cam reads."""

    start_before_tca: float
    duration: float
    mdot: float
    direction: np.ndarray
    vehicle: StandInVehicle
    hbr: float
    pc_max: float
    method: str
    miss_vector_after: np.ndarray
    miss_after: float


def tle_conjunction():
    a = min(cwpy.screen_tle(ISS, DEBRIS, START, STOP, 100.0), key=lambda x: x.miss)
    cov = np.diag([0.1, 1.0, 0.1, 1e-6, 1e-6, 1e-6]) ** 2
    return a, a.to_conjunction(cov, cov, hbr=0.02)


def design(duration, start_before_tca=3000.0):
    return StandInCamDesign(start_before_tca=start_before_tca, duration=duration, mdot=0.05,
                            direction=np.array([0.0, -1.0, 0.0]),
                            vehicle=StandInVehicle(m0=400000.0, ve=3.0, dry_mass=350000.0),
                            hbr=0.02, pc_max=1e-4, method="foster",
                            miss_vector_after=np.zeros(3), miss_after=0.0)


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="cwpy built without SUNDIALS CVODE")
def test_sgp4_miss_of_a_tle_conjunction():
    approach, conj = tle_conjunction()
    # No burn: SGP4's miss is the screening's.
    quiet = cwpy.verify_cam(conj, design(0.0), tles=(ISS, DEBRIS))
    report("sgp4_miss (no burn) - screen_tle miss (km)", quiet.sgp4_miss - approach.miss)
    report("truth miss (no burn) - screen_tle miss (km)", quiet.miss - approach.miss)
    # Measured 0 (the same SGP4 states; the miss is flat at the root) and, for the truth flown
    # back and forth from the TEME states, 1.8e-9 km.
    assert quiet.sgp4_miss == pytest.approx(approach.miss, abs=1e-9)
    assert quiet.miss == pytest.approx(approach.miss, abs=1e-6)
    # A burn (ISS-like mass, 50 g/s for 1000 s: ~0.4 m/s) 50 min before TCA.
    ver = cwpy.verify_cam(conj, design(1000.0), tles=(ISS, DEBRIS))
    moved = np.linalg.norm(ver.deviation[:3])
    report("|delta| at TCA (km)", moved)
    report("sgp4_miss - truth miss with the burn (km)", ver.sgp4_miss - ver.miss)
    report("truth miss with the burn - without (km)", ver.miss - quiet.miss)
    assert moved > 0.1
    assert abs(ver.miss - quiet.miss) > 0.05
    # Same deviation on both sides, nominal motions that agree at TCA: measured 2.3e-6 km.
    assert ver.sgp4_miss == pytest.approx(ver.miss, abs=1e-4)


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="cwpy built without SUNDIALS CVODE")
def test_sgp4_miss_needs_the_pair_of_elements():
    _, conj = tle_conjunction()
    with pytest.raises(ValueError, match="tles: expected the two objects' elements"):
        cwpy.verify_cam(conj, design(0.0), tles=(ISS,))
    ver = cwpy.verify_cam(conj, design(0.0))
    assert ver.sgp4_miss is None
    assert ver.tca == conj.tca + dt.timedelta(seconds=ver.tca_shift)
