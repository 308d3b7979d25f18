#pragma once
/// @file maneuver.hpp
/// Maneuver design for a collision-avoidance burn (issue 7, beyond the dissertation): the
/// response of the miss vector to a linear-mass burn and its derivatives, the thrust direction
/// that maximizes the miss at t_c (free, single-axis, or the dissertation's equal components),
/// the direction that maximizes the minimum distance over a window, and the minimum-propellant
/// burn-then-coast maneuver that reaches a required miss distance.
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state [r; v] of the debris
/// relative to the vehicle (deputy minus chief). Units: km, s, kg, km/s, rad/s. Times are on the
/// axis of the initial state x0 (t = 0), like the burns' `start` in cw/burn.hpp.
///
/// Burn model: one linear-mass arc (cw/linear_mass.hpp, dissertation eqs. (38), (64)): start s,
/// duration d, total mass m0 at the start, flow mdot, exhaust velocity ve = |ve| u (u a unit vector
/// fixed in RSW), thruster sgn (+1 chief, -1 deputy). Its thrust part is linear in ve, so the
/// state at t_c >= s + d is
///   x(t_c) = Phi(t_c) x0 + M(s, d, mdot) ve,   M = sgn Phi(t_c - s - d) P(d),
///   P(d) = int_0^d Phi(d - sigma) B mdot / (m0 - mdot sigma) dsigma,   B = [0; I]   (6x3),
/// P's columns being linear_mass_particular with ve = e_x, e_y, e_z. Derivatives (A the CW system
/// matrix, Phi' = A Phi):
///   dM/dd    = sgn Phi(t_c - s - d) B mdot / (m0 - mdot d)           (end of the burn moves)
///   dM/ds    = -A M                                                  (the whole burn shifts)
///   dM/dmdot = sgn Phi(t_c - s - d) Q,  Q = int_0^d Phi(d - sigma) B m0 / (m0 - mdot sigma)^2,
/// and by parts (d/dsigma of 1/(m0 - mdot sigma) is mdot / (m0 - mdot sigma)^2)
///   Q = (m0 / mdot) [B / (m0 - mdot d) - Phi(d) B / m0] + (m0 / mdot^2) A P.
/// The by-parts form cancels like 1/u for a small burnt fraction u = mdot d / m0 (its three terms
/// are O(1 / m0), their sum O(1 / m0) u^0 only after cancellation of the O(1) parts), so below
/// u = kSmallBurn Q is integrated instead by Gauss-Legendre quadrature of its smooth integrand.
///
/// Miss at t_c for a direction u: |c + G u|, c = r(t_c) of the coast (0 on an exact collision
/// trajectory), G = |ve| M_r (M_r the position rows of M). Its gradient with respect to a burn
/// parameter p (envelope theorem: the optimal u need not be differentiated) is
///   d miss / dp = |ve| e^T (dM_r/dp) u,   e = (c + G u) / |c + G u|.
///
/// Everything is computed in double for both float and double Scalar (float results are the
/// double results rounded), like cw/linear_mass.hpp; noexcept, no heap, cw::Result for bad input.

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "cw/burn.hpp"
#include "cw/collision.hpp"
#include "cw/constants.hpp"
#include "cw/frames.hpp"
#include "cw/linear_mass.hpp"
#include "cw/orbit.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

template <typename Scalar>
using Mat63 = Eigen::Matrix<Scalar, 6, 3>;

/// Response of the state at t_c to the exhaust-velocity vector, and its derivatives.
template <typename Scalar>
struct BurnResponse {
  Mat63<Scalar> m;          ///< M: x(t_c) = Phi(t_c) x0 + M ve (km per km/s; s in the v rows)
  Mat63<Scalar> d_start;    ///< dM/ds (per s)
  Mat63<Scalar> d_duration; ///< dM/dd (per s)
  Mat63<Scalar> d_mdot;     ///< dM/dmdot (per kg/s)
};

/// How the thrust direction is chosen.
enum class DirectionMode {
  kFree = 0,        ///< any unit vector (the optimum of |c + G u| over the sphere)
  kRadial = 1,      ///< +-x only (best sign)
  kAlongTrack = 2,  ///< +-y only (best sign)
  kNormal = 3,      ///< +-z only (best sign)
  kBestAxis = 4,    ///< the best of the six +-axis directions
  kFixed = 5,       ///< a given unit vector (e.g. the dissertation's equal components)
};

/// What "miss" means in the design.
enum class MissMetric {
  kAtTc = 0,            ///< |r(t_c)|: the dissertation's r(t_c)
  kEncounterPlane = 1,  ///< |P r(t_c)|, P the projector orthogonal to the coast relative velocity
                        ///< at t_c: the closest approach of a rectilinear encounter (b-plane)
};

/// A direction and the miss it gives.
template <typename Scalar>
struct DirectionChoice {
  Vec3<Scalar> u = Vec3<Scalar>::Zero();  ///< unit exhaust direction (RSW)
  Scalar miss = Scalar(0);                ///< |c + G u| (km)
};

/// The encounter: relative state at t = 0 and the predicted collision (or evaluation) time.
template <typename Scalar>
struct Encounter {
  Vec6<Scalar> x0 = Vec6<Scalar>::Zero();  ///< debris relative to the vehicle at t = 0 (km, km/s)
  Scalar n = Scalar(0);                    ///< mean motion (rad/s)
  Scalar tc = Scalar(0);                   ///< time at which the miss is measured (s, > 0)
};

/// The maneuvering vehicle: a linear-mass engine with a range of mass flows.
template <typename Scalar>
struct ManeuverVehicle {
  Scalar m0 = Scalar(0);        ///< total mass before the burn (kg)
  Scalar dry_mass = Scalar(0);  ///< mass with no propellant left (kg, 0 < dry_mass < m0)
  Scalar mdot_min = Scalar(0);  ///< smallest mass flow (kg/s, > 0)
  Scalar mdot_max = Scalar(0);  ///< largest mass flow (kg/s, >= mdot_min)
  Scalar ve = Scalar(0);        ///< exhaust speed |ve| (km/s, > 0)
  Thruster thruster = Thruster::kChief;
};

