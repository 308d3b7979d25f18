"""The input contract (docs/contract.md), case by case: every edge case the issue "Reliability"
lists gets an explicit test. Errors are ValueError (TypeError for wrong shapes/types) whose message
starts with the parameter's name and states the rule."""
import math
import warnings

import numpy as np
import pytest

import cwpy
from cwpy import collision

N = cwpy.mean_motion(6378.0 + 220.0)
X0 = np.array([0.4, -2.1, 1.3, 2e-4, -1.5e-3, 7e-4])
R0 = X0[:3]
BAD = [math.nan, math.inf, -math.inf]


def burn(**kw):
    args = dict(m0=780.0, mdot=0.1, ve=[0.3, -1.0, 0.9], on="chief", start=100.0,
                duration=600.0, dry_mass=650.0)
    args.update(kw)
    return cwpy.LinearMassBurn(**args)


def raises(exc, prefix):
    """pytest.raises whose message must start with `prefix` (the parameter's name)."""
    return pytest.raises(exc, match="^" + prefix.replace("(", r"\(").replace(")", r"\)"))


# ---- non-finite inputs anywhere -----------------------------------------------------------------

def _with(arr, i, v):
    a = np.array(arr, dtype=float)
    a.flat[i] = v
    return a


SCALAR_CALLS = [
    # (callable taking the bad value, expected message prefix)
    (lambda v: cwpy.mean_motion(v), "a: "),
    (lambda v: cwpy.mean_motion(7000.0, mu=v), "mu: "),
    (lambda v: cwpy.mean_motion_from_period(v), "period: "),
    (lambda v: cwpy.semi_major_axis_from_period(v), "period: "),
    (lambda v: cwpy.stm(10.0, n=v), "n: "),
    (lambda v: cwpy.stm(v, n=N), "t: "),
    (lambda v: cwpy.stm([0.0, v], n=N), "t: "),
    (lambda v: cwpy.propagate(X0, v, N), "t: "),
    (lambda v: cwpy.propagate(X0, 10.0, v), "n: "),
    (lambda v: cwpy.propagate(X0, v, N, burns=[burn()]), "t: "),
    (lambda v: cwpy.propagate_covariance(np.eye(6), v, N), "t: "),
    (lambda v: cwpy.collision_velocity(R0, v, N), "t: "),
    (lambda v: cwpy.collision_velocity(R0, 1000.0, v), "n: "),
    (lambda v: cwpy.targeting_velocity(R0, R0, v, N), "t: "),
    (lambda v: cwpy.rendezvous(X0, v, N), "t: "),
    (lambda v: cwpy.rendezvous(X0, 1000.0, v), "n: "),
    (lambda v: cwpy.null_out_of_plane(v, 1e-3, N), "z0, vz0: "),
    (lambda v: cwpy.null_out_of_plane(1.0, v, N), "z0, vz0: "),
    (lambda v: cwpy.worst_case_miss(1e-3, 1e-6, v, n=N), "t: "),
    (lambda v: cwpy.worst_case_miss(1e-3, 1e-6, 100.0, n=v), "n: "),
    (lambda v: cwpy.worst_case_miss(v, 1e-6, 100.0, n=N), "dr: "),
    (lambda v: cwpy.max_range(X0, v, 100.0, n=N), "t0, t1: "),
    (lambda v: cwpy.max_range(X0, 0.0, v, n=N), "t0, t1: "),
    (lambda v: cwpy.closest_approach(X0, 0.0, 100.0, n=v), "n: "),
    (lambda v: cwpy.max_radial(X0, 0.0, v, n=N), "t0, t1: "),
    (lambda v: collision.collision_case(R0, v, N), "t"),
    (lambda v: cwpy.collision_map(1.0, [0.0], [90.0], [100.0], v, 7000.0), "n: "),
    (lambda v: cwpy.collision_map(v, [0.0], [90.0], [100.0], N, 7000.0), "r0: "),
    (lambda v: cwpy.inertial_from_relative(X0, 0.0, a=v), "a: "),
    (lambda v: cwpy.inertial_from_relative(X0, v, a=7000.0), "t: "),
    (lambda v: cwpy.inertial_from_relative(X0, 0.0, a=7000.0, inc_deg=v), "inc, raan, u0: "),
    (lambda v: cwpy.relative_from_inertial(X0, 0.0, a=7000.0, mu=v), "mu: "),
    (lambda v: cwpy.gibbs([7000.0, 0, 0], [0, 7000.0, 0], [-7000.0, 1.0, 0], mu=v), "mu: "),
    (lambda v: cwpy.orbital_elements([7000.0, 0, 0], [0, 7.5, 0], mu=v), "mu: "),
    (lambda v: burn(m0=v), "m0: "),
    (lambda v: burn(mdot=v), "mdot: "),
    (lambda v: burn(start=v), "start: "),
    (lambda v: burn(dry_mass=v), "dry_mass: "),
    (lambda v: cwpy.ConstantAccelerationBurn([v, 0, 0], on="chief", duration=10.0), "accel: "),
    (lambda v: cwpy.ExponentialMassBurn(chi=v, gamma=1e-3, ve=[1, 0, 0], on="chief",
                                        duration=10.0), "chi: "),
]


