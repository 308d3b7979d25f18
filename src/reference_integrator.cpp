/// @file reference_integrator.cpp
/// CVODE reference integrator for the CW equations (see include/cw/reference_integrator.hpp).

#include "cw/reference_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>
#include <utility>

#include "cvode_support.hpp"

namespace cw::reference {
namespace {

// Shared with the encounter driver (src/cvode_support.hpp).
using support::Context;
using support::LinearSolver;
using support::Matrix;
using support::Solver;
using support::Vector;
using support::cross;
using support::cvode_message;
using support::finite_positive;
using support::gravity;
using support::gravity_difference;
using support::gravity_gradient;
using support::rsw_frame;
using support::silent_error_handler;
using support::zonal_gravity;

constexpr sunindextype kDimCw = 7;   // x y z vx vy vz m
constexpr sunindextype kDimNl = 13;  // rho (6), m, chief deviation dc (6): Model::kNonlinear
constexpr sunindextype kDimEl = 9;   // x..vz, m, chief r, r': Model::kEccentricLinear
constexpr sunindextype kDimEn = 19;  // rho_I (6), m, chief (6), reference chief (6): kEccentricNonlinear
constexpr sunindextype kDimZn = 13;  // rho_I (6), m, chief (6): Model::kZonal
constexpr sunindextype kDimMax = kDimEn;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// ---- the right-hand side ---------------------------------------------------------------------

enum class RhsFault { kNone, kForcing, kMass, kCancelled };

struct Problem {
  double n = 0.0;
  const Forcing* forcing = nullptr;
  Model model = Model::kClohessyWiltshire;
  double mu = 0.0;      // kNonlinear
  double radius = 0.0;  // kNonlinear: reference radius; kEccentric*: semi-major axis
  double ecc = 0.0;     // kEccentric*
  double nu0 = 0.0;     // kEccentric*: true anomaly at t0
  double h = 0.0;       // kEccentric*: specific angular momentum sqrt(mu a (1 - e^2)) (km^2/s)
  double jk[3] = {0.0, 0.0, 0.0};  // kZonal: J2, J3, J4
  double body_radius = 0.0;        // kZonal
  double inc = 0.0, raan = 0.0, u0 = 0.0;  // kZonal: chief orbit at t0
  double chief_speed = 0.0;                // kZonal: 0 = sqrt(mu / a)
  // The arc being integrated: forcing is evaluated only strictly inside (lo, hi).
  double lo = 0.0;
  double hi = 0.0;
  mutable RhsFault fault = RhsFault::kNone;
  Cancellation* cancel = nullptr;  // Options::cancel

  /// t moved strictly inside the current arc, so the forcing's value on a breakpoint is never used.
  [[nodiscard]] double arc_time(double t) const noexcept {
    if (t <= lo) return std::nextafter(lo, hi);
    if (t >= hi) return std::nextafter(hi, lo);
    return t;
  }

  /// accel and mdot (m' = mdot = -mass_flow). Returns 0, or 1 (recoverable) / -1 (fatal) as CVODE wants.
  int forcing_terms(double t, double m, double accel[3], double* mdot) const noexcept {
    accel[0] = accel[1] = accel[2] = 0.0;
    *mdot = 0.0;
    if (forcing == nullptr) return 0;
    if (!(m > 0.0)) {
      fault = RhsFault::kMass;
      return 1;  // let CVODE retry with a smaller step; it reports a failure if it cannot recover
    }
    double flow = 0.0;
    forcing->evaluate(arc_time(t), m, accel, &flow);
    if (!std::isfinite(accel[0]) || !std::isfinite(accel[1]) || !std::isfinite(accel[2]) ||
        !std::isfinite(flow) || flow < 0.0) {
      fault = RhsFault::kForcing;
      return -1;
    }
    *mdot = -flow;
    return 0;
  }

  /// Each object's thrust (kNonlinear). Same return convention as forcing_terms.
  int object_terms(double t, double m, double ac[3], double ad[3], double* mdot) const noexcept {
    ac[0] = ac[1] = ac[2] = 0.0;
    ad[0] = ad[1] = ad[2] = 0.0;
    *mdot = 0.0;
    if (forcing == nullptr) return 0;
    if (!(m > 0.0)) {
      fault = RhsFault::kMass;
      return 1;
    }
    double flow = 0.0;
    forcing->evaluate_objects(arc_time(t), m, ac, ad, &flow);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(ac[k]) || !std::isfinite(ad[k])) flow = -1.0;
    }
    if (!std::isfinite(flow) || flow < 0.0) {
      fault = RhsFault::kForcing;
      return -1;
    }
    *mdot = -flow;
    return 0;
  }

  [[nodiscard]] sunindextype dim() const noexcept {
    switch (model) {
      case Model::kNonlinear: return kDimNl;
      case Model::kEccentricLinear: return kDimEl;
      case Model::kEccentricNonlinear: return kDimEn;
      case Model::kZonal: return kDimZn;
      case Model::kClohessyWiltshire: break;
    }
    return kDimCw;
  }

  /// Keplerian chief at t0 in the perifocal frame: position and velocity (kEccentric*).
  void chief_at_epoch(double r[3], double v[3]) const noexcept {
    const double p = radius * (1.0 - ecc) * (1.0 + ecc);
    const double c = std::cos(nu0), sn = std::sin(nu0);
    const double rn = p / (1.0 + ecc * c);
    const double vk = std::sqrt(mu / p);
    r[0] = rn * c;
    r[1] = rn * sn;
    r[2] = 0.0;
    v[0] = -vk * sn;
    v[1] = vk * (ecc + c);
    v[2] = 0.0;
  }

