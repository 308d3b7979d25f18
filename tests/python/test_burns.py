"""Burns: the Python API contract, closed-form propagation with burns, errors, the CVODE reference
(CW and nonlinear models) and the rocket relations."""
import threading

import numpy as np
import pytest

import cwpy

needs_cvode = pytest.mark.skipif(not cwpy.HAS_CVODE, reason="built without SUNDIALS CVODE")

X0 = np.array([0.4, -2.1, 1.3, 2e-4, -1.5e-3, 7e-4])


def blockwise(a, b):
    """Worst normwise relative difference of the position and velocity blocks, per row."""
    a = np.atleast_2d(a)
    b = np.atleast_2d(b)
    pos = np.linalg.norm(a[:, :3] - b[:, :3], axis=1) / np.linalg.norm(b[:, :3], axis=1)
    vel = np.linalg.norm(a[:, 3:] - b[:, 3:], axis=1) / np.linalg.norm(b[:, 3:], axis=1)
    return max(pos.max(), vel.max())


def marte(**kw):
    args = dict(m0=780.0, mdot=0.1, ve=[0.3, -1.0, 0.9], on="chief", start=100.0,
                duration=2000.0, dry_mass=650.0)
    args.update(kw)
    return cwpy.LinearMassBurn(**args)


# ---- API contract ---------------------------------------------------------------------------------

def test_linear_burn_fields_and_burnout():
    b = marte()
    assert b.on == "chief" and b.m0 == 780.0 and b.mdot == 0.1
    np.testing.assert_array_equal(b.ve, [0.3, -1.0, 0.9])
    assert b.burns_out  # 130 kg / 0.1 kg/s = 1300 s < 2000 s
    assert b.end == pytest.approx(1400.0, rel=1e-15)
    assert b.effective_duration == pytest.approx(1300.0, rel=1e-15)
    assert b.end_mass == 650.0
    to_depletion = marte(duration=None)
    assert to_depletion.end == b.end
    cut = marte(duration=500.0)
    assert not cut.burns_out and cut.end == 600.0
    assert cut.end_mass == pytest.approx(730.0)
    np.testing.assert_allclose(b.mass([0.0, 100.0, 600.0, 1400.0, 5000.0]),
                               [780.0, 780.0, 730.0, 650.0, 650.0], rtol=1e-14)
    assert "LinearMassBurn(" in repr(b)


def test_on_is_required_and_explicit():
    with pytest.raises(TypeError):
        cwpy.LinearMassBurn(780.0, 0.1, [1.0, 0.0, 0.0])  # no `on`
    for bad in ("both", "Chief", None, 0):
        with pytest.raises(ValueError, match=r"^on:"):
            cwpy.LinearMassBurn(780.0, 0.1, [1.0, 0.0, 0.0], bad, duration=10.0)
    with pytest.raises(ValueError, match=r"^on:"):
        cwpy.ConstantAccelerationBurn([1e-6, 0.0, 0.0], "nobody", duration=1.0)


@pytest.mark.parametrize("kw, prefix", [
    (dict(mdot=0.0), "mdot:"),
    (dict(mdot=-0.1), "mdot:"),
    (dict(mdot=np.nan), "mdot:"),
    (dict(m0=650.0), "m0:"),
    (dict(m0=600.0), "m0:"),
    (dict(m0=np.inf), "m0:"),
    (dict(ve=[0.0, 0.0, 0.0]), "ve:"),
    (dict(ve=[0.0, np.nan, 1.0]), "ve:"),
    (dict(start=-1.0), "start:"),
    (dict(start=np.nan), "start:"),
    (dict(duration=-5.0), "duration:"),
    (dict(dry_mass=-1.0), "dry_mass:"),
    (dict(dry_mass=None, duration=None), "duration:"),
    (dict(dry_mass=None, duration=8000.0), "duration:"),  # would burn the whole 780 kg: (108)
])
def test_linear_burn_bad_input(kw, prefix):
    with pytest.raises(ValueError, match="^" + prefix):
        marte(**kw)


