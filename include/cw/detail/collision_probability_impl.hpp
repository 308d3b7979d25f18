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

/// A sine s = N / r in [-1, 1] with its complements 1 - s and 1 + s formed from r - N and r + N,
/// so that they keep their relative precision at the disk's edges, where s rounds to +-1.
template <typename Scalar>
struct EdgeSine {
  Scalar s, om, op;  ///< s, 1 - s, 1 + s
  Scalar cos() const noexcept { return std::sqrt(om * op); }
};

/// The sine (r - N, r + N given) clamped to [-1, 1]; `clamped` tells whether it was outside.
template <typename Scalar>
EdgeSine<Scalar> edge_sine(Scalar n, Scalar r_minus_n, Scalar r_plus_n, Scalar r,
                           bool* clamped) noexcept {
  *clamped = true;
  if (r_minus_n <= Scalar(0)) return {Scalar(1), Scalar(0), Scalar(2)};
  if (r_plus_n <= Scalar(0)) return {Scalar(-1), Scalar(2), Scalar(0)};
  *clamped = false;
  return {n / r, r_minus_n / r, r_plus_n / r};
}

/// asin(a) - asin(b), given d = a - b exactly (it may be far below the spacing of a and b):
/// sin(A - B) = a cos B - b cos A = d (a + b) / (a cos B + b cos A), the second form where a and
/// b have one sign (no cancellation either way).
template <typename Scalar>
Scalar asin_difference(const EdgeSine<Scalar>& a, const EdgeSine<Scalar>& b, Scalar d) noexcept {
  if (d == Scalar(0)) return Scalar(0);
  const Scalar ca = a.cos(), cb = b.cos();
  const Scalar sin_d = a.s * b.s > Scalar(0) ? d * (a.s + b.s) / (a.s * cb + b.s * ca)
                                             : a.s * cb - b.s * ca;
  return std::atan2(sin_d, ca * cb + a.s * b.s);
}

/// True when the disk certainly holds all of the distribution but a mass that rounds away:
/// 1 - Pc is the Gaussian mass outside the disk, which contains the disk of radius
/// d = hbr - |miss| about the mean; with |p|^2 <= sx^2 (z1^2 + z2^2) in principal axes that mass is
/// at most P(sx^2 chi2_2 > d^2) = exp(-d^2 / (2 sx^2)). The floating-point numbers below 1 are
/// eps/2 apart, so 1 - c rounds to 1 for c <= eps/4; the test asks for c <= eps/8, i.e.
///     d >= k sx,   k = sqrt(2 ln(8 / eps)) = 8.7319 (double), 6.0036 (float),
/// the factor 2 a margin for the rounding of k sx (a few ulps: exp(-k^2/2) moves by 1e-13
/// relative). d is lowered by 2 eps hbr, the most that forming hbr - |miss| can round it up.
template <typename Scalar>
bool disk_swallows(const PrincipalMiss<Scalar>& p, Scalar hbr) noexcept {
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar k = std::sqrt(Scalar(2) * std::log(Scalar(8) / eps));
  const Scalar d = hbr - std::hypot(p.xm, p.ym) - Scalar(2) * eps * hbr;
  return d >= k * p.sx;
}

