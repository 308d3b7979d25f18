#pragma once
/// @file detail/monte_carlo_simd.hpp
/// The block kernel of the Monte Carlo Pc on a coast (cw/monte_carlo.hpp): draws and screens
/// kMcLanes samples at a time in structure-of-arrays form, with plain loops over the lanes that the
/// compiler vectorizes. The same source is compiled at the user's flags (the header-only
/// cw::monte_carlo_count) and once per instruction set in src/simd/monte_carlo_*.cpp
/// (cw::simd::monte_carlo_count); every operation is a correctly rounded IEEE operation on one lane
/// (no libm call in the draw, no fused multiply-add: those files build with -ffp-contract=off), so
/// every build and level gives the same bits per sample.
///
/// Frame: RSW; state [x, y, z, vx, vy, vz] at t = 0. Units: km, s, km/s, rad/s; phases rad.
///
/// Everything here is a template on a tag type: each instruction set's file instantiates it with
/// its own tag, so no inline function compiled with wider instructions is shared with the baseline
/// build (the linker would keep only one copy). Nothing from Eigen or the rest of cw is called.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

namespace cw {
namespace detail {

/// Samples per block (one AVX-512 vector of Philox words).
inline constexpr int kMcLanes = 16;
/// Most samples one screen_chunk call takes (its list of undecided samples is this long).
inline constexpr std::size_t kMcChunk = 1024;

/// Everything the block kernel reads: the encounter in plain arrays (built by coast_kernel in
/// cw/monte_carlo.hpp).
template <typename Scalar>
struct CoastKernel {
  Scalar x0[6];                 ///< mean state (km, km/s)
  Scalar factor[36];            ///< F row-major, F F^T = covariance
  Scalar n;                     ///< mean motion (rad/s)
  Scalar hbr;                   ///< hard-body radius (km)
  Scalar tau0, tau1, step;      ///< window in phase, piece width (rad)
  long count;                   ///< pieces
  const Scalar* cos_mid;        ///< cos of the piece centres (the first `tabulated` pieces)
  const Scalar* sin_mid;
  long tabulated;
  std::uint32_t k0, k1;         ///< Philox key: the seed
};

#if defined(__AVX2__)
/// The high and low 32-bit halves of m * v on every 32-bit lane (even lanes from one 32 x 32 ->
/// 64-bit multiply, odd ones from another).
template <typename Tag>
inline void mc_mul_hi_lo(__m256i v, __m256i m, __m256i& hi, __m256i& lo) noexcept {
  const __m256i even = _mm256_mul_epu32(v, m);
  const __m256i odd = _mm256_mul_epu32(_mm256_srli_epi64(v, 32), m);
  lo = _mm256_blend_epi32(even, _mm256_slli_epi64(odd, 32), 0xAA);
  hi = _mm256_blend_epi32(_mm256_srli_epi64(even, 32), odd, 0xAA);
}
#endif
#if defined(__AVX512F__)
template <typename Tag>
inline void mc_mul_hi_lo(__m512i v, __m512i m, __m512i& hi, __m512i& lo) noexcept {
  const __m512i even = _mm512_mul_epu32(v, m);
  const __m512i odd = _mm512_mul_epu32(_mm512_srli_epi64(v, 32), m);
  lo = _mm512_mask_blend_epi32(__mmask16(0xAAAA), even, _mm512_slli_epi64(odd, 32));
  hi = _mm512_mask_blend_epi32(__mmask16(0xAAAA), _mm512_srli_epi64(even, 32), odd);
}
#endif

#if defined(__AVX2__)
/// Philox4x32-10 on vectors of V (an x86 integer vector type) of the lanes' counters: the same
/// integer operations as the scalar rounds, so the same words.
template <typename Tag, typename V, int B>
inline void mc_philox_vectors(std::uint32_t c0, const std::uint32_t* i0, const std::uint32_t* i1,
                              const std::uint32_t* key0, const std::uint32_t* key1,
                              std::uint32_t (&w)[4][B]) noexcept {
  constexpr int kPer = int(sizeof(V) / 4);
  static_assert(B % kPer == 0, "whole vectors");
  auto splat = [](std::uint32_t x) {
    if constexpr (sizeof(V) == 32) return _mm256_set1_epi32(int(x));
#if defined(__AVX512F__)
    else return _mm512_set1_epi32(int(x));
#endif
  };
  auto load = [](const std::uint32_t* p) {
    if constexpr (sizeof(V) == 32) return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
#if defined(__AVX512F__)
    else return _mm512_loadu_si512(p);
#endif
  };
  auto store = [](std::uint32_t* p, V v) {
    if constexpr (sizeof(V) == 32) _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), v);
#if defined(__AVX512F__)
    else _mm512_storeu_si512(p, v);
#endif
  };
  auto eor = [](V x, V y) {
    if constexpr (sizeof(V) == 32) return _mm256_xor_si256(x, y);
#if defined(__AVX512F__)
    else return _mm512_xor_si512(x, y);
#endif
  };
  const V m0 = splat(0xD2511F53u), m1 = splat(0xCD9E8D57u);
  for (int v = 0; v < B; v += kPer) {
    V a = splat(c0), b = splat(0u), c = load(i0 + v), d = load(i1 + v);
    for (int r = 0; r < 10; ++r) {
      V hi0, lo0, hi1, lo1;
      mc_mul_hi_lo<Tag>(a, m0, hi0, lo0);
      mc_mul_hi_lo<Tag>(c, m1, hi1, lo1);
      a = eor(eor(hi1, b), splat(key0[r]));
      c = eor(eor(hi0, d), splat(key1[r]));
      b = lo1;
      d = lo0;
    }
    store(w[0] + v, a);
    store(w[1] + v, b);
    store(w[2] + v, c);
    store(w[3] + v, d);
  }
}
#endif

