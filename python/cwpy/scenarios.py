"""The seeds' set-ups in one place: the dissertation's vehicle catalog and evasive-maneuver
scenarios (seed 000, Tables 5-13, sec. 6.1-6.3), the homework's rendezvous (seed 001), the
constants and conventions they use, and the states and burns built from them.

Conventions: the chief (the vehicle) is on a circular orbit of radius ``R_E + h`` with the
dissertation's ``R_E = 6378 km`` and ``mu = 398600.4418 km^3/s^2``; the debris starts at ``r0`` on
the sphere (109) in the CW1960 frame with the collision velocity for ``t_c``; the vehicle thrusts
with ``M(t) = M0 - mdot t`` and the exhaust-velocity vector with equal CW1960 components
``ve / sqrt(3)``. States are RSW (x radial, y along-track, z orbit normal).

Units: masses in kg, mass flows in kg/s (positive: the dissertation's mdot < 0 sign convention is
flipped), exhaust speeds in km/s, times in s, distances in km, thrust in N, angles in degrees.
``PRINTED_*`` tables are the documents' output, kept verbatim for comparison; they are not used
as truth (see :mod:`cwpy.tables`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Dict, NamedTuple, Optional, Sequence, Tuple

import numpy as np

from ._checks import encounter_window
from ._core import MU_EARTH, R_EARTH_DISSERTATION
from .burns import LinearMassBurn
from .collision import collision_case, sphere_point
from .frames import convert_frame
from .inertial import gibbs, inertial_from_relative, orbital_elements
from .orbit import mean_motion, mean_motion_from_period, semi_major_axis_from_period
from .stm import propagate
from .typing import FloatArray, Scalar, ScenarioName, VehicleName

__all__ = [
    "MU", "R_E", "CHI", "Vehicle", "VEHICLES", "Scenario", "SCENARIOS", "vehicle", "scenario",
    "FIGURE_PAIRS", "PRINTED_M0", "PRINTED_M0_OVER_TC_220", "PRINTED_M0_OVER_TC_700",
    "PRINTED_TABLE7", "PRINTED_TABLE8", "PRINTED_TABLE9", "PRINTED_YMAX_220",
    "PRINTED_YMAX_700_R300", "PRINTED_TABLE12", "PRINTED_TABLE13", "PRINTED_YMAX_HOMOGENEOUS",
    "PRINTED_FIG19", "PRINTED_COUNTS_220", "LEO700", "PRINTED_COUNTS_700", "PRINTED_RADIAL_RATIO",
    "PRINTED_FIGS_25_27", "FIGURES_700_SCAN", "FIGURES_700_DISTANCE", "FIGURES_700_APPENDIX",
    "TC_FIXED_MAP", "STRATEGY_I", "STRATEGY_II", "burn_arithmetic", "orbit", "initial_state", "exhaust_velocity",
    "make_burn", "encounter_window", "geometry", "HOMEWORK_PERIOD", "HOMEWORK_PLANE_OFFSET_DEG",
    "HOMEWORK_R0", "HOMEWORK_POSITION_ERROR", "HOMEWORK_VELOCITY_ERROR", "HomeworkSetup",
    "homework_setup",
]

#: Gravitational parameter of the dissertation, km^3/s^2.
MU: float = MU_EARTH
#: Earth radius of the dissertation, km (altitudes are over it).
R_E: float = R_EARTH_DISSERTATION

#: chi = dry mass / propellant mass for every vehicle (sec. 6.2): M0 = m_prop (chi + 1) = 1.2 M_V.
CHI: float = 5.0


@dataclass(frozen=True)
class Vehicle:
    """A vehicle of Tables 5/6: ``dry_mass`` is the printed "Massa" (M_V)."""

    name: str
    dry_mass: float  # kg

    @property
    def propellant(self) -> float:
        """Propellant mass m_prop = M_V / chi (kg)."""
        return self.dry_mass / CHI

    @property
    def m0(self) -> float:
        """Initial total mass M0 = M_V + m_prop = M_V (1 + 1/chi) (kg), Tables 5/6."""
        return self.dry_mass + self.propellant


VEHICLES: Tuple[Vehicle, ...] = (
    Vehicle("Marte 1M", 650.0),
    Vehicle("Sputnik 22", 893.5),
    Vehicle("Mariner 3", 260.8),
    Vehicle("Zond 3", 960.0),
    Vehicle("Mariner 6", 411.8),
    Vehicle("Voyager 1", 721.9),
    Vehicle("SOHO", 1850.0),
    Vehicle("MAVEN", 809.0),
    Vehicle("SCD-1", 115.0),
    Vehicle("CBERS 2B", 1540.0),
)


@dataclass(frozen=True)
class Scenario:
    """An evasive-maneuver scenario of section 6.3 (thrust on over [0, t_c], result r(t_c))."""

    name: str
    altitude: float  # km
    r0: float  # km, initial relative distance
    theta_deg: float  # dissertation (109), CW1960 frame
    phi_deg: float
    tc: float  # s
    ve: float  # km/s, exhaust speed; components ve/sqrt(3) along each CW1960 axis
    mdot: Dict[str, float]  # kg/s per vehicle


_MDOT_220: Dict[str, float] = {  # Tables 7 and 8
    "Marte 1M": 0.029, "Sputnik 22": 0.04, "Mariner 3": 0.012, "Zond 3": 0.043,
    "Mariner 6": 0.019, "Voyager 1": 0.032, "SOHO": 0.092, "MAVEN": 0.036, "SCD-1": 0.0051,
    "CBERS 2B": 0.078,
}
_MDOT_700: Dict[str, float] = {  # Table 9
    "Marte 1M": 0.027, "Sputnik 22": 0.036, "Mariner 3": 0.011, "Zond 3": 0.04,
    "Mariner 6": 0.017, "Voyager 1": 0.029, "SOHO": 0.084, "MAVEN": 0.033, "SCD-1": 0.0048,
    "CBERS 2B": 0.071,
}

#: Named presets: the 220-km study (Tables 8, 10, 12; Figs 19-24) and the 700-km study with the
#: three initial distances of Table 4 (Tables 9, 11, 13; Figs 25-33).
SCENARIOS: Dict[str, Scenario] = {
    "leo220": Scenario("leo220", 220.0, 3.0, 27.0, 84.0, 2667.0, 0.5, _MDOT_220),
    "leo220-ve1.7": Scenario("leo220-ve1.7", 220.0, 3.0, 27.0, 84.0, 2667.0, 1.7, _MDOT_220),
    "leo700-r100": Scenario("leo700-r100", 700.0, 100.0, 50.0, 80.0, 2980.0, 0.5, _MDOT_700),
    "leo700-r300": Scenario("leo700-r300", 700.0, 300.0, 300.0, 96.0, 2980.0, 0.5, _MDOT_700),
    "leo700-r500": Scenario("leo700-r500", 700.0, 500.0, 108.0, 86.0, 2980.0, 0.5, _MDOT_700),
}

# --- the printed tables, verbatim (per vehicle, in VEHICLES order) -----------------------------
#: Table 5 (220 km) and 6 (700 km): M0 (kg) and -M0/t_c (kg/s).
PRINTED_M0: Tuple[float, ...]
PRINTED_M0 = (780, 1072.2, 312.96, 1152, 494.16, 866.28, 2220, 970.8, 138, 1848)
PRINTED_M0_OVER_TC_220: Tuple[float, ...]
PRINTED_M0_OVER_TC_220 = (-0.29246344, -0.40202475, -0.11734533, -0.43194601, -0.18528684,
                          -0.3248144, -0.83239595, -0.3640045, -0.05174353, -0.69291339)
PRINTED_M0_OVER_TC_700: Tuple[float, ...]
PRINTED_M0_OVER_TC_700 = (-0.261744966, -0.359798658, -0.105020134, -0.386577181, -0.165825503,
                          -0.29033557, -0.744966443, -0.325771812, -0.046308725, -0.620134228)
#: Tables 7 (ve = 1.7, 220 km), 8 (ve = 0.5, 220 km), 9 (ve = 0.5, 700 km): (dv_x, v_xf, M(t_c)).
PRINTED_TABLE7: Tuple[Tuple[float, float, float], ...]
PRINTED_TABLE7 = ((0.10, 7.87, 702.66), (0.10, 7.87, 965.52), (0.10, 7.87, 280.96),
                  (0.10, 7.87, 1037.32), (0.10, 7.88, 443.49), (0.10, 7.87, 780.94),
                  (0.11, 7.88, 1974), (0.10, 7.87, 874.79), (0.10, 7.87, 124.39),
                  (0.11, 7.88, 1639))
PRINTED_TABLE8: Tuple[Tuple[float, float, float], ...]
PRINTED_TABLE8 = ((0.03, 7.80, 702.66), (0.03, 7.80, 965.52), (0.03, 7.80, 280.96),
                  (0.03, 7.80, 1037.32), (0.03, 7.80, 443.49), (0.02, 7.79, 780.94),
                  (0.03, 7.80, 1974.64), (0.03, 7.80, 874.79), (0.03, 7.80, 124.39),
                  (0.03, 7.80, 1639.97))
PRINTED_TABLE9: Tuple[Tuple[float, float, float], ...]
PRINTED_TABLE9 = ((0.03, 7.53, 699.54), (0.03, 7.53, 964.92), (0.03, 7.53, 280.18),
                  (0.03, 7.53, 1032.8), (0.03, 7.53, 443.5), (0.03, 7.53, 779.86),
                  (0.03, 7.53, 1969.68), (0.03, 7.53, 872.46), (0.03, 7.53, 123.7),
                  (0.035, 7.535, 1636.42))
#: Table 10 (220 km) and 11 (700 km, r0 = 300): y_max (km, the radial coordinate).
PRINTED_YMAX_220: Tuple[float, ...]
PRINTED_YMAX_220 = (1.37168, 1.36848, 1.35451, 1.3687, 2.82997, 1.3567, 4.82812, 1.35519,
                    1.35451, 1.40947)
PRINTED_YMAX_700_R300: Tuple[float, ...]
PRINTED_YMAX_700_R300 = (43.4477, 26.80092, 37.27296, 43.40379, 41.9156, 26.13494, -50.84875,
                         34.67084, 43.13995, -6.85459)
#: Table 12 (220 km) and 13 (700 km): r(t_c) (km) and thrust T (N).
PRINTED_TABLE12: Tuple[Tuple[float, float], ...]
PRINTED_TABLE12 = ((33.91, 14.5), (34.33, 20), (66.31, 6), (34.46, 21.5), (73.55, 9.5),
                   (33.84, 16), (105.92, 46), (33.72, 18), (33.78, 2.55), (59.44, 39))
PRINTED_TABLE13: Tuple[Tuple[float, float], ...]
PRINTED_TABLE13 = ((84.38, 13.5), (38.86, 18), (138.61, 5.5), (94.49, 20), (66.98, 8.5),
                   (38.56, 14.5), (73.61, 42), (46.18, 16.5), (100.49, 2.4), (56.38, 35.5))
#: Table 3 (220 km) and 4 (700 km), homogeneous y_max (km) per scenario.
PRINTED_YMAX_HOMOGENEOUS: Dict[str, float]
PRINTED_YMAX_HOMOGENEOUS = {"leo220": 1.35451, "leo700-r100": 75.44065,
                            "leo700-r300": 44.50896, "leo700-r500": 474.36989}


def vehicle(name: VehicleName) -> Vehicle:
    """The catalog entry called ``name`` (ValueError if unknown)."""
    for v in VEHICLES:
        if v.name == name:
            return v
    raise ValueError(f"name: unknown vehicle '{name}' (known: {', '.join(v.name for v in VEHICLES)})")


def scenario(name: ScenarioName) -> Scenario:
    """The preset called ``name`` (ValueError if unknown)."""
    try:
        return SCENARIOS[name]
    except KeyError:
        raise ValueError(f"name: unknown scenario '{name}' (known: {', '.join(SCENARIOS)})") from None

#: Figures 20-24 of the dissertation: the vehicles drawn together.
FIGURE_PAIRS: Tuple[Tuple[int, Tuple[VehicleName, VehicleName]], ...]
FIGURE_PAIRS = ((20, ("Marte 1M", "SOHO")), (21, ("CBERS 2B", "SCD-1")),
                (22, ("Mariner 3", "MAVEN")), (23, ("Voyager 1", "Mariner 6")),
                (24, ("Sputnik 22", "Zond 3")))
#: Fig 19's debris elements as printed (a km, e, i, node, perigee, true anomaly in degrees).
PRINTED_FIG19: Dict[str, float]
PRINTED_FIG19 = {"a": 6479.6, "e": 0.06, "i": 15.6, "raan": 180.0, "argp": 94.0, "nu": 154.5}
#: Printed Strategy II counts at 220 km, r0 = 3 km (sec. 6.1).
PRINTED_COUNTS_220: Dict[str, int]
PRINTED_COUNTS_220 = {"r_max<=610": 971849, "r_max<=2000": 975061, "V0>=1": 1606}

# ---- the 700-km study (sec. 6.1, 6.3; Figs 10-12, 14-16, 25-33, appendix A) --------------------
#: The three debris distances of the 700-km study, r0 = 100, 300, 500 km (Table 4).
LEO700 = ("leo700-r100", "leo700-r300", "leo700-r500")
#: Printed Strategy II counts at 700 km (captions of Figs 10-12): cases with r_max <= 2000 km, and
#: of those, cases with V0 >= 1 km/s.
PRINTED_COUNTS_700 = {"leo700-r100": (943087, 21608), "leo700-r300": (906009, 56886),
                      "leo700-r500": (871529, 103376)}
#: Tables 3-4: the printed expansion check 2 y_max / R of the homogeneous case.
PRINTED_RADIAL_RATIO = {"leo220": 4.11e-4, "leo700-r100": 2.13e-2, "leo700-r300": 1.26e-2,
                        "leo700-r500": 1.34e-1}
#: Figs 25-27: the debris elements as printed (a km, e, angles in degrees, bare arccos values).
PRINTED_FIGS_25_27 = {
    "leo700-r100": {"figure": 25, "a": 7098.5, "e": 0.005, "i": 8.0, "raan": 180.0, "argp": 51.51,
                    "nu": 172.0},
    "leo700-r300": {"figure": 26, "a": 6916.54, "e": 0.06, "i": 14.0, "raan": 0.92, "argp": 65.0,
                    "nu": 127.0},
    "leo700-r500": {"figure": 27, "a": 7240.34, "e": 0.03, "i": 15.46, "raan": 179.6, "argp": 34.0,
                    "nu": 156.0},
}
#: Figure numbers per 700-km scenario: (V0 histogram, theta-phi map).
FIGURES_700_SCAN = {"leo700-r100": (10, 14), "leo700-r300": (11, 15), "leo700-r500": (12, 16)}
#: r(t) figures of Mariner 3 and SOHO per scenario (Figs 28-33).
FIGURES_700_DISTANCE = {"leo700-r100": {"Mariner 3": 28, "SOHO": 29},
                        "leo700-r300": {"Mariner 3": 30, "SOHO": 31},
                        "leo700-r500": {"Mariner 3": 32, "SOHO": 33}}
#: The other eight vehicles' r(t) are in appendix A (their order there is not given).
FIGURES_700_APPENDIX = {"leo700-r100": "35-42", "leo700-r300": "43-50", "leo700-r500": "51-58"}
#: The collision time of the theta-phi maps as their captions define them (Figs 13-16).
TC_FIXED_MAP = {"leo220": 2667.0, "leo700-r100": 2980.0, "leo700-r300": 2980.0,
                "leo700-r500": 2980.0}


class Strategy(NamedTuple):
    """A scan preset of sec. 4.3 / 6.1: angle steps (degrees, the end values included or not),
    t_c grid (s; ``tc_max=None``: up to the orbital period, excluded) and the r_max rule."""

    name: str
    angle_step: float
    include_ends: bool
    tc_min: float
    tc_max: Optional[float]
    tc_step: float
    r_max_limit: Optional[float]  # km; None: the orbit radius R (condition (37), r_max / R < 1)


#: Strategy I (Jesus et al. 2012, dissertation sec. 4.3): 0 <= theta < 360, 0 <= phi < 180,
#: t_c from 1 s in 1-s steps up to (not beyond) the orbital period, keep r_max / R < 1 (37). The
#: angle step is not printed; 5 deg as in Strategy II.
STRATEGY_I = Strategy("I", 5.0, False, 1.0, None, 1.0, None)
#: Strategy II (sec. 6.1): both ends included, 5-deg steps, t_c in [1200, 3000] s in 5-s steps,
#: keep r_max <= 2000 km.
STRATEGY_II = Strategy("II", 5.0, True, 1200.0, 3000.0, 5.0, 2000.0)


# ---- states and burns of the evasive-maneuver scenarios ------------------------------------------

def burn_arithmetic(sc: Scenario, v: Vehicle) -> Dict[str, float]:
    """The arithmetic columns of Tables 7-9 for a vehicle: eq. (112) and M(t_c).

    Returns
    -------
    dict
        ``M_tc_kg`` (M0 - mdot t_c), ``dv_x_km_s`` (eq. (112): the along-track share
        ``ve / sqrt(3) ln(M0 / M(t_c))`` of the Tsiolkovsky Delta v), ``v_orbit_km_s`` (circular
        speed) and ``v_xf_km_s`` (their sum).
    """
    m_tc = v.m0 - sc.mdot[v.name] * sc.tc
    dv_x = sc.ve / math.sqrt(3.0) * math.log(v.m0 / m_tc)
    v_orbit = math.sqrt(MU / (R_E + sc.altitude))
    return {"M_tc_kg": m_tc, "dv_x_km_s": dv_x, "v_orbit_km_s": v_orbit, "v_xf_km_s": v_orbit + dv_x}


def orbit(sc: Scenario) -> Tuple[float, float]:
    """The chief's circular orbit of a scenario.

    Parameters
    ----------
    sc : Scenario

    Returns
    -------
    (R, n) : tuple of float
        Orbit radius ``R_E + h`` (km) and mean motion (rad/s).
    """
    R = R_E + sc.altitude
    return R, mean_motion(R, MU)


def initial_state(sc: Scenario, r0: Optional[Scalar] = None, theta: Optional[Scalar] = None,
                  phi: Optional[Scalar] = None, tc: Optional[Scalar] = None) -> FloatArray:
    """RSW state of the debris relative to the vehicle at ``t = 0``: on the sphere (109), with the
    collision velocity for ``tc`` (eqs. (32)-(34)).

    Parameters
    ----------
    sc : Scenario
        The scenario; each of the other arguments overrides its value when given.
    r0 : float, optional
        Initial distance, km.
    theta, phi : float, optional
        Angles of (109) in the CW1960 frame, degrees.
    tc : float, optional
        Collision time, s.

    Returns
    -------
    ndarray, shape (6,)
        ``[r0; v0]``, km and km/s.

    Warns
    -----
    IllConditionedWarning, LinearizationWarning
        When the collision geometry crosses the bounds of :mod:`cwpy.diagnostics` (a ``tc``
        near half or whole periods; a coast that leaves the linear model's region).
    """
    R, n = orbit(sc)
    r = sphere_point(sc.r0 if r0 is None else r0, sc.theta_deg if theta is None else theta,
                     sc.phi_deg if phi is None else phi)
    return np.r_[r, collision_case(r, sc.tc if tc is None else tc, n, a=R).v0]


def exhaust_velocity(ve: Scalar) -> FloatArray:
    """The dissertation's exhaust-velocity vector: equal CW1960 components ``ve / sqrt(3)``.

    Parameters
    ----------
    ve : float
        Exhaust speed, km/s.

    Returns
    -------
    ndarray, shape (3,)
        The vector in RSW, km/s.
    """
    return convert_frame(np.full(3, ve / math.sqrt(3.0)), "cw1960", "rsw")


def make_burn(sc: Scenario, v: Vehicle, mdot: Optional[Scalar] = None, ve: Optional[Scalar] = None,
              start: Scalar = 0.0, duration: Optional[Scalar] = None,
              tc: Optional[Scalar] = None) -> LinearMassBurn:
    """The vehicle's linear-mass burn: the dissertation's (thrust over ``[0, t_c]``, equal CW1960
    components of ``ve``) unless overridden; burnout at the dry mass.

    Parameters
    ----------
    sc : Scenario
    v : Vehicle
    mdot : float, optional
        Mass flow, kg/s (default: the scenario's for the vehicle).
    ve : float, optional
        Exhaust speed, km/s (default: the scenario's).
    start : float, optional
        Burn start, s.
    duration : float, optional
        Burn length, s (default: until ``tc``).
    tc : float, optional
        Collision time, s (default: the scenario's).

    Returns
    -------
    LinearMassBurn
        On the chief (the vehicle).
    """
    tc = sc.tc if tc is None else tc
    return LinearMassBurn(m0=v.m0, mdot=sc.mdot[v.name] if mdot is None else mdot,
                          ve=exhaust_velocity(sc.ve if ve is None else ve), on="chief", start=start,
                          duration=(tc - start) if duration is None else duration,
                          dry_mass=v.dry_mass)


def geometry(sc: Scenario) -> Dict[str, Any]:
    """Collision geometry of a scenario: initial state, V0, coast extrema, debris elements.

    The debris elements come from the Gibbs method on three inertial positions at 1000, 1001 and
    1002 s (Figs 19, 25-27; equatorial chief with ``Phi0 = 0``), in their quadrants and as bare
    arccos values (the documents' convention), with the coplanarity of the three positions.

    Returns
    -------
    dict
        JSON-ready values, keys suffixed with their units (``_km``, ``_s``, ``_rad_s``, ...).
    """
    R, n = orbit(sc)
    x0 = initial_state(sc)
    c = collision_case(x0[:3], sc.tc, n)
    pos = [inertial_from_relative(propagate(x0, t, n), t, a=R, mu=MU)[1][:3]
           for t in (1000.0, 1001.0, 1002.0)]
    g = gibbs(*pos, mu=MU, full_output=True)
    el = orbital_elements(pos[1], g.v2, mu=MU)
    principal = orbital_elements(pos[1], g.v2, mu=MU, arccos_principal=True)
    printed = PRINTED_FIG19 if sc.name.startswith("leo220") else PRINTED_FIGS_25_27.get(sc.name)
    return {
        "scenario": sc.name, "altitude_km": sc.altitude, "R_km": R, "n_rad_s": n,
        "period_s": 2 * math.pi / n, "r0_km": sc.r0, "theta_deg": sc.theta_deg,
        "phi_deg": sc.phi_deg, "tc_s": sc.tc, "x0_rsw": x0.tolist(), "V0_km_s": c.speed,
        "r_max_km": c.r_max, "t_r_max_s": c.t_r_max, "range_ratio": (c.r_max / R) ** 2,
        "y_max_km": c.y_max, "t_y_max_s": c.t_y_max, "radial_ratio": 2 * c.y_max / R,
        "debris_elements": {k: getattr(el, k) for k in ("a", "e", "i", "raan", "argp", "nu")},
        "debris_elements_principal": {k: getattr(principal, k)
                                      for k in ("a", "e", "i", "raan", "argp", "nu")},
        "gibbs_coplanarity": g.coplanarity,
        "debris_elements_printed": printed,
    }


# ---- the homework (seed 001) ---------------------------------------------------------------------

#: Orbital period of the homework's chief, s.
HOMEWORK_PERIOD: float = 6000.0
#: Angle between the two satellites' orbit planes, degrees.
HOMEWORK_PLANE_OFFSET_DEG: float = 0.01
#: Satellite 2 relative to satellite 1 at t = 0 (RSW), km.
HOMEWORK_R0: Tuple[float, float, float] = (0.0, -1.0, 1.0)
#: Part D: half-widths of the initial position (km) and velocity (km/s) errors per axis.
HOMEWORK_POSITION_ERROR: float = 1e-3
HOMEWORK_VELOCITY_ERROR: float = 1e-5


class HomeworkSetup(NamedTuple):
    """The homework's orbit and initial state: mean motion (rad/s), semi-major axis (km), RSW
    state ``[r0; v0]`` (km, km/s)."""

    n: float
    a: float
    x0: FloatArray


def homework_setup(period: Scalar = HOMEWORK_PERIOD,
                   plane_offset_deg: Scalar = HOMEWORK_PLANE_OFFSET_DEG,
                   r0: Sequence[float] = HOMEWORK_R0, mu: Scalar = MU_EARTH) -> HomeworkSetup:
    """Orbit and initial relative state of the homework's two satellites.

    The plane offset sets the out-of-plane amplitude ``z_max = a tan(alpha)``; ``z'(0) < 0``
    (homework eq. (6)), the in-plane velocity is zero.

    Parameters
    ----------
    period : float, optional
        Orbital period, s.
    plane_offset_deg : float, optional
        Plane offset alpha, degrees.
    r0 : sequence of 3 float, optional
        Initial relative position (RSW), km.
    mu : float, optional
        km^3/s^2.

    Returns
    -------
    HomeworkSetup

    Raises
    ------
    ValueError
        When ``z_max <= |z0|``.
    """
    n = mean_motion_from_period(period)
    a = semi_major_axis_from_period(period, mu)
    z_max = a * math.tan(math.radians(plane_offset_deg))
    z0 = float(r0[2])
    if z_max <= abs(z0):
        raise ValueError("plane_offset_deg: the plane offset must give z_max = a tan(alpha) > |z0|")
    vz0 = -math.sqrt(z_max ** 2 - z0 ** 2) * n  # z'(0) < 0 (homework eq. (6))
    return HomeworkSetup(n, a, np.array([r0[0], r0[1], z0, 0.0, 0.0, vz0]))
