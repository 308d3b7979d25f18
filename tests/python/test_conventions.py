"""The calling convention (docs/conventions.md): old spellings keep their meaning for one release
with a DeprecationWarning, new spellings never warn, and the targeting / uncertainty functions
take batches like the rest."""

import warnings

import numpy as np
import pytest

import cwpy
from cwpy import evasion

N = cwpy.mean_motion(6378.0 + 220.0)
X0 = np.array([1.0, -2.0, 0.5, 1e-3, -2e-3, 5e-4])
P0 = np.diag([1e-4, 2e-4, 3e-4, 1e-8, 2e-8, 3e-8])
BURN = cwpy.LinearMassBurn(m0=780.0, mdot=0.05, ve=[0.3, 0.0, 0.0], on="chief", start=100.0,
                           duration=300.0, dry_mass=650.0)
VEHICLE = dict(m0=780.0, dry_mass=650.0, ve=0.5)


def _collision_state(tc=2000.0):
    r0 = np.array([3.0, -1.0, 0.5])
    return np.r_[r0, cwpy.collision_velocity(r0, tc, N)]


def new_call(f):
    """f() with every DeprecationWarning turned into an error (whoever emits it)."""
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)
        return f()


def old_call(f):
    with pytest.warns(DeprecationWarning, match=r"^cwpy\.") as record:
        out = f()
    assert all("docs/conventions.md" in str(w.message) for w in record)
    return out


def same(a, b):
    """Old and new calls run the same code path: results are identical, not just close."""
    if isinstance(a, cwpy.Design) or hasattr(a, "to_dict"):
        a, b = a.to_dict(), b.to_dict()
    if isinstance(a, dict):
        assert a.keys() == b.keys()
        for k in a:
            same(a[k], b[k])
        return
    if isinstance(a, (tuple, list)):
        assert len(a) == len(b)
        for x, y in zip(a, b):
            same(x, y)
        return
    if a is None or isinstance(a, (str, bool)):
        assert a == b
        return
    np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