/// Philox4x32-10 (cw/detail/philox.hpp, Salmon et al. 2011) of the counters (c0, 0, i0[l], i1[l])
/// on every lane; w[k][l] is word k of lane l.
template <typename Tag, int B>
inline void mc_philox_lanes(std::uint32_t c0, const std::uint32_t* i0, const std::uint32_t* i1,
                            std::uint32_t k0, std::uint32_t k1, std::uint32_t (&w)[4][B]) noexcept {
  constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
  std::uint32_t key0[10], key1[10];  // the round keys
  for (int r = 0; r < 10; ++r) {
    key0[r] = k0;
    key1[r] = k1;
    k0 += kW0;
    k1 += kW1;
  }
#if defined(__AVX512F__)
  if constexpr (B % 16 == 0) {
    return mc_philox_vectors<Tag, __m512i, B>(c0, i0, i1, key0, key1, w);
  }
#elif defined(__AVX2__)
  if constexpr (B % 8 == 0) {
    return mc_philox_vectors<Tag, __m256i, B>(c0, i0, i1, key0, key1, w);
  }
#endif
  // Rounds inside the lane loop: its body is straight-line code once they are unrolled.
  for (int l = 0; l < B; ++l) {
    std::uint32_t a = c0, b = 0u, c = i0[l], d = i1[l];
    for (int r = 0; r < 10; ++r) {
      const std::uint64_t p0 = std::uint64_t(kM0) * a;
      const std::uint64_t p1 = std::uint64_t(kM1) * c;
      a = std::uint32_t(p1 >> 32) ^ b ^ key0[r];
      c = std::uint32_t(p0 >> 32) ^ d ^ key1[r];
      b = std::uint32_t(p1);
      d = std::uint32_t(p0);
    }
    w[0][l] = a;
    w[1][l] = b;
    w[2][l] = c;
    w[3][l] = d;
  }
}

template <typename T, typename U>
inline T mc_bits_as(U u) noexcept {
  static_assert(sizeof(T) == sizeof(U), "same width");
  T t;
  std::memcpy(&t, &u, sizeof(T));
  return t;
}

/// The exact double of an integer 0 <= w < 2^52: the bits of 2^52 + w, less 2^52.
template <typename Tag>
inline double mc_exact_double(std::uint64_t w) noexcept {
  return mc_bits_as<double>(std::uint64_t(0x4330000000000000ull) | w) - 4503599627370496.0;
}

