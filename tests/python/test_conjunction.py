"""cwpy.conjunction_pc on public conjunctions with published Pc (NASA CARA), its dilution maximum
and its short-encounter validity report.

Published values: CARA Analysis Tools, DataFiles/PcTestCaseCDMs/CARA_PcMethod_Test_Conjunctions.xlsx
(columns HBR_m, Pc2D_NoAdj, Pc2D, Nc3D, ViolationsPc2D), for the CDMs kept in tests/data/cdm/cara.
``Pc2D`` is CARA's 2D Pc with the states moved to the actual (not millisecond-rounded) TCA: the
rectilinear closest approach, which is what conjunction_pc evaluates (it drops the component of
r along v). ``Pc2D_NoAdj`` takes the states as printed and |r| as the miss; we reproduce it by
feeding that convention to collision_probability. CARA states that Matlab versions alone move
these numbers by ~1e-8 relative (the spreadsheet's README); we measure <= 7.1e-10 against Pc2D
and <= 4.5e-9 against Pc2D_NoAdj on these eight (2.0e-8 against Pc2D over all 53 of CARA's CDMs).

Validity: CARA's ViolationsPc2D flags where its 2D Pc departs from its 3D Nc. Measured over all
53 CARA conjunctions: our report fails all 29 that CARA flags, and 5 of the 24 it does not (their
2D Pc is within 0.6 % of the 3D Nc; conservative). The eight kept here agree with CARA's flags.
"""

import dataclasses
import math
import pathlib

import numpy as np
import pytest

import cwpy
from cwpy.conjunction import EARTH_ROTATION_RATE, ConjunctionObject, rtn_basis

DATA = pathlib.Path(__file__).resolve().parents[1] / "data" / "cdm"
CARA = DATA / "cara"

# (Conjunction_ID, HBR_m, Pc2D_NoAdj, Pc2D, Nc3D, ViolationsPc2D) from the spreadsheet.
PUBLISHED = [
    ("000020580_conj_000022015_20210315_212955_20210313_065123", 10, 0.0006114791374065471,
     0.0006114793230828587, 0.0006126270913601531, 0),
    ("000025994_conj_000037558_20210324_151047_20210323_154356", 15, 0.021172782261112858,
     0.021173811560368256, 0.021191592654205112, 0),
    ("000043477_conj_000046952_20220130_183651_20220129_070200", 3.1, 0.00012941841104338147,
     0.00012941853594235998, 0.000129505612815583, 0),
    ("000028654_conj_000041835_20220106_193032_20220105_161142", 6, 0.0049977577395711285,
     0.004997760265103621, 0.0050020694811676114, 0),
    ("000025994_conj_000026132_20220224_100307_20220221_225515", 15, 0.0012125491429454116,
     0.0012161239807627223, 0.0012171318972798205, 0),
    ("000035946_conj_000030648_20221210_140311_20221206_003234", 20, 4.45453727663907e-23,
     4.454537276414265e-23, 0.0001521114715408984, 100),
    ("000043613_conj_000048526_20220521_201359_20220517_152316", 7, 1.1088425527984942e-06,
     1.1088425815007564e-06, 3.2675410665606885e-06, 100),
    ("000039574_conj_000039477_20220711_110033_20220705_220442", 8, 2.444474262376311e-05,
     2.4444742707127534e-05, 3.966101159250234e-07, 100),
]
IDS = [p[0][:24] for p in PUBLISHED]


def combined(conj):
    """Both RTN covariances rotated into the (EME2000) frame and summed; r, v; by hand."""
    out = []
    for o in (conj.object1, conj.object2):
        q = rtn_basis(o.state[:3], o.state[3:])
        out.append(q @ o.covariance[:3, :3] @ q.T)
    d = conj.object2.state - conj.object1.state
    return d[:3], d[3:], out[0] + out[1]


@pytest.mark.parametrize("cid, hbr_m, pc_noadj, pc2d, nc3d, violation", PUBLISHED, ids=IDS)
def test_pc_matches_cara_published_2d_pc(cid, hbr_m, pc_noadj, pc2d, nc3d, violation):
    conj = cwpy.read_cdm(CARA / f"{cid}.cdm")
    assert conj.hbr == pytest.approx(hbr_m * 1e-3, rel=1e-15)  # the message's COMMENT HBR
    res = cwpy.conjunction_pc(conj)
    assert res.pc == pytest.approx(pc2d, rel=2e-9)  # measured <= 7.1e-10
    # CARA's as-printed convention: |r| (not its part perpendicular to v) as the miss.
    r, v, cov = combined(conj)
    e = v / np.linalg.norm(v)
    perp = r - e * (e @ r)
    noadj = cwpy.collision_probability(perp * np.linalg.norm(r) / np.linalg.norm(perp), v, cov,
                                       hbr_m * 1e-3)
    assert noadj == pytest.approx(pc_noadj, rel=1e-8)  # measured <= 4.5e-9
    # The Pc the message prints (4 digits) is CARA's as-printed value, rounded.
    assert float(f"{pc_noadj:.3e}") == conj.collision_probability
    assert res.valid == (violation == 0)


def test_each_covariance_must_be_rotated_from_its_own_rtn():
    # Negative control: taking object 2's RTN covariance as if it were in object 1's RTN (the
    # mistake the issue warns of) misses the published Pc by far.
    cid, hbr_m, _, pc2d = PUBLISHED[0][:4]  # HST vs a Delta 2 stage: 0.56 off (measured)
    conj = cwpy.read_cdm(CARA / f"{cid}.cdm")
    q1 = rtn_basis(conj.object1.state[:3], conj.object1.state[3:])
    r, v, _ = combined(conj)
    wrong = q1 @ (conj.object1.covariance[:3, :3] + conj.object2.covariance[:3, :3]) @ q1.T
    pc_wrong = cwpy.collision_probability(r, v, wrong, hbr_m * 1e-3)
    assert abs(pc_wrong / pc2d - 1) > 0.5
    assert cwpy.conjunction_pc(conj).pc == pytest.approx(pc2d, rel=2e-9)


