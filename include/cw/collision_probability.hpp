#pragma once
/// @file collision_probability.hpp
/// Probability of collision (Pc) of a short encounter, in the encounter plane.
///
/// Frame: any Cartesian frame shared by the inputs (RSW for the CW helpers below). Relative state
/// of the secondary with respect to the primary (the sign does not matter). Units: km, km/s, km^2
/// (covariance), km (hard-body radius); any consistent length unit works for the 2D functions.
///
/// Assumptions (the "short encounter"): near the time of closest approach (TCA) the relative
/// motion is rectilinear and the velocity uncertainty negligible, so the relative position is
/// Gaussian, N(r, C) with C the combined (sum of both objects', or relative) 3x3 position
/// covariance, and a collision is the pass of the combined hard-body sphere of radius R through
/// it. Integrating the density along the relative velocity leaves the 2D integral over the
/// hard-body disk in the encounter plane (B-plane) perpendicular to the relative velocity v:
///     Pc = 1 / (2 pi sqrt(det C2)) * Int_{|p - m| <= R} exp(-p^T C2^-1 p / 2) dp,      (F)
/// m the miss vector projected on the plane, C2 = E^T C E the projected covariance, E = [e1 e2]
/// (Foster & Estes 1992, NASA JSC-25898; Chan 2008, "Spacecraft Collision Probability", ch. 3).
///
/// Foster's method evaluates (F) by quadrature. In the principal axes of C2 (sigma_x >= sigma_y,
/// miss (x_m, y_m)), with the disk parametrised by x = x_m + R sin t, |y - y_m| <= R cos t,
/// t in [-pi/2, pi/2], the integral over y is exact:
///     Pc = Int R cos t * phi((x_m + R sin t) / s_x) / s_x * P(|Z - y_m / s_y| <= R cos t / s_y) dt,
/// phi the standard normal density, Z ~ N(0, 1). The substitution removes the square-root end
/// point singularity of the chord; the remaining sharp features (the Gaussian peak, of width
/// ~ s_x / R in t, and the steps of the inner probability at R cos t = |y_m|, width ~ s_y / R) are
/// known in closed form, so the partition starts with break points there, graded geometrically
/// (ratio 8) down to the feature width, and an adaptive Gauss-Kronrod 7-15 rule
/// (detail/adaptive_gk15.hpp) refines it to a relative error estimate eps^(3/4) (1.8e-12 double,
/// 6.4e-6 float). The inner probability avoids the erf cancellation of short intervals (see
/// detail::normal_interval). Where Pc underflows (miss of ~38 sigma in double, ~13 in float) the
/// result is 0, cleanly.
///
/// Chan's method (Chan 1997, AAS 97-173; Chan 2008 ch. 5) replaces the ellipse by the circle of
/// equal area (the "equivalent area" transformation), after which (F) is a Rician integral with
/// the convergent series
///     Pc = exp(-v/2) sum_{m>=0} (v/2)^m / m! [1 - exp(-u/2) sum_{k=0}^m (u/2)^k / k!],
///     u = R^2 / (s_x s_y),   v = x_m^2 / s_x^2 + y_m^2 / s_y^2,                       (C)
/// i.e. Pc = P(K > M) for independent Poisson K (mean u/2) and M (mean v/2). It is exact for an
/// isotropic covariance and a good approximation when R is small against s_y; it is NOT for
/// elongated covariances with R ~ s_y (Alfano's case 5: Chan 1.7e-202, true 0.044). The terms
/// are summed in log space, so tiny results do not underflow early.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "cw/detail/adaptive_gk15.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Which evaluation of the 2D encounter-plane integral (F).
enum class PcMethod {
  kFoster,  ///< adaptive quadrature of the exact 2D integral (default)
  kChan,    ///< Chan's equivalent-area series (C): approximate, see the file comment
};

/// The encounter plane at TCA: orthonormal basis (e1 along the projected miss, e2 = e3 x e1,
/// e3 along the relative velocity), the 2D miss vector (|m|, 0) and the projected covariance.
template <typename Scalar>
struct EncounterPlane {
  Vec3<Scalar> e1, e2, e3;
  Vec2<Scalar> miss;
  Mat2<Scalar> cov;
};