/// open_uniform (cw/detail/philox.hpp) on one lane: the same value, from exact conversions.
template <typename Tag, typename Scalar>
inline Scalar mc_uniform(std::uint32_t hi, std::uint32_t lo) noexcept {
  if constexpr (sizeof(Scalar) >= 8) {
    const double bits = mc_exact_double<Tag>(hi) * 2097152.0 + mc_exact_double<Tag>(lo >> 11);  // 2^21
    return (bits + 0.5) * (1.0 / 9007199254740992.0);
  } else {
    (void)lo;
    return (Scalar(std::int32_t(hi >> 8)) + Scalar(0.5)) * Scalar(1.0 / 16777216.0);
  }
}

/// ln u for 0 < u < 1 (normal): u = 2^e m, m in [sqrt(1/2), sqrt 2), ln m = 2 atanh(t),
/// t = (m - 1) / (m + 1), |t| <= 0.1716, by its series to t^21 (double; remainder < 1e-18) or t^9
/// (float; < 3e-9).
template <typename Tag, typename Scalar>
inline Scalar mc_log(Scalar u) noexcept {
  Scalar m, e;
  if constexpr (sizeof(Scalar) >= 8) {
    const auto bits = mc_bits_as<std::uint64_t>(u);
    e = mc_exact_double<Tag>(bits >> 52) - 1023.0;
    m = mc_bits_as<double>((bits & 0x000FFFFFFFFFFFFFull) | 0x3FF0000000000000ull);
  } else {
    const auto bits = mc_bits_as<std::uint32_t>(u);
    e = Scalar(std::int32_t(bits >> 23)) - Scalar(127);
    m = mc_bits_as<float>((bits & 0x007FFFFFu) | 0x3F800000u);
  }
  const bool big = m > Scalar(1.4142135623730951);
  m = big ? m * Scalar(0.5) : m;
  e = big ? e + Scalar(1) : e;
  const Scalar t = (m - Scalar(1)) / (m + Scalar(1));
  const Scalar t2 = t * t;
  Scalar p;
  if constexpr (sizeof(Scalar) >= 8) {
    p = Scalar(1.0 / 21);
    for (int k = 9; k >= 0; --k) p = p * t2 + Scalar(1.0 / (2 * k + 1));
  } else {
    p = Scalar(1.0 / 9);
    for (int k = 3; k >= 0; --k) p = p * t2 + Scalar(1.0 / (2 * k + 1));
  }
  return e * Scalar(0.6931471805599453) + Scalar(2) * t * p;
}

/// (-1)^k / (2k + 1)! and (-1)^k / (2k)!, k = 0..8.
inline constexpr double kMcSinTaylor[9] = {1.0, -1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880,
                                           -1.0 / 39916800, 1.0 / 6227020800.0,
                                           -1.0 / 1307674368000.0, 1.0 / 355687428096000.0};
inline constexpr double kMcCosTaylor[9] = {1.0, -1.0 / 2, 1.0 / 24, -1.0 / 720, 1.0 / 40320,
                                           -1.0 / 3628800, 1.0 / 479001600.0,
                                           -1.0 / 87178291200.0, 1.0 / 20922789888000.0};

/// sin and cos of x, |x| <= pi/4 (+ rounding), by their Taylor series to x^15 / x^16 (double;
/// remainder < 5e-19) or x^9 / x^10 (float; < 2e-9).
template <typename Tag, typename Scalar>
inline void mc_sincos_octant(Scalar x, Scalar& s, Scalar& c) noexcept {
  constexpr int kSin = sizeof(Scalar) >= 8 ? 8 : 5;  // terms: to x^15 (double), x^9 (float)
  constexpr int kCos = sizeof(Scalar) >= 8 ? 9 : 6;  // to x^16, x^10
  const Scalar x2 = x * x;
  Scalar ps = Scalar(kMcSinTaylor[kSin - 1]);
  for (int k = kSin - 2; k >= 0; --k) ps = ps * x2 + Scalar(kMcSinTaylor[k]);
  Scalar pc = Scalar(kMcCosTaylor[kCos - 1]);
  for (int k = kCos - 2; k >= 0; --k) pc = pc * x2 + Scalar(kMcCosTaylor[k]);
  s = x * ps;
  c = pc;
}

