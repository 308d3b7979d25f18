#pragma once
/// @file reference_integrator.hpp
/// (formerly cw/cvode_reference.hpp; integrate_reference was integrate_cw).
/// Numerical reference ("truth") for the closed-form Clohessy-Wiltshire solutions: the CW equations
/// integrated with SUNDIALS CVODE at tight tolerances.
///
/// Frame: RSW / Hill (x radial outward, y along-track, z orbit normal), origin on the circular
/// reference orbit of mean motion n.
/// State order: [x, y, z, vx, vy, vz] (km, km/s), plus the mass m (kg) as a 7th integrated state.
/// Units: km, s, kg. Time t in s, on the caller's own axis (t0 need not be 0).
///
/// Equations (Model::kClohessyWiltshire):
///   x'' - 2 n y' - 3 n^2 x = ax,   y'' + 2 n x' = ay,   z'' + n^2 z = az,   m' = -mass_flow(t, m),
/// with (ax, ay, az, mass_flow) supplied by a Forcing (nullptr = coast, m constant).
///
/// Model::kNonlinear ("nonlinear truth", the model the CW equations linearize): the chief and the
/// deputy are point masses moving under full (Keplerian, point-mass) two-body gravity mu, each with
/// its own thrust acceleration (Forcing::evaluate_objects). They are described in the frame that
/// rotates uniformly at n about the orbit normal with the *unperturbed* circular reference orbit of
/// radius R (n^2 R^3 = mu): origin at the reference point (R, 0, 0) from the attracting centre, axes
/// RSW of that point. The chief starts on the reference point at rest (its deviation dc(t0) = 0)
/// and stays there while it does not thrust; a thrusting chief leaves it, so the frame is not
/// re-centred on the chief. The output is the deputy minus the chief in this frame,
/// rho = P_d - P_c, the same quantity the CW state approximates. With P = (R, 0, 0) + d,
///   d'' = -2 n z_hat x d' + n^2 (d_x, d_y, 0) + [g(R e_x + d) - g(R e_x)] + a,
///   g(P) = -mu P / |P|^3
/// (the centrifugal term on (R, 0, 0) cancels g(R e_x) exactly since n^2 R = mu / R^2). The
/// integrated state is [rho, m, dc] (13 components): rho'' has the same rotating-frame terms plus
/// g(P_c + rho) - g(P_c) and the relative thrust a_d - a_c; dc'' has g(P_c) - g(R e_x) and a_c.
/// Both gravity differences are evaluated with Battin's form (no cancellation for |rho| << R):
///   g(r + rho) - g(r) = -mu / |r + rho|^3 [rho - F(q) r],  q = rho.(2 r + rho) / |r|^2,
///   F(q) = q (3 + 3 q + q^2) / (1 + (1 + q)^(3/2)).
/// Linearized in rho and dc this is exactly the CW model; the difference is O(|rho|^2 / R) per unit
/// n^2 (tests/python/test_burns.py checks that scaling). Not modelled: J2 and other perturbations,
/// a chief orbit that is not the circular reference orbit at t0.
///
/// Eccentric chief orbits (options.eccentricity e in [0, 1), options.true_anomaly nu0 at t0; the
/// chief's mean motion is n, its semi-major axis a = (mu / n^2)^(1/3) or options.radius). The frame
/// is the RSW frame of the *unperturbed Keplerian* chief orbit through the chief's state at t0
/// (x radial, y along-track, z normal, rotating with the true anomaly), the state is deputy minus
/// chief, velocities relative to that rotating frame: the frame and state of cw/yamanaka_ankersen.hpp.
/// Model::kEccentricLinear: the linearized equations about the Keplerian chief (r = |r_chief|,
/// w = h / r^2, w' = -2 w r' / r, h = sqrt(mu a (1 - e^2))),
///   x'' = 2 w y' + w' y + (w^2 + 2 mu / r^3) x + ax,   y'' = -2 w x' - w' x + (w^2 - mu / r^3) y + ay,
///   z'' = -mu / r^3 z + az,
/// with the chief's radius integrated alongside, r'' = h^2 / r^3 - mu / r^2 (state [x..vz, m, r, r'],
/// 9 components), so the truth does not use the Kepler solver of cw/kepler.hpp. At e = 0 this is the
/// CW model. Model::kEccentricNonlinear: both objects under full two-body gravity, integrated in
/// the inertial (perifocal) frame: rho_I'' = g(R_c + rho_I) - g(R_c) + C (a_d - a_c) with Battin's
/// difference (above), the chief R_c'' = g(R_c) + C a_c, and the unperturbed reference chief
/// R_ref'' = g(R_ref) (state [rho_I, rho_I', m, R_c, R_c', R_ref, R_ref'], 19 components), C = the
/// RSW axes of R_ref (thrust is given in RSW). Input and output go through the exact rotating-frame
/// map of R_ref, rho = C^T rho_I, v = C^T (rho_I' - omega x rho_I), omega = R_ref x V_ref / |R_ref|^2.
/// Linearized in rho this is kEccentricLinear; the difference is O(|rho|^2 / a) per unit n^2, i.e.
/// C |rho| / a relative, with C steep in e (measured over two orbits: 19 at e = 0.1, 178 at 0.5,
/// 1160 at 0.7; tests/reference/test_eccentric_cvode.cpp).
///
/// Model::kZonal ("J2 truth"): both objects under point-mass gravity plus the zonal harmonics J2
/// (and optionally J3, J4) of the central body, integrated in the body-centred inertial frame whose z
/// axis is the body's pole: rho_I'' = g(R_c + rho_I) - g(R_c) + C (a_d - a_c), R_c'' = g(R_c) + C a_c,
/// g = point mass (Battin's difference, above) + zonal terms a_k = -mu J_k R^k / |P|^(k+2)
/// [-((k+1) P_k(u) + u P_k'(u)) P^ + P_k'(u) z^], u = P_z / |P| (the gradient of
/// -mu J_k R^k P_k(u) / |P|^(k+1); for k = 2 the familiar -(3/2) mu J2 R^2 / |P|^5 [x (1 - 5 u^2),
/// y (1 - 5 u^2), z (3 - 5 u^2)]). State [rho_I, rho_I', m, R_c, V_c] (13 components). The chief
/// starts on the circular Keplerian orbit of radius a (options.radius or (mu / n^2)^(1/3)), speed
/// sqrt(mu / a) (or options.chief_speed), inclination options.inclination, node options.raan and argument of latitude
/// options.argument_of_latitude; J2 then makes it osculate about that orbit (radius oscillation
/// ~ J2 R^2 / a). The frame of the input and output states is the chief's own RSW frame (axes from its
/// inertial position and velocity, C above), the state deputy minus chief, velocities relative to
/// the frame rotating at omega = R_c x V_c / |R_c|^2 (the map of kEccentricNonlinear). n is only used
/// to derive a. Checks: tests/reference/test_zonal_cvode.cpp (secular nodal rate, energy and the
/// polar angular momentum without thrust, the kNonlinear model at J2 = 0).
///
/// Compiled, not header-only: link the CMake target `cw::reference` (built only when SUNDIALS >= 6 is
/// found; CMake variable CW_HAS_CVODE). Everything here is thread-safe: each call owns its own
/// SUNDIALS context and solver memory. No function throws.