@pytest.mark.parametrize("call,prefix", SCALAR_CALLS)
@pytest.mark.parametrize("bad", BAD, ids=["nan", "inf", "-inf"])
def test_non_finite_scalars_are_rejected(call, prefix, bad):
    with raises(ValueError, prefix):
        call(bad)


ARRAY_CALLS = [
    (lambda a: cwpy.propagate(a, 10.0, N), X0, "x0: "),
    (lambda a: cwpy.propagate(a, 10.0, N, burns=[burn()]), X0, "x0: "),
    (lambda a: cwpy.propagate_covariance(a, 10.0, N), np.eye(6), "P0: "),
    (lambda a: cwpy.collision_velocity(a, 1000.0, N), R0, "r0: "),
    (lambda a: cwpy.targeting_velocity(R0, a, 1000.0, N), R0, "rf: "),
    (lambda a: cwpy.rendezvous(a, 1000.0, N), X0, "x0: "),
    (lambda a: cwpy.rendezvous(X0, 1000.0, N, target=a), X0, "target: "),
    (lambda a: cwpy.max_range(a, 0.0, 100.0, n=N), X0, "x0: "),
    (lambda a: collision.collision_case(a, 1000.0, N), R0, "r0: "),
    (lambda a: cwpy.inertial_from_relative(a, 0.0, a=7000.0), X0, "rel: "),
    (lambda a: cwpy.relative_from_inertial(a, 0.0, a=7000.0), X0, "deputy: "),
    (lambda a: cwpy.relative_state_from_inertial(a, X0), X0 + 7000.0, "chief: "),
    (lambda a: cwpy.inertial_state_from_relative(X0 + 7000.0, a), X0, "rel: "),
    (lambda a: cwpy.gibbs(a, [0, 7000.0, 0], [-7000.0, 1.0, 0]), [7000.0, 0, 0], "r1, r2, r3: "),
    (lambda a: cwpy.orbital_elements([7000.0, 0, 0], a), [0, 7.5, 0], "r, v: "),
    (lambda a: burn(ve=a), [0.3, -1.0, 0.9], "ve: "),
]


@pytest.mark.parametrize("call,good,prefix", ARRAY_CALLS)
def test_non_finite_array_entries_are_rejected(call, good, prefix):
    call(np.array(good, dtype=float))  # the good value is accepted
    size = np.asarray(good).size
    for i in range(size):
        for bad in BAD:
            with raises(ValueError, prefix):
                call(_with(good, i, bad))


def test_sici_non_finite_is_elementwise_not_an_error():
    si, ci = cwpy.sici(np.array([math.nan, math.inf, -math.inf, 0.0]))
    assert math.isnan(si[0]) and math.isnan(ci[0])
    assert si[1] == pytest.approx(math.pi / 2) and ci[1] == 0.0
    assert si[2] == pytest.approx(-math.pi / 2) and ci[2] == 0.0
    assert si[3] == 0.0 and ci[3] == -math.inf


# ---- n <= 0 --------------------------------------------------------------------------------------