/// Options of the minimum-propellant search.
template <typename Scalar>
struct DesignOptions {
  DirectionMode mode = DirectionMode::kFree;
  Vec3<Scalar> fixed = Vec3<Scalar>::Zero();  ///< direction for kFixed (normalized here)
  MissMetric metric = MissMetric::kAtTc;      ///< the miss that must reach the requirement
  Scalar start_min = Scalar(0);               ///< earliest burn start (s, >= 0)
  Scalar end_max = detail::kNaN<Scalar>;      ///< latest burn end (s); NaN = tc
  int start_samples = 48;                     ///< grid over the start before the refinement
  int mdot_samples = 7;                       ///< grid over mdot (when mdot_min < mdot_max)
  int duration_samples = 24;                  ///< scan for the first crossing in the duration
};

/// A designed burn (burn, then coast to t_c).
template <typename Scalar>
struct BurnDesign {
  Scalar start = Scalar(0);       ///< s
  Scalar duration = Scalar(0);    ///< s (0: no burn needed)
  Scalar mdot = Scalar(0);        ///< kg/s
  Scalar propellant = Scalar(0);  ///< mdot duration (kg)
  Vec3<Scalar> u = Vec3<Scalar>::Zero();  ///< unit exhaust direction (RSW)
  Scalar miss = Scalar(0);        ///< the metric's miss achieved (km)
  Scalar miss_tc = Scalar(0);     ///< |r(t_c)| achieved (km; = miss for MissMetric::kAtTc)
  Scalar coast_miss = Scalar(0);  ///< the metric's miss without a burn (km)
  Scalar dmiss_dstart = Scalar(0);     ///< km/s
  Scalar dmiss_dduration = Scalar(0);  ///< km/s
  Scalar dmiss_dmdot = Scalar(0);      ///< km per kg/s
  bool depletes = false;          ///< the burn ends at the dry mass
};

/// The direction that maximizes the minimum distance over a window after the burn.
template <typename Scalar>
struct MaxMinDirection {
  Vec3<Scalar> u = Vec3<Scalar>::Zero();  ///< unit exhaust direction (RSW)
  Scalar distance = Scalar(0);  ///< min over the window of |r(t)| with u (km)
  Scalar t = Scalar(0);         ///< where that minimum is reached (s)
};

/// The dissertation's direction: equal components ve/sqrt(3) on the CW1960 axes (sec. 6.3),
/// in RSW (1, -1, 1) / sqrt(3).
template <typename Scalar>
Vec3<Scalar> equal_components_direction() noexcept {
  const Vec3<Scalar> d = Vec3<Scalar>::Constant(Scalar(1) / std::sqrt(Scalar(3)));
  return convert_vector<Scalar>(d, Frame::kCw1960, Frame::kRsw);
}