/// Box-Muller (cw/detail/philox.hpp) on one lane: radius sqrt(-2 ln u1), angle 2 pi u2 reduced
/// exactly to the quarter turn k and x = 4 u2 - k in [-1/2, 1/2] (both exact), then
/// (cos, sin)(k pi/2 + x pi/2) from the octant polynomials.
template <typename Tag, typename Scalar>
inline void mc_box_muller(Scalar u1, Scalar u2, Scalar& z0, Scalar& z1) noexcept {
  using std::sqrt;
  const Scalar radius = sqrt(Scalar(-2) * mc_log<Tag>(u1));
  const Scalar v = Scalar(4) * u2;
  // Quarter turn and signs as integer bit operations on the scalar's width (no mixed-width
  // choice: the lane loop vectorizes at every level); negation by the sign bit is exact.
  using Bits = std::conditional_t<sizeof(Scalar) >= 8, std::uint64_t, std::uint32_t>;
  constexpr int kSignShift = int(8 * sizeof(Scalar)) - 2;
  constexpr Scalar kRound = sizeof(Scalar) >= 8 ? Scalar(6755399441055744.0)  // 1.5 2^52
                                                : Scalar(12582912.0f);        // 1.5 2^23
  const Scalar shifted = v + kRound;  // rounds v to an integer
  const Bits quarter = mc_bits_as<Bits>(shifted) & Bits(3);
  const Scalar k = shifted - kRound;
  Scalar s, c;
  mc_sincos_octant<Tag>((v - k) * Scalar(1.5707963267948966), s, c);
  const Bits swap = Bits(0) - (quarter & Bits(1));
  const Bits cos_abs = (mc_bits_as<Bits>(s) & swap) | (mc_bits_as<Bits>(c) & ~swap);
  const Bits sin_abs = (mc_bits_as<Bits>(c) & swap) | (mc_bits_as<Bits>(s) & ~swap);
  const Bits cos_sign = ((quarter + Bits(1)) & Bits(2)) << kSignShift;
  const Bits sin_sign = (quarter & Bits(2)) << kSignShift;
  z0 = radius * mc_bits_as<Scalar>(cos_abs ^ cos_sign);
  z1 = radius * mc_bits_as<Scalar>(sin_abs ^ sin_sign);
}

/// The initial states x[k][l] of samples first + l (l < B): counters (j, 0, i mod 2^32, i / 2^32),
/// j = 0, 1, 2, two normals per block, x = x0 + F z summed in the order j = 0..5.
template <typename Tag, typename Scalar, int B>
inline void mc_draw_lanes(const CoastKernel<Scalar>& k, std::uint64_t first, Scalar (&x)[6][B]) noexcept {
  std::uint32_t i0[B], i1[B];
  for (int l = 0; l < B; ++l) {
    const std::uint64_t i = first + std::uint64_t(l);
    i0[l] = std::uint32_t(i);
    i1[l] = std::uint32_t(i >> 32);
  }
  Scalar z[6][B];
  for (std::uint32_t j = 0; j < 3; ++j) {
    std::uint32_t w[4][B];
    mc_philox_lanes<Tag, B>(j, i0, i1, k.k0, k.k1, w);
    for (int l = 0; l < B; ++l) {
      const Scalar u1 = mc_uniform<Tag, Scalar>(w[0][l], w[1][l]);
      const Scalar u2 = mc_uniform<Tag, Scalar>(w[2][l], w[3][l]);
      mc_box_muller<Tag>(u1, u2, z[2 * j][l], z[2 * j + 1][l]);
    }
  }
  for (int r = 0; r < 6; ++r) {
    for (int l = 0; l < B; ++l) {
      Scalar acc = k.factor[6 * r] * z[0][l];
      for (int c = 1; c < 6; ++c) acc = acc + k.factor[6 * r + c] * z[c][l];
      x[r][l] = k.x0[r] + acc;
    }
  }
}

/// Harmonic form of each lane's coast (cw::harmonic_arc, the same operations):
/// r(tau) = p + q tau + a cos tau + b sin tau with p_z = q_x = q_z = 0.
template <typename Scalar, int B>
struct McArcs {
  Scalar px[B], py[B], qy[B], ax[B], ay[B], az[B], bx[B], by[B], bz[B];
};