  /// kZonal: the chief's circular Keplerian state at t0 (inertial, body pole along z).
  void zonal_chief_at_epoch(double r[3], double v[3]) const noexcept {
    const double cn = std::cos(raan), sn = std::sin(raan), ci = std::cos(inc), si = std::sin(inc);
    const double node[3] = {cn, sn, 0.0};
    const double north[3] = {-ci * sn, ci * cn, si};
    const double cu = std::cos(u0), su = std::sin(u0);
    const double speed = chief_speed > 0.0 ? chief_speed : std::sqrt(mu / radius);
    for (int k = 0; k < 3; ++k) {
      r[k] = radius * (cu * node[k] + su * north[k]);
      v[k] = speed * (-su * node[k] + cu * north[k]);
    }
  }

  /// Integrated state at t0 from the relative state x0 (RSW) and the mass.
  void initial_state(const Vec6<double>& x0, double mass0, double* y) const noexcept {
    for (int k = 0; k < 6; ++k) y[k] = x0[k];
    y[6] = mass0;
    for (sunindextype k = 7; k < dim(); ++k) y[k] = 0.0;  // kNonlinear: the chief starts on the reference orbit
    if (model == Model::kEccentricLinear) {
      const double p = radius * (1.0 - ecc) * (1.0 + ecc);
      y[7] = p / (1.0 + ecc * std::cos(nu0));
      y[8] = std::sqrt(mu / p) * ecc * std::sin(nu0);
    } else if (model == Model::kEccentricNonlinear || model == Model::kZonal) {
      double r[3], v[3], c[9], om[3];
      if (model == Model::kZonal) {
        zonal_chief_at_epoch(r, v);
      } else {
        chief_at_epoch(r, v);
      }
      rsw_frame(r, v, c, om);
      double rho[3];
      for (int i = 0; i < 3; ++i) {
        rho[i] = c[3 * i] * x0[0] + c[3 * i + 1] * x0[1] + c[3 * i + 2] * x0[2];
      }
      double wr[3];
      cross(om, rho, wr);
      for (int i = 0; i < 3; ++i) {
        y[i] = rho[i];
        y[3 + i] = c[3 * i] * x0[3] + c[3 * i + 1] * x0[4] + c[3 * i + 2] * x0[5] + wr[i];
        y[7 + i] = r[i];
        y[10 + i] = v[i];
        if (model == Model::kEccentricNonlinear) {
          y[13 + i] = r[i];
          y[16 + i] = v[i];
        }
      }
    }
  }

  /// Relative state [x..vz] (RSW) from the integrated state.
  void output_state(const double* y, double out[6]) const noexcept {
    if (model != Model::kEccentricNonlinear && model != Model::kZonal) {
      for (int k = 0; k < 6; ++k) out[k] = y[k];
      return;
    }
    double c[9], om[3], wr[3];
    const int frame = model == Model::kZonal ? 7 : 13;  // the chief itself, or the reference chief
    rsw_frame(y + frame, y + frame + 3, c, om);
    cross(om, y, wr);
    const double dv[3] = {y[3] - wr[0], y[4] - wr[1], y[5] - wr[2]};
    for (int j = 0; j < 3; ++j) {
      out[j] = c[j] * y[0] + c[3 + j] * y[1] + c[6 + j] * y[2];
      out[3 + j] = c[j] * dv[0] + c[3 + j] * dv[1] + c[6 + j] * dv[2];
    }
  }

  // Model::kEccentricLinear: y = [x..vz, m, r, r'].
  int rhs_eccentric_linear(double t, const double* y, double* yd) const noexcept {
    double a[3];
    double mdot = 0.0;
    const int rc = forcing_terms(t, y[6], a, &mdot);
    if (rc != 0) return rc;
    const double r = y[7], rdot = y[8];
    const double w = h / (r * r);
    const double wdot = -2.0 * w * rdot / r;
    const double mu_r3 = mu / (r * r * r);
    yd[0] = y[3];
    yd[1] = y[4];
    yd[2] = y[5];
    yd[3] = 2.0 * w * y[4] + wdot * y[1] + (w * w + 2.0 * mu_r3) * y[0] + a[0];
    yd[4] = -2.0 * w * y[3] - wdot * y[0] + (w * w - mu_r3) * y[1] + a[1];
    yd[5] = -mu_r3 * y[2] + a[2];
    yd[6] = mdot;
    yd[7] = rdot;
    yd[8] = (h * h / r - mu) / (r * r);
    return 0;
  }