#include <cstddef>
#include <vector>

#include "cw/parallel.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw::reference {

/// Dynamics integrated (see the file comment).
enum class Model {
  kClohessyWiltshire = 0,  ///< linear CW (Hill) equations in RSW
  kNonlinear = 1,          ///< two-body motion of both objects, relative state in the rotating frame
  kEccentricLinear = 2,    ///< linearized motion about an eccentric Keplerian chief (see above)
  kEccentricNonlinear = 3, ///< two-body motion of both objects about an eccentric chief orbit
  kZonal = 4,              ///< point mass + zonal J2 (J3, J4) motion of both objects ("J2 truth")
};

/// CVODE linear multistep family. Both use a Newton iteration with a dense linear solver and the
/// analytic Jacobian. kAdams (non-stiff, orders 1-12) is the measured choice for this non-stiff
/// problem: at the default tolerances its worst global error over 5 periods is 1.1e-11 against
/// 3.8e-10 for kBdf (orders 1-5), with 6x fewer steps. kBdf is kept for cross-checks.
enum class Method {
  kAdams = 0,
  kBdf = 1,
};

/// Error control. CVODE keeps the local error of component i below rtol * |y_i| + atol_i, with one
/// absolute tolerance per unit (positions, velocities, mass): a single atol shared by km and km/s
/// would be 1e3-1e6 times too loose for the velocities (|v| ~ n |r| ~ 1e-3 |r| per second).
/// Defaults: measured global error of the homogeneous CW solution <= ~1e-11 (relative, normwise per
/// block) over 5 periods for LEO and GEO mean motions (see tests/reference).
struct Tolerances {
  double rtol = 1e-13;            ///< relative tolerance, finite and > 0
  double atol_position = 1e-15;   ///< absolute tolerance on x, y, z (km), finite and > 0
  double atol_velocity = 1e-18;   ///< absolute tolerance on vx, vy, vz (km/s), finite and > 0
  double atol_mass = 1e-12;       ///< absolute tolerance on m (kg), finite and > 0
  long max_steps = 10'000'000;    ///< max internal steps between two consecutive stops, > 0
};

