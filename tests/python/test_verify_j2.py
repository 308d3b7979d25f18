"""verify_cam(gravity=...) (issue 16): a CAM design flown in the CVODE truth with Earth's zonal J2
(J2 to J4), and the SS and CW designs of one LEO conjunction measured in it (docs/j2.md).

Independent checks: the zonal truth with J2 = J3 = J4 = 0 is the two-body truth (the same numbers);
the unburned pair flown back to the burn start and forward again in the J2 field meets at the
CDM's TCA with the CDM's miss (the back-and-forth propagation in one field is consistent, whatever
the field); the J2 truth moves the burned pair's miss by the size the differential J2 acceleration
predicts. Measured values: pytest -s.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import cwpy
from cwpy.cli import cam as cli_cam
from cwpy.reference_encounter import GRAVITY_MODELS, encounter_burn, fly_encounter

pytestmark = pytest.mark.skipif(not cwpy.HAS_CVODE, reason="the truth model needs CVODE")

SAMPLE = Path(cwpy.__file__).resolve().parent / "data" / "sample_cdm.kvn"
VEHICLE = cwpy.Vehicle(m0=1000.0, dry_mass=900.0, ve=2.2, mdot_range=(0.005, 0.05))
SEARCH = dict(start_samples=16, duration_samples=12)
PC_MAX = 1e-6


@pytest.fixture(scope="module")
def sample():
    conj = cwpy.read_cdm(SAMPLE)
    designs = {m: cwpy.design_cam(conj, VEHICLE, PC_MAX, model=m, **SEARCH)
               for m in ("schweighart-sedwick", "cw")}
    return conj, designs


def test_zero_zonal_coefficients_are_the_two_body_truth(sample):
    conj, designs = sample
    x1, x2 = conj.object1.inertial_state(), conj.object2.inertial_state()
    burn = encounter_burn(designs["cw"])
    two = fly_encounter(x1, x2, (-300.0, 300.0), burn=burn)
    zero = fly_encounter(x1, x2, (-300.0, 300.0), burn=burn, gravity="j2-j4", j2=0.0, j3=0.0,
                         j4=0.0)
    assert zero.burned.time == two.burned.time
    assert np.array_equal(zero.burned.relative, two.burned.relative)
    assert np.array_equal(zero.deviation_rsw, two.deviation_rsw)
    assert np.array_equal(zero.object1_start, two.object1_start)


def test_the_ss_and_cw_designs_in_the_j2_truth(sample):
    """The measurement of docs/j2.md: each design flown in the two-body and the J2 truth."""
    conj, designs = sample
    rows = {}
    for name, d in designs.items():
        assert d.feasible and d.duration > 0.0
        for gravity in ("two-body", "j2"):
            v = cwpy.verify_cam(conj, d, gravity=gravity, window=300.0)
            rows[name, gravity] = v
            print(f"{name:>19s} design ({d.propellant * 1e3:.2f} g, linear Pc {d.pc_after:.3e}, "
                  f"miss {d.miss_after * 1e3:.2f} m) in {gravity:>8s}: Pc {v.pc:.4e}, miss "
                  f"{v.miss * 1e3:.3f} m, linearization error {v.linearization_error * 1e3:.3f} m, "
                  f"unburned miss {v.miss_nominal_truth * 1e3:.4f} m")
            assert v.gravity == gravity
            # the unburned pair, flown back and forth in the same field, meets as in the CDM
            assert v.miss_nominal_truth == pytest.approx(conj.miss_distance, abs=1e-6)
            assert abs(v.nominal_tca_shift) < 1e-4
    for name in designs:
        two, j2 = rows[name, "two-body"], rows[name, "j2"]
        # The J2 truth moves the burned pair by the differential J2 acceleration acting on the
        # deviation delta over the lead time T: ~ 3 n^2 J2 (R/r)^2 |delta| T^2 / 2 at most, a few
        # parts in 1e3 of |delta|; the two truths must differ, by less than that bound.
        d = designs[name]
        delta = float(np.linalg.norm(j2.deviation[:3]))
        n, lead = d.n, d.start_before_tca
        bound = 3.0 * n * n * cwpy.J2_EARTH * (cwpy.R_EARTH / 7091.0) ** 2 * delta * lead ** 2
        moved = float(np.linalg.norm(j2.miss_vector - two.miss_vector))
        print(f"{name}: J2 moves the burned miss by {moved * 1e3:.3f} m (|delta| "
              f"{delta * 1e3:.1f} m, bound {bound * 1e3:.3f} m)")
        assert 0.0 < moved < bound


def test_gravity_names_and_errors(sample):
    conj, designs = sample
    assert tuple(GRAVITY_MODELS) == cli_cam.TRUTH_GRAVITY
    with pytest.raises(ValueError, match="^gravity: 'j3' is not one of two-body, j2, j2-j4"):
        cwpy.verify_cam(conj, designs["cw"], gravity="j3")
    with pytest.raises(TypeError, match="^gravity: expected a name"):
        cwpy.verify_cam(conj, designs["cw"], gravity=2)
    x1, x2 = conj.object1.inertial_state(), conj.object2.inertial_state()
    with pytest.raises(ValueError, match="^j2: zonal coefficients need gravity="):
        fly_encounter(x1, x2, (-10.0, 10.0), j2=1e-3)
    with pytest.raises(ValueError, match="^body_radius: "):
        fly_encounter(x1, x2, (-10.0, 10.0), gravity="j2", body_radius=-1.0)


def test_cli_model_and_truth(capsys):
    """`cwpy cam --model schweighart-sedwick --truth j2` on the sample: the SS design, its J2
    verification."""
    import json

    from cwpy.cli import main
    assert main(["cam", "--json", "-q", "--trade-points", "0", "--model", "schweighart-sedwick",
                 "--truth", "j2", "--lead-time", "600", "2000"]) == 0
    r = json.loads(capsys.readouterr().out)
    assert r["design"]["model"] == "SS" and r["settings"]["model"] == "schweighart-sedwick"
    assert r["settings"]["truth"] == "j2" and r["verification"]["meets"]