# (old call, new call): each pair must agree exactly; the old one warns, the new one does not.
PAIRS = {
    "stm": (lambda: cwpy.stm(N, [0.0, 600.0]), lambda: cwpy.stm([0.0, 600.0], n=N)),
    "worst_case_deviation": (lambda: cwpy.worst_case_deviation(600.0, N, 1e-3, 1e-6),
                             lambda: cwpy.worst_case_deviation(1e-3, 1e-6, 600.0, n=N)),
    "worst_case_miss": (lambda: cwpy.worst_case_miss(600.0, N, [1e-3, 2e-3, 0.0], 1e-6),
                        lambda: cwpy.worst_case_miss([1e-3, 2e-3, 0.0], 1e-6, 600.0, n=N)),
    "radial_free_transfer_time": (
        lambda: cwpy.radial_free_transfer_time([0.0, -1.0, 1.0], N, 60.0, 12000.0),
        lambda: cwpy.radial_free_transfer_time([0.0, -1.0, 1.0], 60.0, 12000.0, n=N)),
    "max_range": (lambda: cwpy.max_range(X0, N, 0.0, 3000.0),
                  lambda: cwpy.max_range(X0, 0.0, 3000.0, n=N)),
    "max_radial": (lambda: cwpy.max_radial(X0, N, 0.0, 3000.0),
                   lambda: cwpy.max_radial(X0, 0.0, 3000.0, n=N)),
    "closest_approach": (lambda: cwpy.closest_approach(X0, N, 0.0, 3000.0, [BURN]),
                         lambda: cwpy.closest_approach(X0, 0.0, 3000.0, n=N, burns=[BURN])),
    "evasion.closest_approach": (lambda: evasion.closest_approach(X0, N, 0.0, 3000.0, [BURN]),
                                 lambda: evasion.closest_approach(X0, 0.0, 3000.0, n=N,
                                                                  burns=[BURN])),
    "evasion.max_range": (lambda: evasion.max_range(X0, N, 0.0, 3000.0, [BURN]),
                          lambda: evasion.max_range(X0, 0.0, 3000.0, n=N, burns=[BURN])),
    "evasion.miss_distance": (lambda: evasion.miss_distance(X0, N, 900.0, [BURN]),
                              lambda: evasion.miss_distance(X0, 900.0, n=N, burns=[BURN])),
    "evasion.evaluate": (lambda: evasion.evaluate(X0, N, [BURN], 2000.0, 6598.0),
                         lambda: evasion.evaluate(X0, 2000.0, n=N, burns=[BURN], a=6598.0)),
    "evasion.evaluate R=": (lambda: evasion.evaluate(X0, 2000.0, n=N, burns=[BURN], R=6598.0),
                            lambda: evasion.evaluate(X0, 2000.0, n=N, burns=[BURN], a=6598.0)),
    "ya_stm": (lambda: cwpy.ya_stm(N, 0.2, 0.3, [10.0, 900.0]),
               lambda: cwpy.ya_stm([10.0, 900.0], n=N, e=0.2, nu0=0.3)),
    "true_anomaly_at": (lambda: cwpy.true_anomaly_at(N, 0.2, 0.3, 900.0),
                        lambda: cwpy.true_anomaly_at(900.0, n=N, e=0.2, nu0=0.3)),
    "pc_at_closest_approach": (lambda: cwpy.pc_at_closest_approach(X0, P0, N, 100.0, 0.5),
                               lambda: cwpy.pc_at_closest_approach(X0, P0, 100.0, n=N, hbr=0.5)),
    "pc_at_closest_approach t_ca=": (
        lambda: cwpy.pc_at_closest_approach(X0, P0, n=N, t_ca=100.0, hbr=0.5),
        lambda: cwpy.pc_at_closest_approach(X0, P0, 100.0, n=N, hbr=0.5)),
    "burn_response": (lambda: cwpy.burn_response(N, 2000.0, 0.0, 300.0, 780.0, 0.05),
                      lambda: cwpy.burn_response(2000.0, n=N, start=0.0, duration=300.0,
                                                 m0=780.0, mdot=0.05)),
    "min_propellant_burn": (
        lambda: cwpy.min_propellant_burn(_collision_state(), N, 2000.0, 780.0, 650.0, 0.5,
                                         (0.01, 0.1), 1.0, (0.005, 0.0005), covariance=P0),
        lambda: cwpy.min_propellant_burn(_collision_state(), 2000.0, n=N, **VEHICLE,
                                         mdot_range=(0.01, 0.1), required_miss=1.0,
                                         hbr=(0.005, 0.0005), P0=P0)),
    "evaluate_burn": (
        lambda: cwpy.evaluate_burn(_collision_state(), N, 2000.0, 780.0, 650.0, 0.5, 0.0, 300.0,
                                   0.05, "equal"),
        lambda: cwpy.evaluate_burn(_collision_state(), 2000.0, n=N, **VEHICLE, start=0.0,
                                   duration=300.0, mdot=0.05, direction="equal")),
    "max_min_direction": (
        lambda: cwpy.max_min_direction(_collision_state(), N, 780.0, 650.0, 0.5, 0.0, 300.0, 0.05,
                                       (1900.0, 2100.0), starts=16),
        lambda: cwpy.max_min_direction(_collision_state(), (1900.0, 2100.0), n=N, **VEHICLE,
                                       start=0.0, duration=300.0, mdot=0.05, starts=16)),
    "pareto_front": (
        lambda: cwpy.pareto_front(_collision_state(), N, 2000.0, 780.0, 650.0, 0.5, 0.05,
                                  [0.1, 1.0]),
        lambda: cwpy.pareto_front(_collision_state(), 2000.0, n=N, **VEHICLE, mdot_range=0.05,
                                  misses=[0.1, 1.0])),
    "inertial_from_relative": (
        lambda: cwpy.inertial_from_relative(X0, 6598.0, 100.0, 10.0, 20.0, 30.0),
        lambda: cwpy.inertial_from_relative(X0, 100.0, a=6598.0, inc_deg=10.0, raan_deg=20.0,
                                            u0_deg=30.0)),
    "inertial_from_relative inc=": (
        lambda: cwpy.inertial_from_relative(X0, 100.0, a=6598.0, inc=10.0),
        lambda: cwpy.inertial_from_relative(X0, 100.0, a=6598.0, inc_deg=10.0)),
    "relative_from_inertial": (
        lambda: cwpy.relative_from_inertial(np.r_[6600.0, 1.0, 2.0, 0.0, 7.7, 0.1], 6598.0, 100.0),
        lambda: cwpy.relative_from_inertial(np.r_[6600.0, 1.0, 2.0, 0.0, 7.7, 0.1], 100.0,
                                            a=6598.0)),
    "collision_map R=": (
        lambda: cwpy.collision_map(3.0, [0.0, 90.0], [45.0], [1500.0], N, R=6598.0, threads=1),
        lambda: cwpy.collision_map(3.0, [0.0, 90.0], [45.0], [1500.0], N, a=6598.0, threads=1)),
}

