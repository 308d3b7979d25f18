"""burn_response(model=) and pareto_front(model=) under Schweighart-Sedwick (issue 16).

Independent checks: the SS response matrix column by column from the SS model's own state
propagation (linear_mass_propagate of a unit exhaust velocity from rest, then the coast), its
derivatives by central differences of that propagation, and the J2 = 0 model against CW.
"""
from __future__ import annotations

import math

import numpy as np
import pytest

import cwpy

R = 6378.137 + 500.0
MODEL = cwpy.SchweighartSedwick(R, math.radians(51.6))
TC, START, DURATION, M0, MDOT = 3000.0, 400.0, 300.0, 800.0, 0.05


def _flown(model, start=START, duration=DURATION, mdot=MDOT):
    """M by flying each unit exhaust velocity: rest -> SS thrust arc -> coast to TC."""
    cols = []
    for k in range(3):
        x = model.linear_mass_propagate(np.zeros(6), duration, M0, mdot, np.eye(3)[k])
        cols.append(model.propagate(x, TC - start - duration))
    return np.array(cols).T


def test_ss_burn_response_is_the_ss_flight():
    m, d_start, d_duration, d_mdot = cwpy.burn_response(TC, model=MODEL, start=START,
                                                        duration=DURATION, m0=M0, mdot=MDOT)
    ref = _flown(MODEL)
    err = np.abs(m - ref).max() / np.abs(ref).max()
    h = {"start": 1e-2, "duration": 1e-2, "mdot": 1e-6}
    fd = {
        "start": (_flown(MODEL, start=START + h["start"]) - _flown(MODEL, start=START - h["start"]))
        / (2 * h["start"]),
        "duration": (_flown(MODEL, duration=DURATION + h["duration"])
                     - _flown(MODEL, duration=DURATION - h["duration"])) / (2 * h["duration"]),
        "mdot": (_flown(MODEL, mdot=MDOT + h["mdot"]) - _flown(MODEL, mdot=MDOT - h["mdot"]))
        / (2 * h["mdot"]),
    }
    errs = {k: np.abs(v - fd[k]).max() / np.abs(fd[k]).max()
            for k, v in (("start", d_start), ("duration", d_duration), ("mdot", d_mdot))}
    print(f"SS burn_response vs SS flight {err:.2g}; derivatives vs central differences "
          + ", ".join(f"{k} {v:.2g}" for k, v in errs.items()))
    assert err < 1e-14  # measured 1.3e-16
    # central differences: truncation h^2 and rounding eps / h (measured 1.9e-12 .. 1.1e-11)
    assert max(errs.values()) < 1e-9
    # J2 moves it: the CW response differs
    cw_m = cwpy.burn_response(TC, n=MODEL.n, start=START, duration=DURATION, m0=M0, mdot=MDOT)[0]
    assert np.abs(cw_m - m).max() / np.abs(m).max() > 1e-4


def test_ss_at_zero_j2_is_cw_and_the_front_takes_the_model():
    zero = cwpy.SchweighartSedwick(R, math.radians(51.6), j2=0.0)
    ss = cwpy.burn_response(TC, model=zero, start=START, duration=DURATION, m0=M0, mdot=MDOT)
    cw = cwpy.burn_response(TC, n=zero.n, start=START, duration=DURATION, m0=M0, mdot=MDOT)
    for a, b in zip(ss, cw):
        assert np.abs(a - b).max() <= 1e-14 * np.abs(b).max()
    with pytest.raises(ValueError, match="^n, model:"):
        cwpy.burn_response(TC, n=zero.n, model=zero, start=START, duration=DURATION, m0=M0,
                           mdot=MDOT)
    r0 = np.array([0.4, -1.2, 0.3])
    phi = MODEL.stm(TC)
    x0 = np.concatenate([r0, -np.linalg.solve(phi[:3, 3:], phi[:3, :3] @ r0)])  # SS collision
    kw = dict(m0=M0, dry_mass=700.0, ve=2.0, mdot_range=0.05, misses=[0.3, 1.0], metric="tc")
    front = cwpy.pareto_front(x0, TC, model=MODEL, **kw)
    one = cwpy.min_propellant_burn(x0, TC, model=MODEL, m0=M0, dry_mass=700.0, ve=2.0,
                                   mdot_range=0.05, required_miss=1.0, metric="tc")
    assert front.feasible.all()
    assert front.propellant[1] == one.propellant
    assert front.propellant[0] < front.propellant[1]