namespace detail {

using Mat63d = Mat63<double>;

/// Burnt fraction below which Q (dM/dmdot) is integrated by quadrature (file comment): at u the
/// by-parts form loses ~log10(1/u) digits; measured (tests/cw/test_maneuver.cpp) 2e-13 relative
/// at u = 1e-2 against a long-double quadrature.
inline constexpr double kSmallBurn = 1e-2;

/// Columns of P(d): the thrust part with ve = e_x, e_y, e_z. The z column's entries are those of
/// the x column's S / n and C kernels (linear_mass.hpp), so two evaluations suffice.
inline Mat63d particular_matrix(double n, double d, double m0, double mdot) noexcept {
  Mat63d p = Mat63d::Zero();
  if (!(d > 0.0)) return p;
  const Vec6<double> cx = linear_mass_particular<double>(n, d, m0, mdot, Vec3<double>(1.0, 0.0, 0.0));
  const Vec6<double> cy = linear_mass_particular<double>(n, d, m0, mdot, Vec3<double>(0.0, 1.0, 0.0));
  p.col(0) = cx;
  p.col(1) = cy;
  p(2, 2) = cx(0);
  p(5, 2) = cx(3);
  return p;
}

/// A M for the CW system matrix A (RSW): r' = v, v' = [3n^2 x + 2n vy, -2n vx, -n^2 z].
inline Mat63d apply_system(double n, const Mat63d& m) noexcept {
  Mat63d out;
  out.topRows<3>() = m.bottomRows<3>();
  out.row(3) = 3.0 * n * n * m.row(0) + 2.0 * n * m.row(4);
  out.row(4) = -2.0 * n * m.row(3);
  out.row(5) = -n * n * m.row(2);
  return out;
}

/// Phi(t) B: the velocity columns of the STM.
inline Mat63d stm_velocity_columns(double n, double t) noexcept {
  const StmBlocks<double> b = stm_blocks(n, t);
  Mat63d out;
  out << b.rv, b.vv;
  return out;
}

/// Q = int_0^d Phi(d - sigma) B m0 / (m0 - mdot sigma)^2 dsigma by composite 8-point
/// Gauss-Legendre, panels of at most 0.5 rad of phase (the integrand is smooth for a small burnt
/// fraction: the kernel varies by less than 2 %).
inline Mat63d q_quadrature(double n, double d, double m0, double mdot) noexcept {
  static constexpr double kX[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                   0.9602898564975363};
  static constexpr double kW[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                   0.1012285362903763};
  const int panels = static_cast<int>(std::ceil(n * d / 0.5)) > 0
                         ? static_cast<int>(std::ceil(n * d / 0.5)) : 1;
  const double h = d / static_cast<double>(panels);
  Mat63d q = Mat63d::Zero();
  for (int k = 0; k < panels; ++k) {
    const double mid = (static_cast<double>(k) + 0.5) * h;
    for (int j = 0; j < 4; ++j) {
      for (int side = -1; side <= 1; side += 2) {
        const double sigma = mid + static_cast<double>(side) * 0.5 * h * kX[j];
        const double mass = std::fma(-mdot, sigma, m0);
        q += (0.5 * h * kW[j] * m0 / (mass * mass)) * stm_velocity_columns(n, d - sigma);
      }
    }
  }
  return q;
}

/// dP/dmdot (see the file comment).
inline Mat63d particular_d_mdot(double n, double d, double m0, double mdot,
                                const Mat63d& p) noexcept {
  if (!(d > 0.0)) return Mat63d::Zero();
  if (mdot * d / m0 < kSmallBurn) return q_quadrature(n, d, m0, mdot);
  const double rem = std::fma(-mdot, d, m0);
  Mat63d b = Mat63d::Zero();
  b.bottomRows<3>().setIdentity();
  const Mat63d phib = stm_velocity_columns(n, d);
  return (m0 / mdot) * (b / rem - phib / m0) + (m0 / (mdot * mdot)) * apply_system(n, p);
}

/// Phi(t) M for a 6x3 M.
inline Mat63d stm_times(double n, double t, const Mat63d& m) noexcept {
  const StmBlocks<double> b = stm_blocks(n, t);
  Mat63d out;
  out.topRows<3>() = b.rr * m.topRows<3>() + b.rv * m.bottomRows<3>();
  out.bottomRows<3>() = b.vr * m.topRows<3>() + b.vv * m.bottomRows<3>();
  return out;
}

inline BurnResponse<double> response(double n, double tc, double s, double d, double m0,
                                     double mdot, double sgn, bool derivatives) noexcept {
  BurnResponse<double> r;
  const double coast = (tc - s) - d;
  const Mat63d p = particular_matrix(n, d, m0, mdot);
  r.m = sgn * stm_times(n, coast, p);
  if (!derivatives) return r;
  const double rem = std::fma(-mdot, d, m0);
  r.d_duration = (sgn * mdot / rem) * stm_velocity_columns(n, coast);
  r.d_start = -apply_system(n, r.m);
  r.d_mdot = sgn * stm_times(n, coast, particular_d_mdot(n, d, m0, mdot, p));
  return r;
}

/// Deterministic sign for a direction defined up to sign: its largest component positive.
inline Vec3<double> canonical_sign(const Vec3<double>& u) noexcept {
  Eigen::Index k = 0;
  u.cwiseAbs().maxCoeff(&k);
  return u(k) < 0.0 ? Vec3<double>(-u) : u;
}

/// max |c + G u| over |u| = 1 (file comment). The stationarity condition of the Lagrangian is
/// (lambda I - H) u = g with H = G^T G, g = G^T c, and the global maximum is the solution with
/// lambda >= mu_max, the largest eigenvalue of H (the maximization counterpart of the
/// trust-region subproblem, More and Sorensen 1983). With H = V diag(mu) V^T and beta = V^T g,
/// u = V w, w_i = beta_i / (lambda - mu_i), and lambda solves the secular equation
/// sum beta_i^2 / (lambda - mu_i)^2 = 1 on (mu_max, inf), where the left side decreases
/// monotonically from +inf; the root lies in (mu_max, mu_max + |beta|]. In the "hard case"
/// (beta_max = 0, e.g. c = 0 on an exact collision trajectory) lambda = mu_max and the remaining
/// length of u goes along the top eigenvector.
inline DirectionChoice<double> free_direction(const Vec3<double>& c, const Mat3<double>& g) noexcept {
  const Mat3<double> h = g.transpose() * g;
  Eigen::SelfAdjointEigenSolver<Mat3<double>> es(h);
  const Vec3<double> mu = es.eigenvalues();  // ascending
  const Mat3<double> v = es.eigenvectors();
  const Vec3<double> beta = v.transpose() * (g.transpose() * c);
  const double bn = beta.norm();
  const double scale = mu(2) > 0.0 ? mu(2) : 1.0;
  const double eps = std::numeric_limits<double>::epsilon();
  Vec3<double> w;
  auto phi = [&](double lam) {
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) sum += (beta(i) / (lam - mu(i))) * (beta(i) / (lam - mu(i)));
    return sum;
  };
  // The top eigenspace (eigenvalues within rounding of mu_max): the hard case is decided on the
  // part of beta there, and inside it u has no preferred axis.
  const double cluster = 64.0 * eps * scale;
  double beta_top2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (mu(2) - mu(i) <= cluster) beta_top2 += beta(i) * beta(i);
  }
  const double beta_top = std::sqrt(beta_top2);
  // c negligible against G (|beta| within rounding of the eigenvalues, e.g. the coast miss of a
  // collision trajectory, 0 up to rounding): the secular root mu_max + O(|beta|) is not
  // resolvable from mu_max (lambda - mu_max would round to 0), and the answer is the hard case's.
  const bool c_negligible = bn <= cluster;
  if (c_negligible || beta_top <= 64.0 * eps * bn) {
    double rest = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double gap = mu(2) - mu(i);
      w(i) = gap > cluster ? beta(i) / gap : 0.0;
      rest += w(i) * w(i);
    }
    if (rest <= 1.0) {
      w(2) = std::sqrt(1.0 - rest);
      Vec3<double> u = v * w;
      u.normalize();
      if (c_negligible) u = canonical_sign(u);  // no preferred sign: make it deterministic
      return {u, (c + g * u).norm()};
    }
  }
  double lo = mu(2);  // phi -> inf there (beta_top > 0)
  double hi = mu(2) + bn;
  if (!(hi > lo)) hi = lo;
  double lam = hi;
  // Newton on psi(lambda) = 1 / sqrt(phi(lambda)) - 1 (increasing, nearly linear in lambda),
  // safeguarded by bisection of the bracket.
  for (int it = 0; it < 200; ++it) {
    const double f = phi(lam);
    const double psi = 1.0 / std::sqrt(f) - 1.0;
    if (psi < 0.0) lo = lam; else hi = lam;
    double dphi = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double q = lam - mu(i);
      dphi += -2.0 * beta(i) * beta(i) / (q * q * q);
    }
    const double dpsi = -0.5 * dphi / (f * std::sqrt(f));
    double next = dpsi != 0.0 ? lam - psi / dpsi : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - lam) <= 4.0 * eps * std::abs(lam) || hi - lo <= 4.0 * eps * std::abs(lam)) {
      lam = next;
      break;
    }
    lam = next;
  }
  for (int i = 0; i < 3; ++i) w(i) = beta(i) / (lam - mu(i));
  Vec3<double> u = v * w;
  u.normalize();
  return {u, (c + g * u).norm()};
}