if cwpy.HAS_CVODE:
    PAIRS.update({
        "integrate times=": (lambda: cwpy.integrate(X0, n=N, times=[100.0, 200.0]),
                             lambda: cwpy.integrate(X0, [100.0, 200.0], N)),
        "integrate model=cw": (lambda: cwpy.integrate(X0, [100.0], N, model="cw", burns=[BURN]),
                               lambda: cwpy.integrate(X0, [100.0], N, model="linear",
                                                      burns=[BURN])),
        "integrate R=": (lambda: cwpy.integrate(X0, [100.0], N, model="nonlinear", R=6598.0),
                         lambda: cwpy.integrate(X0, [100.0], N, model="nonlinear", a=6598.0)),
        "integrate_eccentric times=": (
            lambda: cwpy.integrate_eccentric(X0, n=N, e=0.1, nu0=0.0, times=[100.0]),
            lambda: cwpy.integrate_eccentric(X0, [100.0], N, 0.1, 0.0)),
    })


def _fix_collision_map(out):
    return {k: getattr(out, k) for k in ("v0", "r_max", "y_max", "status")}


@pytest.mark.parametrize("name", sorted(PAIRS))
def test_old_spelling_keeps_its_meaning_with_a_warning(name):
    old, new = PAIRS[name]
    got_new = new_call(new)
    got_old = old_call(old)
    if name.startswith("collision_map"):
        got_new, got_old = _fix_collision_map(got_new), _fix_collision_map(got_old)
    same(got_old, got_new)


def test_old_positional_layout_is_never_misread():
    # the old layout with too few positional arguments leaves the keyword-only n unset
    with pytest.raises(TypeError):
        new_call(lambda: cwpy.closest_approach(X0, N, t0=0.0, t1=100.0))
    with pytest.raises(TypeError):
        new_call(lambda: cwpy.stm(N, t=100.0))
    with pytest.raises(TypeError):
        new_call(lambda: cwpy.min_propellant_burn(X0, N, tc=2000.0, **VEHICLE, mdot_range=0.05,
                                                  required_miss=1.0))
    # both the old and the new name of a keyword
    with pytest.raises(TypeError, match="both"):
        cwpy.min_propellant_burn(X0, 2000.0, n=N, **VEHICLE, mdot_range=0.05, required_miss=1.0,
                                 radii=(0.0, 0.0), hbr=0.0)
    # more positional arguments than even the old layout had
    with pytest.raises(TypeError, match="at most 2 positional"):
        cwpy.stm(N, 1.0, 2.0)


def test_the_warning_points_at_the_caller():
    with pytest.warns(DeprecationWarning) as record:
        cwpy.stm(N, 1.0)
    assert record[0].filename == __file__
    assert "stm(t, n=n)" in str(record[0].message)


# ---- batches (C++ loop in the binding) against the scalar calls ----

def test_targeting_velocity_batch_matches_scalar_calls(rng):
    r0 = rng.normal(size=(4, 3, 3))
    rf = rng.normal(size=(3, 3))
    t = rng.uniform(300.0, 2500.0, size=(4, 1))
    got = cwpy.targeting_velocity(r0, rf, t, N)
    assert got.shape == (4, 3, 3)
    for i in range(4):
        for j in range(3):
            np.testing.assert_array_equal(got[i, j], cwpy.targeting_velocity(r0[i, j], rf[j],
                                                                             float(t[i, 0]), N))
    # independent check: the forward map reaches rf
    x = cwpy.propagate(np.concatenate([r0, got], axis=-1), t, N)
    np.testing.assert_allclose(x[..., :3], np.broadcast_to(rf, (4, 3, 3)), atol=1e-10)


