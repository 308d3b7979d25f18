"""CLI polish (issue 17): no command prints the help, matplotlib is optional, map --r0 0 is
rejected, the progress bar shows rate and ETA, JSON keys carry their units, CSV cells hold one
number each."""

import csv
import io
import json
import os
import subprocess
import sys

import pytest

from cwpy.cli import main
from cwpy.cli.output import NO_MATPLOTLIB, KEY_UNITS, Progress, with_units
from cwpy.cli.parser import MAIN_JOB

SMALL_MAP = ["map", "--theta-step", "60", "--phi-step", "60", "--tc-step", "600", "-q"]

# Run the CLI in a fresh interpreter where ``import matplotlib`` fails (None in sys.modules makes
# every import of it raise ImportError), as on a machine without the plot extra.
NO_MPL = ("import sys; sys.modules['matplotlib'] = None; from cwpy.cli import main; "
          "raise SystemExit(main(sys.argv[1:]))")


def _run_without_matplotlib(args, cwd):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in sys.path if p))
    return subprocess.run([sys.executable, "-c", NO_MPL, *args], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=900)


def test_no_command_prints_help_and_the_main_job(capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main([]) == 0
    out = capsys.readouterr().out
    assert "usage: cwpy" in out and "demo" in out and MAIN_JOB.split("(")[0].strip() in out
    assert os.listdir(tmp_path) == []  # no figures written into the working directory


@pytest.mark.parametrize("args", [[], ["demo", "--json", "--quiet"], SMALL_MAP + ["--out", "figs", "--json"],
                                  ["evade", "--tc", "2000", "--out", "figs"],
                                  ["design", "--tc", "2000", "--pareto", "2", "--out", "figs"],
                                  ["rendezvous", "--out", "figs"]])
def test_the_cli_runs_without_matplotlib(args, tmp_path):
    r = _run_without_matplotlib(args, tmp_path)
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    if "--out" in args or args[:1] == ["demo"]:
        assert r.stderr.count(NO_MATPLOTLIB) == 1  # one line says how to get the figures
        assert not (tmp_path / "figs").exists() and not (tmp_path / "cwpy-demo").exists()
    if "--json" in args:
        assert json.loads(r.stdout)["figures"] == []
    elif args:
        assert r.stdout.strip()  # the tables are printed


def test_map_rejects_r0_zero(capsys):
    assert main(["map", "--r0", "0"]) == 2
    err = capsys.readouterr().err
    assert "--r0" in err and "must be > 0 km" in err
    assert main(["evade", "--r0", "0"]) == 2


def test_map_histogram_is_logarithmic_by_default():
    from cwpy.cli import COMMANDS, __version__
    from cwpy.cli.parser import build
    p = build("cwpy", __version__, COMMANDS)
    assert p.parse_args(["map"]).log is True
    assert p.parse_args(["map", "--linear"]).log is False


class _Tty(io.StringIO):
    def isatty(self):
        return True


def test_progress_bar_shows_rate_and_eta():
    now = [100.0]
    stream = _Tty()
    bar = Progress("scan", 10, stream=stream, clock=lambda: now[0])
    now[0] += 2.0
    bar.step(4)  # 4 in 2 s: 2/s, 6 left: 3 s
    assert "4/10" in bar.line() and "2/s" in bar.line() and "ETA 0:03" in bar.line()
    now[0] += 1000.0
    bar.step(6)
    assert "10/10" in bar.line() and "in 16:42" in bar.line()
    bar.close()
    assert Progress("quiet", 3, quiet=True, stream=_Tty()).enabled is False
    assert Progress("not a tty", 3, stream=io.StringIO()).enabled is False


SUFFIXES = ("_km", "_s", "_kg", "_kg_s", "_km_s", "_rad_s", "_deg", "_N", "_km_s_per_kg",
            "_kg_per_s")
#: Keys of dimensionless values: counts, ratios, flags, a unit vector, probabilities, names.
DIMENSIONLESS = {"e", "success", "range_ratio", "radial_ratio", "cases", "non_singular", "fast",
                 "grid", "hist_counts", "count", "u", "gain_optimal_vs_equal",
                 "propellant_saving_vs_always_on", "before", "after", "pc_before", "pc_after",
                 "burns_out", "depletes", "figures", "scenario", "vehicle", "direction", "metric",
                 "on", "p_km"}


def _leaf_keys(obj, out):
    if isinstance(obj, dict):
        for k, v in obj.items():
            if isinstance(v, dict):
                _leaf_keys(v, out)
            elif v is not None:  # None: a comparison that was unreachable (a design dict)
                out.add(k)
    return out


@pytest.mark.parametrize("args", [["evade", "--tc", "2000"], ["rendezvous"], SMALL_MAP,
                                  ["design", "--tc", "2000", "--pareto", "2"]])
def test_json_keys_carry_their_units(args, capsys):
    assert main(args + ["--json", "-q"]) == 0
    keys = _leaf_keys(json.loads(capsys.readouterr().out), set())
    bare = sorted(k for k in keys if k not in DIMENSIONLESS and not k.endswith(SUFFIXES)
                  and not k.startswith(("r_max<=", "propellant_")))
    assert bare == []
    assert not set(KEY_UNITS) & keys  # no library name left unrenamed


def test_with_units_splits_the_mixed_state():
    d = with_units({"x0_rsw": [1, 2, 3, 4, 5, 6], "design": {"start": 1.0, "u": [1, 0, 0]}})
    assert d == {"r0_rsw_km": [1, 2, 3], "v0_rsw_km_s": [4, 5, 6],
                 "design": {"start_s": 1.0, "u": [1, 0, 0]}}


def test_csv_cells_hold_one_number_each(capsys):
    assert main(["rendezvous", "--csv"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert len(rows) == 1
    for key, cell in rows[0].items():
        assert not cell.startswith("[") and "," not in cell, key
    assert {"dv_depart_x_km_s", "dv_depart_y_km_s", "dv_depart_z_km_s", "r0_rsw_x_km"} <= set(rows[0])
