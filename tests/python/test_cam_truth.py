"""design_cam flown in the nonlinear truth (issue 12 acceptance): on every test conjunction where a
maneuver is feasible, the plan's verified truth Pc is at most pc_max.

Independent check: cwpy.verify_cam integrates both objects under two-body gravity with CVODE (the
burn with its falling mass, in object 1's actual RSW axes) and finds the new TCA by root finding;
the design itself is the CW linear model. The ratio truth Pc / linear Pc is what design_cam's
pc_margin (5 %) must cover; its largest value here, measured, is 1.029 (CARA 000028654 vs 000041835
at pc_max = 1e-6).
"""
from __future__ import annotations

import pathlib
import warnings

import pytest

import cwpy
from cwpy.cam import PC_MARGIN

pytestmark = pytest.mark.skipif(not cwpy.HAS_CVODE, reason="the truth model needs CVODE")

DATA = pathlib.Path(__file__).parents[1] / "data" / "cdm"
PACKAGE = pathlib.Path(cwpy.__file__).resolve().parent
CASES = sorted((DATA / "cara").glob("*_conj_*.cdm")) + [PACKAGE / "data" / "sample_cdm.kvn"]
VEHICLE = cwpy.Vehicle(m0=1000.0, dry_mass=900.0, ve=2.2, mdot_range=(0.005, 0.05))


def _designed(path, pc_max):
    conj = cwpy.read_cdm(path)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cwpy.LinearizationWarning)
        return conj, cwpy.design_cam(conj, VEHICLE, pc_max)


@pytest.mark.parametrize("pc_max", [1e-4, 1e-6])
@pytest.mark.parametrize("path", CASES, ids=lambda p: p.name[:28])
def test_verified_truth_pc_is_under_pc_max(path, pc_max):
    conj, design = _designed(path, pc_max)
    assert design.feasible, design.reason
    assert design.pc_target == pytest.approx(pc_max * (1.0 - PC_MARGIN))
    if design.duration == 0.0:  # already under the target: no burn
        assert design.pc_before <= design.pc_target
        return
    truth = cwpy.verify_cam(conj, design)
    assert truth.meets and truth.pc <= pc_max and truth.miss >= design.hbr
    # the margin is needed, and it is enough: the linear-to-truth ratio stays within it
    assert truth.pc / design.pc_after < 1.0 / (1.0 - PC_MARGIN)


def test_zero_margin_shows_why_the_margin_exists():
    """Without the margin the design sits on pc_max and the truth can land just above it
    (measured: 1.0126e-4 for pc_max = 1e-4 on CARA 000028654 vs 000041835)."""
    path = next(p for p in CASES if p.name.startswith("000028654"))
    conj = cwpy.read_cdm(path)
    design = cwpy.design_cam(conj, VEHICLE, 1e-4, pc_margin=0.0)
    truth = cwpy.verify_cam(conj, design)
    assert design.pc_after == pytest.approx(1e-4, rel=1e-6)
    assert 1e-4 < truth.pc < 1.05e-4


def test_bad_margin_is_named():
    conj = cwpy.read_cdm(CASES[0])
    for bad in (-0.1, 1.0, float("nan")):
        with pytest.raises(ValueError, match="^pc_margin:"):
            cwpy.design_cam(conj, VEHICLE, 1e-4, pc_margin=bad)