def test_core_messages_verbatim():
    with pytest.raises(ValueError) as exc:
        marte(mdot=0.0)
    assert str(exc.value) == "mdot: mass flow must be finite and > 0 (kg/s)"


def test_shapes_are_type_errors():
    with pytest.raises(TypeError, match=r"^ve:"):
        marte(ve=[1.0, 2.0])
    with pytest.raises(TypeError, match=r"^m0:"):
        marte(m0=[1.0, 2.0])
    with pytest.raises(TypeError, match=r"^burns:"):
        cwpy.propagate(X0, 1.0, 1e-3, burns=[1, 2])


def test_other_burn_types():
    e = cwpy.ExponentialMassBurn(chi=5.0, gamma=1e-3, ve=[0.0, 0.5, 0.0], on="deputy",
                                 start=10.0, duration=100.0, m0=130.0)
    assert e.end == 110.0
    assert e.mass(10.0) == pytest.approx(130.0 * 6.0)
    assert e.mass(110.0) == pytest.approx(130.0 * (5.0 + np.exp(-0.1)))
    with pytest.raises(ValueError, match=r"^duration:"):
        cwpy.ExponentialMassBurn(5.0, 1e-3, [0.0, 0.5, 0.0], "chief")
    with pytest.raises(ValueError, match=r"^chi:"):
        cwpy.ExponentialMassBurn(0.0, 1e-3, [0.0, 0.5, 0.0], "chief", duration=1.0)
    with pytest.raises(ValueError, match=r"^gamma:"):
        cwpy.ExponentialMassBurn(5.0, -1.0, [0.0, 0.5, 0.0], "chief", duration=1.0)
    c = cwpy.ConstantAccelerationBurn([1e-6, 0.0, 0.0], "chief", start=5.0, duration=10.0)
    assert c.end == 15.0
    with pytest.raises(ValueError, match=r"^duration:"):
        cwpy.ConstantAccelerationBurn([1e-6, 0.0, 0.0], "chief")
    with pytest.raises(ValueError, match=r"^accel:"):
        cwpy.ConstantAccelerationBurn([np.inf, 0.0, 0.0], "chief", duration=1.0)


def test_plan_errors_overlap_and_mass_bookkeeping(n_leo):
    a = marte(duration=500.0)  # 100..600
    overlapping = cwpy.ConstantAccelerationBurn([1e-6, 0, 0], "deputy", start=599.0, duration=5.0)
    with pytest.raises(ValueError, match=r"^burns:"):
        cwpy.propagate(X0, 1000.0, n_leo, burns=[a, overlapping])
    # burnout counts: the full-length burn ends at 1400 s, so 1400 s is free
    after = cwpy.ConstantAccelerationBurn([1e-6, 0, 0], "deputy", start=1400.0, duration=5.0)
    cwpy.propagate(X0, 2000.0, n_leo, burns=[marte(), after])
    # given in any order: sorted by start
    x1 = cwpy.propagate(X0, 2000.0, n_leo, burns=[after, marte()])
    x2 = cwpy.propagate(X0, 2000.0, n_leo, burns=[marte(), after])
    np.testing.assert_array_equal(x1, x2)
    # the chief's second burn cannot start heavier than the first one ended
    heavier = marte(start=2000.0, m0=731.0, duration=10.0)
    with pytest.raises(ValueError, match=r"^m0:"):
        cwpy.propagate(X0, 3000.0, n_leo, burns=[a, heavier])
    cwpy.propagate(X0, 3000.0, n_leo, burns=[a, marte(start=2000.0, m0=730.0, duration=10.0)])
    # too many arcs for the fixed-capacity plan
    many = [cwpy.ConstantAccelerationBurn([1e-7, 0, 0], "chief", start=10.0 * i, duration=1.0)
            for i in range(17)]
    with pytest.raises(ValueError, match=r"^burns:"):
        cwpy.propagate(X0, 1.0, n_leo, burns=many)