template <typename Tag, typename Scalar, int B>
inline void mc_arcs(const Scalar (&x)[6][B], Scalar n, McArcs<Scalar, B>& h) noexcept {
  for (int l = 0; l < B; ++l) {
    const Scalar ux = x[3][l] / n, uy = x[4][l] / n, uz = x[5][l] / n;
    h.px[l] = Scalar(4) * x[0][l] + Scalar(2) * uy;
    h.py[l] = x[1][l] - Scalar(2) * ux;
    h.qy[l] = -(Scalar(6) * x[0][l] + Scalar(3) * uy);
    h.ax[l] = -(Scalar(3) * x[0][l] + Scalar(2) * uy);
    h.ay[l] = Scalar(2) * ux;
    h.az[l] = x[2][l];
    h.bx[l] = ux;
    h.by[l] = Scalar(6) * x[0][l] + Scalar(4) * uy;
    h.bz[l] = uz;
  }
}

/// Verdict of a sample: certainly outside hbr over the window, certainly inside at some instant,
/// or undecided (left to the certified scan).
enum McVerdict : std::uint8_t { kMcMiss = 0, kMcHit = 1, kMcUndecided = 2 };

/// Lane flags as integers of the scalar's width (0 or 1), so the flag loops vectorize.
template <typename Scalar>
using McFlag = std::conditional_t<sizeof(Scalar) >= 8, std::int64_t, std::int32_t>;

/// Per lane: the bound A >= |r''| and the L1 sizes of the rounding margins.
template <typename Scalar, int B>
struct McLaneSizes {
  Scalar amp[B], size_pab[B], size_q[B];
};

/// A lane's arc at the phase `mid` (c, s = cos, sin mid): the oscillating part o (r'' = -o), the
/// position r = p + q mid + o, the velocity d = r' and |d|^2 (the same operations for every test).
template <typename Scalar>
struct McPoint {
  Scalar ox, oy, oz, rx, ry, rz, dx, dy, dz, dd;
};

template <typename Tag, typename Scalar, int B>
inline McPoint<Scalar> mc_point(const McArcs<Scalar, B>& h, int l, Scalar mid, Scalar c,
                                Scalar s) noexcept {
  McPoint<Scalar> p;
  p.ox = h.ax[l] * c + h.bx[l] * s;
  p.oy = h.ay[l] * c + h.by[l] * s;
  p.oz = h.az[l] * c + h.bz[l] * s;
  p.rx = h.px[l] + p.ox;
  p.ry = h.py[l] + h.qy[l] * mid + p.oy;
  p.rz = p.oz;
  p.dx = -h.ax[l] * s + h.bx[l] * c;
  p.dy = h.qy[l] - h.ay[l] * s + h.by[l] * c;
  p.dz = -h.az[l] * s + h.bz[l] * c;
  p.dd = p.dx * p.dx + p.dy * p.dy + p.dz * p.dz;
  return p;
}

