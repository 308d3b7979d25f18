"""Safe defaults (issue 17): the default design clears the required closest approach (checked by
an independent dense sampling of the closed form and by CVODE), and near-singular or non-linear
geometry carries a cwpy warning exactly where its bound is crossed (docs/contract.md,
"Warnings"); the CLI prints them on stderr and ``--strict`` turns them into errors."""

import math
import warnings

import numpy as np
import pytest

import cwpy
from cwpy import diagnostics, evasion
from cwpy.cli import EXIT_STRICT, main
from cwpy.collision import collision_case

R = 6378.0 + 220.0
N = cwpy.mean_motion(R)
HALF = math.pi / N  # 2666.855 s
README_R0 = np.array([1.0, -2.0, 0.5])
VEHICLE = dict(m0=780.0, dry_mass=650.0, ve=0.5, mdot_range=(0.01, 0.1))
RADII = (0.005, 0.0005)
REQUIRED = 1.0 + sum(RADII)


def _collision(tc):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cwpy.CwpyWarning)  # 2667 s is near half a period
        return np.r_[README_R0, cwpy.collision_velocity(README_R0, tc, N)]


def sampled_closest(x0, n, burns, t0, t1):
    """min |r(t)| over [t0, t1] by sampling the closed form every 0.05 s, then two rounds of
    2001 samples around each local minimum (smooth there: the error is ~v^2 h^2 / (8 d), below
    1e-12 km for the last step 5e-8 s). Independent of the core's certified scan."""
    t = np.linspace(t0, t1, int(math.ceil((t1 - t0) / 0.05)) + 1)
    r = np.linalg.norm(cwpy.propagate(x0, t, n, burns=burns)[:, :3], axis=1)
    interior = np.flatnonzero((r[1:-1] <= r[:-2]) & (r[1:-1] <= r[2:])) + 1
    best, best_t = float(min(r[0], r[-1])), float(t[0] if r[0] < r[-1] else t[-1])
    for i in interior:
        tc, h = t[i], t[1] - t[0]
        for _ in range(2):
            tt = np.linspace(max(t0, tc - h), min(t1, tc + h), 2001)
            rr = np.linalg.norm(cwpy.propagate(x0, tt, n, burns=burns)[:, :3], axis=1)
            k = int(np.argmin(rr))
            tc, h = tt[k], tt[1] - tt[0]
        if rr[k] < best:
            best, best_t = float(rr[k]), float(tc)
    return best, best_t


CASES = [(2667.0, "free"), (2667.0, "along-track"), (2667.0, "equal"), (2000.0, "free"),
         (2000.0, "normal"), (2000.0, "radial"), (2000.0, "equal"), (1500.0, "best-axis")]


@pytest.mark.parametrize("tc, direction", CASES)
def test_default_design_meets_the_required_closest_approach(tc, direction):
    x0 = _collision(tc)
    d = cwpy.min_propellant_burn(x0, tc, n=N, required_miss=1.0, hbr=RADII, direction=direction, **VEHICLE)
    assert d.metric == "closest-approach"
    assert d.miss_metric >= REQUIRED  # the core's certified closest approach
    sampled, t_min = sampled_closest(x0, N, [d.burn()], *d.window)
    # measured: the samples exceed the requirement by >= 7e-10 relative, and the certified
    # minimum lies below them by <= 2.3e-9 relative
    assert sampled >= REQUIRED
    assert d.miss_metric <= sampled * (1.0 + 1e-12)
    assert d.miss_metric == pytest.approx(sampled, rel=1e-8)
    assert d.d_closest == pytest.approx(sampled, rel=1e-8)  # cwpy.evasion's closest approach
    if cwpy.HAS_CVODE:
        tt = t_min + np.linspace(-0.5, 0.5, 201)
        ref = cwpy.integrate(x0, tt, N, burns=[d.burn()])
        # CVODE vs the closed form: 1e-10 relative at these distances (measured 4e-11)
        assert np.linalg.norm(ref[:, :3], axis=1).min() >= REQUIRED * (1.0 - 1e-9)