# ---- closed-form propagation ----------------------------------------------------------------------

def test_no_burns_is_the_homogeneous_path(n_leo):
    t = np.linspace(-100.0, 5000.0, 11)
    ref = cwpy.propagate(X0, t, n_leo)
    np.testing.assert_array_equal(cwpy.propagate(X0, t, n_leo, burns=None), ref)
    np.testing.assert_array_equal(cwpy.propagate(X0, t, n_leo, burns=[]), ref)
    # before the first burn: coast
    early = np.array([-100.0, 0.0, 50.0, 100.0])  # the burn starts at 100 s
    np.testing.assert_array_equal(cwpy.propagate(X0, early, n_leo, burns=[marte()]),
                                  cwpy.propagate(X0, early, n_leo))


def test_broadcasting_matches_elementwise(n_leo, rng):
    burns = [marte(), cwpy.ConstantAccelerationBurn([2e-6, -1e-6, 0.0], "deputy", start=2000.0,
                                                    duration=600.0)]
    x0 = np.r_[rng.normal(size=3), 1e-3 * rng.normal(size=3)] * np.ones((4, 1, 6))
    x0 = x0 + rng.normal(size=(4, 1, 6)) * 1e-3
    t = np.linspace(0.0, 4000.0, 5)
    out = cwpy.propagate(x0, t, n_leo, burns=burns)
    assert out.shape == (4, 5, 6)
    for i in range(4):
        for j in range(5):
            np.testing.assert_array_equal(out[i, j], cwpy.propagate(x0[i, 0], t[j], n_leo, burns=burns))
    # scalar t, single state -> (6,)
    assert cwpy.propagate(X0, 100.0, n_leo, burns=burns).shape == (6,)
    # float32 input and non-contiguous arrays are accepted
    xs = np.asfortranarray(np.tile(X0, (3, 1)).astype(np.float32))
    assert cwpy.propagate(xs, [1.0, 2.0, 3.0], n_leo, burns=burns).shape == (3, 6)


def test_split_burn_equals_its_halves(n_leo):
    whole = marte(duration=1000.0, dry_mass=None)
    halves = [marte(duration=400.0, dry_mass=None),
              marte(start=500.0, duration=600.0, m0=780.0 - 0.1 * 400.0, dry_mass=None)]
    t = np.linspace(0.0, 6000.0, 61)
    assert blockwise(cwpy.propagate(X0, t[1:], n_leo, burns=halves),
                     cwpy.propagate(X0, t[1:], n_leo, burns=whole)) <= 1e-12


def test_deputy_is_minus_chief(n_leo):
    z = np.zeros(6)
    t = np.linspace(0.0, 3000.0, 7)
    np.testing.assert_allclose(cwpy.propagate(z, t, n_leo, burns=marte(on="deputy")),
                               -cwpy.propagate(z, t, n_leo, burns=marte(on="chief")), rtol=0, atol=0)


def test_batch_runs_without_the_gil(n_leo):
    burns = [marte()]
    x0 = np.tile(X0, (200_000, 1))
    t = np.linspace(0.0, 5000.0, 200_000)
    ticks = []
    stop = threading.Event()

    def ticker():
        while not stop.is_set():
            ticks.append(1)
            stop.wait(0.001)

    th = threading.Thread(target=ticker)
    th.start()
    try:
        out = cwpy.propagate(x0, t, n_leo, burns=burns)
    finally:
        stop.set()
        th.join()
    assert out.shape == (200_000, 6) and np.isfinite(out).all()
    assert len(ticks) >= 2  # the other thread ran during the C++ batch