inline DirectionChoice<double> axis_direction(const Vec3<double>& c, const Mat3<double>& g,
                                              int first, int last) noexcept {
  DirectionChoice<double> best{Vec3<double>::Unit(first), -1.0};
  for (int k = first; k <= last; ++k) {
    for (int sgn = 1; sgn >= -1; sgn -= 2) {
      const Vec3<double> u = static_cast<double>(sgn) * Vec3<double>::Unit(k);
      const double m = (c + g * u).norm();
      if (m > best.miss) best = {u, m};
    }
  }
  return best;
}

inline DirectionChoice<double> choose_direction(DirectionMode mode, const Vec3<double>& fixed,
                                                const Vec3<double>& c,
                                                const Mat3<double>& g) noexcept {
  switch (mode) {
    case DirectionMode::kFree: return free_direction(c, g);
    case DirectionMode::kRadial: return axis_direction(c, g, 0, 0);
    case DirectionMode::kAlongTrack: return axis_direction(c, g, 1, 1);
    case DirectionMode::kNormal: return axis_direction(c, g, 2, 2);
    case DirectionMode::kBestAxis: return axis_direction(c, g, 0, 2);
    case DirectionMode::kFixed: break;
  }
  return {fixed, (c + g * fixed).norm()};
}

inline Error check_mode(DirectionMode mode, const Vec3<double>& fixed) noexcept {
  const int k = static_cast<int>(mode);
  if (k < 0 || k > 5) return {Status::kInvalidArgument, "mode: unknown direction mode"};
  if (mode == DirectionMode::kFixed && !(fixed.allFinite() && fixed.norm() > 0.0)) {
    return {Status::kInvalidArgument, "fixed: the fixed direction must be finite and non-zero"};
  }
  return {};
}

/// The problem in double, validated.
struct Problem {
  Vec6<double> x0;
  double n, tc, m0, dry, mdot_lo, mdot_hi, ve, sgn;
  DirectionMode mode;
  Vec3<double> fixed;
  double start_min, end_max;
  Mat3<double> proj;  ///< identity (miss at tc) or the encounter-plane projector
  Vec3<double> c;     ///< projected coast position at tc
};

/// Miss at tc for (s, d, mdot), the chosen direction, and (optionally) its gradient.
struct MissEval {
  double miss;
  Vec3<double> u;
  double d_start, d_duration, d_mdot;
};

inline MissEval miss_eval(const Problem& pb, double s, double d, double mdot, bool grad) noexcept {
  const BurnResponse<double> r = response(pb.n, pb.tc, s, d, pb.m0, mdot, pb.sgn, grad);
  const Mat3<double> g = pb.ve * (pb.proj * r.m.topRows<3>());
  const DirectionChoice<double> ch = choose_direction(pb.mode, pb.fixed, pb.c, g);
  MissEval e{ch.miss, ch.u, 0.0, 0.0, 0.0};
  if (!grad) return e;
  const Vec3<double> rv = pb.c + g * ch.u;
  const double nr = rv.norm();
  if (!(nr > 0.0)) return e;
  const Vec3<double> dir = rv / nr;
  const Vec3<double> pdir = pb.proj.transpose() * dir;
  e.d_start = pb.ve * pdir.dot(r.d_start.topRows<3>() * ch.u);
  e.d_duration = pb.ve * pdir.dot(r.d_duration.topRows<3>() * ch.u);
  e.d_mdot = pb.ve * pdir.dot(r.d_mdot.topRows<3>() * ch.u);
  return e;
}

/// Longest burn from s at flow mdot: the latest end and the propellant both bound it.
inline double max_duration(const Problem& pb, double s, double mdot) noexcept {
  const double by_time = pb.end_max - s;
  const double by_mass = (pb.m0 - pb.dry) / mdot;
  return by_time < by_mass ? by_time : by_mass;
}

/// Smallest duration d in (0, dmax] with miss(d) >= required: a scan for the first crossing, then
/// safeguarded Newton with the analytic d miss / dd. Returns +inf when there is none.
inline double first_crossing(const Problem& pb, double s, double mdot, double required,
                             int samples) noexcept {
  const double inf = std::numeric_limits<double>::infinity();
  const double dmax = max_duration(pb, s, mdot);
  if (!(dmax > 0.0)) return inf;
  double lo = 0.0, hi = -1.0;
  for (int k = 1; k <= samples; ++k) {
    const double d = k == samples ? dmax : dmax * static_cast<double>(k) / samples;
    if (miss_eval(pb, s, d, mdot, false).miss >= required) {
      hi = d;
      break;
    }
    lo = d;
  }
  if (hi < 0.0) return inf;
  // Newton from the feasible end; on the convex side every iterate stays on one side of the
  // root, so the converged iterate (not the bracket end) is the answer.
  double d = hi;
  const double tol = 1e-15 * dmax;
  for (int it = 0; it < 100; ++it) {
    const MissEval e = miss_eval(pb, s, d, mdot, true);
    const double f = e.miss - required;
    if (f == 0.0) break;
    if (f > 0.0) hi = d; else lo = d;
    double next = e.d_duration > 0.0 ? d - f / e.d_duration : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool done = std::abs(next - d) <= tol || hi - lo <= tol;
    d = next;
    if (done) break;
  }
  return d;
}