  // The point-mass gravity and thrust part shared by kEccentricNonlinear and kZonal: yd[0..12] of
  // y = [rho_I, rho_I', m, R_c, V_c, ...] (inertial), the thrust given in the RSW axes of the object
  // whose state [r, v] starts at y + frame.
  int two_object_rhs(double t, const double* y, int frame, double* yd) const noexcept {
    double ac[3], ad[3];
    double mdot = 0.0;
    const int rc = object_terms(t, y[6], ac, ad, &mdot);
    if (rc != 0) return rc;
    double c[9], om[3];
    rsw_frame(y + frame, y + frame + 3, c, om);
    double gr[3], gc[3];
    gravity_difference(mu, y + 7, y, gr);  // g(R_c + rho) - g(R_c), no cancellation
    gravity(mu, y + 7, gc);
    for (int i = 0; i < 3; ++i) {
      double arel = 0.0, achief = 0.0;
      for (int j = 0; j < 3; ++j) {
        arel += c[3 * i + j] * (ad[j] - ac[j]);
        achief += c[3 * i + j] * ac[j];
      }
      yd[i] = y[3 + i];
      yd[3 + i] = gr[i] + arel;
      yd[7 + i] = y[10 + i];
      yd[10 + i] = gc[i] + achief;
    }
    yd[6] = mdot;
    return 0;
  }

  // Model::kEccentricNonlinear: y = [rho_I, rho_I', m, R_c, V_c, R_ref, V_ref] (inertial), thrust in
  // the reference chief's RSW axes.
  int rhs_eccentric_nonlinear(double t, const double* y, double* yd) const noexcept {
    const int rc = two_object_rhs(t, y, 13, yd);
    if (rc != 0) return rc;
    double gf[3];
    gravity(mu, y + 13, gf);
    for (int i = 0; i < 3; ++i) {
      yd[13 + i] = y[16 + i];
      yd[16 + i] = gf[i];
    }
    return 0;
  }

  // Model::kZonal: y = [rho_I, rho_I', m, R_c, V_c] (inertial), thrust in the chief's RSW axes; the
  // zonal terms added to the point-mass ones of both objects.
  int rhs_zonal(double t, const double* y, double* yd) const noexcept {
    const int rc = two_object_rhs(t, y, 7, yd);
    if (rc != 0) return rc;
    const double pd[3] = {y[7] + y[0], y[8] + y[1], y[9] + y[2]};
    double zc[3], zd[3];
    zonal_gravity(mu, body_radius, jk, y + 7, zc);
    zonal_gravity(mu, body_radius, jk, pd, zd);
    for (int i = 0; i < 3; ++i) {
      yd[3 + i] += zd[i] - zc[i];
      yd[10 + i] += zc[i];
    }
    return 0;
  }

  // Model::kNonlinear: y = [rho (6), m, dc (6)], see the header.
  int rhs_nonlinear(double t, const double* y, double* yd) const noexcept {
    double ac[3];
    double ad[3];
    double mdot = 0.0;
    const int rc = object_terms(t, y[6], ac, ad, &mdot);
    if (rc != 0) return rc;
    const double n2 = n * n;
    const double* rho = y;
    const double* dc = y + 7;
    const double ref[3] = {radius, 0.0, 0.0};
    const double pc[3] = {radius + dc[0], dc[1], dc[2]};
    double gc[3];
    double gr[3];
    gravity_difference(mu, ref, dc, gc);   // g(P_c) - g(R e_x)
    gravity_difference(mu, pc, rho, gr);   // g(P_d) - g(P_c)
    yd[0] = rho[3];
    yd[1] = rho[4];
    yd[2] = rho[5];
    yd[3] = 2.0 * n * rho[4] + n2 * rho[0] + gr[0] + (ad[0] - ac[0]);
    yd[4] = -2.0 * n * rho[3] + n2 * rho[1] + gr[1] + (ad[1] - ac[1]);
    yd[5] = gr[2] + (ad[2] - ac[2]);
    yd[6] = mdot;
    yd[7] = dc[3];
    yd[8] = dc[4];
    yd[9] = dc[5];
    yd[10] = 2.0 * n * dc[4] + n2 * dc[0] + gc[0] + ac[0];
    yd[11] = -2.0 * n * dc[3] + n2 * dc[1] + gc[1] + ac[1];
    yd[12] = gc[2] + ac[2];
    return 0;
  }

  int rhs(double t, const double* y, double* yd) const noexcept {
    if (model == Model::kNonlinear) return rhs_nonlinear(t, y, yd);
    if (model == Model::kEccentricLinear) return rhs_eccentric_linear(t, y, yd);
    if (model == Model::kEccentricNonlinear) return rhs_eccentric_nonlinear(t, y, yd);
    if (model == Model::kZonal) return rhs_zonal(t, y, yd);
    double a[3];
    double mdot = 0.0;
    const int rc = forcing_terms(t, y[6], a, &mdot);
    if (rc != 0) return rc;
    const double n2 = n * n;
    yd[0] = y[3];
    yd[1] = y[4];
    yd[2] = y[5];
    yd[3] = 2.0 * n * y[4] + 3.0 * n2 * y[0] + a[0];
    yd[4] = -2.0 * n * y[3] + a[1];
    yd[5] = -n2 * y[2] + a[2];
    yd[6] = mdot;
    return 0;
  }
};

int rhs_callback(double t, N_Vector y, N_Vector ydot, void* user_data) {
  const auto* p = static_cast<const Problem*>(user_data);
  if (stop_requested(p->cancel, true)) {
    p->fault = RhsFault::kCancelled;
    return -1;  // unrecoverable: CVode returns at once
  }
  return p->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
}

