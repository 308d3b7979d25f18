#pragma once
/// @file cvode_support.hpp
/// Private to the compiled cw::reference library (src/): pieces shared by the CVODE drivers
/// (reference_integrator.cpp, reference_encounter.cpp). It includes the SUNDIALS headers, which
/// are a PRIVATE dependency of cw::reference, so it is not installed and never included from
/// include/cw.
///
/// Frame: whatever inertial or rotating frame the caller's arrays are in (the gravity helpers are
/// frame-free; rsw_frame builds RSW axes from an inertial state). Units: km, s, km^3/s^2.

#include <cmath>

#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "cw/reference_integrator.hpp"

namespace cw::reference::support {

// ---- RAII owners for the SUNDIALS C objects --------------------------------------------------

struct Context {
  SUNContext ctx = nullptr;
  Context() noexcept {
    if (SUNContext_Create(nullptr, &ctx) != 0) ctx = nullptr;
  }
  ~Context() {
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
};

struct Vector {
  N_Vector v = nullptr;
  Vector(sunindextype dim, SUNContext ctx) noexcept : v(N_VNew_Serial(dim, ctx)) {}
  ~Vector() {
    if (v != nullptr) N_VDestroy(v);
  }
  Vector(const Vector&) = delete;
  Vector& operator=(const Vector&) = delete;
};

struct Matrix {
  SUNMatrix a = nullptr;
  Matrix(sunindextype dim, SUNContext ctx) noexcept : a(SUNDenseMatrix(dim, dim, ctx)) {}
  ~Matrix() {
    if (a != nullptr) SUNMatDestroy(a);
  }
  Matrix(const Matrix&) = delete;
  Matrix& operator=(const Matrix&) = delete;
};

struct LinearSolver {
  SUNLinearSolver ls = nullptr;
  LinearSolver(N_Vector y, SUNMatrix a, SUNContext ctx) noexcept : ls(SUNLinSol_Dense(y, a, ctx)) {}
  ~LinearSolver() {
    if (ls != nullptr) SUNLinSolFree(ls);
  }
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;
};

struct Solver {
  void* mem = nullptr;
  Solver(int lmm, SUNContext ctx) noexcept : mem(CVodeCreate(lmm, ctx)) {}
  ~Solver() {
    if (mem != nullptr) CVodeFree(&mem);
  }
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;
};

// ---- two-body gravity ------------------------------------------------------------------------

/// Battin's F(q) = 1 - (1 + q)^(3/2) negated: q (3 + 3 q + q^2) / (1 + (1 + q)^(3/2)).
inline double battin_f(double q) noexcept {
  return q * (3.0 + q * (3.0 + q)) / (1.0 + std::pow(1.0 + q, 1.5));
}

/// g(r + d) - g(r) for g(P) = -mu P / |P|^3, without cancellation for |d| << |r| (Battin).
inline void gravity_difference(double mu, const double r[3], const double d[3], double out[3]) noexcept {
  const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  const double q = (d[0] * (2.0 * r[0] + d[0]) + d[1] * (2.0 * r[1] + d[1]) +
                    d[2] * (2.0 * r[2] + d[2])) / r2;
  const double p[3] = {r[0] + d[0], r[1] + d[1], r[2] + d[2]};
  const double pn = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  const double k = -mu / (pn * pn * pn);
  const double f = battin_f(q);
  for (int i = 0; i < 3; ++i) out[i] = k * (d[i] - f * r[i]);
}

/// Gravity gradient d g / d P at P (3x3, row-major): mu / |P|^3 (3 P P^T / |P|^2 - I).
inline void gravity_gradient(double mu, const double p[3], double out[9]) noexcept {
  const double p2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
  const double k = mu / (p2 * std::sqrt(p2));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[3 * i + j] = k * (3.0 * p[i] * p[j] / p2 - (i == j ? 1.0 : 0.0));
  }
}

/// g(P) = -mu P / |P|^3.
inline void gravity(double mu, const double p[3], double out[3]) noexcept {
  const double pn = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  const double k = -mu / (pn * pn * pn);
  for (int i = 0; i < 3; ++i) out[i] = k * p[i];
}

// ---- zonal harmonics (the J2 truth of both drivers) -------------------------------------------

/// Zonal gravity of degrees 2..4 at P (km/s^2), without the point mass (reference_integrator.hpp,
/// Model::kZonal; the pole along the frame's z axis; a zero coefficient is left out):
/// a_k = -mu J_k R^k / |P|^(k+2) [-((k+1) P_k(u) + u P_k'(u)) P^ + P_k'(u) z^], u = P_z / |P|.
inline void zonal_gravity(double mu, double body_radius, const double (&jk)[3], const double p[3],
                          double out[3]) noexcept {
  const double r2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
  const double r = std::sqrt(r2);
  const double u = p[2] / r, u2 = u * u;
  // Legendre polynomials P_k(u) and their derivatives, k = 2, 3, 4
  const double pk[3] = {0.5 * (3.0 * u2 - 1.0), 0.5 * u * (5.0 * u2 - 3.0),
                        0.125 * ((35.0 * u2 - 30.0) * u2 + 3.0)};
  const double dpk[3] = {3.0 * u, 0.5 * (15.0 * u2 - 3.0), 0.5 * u * (35.0 * u2 - 15.0)};
  double radial = 0.0, polar = 0.0;  // coefficients of P^ and z^
  double scale = mu / r2;            // mu R^k / r^(k+2), k = 0 here
  const double ratio = body_radius / r;
  scale *= ratio;
  for (int k = 2; k <= 4; ++k) {
    scale *= ratio;
    const double j = jk[k - 2];
    if (j == 0.0) continue;
    radial += j * scale * (double(k + 1) * pk[k - 2] + u * dpk[k - 2]);
    polar -= j * scale * dpk[k - 2];
  }
  out[0] = radial * p[0] / r;
  out[1] = radial * p[1] / r;
  out[2] = radial * p[2] / r + polar;
}

inline void cross(const double a[3], const double b[3], double out[3]) noexcept {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

/// RSW axes of an inertial state (R, V): columns r^ = R / |R|, s^ = w^ x r^, w^ = R x V / |R x V|
/// (row-major 3x3, c[3 i + j] = component i of axis j), and the frame's angular velocity
/// omega = R x V / |R|^2 (exact for a Keplerian orbit: the frame turns with the true anomaly).
inline void rsw_frame(const double r[3], const double v[3], double c[9], double omega[3]) noexcept {
  double h[3];
  cross(r, v, h);
  const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  const double rn = std::sqrt(r2);
  const double hn = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  const double rh[3] = {r[0] / rn, r[1] / rn, r[2] / rn};
  const double wh[3] = {h[0] / hn, h[1] / hn, h[2] / hn};
  double sh[3];
  cross(wh, rh, sh);
  for (int i = 0; i < 3; ++i) {
    c[3 * i + 0] = rh[i];
    c[3 * i + 1] = sh[i];
    c[3 * i + 2] = wh[i];
    omega[i] = h[i] / r2;
  }
}

// ---- CVODE plumbing --------------------------------------------------------------------------

/// Silences CVODE's own error printing: every failure is reported through cw::Result instead.
inline void silent_error_handler(int /*code*/, const char* /*module*/, const char* /*function*/,
                                 char* /*msg*/, void* /*data*/) {}

/// A named message for a negative CVODE return flag.
inline const char* cvode_message(int flag) noexcept {
  switch (flag) {
    case CV_TOO_MUCH_WORK: return "integrator: max_steps reached before the requested time";
    case CV_TOO_MUCH_ACC: return "integrator: tolerances too tight for double precision";
    case CV_ERR_FAILURE: return "integrator: repeated local-error test failures (or |h| = hmin)";
    case CV_CONV_FAILURE: return "integrator: repeated nonlinear-solver convergence failures";
    case CV_LSETUP_FAIL: return "integrator: linear solver setup failed";
    case CV_LSOLVE_FAIL: return "integrator: linear solver failed";
    case CV_RHSFUNC_FAIL: return "integrator: right-hand side failed";
    case CV_REPTD_RHSFUNC_ERR: return "integrator: repeated recoverable right-hand-side errors";
    case CV_UNREC_RHSFUNC_ERR: return "integrator: unrecoverable right-hand-side error";
    case CV_TOO_CLOSE: return "integrator: output time too close to the current time";
    case CV_MEM_FAIL: return "integrator: CVODE out of memory";
    default: return "integrator: CVODE call failed";
  }
}

/// Adds the solver's counters (steps, right-hand sides, Jacobians, failures) of one run to `stats`.
inline void add_stats(void* mem, Stats& stats) noexcept {
  long v = 0;
  if (CVodeGetNumSteps(mem, &v) == CV_SUCCESS) stats.steps += v;
  if (CVodeGetNumRhsEvals(mem, &v) == CV_SUCCESS) stats.rhs_evals += v;
  if (CVodeGetNumJacEvals(mem, &v) == CV_SUCCESS) stats.jac_evals += v;
  if (CVodeGetNumErrTestFails(mem, &v) == CV_SUCCESS) stats.error_test_fails += v;
  if (CVodeGetNumNonlinSolvConvFails(mem, &v) == CV_SUCCESS) stats.nonlinear_conv_fails += v;
}

inline bool finite_positive(double v) noexcept { return std::isfinite(v) && v > 0.0; }

/// The first broken rule of the tolerances, max_step and method (nullptr when all hold).
inline const char* solver_settings_message(const Tolerances& tol, double max_step,
                                           Method method) noexcept {
  if (!finite_positive(tol.rtol)) return "tolerances: rtol must be finite and > 0";
  if (!finite_positive(tol.atol_position)) {
    return "tolerances: atol_position must be finite and > 0";
  }
  if (!finite_positive(tol.atol_velocity)) {
    return "tolerances: atol_velocity must be finite and > 0";
  }
  if (!finite_positive(tol.atol_mass)) return "tolerances: atol_mass must be finite and > 0";
  if (tol.max_steps <= 0) return "tolerances: max_steps must be > 0";
  if (!std::isfinite(max_step) || max_step < 0.0) return "max_step: must be finite and >= 0";
  if (method != Method::kAdams && method != Method::kBdf) return "method: unknown method";
  return nullptr;
}

}  // namespace cw::reference::support