namespace detail {

template <typename Scalar>
bool finite_all(const Scalar* p, int count) noexcept {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(p[i])) return false;
  }
  return true;
}

/// Symmetric up to the input rule |C_ij - C_ji| <= sqrt(eps) max|C| (a covariance read from text
/// is symmetric to its printed digits, e.g. CARA's test covariances differ in the 15th digit).
template <typename Mat>
bool symmetric(const Mat& c) noexcept {
  using Scalar = typename Mat::Scalar;
  const Scalar scale = c.cwiseAbs().maxCoeff();
  return (c - c.transpose()).cwiseAbs().maxCoeff() <=
         std::sqrt(std::numeric_limits<Scalar>::epsilon()) * scale;
}

/// Positive semi-definite (symmetric part) up to rounding: smallest eigenvalue >= -n eps max|eig|.
template <typename Mat>
bool positive_semidefinite(const Mat& c) noexcept {
  using Scalar = typename Mat::Scalar;
  const Mat sym = (c + c.transpose()) / Scalar(2);
  Eigen::SelfAdjointEigenSolver<Mat> eig(sym, Eigen::EigenvaluesOnly);
  const auto& ev = eig.eigenvalues();
  const Scalar scale = ev.cwiseAbs().maxCoeff();
  return ev.minCoeff() >= -Scalar(Mat::RowsAtCompileTime) *
                              std::numeric_limits<Scalar>::epsilon() * scale;
}

/// a d - b^2 with one rounding error (Kahan's fma trick): an elongated covariance has
/// a d ~ b^2, and the plain difference would lose log10(a d / det) digits of the minor variance.
template <typename Scalar>
Scalar det_sym2(Scalar a, Scalar d, Scalar b) noexcept {
  const Scalar w = b * b;
  const Scalar round_off = std::fma(-b, b, w);  // w - b^2, exactly
  return std::fma(a, d, -w) + round_off;
}

/// P(|Z - m| <= d) for Z ~ N(0, 1), d >= 0, without the cancellation of erf(m+d) - erf(m-d)
/// for short intervals: there, 2 phi(m) Int_0^d exp(-t^2/2) cosh(m t) dt by 7-point Gauss-Legendre
/// (with d (1 + |m|) <= 1 its error is below 1e-19 relative: (n!)^4 / ((2n+1) ((2n)!)^3) = 6.5e-20
/// for n = 7 times d^15 (1+|m|)^14 max|f^(14)| / f; Davis & Rabinowitz 1984, eq. 2.7.12).
template <typename Scalar>
Scalar normal_interval(Scalar m, Scalar d) noexcept {
  m = std::abs(m);
  const Scalar inv_sqrt2 = Scalar(0.707106781186547524400844362104849L);
  if (d * (Scalar(1) + m) <= Scalar(1)) {
    const Scalar half = d / Scalar(2);
    Scalar sum = Scalar(0);
    for (int i = 1; i < 8; i += 2) {  // Gauss nodes of the 7-15 pair: kXk[1], [3], [5], [7]
      const Scalar w = Scalar(kWg[i / 2]);
      const Scalar tp = half * (Scalar(1) + Scalar(kXk[i]));
      const Scalar tm = half * (Scalar(1) - Scalar(kXk[i]));
      const Scalar fp = std::exp(-tp * tp / Scalar(2)) * std::cosh(m * tp);
      sum += i == 7 ? w * fp : w * (fp + std::exp(-tm * tm / Scalar(2)) * std::cosh(m * tm));
    }
    const Scalar phi_m =
        Scalar(0.398942280401432677939946059934382L) * std::exp(-m * m / Scalar(2));
    return Scalar(2) * phi_m * half * sum;
  }
  const Scalar lo = m - d;
  const Scalar hi = m + d;
  if (lo >= Scalar(0)) {
    return (std::erfc(lo * inv_sqrt2) - std::erfc(hi * inv_sqrt2)) / Scalar(2);
  }
  return Scalar(1) - (std::erfc(-lo * inv_sqrt2) + std::erfc(hi * inv_sqrt2)) / Scalar(2);
}

