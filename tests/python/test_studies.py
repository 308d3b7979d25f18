"""The seeds' other studies as one command each (issue 11): theta-phi maps at a fixed t_c,
Strategy I, the homework's eq. (16), Gibbs on rounded textbook data, unclipped figure titles."""
import json
import math

import numpy as np
import pytest

import cwpy
from cwpy import plotting, scenarios
from cwpy.cli import main
from cwpy.cli.map import fixed_tc_map


def test_fixed_tc_map_is_v0_at_that_time():
    # Fig 13's caption: h = 220 km, r0 = 3 km, t_c = 2667 s. Independent: V0 from
    # cwpy.collision_velocity per direction, and the coast r_max from cwpy.max_range.
    th, ph = np.arange(0.0, 360.1, 45.0), np.arange(0.0, 180.1, 30.0)
    R = scenarios.R_E + 220.0
    n = cwpy.mean_motion(R)
    m = fixed_tc_map(220.0, 3.0, th, ph, 2667.0, 2000.0)
    assert m.shape == (th.size, ph.size)
    kept = 0
    for i, t in enumerate(th):
        for j, p in enumerate(ph):
            r = cwpy.collision.sphere_point(3.0, t, p)
            v = cwpy.collision_velocity(r, 2667.0, n)
            if cwpy.max_range(np.r_[r, v], 0.0, 2667.0, n=n)[1] <= 2000.0:
                assert m[i, j] == pytest.approx(np.linalg.norm(v), rel=1e-13)
                kept += 1
            else:  # t_c = 2667 s is near half a period: most out-of-plane cases fly far out
                assert np.isnan(m[i, j])
    assert 0 < kept < th.size * ph.size
    # a limit below r0 leaves every direction out
    assert np.all(np.isnan(fixed_tc_map(220.0, 3.0, th, ph, 2667.0, 2.0)))


def test_map_tc_fixed_and_labels(capsys, tmp_path):
    args = ["map", "--theta-step", "30", "--phi-step", "30", "--tc-step", "100", "--quiet"]
    assert main(args + ["--tc-fixed", "2667", "--json", "--out", str(tmp_path)]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["theta_phi_map_tc_s"] == 2667.0 and d["scenario"] == "strategy-II"
    assert any(f.endswith("_tc2667.png") for f in d["figures"])
    assert main(args + ["--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["theta_phi_map_tc_s"] is None  # the maximum over the t_c grid


def test_strategy_i_preset(capsys):
    # Strategy I (sec. 4.3): ends excluded, t_c from 1 s up to the period, r_max / R < 1 (37).
    argv = ["map", "--strategy", "I", "--theta-step", "30", "--phi-step", "30", "--tc-step", "50",
            "--json", "-q"]
    assert main(argv) == 0
    d = json.loads(capsys.readouterr().out)
    R = scenarios.R_E + 220.0
    period = 2 * math.pi / cwpy.mean_motion(R)
    assert d["scenario"] == "strategy-I"
    assert d["grid"] == [12, 6, math.ceil((period - 1.0) / 50.0)]
    assert d["r_max_limit_km"] == pytest.approx(R)
    assert main(["map", "--strategy", "I", "--theta-step", "30", "--phi-step", "30",
                 "--tc-step", "50", "-q"]) == 0
    assert "Strategy I scan" in capsys.readouterr().out


def test_homework_eq16_transfer_time(capsys):
    n = cwpy.mean_motion_from_period(6000.0)
    t, vy = cwpy.radial_free_transfer_time([0.0, -1.0, 1.0], 60.0, 12000.0, n=n)
    # eq. (16) vanishes where cos(pi t / 3000) = 1: t = 6000 s, the homework's printed value (an
    # mpmath root of the printed eq. (16) at 50 digits gives 6000 to 36 digits)
    assert t == pytest.approx(6000.0, rel=1e-14)  # measured 0 (Brent lands on 6000.0)
    assert vy == pytest.approx(-1.0 / 18000.0, rel=1e-12)  # -n / (6 pi), homework eq. (24)
    assert main(["rendezvous", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["transfer_time_s"] == pytest.approx(6000.0, rel=1e-14)
    assert d["dv_depart_km_s"][1] == pytest.approx(-1.0 / 18000.0, rel=1e-12)
    assert main(["rendezvous"]) == 0
    assert "transfer time (16)" in capsys.readouterr().out
    assert main(["rendezvous", "--search", "1", "5000"]) == 2
    assert "t_min, t_max:" in capsys.readouterr().err


def test_gibbs_accepts_5_digit_textbook_data():
    # Curtis, Orbital Mechanics for Engineering Students (2013), Example 5.1, as printed (km);
    # mu = 398600 as in the book.
    r1, r2, r3 = [-294.32, 4265.1, 5986.7], [-1365.5, 3637.6, 6346.8], [-2940.3, 2473.7, 6555.8]
    g = cwpy.gibbs(r1, r2, r3, mu=398600.0, full_output=True)
    # mpmath (40 digits) on the printed positions; the book prints (-6.2174, -4.0122, 1.5990)
    np.testing.assert_allclose(g.v2, [-6.2174018949467043, -4.0121652360703263,
                                       1.5989847283756949], rtol=1e-13)  # measured 9e-16
    np.testing.assert_allclose(g.v2, [-6.2174, -4.0122, 1.5990], atol=5e-5)
    assert g.coplanarity == pytest.approx(-6.118058187536811e-6, rel=1e-9)
    assert cwpy.gibbs_coplanarity(r1, r2, r3) == g.coplanarity
    np.testing.assert_array_equal(cwpy.gibbs(r1, r2, r3, mu=398600.0), g.v2)
    with pytest.raises(ValueError, match="coplanar"):
        cwpy.gibbs(r1, r2, r3, mu=398600.0, coplanar_tol=1e-6)


def test_titles_fit_in_the_figure(tmp_path, monkeypatch):
    """Every plotting function wraps its title inside the figure (no clipping)."""
    checked = []
    real_save = plotting._save

    def save(fig, path):
        fig.canvas.draw()
        box = fig.bbox
        texts = [fig._suptitle] + [t for ax in fig.axes
                                   for t in (ax.title, ax._left_title, ax._right_title)]
        for text in texts:
            if text is None or not text.get_text():
                continue
            ext = text.get_window_extent()
            assert ext.x0 >= box.x0 - 1 and ext.x1 <= box.x1 + 1 and ext.y1 <= box.y1 + 1, path
            checked.append(text.get_text())
        return real_save(fig, path)

    monkeypatch.setattr(plotting, "_save", save)
    long = ("Fig 15: directions (109) with r_max <= 2000 km at t_c = 2980 s, h = 700 km, "
            "r0 = 300 km; WWW MMM 0123456789 ") * 3
    t = np.linspace(0.0, 10.0, 11)
    plotting.relative_distance(str(tmp_path / "a.png"), t, {"c": t}, title=long)
    plotting.speed_histogram(str(tmp_path / "b.png"), np.arange(4.0), np.ones(3), title=long)
    plotting.theta_phi_map(str(tmp_path / "c.png"), np.arange(3.0), np.arange(2.0),
                           np.ones((3, 2)), title=long)
    plotting.inertial_trajectories(str(tmp_path / "d.png"), {"o": np.eye(3) * 7000.0},
                                   title=long, zoom=(np.zeros(3), 10.0), note="x\ny")
    plotting.miss_vs_propellant(str(tmp_path / "e.png"), {"f": ([1.0, 2.0], [1.0, 2.0])},
                                title=long)
    assert len(checked) >= 5