@pytest.mark.parametrize("n", [0.0, -0.0, -N, -1e300, 5e-324 * -1])
def test_non_positive_mean_motion(n):
    rule = "n: mean motion must be finite and > 0 (rad/s)"
    for call in (lambda: cwpy.stm(1.0, n=n), lambda: cwpy.propagate(X0, 1.0, n),
                 lambda: cwpy.propagate(X0, 1.0, n, burns=[burn()]),
                 lambda: cwpy.propagate_covariance(np.eye(6), 1.0, n),
                 lambda: cwpy.collision_velocity(R0, 1.0, n), lambda: cwpy.rendezvous(X0, 1.0, n),
                 lambda: cwpy.targeting_velocity(R0, R0, 1.0, n),
                 lambda: cwpy.null_out_of_plane(1.0, 0.0, n),
                 lambda: cwpy.worst_case_miss(0.0, 0.0, 1.0, n=n),
                 lambda: cwpy.max_range(X0, 0.0, 1.0, n=n), lambda: cwpy.max_radial(X0, 0.0, 1.0, n=n),
                 lambda: collision.collision_case(R0, 1.0, n),
                 lambda: cwpy.collision_map(1.0, [0.0], [0.0], [1.0], n, 7000.0)):
        with pytest.raises(ValueError) as info:
            call()
        assert str(info.value) == rule


# ---- t < 0 with thrust arcs ----------------------------------------------------------------------

def test_negative_times_with_burns_coast_backward():
    t = np.array([-5000.0, -1.0, 0.0, 50.0, 100.0])  # all before the burn (start 100 s)
    np.testing.assert_array_equal(cwpy.propagate(X0, t, N, burns=[burn()]), cwpy.propagate(X0, t, N))


def test_burn_start_before_the_epoch_is_rejected():
    with raises(ValueError, "start: arc start must be finite and >= 0"):
        burn(start=-1.0)


# ---- mdot <= 0, m0 <= dry mass, ve = 0 ------------------------------------------------------------

@pytest.mark.parametrize("mdot", [0.0, -0.1, -math.inf])
def test_mdot_must_be_positive(mdot):
    with raises(ValueError, "mdot: mass flow must be finite and > 0 (kg/s)"):
        burn(mdot=mdot)


@pytest.mark.parametrize("m0,dry", [(650.0, 650.0), (600.0, 650.0), (0.0, 0.0), (-1.0, 0.0)])
def test_m0_must_exceed_dry_mass(m0, dry):
    with raises(ValueError, "m0: "):
        burn(m0=m0, dry_mass=dry)


def test_zero_exhaust_velocity_is_rejected():
    for make in (lambda: burn(ve=[0.0, 0.0, 0.0]),
                 lambda: cwpy.ExponentialMassBurn(5.0, 1e-3, [0, 0, 0], on="chief", duration=1.0)):
        with raises(ValueError, "ve: exhaust velocity must be finite and non-zero (km/s)"):
            make()
    # A zero constant acceleration is a valid (empty) arc: it equals the coast.
    b = cwpy.ConstantAccelerationBurn([0.0, 0.0, 0.0], on="chief", start=0.0, duration=100.0)
    np.testing.assert_allclose(cwpy.propagate(X0, 500.0, N, burns=[b]), cwpy.propagate(X0, 500.0, N),
                               rtol=1e-14, atol=1e-17)


# ---- burns that outlast the propellant: burnout, not an error ------------------------------------

def test_burnout_is_an_ordinary_end_of_arc():
    long = burn(duration=5000.0)  # (780 - 650) / 0.1 = 1300 s of propellant
    assert long.burns_out and long.effective_duration == pytest.approx(1300.0, rel=1e-15)
    assert long.end_mass == 650.0
    exact = burn(duration=1300.0)
    t = np.linspace(0.0, 8000.0, 81)
    a, b = cwpy.propagate(X0, t, N, burns=[long]), cwpy.propagate(X0, t, N, burns=[exact])
    assert np.isfinite(a).all()
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-15)
    # To depletion (no cut-off) with a dry mass is also a burnout.
    assert burn(duration=None).burns_out


def test_burn_that_would_exhaust_the_whole_mass_is_rejected():
    with raises(ValueError, "duration: "):
        burn(dry_mass=None, duration=7800.0)  # m0 - mdot t = 0
    with raises(ValueError, "duration: "):
        burn(dry_mass=None, duration=None)


# ---- overlapping or unordered arcs ---------------------------------------------------------------

def test_overlapping_arcs_are_rejected():
    a = burn(start=0.0, duration=500.0, dry_mass=None)
    b = burn(start=400.0, duration=100.0, m0=700.0, dry_mass=None)
    with raises(ValueError, "burns: arcs must be in order of start time and must not overlap"):
        cwpy.propagate(X0, 1000.0, N, burns=[a, b])