/// Principal axes of a 2x2 covariance: variances var_x >= var_y > 0 and the miss in those axes.
template <typename Scalar>
struct PrincipalMiss {
  Scalar sx, sy, xm, ym;
};

template <typename Scalar>
PrincipalMiss<Scalar> principal_miss(const Vec2<Scalar>& miss, const Mat2<Scalar>& c) noexcept {
  const Scalar a = c(0, 0), b = (c(0, 1) + c(1, 0)) / Scalar(2), d = c(1, 1);
  const Scalar l1 = (a + d) / Scalar(2) + std::hypot((a - d) / Scalar(2), b);
  const Scalar l2 = det_sym2(a, d, b) / l1;  // det / l1: no cancellation for elongated ellipses
  Vec2<Scalar> e = a >= d ? Vec2<Scalar>(l1 - d, b) : Vec2<Scalar>(b, l1 - a);
  const Scalar en = e.norm();
  e = en > Scalar(0) ? Vec2<Scalar>(e / en) : Vec2<Scalar>(Scalar(1), Scalar(0));
  PrincipalMiss<Scalar> p;
  p.sx = std::sqrt(l1);
  p.sy = std::sqrt(l2);
  p.xm = e(0) * miss(0) + e(1) * miss(1);
  p.ym = -e(1) * miss(0) + e(0) * miss(1);
  return p;
}

template <typename Scalar>
Error check_2d(const Vec2<Scalar>& miss, const Mat2<Scalar>& cov, Scalar hbr) noexcept {
  if (!finite_all(miss.data(), 2)) {
    return {Status::kInvalidArgument, "miss: miss vector must be finite"};
  }
  if (!finite_all(cov.data(), 4) || !symmetric(cov)) {
    return {Status::kInvalidArgument, "cov: covariance must be finite and symmetric"};
  }
  const Scalar b = (cov(0, 1) + cov(1, 0)) / Scalar(2);
  if (!(cov(0, 0) > Scalar(0) && cov(1, 1) > Scalar(0) &&
        det_sym2(cov(0, 0), cov(1, 1), b) > Scalar(0))) {
    return {Status::kInvalidArgument, "cov: encounter-plane covariance must be positive definite"};
  }
  if (!(std::isfinite(hbr) && hbr > Scalar(0))) {
    return {Status::kInvalidArgument, "hbr: hard-body radius must be finite and > 0"};
  }
  return {};
}

/// Adds the break point c and graded points c +- w 8^k (k >= 0) inside (lo, hi).
template <typename Scalar>
void add_graded(Scalar* pts, std::size_t& count, std::size_t capacity, Scalar c, Scalar w,
                Scalar lo, Scalar hi) noexcept {
  if (count < capacity && c > lo && c < hi) pts[count++] = c;
  for (Scalar d = w; d < hi - lo && count + 2 <= capacity; d *= Scalar(8)) {
    if (c - d > lo) pts[count++] = c - d;
    if (c + d < hi) pts[count++] = c + d;
  }
}

template <typename Scalar>
void sort_points(Scalar* pts, std::size_t count) noexcept {
  for (std::size_t i = 1; i < count; ++i) {
    const Scalar v = pts[i];
    std::size_t j = i;
    for (; j > 0 && pts[j - 1] > v; --j) pts[j] = pts[j - 1];
    pts[j] = v;
  }
}