/// Foster's integral in principal axes, with the quadrature's error estimate (exactly 1, with a
/// zero estimate, where disk_swallows: the quadrature's rounding would leave it an ulp or two low).
///
/// Pc = Int h(t) phi(X(t) / sx) / sx P(|Z - ym/sy| <= h(t)/sy) dt over t in [-pi/2, pi/2], with
/// the disk's boundary X(t) = xm + r sin t, chord half-height h(t) = r cos t (dX = h dt). The
/// Gaussian in X is resolved by integrating over tau = t - t0 around its peak t0 = asin(-xm/r):
/// X = (xm + r s0) + r (c0 sin tau - 2 s0 sin^2(tau/2)), h = r (c0 cos tau - s0 sin tau) with
/// s0 = sin t0, c0 = cos t0, exact near tau = 0 however narrow the peak is (its width in t is
/// sx / r: below the spacing of t for r / sx > 1e16, where t itself lost it and Pc came out 0.34
/// instead of 1). Only the window |X| <= L sx is integrated, L = sqrt(-2 ln(denorm_min)) + 2:
/// beyond it phi underflows, and what is cut is below e^-78 of what is kept. The window's ends
/// and c0 come from r -+ (X - xm), so they hold at the disk's edge too (EdgeSine).
template <typename Scalar>
Quadrature<Scalar> foster_principal(const PrincipalMiss<Scalar>& p, Scalar hbr) noexcept {
  constexpr Scalar kInvSqrt2Pi = Scalar(0.398942280401432677939946059934382L);
  if (disk_swallows(p, hbr)) return {Scalar(1), Scalar(0), true};
  const Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar r = hbr;
  const Scalar u = -p.xm;  // r sin t0 before clamping
  const Scalar big_l =
      std::sqrt(-Scalar(2) * std::log(std::numeric_limits<Scalar>::denorm_min())) + Scalar(2);
  const Scalar reach = big_l * p.sx;
  if (!(r - u + reach > Scalar(0) && r + u + reach > Scalar(0))) return {Scalar(0), Scalar(0)};
  bool out0 = false, out_hi = false, out_lo = false;
  const EdgeSine<Scalar> e0 = edge_sine(u, r - u, r + u, r, &out0);
  const EdgeSine<Scalar> e_hi = edge_sine(u + reach, (r - u) - reach, (r + u) + reach, r, &out_hi);
  const EdgeSine<Scalar> e_lo = edge_sine(u - reach, (r - u) + reach, (r + u) - reach, r, &out_lo);
  const Scalar delta = reach / r;  // the window's half-width in sin t
  // a_hi - s0 and a_lo - s0, each from the complements that are exact where it matters
  const Scalar d_hi = !out_hi && !out0 ? delta : out_hi ? e0.om : e_hi.op;
  const Scalar d_lo = !out_lo && !out0 ? -delta : out_lo ? -e0.op : -e_lo.om;
  const Scalar s0 = e0.s, c0 = e0.cos(), t0 = std::asin(s0);
  const Scalar offset = out0 ? p.xm + r * s0 : Scalar(0);
  const Scalar lo = asin_difference(e_lo, e0, d_lo), hi = asin_difference(e_hi, e0, d_hi);
  if (!(hi > lo)) return {Scalar(0), Scalar(0)};
  // Integrated over v = tau / w, w = hi - lo: the integrand w h / sx phi stays O(L) however
  // large r / sx is (h / sx alone overflows for r / sx > 1e308).
  const Scalar w = hi - lo;
  const auto integrand = [&](Scalar v) noexcept {
    const Scalar tau = v * w;
    const Scalar st = std::sin(tau), sh = std::sin(tau / Scalar(2));
    const Scalar h = std::max(Scalar(0), r * (c0 * std::cos(tau) - s0 * st));
    const Scalar x = (offset + r * (c0 * st - Scalar(2) * s0 * sh * sh)) / p.sx;
    return (w * h) / p.sx * kInvSqrt2Pi * std::exp(-x * x / Scalar(2)) *
           normal_interval(p.ym / p.sy, h / p.sy);
  };
  constexpr std::size_t kMaxPoints = 192;
  Scalar pts[kMaxPoints];
  std::size_t count = 0;
  pts[count++] = lo;
  pts[count++] = hi;
  const Scalar tiny = std::numeric_limits<Scalar>::min();
  // Peak widths: the Gaussian in X (at most 2 L per window, whether X is linear or quadratic in
  // tau there), the y edges (dh = r dt); never below the spacing of the point graded around.
  const auto width = [&](Scalar s, Scalar c) noexcept {
    return std::max(std::max(tiny, Scalar(4) * eps * std::abs(c)), std::min(Scalar(1), s));
  };
  add_graded(pts, count, kMaxPoints, Scalar(0), width((hi - lo) / (Scalar(2) * big_l), Scalar(0)),
             lo, hi);
  add_graded(pts, count, kMaxPoints, -t0, width(p.sy / r, t0), lo, hi);
  if (std::abs(p.ym) < r) {
    const Scalar ts = std::acos(std::abs(p.ym) / r);
    add_graded(pts, count, kMaxPoints, ts - t0, width(p.sy / r, ts), lo, hi);
    add_graded(pts, count, kMaxPoints, -ts - t0, width(p.sy / r, ts), lo, hi);
  }
  sort_points(pts, count);
  for (std::size_t i = 0; i < count; ++i) pts[i] /= w;
  const Scalar rtol = std::pow(eps, Scalar(0.75));
  Quadrature<Scalar> qd = integrate_adaptive<512>(integrand, pts, count, rtol);
  qd.value = std::max(Scalar(0), std::min(Scalar(1), qd.value));
  return qd;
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
  // Chernoff: P(K > M) <= E e^{s(K - M)} = exp(-(sqrt(lm) - sqrt(lk))^2) at the best s (lm > lk),
  // and P(K <= M) = 1 - Pc has the same bound (lk > lm). Beyond the smallest subnormal the series
  // would only sum underflowed terms: Pc = 0; below eps / 4 of the complement: Pc = 1 (the disk
  // far larger than the covariance around the miss; lk overflows there for hbr / sigma > 1e154).
  // The square roots are formed without the squares, which overflow first.
  const Scalar root2 = Scalar(1.41421356237309504880168872420969808L);
  const Scalar gap = std::hypot(p.xm / p.sx, p.ym / p.sy) / root2 -
                     hbr / (root2 * std::sqrt(p.sx) * std::sqrt(p.sy));
  if (!(lk > Scalar(0)) ||
      (gap > Scalar(0) && -gap * gap < std::log(std::numeric_limits<Scalar>::denorm_min()))) {
    return Result<Scalar>::success(Scalar(0));
  }
  if (gap < Scalar(0) && -gap * gap < std::log(eps / Scalar(4))) {
    return Result<Scalar>::success(Scalar(1));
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