def test_unordered_arcs_are_sorted_not_rejected():
    # The Python layer sorts a list of burns by start (burns.py); the C++ plan then validates order.
    a = burn(start=0.0, duration=100.0, dry_mass=None)
    b = burn(start=500.0, duration=100.0, m0=770.0, dry_mass=None)
    t = np.linspace(0.0, 2000.0, 21)
    np.testing.assert_array_equal(cwpy.propagate(X0, t, N, burns=[b, a]),
                                  cwpy.propagate(X0, t, N, burns=[a, b]))


def test_arcs_overlapping_through_burnout_are_rejected():
    a = burn(start=0.0, duration=5000.0)  # burns out at 1300 s
    b = burn(start=1000.0, duration=10.0, m0=650.0, dry_mass=600.0)
    with raises(ValueError, "burns: "):
        cwpy.propagate(X0, 2000.0, N, burns=[a, b])


# ---- singular targeting geometry -----------------------------------------------------------------

def test_half_period_out_of_plane_is_singular():
    with raises(ValueError, "t: sin(n t) = 0"):
        cwpy.collision_velocity([1.0, 0.0, 0.5], math.pi / N, N)
    # With z0 = 0 the out-of-plane row is already met: no failure.
    v = cwpy.collision_velocity([1.0, 0.0, 0.0], math.pi / N, N)
    assert np.isfinite(v).all() and v[2] == 0.0


@pytest.mark.parametrize("k", [1, 2, 7])
def test_whole_periods_are_singular_in_plane(k):
    t = 2.0 * math.pi * k / N
    with raises(ValueError, "t: the in-plane block of Phi_rv is singular"):
        cwpy.collision_velocity([1.0, -2.0, 0.0], t, N)
    with raises(ValueError, "t: "):
        cwpy.rendezvous(X0, t, N)
    # The homework's way out: along-track only (no radial impulse), z left alone.
    x0 = np.array([0.0, -2.0, 0.0, 0.0, 0.0, 0.0])
    dv1, dv2 = cwpy.rendezvous(x0, t, N, radial_impulse=False, out_of_plane=False)
    assert np.isfinite(dv1).all() and np.isfinite(dv2).all() and dv1[0] == 0.0


def test_second_in_plane_singularity():
    # tan(nt/2) = 3 nt / 8: first root nt = 8.83874284... (not 8.9868, the root of tan(x/2) = x/2)
    with raises(ValueError, "t: the in-plane block"):
        cwpy.collision_velocity([1.0, -2.0, 0.0], _second_root() / N, N)


def _second_root():
    f = lambda x: 8.0 * (1.0 - math.cos(x)) - 3.0 * x * math.sin(x)  # det(Phi_rv in plane) n^2
    lo, hi = 8.5, 8.95
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if (f(lo) > 0) == (f(mid) > 0) else (lo, mid)
    return lo


def test_zero_transfer_time_is_rejected():
    with raises(ValueError, "t: transfer time must be finite and non-zero (s)"):
        cwpy.collision_velocity(R0, 0.0, N)


def test_too_short_transfer_overflows_cleanly():
    # |r0| / t overflows double: a failure, never an inf/NaN velocity.
    with raises(ValueError, "t: the required velocity is not representable"):
        cwpy.collision_velocity([1e300, 1e300, 1e300], 1e-300, N)
    with raises(ValueError, "t: "):
        collision.collision_case([398600.0, 6.3, 6.3], 1.3e-310, 2 * math.pi)


# ---- grids with zero size or reversed bounds -----------------------------------------------------

def test_empty_batches():
    assert cwpy.stm(np.zeros(0), n=N).shape == (0, 6, 6)
    assert cwpy.propagate(np.zeros((0, 6)), np.zeros(0), N).shape == (0, 6)
    assert cwpy.propagate(X0, np.zeros(0), N, burns=[burn()]).shape == (0, 6)
    assert cwpy.propagate_covariance(np.eye(6), np.zeros(0), N).shape == (0, 6, 6)
    assert cwpy.collision_velocity(np.zeros((0, 3)), np.zeros(0), N).shape == (0, 3)
    si, ci = cwpy.sici(np.zeros(0))
    assert si.shape == ci.shape == (0,)


