"""The homework (seed 001) reproduced exactly through the Python API."""
import math

import numpy as np
import pytest

import cwpy
from cwpy.cli import main
from cwpy.cli.rendezvous import homework_rendezvous


def test_homework_numbers():
    r = homework_rendezvous()
    assert r["a_km"] == pytest.approx(7136.6, abs=0.05)
    assert r["vz0_over_n_km"] == pytest.approx(-0.742606, abs=5e-7)
    assert r["dv_depart_km_s"][1] == pytest.approx(-5.5556e-5, abs=5e-10)
    assert r["dv_arrive_km_s"][1] == pytest.approx(5.5556e-5, abs=5e-10)
    assert r["dv_depart_km_s"][1] == pytest.approx(-1 / 18000, rel=1e-12)  # -n / (6 pi)
    assert r["dvz_km_s"] == pytest.approx(1.30437e-3, abs=5e-9)
    np.testing.assert_allclose(r["worst_case_miss_km"], [0.001, 0.218699, 0.001], atol=5e-7)


def test_full_solve_reports_the_singular_period():
    n = cwpy.mean_motion_from_period(6000.0)
    with pytest.raises(ValueError, match=r"^t: the in-plane block"):
        cwpy.rendezvous([0, -1, 1, 0, 0, -0.74 * n], 6000.0, n)


def test_rendezvous_lands_on_target(rng):
    n = 1.0e-3
    x0 = np.r_[rng.normal(size=3), 1e-3 * rng.normal(size=3)]
    target = np.r_[rng.normal(size=3), 1e-3 * rng.normal(size=3)]
    t = 2345.0
    d1, d2 = cwpy.rendezvous(x0, t, n, target=target)
    x = x0.copy()
    x[3:] += d1
    x = cwpy.propagate(x, t, n)
    x[3:] += d2
    np.testing.assert_allclose(x, target, rtol=0, atol=1e-12)


def test_cli_rendezvous_and_json(capsys):
    assert main(["rendezvous"]) == 0
    out = capsys.readouterr().out
    assert "0.218699" in out and "1.30437e-03" in out
    assert main(["rendezvous", "--json"]) == 0
    import json
    data = json.loads(capsys.readouterr().out)
    assert data["dvz_km_s"] == pytest.approx(1.30437e-3, abs=5e-9)


def test_cli_bad_argument_is_a_clear_error(capsys):
    assert main(["rendezvous", "--period", "-5"]) == 2
    assert "period:" in capsys.readouterr().err
