"""The command line (cwpy.cli): every command runs, writes its files, JSON/CSV parse, bad
arguments exit 2 with a message naming the option, progress stays off stderr when not a TTY."""
import csv
import io
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import cwpy
from cwpy import scenarios
from cwpy.cli import main
from cwpy.cli.output import Progress

PNG = b"\x89PNG\r\n\x1a\n"


def _png(path):
    with open(path, "rb") as f:
        return f.read(8) == PNG and os.path.getsize(path) > 10000


@pytest.fixture(scope="module")
def demo_json(tmp_path_factory):
    out = tmp_path_factory.mktemp("demo")
    cap = io.StringIO()
    old, sys.stdout = sys.stdout, cap
    try:
        assert main(["demo", "--json", "--out", str(out), "--quiet"]) == 0
    finally:
        sys.stdout = old
    return json.loads(cap.getvalue()), out


def test_demo_json_and_figures(demo_json):
    d, out = demo_json
    assert d["scan"]["counts"] == {"r_max<=610": 971849, "r_max<=2000": 975061}
    assert d["scan"]["fast"] == 1606
    el = d["geometry"]["debris_elements"]
    assert el["a_km"] == pytest.approx(6479.6, abs=0.05) and el["i_deg"] == pytest.approx(15.6, abs=0.05)
    rows = d["maneuvers"]
    assert [r["vehicle"] for r in rows] == [v.name for v in scenarios.VEHICLES]
    for r, printed in zip(rows, scenarios.PRINTED_TABLE12):
        assert r["r_tc_printed_km"] == printed[0]
        if "r_tc_cvode_km" in r:
            assert r["r_tc_cvode_km"] == pytest.approx(r["r_tc_km"], rel=1e-8)
        assert r["d_closest_km"] < r["r_tc_km"] and r["success"]
        assert r["propellant_used_kg"] + r["propellant_left_kg"] == pytest.approx(r["dry_mass_kg"] / 5)
    assert rows[0]["r_tc_km"] == pytest.approx(37.67, abs=0.01)
    names = sorted(os.path.basename(f) for f in d["figures"])
    expected = {"fig09_v0_histogram_220km.png", "fig13_theta_phi_220km.png",
                "fig19_inertial_220km.png", "fig20_distance_linear.png", "fig24_distance_log.png"}
    assert expected <= set(names) and len(names) == 14
    for f in d["figures"]:
        assert os.path.dirname(f) == str(out) and _png(f)


def test_demo_text_and_default(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["--no-figures", "--quiet"]) == 0       # no command: demo
    out = capsys.readouterr().out
    assert "Table 12" in out and "33.91" in out and "37.67" in out
    assert "971849" in out and "1606" in out and "6479.6" in out
    assert not os.path.exists(tmp_path / "cwpy-demo")   # --no-figures writes nothing