@pytest.mark.parametrize("axes", [([], [90.0], [100.0]), ([0.0], [], [100.0]), ([0.0], [90.0], [])])
def test_empty_collision_grid(axes):
    m = cwpy.collision_map(1.0, *axes, N, 7000.0)
    shape = tuple(len(a) for a in axes)
    assert m.r_max.shape == shape and m.v0_vec.shape == shape + (3,) and m.status.shape == shape
    assert m.count() == 0 and m.histogram([0.0, 1.0]).tolist() == [0]


def test_reversed_arc_bounds():
    with raises(ValueError, "t0, t1: arc bounds must be finite with t0 <= t1 (s)"):
        cwpy.max_range(X0, 100.0, 0.0, n=N)
    with raises(ValueError, "t0, t1: "):
        cwpy.closest_approach(X0, 100.0, 0.0, n=N)
    with raises(ValueError, "t0, t1: "):
        cwpy.max_radial(X0, 1.0, -1.0, n=N)
    # A zero-length arc is valid: the extremum is the end point.
    t, r = cwpy.max_range(X0, 50.0, 50.0, n=N)
    assert t == 50.0 and r == pytest.approx(np.linalg.norm(cwpy.propagate(X0, 50.0, N)[:3]))


def test_histogram_edges():
    m = cwpy.collision_map(1.0, [0.0, 90.0], [90.0], [600.0, 1200.0], N, 7000.0)
    with raises(ValueError, "edges: bin edges must be finite and strictly increasing"):
        m.histogram([1.0, 0.0])
    with raises(ValueError, "edges: need at least two bin edges"):
        m.histogram([1.0])


def test_map_counts_need_arrays_of_one_shape():
    """The private scans behind CollisionMap.count / count_fast / histogram pair speed and status
    with r_max by position: a shape other than r_max's (even of the same size) is a TypeError."""
    from cwpy import _core

    m = cwpy.collision_map(1.0, [0.0, 90.0, 180.0], [90.0], [600.0, 1200.0], N, 7000.0)
    r, v, st = m.r_max, m.v0, m.status
    assert r.shape == (3, 1, 2)
    ok = st == 0
    # numpy's counts of the same arrays: the scans agree where the shapes do
    assert _core.collision_counts(r, v, st, 2000.0, 1e-3) == (
        int(np.count_nonzero(ok & (r <= 2000.0))), int(np.count_nonzero(ok & (r <= 2000.0) & (v >= 1e-3))))
    edges = np.array([0.0, 1e-3, 1.0])
    assert _core.speed_histogram(v, r, st, 2000.0, edges).tolist() == \
        np.histogram(v[ok & (r <= 2000.0)], edges)[0].tolist()
    want = "expected an array of shape (3, 1, 2) (that of r_max)"
    for speed, status, name in ((v.reshape(6), st, "speed"), (v, st.reshape(3, 2), "status"),
                                (v[:2], st, "speed"), (v, st[..., :1], "status")):
        with raises(TypeError, f"{name}: {want}"):
            _core.collision_counts(r, speed, status, 2000.0, 0.0)
        with raises(TypeError, f"{name}: {want}"):
            _core.speed_histogram(speed, r, status, 2000.0, edges)


def test_non_positive_collision_times_are_per_case_status():
    m = cwpy.collision_map(1.0, [0.0], [90.0], [-10.0, 0.0, 600.0], N, 7000.0)
    assert m.status[0, 0].tolist() == [1, 1, 0]
    assert np.isnan(m.r_max[0, 0, :2]).all() and np.isfinite(m.r_max[0, 0, 2])


def test_stationary_and_zero_states_do_not_hang():
    # A range constant to rounding (g = r . r' = 0 identically) used to be bisected to full depth.
    for x0 in (np.zeros(6), np.array([0.0, -3.0, 0.0, 0.0, 0.0, 0.0])):
        t, r = cwpy.max_range(x0, 0.0, 6000.0, n=N)
        assert r == pytest.approx(np.linalg.norm(x0[:3]))
        t, r = cwpy.closest_approach(x0, 0.0, 6000.0, n=N)
        assert r == pytest.approx(np.linalg.norm(x0[:3]))


# ---- wrong shapes, non-contiguous and non-float64 arrays -----------------------------------------