/// Everything that selects how the reference is computed.
struct Options {
  Tolerances tol{};
  Method method = Method::kAdams;
  Model model = Model::kClohessyWiltshire;
  double max_step = 0.0;  ///< largest internal step (s), finite and >= 0; 0 = no limit
  /// kNonlinear (and kEccentric*, as the semi-major axis a): radius R of the circular reference orbit (km). 0 = derived from n and mu,
  /// R = (mu / n^2)^(1/3); otherwise finite, > 0 and consistent with n: |n^2 R^3 / mu - 1| <= 1e-9.
  double radius = 0.0;
  double mu = 398600.4418;  ///< kNonlinear, kEccentric*: gravitational parameter (km^3/s^2), finite, > 0
  /// kEccentric* only: chief eccentricity, finite and in [0, 1). (radius is then the chief's
  /// semi-major axis a, same rule as R above, reported as "a: ...".)
  double eccentricity = 0.0;
  double true_anomaly = 0.0;  ///< kEccentric* only: chief true anomaly at t0 (rad), finite
  /// Polled from the right-hand side (cw/parallel.hpp, on the calling thread); once set the
  /// integration stops and fails with Status::kCancelled. Null: never cancelled.
  Cancellation* cancel = nullptr;
  /// kZonal only: unnormalized zonal coefficients of the central body (finite; 0 = left out) and its
  /// equatorial radius (km, finite, >= 0). Defaults: Earth (EGM96 J2, J3, J4; WGS-84 radius) with
  /// J3 = J4 = 0, i.e. point mass + J2.
  double j2 = 1.08262668e-3;
  double j3 = 0.0;  ///< Earth: -2.53265649e-6
  double j4 = 0.0;  ///< Earth: -1.61962159e-6
  double body_radius = 6378.137;
  double inclination = 0.0;           ///< kZonal only: chief inclination at t0 (rad), finite
  double raan = 0.0;                  ///< kZonal only: chief right ascension of the node at t0 (rad), finite
  double argument_of_latitude = 0.0;  ///< kZonal only: chief argument of latitude at t0 (rad), finite
  /// kZonal only: the chief's speed at t0 (km/s, along-track), finite and >= 0; 0 = the Keplerian
  /// circular speed sqrt(mu / a). E.g. a n c puts it on the Schweighart-Sedwick reference orbit
  /// (rate n c, cw/schweighart_sedwick.hpp), which stays circular on average under J2.
  double chief_speed = 0.0;
};

/// Thrust and mass flow acting on the relative state. Implemented by burn plans.
class Forcing {
 public:
  virtual ~Forcing() = default;

  /// Acceleration on the relative state (km/s^2, RSW) and mass flow (kg/s, finite and >= 0; the
  /// mass obeys m' = -mass_flow) at time t with current mass m (> 0).
  /// The integrator only calls this with t strictly between two consecutive breakpoints (times on
  /// a breakpoint are nudged one ulp into the arc being integrated), so the value a piecewise
  /// forcing returns exactly at a breakpoint never matters.
  virtual void evaluate(double t, double mass, double accel[3], double* mass_flow) const noexcept = 0;

  /// Model::kNonlinear: each object's own thrust acceleration (km/s^2, RSW), whose difference
  /// deputy - chief is evaluate()'s relative acceleration. Default: everything on the deputy
  /// (chief = 0, deputy = evaluate()'s accel), which leaves the CW model's meaning unchanged.
  virtual void evaluate_objects(double t, double mass, double chief[3], double deputy[3],
                                double* mass_flow) const noexcept {
    evaluate(t, mass, deputy, mass_flow);
    chief[0] = chief[1] = chief[2] = 0.0;
  }

  /// Times (s, finite, any order, duplicates allowed) where evaluate() is discontinuous in t: arc
  /// starts and ends. The integrator stops exactly at each one inside the integration span and
  /// restarts there (CVodeReInit). An empty list means evaluate() is smooth in t.
  [[nodiscard]] virtual std::vector<double> breakpoints() const = 0;
};

