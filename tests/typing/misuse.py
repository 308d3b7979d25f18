"""Deliberate misuses of the public API: mypy must report each marked line, with that error code.

Not run, only type-checked (tests/python/test_typing.py). A line ending in ``# E: code`` must get
an error with that code; ``# E: code "text"`` also requires ``text`` in the message. No other
line may get an error, so every marked misuse is caught by the annotations and not by chance.
"""

import numpy as np

import cwpy
from cwpy import scenarios

n = cwpy.mean_motion(6378.0 + 220.0)
x0 = np.array([1.0, -2.0, 0.5, 0.0, 1e-3, 0.0])
t = np.linspace(0.0, 5400.0, 100)

# An enumeration-like string that is not one of the names.
cwpy.convert_frame(x0, "rsw", "eci")  # E: arg-type "Literal['rsw', 'cw1960', 'lvlh']"
cwpy.LinearMassBurn(m0=780.0, mdot=0.03, ve=[0.3, 0.0, 0.0], on="target")  # E: arg-type "Literal['chief', 'deputy']"
cwpy.integrate(x0, t, n, method="rk45")  # E: arg-type "Literal['adams', 'bdf']"
cwpy.integrate(x0, t, n, model="two-body")  # E: arg-type "Literal['linear', 'nonlinear']"
cwpy.collision_probability_2d([0.1, 0.0], np.eye(2), 0.01, method="alfano")  # E: arg-type "Literal['foster', 'chan']"
cwpy.conjunction_pc(cwpy.read_cdm("tests/data/cdm/cara/AlfanoTestCase01.cdm"), method="patera")  # E: arg-type
cwpy.min_propellant_burn(x0, 2667.0, n=n, m0=780.0, dry_mass=650.0, ve=0.5, mdot_range=0.05, required_miss=1.0, metric="closest")  # E: arg-type "Literal['tc', 'encounter-plane', 'closest-approach']"
cwpy.evaluate_burn(x0, 2667.0, n=n, m0=780.0, dry_mass=650.0, ve=0.5, start=0.0, duration=600.0, mdot=0.05, direction="up")  # E: arg-type
cwpy.optimal_direction([0.0, 0.0, 0.0], np.eye(3), direction="diagonal")  # E: arg-type
scenarios.scenario("leo221")  # E: arg-type
scenarios.vehicle("Voyager 2")  # E: arg-type

# An array where a scalar is required.
cwpy.mean_motion(np.array([6598.0, 7000.0]))  # E: arg-type
cwpy.stm(t, n=np.array([n, n]))  # E: arg-type
cwpy.rendezvous(x0, t, np.array([n, n]))  # E: arg-type
cwpy.closest_approach(x0, t, 5400.0, n=n)  # E: arg-type
cwpy.propagate(x0, t, n, burns=[x0])  # E: list-item

# A result used as what it is not.
r_min: float = cwpy.propagate(x0, t, n)  # E: assignment
dv1, dv2, dv3 = cwpy.rendezvous(x0, 3000.0, n)  # E: misc
t_ca, d_min = cwpy.closest_approach(x0, 0.0, 5400.0, n=n)
t_ca.upper()  # E: attr-defined
design = cwpy.evaluate_burn(x0, 2667.0, n=n, m0=780.0, dry_mass=650.0, ve=0.5, start=0.0,
                            duration=600.0, mdot=0.05)
design.propelant  # E: attr-defined
design.start = 10.0  # E: misc
cwpy.collision_map(3.0, [0.0], [0.0], [2667.0], n, a=6598.0).count(r_max_limit="610")  # E: arg-type
if design.on == "vehicle":  # E: comparison-overlap
    pass
si, ci = cwpy.sici(t)
si + "s"  # E: operator

# A missing, an unknown or a surplus argument (propagate: t missing; its n may be given as model=).
cwpy.propagate(x0)  # E: call-arg
cwpy.collision_velocity([1.0, -2.0, 0.5], 2667.0)  # E: call-arg
cwpy.integrate(x0, t, n, methd="bdf")  # E: call-arg
cwpy.mean_motion(6598.0, 398600.4418, 1.0)  # E: call-arg

# An old (deprecated) layout: the reference orbit is keyword-only where the order changed, so a
# checker rejects the old positional call that the run time still accepts with a warning.
cwpy.stm(n, t)  # E: call-arg "Too many positional arguments"
cwpy.closest_approach(x0, n, 0.0, 5400.0)  # E: call-arg "Too many positional arguments"
cwpy.worst_case_miss(6000.0, n, 1e-3, 1e-5)  # E: call-arg "Too many positional arguments"
cwpy.collision_map(3.0, [0.0], [0.0], [2667.0], n, R=6598.0)  # E: call-arg "Unexpected keyword argument"
