"""Property-based tests (hypothesis) of the Python API: random valid inputs give finite results
that satisfy the invariants, random invalid inputs give the documented error and nothing else.
Deterministic (derandomize=True) with >= 1000 examples per property."""
import math

import numpy as np
import pytest

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

import cwpy  # noqa: E402
from cwpy import collision  # noqa: E402

PROPERTY = settings(max_examples=1000, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow])

n_st = st.floats(min_value=1e-5, max_value=1e-2)          # rad/s: GEO-ish to very low orbits
phase_st = st.floats(min_value=-60.0, max_value=60.0)     # n t, rad (~10 orbits each way)
pos_st = st.floats(min_value=-1e3, max_value=1e3)
vel_st = st.floats(min_value=-1.0, max_value=1.0)
state_st = st.tuples(pos_st, pos_st, pos_st, vel_st, vel_st, vel_st).map(np.array)
FRAMES = st.sampled_from(cwpy.FRAMES)
D = lambda n: np.diag([1.0, 1.0, 1.0, 1.0 / n, 1.0 / n, 1.0 / n])  # velocities in units of n km


def scaled_err(a, b, n, scale):
    """max |a - b| in nondimensional units (velocities / n), relative to `scale`."""
    d = np.abs(a - b)
    d[..., 3:] /= n
    return d.max() / scale


def state_scale(x, n):
    return max(np.abs(x[:3]).max(), np.abs(x[3:]).max() / n, 1e-300)


@PROPERTY
@given(n=n_st, a=phase_st, b=phase_st)
def test_stm_group_property(n, a, b):
    ta, tb = a / n, b / n
    pa, pb, pab = cwpy.stm(ta, n=n), cwpy.stm(tb, n=n), cwpy.stm(ta + tb, n=n)
    assert np.isfinite(pa).all() and np.isfinite(pab).all()
    d = D(n)
    lhs = d @ (pb @ pa) @ np.linalg.inv(d)
    rhs = d @ pab @ np.linalg.inv(d)
    # Entries grow like 6 |n t|; rounding of t_a + t_b and of the products: ~eps (1 + |nt|)^2.
    tol = 64 * np.finfo(float).eps * (1.0 + abs(a) + abs(b)) ** 2
    assert np.abs(lhs - rhs).max() <= tol


@PROPERTY
@given(n=n_st, a=phase_st)
def test_stm_inverse_is_backward_time(n, a):
    t = a / n
    d = D(n)
    prod = d @ cwpy.stm(t, n=n) @ cwpy.stm(-t, n=n) @ np.linalg.inv(d)
    assert np.abs(prod - np.eye(6)).max() <= 64 * np.finfo(float).eps * (1.0 + abs(a)) ** 2


@PROPERTY
@given(x0=state_st, n=n_st, a=phase_st, b=phase_st)
def test_propagate_composes_for_coasting(x0, n, a, b):
    ta, tb = a / n, b / n
    x1 = cwpy.propagate(cwpy.propagate(x0, ta, n), tb, n)
    x2 = cwpy.propagate(x0, ta + tb, n)
    assert np.isfinite(x1).all() and np.isfinite(x2).all()
    tol = 256 * np.finfo(float).eps * (1.0 + abs(a) + abs(b)) ** 2
    assert scaled_err(x1, x2, n, state_scale(x0, n)) <= tol


burn_st = st.fixed_dictionaries({
    "m0": st.floats(min_value=10.0, max_value=2000.0),
    "burn_frac": st.floats(min_value=0.01, max_value=0.95),   # propellant burnt over the arc
    "split": st.floats(min_value=0.02, max_value=0.98),       # where the arc is cut
    "ve": st.tuples(st.floats(-3.0, 3.0), st.floats(-3.0, 3.0), st.floats(-3.0, 3.0)).filter(
        lambda v: math.hypot(*v) > 1e-2),
    "on": st.sampled_from(["chief", "deputy"]),
    "start_phase": st.floats(min_value=0.0, max_value=3.0),
    "arc_phase": st.floats(min_value=1e-3, max_value=6.0),
    "after_phase": st.floats(min_value=0.0, max_value=6.0),
})