def test_rendezvous_batch_matches_scalar_calls(rng):
    x0 = rng.normal(size=(5, 6)) * np.r_[1.0, 1.0, 1.0, 1e-3, 1e-3, 1e-3]
    t = np.linspace(500.0, 2500.0, 5)
    dep, arr = cwpy.rendezvous(x0, t, N)
    assert dep.shape == arr.shape == (5, 3)
    for i in range(5):
        d, a = cwpy.rendezvous(x0[i], t[i], N)
        np.testing.assert_array_equal(dep[i], d)
        np.testing.assert_array_equal(arr[i], a)
    # with a target per row and one shared time
    target = rng.normal(size=(5, 6)) * 1e-3
    dep, arr = cwpy.rendezvous(x0, 1200.0, N, target=target)
    for i in range(5):
        d, a = cwpy.rendezvous(x0[i], 1200.0, N, target=target[i])
        np.testing.assert_array_equal(dep[i], d)
        np.testing.assert_array_equal(arr[i], a)


def test_worst_case_batch_matches_scalar_calls():
    t = np.array([[100.0, 600.0, 6000.0]])
    dr = np.array([[1e-3, 2e-3, 0.0], [0.0, 1e-3, 1e-3]])[:, None, :]
    got = cwpy.worst_case_deviation(dr, 1e-6, t, n=N)
    assert got.shape == (2, 3, 6)
    for i in range(2):
        for j in range(3):
            np.testing.assert_array_equal(got[i, j], cwpy.worst_case_deviation(dr[i, 0], 1e-6,
                                                                               t[0, j], n=N))
    np.testing.assert_array_equal(cwpy.worst_case_miss(dr, 1e-6, t, n=N), got[..., :3])
    # independent: the bound is sum |Phi_ij| bound_j
    phi = cwpy.stm(600.0, n=N)
    np.testing.assert_allclose(got[1, 1], np.abs(phi) @ np.r_[0.0, 1e-3, 1e-3, 1e-6, 1e-6, 1e-6],
                               rtol=1e-15)


def test_batch_errors_are_the_scalar_messages():
    whole_period = 2 * np.pi / N
    with pytest.raises(ValueError) as one:
        cwpy.targeting_velocity([1.0, 0.0, 0.0], [0.0, 0.0, 0.0], whole_period, N)
    with pytest.raises(ValueError) as many:
        cwpy.targeting_velocity([1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [600.0, whole_period], N)
    assert str(many.value) == f"{one.value} [at index 1]"
    with pytest.raises(ValueError) as one:
        cwpy.rendezvous(X0, whole_period, N)
    with pytest.raises(ValueError) as many:
        cwpy.rendezvous(X0, [600.0, 700.0, whole_period], N)
    assert str(many.value) == f"{one.value} [at index 2]"
    with pytest.raises(ValueError, match=r"^dr: position error bounds must be finite and >= 0"):
        cwpy.worst_case_miss([[0.0, 0.0, 0.0], [-1.0, 0.0, 0.0]], 0.0, 10.0, n=N)
    with pytest.raises(ValueError, match=r"^t: "):
        cwpy.worst_case_miss(0.0, 0.0, [10.0, np.inf], n=N)
    with pytest.raises(TypeError, match=r"^r0: expected an array of shape \(\.\.\., 3\)"):
        cwpy.targeting_velocity([1.0, 0.0], [0.0, 0.0, 0.0], 100.0, N)


def test_evaluate_and_collision_case_old_keywords():
    """evasion.evaluate(radii=) -> hbr=, collision_case(R=) -> a=: same results, with a warning."""
    from cwpy import evasion
    from cwpy.collision import collision_case
    r0, tc = np.array([1.0, -2.0, 0.5]), 2000.0
    x0 = np.r_[r0, collision_case(r0, tc, N).v0]
    new = evasion.evaluate(x0, tc, n=N, burns=[], a=6598.0, hbr=(0.005, 0.001))
    with pytest.warns(DeprecationWarning, match="hbr"):
        old = evasion.evaluate(x0, tc, n=N, burns=[], a=6598.0, radii=(0.005, 0.001))
    assert old.radii == new.radii == (0.005, 0.001) and old.margin == new.margin
    with pytest.warns(DeprecationWarning, match="a="):
        c_old = collision_case(r0, tc, N, R=6598.0)
    np.testing.assert_array_equal(c_old.v0, collision_case(r0, tc, N, a=6598.0).v0)