/// Golden-section minimization of f over [a, b] (f may be +inf where infeasible).
template <typename F>
double golden_min(F&& f, double a, double b, double fa_best_x, double tol) noexcept {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - r * (b - a), x2 = a + r * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 200 && b - a > tol; ++it) {
    if (f1 <= f2) {
      b = x2; x2 = x1; f2 = f1; x1 = b - r * (b - a); f1 = f(x1);
    } else {
      a = x1; x1 = x2; f1 = f2; x2 = a + r * (b - a); f2 = f(x2);
    }
  }
  const double xm = f1 <= f2 ? x1 : x2;
  return f(xm) <= f(fa_best_x) ? xm : fa_best_x;
}

/// Best start for a fixed mdot: grid, then golden section around the best grid point.
/// Returns (start, propellant) with propellant +inf when infeasible at every start.
inline Vec2<double> best_start(const Problem& pb, double mdot, double required,
                               const DesignOptions<double>& opt) noexcept {
  const double inf = std::numeric_limits<double>::infinity();
  const double a = pb.start_min;
  const double b = pb.end_max;
  auto prop = [&](double s) { return mdot * first_crossing(pb, s, mdot, required, opt.duration_samples); };
  const int k = opt.start_samples;
  int best = -1;
  double fbest = inf;
  for (int i = 0; i < k; ++i) {
    const double s = a + (b - a) * static_cast<double>(i) / static_cast<double>(k);
    const double f = prop(s);
    if (f < fbest) {
      fbest = f;
      best = i;
    }
  }
  if (best < 0) return {a, inf};
  const double h = (b - a) / static_cast<double>(k);
  const double s0 = a + h * static_cast<double>(best);
  const double lo = best > 0 ? s0 - h : a;
  const double hi = s0 + h < b ? s0 + h : b;
  const double s = golden_min(prop, lo, hi, s0, 1e-10 * (b - a > 1.0 ? b - a : 1.0));
  return {s, prop(s)};
}

}  // namespace detail

/// Response M of x(t_c) to ve and its derivatives (file comment) for a linear-mass arc starting at
/// `start` with `duration`, mass m0 at its start and flow mdot, thrust by `who`.
/// Preconditions (unchecked; see design_min_propellant for a checked entry point): n > 0,
/// start >= 0, duration >= 0, start + duration <= tc, m0 > 0, mdot > 0, m0 - mdot duration > 0.
template <typename Scalar>
BurnResponse<Scalar> burn_response(Scalar n, Scalar tc, Scalar start, Scalar duration, Scalar m0,
                                   Scalar mdot, Thruster who) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::burn_response: Scalar must be float or double");
  const BurnResponse<double> r = detail::response(
      double(n), double(tc), double(start), double(duration), double(m0), double(mdot),
      thrust_sign<double>(who), true);
  return {r.m.cast<Scalar>(), r.d_start.cast<Scalar>(), r.d_duration.cast<Scalar>(),
          r.d_mdot.cast<Scalar>()};
}

/// The direction u (unit, RSW) that maximizes |c + G u| under `mode` (file comment): c the coast
/// position at t_c (km), G = |ve| M_r (km per unit direction). `fixed` is used for kFixed only
/// (normalized here). For a single axis the better sign is taken.
template <typename Scalar>
Result<DirectionChoice<Scalar>> best_direction(const Vec3<Scalar>& c, const Mat3<Scalar>& g,
                                               DirectionMode mode,
                                               const Vec3<Scalar>& fixed = Vec3<Scalar>::Zero()) noexcept {
  using R = Result<DirectionChoice<Scalar>>;
  const Vec3<double> fd = fixed.template cast<double>();
  if (const Error e = detail::check_mode(mode, fd); !e.ok()) return R::failure(e.status, e.message);
  if (!c.allFinite()) return R::failure(Status::kInvalidArgument, "c: coast miss vector must be finite");
  if (!g.allFinite()) return R::failure(Status::kInvalidArgument, "G: response matrix must be finite");
  const Vec3<double> unit = mode == DirectionMode::kFixed ? Vec3<double>(fd.normalized()) : fd;
  const DirectionChoice<double> d = detail::choose_direction(
      mode, unit, c.template cast<double>(), g.template cast<double>());
  return R::success({d.u.cast<Scalar>(), Scalar(d.miss)});
}