/// Solver statistics of one integrate_reference() call, summed over all restarts.
struct Stats {
  long steps = 0;              ///< internal CVODE steps
  long rhs_evals = 0;          ///< right-hand-side evaluations (excluding Jacobian finite differences)
  long jac_evals = 0;          ///< Jacobian evaluations
  long error_test_fails = 0;   ///< local-error test failures
  long nonlinear_conv_fails = 0;
  long restarts = 0;           ///< CVodeReInit calls (after breakpoints and bridged tiny intervals)
};

/// States sampled at the requested times.
struct Trajectory {
  std::vector<double> times;          ///< the requested times (s)
  std::vector<Vec6<double>> states;   ///< [x y z vx vy vz] at each time (km, km/s)
  std::vector<double> masses;         ///< m at each time (kg)
  Stats stats{};
};

/// Integrates from (t0, x0, mass0) and writes the state at each requested time.
///
/// @param x0, mass0   initial relative state (km, km/s; finite) and mass (kg; finite, > 0) at t0
/// @param t0          initial time (s, finite)
/// @param times       `count` output times (s, finite), sorted in the direction of integration:
///                    non-decreasing and all >= t0 (forward) or non-increasing and all <= t0
///                    (backward). Repeats and times equal to t0 are allowed.
/// @param n           mean motion of the reference orbit (rad/s, finite, > 0)
/// @param forcing     thrust and mass flow, or nullptr for a coast (the mass then stays mass0)
/// @param states_out  count x 6 doubles, row-major: states_out[6*i + k] = component k at times[i]
/// @param masses_out  count doubles (m at times[i]), or nullptr if not wanted
/// @return solver statistics, or kInvalidArgument (bad input; nothing written) or
///         kIntegratorFailure (CVODE failed; outputs before the failing time are written).
///
/// The result at each requested time is the integrator's own solution there, not an interpolant:
/// CVODE is stopped exactly (CVodeSetStopTime) at every output time and breakpoint. Intervals too
/// short for CVODE (|dt| <= 8 eps max(|t|, 1)) are bridged by one explicit Euler step, whose error
/// O(dt^2) is far below any tolerance. Jacobian: the CW block is analytic (the model is linear);
/// for kNonlinear, the rotating-frame terms plus the exact gravity gradients mu/|P|^3 (3 P^ P^T - I)
/// at the chief and the deputy; the mass column (d f / d m) is a one-sided finite difference of the
/// forcing; the Jacobian only drives the Newton iteration, never the accuracy.
/// Model::kNonlinear: x0 is rho(t0) = deputy minus chief, the chief starts on the reference orbit
/// (see the file comment); the outputs are rho at each time.
[[nodiscard]] Result<Stats> integrate_reference(const Vec6<double>& x0, double mass0, double t0,
                                                const double* times, std::size_t count, double n,
                                                const Forcing* forcing, const Options& options,
                                                double* states_out, double* masses_out) noexcept;

/// Convenience overload: same rules, results returned in a Trajectory (allocation failure is
/// reported as kIntegratorFailure "integrate_reference: out of memory").
[[nodiscard]] Result<Trajectory> integrate_reference(
    const Vec6<double>& x0, double mass0, double t0, const std::vector<double>& times, double n,
    const Forcing* forcing = nullptr, const Options& options = Options{}) noexcept;

/// Deprecated name of integrate_reference (it integrates all four models, not only CW); removed
/// in 0.3.
[[deprecated("use cw::reference::integrate_reference")]] [[nodiscard]] inline Result<Stats>
integrate_cw(const Vec6<double>& x0, double mass0, double t0, const double* times, std::size_t count,
             double n, const Forcing* forcing, const Options& options, double* states_out,
             double* masses_out) noexcept {
  return integrate_reference(x0, mass0, t0, times, count, n, forcing, options, states_out,
                             masses_out);
}

/// Deprecated name of integrate_reference (Trajectory overload); removed in 0.3.
[[deprecated("use cw::reference::integrate_reference")]] [[nodiscard]] inline Result<Trajectory>
integrate_cw(const Vec6<double>& x0, double mass0, double t0, const std::vector<double>& times,
             double n, const Forcing* forcing = nullptr, const Options& options = Options{}) noexcept {
  return integrate_reference(x0, mass0, t0, times, n, forcing, options);
}

}  // namespace cw::reference
