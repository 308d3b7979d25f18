"""The dissertation's Tables 5-13 recomputed (issue: variable-mass thrust, acceptance 3).

Arithmetic columns must reproduce the printed digits. Some printed numbers are truncated to the
digits shown (Table 8 prints Voyager 1's Delta v_x = 0.02994 as 0.02, Table 7 SOHO's
M(t_c) = 1974.636 as 1974), others rounded (Table 9 SCD-1's 123.696 as 123.7): "agrees" means within
one unit of the last printed digit. v_xf is the truncated orbital speed plus the printed Delta v_x.
Trajectory columns are checked closed form against CVODE; the printed ones do not reproduce and
are only compared in docs/dissertation-tables.md.
"""
import math

import numpy as np
import pytest

import cwpy
from cwpy import scenarios, tables


def decimals(printed) -> int:
    text = repr(printed)
    return len(text.split(".")[1]) if "." in text and not text.endswith(".0") else 0


def agrees(x: float, printed) -> bool:
    """x agrees with a printed value to its precision: within one unit of its last digit (the
    document truncates some values and rounds others)."""
    return abs(x - printed) < 10.0 ** -decimals(printed) * (1 + 1e-9)


@pytest.fixture(scope="module")
def results():
    return tables.tables(with_cvode=cwpy.HAS_CVODE)


def test_tables_5_6_mass_and_log_existence(results):
    for i, row in enumerate(results["leo220"]):
        assert row["M0"] == pytest.approx(scenarios.PRINTED_M0[i], abs=1e-9)
        assert agrees(row["M0_over_tc"], scenarios.PRINTED_M0_OVER_TC_220[i]), row["vehicle"]
    for i, row in enumerate(results["leo700-r300"]):
        if row["vehicle"] == "Voyager 1":
            # Erratum: Table 6 prints -0.29033557, which is 865.2 / 2980; M0 = 866.28 (its own
            # Table 5) gives -0.29069799.
            assert row["M0_over_tc"] == pytest.approx(-866.28 / 2980, rel=1e-15)
            assert not agrees(row["M0_over_tc"], scenarios.PRINTED_M0_OVER_TC_700[i])
        else:
            assert agrees(row["M0_over_tc"], scenarios.PRINTED_M0_OVER_TC_700[i]), row["vehicle"]
        # eq. (108): every chosen mdot keeps the log's argument positive over [0, t_c]
        sc = scenarios.SCENARIOS["leo700-r300"]
        assert sc.mdot[row["vehicle"]] < -scenarios.PRINTED_M0_OVER_TC_700[i]


@pytest.mark.parametrize("key, printed", [("leo220-ve1.7", scenarios.PRINTED_TABLE7),
                                          ("leo220", scenarios.PRINTED_TABLE8),
                                          ("leo700-r300", scenarios.PRINTED_TABLE9)])
def test_tables_7_8_9_delta_v_and_final_mass(results, key, printed):
    for row, (dv, vxf, m_tc) in zip(results[key], printed):
        assert agrees(row["dv_x"], dv), row["vehicle"]
        assert agrees(row["M_tc"], m_tc), row["vehicle"]
        # v_xf is either the exact sum or the orbital speed truncated to 2 decimals plus the
        # printed dv (the document mixes both)
        from_parts = math.trunc(row["v_orbit"] * 100) / 100 + dv
        assert agrees(row["v_xf"], vxf) or from_parts == pytest.approx(vxf, abs=1e-9), row["vehicle"]
        assert row["M_tc"] > row["mass"]  # no burnout before t_c in any printed case


def test_thrust_columns(results):
    for row, (_, thrust) in zip(results["leo220"], scenarios.PRINTED_TABLE12):
        assert row["thrust_N"] == pytest.approx(thrust, abs=1e-9)
    for row, (_, thrust) in zip(results["leo700-r300"], scenarios.PRINTED_TABLE13):
        assert row["thrust_N"] == pytest.approx(thrust, abs=1e-9)


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without SUNDIALS CVODE")
def test_trajectory_columns_closed_form_vs_cvode(results):
    worst = 0.0
    for rows in results.values():
        for row in rows:
            worst = max(worst, abs(row["r_tc"] - row["r_tc_cvode"]) / row["r_tc"])
    assert worst <= 1e-9  # measured 2.2e-11 (CVODE at rtol 1e-13)


def test_miss_distance_does_not_depend_on_the_initial_condition(results):
    # Linear dynamics: the coast part ends exactly at the origin (that is what v0 was chosen for),
    # so r(t_c) is the thrust part alone. The printed Table 13 values vary with the initial
    # condition although the model cannot make them do so.
    for a, b, c in zip(results["leo700-r100"], results["leo700-r300"], results["leo700-r500"]):
        assert a["r_tc"] == pytest.approx(b["r_tc"], rel=1e-9)
        assert a["r_tc"] == pytest.approx(c["r_tc"], rel=1e-9)
    for row in results["leo220"]:
        assert row["r_tc_coast"] <= 1e-9


def test_catalog_presets_and_errors():
    assert scenarios.vehicle("SOHO").dry_mass == 1850.0
    assert scenarios.scenario("leo220").tc == 2667.0
    with pytest.raises(ValueError, match=r"^name: unknown vehicle"):
        scenarios.vehicle("Apollo")