/// Foster's integral in principal axes, with the quadrature's error estimate.
template <typename Scalar>
Quadrature<Scalar> foster_principal(const PrincipalMiss<Scalar>& p, Scalar hbr) noexcept {
  constexpr Scalar kHalfPi = Scalar(1.57079632679489661923132169163975L);
  constexpr Scalar kInvSqrt2Pi = Scalar(0.398942280401432677939946059934382L);
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar r = hbr;
  const auto integrand = [&](Scalar t) noexcept {
    const Scalar h = r * std::cos(t);
    const Scalar x = (p.xm + r * std::sin(t)) / p.sx;
    return h * kInvSqrt2Pi / p.sx * std::exp(-x * x / Scalar(2)) *
           normal_interval(p.ym / p.sy, h / p.sy);
  };
  constexpr std::size_t kMaxPoints = 192;
  Scalar pts[kMaxPoints];
  std::size_t count = 0;
  pts[count++] = -kHalfPi;
  pts[count++] = kHalfPi;
  const auto width = [&](Scalar s) noexcept {
    return std::max(Scalar(4) * eps, std::min(Scalar(1), s / r));
  };
  const Scalar xr = std::max(Scalar(-1), std::min(Scalar(1), -p.xm / r));
  add_graded(pts, count, kMaxPoints, std::asin(xr), width(p.sx), -kHalfPi, kHalfPi);
  add_graded(pts, count, kMaxPoints, Scalar(0), width(p.sy), -kHalfPi, kHalfPi);
  if (std::abs(p.ym) < r) {
    const Scalar ts = std::acos(std::abs(p.ym) / r);
    add_graded(pts, count, kMaxPoints, ts, width(p.sy), -kHalfPi, kHalfPi);
    add_graded(pts, count, kMaxPoints, -ts, width(p.sy), -kHalfPi, kHalfPi);
  }
  sort_points(pts, count);
  const Scalar rtol = std::pow(eps, Scalar(0.75));
  Quadrature<Scalar> q = integrate_adaptive<512>(integrand, pts, count, rtol);
  q.value = std::max(Scalar(0), std::min(Scalar(1), q.value));
  return q;
}

/// log P(K > m) for K ~ Poisson(lambda): the tail series when m + 1 > lambda, else log(1 - CDF)
/// with the CDF accumulated by the caller. Adds the terms it used to *work.
template <typename Scalar>
Scalar log_poisson_upper(long m, Scalar lambda, Scalar log_lambda, Scalar cdf,
                         long* work) noexcept {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  if (Scalar(m + 1) > lambda) {
    // P(K >= m+1) = p(m+1) (1 + lambda/(m+2) + lambda^2/((m+2)(m+3)) + ...)
    Scalar sum = Scalar(1), term = Scalar(1);
    for (long j = m + 2; term > eps * sum; ++j) {
      term *= lambda / Scalar(j);
      sum += term;
      ++*work;
    }
    const Scalar log_p = -lambda + Scalar(m + 1) * log_lambda - std::lgamma(Scalar(m + 2));
    return log_p + std::log(sum);
  }
  return std::log1p(-cdf);
}

