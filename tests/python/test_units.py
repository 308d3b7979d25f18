"""astropy Quantities (issue 17): converted to the package's units where the parameter has one,
rejected with a TypeError naming the parameter otherwise; a unit is never dropped."""

import numpy as np
import pytest

import cwpy
from cwpy import collision, evasion

u = pytest.importorskip("astropy.units")

R = 6378.0 + 220.0
N = cwpy.mean_motion(R)
X0 = np.array([1.0, -2.0, 0.5, 1e-3, 2e-3, -1e-3])


def test_the_issue_case_metres_are_converted_to_km():
    assert cwpy.mean_motion(6598000.0 * u.m) == cwpy.mean_motion(6598.0)
    assert cwpy.mean_motion(6598.0 * u.km) == cwpy.mean_motion(6598.0)
    assert cwpy.mean_motion(R * u.km, mu=398600.4418e9 * u.m ** 3 / u.s ** 2) == pytest.approx(N, rel=1e-15)


def test_times_and_rates():
    ref = cwpy.propagate(X0, 6000.0, N)
    np.testing.assert_allclose(cwpy.propagate(X0, 100.0 * u.min, N), ref, rtol=1e-15)
    np.testing.assert_allclose(cwpy.propagate(X0, 6000.0, N * u.rad / u.s), ref, rtol=1e-15)
    np.testing.assert_allclose(cwpy.propagate(X0, 6000.0, N / u.s), ref, rtol=1e-15)  # 1/s = rad/s
    np.testing.assert_allclose(cwpy.propagate(X0, 6000.0, N * 3600.0 * u.rad / u.h), ref, rtol=1e-13)
    np.testing.assert_allclose(cwpy.stm([1.0, 60.0] * u.s, n=N), cwpy.stm([1.0, 60.0], n=N))
    np.testing.assert_allclose(cwpy.stm([1.0 * u.s, 1.0 * u.min], n=N), cwpy.stm([1.0, 60.0], n=N))


def test_positions_speeds_masses_and_angles():
    r0 = [1.0, -2.0, 0.5]
    np.testing.assert_allclose(cwpy.collision_velocity(np.array(r0) * 1e3 * u.m, 2000.0 * u.s, N),
                               cwpy.collision_velocity(r0, 2000.0, N), rtol=1e-15)
    b = cwpy.LinearMassBurn(m0=780.0 * u.kg, mdot=29.0 * u.g / u.s, ve=[290.0, -290.0, 290.0] * u.m / u.s,
                            on="chief", duration=2000.0 * u.s, dry_mass=650.0 * u.kg)
    ref = cwpy.LinearMassBurn(m0=780.0, mdot=0.029, ve=[0.29, -0.29, 0.29], on="chief",
                              duration=2000.0, dry_mass=650.0)
    np.testing.assert_allclose(cwpy.propagate(X0, 1500.0, N, burns=[b]),
                               cwpy.propagate(X0, 1500.0, N, burns=[ref]), rtol=1e-14)
    np.testing.assert_allclose(collision.sphere_point(3.0 * u.km, 27.0 * u.deg, (84.0 * u.deg).to(u.rad)),
                               collision.sphere_point(3.0, 27.0, 84.0), rtol=1e-15)
    assert cwpy.delta_v(500.0 * u.m / u.s, 780.0 * u.kg, 650.0 * u.kg) == cwpy.delta_v(0.5, 780.0, 650.0)


def test_a_wrong_dimension_is_a_type_error_naming_the_parameter():
    with pytest.raises(TypeError, match=r"^a: expected a quantity in km"):
        cwpy.mean_motion(5.0 * u.s)
    with pytest.raises(TypeError, match=r"^t: expected a quantity in s"):
        cwpy.propagate(X0, 1.0 * u.km, N)
    with pytest.raises(TypeError, match=r"^tc: expected a quantity in s"):
        cwpy.collision_velocity([1.0, 0.0, 0.0], 3.0 * u.kg, N)


def test_parameters_without_a_single_unit_reject_quantities():
    # a state mixes km and km/s: never read as bare numbers
    with pytest.raises(TypeError, match=r"^x0: got an astropy Quantity"):
        cwpy.propagate(X0 * u.km, 100.0, N)
    with pytest.raises(TypeError, match=r"^x0: got an astropy Quantity"):
        evasion.evaluate(X0 * u.km, 2000.0, n=N, burns=[], a=R)
    with pytest.raises(TypeError, match=r"^P0: got an astropy Quantity"):
        cwpy.propagate_covariance(np.eye(6) * u.km ** 2, 10.0, N)


def test_design_accepts_quantities():
    r0 = np.array([1.0, -2.0, 0.5])
    x0 = np.r_[r0, cwpy.collision_velocity(r0, 2000.0, N)]
    kw = dict(m0=780.0, dry_mass=650.0, ve=0.5, mdot_range=(0.01, 0.1), required_miss=1.0)
    ref = cwpy.min_propellant_burn(x0, 2000.0, n=N, **kw)
    d = cwpy.min_propellant_burn(x0, 2000.0 * u.s, n=N, **{**kw, "ve": 500.0 * u.m / u.s,
                                                        "required_miss": 1000.0 * u.m,
                                                        "mdot_range": (10.0 * u.g / u.s, 0.1 * u.kg / u.s)})
    assert d.propellant == pytest.approx(ref.propellant, rel=1e-12)
