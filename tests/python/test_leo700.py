"""`cwpy demo --scenario leo700`: the dissertation's 700-km study as one command (issue 11).

The Strategy II counts are asserted against the printed ones (they reproduce exactly), Table 13
against an independent integrator, Table 4 against the printed values.
"""
import io
import json
import os
import sys

import pytest

import cwpy
from cwpy import scenarios
from cwpy.cli import main

PNG = b"\x89PNG\r\n\x1a\n"

#: Table 13 recomputed by an independent method: scipy.integrate.solve_ivp (DOP853, rtol = atol =
#: 3e-14) of the RSW CW equations with the thrust acceleration ve mdot / (M0 - mdot t), set up from
#: the dissertation's text alone (sphere point (109), collision velocity by numpy.linalg.solve of
#: the STM blocks, R_E = 6378 km, mu = 398600.4418, M0 = 1.2 M_V, equal CW1960 components of
#: ve = 0.5 km/s, thrust over [0, 2980 s]), r0 = 300 km. The integrator's own error, measured
#: against the same run at rtol 1e-13: 1.5e-13 relative. km, in scenarios.VEHICLES order.
IVP_R_TC_700 = (44.013346822581, 42.65913002045, 44.708338012509, 44.152642329283,
                43.734958191194, 42.529817276069, 48.224695915381, 43.201780096177,
                44.231384476694, 48.987592500115)


@pytest.fixture(scope="module")
def leo700():
    """The whole study without figures (3 x 975061 scan cases, 30 maneuvers with CVODE): 2.5 s
    on a quiet machine; the 42 figures would add ~20 s, so test_figures_written draws a subset."""
    cap = io.StringIO()
    old, sys.stdout = sys.stdout, cap
    try:
        assert main(["demo", "--scenario", "leo700", "--json", "--no-figures", "--quiet"]) == 0
    finally:
        sys.stdout = old
    return json.loads(cap.getvalue())


def test_strategy_ii_counts_700km(leo700):
    d = leo700
    for name in scenarios.LEO700:
        c = d["scenarios"][name]["counts"]
        within, fast = scenarios.PRINTED_COUNTS_700[name]
        assert (c["r_max<=2000"], c["V0>=1"]) == (within, fast)  # printed, reproduced exactly
        assert d["scenarios"][name]["scan"]["cases"] == 975061


def test_table_4(leo700):
    d = leo700
    for name in scenarios.LEO700:
        t = d["scenarios"][name]["table4"]
        assert abs(t["y_max_km"] - scenarios.PRINTED_YMAX_HOMOGENEOUS[name]) < 2e-5  # 5 decimals
        # the printed ratio has two significant digits
        assert t["radial_ratio"] == pytest.approx(scenarios.PRINTED_RADIAL_RATIO[name], rel=0.005)


def test_table_13_against_an_independent_integrator(leo700):
    d = leo700
    rows = d["table13"]
    assert [r["vehicle"] for r in rows] == [v.name for v in scenarios.VEHICLES]
    worst = 0.0
    for r, ref, printed in zip(rows, IVP_R_TC_700, scenarios.PRINTED_TABLE13):
        assert r["r_tc_printed_km"] == printed[0]
        assert r["thrust_N"] == pytest.approx(printed[1], abs=1e-9)
        for key in ("r100", "r300", "r500"):  # r(t_c) cannot depend on r0
            worst = max(worst, abs(r[f"r_tc_{key}_km"] - ref) / ref)
            if cwpy.HAS_CVODE:
                assert r[f"r_tc_cvode_{key}_km"] == pytest.approx(ref, rel=1e-9)  # measured 8.5e-12
    assert worst <= 1e-12  # measured 5.4e-14 (closed form vs solve_ivp)


def test_tables_9_11_and_every_maneuver(leo700):
    d = leo700
    for r, (dv, _, m_tc) in zip(d["table9"], scenarios.PRINTED_TABLE9):
        assert abs(r["M_tc_kg"] - m_tc) < 10.0 ** -len(repr(m_tc).split(".")[1]) * 1.000001
        assert abs(r["dv_x_km_s"] - dv) < 0.006
    assert len(d["table11"]) == 10 and all(28.0 < r["y_max_km"] < 31.0 for r in d["table11"])
    for name in scenarios.LEO700:
        rows = d["scenarios"][name]["maneuvers"]
        assert [m["vehicle"] for m in rows] == [v.name for v in scenarios.VEHICLES]
        assert all(m["success"] and m["r_max_km"] <= 2100.0 for m in rows)


def test_debris_orbits_figs_25_27(leo700):
    d = leo700
    for name in scenarios.LEO700:
        g = d["scenarios"][name]["geometry"]
        pv, printed = g["debris_elements_principal"], g["debris_elements_printed"]
        # JSON keys carry units (cli.output.KEY_UNITS)
        assert pv["a_km"] == pytest.approx(printed["a_km"], abs=2.0)
        assert pv["i_deg"] == pytest.approx(printed["i_deg"], abs=0.2)
        assert pv["nu_deg"] == pytest.approx(printed["nu_deg"], abs=0.5)
        # linear CW positions mapped to inertial are not exactly one conic: measured 2.2e-10
        # (r0 = 100 km), 9.1e-9 (300 km), 1.5e-8 (500 km), far inside the Gibbs tolerance
        assert abs(g["gibbs_coplanarity"]) < 1e-6


def test_figures_written(tmp_path):
    """The figure kinds of the study for r0 = 300 km and two vehicles (Figs 11, 15, 26, 30)."""
    from cwpy.cli import demo700
    sc = scenarios.SCENARIOS["leo700-r300"]
    res = {"per_scenario": {sc.name: demo700._scenario_study(sc, (0.005, 0.0005), None, False,
                                                             lambda: None)}}
    figs = demo700.figures(str(tmp_path), res, vehicles=("Mariner 3", "SCD-1"))
    names = {os.path.basename(f) for f in figs}
    assert names == {"fig11_v0_histogram_700km_r300.png", "fig15_theta_phi_700km_r300_tc2980.png",
                     "fig15b_theta_phi_700km_r300_max_over_tc.png", "fig26_inertial_700km_r300.png",
                     "fig30_distance_700km_r300_Mariner_3.png",
                     "appendix_distance_700km_r300_SCD-1.png"}
    for f in figs:
        with open(f, "rb") as fh:
            assert fh.read(8) == PNG
        assert os.path.dirname(f) == str(tmp_path)


def test_text_output(capsys):
    assert main(["demo", "--scenario", "leo700", "--no-figures", "--quiet"]) == 0
    out = capsys.readouterr().out
    for s in ("Table 4", "Table 9", "Table 11", "Table 13", "943087", "21608", "103376",
              "138.61", "44.71", "474.36989", "Fig 26"):
        assert s in out