/// The three tests of the file comment of cw/monte_carlo.hpp on the interval of centre `mid`
/// (cos c, sin s) and half-width `reach` (covering it), for the lanes with active[l]: sets hit[l]
/// on a certain hit, open[l] where the interval is neither hit nor cleared (0 elsewhere).
template <typename Tag, typename Scalar, int B>
inline void mc_interval_lanes(const CoastKernel<Scalar>& k, const McArcs<Scalar, B>& h,
                              const McLaneSizes<Scalar, B>& ln, Scalar mid, Scalar c, Scalar s,
                              Scalar reach, const McFlag<Scalar> (&active)[B],
                              McFlag<Scalar> (&hit)[B], McFlag<Scalar> (&open)[B]) noexcept {
  using std::abs;
  using std::sqrt;
  using Flag = McFlag<Scalar>;
  constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar hbr = k.hbr;
  const Scalar hbr2 = hbr * hbr * (Scalar(1) + Scalar(4) * eps);
  const Scalar lo_reach = mid - reach > k.tau0 ? mid - reach : k.tau0;
  const Scalar hi_reach = mid + reach < k.tau1 ? mid + reach : k.tau1;
  for (int l = 0; l < B; ++l) open[l] = 0;
  Flag clear[B];
  Flag pending = 0;
  // The tangent bound (detail::piece_certainly_clear, the same operations).
  for (int l = 0; l < B; ++l) {
    const auto [ox, oy, oz, rx, ry, rz, dx, dy, dz, dd] = mc_point<Tag>(h, l, mid, c, s);
    // (Divisions by a safe denominator, then the choice: no branch in the lane loops.)
    const Scalar tq = -(rx * dx + ry * dy + rz * dz) / (dd > Scalar(0) ? dd : Scalar(1));
    Scalar t = dd > Scalar(0) ? tq : Scalar(0);
    t = t > reach ? reach : (t < -reach ? -reach : t);
    const Scalar ex = rx + dx * t, ey = ry + dy * t, ez = rz + dz * t;
    const Scalar dist = sqrt(ex * ex + ey * ey + ez * ez);
    const Scalar size = ln.size_pab[l] + ln.size_q[l] * abs(mid) + (abs(dx) + abs(dy) + abs(dz)) * reach;
    const Scalar margin = Scalar(16) * eps * size;
    clear[l] = (Flag(1) - active[l]) | hit[l] | Flag(dist - ln.amp[l] * reach * reach / Scalar(2) - margin > hbr);
    pending |= Flag(1) - clear[l];
  }
  if (pending == 0) return;
  for (int l = 0; l < B; ++l) {
    // Newton step from the centre to the closest point of the arc.
    const auto [ox, oy, oz, rx, ry, rz, dx, dy, dz, dd] = mc_point<Tag>(h, l, mid, c, s);
    const Scalar g0 = rx * dx + ry * dy + rz * dz;
    // Second derivative of |r|^2 / 2 at the centre: |r'|^2 + r.r'', r'' = -osc.
    const Scalar curv = dd - (rx * ox + ry * oy + rz * oz);
    const Scalar tn = -g0 / (curv > Scalar(0) ? curv : Scalar(1));
    Scalar t = curv > Scalar(0) ? tn : Scalar(0);
    Scalar tau = mid + t;
    tau = tau < lo_reach ? lo_reach : (tau > hi_reach ? hi_reach : tau);
    // r and r' at tau: cos, sin of mid + sd from the centre's and sd's series.
    const Scalar sd = tau - mid, sd2 = sd * sd;
    Scalar ss, cs;
    if constexpr (sizeof(Scalar) >= 8) {
      ss = sd * (Scalar(1) + sd2 * (Scalar(-1.0 / 6) + sd2 * (Scalar(1.0 / 120) +
           sd2 * (Scalar(-1.0 / 5040) + sd2 * Scalar(1.0 / 362880)))));
      cs = Scalar(1) + sd2 * (Scalar(-0.5) + sd2 * (Scalar(1.0 / 24) + sd2 * (Scalar(-1.0 / 720) +
           sd2 * (Scalar(1.0 / 40320) + sd2 * Scalar(-1.0 / 3628800)))));
    } else {
      ss = sd * (Scalar(1) + sd2 * (Scalar(-1.0 / 6) + sd2 * Scalar(1.0 / 120)));
      cs = Scalar(1) + sd2 * (Scalar(-0.5) + sd2 * (Scalar(1.0 / 24) + sd2 * Scalar(-1.0 / 720)));
    }
    const Scalar ce = c * cs - s * ss, se = s * cs + c * ss;
    const Scalar nx = h.px[l] + h.ax[l] * ce + h.bx[l] * se;
    const Scalar ny = h.py[l] + h.qy[l] * tau + h.ay[l] * ce + h.by[l] * se;
    const Scalar nz = h.az[l] * ce + h.bz[l] * se;
    const Scalar vx = -h.ax[l] * se + h.bx[l] * ce, vy = h.qy[l] - h.ay[l] * se + h.by[l] * ce,
                 vz = -h.az[l] * se + h.bz[l] * ce;
    const Scalar rn = sqrt(nx * nx + ny * ny + nz * nz);
    const Scalar vn = sqrt(vx * vx + vy * vy + vz * vz);
    // Errors of r(tau) and r'(tau) as computed (cos, sin to a few ulp, sums of the L1 sizes);
    // the phase of the oscillating terms is mid + sd, within eps |sd| of tau.
    const Scalar err_r = Scalar(16) * eps * (ln.size_pab[l] + ln.size_q[l] * abs(tau));
    const Scalar err_v = Scalar(16) * eps * (ln.size_pab[l] + ln.size_q[l]);
    const Flag piece_hit = Flag(rn * (Scalar(1) + Scalar(4) * eps) + err_r <= hbr);
    // Over the piece, |tau' - tau| <= delta: |r'| >= vn - err_v - amp delta, and
    // |r| <= rn + err_r + (vn + err_v) delta + amp delta^2 / 2.
    const Scalar delta = (reach + abs(sd)) * (Scalar(1) + Scalar(4) * eps);
    const Scalar v_low = (vn - err_v - ln.amp[l] * delta) * (Scalar(1) - Scalar(4) * eps);
    const Scalar r_high = (rn + err_r + (vn + err_v) * delta + ln.amp[l] * delta * delta / Scalar(2)) *
                          (Scalar(1) + Scalar(4) * eps);
    const Scalar mu_raw = v_low * v_low - r_high * ln.amp[l];
    const Scalar mu = mu_raw - Scalar(8) * eps * (v_low * v_low + r_high * ln.amp[l]);
    const Scalar g = abs(nx * vx + ny * vy + nz * vz) * (Scalar(1) + Scalar(8) * eps) +
                     rn * err_v + vn * err_r + err_r * err_v;
    const Scalar r_low = rn * (Scalar(1) - Scalar(4) * eps) - err_r;
    const Scalar f_low = r_low > Scalar(0) ? r_low * r_low : Scalar(0);
    const Scalar drop = g * g / (mu > Scalar(0) ? mu : Scalar(1));
    const Scalar bound = f_low - drop - Scalar(8) * eps * (f_low + drop);
    const Flag piece_clear = Flag(v_low > Scalar(0)) & Flag(mu > Scalar(0)) & Flag(bound > hbr2);
    const Flag tested = Flag(1) - clear[l];
    hit[l] = hit[l] | (tested & piece_hit);
    open[l] = tested & (Flag(1) - piece_hit) & (Flag(1) - piece_clear);
  }
}

