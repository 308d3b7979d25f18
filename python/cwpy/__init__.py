"""cwpy: Clohessy-Wiltshire relative motion under variable-mass thrust.

Python front end of the C++ library ``cw``. Frame: RSW (x radial outward, y along-track,
z orbit normal) unless a ``frame`` argument says otherwise. State order ``[x, y, z, vx, vy, vz]``.
Units: km, s, kg, km/s; mean motion ``n`` in rad/s.

Every function accepts numpy arrays (any float dtype, any memory layout) and returns float64
arrays. Invalid input raises ``ValueError`` (or ``TypeError`` for a wrong shape) whose message
names the parameter and the rule it broke.
"""

from . import _startup  # noqa: F401 (first: Ctrl-C while the CLI starts exits 130)
from . import _core  # noqa: F401 (cwpy._core, the extension)
from . import limits  # noqa: F401 (cwpy.limits: work and memory bounds)
from ._version import __version__  # noqa: F401
from ._core import G0, HAS_CVODE, MU_EARTH, R_EARTH, R_EARTH_DISSERTATION
from .burns import (BurnPlan, ConstantAccelerationBurn, ExponentialMassBurn, LinearMassBurn,
                    Thruster, burn_plan, check_log_existence, delta_v, exhaust_velocity_from_isp,
                    isp_from_exhaust_velocity, propellant_used, thrust, time_to_depletion,
                    vehicle_mass)
from .collision import CollisionMap, Status, closest_approach, collision_map, max_radial, max_range
from .diagnostics import CwpyWarning, IllConditionedWarning, LinearizationWarning
from .collision_probability import (PcMethod, collision_probability, collision_probability_2d,
                                    pc_at_closest_approach)
from .conjunction import (Conjunction, ConjunctionObject, PcResult, ShortEncounterValidity,
                          conjunction_pc)
from .cdm import read_cdm
from .monte_carlo import MonteCarloPc, conjunction_monte_carlo_pc, monte_carlo_pc
from .collision_probability_3d import (Pc3d, conjunction_eccentric_pc_3d, conjunction_pc_3d,
                                       eccentric_pc_3d, pc_3d)
from .monte_carlo_eccentric import conjunction_eccentric_monte_carlo_pc, eccentric_monte_carlo_pc
from .cam import (CamDesign, CamInfeasibility, CamTrade, ImpulsiveCam, Vehicle, cam_trade,
                  design_cam)
from .tle import TleApproach, screen_tle
from .eccentric import (eccentric_from_mean, eccentric_from_true, integrate_eccentric,
                        mean_from_eccentric, mean_from_true, propagate_eccentric, true_anomaly_at,
                        true_from_eccentric, true_from_mean, ya_stm)
from .frames import FRAMES, convert_frame
from .inertial import (GibbsResult, gibbs, gibbs_coplanarity, inertial_from_relative,
                       inertial_state_from_relative, orbital_elements, relative_from_inertial,
                       relative_state_from_inertial)
from .maneuver import (DIRECTIONS, METRICS, Design, DirectionMode, MissMetric, burn_response,
                       equal_components_direction,
                       evaluate_burn, max_min_direction, min_propellant_burn, optimal_direction,
                       ParetoFront, pareto_front)
from .orbit import mean_motion, mean_motion_from_period, semi_major_axis_from_period
from .reference import CvodeMethod, Model, integrate
from .reference_encounter import CamVerification, verify_cam
from .schweighart_sedwick import J2_EARTH, ClohessyWiltshire, SchweighartSedwick
from .sici import sici
from .stm import propagate, propagate_covariance, stm
from .targeting import (collision_velocity, null_out_of_plane, radial_free_transfer_time,
                        rendezvous, targeting_velocity)
from .uncertainty import worst_case_deviation, worst_case_miss

__all__ = [
    "MU_EARTH", "R_EARTH", "R_EARTH_DISSERTATION", "G0", "HAS_CVODE",
    # warnings (cwpy.diagnostics)
    "CwpyWarning", "LinearizationWarning", "IllConditionedWarning",
    # circular orbits (cwpy.orbit)
    "mean_motion", "mean_motion_from_period", "semi_major_axis_from_period",
    # state transition (cwpy.stm), frames (cwpy.frames)
    "stm", "propagate", "propagate_covariance", "convert_frame", "FRAMES",
    # targeting, bounds (cwpy.uncertainty), Si/Ci (cwpy.sici), CVODE reference (cwpy.reference)
    "collision_velocity", "targeting_velocity", "rendezvous", "null_out_of_plane",
    "radial_free_transfer_time",
    "worst_case_miss", "worst_case_deviation", "sici", "integrate", "CvodeMethod", "Model",
    # thrust arcs (cwpy.burns)
    "LinearMassBurn", "ExponentialMassBurn", "ConstantAccelerationBurn", "vehicle_mass",
    "Thruster", "BurnPlan", "burn_plan",
    "delta_v", "exhaust_velocity_from_isp", "isp_from_exhaust_velocity", "thrust",
    "time_to_depletion", "propellant_used", "check_log_existence",
    # collision conditions (cwpy.collision), inertial states (cwpy.inertial)
    "CollisionMap", "Status", "collision_map", "closest_approach", "max_range", "max_radial",
    "gibbs", "gibbs_coplanarity", "GibbsResult",
    "orbital_elements", "inertial_from_relative", "relative_from_inertial",
    "relative_state_from_inertial", "inertial_state_from_relative",
    # maneuver design (cwpy.maneuver)
    "DIRECTIONS", "METRICS", "DirectionMode", "MissMetric", "Design", "burn_response",
    "equal_components_direction",
    "evaluate_burn", "max_min_direction", "min_propellant_burn", "optimal_direction", "pareto_front",
    "ParetoFront",
    # collision probability (cwpy.collision_probability)
    "PcMethod", "collision_probability", "collision_probability_2d", "pc_at_closest_approach",
    # conjunctions: CDM reader (cwpy.cdm), Pc of a conjunction (cwpy.conjunction), TLEs (cwpy.tle)
    "Conjunction", "ConjunctionObject", "PcResult", "ShortEncounterValidity", "conjunction_pc",
    "MonteCarloPc", "monte_carlo_pc", "conjunction_monte_carlo_pc", "Pc3d", "pc_3d", "conjunction_pc_3d",
    "eccentric_pc_3d", "conjunction_eccentric_pc_3d",
    "read_cdm", "TleApproach", "screen_tle",
    # collision-avoidance maneuver (cwpy.cam)
    "design_cam", "cam_trade", "Vehicle", "CamDesign", "ImpulsiveCam", "CamTrade",
    "CamInfeasibility",
    # a CAM flown in the nonlinear truth (cwpy.reference_encounter)
    "CamVerification", "verify_cam",
    # J2: the Schweighart-Sedwick relative model (cwpy.schweighart_sedwick)
    "SchweighartSedwick", "ClohessyWiltshire", "J2_EARTH",
]
# eccentric chief orbits (cwpy.eccentric); listed, not added from eccentric.__all__, so that type
# checkers see the re-exports
__all__ += ["ya_stm", "propagate_eccentric", "true_anomaly_at", "eccentric_from_mean",
            "mean_from_eccentric", "true_from_eccentric", "eccentric_from_true", "true_from_mean",
            "mean_from_true", "integrate_eccentric"]
# Monte Carlo Pc about an eccentric chief (cwpy.monte_carlo_eccentric)
__all__ += ["eccentric_monte_carlo_pc", "conjunction_eccentric_monte_carlo_pc"]
