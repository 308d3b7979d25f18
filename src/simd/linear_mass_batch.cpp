// cw::simd::linear_mass_propagate_batch (simd_dispatch.hpp): cw::linear_mass_propagate<double> per
// state, vectorized across states. Compiled for the baseline CPU: the per-state set-up here is
// scalar; Phi(t) x0, the regime (P) kernels, the f, g of regime (F), sin and cos of its phases and
// its (F-) kernels run in the dispatched kernels (the same templates as the scalar code, so the same
// bits); log1p and the asymptotic regime (F+) stay scalar.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "cw/detail/linear_mass_impl.hpp"
#include "kernels.hpp"
#include "simd_dispatch.hpp"

namespace cw::simd {

namespace {

/// States per block: the per-block arrays stay in L1.
constexpr std::size_t kLmBlock = 256;

/// One block's kernels, one array per kernel.
struct KernelBlock {
  double l0[kLmBlock], t[kLmBlock], s[kLmBlock], c1[kLmBlock], x[kLmBlock], c[kLmBlock];
  detail::LmKernelArrays arrays() noexcept { return {l0, t, s, c1, x, c}; }
  void set(std::size_t i, const detail::LmKernels& k) noexcept {
    l0[i] = k.l0, t[i] = k.t, s[i] = k.s, c1[i] = k.c1, x[i] = k.x, c[i] = k.c;
  }
};

/// out (rows of 6) += the particular solution of kernel entry i (linear_mass_particular_impl's lines).
void add_particular(const KernelBlock& k, std::size_t i, double inv_n, const double* ad, double* out) noexcept {
  const double ax = ad[0], ay = ad[1], az = ad[2];
  out[0] += (ax * k.s[i] + 2.0 * ay * k.c1[i]) * inv_n;
  out[1] += (-2.0 * ax * k.c1[i] + ay * (k.t[i] - 4.0 * k.x[i])) * inv_n;
  out[2] += az * k.s[i] * inv_n;
  out[3] += ax * k.c[i] + 2.0 * ay * k.s[i];
  out[4] += -2.0 * ax * k.s[i] + ay * (k.l0[i] - 4.0 * k.c1[i]);
  out[5] += az * k.c[i];
}

/// The states of one regime in a block: their rows and per-state inputs.
struct RegimeBlock {
  std::size_t count = 0;
  std::size_t row[kLmBlock];
  double th[kLmBlock], th_lo[kLmBlock], b[kLmBlock], v[kLmBlock], l0[kLmBlock];
  void add(std::size_t j, double th_j, double th_lo_j, double b_j, double v_j) noexcept {
    const std::size_t i = count++;
    row[i] = j, th[i] = th_j, th_lo[i] = th_lo_j, b[i] = b_j, v[i] = v_j, l0[i] = std::log1p(v_j);
  }
};

/// The auxiliary functions and phase data of the regime (F) states of a block.
struct FgBlock {
  double a[kLmBlock], fa[kLmBlock], ga[kLmBlock], fb[kLmBlock], gb[kLmBlock];
  double s[kLmBlock], c[kLmBlock], omc[kLmBlock];  ///< sin, cos, 1 - cos of th (phase_sincos)
};

/// th, th_lo, v, b of one block's states (linear_mass_particular_impl's set-up).
struct PhaseBlock {
  double th[kLmBlock], th_lo[kLmBlock], v[kLmBlock], b[kLmBlock];
};

void phases(const double* t, double n, double m0, double mdot, PhaseBlock& ph, std::size_t count) noexcept {
  const detail::LmPhaseArrays out{ph.th, ph.th_lo, ph.v, ph.b};
  switch (active_isa()) {
#if CW_SIMD_X86
    case Isa::kAvx512: return avx512::lm_phase(t, n, m0, mdot, out, count);
    case Isa::kAvx2: return avx2::lm_phase(t, n, m0, mdot, out, count);
    case Isa::kSse2: return sse2::lm_phase(t, n, m0, mdot, out, count);
#endif
    default:
      for (std::size_t j = 0; j < count; ++j) {
        const double td = t[j];
        ph.th[j] = n * td;
        ph.th_lo[j] = detail::product_error(n, td, ph.th[j]);
        const double rem = detail::minus_product(m0, mdot, td);
        ph.v[j] = (mdot * td) / rem;
        ph.b[j] = n * (rem / mdot);
      }
  }
}

void small_phase_kernels(const RegimeBlock& p, KernelBlock& k) noexcept {
  const detail::LmSmallPhaseIn in{p.th, p.v, p.l0};
  switch (active_isa()) {
#if CW_SIMD_X86
    case Isa::kAvx512: return avx512::lm_small_phase(in, k.arrays(), p.count);
    case Isa::kAvx2: return avx2::lm_small_phase(in, k.arrays(), p.count);
    case Isa::kSse2: return sse2::lm_small_phase(in, k.arrays(), p.count);
#endif
    default:
      for (std::size_t i = 0; i < p.count; ++i) k.set(i, detail::lm_kernels_small_phase(p.th[i], p.v[i]));
  }
}

/// lm_kernels_fg_aux of state i of f.
detail::LmKernels fg_kernels_of(const RegimeBlock& f, const FgBlock& g, std::size_t i) noexcept {
  return detail::lm_kernels_fg_aux(f.th[i], f.th_lo[i], f.b[i], f.v[i], g.s[i], g.c[i], {g.fa[i], g.ga[i]},
                                   {g.fb[i], g.gb[i]});
}

/// True if the dispatched (F-) kernel ran; false at the scalar level.
bool fg_near_kernels(const RegimeBlock& f, const FgBlock& g, KernelBlock& k) noexcept {
  const detail::LmFgNearIn in{f.th, f.th_lo, f.v, g.s, g.c, g.fa, g.ga, g.fb, g.gb, f.l0};
  switch (active_isa()) {
#if CW_SIMD_X86
    case Isa::kAvx512: return avx512::lm_fg_near(in, k.arrays(), f.count), true;
    case Isa::kAvx2: return avx2::lm_fg_near(in, k.arrays(), f.count), true;
    case Isa::kSse2: return sse2::lm_fg_near(in, k.arrays(), f.count), true;
#endif
    default: return false;
  }
}

/// Regime (F) kernels: (F-) across states, then the (F+) states (b >= kLmAsymptotic) per state.
void fg_kernels(const RegimeBlock& f, const FgBlock& g, KernelBlock& k) noexcept {
  const bool near_done = fg_near_kernels(f, g, k);
  for (std::size_t i = 0; i < f.count; ++i) {
    if (!near_done || f.b[i] >= detail::kLmAsymptotic) k.set(i, fg_kernels_of(f, g, i));
  }
}

/// Adds the particular solutions of `count` times t to out: the states split by regime, each
/// regime's kernels across its states, then each state's particular solution.
void add_linear_mass_block(const double* t, double n, double m0, double mdot, const double* ad, double* out,
                           std::size_t count) noexcept {
  const double inv_n = 1.0 / n;
  PhaseBlock ph;
  phases(t, n, m0, mdot, ph, count);
  RegimeBlock p, f;  // (P) and (F) states (entries beyond count unused and never read)
  for (std::size_t j = 0; j < count; ++j) {
    if (!(t[j] != 0.0)) continue;  // no thrust yet: the particular solution is 0
    (ph.th[j] < detail::kLmSmallPhase ? p : f).add(j, ph.th[j], ph.th_lo[j], ph.b[j], ph.v[j]);
  }
  KernelBlock k;
  small_phase_kernels(p, k);
  for (std::size_t i = 0; i < p.count; ++i) add_particular(k, i, inv_n, ad, out + 6 * p.row[i]);
  if (f.count == 0) return;
  FgBlock g;
  for (std::size_t i = 0; i < f.count; ++i) g.a[i] = f.b[i] + f.th[i];
  sici_aux_batch(g.a, g.fa, g.ga, f.count);
  sici_aux_batch(f.b, g.fb, g.gb, f.count);
  sincos_omc(f.th, g.s, g.c, g.omc, f.count);  // phase_sincos's bits, vectorized
  fg_kernels(f, g, k);
  for (std::size_t i = 0; i < f.count; ++i) add_particular(k, i, inv_n, ad, out + 6 * f.row[i]);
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
