// cw::simd::linear_mass_propagate_batch (simd_dispatch.hpp): cw::linear_mass_propagate<double> per
// state, with the homogeneous part and the auxiliary functions f, g vectorized across states.
// Compiled for the baseline CPU (it calls the dispatched kernels; its own loops are scalar).
#include <algorithm>
#include <cstddef>

#include "cw/detail/linear_mass_impl.hpp"
#include "simd_dispatch.hpp"

namespace cw::simd {

namespace {

/// States per block: the per-block arrays stay in L1.
constexpr std::size_t kLmBlock = 256;

/// out (rows of 6) += the particular solution of kernels k (linear_mass_particular_impl's lines).
void add_particular(const detail::LmKernels& k, double inv_n, const double* ad, double* out) noexcept {
  const double ax = ad[0], ay = ad[1], az = ad[2];
  out[0] += (ax * k.s + 2.0 * ay * k.c1) * inv_n;
  out[1] += (-2.0 * ax * k.c1 + ay * (k.t - 4.0 * k.x)) * inv_n;
  out[2] += az * k.s * inv_n;
  out[3] += ax * k.c + 2.0 * ay * k.s;
  out[4] += -2.0 * ax * k.s + ay * (k.l0 - 4.0 * k.c1);
  out[5] += az * k.c;
}

/// The regime (F) states of one block: their phase data, and f, g of a = b + th and b.
struct FBlock {
  std::size_t count;
  std::size_t row[kLmBlock];
  double th[kLmBlock], th_lo[kLmBlock], b[kLmBlock], v[kLmBlock], a[kLmBlock];
  double fa[kLmBlock], ga[kLmBlock], fb[kLmBlock], gb[kLmBlock];
  double s[kLmBlock], c[kLmBlock], omc[kLmBlock];  ///< sin, cos, 1 - cos of th (phase_sincos)
};

/// Adds the particular solutions of `count` times t to out: regime (P) states at once, regime (F)
/// ones after f, g of the whole block are computed across states (sici_aux_batch).
void add_linear_mass_block(const double* t, double n, double m0, double mdot, const double* ad, double* out,
                           std::size_t count) noexcept {
  const double inv_n = 1.0 / n;
  FBlock fs;  // (not value-initialized: every entry read is written first)
  fs.count = 0;
  for (std::size_t j = 0; j < count; ++j) {
    const double td = t[j];
    if (!(td != 0.0)) continue;  // no thrust yet: the particular solution is 0
    const double th = n * td;
    const double th_lo = detail::product_error(n, td, th);
    const double rem = detail::minus_product(m0, mdot, td);
    const double v = (mdot * td) / rem;
    const double b = n * (rem / mdot);
    if (th < detail::kLmSmallPhase) {
      add_particular(detail::lm_kernels_small_phase(th, v), inv_n, ad, out + 6 * j);
      continue;
    }
    const std::size_t i = fs.count++;
    fs.row[i] = j, fs.th[i] = th, fs.th_lo[i] = th_lo, fs.b[i] = b, fs.v[i] = v, fs.a[i] = b + th;
  }
  sici_aux_batch(fs.a, fs.fa, fs.ga, fs.count);
  sici_aux_batch(fs.b, fs.fb, fs.gb, fs.count);
  sincos_omc(fs.th, fs.s, fs.c, fs.omc, fs.count);  // phase_sincos's bits, vectorized
  for (std::size_t i = 0; i < fs.count; ++i) {
    const detail::LmKernels lm = detail::lm_kernels_fg_aux(fs.th[i], fs.th_lo[i], fs.b[i], fs.v[i], fs.s[i],
                                                           fs.c[i], {fs.fa[i], fs.ga[i]}, {fs.fb[i], fs.gb[i]});
    add_particular(lm, inv_n, ad, out + 6 * fs.row[i]);
  }
}

}  // namespace

void linear_mass_propagate_batch(const double* x0, const double* t, double n, double m0, double mdot,
                                 const double* accel_dir_ve, double* out, std::size_t count) noexcept {
  for (std::size_t i0 = 0; i0 < count; i0 += kLmBlock) {
    const std::size_t m = std::min(kLmBlock, count - i0);
    propagate_batch(x0 + 6 * i0, t + i0, n, out + 6 * i0, m);  // Phi(t) x0: cw::propagate's bits
    add_linear_mass_block(t + i0, n, m0, mdot, accel_dir_ve, out + 6 * i0, m);
  }
}

}  // namespace cw::simd