@pytest.mark.parametrize("call,prefix", [
    (lambda: cwpy.propagate(np.zeros(5), 1.0, N), "x0: expected an array of shape"),
    (lambda: cwpy.propagate(np.zeros((2, 7)), 1.0, N), "x0: expected an array of shape"),
    (lambda: cwpy.propagate(5.0, 1.0, N), "x0: "),
    (lambda: cwpy.propagate_covariance(np.eye(5), 1.0, N), "P0: expected an array of shape (6, 6)"),
    (lambda: cwpy.collision_velocity(np.zeros(2), 1.0, N), "r0: "),
    (lambda: cwpy.targeting_velocity(np.zeros(3), np.zeros(4), 1.0, N), "rf: "),
    (lambda: cwpy.rendezvous(np.zeros(3), 1.0, N), "x0: "),
    (lambda: cwpy.rendezvous(X0, 1.0, N, target=np.zeros((6, 1))), "target: "),
    (lambda: cwpy.stm(1.0, n=[N]), "n: expected a scalar"),
    (lambda: cwpy.stm(1.0, n="fast"), "n: "),
    (lambda: cwpy.worst_case_miss(np.zeros(2), 0.0, 1.0, n=N), "dr: "),
    (lambda: cwpy.max_range(np.zeros(3), 0.0, 1.0, n=N), "x0: "),
    (lambda: cwpy.gibbs(np.zeros(2), np.zeros(3), np.zeros(3)), "r1: "),
    (lambda: cwpy.orbital_elements(np.zeros(3), np.zeros((3, 1))), "v: "),
    (lambda: cwpy.inertial_from_relative(np.zeros(3), 0.0, a=7000.0), "rel: "),
    (lambda: collision.collision_case(np.zeros(4), 1.0, N), "r0: "),
    (lambda: collision.collision_case(R0, [1.0, 2.0], N), "tc: "),
    (lambda: cwpy.max_range(X0, "zero", 1.0, n=N), "t0: "),
    (lambda: burn(ve=[1.0, 2.0]), "ve: "),
    (lambda: cwpy.propagate(X0, 1.0, N, burns=[object()]), "burns: "),
])
def test_wrong_shapes_and_types_are_type_errors(call, prefix):
    with raises(TypeError, prefix):
        call()


def test_mismatched_batch_lengths_are_value_errors():
    with raises(ValueError, "t: "):
        cwpy.propagate(np.zeros((3, 6)), np.zeros(2), N)
    with raises(ValueError, "tc: "):
        cwpy.collision_velocity(np.zeros((3, 3)) + 1.0, np.ones(2), N)


def test_non_contiguous_and_other_dtypes_are_accepted_and_equal():
    rng = np.random.default_rng(7)
    base = rng.normal(size=(40, 12)) * 1e-1
    x_strided = base[::2, ::2]                     # non-contiguous (20, 6)
    t_strided = np.linspace(0.0, 9000.0, 40)[::2]  # non-contiguous (20,)
    assert not x_strided.flags.c_contiguous and not t_strided.flags.c_contiguous
    ref = cwpy.propagate(np.ascontiguousarray(x_strided), np.ascontiguousarray(t_strided), N)
    np.testing.assert_array_equal(cwpy.propagate(x_strided, t_strided, N), ref)
    np.testing.assert_array_equal(cwpy.propagate(np.asfortranarray(x_strided), t_strided, N), ref)
    np.testing.assert_array_equal(cwpy.propagate(x_strided[::-1], t_strided[::-1], N), ref[::-1])
    np.testing.assert_array_equal(cwpy.stm(t_strided, n=N), cwpy.stm(np.ascontiguousarray(t_strided), n=N))
    # float32 / integer / big-endian inputs are converted to float64 (documented).
    x32 = x_strided.astype(np.float32)
    np.testing.assert_array_equal(cwpy.propagate(x32, t_strided, N),
                                  cwpy.propagate(x32.astype(np.float64), t_strided, N))
    ti = np.arange(0, 20, dtype=np.int32) * 100
    np.testing.assert_array_equal(cwpy.stm(ti, n=N), cwpy.stm(ti.astype(np.float64), n=N))
    xbe = x_strided.astype(">f8")
    np.testing.assert_array_equal(cwpy.propagate(xbe, t_strided, N), ref)
    # A strided 0-stride broadcast view (numpy.broadcast_to) is also fine.
    xb = np.broadcast_to(X0, (5, 6))
    np.testing.assert_array_equal(cwpy.propagate(xb, 100.0, N), np.tile(cwpy.propagate(X0, 100.0, N), (5, 1)))
    # Non-contiguous arrays into the C++-shaped entry points (the bindings force-cast them).
    r = np.zeros((3, 2))[:, 0] + [1.0, -2.0, 0.5]
    np.testing.assert_array_equal(cwpy.targeting_velocity(r, r[::-1], 1000.0, N),
                                  cwpy.targeting_velocity(r.copy(), r[::-1].copy(), 1000.0, N))