def test_vehicle_mass(n_leo):
    burns = [marte(duration=500.0), marte(start=2000.0, m0=700.0, duration=None)]
    np.testing.assert_allclose(cwpy.vehicle_mass(burns, [0.0, 300.0, 1000.0, 2000.0, 2250.0, 9e3],
                                                 "chief"),
                               [780.0, 760.0, 730.0, 700.0, 675.0, 650.0], rtol=1e-14)
    with pytest.raises(ValueError, match=r"^on:"):
        cwpy.vehicle_mass(burns, 0.0, "deputy")


# ---- CVODE reference ------------------------------------------------------------------------------

def plans():
    ve = [0.5 / np.sqrt(3)] * 3
    return {
        "dissertation, whole t_c": [cwpy.LinearMassBurn(780.0, 0.02, ve, "chief", duration=2667.0)],
        "burnout then coast": [marte()],
        "to depletion": [marte(duration=None, on="deputy")],
        "multi-arc": [
            marte(duration=500.0),
            cwpy.ConstantAccelerationBurn([2e-6, -1e-6, 5e-7], "deputy", start=800.0, duration=400.0),
            cwpy.ExponentialMassBurn(5.0, 1e-3, [0.2, -0.9, 0.4], "deputy", start=1500.0,
                                     duration=900.0, m0=100.0),
            marte(start=2600.0, m0=730.0, duration=None),
        ],
    }


@needs_cvode
@pytest.mark.parametrize("name", list(plans()))
def test_closed_form_matches_cvode(name, n_leo):
    burns = plans()[name]
    t = np.unique(np.r_[np.linspace(0.0, 6000.0, 61)[1:], [b.end for b in burns],
                        [b.start for b in burns if b.start > 0]])
    ref = cwpy.integrate(X0, t, n_leo, burns=burns, rtol=1e-12)
    got = cwpy.propagate(X0, t, n_leo, burns=burns)
    assert blockwise(got, ref) <= 1e-9  # measured <= 2e-11


@needs_cvode
def test_integrate_keeps_the_coast_path_and_checks_input(n_leo):
    t = np.linspace(0.0, 3000.0, 7)[1:]
    np.testing.assert_array_equal(cwpy.integrate(X0, t, n_leo, burns=[]), cwpy.integrate(X0, t, n_leo))
    with pytest.raises(ValueError, match=r"^model:"):
        cwpy.integrate(X0, t, n_leo, model="hill")
    with pytest.raises(ValueError, match=r"^R:"):
        cwpy.integrate(X0, t, n_leo, model="nonlinear", a=7000.0)
    with pytest.raises(ValueError, match=r"^mu:"):
        cwpy.integrate(X0, t, n_leo, model="nonlinear", mu=-1.0)
    with pytest.raises(ValueError, match=r"^burns:"):
        cwpy.integrate(X0, t, n_leo, burns=[marte(duration=500.0), marte(start=300.0, m0=700.0,
                                                                          duration=1.0)])


@needs_cvode
def test_nonlinear_converges_to_cw_like_r_squared_over_R():
    R = 6378.0 + 220.0
    n = cwpy.mean_motion(R)
    t = np.linspace(0.0, 4000.0, 9)[1:]
    ratios, diffs = [], []
    for eps in (1.0, 0.1, 0.01):
        # relative state and thrust scaled together: CW is linear in eps
        burns = [cwpy.LinearMassBurn(780.0, 0.05, eps * np.array([0.2, -0.3, 0.1]), "deputy",
                                     start=200.0, duration=1500.0)]
        x0 = eps * np.array([60.0, -50.0, 30.0, 0.04, -0.02, 0.01])
        lin = cwpy.integrate(x0, t, n, burns=burns)
        nl = cwpy.integrate(x0, t, n, burns=burns, model="nonlinear", a=R)
        size = np.linalg.norm(lin[:, :3], axis=1).max()
        diff = np.linalg.norm(nl[:, :3] - lin[:, :3], axis=1).max()
        diffs.append(diff)
        ratios.append(diff / (size ** 2 / R))
    assert diffs[1] / diffs[0] == pytest.approx(0.01, rel=0.05)
    assert diffs[2] / diffs[1] == pytest.approx(0.01, rel=0.05)
    assert ratios[2] == pytest.approx(ratios[1], rel=0.05) and ratios[2] < 10