namespace detail {

inline Error check_encounter(const Encounter<double>& enc) noexcept {
  if (const Error e = check_mean_motion(enc.n); !e.ok()) return e;
  if (!enc.x0.allFinite()) return {Status::kInvalidArgument, "x0: initial state must be finite"};
  if (!(std::isfinite(enc.tc) && enc.tc > 0.0)) {
    return {Status::kInvalidArgument, "tc: miss time must be finite and > 0 (s)"};
  }
  if (!(enc.n * enc.tc <= kMaxArcPhase)) {
    return {Status::kInvalidArgument, "tc: n tc must be <= 1e5 rad"};
  }
  return {};
}

inline Error check_vehicle(const ManeuverVehicle<double>& v) noexcept {
  constexpr Status kBad = Status::kInvalidArgument;
  if (!(std::isfinite(v.m0) && v.m0 > 0.0)) return {kBad, "m0: vehicle mass must be finite and > 0 (kg)"};
  if (!(std::isfinite(v.dry_mass) && v.dry_mass > 0.0 && v.dry_mass < v.m0)) {
    return {kBad, "dry_mass: must be finite with 0 < dry_mass < m0 (kg): the propellant budget"};
  }
  if (!(std::isfinite(v.mdot_min) && v.mdot_min > 0.0)) {
    return {kBad, "mdot_min: smallest mass flow must be finite and > 0 (kg/s)"};
  }
  if (!(std::isfinite(v.mdot_max) && v.mdot_max >= v.mdot_min)) {
    return {kBad, "mdot_max: largest mass flow must be finite and >= mdot_min (kg/s)"};
  }
  if (!(std::isfinite(v.ve) && v.ve > 0.0)) return {kBad, "ve: exhaust speed must be finite and > 0 (km/s)"};
  if (!valid_thruster(v.thruster)) return {kBad, "on: who thrusts must be chief or deputy"};
  return {};
}

inline Encounter<double> to_double(const Encounter<float>& e) noexcept {
  return {e.x0.cast<double>(), double(e.n), double(e.tc)};
}
inline const Encounter<double>& to_double(const Encounter<double>& e) noexcept { return e; }
inline ManeuverVehicle<double> to_double(const ManeuverVehicle<float>& v) noexcept {
  return {double(v.m0), double(v.dry_mass), double(v.mdot_min), double(v.mdot_max), double(v.ve),
          v.thruster};
}
inline const ManeuverVehicle<double>& to_double(const ManeuverVehicle<double>& v) noexcept { return v; }
inline DesignOptions<double> to_double(const DesignOptions<float>& o) noexcept {
  DesignOptions<double> d;
  d.mode = o.mode;
  d.fixed = o.fixed.cast<double>();
  d.metric = o.metric;
  d.start_min = double(o.start_min);
  d.end_max = double(o.end_max);
  d.start_samples = o.start_samples;
  d.mdot_samples = o.mdot_samples;
  d.duration_samples = o.duration_samples;
  return d;
}
inline const DesignOptions<double>& to_double(const DesignOptions<double>& o) noexcept { return o; }

inline Result<Problem> make_problem(const Encounter<double>& enc, const ManeuverVehicle<double>& v,
                                    const DesignOptions<double>& opt) noexcept {
  using R = Result<Problem>;
  if (const Error e = check_encounter(enc); !e.ok()) return R::failure(e.status, e.message);
  if (const Error e = check_vehicle(v); !e.ok()) return R::failure(e.status, e.message);
  if (const Error e = check_mode(opt.mode, opt.fixed); !e.ok()) return R::failure(e.status, e.message);
  const double end_max = std::isnan(opt.end_max) ? enc.tc : opt.end_max;
  if (!(std::isfinite(opt.start_min) && opt.start_min >= 0.0)) {
    return R::failure(Status::kInvalidArgument, "start_min: earliest start must be finite and >= 0 (s)");
  }
  if (!(end_max > opt.start_min && end_max <= enc.tc)) {
    return R::failure(Status::kInvalidArgument,
                      "end_max: latest burn end must satisfy start_min < end_max <= tc (s)");
  }
  if (opt.start_samples < 2 || opt.mdot_samples < 2 || opt.duration_samples < 2) {
    return R::failure(Status::kInvalidArgument,
                      "samples: start_samples, mdot_samples and duration_samples must be >= 2");
  }
  Problem p;
  p.x0 = enc.x0;
  p.n = enc.n;
  p.tc = enc.tc;
  p.m0 = v.m0;
  p.dry = v.dry_mass;
  p.mdot_lo = v.mdot_min;
  p.mdot_hi = v.mdot_max;
  p.ve = v.ve;
  p.sgn = thrust_sign<double>(v.thruster);
  p.mode = opt.mode;
  p.fixed = opt.mode == DirectionMode::kFixed ? Vec3<double>(opt.fixed.normalized()) : opt.fixed;
  p.start_min = opt.start_min;
  p.end_max = end_max;
  const Vec6<double> xc = propagate(enc.x0, enc.n, enc.tc);
  p.proj.setIdentity();
  if (opt.metric == MissMetric::kEncounterPlane) {
    const double vn = xc.tail<3>().norm();
    if (!(vn > 0.0)) {
      return R::failure(Status::kInvalidArgument,
                        "metric: the encounter plane needs a non-zero relative velocity at tc");
    }
    const Vec3<double> vh = xc.tail<3>() / vn;
    p.proj -= vh * vh.transpose();
  } else if (opt.metric != MissMetric::kAtTc) {
    return R::failure(Status::kInvalidArgument, "metric: unknown miss metric");
  }
  p.c = p.proj * xc.head<3>();
  return R::success(p);
}

inline BurnDesign<double> finish_design(const Problem& pb, double s, double d, double mdot) noexcept {
  BurnDesign<double> out;
  out.start = s;
  out.duration = d;
  out.mdot = mdot;
  out.propellant = mdot * d;
  out.coast_miss = pb.c.norm();
  const MissEval e = miss_eval(pb, s, d, mdot, d > 0.0);
  out.u = e.u;
  out.miss = d > 0.0 ? e.miss : out.coast_miss;
  {
    const BurnResponse<double> r = response(pb.n, pb.tc, s, d, pb.m0, mdot, pb.sgn, false);
    out.miss_tc = (propagate(pb.x0, pb.n, pb.tc).head<3>() + pb.ve * (r.m.topRows<3>() * e.u)).norm();
  }
  out.dmiss_dstart = e.d_start;
  out.dmiss_dduration = e.d_duration;
  out.dmiss_dmdot = e.d_mdot;
  out.depletes = d >= (pb.m0 - pb.dry) / mdot * (1.0 - 1e-12);
  return out;
}

template <typename Scalar>
BurnDesign<Scalar> cast_design(const BurnDesign<double>& d) noexcept {
  BurnDesign<Scalar> o;
  o.start = Scalar(d.start);
  o.duration = Scalar(d.duration);
  o.mdot = Scalar(d.mdot);
  o.propellant = Scalar(d.propellant);
  o.u = d.u.cast<Scalar>();
  o.miss = Scalar(d.miss);
  o.miss_tc = Scalar(d.miss_tc);
  o.coast_miss = Scalar(d.coast_miss);
  o.dmiss_dstart = Scalar(d.dmiss_dstart);
  o.dmiss_dduration = Scalar(d.dmiss_dduration);
  o.dmiss_dmdot = Scalar(d.dmiss_dmdot);
  o.depletes = d.depletes;
  return o;
}

}  // namespace detail