def test_complex_arrays_are_rejected_in_study():
    with raises(TypeError, "x0: "):
        cwpy.max_range(X0 + 0j, 0.0, 1.0, n=N)
    with raises(TypeError, "r0: "):
        collision.collision_case(R0 + 1j, 1000.0, N)


def test_complex_arrays_are_rejected_in_core_api():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with raises(TypeError, "x0: "):
            cwpy.propagate(X0 + 1j, 1.0, N)
        with raises(TypeError, "n: expected a real number"):
            cwpy.stm(1.0, n="0.001")


def test_scalar_parameters_of_study_name_themselves():
    with raises(TypeError, "n: expected a real number"):
        cwpy.max_range(X0, 0.0, 1.0, n="fast")
    with raises(TypeError, "threads: "):
        cwpy.collision_map(1.0, [0.0], [0.0], [1.0], N, 7000.0, threads=1.5)
    with raises(ValueError, "threads: must be >= 1"):
        cwpy.collision_map(1.0, [0.0], [0.0], [1.0], N, 7000.0, threads=0)


# ---- huge times (n t = 1e9) ----------------------------------------------------------------------

def test_huge_times_stay_finite():
    t = 1e9 / N
    phi = cwpy.stm(t, n=N)
    assert np.isfinite(phi).all()
    x = cwpy.propagate(X0, t, N)
    assert np.isfinite(x).all()
    # Phi(t) Phi(-t) = I in nondimensional form, to the conditioning of Phi (~ (n t)^2 eps).
    d = np.diag([1, 1, 1, 1 / N, 1 / N, 1 / N])
    prod = d @ phi @ np.linalg.inv(d) @ d @ cwpy.stm(-t, n=N) @ np.linalg.inv(d)
    assert np.abs(prod - np.eye(6)).max() <= 1e-15 * 1e9 ** 2 * 100
    w = cwpy.worst_case_deviation(1e-3, 1e-6, t, n=N)
    assert np.isfinite(w).all()
    x_burn = cwpy.propagate(X0, t, N, burns=[burn()])
    assert np.isfinite(x_burn).all()
    try:
        v = cwpy.collision_velocity(R0, t, N)
    except ValueError as exc:  # the phase may be singular at this exact time: a clean error
        assert str(exc).startswith("t: ")
    else:
        assert np.isfinite(v).all()
    t_n, dvz = cwpy.null_out_of_plane(1.0, 1e-3, N)
    assert 0.0 <= t_n <= math.pi / N and math.isfinite(dvz)


def test_huge_arcs_are_rejected_by_the_scans():
    t = 1e9 / N
    with raises(ValueError, "t0, t1: arc too long for the certified scan"):
        cwpy.max_range(X0, 0.0, t, n=N)
    with raises(ValueError, "t0, t1: "):
        cwpy.max_radial(X0, 0.0, t, n=N)
    m = cwpy.collision_map(1.0, [0.0], [90.0], [t, t + 1.0], N, 7000.0)
    assert (m.status != 0).all() and np.isnan(m.r_max).all()
    with raises(ValueError, "tc: collision time too long for the certified scan"):
        collision.collision_case([1.0, 0.0, 0.0], 2.0e5 / N, N)  # phase 2e5 rad > the 1e5 limit
    # Targeting itself is ill-conditioned beyond |n t| ~ 1e8 (rcond ~ 1 / (3 n t)): a clean error.
    with raises(ValueError, "t: the in-plane block"):
        cwpy.collision_velocity([1.0, 0.0, 0.0], t + 1.0, N)
    # Far from the epoch but short: fine.
    tt, r = cwpy.max_range(X0, t, t + 5000.0, n=N)
    assert t <= tt <= t + 5000.0 and math.isfinite(r)