// Model::kNonlinear Jacobian (13x13): rotating-frame terms and the exact gravity gradients; the
// mass column by a forward difference of the forcing, as for the CW model.
int jac_nonlinear(const Problem& p, double t, const double* yv, SUNMatrix jac) noexcept {
  const double n = p.n;
  const double n2 = n * n;
  const double* rho = yv;
  const double* dc = yv + 7;
  const double pc[3] = {p.radius + dc[0], dc[1], dc[2]};
  const double pd[3] = {pc[0] + rho[0], pc[1] + rho[1], pc[2] + rho[2]};
  double gd[9];
  double gcg[9];
  gravity_gradient(p.mu, pd, gd);
  gravity_gradient(p.mu, pc, gcg);
  for (sunindextype base : {sunindextype(0), sunindextype(7)}) {
    SM_ELEMENT_D(jac, base + 0, base + 3) = 1.0;
    SM_ELEMENT_D(jac, base + 1, base + 4) = 1.0;
    SM_ELEMENT_D(jac, base + 2, base + 5) = 1.0;
    SM_ELEMENT_D(jac, base + 3, base + 4) = 2.0 * n;
    SM_ELEMENT_D(jac, base + 4, base + 3) = -2.0 * n;
    SM_ELEMENT_D(jac, base + 3, base + 0) = n2;
    SM_ELEMENT_D(jac, base + 4, base + 1) = n2;
  }
  for (sunindextype i = 0; i < 3; ++i) {
    for (sunindextype j = 0; j < 3; ++j) {
      const auto ij = static_cast<std::size_t>(3 * i + j);
      // rho'' = ... + g(P_c + rho) - g(P_c): d/d rho = G(P_d), d/d dc = G(P_d) - G(P_c)
      SM_ELEMENT_D(jac, 3 + i, j) += gd[ij];
      SM_ELEMENT_D(jac, 3 + i, 7 + j) += gd[ij] - gcg[ij];
      // dc'' = ... + g(P_c) - g(R e_x): d/d dc = G(P_c)
      SM_ELEMENT_D(jac, 10 + i, 7 + j) += gcg[ij];
    }
  }
  if (p.forcing != nullptr) {
    const double m = yv[6];
    const double dm = std::sqrt(kEps) * std::max(std::fabs(m), 1.0);
    double ac0[3], ad0[3], ac1[3], ad1[3];
    double md0 = 0.0;
    double md1 = 0.0;
    int rc = p.object_terms(t, m, ac0, ad0, &md0);
    if (rc != 0) return rc;
    rc = p.object_terms(t, m + dm, ac1, ad1, &md1);
    if (rc != 0) return rc;
    const double inv = 1.0 / ((m + dm) - m);
    for (sunindextype k = 0; k < 3; ++k) {
      SM_ELEMENT_D(jac, 3 + k, 6) = ((ad1[k] - ac1[k]) - (ad0[k] - ac0[k])) * inv;
      SM_ELEMENT_D(jac, 10 + k, 6) = (ac1[k] - ac0[k]) * inv;
    }
    SM_ELEMENT_D(jac, 6, 6) = (md1 - md0) * inv;
  }
  return 0;
}

// Model::kEccentricLinear Jacobian (9x9): the relative block at the current chief radius and the
// chief's radial equation; the coupling of the relative block to (r, r') is left out (it only
// slows the Newton iteration, it never changes the solution).
int jac_eccentric_linear(const Problem& p, double t, const double* yv, SUNMatrix jac) noexcept {
  const double r = yv[7], rdot = yv[8];
  const double w = p.h / (r * r);
  const double wdot = -2.0 * w * rdot / r;
  const double mu_r3 = p.mu / (r * r * r);
  SM_ELEMENT_D(jac, 0, 3) = 1.0;
  SM_ELEMENT_D(jac, 1, 4) = 1.0;
  SM_ELEMENT_D(jac, 2, 5) = 1.0;
  SM_ELEMENT_D(jac, 3, 0) = w * w + 2.0 * mu_r3;
  SM_ELEMENT_D(jac, 3, 1) = wdot;
  SM_ELEMENT_D(jac, 3, 4) = 2.0 * w;
  SM_ELEMENT_D(jac, 4, 0) = -wdot;
  SM_ELEMENT_D(jac, 4, 1) = w * w - mu_r3;
  SM_ELEMENT_D(jac, 4, 3) = -2.0 * w;
  SM_ELEMENT_D(jac, 5, 2) = -mu_r3;
  SM_ELEMENT_D(jac, 7, 8) = 1.0;
  SM_ELEMENT_D(jac, 8, 7) = (-3.0 * p.h * p.h / r + 2.0 * p.mu) / (r * r * r);
  if (p.forcing != nullptr) {
    const double m = yv[6];
    const double dm = std::sqrt(kEps) * std::max(std::fabs(m), 1.0);
    double a0[3], a1[3];
    double md0 = 0.0, md1 = 0.0;
    int rc = p.forcing_terms(t, m, a0, &md0);
    if (rc != 0) return rc;
    rc = p.forcing_terms(t, m + dm, a1, &md1);
    if (rc != 0) return rc;
    const double inv = 1.0 / ((m + dm) - m);
    for (sunindextype k = 0; k < 3; ++k) SM_ELEMENT_D(jac, 3 + k, 6) = (a1[k] - a0[k]) * inv;
    SM_ELEMENT_D(jac, 6, 6) = (md1 - md0) * inv;
  }
  return 0;
}

