#pragma once
/// @file detail/simd_lm_arrays.hpp
/// The arrays the vectorized linear-mass kernels (detail/simd_linear_mass.hpp, src/simd/) read and
/// write: one entry per state, structure of arrays. Dimensionless (phases in rad, see
/// detail/linear_mass_impl.hpp for th, th_lo, b, v and the kernels).

namespace cw::detail {

/// Per-state quantities of a linear-mass arc at times t: th = fl(n t), th_lo its rounding error,
/// v = mdot t / rem and b = n (rem / mdot), rem = m0 - mdot t (minus_product).
struct LmPhaseArrays {
  double *th, *th_lo, *v, *b;
};

/// Inputs of regime (P): phase th = fl(n t), v = mdot t / (m0 - mdot t), l0 = log1p(v).
struct LmSmallPhaseIn {
  const double* th;
  const double* v;
  const double* l0;
};

/// Inputs of regime (F-): th, its rounding error th_lo, v, sin th, cos th, f and g of a = b + th
/// (fa, ga) and of b (fb, gb), l0 = log1p(v).
struct LmFgNearIn {
  const double *th, *th_lo, *v, *s, *c, *fa, *ga, *fb, *gb, *l0;
};

/// The five kernels of LmKernels (and C), one array each.
struct LmKernelArrays {
  double *l0, *t, *s, *c1, *x, *c;
};

}  // namespace cw::detail
