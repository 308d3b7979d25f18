"""cwpy.verify_cam and cwpy.reference_encounter.fly_encounter: a CAM flown in the CVODE two-body
truth (cw/reference_encounter.hpp).

Independent references: the CDMs' own TCA and miss (NASA CARA's public conjunctions, EME2000), the
states propagated with scipy's DOP853 at rtol 1e-13 (not CVODE), the CW closed form of the burn's
deviation (cwpy.propagate, the model the design uses), and cwpy.conjunction_pc on the unburned
pair. Measured values: pytest -s prints them (``measured ...`` lines)."""

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

import cwpy
from cwpy.reference_encounter import encounter_burn, fly_encounter

pytestmark = pytest.mark.skipif(not cwpy.HAS_CVODE, reason="cwpy built without SUNDIALS CVODE")

CARA = Path(__file__).resolve().parents[1] / "data" / "cdm" / "cara"
FAST = sorted(p.name for p in CARA.glob("*_conj_*.cdm"))
MU = cwpy.MU_EARTH


def report(what, value):
    print(f"measured {what:<70s} {value:.3e}")


@dataclasses.dataclass(frozen=True)
class StandInVehicle:
    """Stand-in for cwpy.cam.Vehicle: the attributes verify_cam reads."""

    m0: float
    ve: float
    dry_mass: float


@dataclasses.dataclass(frozen=True)
class StandInCamDesign:
    """Stand-in for cwpy.cam.CamDesign (branch cam, cam_api.md): exactly the attributes
    verify_cam reads."""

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


VEHICLE = StandInVehicle(m0=500.0, ve=2.2, dry_mass=400.0)


def cw_deviation(conj, lead, duration, mdot, direction, vehicle=VEHICLE):
    """delta(TCA) of object 1 from the CW closed form about its orbit (cam_api.md's physics):
    the chief thrusts, so deputy minus chief from rest at the burn start is -delta."""
    x1 = conj.object1.inertial_state()
    r, v = np.linalg.norm(x1[:3]), np.linalg.norm(x1[3:])
    n = np.sqrt(MU * (2.0 / r - v * v / MU) ** 3)  # mean motion of object 1's orbit
    burn = cwpy.LinearMassBurn(m0=vehicle.m0, mdot=mdot, ve=vehicle.ve * np.asarray(direction),
                               on="chief", start=0.0, duration=duration,
                               dry_mass=vehicle.dry_mass)
    return -cwpy.propagate(np.zeros(6), lead, n=n, burns=[burn])


def linear_design(conj, lead, duration, mdot, direction, hbr=0.02, pc_max=1e-4):
    """A stand-in design whose miss after the burn is the rectilinear CW prediction: the
    relative state at TCA minus the deviation, its velocity made inertial (+ w x delta, w the
    angular rate of object 1's RSW), the miss its part across the new relative velocity."""
    delta = cw_deviation(conj, lead, duration, mdot, direction)
    x1 = conj.object1.inertial_state()
    w = np.array([0.0, 0.0, np.linalg.norm(np.cross(x1[:3], x1[3:])) / (x1[:3] @ x1[:3])])
    rho = conj.relative_state[:3] - delta[:3]
    v = conj.relative_state[3:] - (delta[3:] + np.cross(w, delta[:3]))
    e = v / np.linalg.norm(v)
    miss_vector = rho - e * (e @ rho)
    return StandInCamDesign(start_before_tca=lead, duration=duration, mdot=mdot,
                            direction=np.asarray(direction, dtype=float), vehicle=VEHICLE,
                            hbr=hbr, pc_max=pc_max, method="foster",
                            miss_vector_after=miss_vector,
                            miss_after=float(np.linalg.norm(miss_vector)))


def no_burn(conj, lead=600.0):
    return dataclasses.replace(linear_design(conj, lead, 60.0, 0.01, [0.0, -1.0, 0.0]),
                               duration=0.0, miss_vector_after=np.zeros(3), miss_after=0.0)