// The gravity-gradient entries shared by the inertial two-object Jacobians (kEccentricNonlinear,
// kZonal): the relative block (rows 0-5, the deputy at chief + relative) and the chief block (rows
// 7-12), from the exact point-mass gradients.
void two_object_gradients(const Problem& p, const double* yv, SUNMatrix jac) noexcept {
  const double pd[3] = {yv[7] + yv[0], yv[8] + yv[1], yv[9] + yv[2]};
  double gd[9], gc[9];
  gravity_gradient(p.mu, pd, gd);
  gravity_gradient(p.mu, yv + 7, gc);
  for (sunindextype i = 0; i < 3; ++i) {
    SM_ELEMENT_D(jac, i, 3 + i) = 1.0;
    SM_ELEMENT_D(jac, 7 + i, 10 + i) = 1.0;
    for (sunindextype j = 0; j < 3; ++j) {
      const auto ij = static_cast<std::size_t>(3 * i + j);
      SM_ELEMENT_D(jac, 3 + i, j) = gd[ij];
      SM_ELEMENT_D(jac, 3 + i, 7 + j) = gd[ij] - gc[ij];
      SM_ELEMENT_D(jac, 10 + i, 7 + j) = gc[ij];
    }
  }
}

// The mass column of the inertial two-object Jacobians by a forward difference of the thrust of
// both objects, rotated from the RSW frame of the object whose state [r, v] is at `frame_state`
// (the thrust's dependence on that frame is left out).
int two_object_mass_column(const Problem& p, double t, const double* yv, const double* frame_state,
                           SUNMatrix jac) noexcept {
  const double m = yv[6];
  const double dm = std::sqrt(kEps) * std::max(std::fabs(m), 1.0);
  double ac0[3], ad0[3], ac1[3], ad1[3];
  double md0 = 0.0, md1 = 0.0;
  int rc = p.object_terms(t, m, ac0, ad0, &md0);
  if (rc != 0) return rc;
  rc = p.object_terms(t, m + dm, ac1, ad1, &md1);
  if (rc != 0) return rc;
  double c[9], om[3];
  rsw_frame(frame_state, frame_state + 3, c, om);
  const double inv = 1.0 / ((m + dm) - m);
  for (sunindextype i = 0; i < 3; ++i) {
    double drel = 0.0, dchief = 0.0;
    for (sunindextype j = 0; j < 3; ++j) {
      const double cij = c[3 * i + j];
      drel += cij * ((ad1[j] - ac1[j]) - (ad0[j] - ac0[j]));
      dchief += cij * (ac1[j] - ac0[j]);
    }
    SM_ELEMENT_D(jac, 3 + i, 6) = drel * inv;
    SM_ELEMENT_D(jac, 10 + i, 6) = dchief * inv;
  }
  SM_ELEMENT_D(jac, 6, 6) = (md1 - md0) * inv;
  return 0;
}

// Model::kEccentricNonlinear Jacobian (19x19): exact gravity gradients (the two objects and the
// frame object, rows 13-18); the thrust's dependence on the reference frame is left out; the mass
// column by a forward difference of the forcing.
int jac_eccentric_nonlinear(const Problem& p, double t, const double* yv, SUNMatrix jac) noexcept {
  two_object_gradients(p, yv, jac);
  double gf[9];
  gravity_gradient(p.mu, yv + 13, gf);
  for (sunindextype i = 0; i < 3; ++i) {
    SM_ELEMENT_D(jac, 13 + i, 16 + i) = 1.0;
    for (sunindextype j = 0; j < 3; ++j)
      SM_ELEMENT_D(jac, 16 + i, 13 + j) = gf[static_cast<std::size_t>(3 * i + j)];
  }
  return p.forcing != nullptr ? two_object_mass_column(p, t, yv, yv + 13, jac) : 0;
}

// Model::kZonal Jacobian (13x13): the point-mass gravity gradients (the zonal terms, ~1e-3 of them,
// and the thrust's dependence on the chief's frame are left out: they only slow the Newton iteration);
// the mass column by a forward difference of the forcing.
int jac_zonal(const Problem& p, double t, const double* yv, SUNMatrix jac) noexcept {
  two_object_gradients(p, yv, jac);
  return p.forcing != nullptr ? two_object_mass_column(p, t, yv, yv + 7, jac) : 0;
}

// Jacobian d f / d y (7x7, column-major dense). The CW block is exact; the mass column is a forward
// difference of the forcing (the mass only enters through the forcing).
int jac_callback(double t, N_Vector y, N_Vector /*fy*/, SUNMatrix jac, void* user_data,
                 N_Vector /*tmp1*/, N_Vector /*tmp2*/, N_Vector /*tmp3*/) {
  const auto* p = static_cast<const Problem*>(user_data);
  const double* yv = N_VGetArrayPointer(y);
  SUNMatZero(jac);
  const double n = p->n;
  if (p->model == Model::kNonlinear) return jac_nonlinear(*p, t, yv, jac);
  if (p->model == Model::kEccentricLinear) return jac_eccentric_linear(*p, t, yv, jac);
  if (p->model == Model::kEccentricNonlinear) return jac_eccentric_nonlinear(*p, t, yv, jac);
  if (p->model == Model::kZonal) return jac_zonal(*p, t, yv, jac);
  SM_ELEMENT_D(jac, 0, 3) = 1.0;
  SM_ELEMENT_D(jac, 1, 4) = 1.0;
  SM_ELEMENT_D(jac, 2, 5) = 1.0;
  SM_ELEMENT_D(jac, 3, 0) = 3.0 * n * n;
  SM_ELEMENT_D(jac, 3, 4) = 2.0 * n;
  SM_ELEMENT_D(jac, 4, 3) = -2.0 * n;
  SM_ELEMENT_D(jac, 5, 2) = -n * n;
  if (p->forcing != nullptr) {
    const double m = yv[6];
    const double dm = std::sqrt(kEps) * std::max(std::fabs(m), 1.0);
    double a0[3];
    double a1[3];
    double md0 = 0.0;
    double md1 = 0.0;
    int rc = p->forcing_terms(t, m, a0, &md0);
    if (rc != 0) return rc;
    rc = p->forcing_terms(t, m + dm, a1, &md1);
    if (rc != 0) return rc;
    const double inv = 1.0 / ((m + dm) - m);
    for (sunindextype k = 0; k < 3; ++k) {
      SM_ELEMENT_D(jac, 3 + k, 6) = (a1[k] - a0[k]) * inv;
    }
    SM_ELEMENT_D(jac, 6, 6) = (md1 - md0) * inv;
  }
  return 0;
}