@PROPERTY
@given(x0=state_st, n=n_st, p=burn_st)
def test_propagate_composes_for_split_burn_arcs(x0, n, p):
    start, dur = p["start_phase"] / n, p["arc_phase"] / n
    mdot = p["burn_frac"] * p["m0"] / dur
    whole = cwpy.LinearMassBurn(m0=p["m0"], mdot=mdot, ve=p["ve"], on=p["on"], start=start,
                                duration=dur)
    cut = start + p["split"] * dur                 # a plan time inside the arc
    t_end = start + dur + p["after_phase"] / n
    x_cut = cwpy.propagate(x0, cut, n, burns=[whole])
    rest = cwpy.LinearMassBurn(m0=p["m0"] - mdot * (cut - start), mdot=mdot, ve=p["ve"],
                               on=p["on"], start=0.0, duration=start + dur - cut)
    x_split = cwpy.propagate(x_cut, t_end - cut, n, burns=[rest])
    x_whole = cwpy.propagate(x0, t_end, n, burns=[whole])
    assert np.isfinite(x_split).all() and np.isfinite(x_whole).all()
    # Scale: the state and the thrust's delta-v |ve| ln(m0 / m_end) (in n km units: / n).
    dv = math.hypot(*p["ve"]) * -math.log1p(-p["burn_frac"])
    scale = max(state_scale(x0, n), dv / n)
    total_phase = p["start_phase"] + p["arc_phase"] + p["after_phase"]
    assert scaled_err(x_split, x_whole, n, scale) <= 1e-12 * (1.0 + total_phase) ** 2


@PROPERTY
@given(x=st.one_of(state_st, st.tuples(pos_st, pos_st, pos_st).map(np.array),
                   st.lists(pos_st, min_size=36, max_size=36).map(lambda v: np.reshape(v, (6, 6)))),
       a=FRAMES, b=FRAMES)
def test_frame_round_trip_is_exact(x, a, b):
    y = cwpy.convert_frame(x, a, b)
    assert y.shape == x.shape and np.isfinite(y).all()
    np.testing.assert_array_equal(cwpy.convert_frame(y, b, a), x)
    if a == b:
        np.testing.assert_array_equal(y, x)


orbit_st = st.fixed_dictionaries({
    "a": st.floats(min_value=6500.0, max_value=50000.0),
    "inc": st.floats(min_value=0.0, max_value=180.0),
    "raan": st.floats(min_value=-360.0, max_value=360.0),
    "u0": st.floats(min_value=-360.0, max_value=360.0),
    "t": st.floats(min_value=-1e5, max_value=1e5),
})


@PROPERTY
@given(rel=state_st, o=orbit_st)
def test_inertial_round_trips(rel, o):
    chief, deputy = cwpy.inertial_from_relative(rel, o["t"], a=o["a"], inc_deg=o["inc"], raan_deg=o["raan"], u0_deg=o["u0"])
    assert np.isfinite(chief).all() and np.isfinite(deputy).all()
    back = cwpy.relative_from_inertial(deputy, o["t"], a=o["a"], inc_deg=o["inc"], raan_deg=o["raan"], u0_deg=o["u0"])
    tol = 1e-13 * (o["a"] + np.abs(rel[:3]).max())
    assert np.abs(back[:3] - rel[:3]).max() <= tol
    assert np.abs(back[3:] - rel[3:]).max() <= tol * 1e-2
    # The exact nonlinear frame of a circular chief is the same frame.
    rel2 = cwpy.relative_state_from_inertial(chief, deputy)
    assert np.abs(rel2[:3] - rel[:3]).max() <= tol
    dep2 = cwpy.inertial_state_from_relative(chief, rel2)
    assert np.abs(dep2[:3] - deputy[:3]).max() <= tol


# ---- invalid inputs give the documented error and nothing else ----------------------------------

bad_float = st.sampled_from([math.nan, math.inf, -math.inf])
bad_n = st.one_of(bad_float, st.floats(max_value=0.0, allow_nan=False))


@PROPERTY
@given(n=bad_n, t=st.floats(-1e6, 1e6), x0=state_st,
       which=st.sampled_from(["stm", "propagate", "collision_velocity", "rendezvous",
                              "worst_case_miss", "max_range", "null_out_of_plane", "burns"]))
def test_invalid_mean_motion_is_the_documented_error(n, t, x0, which):
    calls = {
        "stm": lambda: cwpy.stm(t, n=n),
        "propagate": lambda: cwpy.propagate(x0, t, n),
        "collision_velocity": lambda: cwpy.collision_velocity(x0[:3], t or 1.0, n),
        "rendezvous": lambda: cwpy.rendezvous(x0, t or 1.0, n),
        "worst_case_miss": lambda: cwpy.worst_case_miss(1e-3, 1e-6, t, n=n),
        "max_range": lambda: cwpy.max_range(x0, 0.0, abs(t), n=n),
        "null_out_of_plane": lambda: cwpy.null_out_of_plane(x0[2], x0[5], n),
        "burns": lambda: cwpy.propagate(x0, t, n, burns=[cwpy.ConstantAccelerationBurn(
            [1e-6, 0, 0], on="chief", duration=10.0)]),
    }
    with pytest.raises(ValueError) as info:
        calls[which]()
    assert str(info.value) == "n: mean motion must be finite and > 0 (rad/s)"