/// Chan's series (C) in principal axes. Fails if its term budget is exhausted.
template <typename Scalar>
Result<Scalar> chan_principal(const PrincipalMiss<Scalar>& p, Scalar hbr) noexcept {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar lk = hbr * hbr / (Scalar(2) * p.sx * p.sy);  // u / 2
  const Scalar lm = (p.xm * p.xm / (p.sx * p.sx) + p.ym * p.ym / (p.sy * p.sy)) / Scalar(2);
  if (lm == Scalar(0)) return Result<Scalar>::success(-std::expm1(-lk));
  // Chernoff: P(K > M) <= E e^{s(K - M)} = exp(-(sqrt(lm) - sqrt(lk))^2) at the best s (lm > lk).
  // Below the smallest subnormal the series would only sum underflowed terms: the answer is 0.
  const Scalar gap = std::sqrt(lm) - std::sqrt(lk);
  if (!(lk > Scalar(0)) ||
      (gap > Scalar(0) && -gap * gap < std::log(std::numeric_limits<Scalar>::denorm_min()))) {
    return Result<Scalar>::success(Scalar(0));
  }
  const Scalar log_lk = std::log(lk), log_lm = std::log(lm);
  const long budget = std::isfinite(lk) ? 20000000L : 0L;  // HBR/sigma > 1e154: out of reach
  long work = 0;
  Scalar cdf_k = Scalar(0);           // P(K <= m), used while m + 1 <= lambda_K
  Scalar log_pk = -lk;                // log P(K = m)
  Scalar log_pm = -lm;                // log P(M = m)
  Scalar top = -std::numeric_limits<Scalar>::infinity(), scaled = Scalar(0);  // sum = e^top scaled
  for (long m = 0; work < budget; ++m, ++work) {
    if (m > 0) {
      log_pk += log_lk - std::log(Scalar(m));
      log_pm += log_lm - std::log(Scalar(m));
    }
    cdf_k += std::exp(log_pk);
    const Scalar log_term = log_pm + log_poisson_upper(m, lk, log_lk, cdf_k, &work);
    if (log_term > top) {
      scaled = scaled * std::exp(top - log_term) + Scalar(1);
      top = log_term;
    } else {
      scaled += std::exp(log_term - top);
    }
    // P(K > m) never grows with m and P(M = m+1) / P(M = m) = lambda_M / (m+1), so once that
    // ratio is below 1 the rest of the series is at most term * ratio / (1 - ratio).
    const Scalar ratio = lm / Scalar(m + 1);
    if (ratio < Scalar(1) &&
        log_term - std::log1p(-ratio) < top + std::log(scaled) + std::log(eps / Scalar(4))) {
      const Scalar pc = std::exp(top) * scaled;
      return Result<Scalar>::success(std::max(Scalar(0), std::min(Scalar(1), pc)));
    }
  }
  return Result<Scalar>::failure(Status::kInvalidArgument,
                                 "method: Chan's series exceeded its term budget (HBR or miss far "
                                 "beyond the covariance); use Foster's method");
}

}  // namespace detail

/// Pc of the 2D encounter-plane integral (F): miss vector and 2x2 covariance in any orthonormal
/// basis of the plane, hard-body radius hbr > 0, by Foster's quadrature or Chan's series.
template <typename Scalar>
Result<Scalar> collision_probability_2d(const Vec2<Scalar>& miss, const Mat2<Scalar>& cov,
                                        Scalar hbr, PcMethod method = PcMethod::kFoster) noexcept {
  const Error e = detail::check_2d(miss, cov, hbr);
  if (!e.ok()) return Result<Scalar>::failure(e.status, e.message);
  const detail::PrincipalMiss<Scalar> p = detail::principal_miss(miss, cov);
  if (!(p.sy > Scalar(0))) {
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "cov: encounter-plane covariance must be positive definite");
  }
  if (method == PcMethod::kChan) return detail::chan_principal(p, hbr);
  return Result<Scalar>::success(detail::foster_principal(p, hbr).value);
}

/// The encounter plane at TCA from the relative position r and velocity v and the combined 3x3
/// position covariance (short-encounter assumption). The component of r along v is dropped (the
/// rectilinear pass), so r need not be exactly at TCA. Fails on non-finite input, v = 0, a
/// non-symmetric or indefinite cov, or a covariance singular in the plane.
template <typename Scalar>
Result<EncounterPlane<Scalar>> encounter_plane(const Vec3<Scalar>& r, const Vec3<Scalar>& v,
                                               const Mat3<Scalar>& cov) noexcept {
  using R = Result<EncounterPlane<Scalar>>;
  if (!detail::finite_all(r.data(), 3)) {
    return R::failure(Status::kInvalidArgument, "r: relative position must be finite");
  }
  const Scalar speed = v.norm();
  if (!detail::finite_all(v.data(), 3) || !(speed > Scalar(0)) || !std::isfinite(speed)) {
    return R::failure(Status::kInvalidArgument, "v: relative velocity must be finite and non-zero");
  }
  if (!detail::finite_all(cov.data(), 9) || !detail::symmetric(cov)) {
    return R::failure(Status::kInvalidArgument, "cov: covariance must be finite and symmetric");
  }
  if (!detail::positive_semidefinite(cov)) {
    return R::failure(Status::kInvalidArgument, "cov: covariance must be positive semi-definite");
  }
  EncounterPlane<Scalar> ep;
  ep.e3 = v / speed;
  const Vec3<Scalar> m = r - ep.e3 * ep.e3.dot(r);
  const Scalar miss = m.norm();
  if (miss > Scalar(0)) {
    ep.e1 = m / miss;
  } else {  // head-on: any direction in the plane; take the axis least aligned with v
    Eigen::Index k = 0;
    ep.e3.cwiseAbs().minCoeff(&k);
    const Vec3<Scalar> axis = Vec3<Scalar>::Unit(k);
    ep.e1 = (axis - ep.e3 * ep.e3.dot(axis)).normalized();
  }
  ep.e2 = ep.e3.cross(ep.e1);
  ep.miss = Vec2<Scalar>(miss, Scalar(0));
  Eigen::Matrix<Scalar, 3, 2> basis;
  basis << ep.e1, ep.e2;
  const Mat3<Scalar> sym = (cov + cov.transpose()) / Scalar(2);
  ep.cov = basis.transpose() * sym * basis;
  const Scalar b = ep.cov(0, 1);
  ep.cov(1, 0) = b;
  if (!(ep.cov(0, 0) > Scalar(0) && ep.cov(1, 1) > Scalar(0) &&
        detail::det_sym2(ep.cov(0, 0), ep.cov(1, 1), b) > Scalar(0))) {
    return R::failure(Status::kInvalidArgument,
                      "cov: covariance projected on the encounter plane must be positive definite");
  }
  return R::success(ep);
}