// ---- input validation ------------------------------------------------------------------------

const char* validate(const Vec6<double>& x0, double mass0, double t0, const double* times,
                     std::size_t count, double n, const Options& o, const double* states_out,
                     int* direction) noexcept {
  if (!finite_positive(n)) return "n: mean motion must be finite and > 0";
  if (!x0.allFinite()) return "x0: must be finite";
  if (!finite_positive(mass0)) return "mass0: must be finite and > 0";
  if (!std::isfinite(t0)) return "t0: must be finite";
  if (const char* e = support::solver_settings_message(o.tol, o.max_step, o.method)) return e;
  if (o.model != Model::kClohessyWiltshire && o.model != Model::kNonlinear &&
      o.model != Model::kEccentricLinear && o.model != Model::kEccentricNonlinear &&
      o.model != Model::kZonal) {
    return "model: unknown or unimplemented model";
  }
  const bool eccentric = o.model == Model::kEccentricLinear || o.model == Model::kEccentricNonlinear;
  if (eccentric) {
    if (!(o.eccentricity >= 0.0 && o.eccentricity < 1.0)) {
      return "e: eccentricity must be finite and in [0, 1)";
    }
    if (!std::isfinite(o.true_anomaly)) return "nu0: true anomaly must be finite (rad)";
  }
  if (o.model == Model::kZonal) {
    if (!std::isfinite(o.j2) || !std::isfinite(o.j3) || !std::isfinite(o.j4)) {
      return "j2: zonal coefficients j2, j3, j4 must be finite";
    }
    if (!(std::isfinite(o.body_radius) && o.body_radius >= 0.0)) {
      return "body_radius: must be finite and >= 0 (km)";
    }
    if (!std::isfinite(o.inclination) || !std::isfinite(o.raan) ||
        !std::isfinite(o.argument_of_latitude)) {
      return "inclination: inclination, raan and argument_of_latitude must be finite (rad)";
    }
    if (!(std::isfinite(o.chief_speed) && o.chief_speed >= 0.0)) {
      return "chief_speed: must be finite and >= 0 (km/s; 0 = circular Keplerian)";
    }
  }
  if (o.model == Model::kNonlinear || eccentric || o.model == Model::kZonal) {
    if (!finite_positive(o.mu)) return "mu: gravitational parameter must be finite and > 0 (km^3/s^2)";
    if (!(std::isfinite(o.radius) && o.radius >= 0.0)) {
      return eccentric ? "a: semi-major axis must be finite and > 0 (km), or 0 to derive it from n and mu"
                       : "R: reference-orbit radius must be finite and > 0 (km), or 0 to derive it from n and mu";
    }
    if (o.radius > 0.0 && !(std::fabs(n * n * o.radius * o.radius * o.radius / o.mu - 1.0) <= 1e-9)) {
      return eccentric ? "a: semi-major axis inconsistent with n and mu (n^2 a^3 = mu required to 1e-9)"
                       : "R: reference-orbit radius inconsistent with n and mu (n^2 R^3 = mu required to 1e-9)";
    }
  }
  if (count > 0 && times == nullptr) return "times: null pointer with count > 0";
  if (count > 0 && states_out == nullptr) return "states_out: null pointer with count > 0";
  int dir = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(times[i])) return "times: must be finite";
    const int d = times[i] > t0 ? 1 : (times[i] < t0 ? -1 : 0);
    if (d != 0) {
      if (dir != 0 && d != dir) return "times: must all be >= t0 or all be <= t0";
      dir = d;
    }
  }
  for (std::size_t i = 1; i < count; ++i) {
    if ((times[i] - times[i - 1]) * dir < 0.0) {
      return "times: must be sorted in the direction of integration";
    }
  }
  *direction = dir == 0 ? 1 : dir;
  return nullptr;
}

// ---- the integration -------------------------------------------------------------------------

const char* fault_message(RhsFault f, int flag) noexcept {
  switch (f) {
    case RhsFault::kForcing: return "forcing: accel and mass_flow must be finite, mass_flow >= 0";
    case RhsFault::kMass: return "mass: became <= 0 during integration (mass flow exhausted it)";
    case RhsFault::kCancelled: return "cancelled: the integration was interrupted";
    case RhsFault::kNone: break;
  }
  return cvode_message(flag);
}

