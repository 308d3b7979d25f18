#pragma once
/// @file reference_encounter.hpp
/// Nonlinear "truth" of a conjunction with a collision-avoidance burn: both objects flown under
/// two-body gravity with SUNDIALS CVODE, object 1 thrusting a linear-mass burn, and the closest
/// approach found by CVODE's own root finding.
///
/// Frame: inertial, centred on the attracting body (the frame the two input states share: EME2000,
/// GCRF, TEME, ...). Outputs also in object 1's RSW frame (x radial, y along-track = w x r, z orbit
/// normal, from its position and inertial velocity; axes at the time of the output).
/// State order: [x, y, z, vx, vy, vz] (km, km/s); mass in kg.
/// Time: s on the *encounter axis*, t = 0 at the epoch of the given states (the CDM's TCA).
///
/// Problem. Given the inertial states X1, X2 of objects 1 and 2 at t = 0, integrate backwards
/// (coasting) to t_start = min(burn start, window begin), then forwards from t_start to the window
/// end with object 1 flying the burn. The integrated state (19 components) is
///   [X1n (6), m, delta (6), rho_n (6)]:
/// X1n the nominal (unburned) object 1, m its mass, delta = X1 - X1n the deviation of the burned
/// object 1 from its nominal, rho_n = X2 - X1n the nominal relative state, with
///   r1n'' = g(r1n),
///   delta'' = [g(r1n + delta) - g(r1n)] + Q(X1n + delta) a(t, m),
///   rho_n'' = g(r1n + rho_n) - g(r1n),          m' = -mdot (during the burn),
/// g(P) = -mu P / |P|^3, both differences in Battin's form (no cancellation for small delta; see
/// cw/reference_integrator.hpp), Q(X) = [r^ s^ w^] the RSW axes of object 1's *actual* (burned)
/// state, and a = -ve mdot / m the thrust acceleration of a linear-mass burn in those axes
/// (ve the exhaust velocity, fixed in RSW; m the *integrated* mass; the arc and its burnout as in
/// cw/reference_burn_plan.hpp, whose BurnForcing supplies them). The burned relative state is
/// rho = rho_n - delta. Carrying the deviation as its own state keeps it exact when it is small
/// next to |r| (a burn of a few cm/s), and it is the quantity the CW / Yamanaka-Ankersen model of
/// the maneuver linearizes (delta(burn start) = 0).
///
/// Closest approach. Inside [window.begin, window.end] CVODE locates the roots of
///   g_nominal = rho_n . rho_n'   and   g_burned = rho . rho'
/// (CVodeRootInit: the range rate times the range; a root where g increases is a local minimum of
/// the range). The closest approach of each pair is the smallest range over the window: the least
/// local minimum, or the window's edge when the range is smaller there (local_minimum = false).
///
/// Gravity (EncounterOptions::gravity): the point mass g above, or g plus the zonal harmonics J2
/// (J3, J4 optional: EncounterOptions::j2, j3, j4, body_radius), the accelerations of the J2 truth
/// of the reference integrator (cw/reference_integrator.hpp, Model::kZonal; one implementation,
/// src/cvode_support.hpp), with the pole along the frame's z axis (EME2000, GCRF and TEME have it
/// within a fraction of a degree of the true pole). Both objects, the nominal and the burned object
/// 1, feel the same field; the zonal part p enters as p(r1n) and the differences
/// p(r1n + delta) - p(r1n), p(r1n + rho_n) - p(r1n) (formed directly: p is ~1e-3 of g, so their
/// rounding is ~1e-3 of the point-mass difference's). The backward coast to the burn start is
/// flown in the same field. Not modelled: higher harmonics, drag, third bodies.
///
/// Compiled (target cw::reference, needs SUNDIALS). Thread-safe (each call owns its SUNDIALS
/// context and memory). No function throws.

#include <limits>

#include "cw/constants.hpp"
#include "cw/parallel.hpp"
#include "cw/reference_integrator.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw::reference {

/// Gravity field of the encounter truth (file comment).
enum class Gravity {
  kPointMass = 0,  ///< Keplerian two-body gravity mu / r^2
  kZonal = 1,      ///< point mass + zonal J2 (J3, J4): EncounterOptions::j2, j3, j4, body_radius
};