@needs_cvode
def test_nonlinear_chief_thrust_moves_the_chief_not_the_frame():
    # Chief thrusting with the deputy initially on the chief: the relative state is the chief's
    # departure from the reference orbit, reversed; to first order it is the CW result.
    R = 6378.0 + 700.0
    n = cwpy.mean_motion(R)
    burn = cwpy.LinearMassBurn(1000.0, 0.01, [0.0, 1e-3, 0.0], "chief", duration=600.0)
    t = np.array([300.0, 600.0, 1200.0])
    nl = cwpy.integrate(np.zeros(6), t, n, burns=[burn], model="nonlinear")
    cw = cwpy.propagate(np.zeros(6), t, n, burns=[burn])
    assert blockwise(nl, cw) < 1e-5


# ---- rocket relations -----------------------------------------------------------------------------

def test_rocket_relations():
    assert cwpy.delta_v(3.0, 1000.0, 500.0) == pytest.approx(3.0 * np.log(2.0), rel=1e-15)
    assert cwpy.exhaust_velocity_from_isp(300.0) == pytest.approx(300.0 * cwpy.G0, rel=1e-15)
    assert cwpy.isp_from_exhaust_velocity(2.941995) == pytest.approx(300.0, rel=1e-15)
    assert cwpy.thrust(0.05, 1.7) == pytest.approx(0.085, rel=1e-15)  # kN
    assert cwpy.time_to_depletion(780.0, 650.0, 0.05) == pytest.approx(2600.0, rel=1e-15)
    assert cwpy.propellant_used(780.0, 650.0, 0.05, 1000.0) == pytest.approx(50.0, rel=1e-15)
    assert cwpy.propellant_used(780.0, 650.0, 0.05, np.inf) == 130.0
    cwpy.check_log_existence(780.0, -0.05, 2667.0)
    with pytest.raises(ValueError, match=r"^t:"):
        cwpy.check_log_existence(780.0, -0.05, 15600.0)
    with pytest.raises(ValueError, match=r"^mdot:"):
        cwpy.thrust(0.0, 1.0)
    with pytest.raises(ValueError, match=r"^m1:"):
        cwpy.delta_v(1.0, 500.0, 600.0)


@needs_cvode
def test_nonlinear_model_reproduces_exact_circular_orbits():
    # Independent two-body solutions in the rotating frame (no thrust): a deputy on a circular orbit
    # of radius R + d, started at phase angle a ahead, is at
    #   ((R + d) cos(a + dn t) - R, (R + d) sin(a + dn t), 0),  dn = sqrt(mu / (R + d)^3) - n.
    mu = cwpy.MU_EARTH
    R = 6378.0 + 400.0
    n = cwpy.mean_motion(R, mu)
    t = np.linspace(0.0, 3 * 2 * np.pi / n, 13)[1:]
    for d, a in [(0.0, 0.01), (5.0, 0.0), (-20.0, -0.003)]:
        rd = R + d
        dn = np.sqrt(mu / rd ** 3) - n
        pos = lambda tt: np.stack([rd * np.cos(a + dn * tt) - R, rd * np.sin(a + dn * tt),
                                   0.0 * tt], axis=-1)
        vel = lambda tt: np.stack([-rd * dn * np.sin(a + dn * tt), rd * dn * np.cos(a + dn * tt),
                                   0.0 * tt], axis=-1)
        x0 = np.r_[pos(np.array(0.0)), vel(np.array(0.0))]
        got = cwpy.integrate(x0, t, n, model="nonlinear", mu=mu)
        want = np.c_[pos(t), vel(t)]
        err = np.abs(got[:, :3] - want[:, :3]).max() / np.abs(want[:, :3]).max()
        assert err <= 1e-9, (d, a, err)