def test_the_issue_case_the_dissertation_metric_and_the_safe_default():
    """Normal-axis burn, 1 km at t_c = 2667 s: |r(t_c)| (by name) passes 0.38 m from the vehicle;
    the default refuses (no normal-only burn within the propellant moves the closest approach:
    z is decoupled from the in-plane motion, which collides)."""
    x0 = _collision(2667.0)
    at_tc = cwpy.min_propellant_burn(x0, 2667.0, n=N, required_miss=1.0, direction="normal", metric="tc", **VEHICLE)
    assert at_tc.miss_tc == pytest.approx(1.0, rel=1e-10)
    sampled, _ = sampled_closest(x0, N, [at_tc.burn()], *at_tc.window)
    assert sampled < 1e-3  # 3.8e-4 km
    with pytest.raises(ValueError, match="^required: .*unreachable"):
        cwpy.min_propellant_burn(x0, 2667.0, n=N, required_miss=1.0, direction="normal", **VEHICLE)


def test_evaluate_burn_reports_the_certified_closest_approach():
    x0 = _collision(2000.0)
    d = cwpy.min_propellant_burn(x0, 2000.0, n=N, required_miss=1.0, **VEHICLE)
    e = cwpy.evaluate_burn(x0, 2000.0, n=N, m0=VEHICLE["m0"], dry_mass=VEHICLE["dry_mass"], ve=VEHICLE["ve"], start=d.start, duration=d.duration, mdot=d.mdot)
    assert e.miss_metric == pytest.approx(d.miss_metric, rel=1e-12)
    # the encounter plane is a poor model of this slow encounter (2.7 m/s): its design falls short
    ep = cwpy.min_propellant_burn(x0, 2000.0, n=N, required_miss=1.0, metric="encounter-plane", **VEHICLE)
    assert ep.d_closest < 0.95


# ---- warnings ------------------------------------------------------------------------------

def _caught(fn, *args, **kw):
    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        fn(*args, **kw)
    return [w.category for w in got if issubclass(w.category, cwpy.CwpyWarning)]


def test_warning_classes_are_the_packages_own():
    assert issubclass(cwpy.CwpyWarning, UserWarning)
    assert issubclass(cwpy.LinearizationWarning, cwpy.CwpyWarning)
    assert issubclass(cwpy.IllConditionedWarning, cwpy.CwpyWarning)
    assert diagnostics.RCOND_MIN == cwpy._core.ILL_CONDITIONED_RCOND == 1e-2


def test_ill_conditioned_targeting_warns_only_near_the_singular_times():
    # 2667 s: 0.145 s after half a period, rcond 5.4e-5 (V0 = 3.46 km/s)
    assert _caught(cwpy.collision_velocity, README_R0, 2667.0, N) == [cwpy.IllConditionedWarning]
    # one period, 5333.71 s: the in-plane block is nearly singular
    assert _caught(cwpy.collision_velocity, README_R0, 5333.71, N) == [cwpy.IllConditionedWarning]
    # the bound: rcond = |sin nt| / nt crosses 1e-2 at 26.8 s after half a period
    t_bound = (math.pi + math.asin(1e-2 * (math.pi + 0.0268))) / N  # first-order start
    for _ in range(50):  # solve |sin(nt)| = 1e-2 nt by fixed point
        t_bound = (math.pi + math.asin(1e-2 * N * t_bound)) / N
    assert _caught(cwpy.collision_velocity, README_R0, t_bound - 0.5, N) == [cwpy.IllConditionedWarning]
    assert _caught(cwpy.collision_velocity, README_R0, t_bound + 0.5, N) == []
    # well-conditioned times, and z0 = 0 at half a period (the out-of-plane row is not solved)
    assert _caught(cwpy.collision_velocity, README_R0, 2000.0, N) == []
    assert _caught(cwpy.collision_velocity, [1.0, -2.0, 0.0], 2667.0, N) == []
    # a batch warns once, for its worst row
    assert _caught(cwpy.collision_velocity, README_R0, [2000.0, 2667.0, 5333.71], N) == \
        [cwpy.IllConditionedWarning]