def test_itrf_states_give_the_same_pc():
    # The same conjunction expressed in a rotating Earth-fixed frame (rotated by an arbitrary
    # angle about z, velocities relative to the rotating frame): the Pc is frame-invariant.
    conj = cwpy.read_cdm(CARA / f"{PUBLISHED[0][0]}.cdm")
    a = 1.234
    rz = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
    w = np.array([0.0, 0.0, EARTH_ROTATION_RATE])

    def to_itrf(o):
        r, v = rz @ o.state[:3], rz @ o.state[3:]
        return dataclasses.replace(o, frame="ITRF", state=np.concatenate([r, v - np.cross(w, r)]))

    itrf = dataclasses.replace(conj, object1=to_itrf(conj.object1), object2=to_itrf(conj.object2))
    a_res, b_res = cwpy.conjunction_pc(conj), cwpy.conjunction_pc(itrf)
    assert b_res.pc == pytest.approx(a_res.pc, rel=1e-12)
    np.testing.assert_allclose(b_res.covariance, a_res.covariance, rtol=1e-9, atol=1e-15)


def test_dilution_maximum():
    for cid, hbr_m, *_ in PUBLISHED:
        res = cwpy.conjunction_pc(cwpy.read_cdm(CARA / f"{cid}.cdm"))
        assert res.pc_max >= res.pc
        # The reported scale on the combined covariance gives the reported maximum.
        r, v, cov = combined(cwpy.read_cdm(CARA / f"{cid}.cdm"))
        at = cwpy.collision_probability(r, v, res.dilution_scale * cov, hbr_m * 1e-3)
        assert at == pytest.approx(res.pc_max, rel=1e-9)
        assert res.diluted == (res.dilution_scale < 1)
        # Scaling the covariance by the optimum's neighbours lowers the Pc.
        for f in (0.9, 1.1):
            assert cwpy.collision_probability(r, v, f * res.dilution_scale * cov,
                                              hbr_m * 1e-3) < res.pc_max


def test_slow_encounter_is_reported_invalid():
    # Alfano (2009) case 1: 0.014 m/s relative speed, the textbook case for which 2D fails.
    conj = cwpy.read_cdm(DATA / "orekit" / "AlfanoTestCase01.cdm")
    res = cwpy.conjunction_pc(conj)
    # Its published 2D value (Alfano 2009, as CARA's Pc2D_Foster_UnitTest.m prints it from the
    # at-TCA tables): 1.46749549e-01; the CDM's rounded states give 4.2e-6 relative off it.
    assert res.pc == pytest.approx(1.46749549e-01, rel=1e-5)
    assert not res.valid and len(res.validity.reasons) == 2
    assert res.validity.duration_fraction > cwpy.conjunction.MAX_DURATION_FRACTION
    assert "FAILS" in str(res.validity) and "2D NOT VALID" in str(res)


def test_missing_hbr_and_mixed_frames():
    conj = cwpy.read_cdm(DATA / "orekit" / "CDMExample2.txt", check_covariance=False)
    assert conj.hbr is None
    with pytest.raises(ValueError, match="hbr: the conjunction gives no hard-body radius"):
        cwpy.conjunction_pc(conj)
    with pytest.raises(ValueError, match="hbr: hard-body radius must be finite and > 0"):
        cwpy.conjunction_pc(conj, hbr=-1.0)
    mixed = dataclasses.replace(conj, object2=dataclasses.replace(conj.object2, frame="GCRF"))
    with pytest.raises(ValueError, match="object2.frame: GCRF differs from object1's EME2000"):
        cwpy.conjunction_pc(mixed, hbr=0.01)
    with pytest.raises(ValueError, match="method"):
        cwpy.conjunction_pc(conj, hbr=0.01, method="patera")


def test_tle_approach_to_conjunction():
    tle = pytest.importorskip("test_tle")  # tests/python is on sys.path (conftest rootdir)
    approach = cwpy.screen_tle(tle.ISS, tle.DEBRIS, tle.START, tle.STOP, 100.0)[0]
    # Isotropic covariances are the same in every frame: the combined one is 2 s^2 I, so the Pc
    # is the 2D integral of N(0, 2 s^2 I) over the disk at the miss, whatever the rotations.
    s2 = 2.0 ** 2  # km^2
    cov = np.diag([s2, s2, s2, 1e-6, 1e-6, 1e-6])
    conj = approach.to_conjunction(cov, cov, hbr=0.02, names=("ISS", "DEBRIS"))
    assert conj.object1.frame == "TEME" and conj.object1.covariance_method == "USER"
    assert conj.miss_distance == approach.miss and conj.tca == approach.tca
    res = cwpy.conjunction_pc(conj)
    ref = cwpy.collision_probability_2d([approach.miss, 0.0], 2 * s2 * np.eye(2), 0.02)
    assert res.pc == pytest.approx(ref, rel=1e-9)


def test_conjunction_is_immutable():
    conj = cwpy.read_cdm(CARA / f"{PUBLISHED[0][0]}.cdm")
    with pytest.raises(ValueError):
        conj.object1.state[0] = 0.0
    with pytest.raises(dataclasses.FrozenInstanceError):
        conj.hbr = 1.0
    with pytest.raises(ValueError, match="frame"):
        ConjunctionObject("A", "1", "TOD", np.zeros(6), np.eye(6), "USER")