def two_body(t, y):
    out = np.empty_like(y)
    for k in (0, 6):
        r = y[k:k + 3]
        out[k:k + 3] = y[k + 3:k + 6]
        out[k + 3:k + 6] = -MU * r / np.linalg.norm(r) ** 3
    return out


# --- (a) the unburned pair flown back and forth reproduces the CDM's TCA and miss --------------

@pytest.mark.parametrize("name", FAST)
def test_unburned_pair_reproduces_the_cdm_miss(name):
    conj = cwpy.read_cdm(CARA / name)
    x1, x2 = conj.object1.inertial_state(), conj.object2.inertial_state()
    enc = fly_encounter(x1, x2, (-600.0, 600.0), burn=encounter_burn(
        linear_design(conj, 5400.0, 60.0, 0.01, [0.0, -1.0, 0.0])))
    assert enc.start_time == -5400.0  # flown back 1.5 h, then forward through the TCA
    nominal = enc.nominal
    assert nominal.local_minimum
    # The CDM's printed states are at the printed TCA (ms), rounded: the truth TCA of those
    # states is within a millisecond of it, and the miss is the CDM's to its printed digits.
    report(f"{name[:30]}: nominal truth TCA - CDM TCA (s)", nominal.time)
    report(f"{name[:30]}: truth miss - CDM MISS_DISTANCE (km)", nominal.miss - conj.miss_distance)
    r, v = x2[:3] - x1[:3], x2[3:] - x1[3:]
    rectilinear = np.linalg.norm(r - v * (r @ v) / (v @ v))
    report(f"{name[:30]}: truth miss - rectilinear miss of the states (km)",
           nominal.miss - rectilinear)
    # The CDM prints the TCA to 1 ms and MISS_DISTANCE to 1 m (its states in full): measured
    # over the eight |TCA| <= 2.5e-4 s and |miss - MISS_DISTANCE| <= 4.9e-4 km, inside half a
    # printed digit; truth - rectilinear <= 2.3e-7 km (the back-and-forth integration error).
    assert abs(nominal.time) <= 5e-4
    assert abs(nominal.miss - conj.miss_distance) <= 5e-4
    assert abs(nominal.miss - rectilinear) < 1e-6


def test_slow_encounter_nominal_pair():
    # Alfano's case 1 (relative speed 1.4 cm/s, the CW regime): the range is flat near TCA, so
    # the TCA is loosely determined (measured shift -0.025 s, i.e. 0.35 um of travel) while the
    # miss is sharp: measured 6.3e-8 km from the printed 5.049717 m.
    conj = cwpy.read_cdm(CARA.parent / "orekit" / "AlfanoTestCase01.cdm")
    ver = cwpy.verify_cam(conj, no_burn(conj))
    report("Alfano 1: nominal truth TCA - CDM TCA (s)", ver.nominal_tca_shift)
    report("Alfano 1: truth miss - CDM MISS_DISTANCE (km)", ver.miss_nominal_truth - conj.miss_distance)
    assert ver.local_minimum
    assert abs(ver.nominal_tca_shift) < 0.1
    assert abs(ver.miss_nominal_truth - conj.miss_distance) < 2e-7
    assert not ver.validity.holds  # the 2D Pc is not to be trusted here, and says so


# --- (c) the back-propagation against an independent integrator --------------------------------

def test_back_propagation_matches_dop853():
    integrate = pytest.importorskip("scipy.integrate")
    conj = cwpy.read_cdm(CARA / FAST[0])
    x1, x2 = conj.object1.inertial_state(), conj.object2.inertial_state()
    for back in (3000.0, 12000.0):
        enc = fly_encounter(x1, x2, (-back, 60.0))
        sol = integrate.solve_ivp(two_body, (0.0, -back), np.concatenate([x1, x2]),
                                  method="DOP853", rtol=1e-13, atol=1e-12)
        ref = sol.y[:, -1]
        d1 = np.linalg.norm(enc.object1_start[:3] - ref[:3])
        d2 = np.linalg.norm(enc.object2_start[:3] - ref[6:9])
        report(f"CVODE (rtol 1e-12) vs DOP853 (rtol 1e-13), {back:.0f} s back (km)", max(d1, d2))
        # Measured 1.0e-7 km (3000 s) and 9.1e-8 km (12000 s) at CVODE's rtol 1e-12
        # (CVODE vs Kepler's closed form: tests/reference/test_reference_encounter.cpp).
        assert max(d1, d2) < 1e-6