@PROPERTY
@given(x0=state_st, i=st.integers(0, 5), bad=bad_float, n=n_st, t=st.floats(-1e5, 1e5),
       which=st.sampled_from(["propagate", "rendezvous", "max_range", "closest_approach",
                              "max_radial", "burns"]))
def test_non_finite_state_is_the_documented_error(x0, i, bad, n, t, which):
    x = x0.copy()
    x[i] = bad
    calls = {
        "propagate": lambda: cwpy.propagate(x, t, n),
        "rendezvous": lambda: cwpy.rendezvous(x, t or 1.0, n),
        "max_range": lambda: cwpy.max_range(x, 0.0, 100.0, n=n),
        "closest_approach": lambda: cwpy.closest_approach(x, 0.0, 100.0, n=n),
        "max_radial": lambda: cwpy.max_radial(x, 0.0, 100.0, n=n),
        "burns": lambda: cwpy.propagate(x, t, n, burns=[cwpy.ConstantAccelerationBurn(
            [1e-6, 0, 0], on="chief", duration=10.0)]),
    }
    with pytest.raises(ValueError) as info:
        calls[which]()
    assert str(info.value).startswith("x0: ") and "finite" in str(info.value)


@PROPERTY
@given(r0=st.tuples(pos_st, pos_st, pos_st).map(np.array), n=n_st,
       phase=st.floats(min_value=-60.0, max_value=60.0).filter(lambda p: p != 0.0))
def test_collision_velocity_hits_the_origin_or_fails_cleanly(r0, n, phase):
    t = phase / n
    try:
        v0 = cwpy.collision_velocity(r0, t, n)
    except ValueError as exc:
        msg = str(exc)
        assert msg.startswith("t: ") and ("singular" in msg or "sin(n t) = 0" in msg
                                        or "not representable" in msg)
        return
    assert np.isfinite(v0).all()
    x = cwpy.propagate(np.concatenate([r0, v0]), t, n)
    # Conditioning: the accepted rcond >= sqrt(eps) bounds the miss by ~ eps / rcond |r0| (1 + |nt|).
    assert np.abs(x[:3]).max() <= 1e-6 * max(np.abs(r0).max(), 1e-300) * (1.0 + abs(phase))


@PROPERTY
@given(r0=st.tuples(pos_st, pos_st, pos_st).map(np.array), n=n_st,
       phase=st.floats(min_value=1e-3, max_value=30.0))
def test_collision_case_is_consistent(r0, n, phase):
    tc = phase / n
    try:
        c = collision.collision_case(r0, tc, n)
    except ValueError as exc:
        assert str(exc).startswith("t: ")
        return
    vals = [c.speed, c.r_max, c.t_r_max, c.y_max, c.t_y_max]
    assert np.isfinite(c.v0).all() and all(math.isfinite(v) for v in vals)
    # The extrema come from the harmonic form: absolute cancellation ~ eps |v0| / n (collision.hpp).
    tol = 1e-13 * max(1.0, np.abs(r0).max(), c.speed / n)
    assert c.r_max >= np.linalg.norm(r0) - tol and 0.0 <= c.t_r_max <= tc
    assert c.y_max >= r0[0] - tol


@PROPERTY
@given(x0=state_st, n=n_st, a=st.floats(-30.0, 30.0), w=st.floats(0.0, 30.0))
def test_range_extrema_bracket_the_samples(x0, n, a, w):
    t0, t1 = a / n, (a + w) / n
    tmax, rmax = cwpy.max_range(x0, t0, t1, n=n)
    tmin, rmin = cwpy.closest_approach(x0, t0, t1, n=n)
    assert t0 <= tmax <= t1 and t0 <= tmin <= t1
    ts = np.linspace(t0, t1, 17)
    r = np.linalg.norm(cwpy.propagate(x0, ts, n)[:, :3], axis=1)
    scale = state_scale(x0, n) * (1.0 + 6.0 * max(abs(a), abs(a + w)))
    assert rmax >= r.max() - 1e-9 * scale
    assert rmin <= r.min() + 1e-9 * scale