/// Miss at t_c of a given burn (start, duration, mdot) with the direction chosen by opt.mode, and
/// the gradient of the miss with respect to the burn parameters (envelope theorem). Checks the
/// inputs; the burn must fit: start >= 0, start + duration <= tc, mdot duration <= m0 - dry_mass
/// (mdot need not lie in the vehicle's range here: the dissertation's flows may not).
template <typename Scalar>
Result<BurnDesign<Scalar>> evaluate_burn(const Encounter<Scalar>& enc,
                                         const ManeuverVehicle<Scalar>& vehicle, Scalar start,
                                         Scalar duration, Scalar mdot,
                                         const DesignOptions<Scalar>& opt = {}) noexcept {
  using R = Result<BurnDesign<Scalar>>;
  const Result<detail::Problem> pb =
      detail::make_problem(detail::to_double(enc), detail::to_double(vehicle), detail::to_double(opt));
  if (!pb) return R::failure(pb.status, pb.message);
  const double s = double(start), d = double(duration), q = double(mdot);
  if (!(std::isfinite(s) && s >= 0.0)) return R::failure(Status::kInvalidArgument, "start: must be finite and >= 0 (s)");
  if (!(std::isfinite(q) && q > 0.0)) return R::failure(Status::kInvalidArgument, "mdot: mass flow must be finite and > 0 (kg/s)");
  if (!(std::isfinite(d) && d >= 0.0 && s + d <= pb.value.tc)) {
    return R::failure(Status::kInvalidArgument, "duration: must be >= 0 with start + duration <= tc (s)");
  }
  if (!(q * d <= (pb.value.m0 - pb.value.dry) * (1.0 + 1e-12))) {
    return R::failure(Status::kInvalidArgument,
                      "duration: mdot duration exceeds the propellant m0 - dry_mass (kg)");
  }
  return R::success(detail::cast_design<Scalar>(detail::finish_design(pb.value, s, d, q)));
}

/// Minimum-propellant burn (burn, then coast) that makes the miss >= required (km; include the
/// hard-body radii): |r(t_c)|, or with MissMetric::kEncounterPlane its part orthogonal to the
/// coast relative velocity at t_c (the closest approach of a rectilinear encounter: a burn that
/// only shifts the debris along its track moves r(t_c) but not the closest approach). Variables: start s in [start_min, end_max), duration d > 0 with s + d <=
/// end_max (default t_c) and mdot d <= m0 - dry_mass, mdot in [mdot_min, mdot_max], direction by
/// opt.mode. Method (docs/maneuver-design.md): for fixed (s, mdot) the smallest duration reaching
/// the required miss is the first crossing of miss(d) = required (scan, then safeguarded Newton
/// with the analytic d miss / dd); the propellant mdot d*(s) is minimized over s by a grid and a
/// golden-section refinement, and over mdot likewise (ends included). Returns kUnreachable when
/// no admissible burn reaches the required miss; a zero burn when the coast miss already does.
template <typename Scalar>
Result<BurnDesign<Scalar>> design_min_propellant(const Encounter<Scalar>& enc,
                                                 const ManeuverVehicle<Scalar>& vehicle,
                                                 Scalar required,
                                                 const DesignOptions<Scalar>& opt = {}) noexcept {
  using R = Result<BurnDesign<Scalar>>;
  const DesignOptions<double> o = detail::to_double(opt);
  const Result<detail::Problem> pr =
      detail::make_problem(detail::to_double(enc), detail::to_double(vehicle), o);
  if (!pr) return R::failure(pr.status, pr.message);
  const detail::Problem& pb = pr.value;
  const double req = double(required);
  if (!(std::isfinite(req) && req >= 0.0)) {
    return R::failure(Status::kInvalidArgument, "required: required miss must be finite and >= 0 (km)");
  }
  if (pb.c.norm() >= req) {
    return R::success(detail::cast_design<Scalar>(detail::finish_design(pb, pb.start_min, 0.0, pb.mdot_hi)));
  }
  const double inf = std::numeric_limits<double>::infinity();
  double best_mdot = pb.mdot_hi, best_s = pb.start_min, best_p = inf;
  auto over_start = [&](double q) {
    const Vec2<double> r = detail::best_start(pb, q, req, o);
    if (r(1) < best_p) {
      best_p = r(1);
      best_s = r(0);
      best_mdot = q;
    }
    return r(1);
  };
  if (!(pb.mdot_hi > pb.mdot_lo)) {
    over_start(pb.mdot_lo);
  } else {
    const int k = o.mdot_samples;
    const double ratio = pb.mdot_hi / pb.mdot_lo;
    int best = 0;
    double fbest = inf;
    auto grid = [&](int i) {
      return i == k - 1 ? pb.mdot_hi : pb.mdot_lo * std::pow(ratio, double(i) / double(k - 1));
    };
    for (int i = 0; i < k; ++i) {
      const double f = over_start(grid(i));
      if (f < fbest) {
        fbest = f;
        best = i;
      }
    }
    if (fbest < inf) {
      // refine in log mdot between the neighbours of the best grid point
      const double a = std::log(grid(best > 0 ? best - 1 : 0));
      const double b = std::log(grid(best < k - 1 ? best + 1 : k - 1));
      // exp(log(q)) can land an ulp outside [mdot_lo, mdot_hi]: keep the flow admissible.
      auto admissible = [&](double lq) {
        return std::min(pb.mdot_hi, std::max(pb.mdot_lo, std::exp(lq)));
      };
      detail::golden_min([&](double lq) { return over_start(admissible(lq)); }, a, b,
                         std::log(grid(best)), 1e-9);
    }
  }
  if (!(best_p < inf)) {
    return R::failure(Status::kUnreachable,
                      "required: the required miss is unreachable with the available propellant "
                      "and burn window (no admissible start, duration and mass flow reaches it)");
  }
  const double d = detail::first_crossing(pb, best_s, best_mdot, req, o.duration_samples);
  return R::success(detail::cast_design<Scalar>(detail::finish_design(pb, best_s, d, best_mdot)));
}