class Integrator {
 public:
  Integrator(double n, const Forcing* forcing, const Options& o)
      : opt_(o), dim_(dimension(o.model)), y_(dim_, ctx_.ctx),
        atol_(dim_, ctx_.ctx), a_(dim_, ctx_.ctx), ls_(y_.v, a_.a, ctx_.ctx),
        cv_(o.method == Method::kBdf ? CV_BDF : CV_ADAMS, ctx_.ctx) {
    p_.n = n;
    p_.forcing = forcing;
    p_.model = o.model;
    p_.mu = o.mu;
    p_.radius = o.radius > 0.0 ? o.radius : std::cbrt(o.mu / (n * n));
    p_.ecc = o.eccentricity;
    p_.nu0 = o.true_anomaly;
    p_.h = std::sqrt(o.mu * p_.radius * (1.0 - o.eccentricity) * (1.0 + o.eccentricity));
    p_.cancel = o.cancel;
    p_.jk[0] = o.j2;
    p_.jk[1] = o.j3;
    p_.jk[2] = o.j4;
    p_.body_radius = o.body_radius;
    p_.inc = o.inclination;
    p_.raan = o.raan;
    p_.u0 = o.argument_of_latitude;
    p_.chief_speed = o.chief_speed;
  }

  static sunindextype dimension(Model model) noexcept {
    Problem p;
    p.model = model;
    return p.dim();
  }

  // Returns nullptr on success or a static message.
  const char* setup(const Vec6<double>& x0, double mass0, double t0) noexcept {
    if (ctx_.ctx == nullptr || y_.v == nullptr || atol_.v == nullptr || a_.a == nullptr ||
        ls_.ls == nullptr || cv_.mem == nullptr) {
      return "integrator: could not allocate CVODE objects";
    }
    double* y = N_VGetArrayPointer(y_.v);
    p_.initial_state(x0, mass0, y);
    double* at = N_VGetArrayPointer(atol_.v);
    for (int k = 0; k < 3; ++k) {
      at[k] = opt_.tol.atol_position;
      at[3 + k] = opt_.tol.atol_velocity;
    }
    at[6] = opt_.tol.atol_mass;
    for (sunindextype k = 7; k < dim_; ++k) {  // the chief: positions then velocities, by 3
      at[k] = ((k - 7) / 3) % 2 == 0 ? opt_.tol.atol_position : opt_.tol.atol_velocity;
    }
    if (opt_.model == Model::kEccentricLinear) {
      at[7] = opt_.tol.atol_position;
      at[8] = opt_.tol.atol_velocity;
    }
    t_ = t0;
    void* m = cv_.mem;
    if (CVodeInit(m, rhs_callback, t0, y_.v) != CV_SUCCESS ||
        CVodeSetErrHandlerFn(m, silent_error_handler, nullptr) != CV_SUCCESS ||
        CVodeSetUserData(m, &p_) != CV_SUCCESS ||
        CVodeSVtolerances(m, opt_.tol.rtol, atol_.v) != CV_SUCCESS ||
        CVodeSetMaxNumSteps(m, opt_.tol.max_steps) != CV_SUCCESS ||
        CVodeSetMaxHnilWarns(m, -1) != CV_SUCCESS ||
        CVodeSetLinearSolver(m, ls_.ls, a_.a) != CV_SUCCESS ||
        CVodeSetJacFn(m, jac_callback) != CV_SUCCESS) {
      return "integrator: CVODE setup failed";
    }
    if (opt_.max_step > 0.0 && CVodeSetMaxStep(m, opt_.max_step) != CV_SUCCESS) {
      return "integrator: CVODE setup failed";
    }
    return nullptr;
  }

  void set_arc(double lo, double hi) noexcept {
    p_.lo = std::min(lo, hi);
    p_.hi = std::max(lo, hi);
  }

  // Advance exactly to `target`. Returns nullptr or a static failure message.
  const char* advance(double target) noexcept {
    const double dt = target - t_;
    if (dt == 0.0) return nullptr;
    double* y = N_VGetArrayPointer(y_.v);
    if (std::fabs(dt) <= 8.0 * kEps * std::max({std::fabs(t_), std::fabs(target), 1.0})) {
      // Too short for CVODE: one explicit Euler step (error O(dt^2), far below tolerance).
      double yd[kDimMax];
      p_.fault = RhsFault::kNone;
      if (p_.rhs(t_ + 0.5 * dt, y, yd) != 0) return fault_message(p_.fault, CV_RHSFUNC_FAIL);
      for (sunindextype k = 0; k < dim_; ++k) y[k] += dt * yd[k];
      t_ = target;
      need_reinit_ = true;
      return nullptr;
    }
    if (need_reinit_) {
      if (const char* e = reinit()) return e;
    }
    if (CVodeSetStopTime(cv_.mem, target) != CV_SUCCESS) return "integrator: CVodeSetStopTime failed";
    double t_reached = t_;
    p_.fault = RhsFault::kNone;
    const int flag = CVode(cv_.mem, target, y_.v, &t_reached, CV_NORMAL);
    if (flag < 0) return fault_message(p_.fault, flag);
    if (t_reached != target) return "integrator: CVODE did not stop at the requested time";
    t_ = target;
    return nullptr;
  }