def test_demo_csv(capsys):
    assert main(["demo", "--csv", "--no-figures", "-q"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert len(rows) == 10 and rows[6]["vehicle"] == "SOHO"
    assert float(rows[6]["r_tc_km"]) == pytest.approx(42.11, abs=0.01)


def test_map(capsys, tmp_path):
    args = ["map", "--theta-step", "30", "--phi-step", "30", "--tc-step", "100", "--quiet"]
    assert main(args + ["--json", "--out", str(tmp_path)]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["grid"] == [13, 7, 19] and d["cases"] == 13 * 7 * 19
    assert sum(d["hist_counts"]) == d["counts"]["r_max<=2000"]
    assert len(d["figures"]) == 2 and all(_png(f) for f in d["figures"])
    assert main(args + ["--csv"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert sum(int(r["count"]) for r in rows) == d["counts"]["r_max<=2000"]
    assert main(args) == 0
    assert "V0 histogram" in capsys.readouterr().out


def test_map_full_grid_counts(capsys):
    assert main(["map", "--json", "-q"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["counts"]["r_max<=2000"] == 975061 and d["fast"] == 1606


def test_evade(capsys, tmp_path):
    assert main(["evade", "--vehicle", "soho", "--json", "--out", str(tmp_path)]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["vehicle"] == "SOHO" and d["miss_tc_km"] == pytest.approx(42.11, abs=0.01)
    assert d["miss_tc_coast_km"] < 1e-9 and d["d_closest_km"] < d["miss_tc_km"]
    assert len(d["figures"]) == 2 and all(_png(f) for f in d["figures"])
    # the open problem: burn then coast
    assert main(["evade", "--vehicle", "Marte 1M", "--start", "2000", "--duration", "300",
                 "--window", "2500", "2800", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["burn_end_s"] == 2300.0 and d["t0_s"] == 2500.0 and d["t1_s"] == 2800.0
    assert d["propellant_used_kg"] == pytest.approx(0.029 * 300)
    assert main(["evade", "--csv", "--samples", "101"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert len(rows) >= 101 and set(rows[0]) == {"t_s", "r_coast_km", "r_thrust_km"}
    assert main(["evade", "--vehicle", "cbers2b"]) == 0
    assert "closest approach" in capsys.readouterr().out


def test_rendezvous_figure(capsys, tmp_path):
    assert main(["rendezvous", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "0.218699" in out and "1.30437e-03" in out
    assert _png(tmp_path / "fig01_homework_orbits.png")


@pytest.mark.parametrize("argv, option", [
    (["map", "--altitude", "-5"], "--altitude"),
    (["map", "--r0", "abc"], "--r0"),
    (["map", "--tc-min", "3000", "--tc-max", "1000"], "--tc-max"),
    (["map", "--threads", "0"], "--threads"),
    (["evade", "--vehicle", "Enterprise"], "--vehicle"),
    (["evade", "--scenario", "leo999"], "--scenario"),
    (["evade", "--window", "10", "5"], "--window"),
    (["evade", "--start", "5000"], "--start"),
    (["evade", "--mdot", "0"], "--mdot"),
    (["demo", "--vehicle-radius", "-1"], "--vehicle-radius"),
    (["demo", "--json", "--csv"], "--csv"),
    (["rendezvous", "--period", "nan"], "--period"),
])
def test_bad_arguments_exit_2(capsys, argv, option):
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert option in err


def test_bad_command_and_out_is_a_file(capsys, tmp_path):
    assert main(["frobnicate"]) == 2
    assert "frobnicate" in capsys.readouterr().err
    f = tmp_path / "file"
    f.write_text("x")
    assert main(["evade", "--out", str(f)]) == 2
    assert "--out" in capsys.readouterr().err


def test_progress_only_on_a_tty():
    class Tty(io.StringIO):
        def isatty(self):
            return True
    s = Tty()
    with Progress("work", 4, stream=s) as p:
        for _ in range(4):
            p.step()
    assert "4/4" in s.getvalue()
    s = Tty()
    with Progress("work", 4, quiet=True, stream=s) as p:
        p.step()
    assert s.getvalue() == ""
    s = io.StringIO()
    with Progress("work", 4, stream=s) as p:
        p.step()
    assert s.getvalue() == ""


def test_python_m_cwpy_subprocess_is_quiet():
    r = subprocess.run([sys.executable, "-m", "cwpy", "map", "--theta-step", "60", "--phi-step",
                        "60", "--tc-step", "600", "--json"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""                      # no progress bar when stderr is not a TTY
    assert json.loads(r.stdout)["grid"] == [7, 4, 4]
    r = subprocess.run([sys.executable, "-m", "cwpy", "map", "--r0", "-1"], capture_output=True,
                       text=True, timeout=120)
    assert r.returncode == 2 and "--r0" in r.stderr


def test_import_cwpy_does_not_import_matplotlib():
    code = "import sys, cwpy, cwpy.cli, cwpy.evasion; print('matplotlib' in sys.modules)"
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert r.stdout.strip() == "False", r.stderr