# --- (b) a burn: the truth against the CW prediction the design uses ---------------------------

@pytest.mark.parametrize("name", FAST[:4])
def test_burn_in_truth_against_the_linear_prediction(name):
    conj = cwpy.read_cdm(CARA / name)
    lead, duration, mdot = 2700.0, 60.0, 0.004  # 1.1 m/s
    direction = np.array([0.0, -1.0, 0.0])  # exhaust backwards: object 1 speeds up
    design = linear_design(conj, lead, duration, mdot, direction)
    ver = cwpy.verify_cam(conj, design)
    delta_cw = cw_deviation(conj, lead, duration, mdot, direction)
    dev = np.linalg.norm(delta_cw[:3])
    err = np.linalg.norm(ver.deviation[:3] - delta_cw[:3])
    x1 = conj.object1.inertial_state()
    e1 = np.linalg.norm(np.cross(x1[3:], np.cross(x1[:3], x1[3:])) / MU
                        - x1[:3] / np.linalg.norm(x1[:3]))
    a1 = 1.0 / (2.0 / np.linalg.norm(x1[:3]) - x1[3:] @ x1[3:] / MU)
    quadratic = 0.1 * np.sqrt(MU / a1 ** 3) * lead * dev / a1  # C++ test: 0.08-0.10 (n T) |delta| / a
    report(f"{name[:30]}: |delta(TCA)| (km)", dev)
    report(f"{name[:30]}: |delta_truth - delta_CW| / |delta|", err / dev)
    report(f"{name[:30]}:   eccentricity of object 1", e1)
    report(f"{name[:30]}:   quadratic part expected, 0.1 (n T) |delta| / a", quadratic)
    report(f"{name[:30]}: linearization error of the miss vector (km)", ver.linearization_error)
    report(f"{name[:30]}: TCA shift (s)", ver.tca_shift)
    # CW about an orbit of eccentricity e misses O(e) of the deviation, plus the quadratic part
    # (3.1e-4 to 3.7e-4 here): measured err / |delta| = 3.7e-4 to 1.6e-3 for e1 = 5.3e-4 to
    # 2.9e-3, below e1 + quadratic in every case but one (1.6e-3 against 1.3e-3).
    assert err / dev < 2.0 * (e1 + quadratic)
    # The miss vector moves by the deviation's encounter-plane part, and the RSW axes it is
    # written in turn by n t between the CDM's TCA and the truth's: its linearization error is
    # about err + n |tca_shift| |miss| (measured 0.47-1.01 of that estimate).
    n1 = np.sqrt(MU / a1 ** 3)
    bound = err + n1 * abs(ver.tca_shift) * ver.miss
    report(f"{name[:30]}: linearization error / (err + n |shift| |miss|)",
           ver.linearization_error / bound)
    assert ver.linearization_error <= 1.25 * bound
    # The burn moves the miss by about |delta| in the plane; the truth miss agrees with the
    # design's rectilinear miss to the linearization error.
    assert abs(ver.miss - ver.linear_miss) <= ver.linearization_error + 1e-9
    assert ver.miss_nominal_truth == pytest.approx(conj.miss_distance, abs=5e-4)  # printed in m
    assert ver.final_mass == pytest.approx(VEHICLE.m0 - mdot * duration, rel=1e-12)


