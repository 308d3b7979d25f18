// The wrappers of the batch kernels for one instruction set, included by each kernels_<isa>.cpp
// inside its namespace cw::simd::<isa> after `using Arch = ...;` (the declarations are
// kernels.hpp's). CW_SIMD_KERNELS_SICI: also the Si/Ci kernels (they need fused multiply-adds).
// Only the kernel headers: nothing inline from the rest of cw is instantiated with these flags.

unsigned propagate_batch(const double* x0, const double* t, double n, double* out, std::size_t count,
                         bool stream) noexcept {
  return detail::simd::propagate_batch<Arch>(x0, t, n, out, count, stream);
}

unsigned propagate_batch(const float* x0, const float* t, double n, float* out, std::size_t count,
                         bool stream) noexcept {
  return detail::simd::propagate_batch<Arch>(x0, t, n, out, count, stream);
}

void sincos_omc(const double* x, double* s, double* c, double* omc, std::size_t count) noexcept {
  detail::simd::sincos_omc_batch<Arch>(x, s, c, omc, count);
}

void lm_phase(const double* t, double n, double m0, double mdot, const detail::LmPhaseArrays& out,
              std::size_t count) noexcept {
  detail::simd::lm_phase_batch<Arch>(t, n, m0, mdot, out, count);
}

void lm_small_phase(const detail::LmSmallPhaseIn& in, const detail::LmKernelArrays& out,
                    std::size_t count) noexcept {
  detail::simd::lm_small_phase_batch<Arch>(in, out, count);
}

void lm_fg_near(const detail::LmFgNearIn& in, const detail::LmKernelArrays& out, std::size_t count) noexcept {
  detail::simd::lm_fg_near_batch<Arch>(in, out, count);
}

#if CW_SIMD_KERNELS_SICI
void sici_batch(const double* x, double* si, double* ci, std::size_t count) noexcept {
  detail::simd::sici_batch<Arch>(x, si, ci, count, &cw::simd::sici_scalar);
}

void sici_aux_batch(const double* x, double* f, double* g, std::size_t count) noexcept {
  detail::simd::sici_aux_batch<Arch>(x, f, g, count, &cw::simd::sici_aux_scalar);
}
#endif