def test_linearization_warns_where_the_bound_is_crossed():
    x_bad, x_good = _collision(2667.0), _collision(2000.0)
    assert _caught(evasion.evaluate, x_bad, N, [], 2667.0, R) == [cwpy.LinearizationWarning]
    assert _caught(evasion.evaluate, x_good, N, [], 2000.0, R) == []
    # the bounds themselves: (r_max/R)^2 = 1e-4, 2 y_max/R = 2e-2
    r_edge = 1e-2 * R
    assert not diagnostics.check_linearization(r_edge * (1 - 1e-9), 0.0, R, "test")
    with pytest.warns(cwpy.LinearizationWarning, match=r"\(r_max/R\)\^2 = 0\.0001"):
        assert diagnostics.check_linearization(r_edge * (1 + 1e-6), 0.0, R, "test")
    with pytest.warns(cwpy.LinearizationWarning, match=r"2 y_max/R = 0\.02"):
        assert diagnostics.check_linearization(0.0, r_edge * (1 + 1e-6), R, "test")
    # collision_case checks the coast when given R
    assert _caught(collision_case, README_R0, 2667.0, N, R=R) == \
        [cwpy.IllConditionedWarning, cwpy.LinearizationWarning]
    assert _caught(collision_case, README_R0, 2000.0, N, R=R) == []


@pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without CVODE")
@pytest.mark.parametrize("r0, theta, phi, tc", [(3.0, 27.0, 84.0, 2000.0), (30.0, 100.0, 40.0, 4200.0),
                                                (100.0, 200.0, 120.0, 3100.0),
                                                (300.0, 300.0, 60.0, 3900.0)])
def test_the_stated_error_envelope_of_the_linear_model(r0, theta, phi, tc):
    """The bound's meaning: the CW positions differ from the nonlinear two-body truth (CVODE) by
    at most LINEAR_ERROR_FACTOR (r_max/R) r_max over [0, t_c] (measured up to 14.9 on 84 cases;
    these four: 3-11)."""
    r = cwpy.collision.sphere_point(r0, theta, phi)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", cwpy.CwpyWarning)
        c = collision_case(r, tc, N)
    x0 = np.r_[r, c.v0]
    t = np.linspace(0.0, tc, 400)[1:]
    err = np.linalg.norm(cwpy.propagate(x0, t, N)[:, :3] -
                         cwpy.integrate(x0, t, N, model="nonlinear", a=R)[:, :3], axis=1).max()
    assert err <= diagnostics.LINEAR_ERROR_FACTOR * (c.r_max / R) * c.r_max


# ---- the CLI ---------------------------------------------------------------------------------

def test_cli_one_period_warns_and_strict_fails(capsys):
    assert main(["evade", "--tc", "5333.71", "--json", "-q"]) == 0
    err = capsys.readouterr().err
    assert "cwpy: warning: IllConditionedWarning:" in err
    assert "cwpy: warning: LinearizationWarning:" in err
    assert main(["evade", "--tc", "5333.71", "--json", "-q", "--strict"]) == EXIT_STRICT
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("cwpy: error: --strict: IllConditionedWarning:")


def test_cli_well_conditioned_runs_clean(capsys):
    assert main(["evade", "--tc", "2000", "--json", "-q", "--strict"]) == 0
    assert "warning" not in capsys.readouterr().err


@pytest.mark.parametrize("command", ["demo", "map", "evade", "design", "rendezvous"])
def test_every_command_has_strict(command):
    from cwpy.cli import COMMANDS, __version__
    from cwpy.cli.parser import build
    args = build("cwpy", __version__, COMMANDS).parse_args([command, "--strict"])
    assert args.strict is True
