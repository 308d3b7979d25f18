#pragma once
/// @file binomial_interval.hpp
/// Confidence interval of a Monte Carlo probability (cw/monte_carlo.hpp): the Clopper-Pearson
/// ("exact") interval of a binomial proportion, and the sample count that reaches a requested
/// relative precision. No frame or units (counts and probabilities).
///
/// With k hits in N samples and confidence 1 - alpha, Clopper and Pearson (Biometrika 26, 1934)
/// take the p whose binomial tails reach alpha / 2:
///   low  = B^-1(alpha / 2;     k,     N - k + 1)   (0 when k = 0),
///   high = B^-1(1 - alpha / 2; k + 1, N - k)       (1 when k = N),
/// B^-1(q; a, b) the q-quantile of the beta distribution (cw/detail/incomplete_beta.hpp). The
/// interval covers the true p with probability at least 1 - alpha for every p and N (it is
/// conservative), which is what a Pc threshold decision needs. Double precision throughout: the
/// counts reach 2^64, far beyond float's 2^24.

#include <cmath>
#include <cstdint>

#include "cw/detail/incomplete_beta.hpp"
#include "cw/status.hpp"

namespace cw {

/// A proportion and its confidence interval.
struct BinomialInterval {
  double estimate = 0.0;  ///< k / N
  double low = 0.0;
  double high = 1.0;
};

namespace detail {

/// The interval for a real hit count k in [0, N] (the quantiles accept real shape parameters).
inline BinomialInterval clopper_pearson_real(double k, double samples, double confidence) noexcept {
  const double tail = (1.0 - confidence) / 2.0;
  BinomialInterval out;
  out.estimate = k / samples;
  out.low = k > 0.0 ? inverse_incomplete_beta(k, samples - k + 1.0, tail, false) : 0.0;
  out.high = k < samples ? inverse_incomplete_beta(k + 1.0, samples - k, tail, true) : 1.0;
  return out;
}

inline Error check_confidence(double confidence) noexcept {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    return {Status::kInvalidArgument, "confidence: must be in (0, 1)"};
  }
  return {};
}

}  // namespace detail

/// Clopper-Pearson interval of `hits` successes in `samples` trials at `confidence` (e.g. 0.999).
/// Fails (kInvalidArgument) on samples = 0, hits > samples or a confidence outside (0, 1).
inline Result<BinomialInterval> clopper_pearson(std::uint64_t hits, std::uint64_t samples,
                                                double confidence = 0.999) noexcept {
  using R = Result<BinomialInterval>;
  if (samples == 0) return R::failure(Status::kInvalidArgument, "samples: must be > 0");
  if (hits > samples) return R::failure(Status::kInvalidArgument, "hits: must be <= samples");
  if (const Error e = detail::check_confidence(confidence); !e.ok()) return R::failure(e.status, e.message);
  return R::success(detail::clopper_pearson_real(double(hits), double(samples), confidence));
}

/// Fewest samples N for which the Clopper-Pearson interval of a Pc near `pc`, with the expected
/// pc N hits, lies within pc (1 -+ relative) at `confidence`: max(high - pc, pc - low) <=
/// relative pc. Found by bisection on N (the interval's width falls monotonically with N at a fixed
/// proportion). For small pc it is close to the normal-theory z^2 (1 - pc) / (pc relative^2).
/// Fails (kInvalidArgument) on pc outside (0, 1), relative outside (0, 1), a bad confidence, or
/// an answer above 1e18 samples.
inline Result<std::uint64_t> samples_for_precision(double pc, double relative,
                                                   double confidence = 0.999) noexcept {
  using R = Result<std::uint64_t>;
  if (!(pc > 0.0 && pc < 1.0)) return R::failure(Status::kInvalidArgument, "pc: must be in (0, 1)");
  if (!(relative > 0.0 && relative < 1.0)) {
    return R::failure(Status::kInvalidArgument, "relative: must be in (0, 1)");
  }
  if (const Error e = detail::check_confidence(confidence); !e.ok()) return R::failure(e.status, e.message);
  auto precise = [&](double n) {
    const BinomialInterval ci = detail::clopper_pearson_real(pc * n, n, confidence);
    const double half = std::fmax(ci.high - pc, pc - ci.low);
    return half <= relative * pc;
  };
  constexpr double kMaxSamples = 1e18;
  double lo = 1.0, hi = 2.0;
  while (!precise(hi)) {
    lo = hi;
    hi *= 2.0;
    if (hi > kMaxSamples) {
      return R::failure(Status::kInvalidArgument,
                        "relative: needs more than 1e18 samples at this pc and confidence");
    }
  }
  while (hi - lo > 1.0) {
    const double mid = std::floor((lo + hi) / 2.0);
    if (precise(mid)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return R::success(std::uint64_t(hi));
}

}  // namespace cw