namespace detail {

/// min over the window of |r(t)| for direction u: exact minimum of the coast arc after the burn
/// (certified scan of cw/collision.hpp). xe0 = state at the burn end without thrust, pe = thrust
/// part per unit direction at the burn end (|ve| included).
inline ArcSample<double> window_min(const Vec6<double>& xe0, const Mat63d& pe, double n,
                                    double tau0, double tau1, const Vec3<double>& u) noexcept {
  const Vec6<double> xe = xe0 + pe * u;
  return range_extremum(harmonic_arc(xe, n), tau0, tau1, false);
}

inline Vec3<double> fibonacci_point(int i, int count) noexcept {
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - (2.0 * i + 1.0) / count;
  const double r = std::sqrt(1.0 - z * z);
  const double a = golden * i;
  return {r * std::cos(a), r * std::sin(a), z};
}

}  // namespace detail

/// The direction that maximizes min_{t in [t_a, t_b]} |r(t)| for a given linear-mass burn
/// (start, duration, mdot, |ve| of `vehicle`), the window lying on the coast after the burn
/// (start + duration <= t_a <= t_b). The inner minimum is the exact continuous one (certified
/// scan, cw/collision.hpp); the outer maximization over the unit sphere starts from `starts`
/// Fibonacci-sphere points and refines the best few by a pattern search on the sphere (the
/// objective is a minimum of smooth functions, so not differentiable where two local minima of
/// the range tie). `enc.tc` is not used.
template <typename Scalar>
Result<MaxMinDirection<Scalar>> max_min_direction(const Encounter<Scalar>& enc,
                                                  const ManeuverVehicle<Scalar>& vehicle,
                                                  Scalar start, Scalar duration, Scalar mdot,
                                                  Scalar t_a, Scalar t_b, int starts = 256) noexcept {
  using R = Result<MaxMinDirection<Scalar>>;
  const Encounter<double> e{enc.x0.template cast<double>(), double(enc.n), double(t_b)};
  if (const Error er = detail::check_encounter(e); !er.ok()) return R::failure(er.status, er.message);
  const ManeuverVehicle<double> v = detail::to_double(vehicle);
  if (const Error er = detail::check_vehicle(v); !er.ok()) return R::failure(er.status, er.message);
  const double s = double(start), d = double(duration), q = double(mdot);
  const double ta = double(t_a), tb = double(t_b);
  if (!(std::isfinite(s) && s >= 0.0)) return R::failure(Status::kInvalidArgument, "start: must be finite and >= 0 (s)");
  if (!(std::isfinite(q) && q > 0.0)) return R::failure(Status::kInvalidArgument, "mdot: mass flow must be finite and > 0 (kg/s)");
  if (!(std::isfinite(d) && d >= 0.0 && q * d <= (v.m0 - v.dry_mass) * (1.0 + 1e-12))) {
    return R::failure(Status::kInvalidArgument,
                      "duration: must be >= 0 with mdot duration <= m0 - dry_mass (kg)");
  }
  if (!(std::isfinite(ta) && std::isfinite(tb) && ta >= s + d && tb >= ta)) {
    return R::failure(Status::kInvalidArgument,
                      "t_a, t_b: the window must lie on the coast after the burn: "
                      "start + duration <= t_a <= t_b (s)");
  }
  if (starts < 1 || starts > 1000000) return R::failure(Status::kInvalidArgument, "starts: must be in [1, 1e6]");
  const double n = e.n;
  const double te = s + d;
  const Vec6<double> xe0 = propagate(e.x0, n, te);
  const detail::Mat63d pe = (v.ve * thrust_sign<double>(v.thruster)) * detail::particular_matrix(n, d, v.m0, q);
  const double tau0 = n * (ta - te), tau1 = n * (tb - te);
  auto f = [&](const Vec3<double>& u) { return detail::window_min(xe0, pe, n, tau0, tau1, u).f; };
  // Sphere sampling; keep the best kKeep starts.
  constexpr int kKeep = 6;
  Vec3<double> keep[kKeep];
  double fk[kKeep];
  for (int i = 0; i < kKeep; ++i) fk[i] = -1.0;
  for (int i = 0; i < starts; ++i) {
    const Vec3<double> u = detail::fibonacci_point(i, starts);
    const double fu = f(u);
    int worst = 0;
    for (int j = 1; j < kKeep; ++j) if (fk[j] < fk[worst]) worst = j;
    if (fu > fk[worst]) {
      fk[worst] = fu;
      keep[worst] = u;
    }
  }
  Vec3<double> best_u = keep[0];
  double best_f = -1.0;
  const double step0 = 2.0 * std::sqrt(4.0 * kPi / starts);
  for (int j = 0; j < kKeep; ++j) {
    if (fk[j] < 0.0) continue;
    Vec3<double> u = keep[j];
    double fu = fk[j];
    double h = step0;
    int turn = 0;
    while (h > 1e-10) {
      // tangent basis at u, rotated a little every pass so that ridges oblique to it are followed
      Vec3<double> a = u.unitOrthogonal();
      Vec3<double> b = u.cross(a);
      const double rot = 0.5 * static_cast<double>(turn++);
      const Vec3<double> a2 = std::cos(rot) * a + std::sin(rot) * b;
      b = u.cross(a2);
      a = a2;
      bool improved = false;
      for (int k = 0; k < 8; ++k) {
        const double ang = kPi * k / 4.0;
        Vec3<double> cand = u + h * (std::cos(ang) * a + std::sin(ang) * b);
        cand.normalize();
        const double fc = f(cand);
        if (fc > fu) {
          fu = fc;
          u = cand;
          improved = true;
          break;
        }
      }
      if (!improved) h *= 0.5;
    }
    if (fu > best_f) {
      best_f = fu;
      best_u = u;
    }
  }
  const detail::ArcSample<double> m = detail::window_min(xe0, pe, n, tau0, tau1, best_u);
  MaxMinDirection<Scalar> out;
  out.u = best_u.cast<Scalar>();
  const double tmin = m.tau == tau0 ? ta : (m.tau == tau1 ? tb : te + m.tau / n);
  out.t = Scalar(tmin);
  const Vec6<double> xe = xe0 + pe * best_u;
  out.distance = Scalar(propagate(xe, n, tmin - te).head<3>().norm());
  return R::success(out);
}

}  // namespace cw