/// Pc of a short encounter: relative position r (km) and velocity v (km/s) at TCA, combined 3x3
/// position covariance cov (km^2: the sum of both objects' covariances, or the relative one),
/// combined hard-body radius hbr (km, the sum of both radii).
template <typename Scalar>
Result<Scalar> collision_probability(const Vec3<Scalar>& r, const Vec3<Scalar>& v,
                                     const Mat3<Scalar>& cov, Scalar hbr,
                                     PcMethod method = PcMethod::kFoster) noexcept {
  const Result<EncounterPlane<Scalar>> ep = encounter_plane(r, v, cov);
  if (!ep.ok()) return Result<Scalar>::failure(ep.status, ep.message);
  return collision_probability_2d(ep.value.miss, ep.value.cov, hbr, method);
}

/// Pc at a given time of closest approach of a CW relative trajectory: the relative state x0
/// (RSW, km, km/s) and its 6x6 covariance p0 at t = 0 are propagated with the CW STM to t_ca,
/// x = Phi x0 and P = Phi p0 Phi^T (exact for linear dynamics), and the short-encounter Pc is
/// evaluated with r, v = x and the position block of P.
template <typename Scalar>
Result<Scalar> collision_probability_cw(const Vec6<Scalar>& x0, const Mat6<Scalar>& p0, Scalar n,
                                        Scalar t_ca, Scalar hbr,
                                        PcMethod method = PcMethod::kFoster) noexcept {
  if (!detail::finite_all(x0.data(), 6)) {
    return Result<Scalar>::failure(Status::kInvalidArgument, "x0: relative state must be finite");
  }
  if (!(std::isfinite(n) && n > Scalar(0))) {
    return Result<Scalar>::failure(Status::kInvalidArgument, "n: mean motion must be finite and > 0");
  }
  if (!std::isfinite(t_ca)) {
    return Result<Scalar>::failure(Status::kInvalidArgument, "t_ca: time of closest approach must be finite");
  }
  if (!detail::finite_all(p0.data(), 36) || !detail::symmetric(p0) ||
      !detail::positive_semidefinite(p0)) {
    return Result<Scalar>::failure(
        Status::kInvalidArgument,
        "P0: relative covariance must be finite, symmetric and positive semi-definite");
  }
  const Mat6<Scalar> phi = stm(n, t_ca);
  const Vec6<Scalar> x = phi * x0;
  const Mat6<Scalar> p = phi * p0 * phi.transpose();
  return collision_probability<Scalar>(x.template head<3>(), x.template tail<3>(),
                                       p.template topLeftCorner<3, 3>(), hbr, method);
}

}  // namespace cw