/// Sub-intervals a piece is cut into when some lane is undecided on it (test 3 needs the piece
/// short against |r'| / A; slow passes).
inline constexpr int kMcSubpieces = 4;

/// Screens every lane's path over the pieces (cw/monte_carlo.hpp, "Hit decision"): per piece the
/// tests of mc_interval_lanes; where a lane stays undecided, the same tests on kMcSubpieces
/// sub-intervals of the piece; a lane undecided on one of those is undecided (the certified scan
/// decides it).
template <typename Tag, typename Scalar, int B>
inline void mc_screen_lanes(const CoastKernel<Scalar>& k, const McArcs<Scalar, B>& h,
                            std::uint8_t (&verdict)[B]) noexcept {
  using std::abs;
  using std::cos;
  using std::sin;
  using std::sqrt;
  using Flag = McFlag<Scalar>;
  constexpr Scalar eps = std::numeric_limits<Scalar>::epsilon();
  const Scalar half = k.step / Scalar(2);
  const Scalar reach = half * (Scalar(1) + Scalar(8) * eps);
  McLaneSizes<Scalar, B> ln;
  Flag hit[B], open[B];
  for (int l = 0; l < B; ++l) {
    ln.amp[l] = sqrt(h.ax[l] * h.ax[l] + h.ay[l] * h.ay[l] + h.az[l] * h.az[l] + h.bx[l] * h.bx[l] +
                     h.by[l] * h.by[l] + h.bz[l] * h.bz[l]) * (Scalar(1) + Scalar(4) * eps);
    ln.size_pab[l] = abs(h.px[l]) + abs(h.py[l]) + abs(h.ax[l]) + abs(h.ay[l]) + abs(h.az[l]) +
                     abs(h.bx[l]) + abs(h.by[l]) + abs(h.bz[l]);
    ln.size_q[l] = abs(h.qy[l]);
    hit[l] = 0;
    open[l] = 0;
  }
  for (long i = 0; i < k.count; ++i) {
    const Scalar lo = k.tau0 + static_cast<Scalar>(i) * k.step;
    const Scalar mid = lo + half;
    const bool tab = i < k.tabulated;
    const Scalar c = tab ? k.cos_mid[i] : cos(mid), s = tab ? k.sin_mid[i] : sin(mid);
    Flag active[B], piece_open[B];
    for (int l = 0; l < B; ++l) active[l] = Flag(1) - hit[l];
    mc_interval_lanes<Tag, Scalar, B>(k, h, ln, mid, c, s, reach, active, hit, piece_open);
    Flag pending = 0;
    for (int l = 0; l < B; ++l) pending |= piece_open[l] & (Flag(1) - hit[l]);
    if (pending == 0) continue;
    // Sub-intervals of width 2 reach / kMcSubpieces, each widened by the rounding of its centre.
    const Scalar width = Scalar(2) * reach / Scalar(kMcSubpieces);
    const Scalar sub_reach = width / Scalar(2) * (Scalar(1) + Scalar(8) * eps) +
                             Scalar(4) * eps * (abs(mid) + reach);
    Flag sub_open[B];
    Flag still[B];
    for (int l = 0; l < B; ++l) still[l] = 0;
    for (int j = 0; j < kMcSubpieces; ++j) {
      const Scalar sub_mid = mid - reach + (static_cast<Scalar>(j) + Scalar(0.5)) * width;
      for (int l = 0; l < B; ++l) active[l] = piece_open[l] & (Flag(1) - hit[l]);
      mc_interval_lanes<Tag, Scalar, B>(k, h, ln, sub_mid, Scalar(cos(sub_mid)), Scalar(sin(sub_mid)),
                                        sub_reach, active, hit, sub_open);
      for (int l = 0; l < B; ++l) still[l] = still[l] | sub_open[l];
    }
    for (int l = 0; l < B; ++l) open[l] = open[l] | still[l];
  }
  for (int l = 0; l < B; ++l) {
    verdict[l] = hit[l] ? kMcHit : (open[l] ? kMcUndecided : kMcMiss);
  }
}

