#pragma once
/// @file detail/philox.hpp
/// Philox4x32-10, the counter-based random number generator of Salmon, Moraes, Dror and Shaw,
/// "Parallel random numbers: as easy as 1, 2, 3" (SC'11, 2011), sec. 4.2 and Table 2; and the
/// uniform and Gaussian variates the Monte Carlo Pc draws from it (cw/monte_carlo.hpp; its
/// vectorized lanes are in detail/monte_carlo_simd.hpp). No frame, state or units (bits and
/// dimensionless variates).
///
/// Philox4x32 maps a 128-bit counter c = (c0, c1, c2, c3) and a 64-bit key k = (k0, k1) to 128
/// random bits by R = 10 rounds of
///   (hi0, lo0) = M0 * c0,  (hi1, lo1) = M1 * c2          (32 x 32 -> 64-bit products),
///   c' = (hi1 ^ c1 ^ k0,  lo1,  hi0 ^ c3 ^ k1,  lo0),
/// with the key bumped by the Weyl constants (k0 += W0, k1 += W1, mod 2^32) between two rounds;
/// M0 = 0xD2511F53, M1 = 0xCD9E8D57, W0 = 0x9E3779B9 (golden ratio), W1 = 0xBB67AE85 (sqrt 3 - 1).
/// Being a bijection of the counter for each key, every (key, counter) pair is an independent
/// stream position: a sample's variates depend on its own index only, never on which thread,
/// chunk or machine draws them.

#include <cmath>
#include <cstdint>

#include "cw/constants.hpp"

namespace cw {
namespace detail {

inline constexpr std::uint32_t kPhiloxM0 = 0xD2511F53u;
inline constexpr std::uint32_t kPhiloxM1 = 0xCD9E8D57u;
inline constexpr std::uint32_t kPhiloxW0 = 0x9E3779B9u;
inline constexpr std::uint32_t kPhiloxW1 = 0xBB67AE85u;
inline constexpr int kPhiloxRounds = 10;

/// 128 bits: the counter going in, the random words coming out.
struct PhiloxBlock {
  std::uint32_t w[4];
};

/// One Philox round (file comment) on counter c with round key (k0, k1).
constexpr PhiloxBlock philox_round(const PhiloxBlock& c, std::uint32_t k0, std::uint32_t k1) noexcept {
  const std::uint64_t p0 = std::uint64_t(kPhiloxM0) * c.w[0];
  const std::uint64_t p1 = std::uint64_t(kPhiloxM1) * c.w[2];
  const auto hi0 = std::uint32_t(p0 >> 32), lo0 = std::uint32_t(p0);
  const auto hi1 = std::uint32_t(p1 >> 32), lo1 = std::uint32_t(p1);
  return PhiloxBlock{{hi1 ^ c.w[1] ^ k0, lo1, hi0 ^ c.w[3] ^ k1, lo0}};
}

/// Philox4x32-10 of counter c under key (k0, k1) (Salmon et al. 2011).
constexpr PhiloxBlock philox4x32_10(PhiloxBlock c, std::uint32_t k0, std::uint32_t k1) noexcept {
  for (int r = 0; r < kPhiloxRounds; ++r) {
    if (r > 0) {
      k0 += kPhiloxW0;
      k1 += kPhiloxW1;
    }
    c = philox_round(c, k0, k1);
  }
  return c;
}

/// A uniform variate in the open interval (0, 1) from two random words: 53 bits for double
/// (the midpoint of one of 2^53 equal cells), 24 for float (from `hi` only). Never 0 or 1, so
/// log(u) is finite.
template <typename Scalar>
Scalar open_uniform(std::uint32_t hi, std::uint32_t lo) noexcept {
  if constexpr (sizeof(Scalar) >= 8) {
    const std::uint64_t bits = (std::uint64_t(hi) << 21) | (lo >> 11);
    return (Scalar(bits) + Scalar(0.5)) * Scalar(1.0 / 9007199254740992.0);  // 2^-53
  } else {
    (void)lo;
    return (Scalar(hi >> 8) + Scalar(0.5)) * Scalar(1.0 / 16777216.0);  // 2^-24
  }
}

/// Two independent standard normal variates from one Philox block by the Box-Muller transform
/// (Box and Muller 1958): z = sqrt(-2 ln u1) (cos 2 pi u2, sin 2 pi u2), u1 from words 0-1, u2
/// from words 2-3. With 53-bit uniforms the radius reaches sqrt(-2 ln 2^-54) = 8.65 sigma.
/// This is the libm form, the reference of the tests; the Monte Carlo draws the same transform of
/// the same uniforms with its own polynomials (detail::mc_box_muller, detail/monte_carlo_simd.hpp),
/// so that every build and instruction set gives the same bits.
template <typename Scalar>
void box_muller(const PhiloxBlock& b, Scalar& z0, Scalar& z1) noexcept {
  using std::cos;
  using std::log;
  using std::sin;
  using std::sqrt;
  const Scalar u1 = open_uniform<Scalar>(b.w[0], b.w[1]);
  const Scalar u2 = open_uniform<Scalar>(b.w[2], b.w[3]);
  const Scalar radius = sqrt(Scalar(-2) * log(u1));
  const Scalar angle = Scalar(2 * kPi) * u2;
  z0 = radius * cos(angle);
  z1 = radius * sin(angle);
}

}  // namespace detail
}  // namespace cw
