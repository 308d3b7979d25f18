"""Typed uses of the public API: mypy --strict must accept this file, and each ``assert_type``
pins the static type of a result (a wrong or missing annotation fails the check).

Not run, only type-checked (tests/python/test_typing.py).
"""

from typing import Optional, Tuple, Union

import numpy as np
import numpy.typing as npt
from typing_extensions import assert_type

import cwpy

F = npt.NDArray[np.float64]

n = cwpy.mean_motion(6378.0 + 220.0)
assert_type(n, float)
x0 = np.array([1.0, -2.0, 0.5, 0.0, 1e-3, 0.0])
t = np.linspace(0.0, 5400.0, 100)

assert_type(cwpy.propagate(x0, t, n), F)
assert_type(cwpy.propagate([x0, x0], 10.0, n), F)
assert_type(cwpy.stm(t, n=n), F)
assert_type(cwpy.propagate_covariance(np.eye(6), t, n), F)
assert_type(cwpy.convert_frame(x0, "rsw", "cw1960"), F)
assert_type(cwpy.collision_velocity([1.0, -2.0, 0.5], 2667.0, n), F)
assert_type(cwpy.rendezvous(x0, 3000.0, n), Tuple[F, F])
assert_type(cwpy.rendezvous([x0, x0], [3000.0, 4000.0], n), Tuple[F, F])
assert_type(cwpy.targeting_velocity([1.0, -2.0, 0.5], [0.0, 0.0, 0.0], [3000.0, 4000.0], n), F)
assert_type(cwpy.radial_free_transfer_time([0.0, -1.0, 1.0], 60.0, 12000.0, n=n),
            Tuple[float, float])
assert_type(cwpy.worst_case_miss(1e-3, 1e-5, 6000.0, n=n), F)
assert_type(cwpy.sici(1.0), Tuple[float, float])
assert_type(cwpy.sici(t), Tuple[F, F])
assert_type(cwpy.null_out_of_plane(0.1, 0.0, n), Tuple[float, float])

burn = cwpy.LinearMassBurn(m0=780.0, mdot=0.029, ve=[0.29, -0.29, 0.29], on="chief",
                           duration=2667.0, dry_mass=650.0)
assert_type(burn.end, float)
assert_type(burn.mass(t), F)
assert_type(cwpy.propagate(x0, t, n, burns=[burn]), F)
assert_type(cwpy.integrate(x0, t[1:], n, burns=burn, method="bdf", model="nonlinear"), F)
assert_type(cwpy.vehicle_mass([burn], t, "chief"), F)

m = cwpy.collision_map(3.0, [0.0, 90.0], [0.0], [2667.0], n, a=6598.0)
assert_type(m, cwpy.CollisionMap)
assert_type(m.count(r_max_limit=610.0), int)
assert_type(m.r_max, F)
assert_type(cwpy.closest_approach(x0, 0.0, 5400.0, n=n), Tuple[float, float])

d = cwpy.min_propellant_burn(x0, 2667.0, n=n, m0=780.0, dry_mass=650.0, ve=0.5,
                             mdot_range=(0.01, 0.1), required_miss=1.0,
                             metric="encounter-plane", direction="normal")
assert_type(d, cwpy.Design)
assert_type(d.propellant, float)
assert_type(d.pc_after, Optional[float])
assert_type(d.burn(), Optional[cwpy.LinearMassBurn])

assert_type(cwpy.collision_probability_2d([0.1, 0.0], np.eye(2) * 1e-2, 0.01, method="chan"),
            Union[float, F])
assert_type(cwpy.propagate_eccentric(x0, t, n, e=0.3, nu0=0.0), F)
assert_type(cwpy.ya_stm(t, n=n, e=0.3, nu0=0.0), F)
assert_type(cwpy.true_anomaly_at(t, n=n, e=0.3, nu0=0.0), F)
assert_type(cwpy.inertial_from_relative(x0, 10.0, a=6598.0, inc_deg=51.6), Tuple[F, F])
assert_type(cwpy.orbital_elements([7000.0, 0.0, 0.0], [0.0, 7.5, 0.0]).e, float)

# The bound enumerations are accepted wherever their names are.
cwpy.LinearMassBurn(m0=780.0, mdot=0.03, ve=[0.3, 0.0, 0.0], on=cwpy.Thruster.DEPUTY, duration=10.0)
cwpy.collision_probability_2d([0.1, 0.0], np.eye(2) * 1e-2, 0.01, method=cwpy.PcMethod.CHAN)
cwpy.evaluate_burn(x0, 2667.0, n=n, m0=780.0, dry_mass=650.0, ve=0.5, start=0.0,
                   duration=600.0, mdot=0.05, direction=cwpy.DirectionMode.NORMAL, metric=cwpy.MissMetric.AT_TC)