  // Restart the multistep history at the current (t, y): called after a breakpoint.
  const char* reinit() noexcept {
    accumulate_stats();
    if (CVodeReInit(cv_.mem, t_, y_.v) != CV_SUCCESS) return "integrator: CVodeReInit failed";
    ++stats_.restarts;
    need_reinit_ = false;
    return nullptr;
  }

  void request_reinit() noexcept { need_reinit_ = true; }

  [[nodiscard]] const double* y() const noexcept { return N_VGetArrayPointer(y_.v); }
  [[nodiscard]] const Problem& problem() const noexcept { return p_; }

  Stats finish() noexcept {
    accumulate_stats();
    return stats_;
  }

 private:
  void accumulate_stats() noexcept {
    support::add_stats(cv_.mem, stats_);
  }

  Options opt_;
  sunindextype dim_;
  Problem p_{};
  // Declaration order = construction order; destruction runs in reverse (solver memory first).
  Context ctx_;
  Vector y_;
  Vector atol_;
  Matrix a_;
  LinearSolver ls_;
  Solver cv_;
  double t_ = 0.0;
  bool need_reinit_ = false;
  Stats stats_{};
};

void store(const Problem& p, const double* y, std::size_t i, double* states_out,
           double* masses_out) noexcept {
  p.output_state(y, states_out + 6 * i);
  if (masses_out != nullptr) masses_out[i] = y[6];
}

// A failed advance: kCancelled when the options' cancellation stopped it.
Status failure_status(const Options& o) noexcept {
  return o.cancel != nullptr && o.cancel->cancelled() ? Status::kCancelled : Status::kIntegratorFailure;
}

}  // namespace

Result<Stats> integrate_reference(const Vec6<double>& x0, double mass0, double t0,
                                  const double* times, std::size_t count, double n,
                                  const Forcing* forcing,
                                  const Options& options, double* states_out,
                                  double* masses_out) noexcept {
  using R = Result<Stats>;
  int dir = 1;
  if (const char* e = validate(x0, mass0, t0, times, count, n, options, states_out, &dir)) {
    return R::failure(Status::kInvalidArgument, e);
  }
  if (count == 0) return R::success(Stats{});
  const double t_end = times[count - 1];

  // Breakpoints strictly inside (t0, t_end] in the direction of integration, in that order.
  std::vector<double> breaks;
  try {
    if (forcing != nullptr) {
      std::vector<double> raw = forcing->breakpoints();
      for (double b : raw) {
        if (!std::isfinite(b)) {
          return R::failure(Status::kInvalidArgument, "forcing: breakpoints must be finite");
        }
        if ((b - t0) * dir > 0.0 && (t_end - b) * dir >= 0.0) breaks.push_back(b);
      }
      if (dir > 0) {
        std::sort(breaks.begin(), breaks.end());
      } else {
        std::sort(breaks.begin(), breaks.end(), [](double a, double b) { return a > b; });
      }
      breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    }
  } catch (const std::bad_alloc&) {
    return R::failure(Status::kIntegratorFailure, "integrate_reference: out of memory");
  } catch (...) {
    return R::failure(Status::kIntegratorFailure, "forcing: breakpoints() threw an exception");
  }

  Integrator integ(n, forcing, options);
  if (const char* e = integ.setup(x0, mass0, t0)) return R::failure(Status::kIntegratorFailure, e);

  // The arc [arc_start, next breakpoint (or +/-inf)] is the forcing's current continuity interval.
  // It starts at t0, not at -/+inf: if t0 is itself a breakpoint (a burn starting at t0 forward, or
  // ending at t0 backward), the forcing must be sampled on the side being integrated.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::size_t ib = 0;
  double arc_start = t0;
  auto arc_end = [&]() { return ib < breaks.size() ? breaks[ib] : dir * kInf; };
  integ.set_arc(arc_start, arc_end());

  for (std::size_t i = 0; i < count; ++i) {
    const double target = times[i];
    // Cross every breakpoint up to and including target.
    while (ib < breaks.size() && (target - breaks[ib]) * dir >= 0.0) {
      if (const char* e = integ.advance(breaks[ib])) return R::failure(failure_status(options), e);
      arc_start = breaks[ib];
      ++ib;
      integ.set_arc(arc_start, arc_end());
      integ.request_reinit();
    }
    if (const char* e = integ.advance(target)) return R::failure(failure_status(options), e);
    store(integ.problem(), integ.y(), i, states_out, masses_out);
  }
  return R::success(integ.finish());
}

Result<Trajectory> integrate_reference(const Vec6<double>& x0, double mass0, double t0,
                                       const std::vector<double>& times, double n,
                                       const Forcing* forcing, const Options& options) noexcept {
  using R = Result<Trajectory>;
  try {
    Trajectory tr;
    tr.times = times;
    std::vector<double> flat(6 * times.size());
    tr.masses.resize(times.size());
    const Result<Stats> r = integrate_reference(x0, mass0, t0, times.data(), times.size(), n,
                                                forcing, options, flat.data(), tr.masses.data());
    if (!r.ok()) return R::failure(r.status, r.message);
    tr.states.resize(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
      for (Eigen::Index k = 0; k < 6; ++k) {
        tr.states[i][k] = flat[6 * i + static_cast<std::size_t>(k)];
      }
    }
    tr.stats = r.value;
    return R::success(tr);
  } catch (const std::bad_alloc&) {
    return R::failure(Status::kIntegratorFailure, "integrate_reference: out of memory");
  }
}

}  // namespace cw::reference