/// Draws and screens samples [first, first + count) (count <= kMcChunk): returns the certain
/// hits and lists the offsets (from first) of the undecided samples in `undecided`.
template <typename Tag, typename Scalar>
std::uint64_t mc_screen_chunk(const CoastKernel<Scalar>& k, std::uint64_t first, std::size_t count,
                              std::uint16_t* undecided, std::size_t* undecided_count) noexcept {
  constexpr int B = kMcLanes;
  std::uint64_t hits = 0;
  std::size_t open = 0;
  for (std::size_t b = 0; b < count; b += std::size_t(B)) {
    Scalar x[6][B];
    mc_draw_lanes<Tag, Scalar, B>(k, first + b, x);
    McArcs<Scalar, B> h;
    mc_arcs<Tag, Scalar, B>(x, k.n, h);
    std::uint8_t verdict[B];
    mc_screen_lanes<Tag, Scalar, B>(k, h, verdict);
    const std::size_t lanes = count - b < std::size_t(B) ? count - b : std::size_t(B);
    for (std::size_t l = 0; l < lanes; ++l) {
      hits += verdict[l] == kMcHit ? 1u : 0u;
      if (verdict[l] == kMcUndecided) undecided[open++] = std::uint16_t(b + l);
    }
  }
  *undecided_count = open;
  return hits;
}

/// The initial states of samples [first, first + count) into out (rows of 6).
template <typename Tag, typename Scalar>
void mc_draw_chunk(const CoastKernel<Scalar>& k, std::uint64_t first, std::size_t count,
                   Scalar* out) noexcept {
  constexpr int B = kMcLanes;
  for (std::size_t b = 0; b < count; b += std::size_t(B)) {
    Scalar x[6][B];
    mc_draw_lanes<Tag, Scalar, B>(k, first + b, x);
    const std::size_t lanes = count - b < std::size_t(B) ? count - b : std::size_t(B);
    for (std::size_t l = 0; l < lanes; ++l) {
      for (int r = 0; r < 6; ++r) out[6 * (b + l) + std::size_t(r)] = x[r][l];
    }
  }
}

}  // namespace detail
}  // namespace cw