/// How the encounter is integrated.
struct EncounterOptions {
  Tolerances tol{};                 ///< CVODE tolerances (cw/reference_integrator.hpp), same rules
  Method method = Method::kAdams;   ///< linear multistep family
  double max_step = 0.0;            ///< largest internal step (s, finite, >= 0; 0 = no limit)
  double mu = kMuEarth;             ///< gravitational parameter (km^3/s^2, finite, > 0)
  Gravity gravity = Gravity::kPointMass;
  /// kZonal only: unnormalized zonal coefficients (finite; 0 = left out) and the body's equatorial
  /// radius (km, finite, >= 0), as Options of the reference integrator. Defaults: Earth's J2
  /// (EGM96) alone, WGS-84 radius; Earth's J3 = -2.53265649e-6, J4 = -1.61962159e-6.
  double j2 = 1.08262668e-3;
  double j3 = 0.0;
  double j4 = 0.0;
  double body_radius = kEarthRadiusWgs84;
  /// Polled from the right-hand side (cw/parallel.hpp, on the calling thread), as
  /// Options::cancel of the reference integrator; once set the integration stops and
  /// integrate_encounter fails with Status::kCancelled. Null: never cancelled.
  Cancellation* cancel = nullptr;
};

/// Object 1's burn: a linear-mass arc m(s) = m0 - mdot s (cw/burn.hpp, LinearMassArc), placed on
/// the encounter axis. Same rules as LinearMassArc (its messages name the member), plus a finite
/// start anywhere on the axis (usually < 0: before the TCA).
struct EncounterBurn {
  double start = std::numeric_limits<double>::quiet_NaN();  ///< burn start (s, encounter axis, finite)
  double duration = std::numeric_limits<double>::quiet_NaN();  ///< cut-off (s, >= 0; +inf = to burnout)
  double m0 = std::numeric_limits<double>::quiet_NaN();     ///< object 1's mass at the start (kg, > dry_mass)
  double mdot = std::numeric_limits<double>::quiet_NaN();   ///< propellant flow (kg/s, > 0)
  double dry_mass = 0.0;  ///< burnout mass (kg, >= 0; 0 = no limit, then m0 - mdot duration > 0)
  /// Exhaust velocity (km/s, != 0) fixed in object 1's actual RSW axes: object 1 accelerates by
  /// -ve mdot / m (it moves opposite its exhaust).
  Vec3<double> ve = Vec3<double>::Constant(std::numeric_limits<double>::quiet_NaN());
};

/// The closest approach of one pair (nominal or burned) over the window.
struct EncounterApproach {
  double time = 0.0;                      ///< s, encounter axis
  double miss = 0.0;                      ///< |rho| (km)
  Vec6<double> relative = Vec6<double>::Zero();  ///< rho = X2 - X1, inertial (km, km/s)
  /// rho in object 1's RSW at `time`: [Q^T r, Q^T (v - omega x r)], omega = r1 x v1 / |r1|^2
  /// (velocity relative to the rotating frame: the CW state).
  Vec6<double> relative_rsw = Vec6<double>::Zero();
  Vec6<double> object1 = Vec6<double>::Zero();  ///< object 1's inertial state at `time`
  bool local_minimum = false;  ///< true: a root of the range rate; false: the window's edge
};

/// Result of integrate_encounter.
struct Encounter {
  EncounterApproach burned;   ///< object 1 flying the burn
  EncounterApproach nominal;  ///< both objects coasting (the check of the back-propagation)
  /// Deviation delta = X1 - X1n at t = 0 in the nominal object 1's RSW (velocity relative to the
  /// rotating frame, as relative_rsw): what the CW model of the burn predicts for delta(TCA).
  Vec6<double> deviation_rsw = Vec6<double>::Zero();
  Vec6<double> deviation_at_tca = Vec6<double>::Zero();  ///< inertial delta at burned.time
  double start_time = 0.0;  ///< t_start (s): where the backward coast ended and the forward run began
  Vec6<double> object1_start = Vec6<double>::Zero();  ///< inertial state of object 1 at t_start
  Vec6<double> object2_start = Vec6<double>::Zero();  ///< inertial state of object 2 at t_start
  double final_mass = 0.0;  ///< object 1's mass at the window end (kg, integrated; 0 without a burn)
  Stats stats{};            ///< summed over the backward and forward runs
};

/// Flies the encounter (see the file comment).
///
/// @param object1, object2  inertial states at t = 0 (km, km/s; finite, |r| > 0, r x v != 0 for object 1)
/// @param burn              object 1's burn, or nullptr for none (burned == nominal)
/// @param window_begin, window_end  search interval of the closest approach (s, encounter axis,
///                          finite, window_begin <= 0 <= window_end, window_begin < window_end)
/// @return the encounter, or kInvalidArgument (message names the parameter), kIntegratorFailure,
///         or kCancelled when options.cancel stopped it.
[[nodiscard]] Result<Encounter> integrate_encounter(const Vec6<double>& object1,
                                                    const Vec6<double>& object2,
                                                    const EncounterBurn* burn, double window_begin,
                                                    double window_end,
                                                    const EncounterOptions& options = EncounterOptions{}) noexcept;

}  // namespace cw::reference
