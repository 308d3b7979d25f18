#pragma once
/// @file detail/collision_probability_impl.hpp
/// Internals of cw/collision_probability.hpp: input checks, the principal-axes form of the
/// encounter-plane integral, Foster's quadrature and Chan's series (equations in the public header).

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "cw/detail/adaptive_gk15.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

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

}  // namespace cw
