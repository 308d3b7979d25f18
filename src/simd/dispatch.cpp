// Run-time choice of the batch kernels' instruction set (simd_dispatch.hpp).
#include "simd_dispatch.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "cw/detail/phase_kernel.hpp"
#include "cw/sici.hpp"
#include "cw/stm.hpp"
#include "kernels.hpp"
#if CW_SIMD_X86
#include <xsimd/xsimd.hpp>
#endif

namespace cw::simd {

namespace {

Isa detect_best() noexcept {
#if CW_SIMD_X86
  const auto cpu = xsimd::available_architectures();
  if (cpu.avx512f && cpu.avx512cd && cpu.avx512dq && cpu.avx512bw) return Isa::kAvx512;
  if (cpu.avx2 && cpu.fma3_avx2) return Isa::kAvx2;
  if (cpu.sse2) return Isa::kSse2;
#endif
  return Isa::kScalar;
}

/// CW_SIMD from the environment, if it names an available level; else the best.
Isa initial_isa() noexcept {
  const Isa best = detect_best();
  const char* env = std::getenv("CW_SIMD");
  if (env == nullptr) return best;
  for (Isa isa : {Isa::kScalar, Isa::kSse2, Isa::kAvx2, Isa::kAvx512}) {
    if (std::strcmp(env, isa_name(isa)) == 0 && int(isa) <= int(best)) return isa;
  }
  return best;
}

std::atomic<int>& active() noexcept {
  static std::atomic<int> level{int(initial_isa())};
  return level;
}

/// True if none of the count values is inf or NaN (in T).
template <typename T>
bool all_finite(const T* v, std::size_t count) noexcept {
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) ok = ok && std::isfinite(v[i]);
  return ok;
}

template <typename T>
bool scalar_propagate(const T* x0, const T* t, T n, T* out, std::size_t count) noexcept {
  for (std::size_t i = 0; i < count; ++i) {
    const Vec6<T> x = Eigen::Map<const Vec6<T>>(x0 + 6 * i);
    Eigen::Map<Vec6<T>>(out + 6 * i) = cw::propagate(x, t[i], MeanMotion<T>(n));
  }
  return all_finite(out, 6 * count);
}

/// The kernel of the active level: detail::kBatchFinite | detail::kBatchLargePhase bits.
template <typename T>
unsigned vector_propagate(const T* x0, const T* t, T n, T* out, std::size_t count, bool stream) noexcept {
  switch (active_isa()) {
#if CW_SIMD_X86
    case Isa::kAvx512: return avx512::propagate_batch(x0, t, double(n), out, count, stream);
    case Isa::kAvx2: return avx2::propagate_batch(x0, t, double(n), out, count, stream);
    case Isa::kSse2: return sse2::propagate_batch(x0, t, double(n), out, count, stream);
#endif
    default: return scalar_propagate(x0, t, n, out, count) ? detail::kBatchFinite : 0u;  // cw::propagate itself
  }
}

/// Redoes the large phases (detail::kRedoPhase) with cw::propagate, which corrects them exactly.
template <typename T>
void redo_large_phases(const T* x0, const T* t, T n, T* out, std::size_t count) noexcept {
  for (std::size_t i = 0; i < count; ++i) {
    if (!(std::fabs(double(n) * double(t[i])) >= detail::kRedoPhase)) continue;
    const Vec6<T> x = Eigen::Map<const Vec6<T>>(x0 + 6 * i);
    Eigen::Map<Vec6<T>>(out + 6 * i) = cw::propagate(x, t[i], MeanMotion<T>(n));
  }
}

/// The kernel, then (only when it saw one, rarely) the large phases again: cw::propagate's bits.
template <typename T>
bool dispatch_propagate(const T* x0, const T* t, T n, T* out, std::size_t count, bool stream = false) noexcept {
  const unsigned flags = vector_propagate(x0, t, n, out, count, stream);
  if ((flags & detail::kBatchLargePhase) == 0) return (flags & detail::kBatchFinite) != 0;
  redo_large_phases(x0, t, n, out, count);
  return all_finite(out, 6 * count);
}

}  // namespace

const char* isa_name(Isa isa) noexcept {
  switch (isa) {
    case Isa::kSse2: return "sse2";
    case Isa::kAvx2: return "avx2";
    case Isa::kAvx512: return "avx512";
    default: return "scalar";
  }
}

bool isa_available(Isa isa) noexcept { return int(isa) <= int(detect_best()); }

Isa best_isa() noexcept { return detect_best(); }

Isa active_isa() noexcept { return Isa(active().load(std::memory_order_relaxed)); }

bool set_isa(Isa isa) noexcept {
  if (!isa_available(isa)) return false;
  active().store(int(isa), std::memory_order_relaxed);
  return true;
}

bool propagate_batch(const double* x0, const double* t, double n, double* out, std::size_t count,
                     Stores stores) noexcept {
  const bool stream = stores == Stores::kStreaming ||
                      (stores == Stores::kBySize && count >= kStreamingBytes / (6 * sizeof(double)));
  return dispatch_propagate(x0, t, n, out, count, stream);
}

bool propagate_batch(const float* x0, const float* t, float n, float* out,
                     std::size_t count) noexcept {
  return dispatch_propagate(x0, t, n, out, count);
}

void sincos_omc(const double* x, double* s, double* c, double* omc, std::size_t count) noexcept {
  switch (active_isa()) {
#if CW_SIMD_X86
    case Isa::kAvx512: return avx512::sincos_omc(x, s, c, omc, count);
    case Isa::kAvx2: return avx2::sincos_omc(x, s, c, omc, count);
    case Isa::kSse2: return sse2::sincos_omc(x, s, c, omc, count);
#endif
    default:
      for (std::size_t i = 0; i < count; ++i) {
        const detail::SinCosOmc<double> k = detail::phase_sincos(x[i]);
        s[i] = k.s;
        c[i] = k.c;
        omc[i] = k.omc;
      }
  }
}

void sici_scalar(double x, double* si, double* ci) noexcept {
  const SiCi<double> r = cw::sici(x);
  *si = r.si;
  *ci = r.ci;
}

void sici_batch(const double* x, double* si, double* ci, std::size_t count) noexcept {
  switch (active_isa()) {
#if CW_SIMD_X86
    case Isa::kAvx512: return avx512::sici_batch(x, si, ci, count);
    case Isa::kAvx2: return avx2::sici_batch(x, si, ci, count);
#endif
    default:  // scalar and sse2 (no fused multiply-add for the fits)
      for (std::size_t i = 0; i < count; ++i) sici_scalar(x[i], si + i, ci + i);
  }
}

void sici_aux_scalar(double x, double* f, double* g) noexcept {
  const AuxFG<double> r = cw::sici_aux(x);
  *f = r.f;
  *g = r.g;
}

void sici_aux_batch(const double* x, double* f, double* g, std::size_t count) noexcept {
  switch (active_isa()) {
#if CW_SIMD_X86
    case Isa::kAvx512: return avx512::sici_aux_batch(x, f, g, count);
    case Isa::kAvx2: return avx2::sici_aux_batch(x, f, g, count);
#endif
    default:
      for (std::size_t i = 0; i < count; ++i) sici_aux_scalar(x[i], f + i, g + i);
  }
}

}  // namespace cw::simd