def test_pc_without_a_burn_is_the_cdm_pc():
    conj = cwpy.read_cdm(CARA / FAST[0])
    ver = cwpy.verify_cam(conj, no_burn(conj))
    ref = cwpy.conjunction_pc(conj, hbr=0.02)
    report("Pc in truth (no burn) / conjunction_pc - 1", ver.pc / ref.pc - 1.0)
    # The truth TCA is the CDM's to < 1 ms and the Pc drops the along-v part: measured 1.1e-7.
    assert ver.pc == pytest.approx(ref.pc, rel=1e-6)
    assert ver.miss == pytest.approx(ver.miss_nominal_truth, abs=0.0)
    assert ver.sgp4_miss is None
    assert ver.validity.holds == ref.validity.holds


def test_a_cam_that_works_meets_the_threshold():
    conj = cwpy.read_cdm(CARA / FAST[0])
    before = cwpy.conjunction_pc(conj, hbr=0.02).pc
    # Exhaust backwards half an orbit ahead (0.26 m/s): a radial and along-track deviation.
    design = linear_design(conj, 2900.0, 30.0, 0.002, [0.0, -1.0, 0.0], pc_max=before / 100.0)
    ver = cwpy.verify_cam(conj, design)
    report("Pc before", before)
    report("Pc after in truth", ver.pc)
    report("miss after in truth (km)", ver.miss)
    report("miss after, linear (km)", ver.linear_miss)
    assert ver.pc < before / 100.0
    assert ver.meets == (ver.pc <= ver.pc_max and ver.miss >= design.hbr)
    assert ver.meets
    d = ver.to_dict()
    json.dumps(d)
    assert d["miss_km"] == ver.miss and d["pc"] == ver.pc and d["tca_utc"] == ver.tca.isoformat()
    assert ver.tca == conj.tca + __import__("datetime").timedelta(seconds=ver.tca_shift)


# --- (d) bad input ------------------------------------------------------------------------------

@pytest.mark.parametrize("change, match", [
    (dict(direction=np.array([0.0, -2.0, 0.0])), "design.direction: must be a unit vector"),
    (dict(mdot=-0.01), "mdot: mass flow must be finite and > 0"),
    (dict(vehicle=StandInVehicle(m0=500.0, ve=2.2, dry_mass=600.0)),
     "m0: initial mass must exceed the dry mass"),
    (dict(vehicle=StandInVehicle(m0=500.0, ve=0.0, dry_mass=400.0)),
     "ve: exhaust velocity must be finite and non-zero"),
    (dict(start_before_tca=float("nan")), "burn.start: must be finite"),
])
def test_bad_design_gets_a_named_error(change, match):
    conj = cwpy.read_cdm(CARA / FAST[0])
    design = dataclasses.replace(linear_design(conj, 600.0, 60.0, 0.01, [0.0, -1.0, 0.0]),
                                 **change)
    with pytest.raises(ValueError, match=match):
        cwpy.verify_cam(conj, design)


@pytest.mark.parametrize("kwargs, match", [
    (dict(window=(10.0, 20.0)), "window: must contain the epoch"),
    (dict(window=-5.0), "window: half-width must be finite and > 0"),
    (dict(rtol=0.0), "tolerances: rtol must be finite and > 0"),
    (dict(method="rk4"), "method"),
])
def test_bad_options_get_a_named_error(kwargs, match):
    conj = cwpy.read_cdm(CARA / FAST[0])
    with pytest.raises(ValueError, match=match):
        cwpy.verify_cam(conj, no_burn(conj), **kwargs)


def test_objects_in_different_frames_are_refused():
    conj = cwpy.read_cdm(CARA / FAST[0])
    other = dataclasses.replace(conj.object2, frame="ITRF")
    with pytest.raises(ValueError, match="object2.frame"):
        cwpy.verify_cam(dataclasses.replace(conj, object2=other), no_burn(conj))


def test_fly_encounter_checks_shapes():
    with pytest.raises(TypeError, match="object1"):
        fly_encounter(np.zeros(5), np.ones(6), (-1.0, 1.0))
