#pragma once
/// @file schweighart_sedwick_burns.hpp
/// Thrust arcs under the Schweighart-Sedwick J2 relative dynamics (cw/schweighart_sedwick.hpp), in
/// closed form: constant acceleration, linearly decreasing mass and exponentially decaying mass.
///
/// Frame: RSW (x radial outward, y along-track, z along the orbit normal) of the reference orbit.
/// State order: [x, y, z, vx, vy, vz]. Units: km, s, kg, km/s; acceleration km/s^2.
///
/// Each function is the SS counterpart of the CW function of the same name (cw/constant_acceleration.hpp,
/// cw/linear_mass.hpp, cw/exponential_mass.hpp), selected by the model argument in place of
/// `MeanMotion`; the physics of the thrust (a(s) = A / (tau - s) for the linear-mass arc, A w(s) for
/// the exponential one, A = sgn ve fixed in the rotating frame) is the same. The state after an arc
/// is x(t) = Phi_SS(t) x0 + int_0^t Phi_SS(t - s) B a(s) ds, B = [0; I]; the entries of Phi_SS B are
/// those of CW with n -> w (in plane), n -> q (cross-track), 2 -> kappa, 4 -> kappa^2, so the
/// integral is the CW kernels at the two frequencies (cw/detail/schweighart_sedwick_impl.hpp), in
/// every regime of the CW kernels. At J2 = 0 every function returns its CW counterpart's value.
///
/// Accuracy (tests/cw/test_schweighart_sedwick_burns.cpp, against 40-digit mpmath references of the
/// SS system, each checked against a Taylor-series integration of the SS ODE:
/// tests/data/ss_linear_mass_reference.txt, ss_exponential_mass_reference.txt,
/// ss_constant_acceleration_reference.txt): the bounds of the CW functions hold; measured worst
/// normwise errors (particular / total) linear mass 2.3e-15 / 1.9e-15 (double), 5.7e-8 / 1.7e-7
/// (float); exponential mass 6.8e-16 / 7.7e-16, 5.2e-8 / 2.3e-7; constant acceleration 7.5e-16,
/// 3.4e-7 (particular).

#include <cmath>
#include <type_traits>

#include "cw/constant_acceleration.hpp"
#include "cw/detail/exponential_mass_impl.hpp"
#include "cw/detail/linear_mass_impl.hpp"
#include "cw/detail/schweighart_sedwick_impl.hpp"
#include "cw/schweighart_sedwick.hpp"
#include "cw/types.hpp"

namespace cw {

/// State reached from the origin after thrusting for a time t with a constant acceleration `a`
/// (km/s^2, RSW, fixed in the rotating frame) under the SS model. With p = w t, pz = q t:
///   x = [ax (1 - cos p) + kappa ay (p - sin p)] / w^2
///   y = [-kappa ax (p - sin p) + ay (p^2/2 - kappa^2 (p^2/2 - (1 - cos p)))] / w^2
///   z = az (1 - cos pz) / q^2
///   vx = [ax sin p + kappa ay (1 - cos p)] / w,  vy = [-kappa ax (1 - cos p) + ay (p - kappa^2 (p - sin p))] / w
///   vz = az sin pz / q
/// (the SS entries of Phi_rv and Phi_vv integrated over the arc). Any sign of t is valid.
template <typename Scalar>
Vec6<Scalar> constant_acceleration_particular(Scalar t, const SchweighartSedwick<Scalar>& m,
                                              const Vec3<Scalar>& a) noexcept {
  using std::sin;
  const Scalar w = m.in_plane_frequency, q = m.cross_track_frequency, kap = m.coupling;
  const Scalar p = w * t, pz = q * t;
  const Scalar s = sin(p), sz = sin(pz);
  const Scalar omc = detail::one_minus_cos(p), omcz = detail::one_minus_cos(pz);
  const Scalar xms = detail::x_minus_sin(p);
  const Scalar hq = detail::half_square_minus_one_minus_cos(p);
  const Scalar iw = Scalar(1) / w;
  const Scalar iw2 = iw * iw;
  Vec6<Scalar> x;
  x << (a(0) * omc + kap * a(1) * xms) * iw2,                                        //
      (-kap * a(0) * xms + a(1) * (p * p / Scalar(2) - kap * kap * hq)) * iw2,        //
      a(2) * omcz / (q * q),                                                         //
      (a(0) * s + kap * a(1) * omc) * iw,                                            //
      (-kap * a(0) * omc + a(1) * (p - kap * kap * xms)) * iw,                       //
      a(2) * sz / q;
  return x;
}

namespace detail {

/// The SS linear-mass thrust part; `sincos_p`, `sincos_pz` are {sin, cos} of fl(w t), fl(q t)
/// when the caller has them, else null.
template <typename Scalar>
Vec6<Scalar> ss_linear_mass_particular_impl(const SchweighartSedwick<double>& m, Scalar t, Scalar m0,
                                            Scalar mdot, const Vec3<Scalar>& accel_dir_ve,
                                            const double* sincos_p, const double* sincos_pz) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::linear_mass_particular (Schweighart-Sedwick): Scalar must be float or double");
  const double td = static_cast<double>(t);
  const double m0d = static_cast<double>(m0);
  const double mdd = static_cast<double>(mdot);
  if (!(td != 0.0)) return Vec6<Scalar>::Zero();
  const double w = m.in_plane_frequency, q = m.cross_track_frequency;
  const double rem = minus_product(m0d, mdd, td);  // mass left, m0 - mdot t
  const double v = (mdd * td) / rem;               // burnt over remaining mass
  const double tau_left = rem / mdd;               // tau - t
  const double az = static_cast<double>(accel_dir_ve(2));
  const double p = w * td, pz = q * td;
  LmKernels k{}, kz{};
  ss_lm_kernels(p, product_error(w, td, p), w * tau_left, pz, product_error(q, td, pz), q * tau_left, v,
                az != 0.0, sincos_p, sincos_pz, k, kz);
  double out[6];
  ss_thrust_state(k, kz, w, q, m.coupling, static_cast<double>(accel_dir_ve(0)),
                  static_cast<double>(accel_dir_ve(1)), az, out);
  return Eigen::Map<const Vec6<double>>(out).template cast<Scalar>();
}

}  // namespace detail

/// Thrust part x_p(t) of a linear-mass thrust arc under the SS model (parameters, preconditions and
/// physics of the CW linear_mass_particular, cw/linear_mass.hpp).
template <typename Scalar>
Vec6<Scalar> linear_mass_particular(Scalar t, const SchweighartSedwick<Scalar>& m, Scalar m0,
                                    Scalar mdot, const Vec3<Scalar>& accel_dir_ve) noexcept {
  return detail::ss_linear_mass_particular_impl(detail::ss_in_double(m), t, m0, mdot, accel_dir_ve,
                                                nullptr, nullptr);
}

/// State after a linear-mass thrust arc under the SS model: propagate(x0, t, m) +
/// linear_mass_particular(t, m, ...); x0 is the relative state at the arc start.
template <typename Scalar>
Vec6<Scalar> linear_mass_propagate(const Vec6<Scalar>& x0, Scalar t, const SchweighartSedwick<Scalar>& m,
                                   Scalar m0, Scalar mdot, const Vec3<Scalar>& accel_dir_ve) noexcept {
  // The phases' sines and cosines serve both parts (as in the CW linear_mass_propagate).
  const SchweighartSedwick<double> md = detail::ss_in_double(m);
  const double td = static_cast<double>(t);
  const double w = md.in_plane_frequency, q = md.cross_track_frequency;
  const double p = w * td;
  const double dp = detail::product_error(w, td, p);
  const detail::SinCosOmc<double> k = detail::phase_sincos(p);
  double sz = 0.0, cz = 0.0;  // of the exact phase q t
  detail::ss_cross_track_sincos(w, q, td, dp, k.s, k.c, sz, cz);
  const double pz = q * td;
  const double dpz = detail::product_error(q, td, pz);
  const double sincos_p[2] = {k.s, k.c};
  const double sincos_pz[2] = {sz - dpz * cz, cz + dpz * sz};  // of fl(q t), as the kernels take it
  const double r[3] = {double(x0(0)), double(x0(1)), double(x0(2))};
  const double v[3] = {double(x0(3)), double(x0(4)), double(x0(5))};
  double out[6];
  detail::ss_propagate_from_phases(md, p, dp, k, sz, cz, r, v, out);
  const Vec6<Scalar> homogeneous = Eigen::Map<const Vec6<double>>(out).template cast<Scalar>();
  return homogeneous +
         detail::ss_linear_mass_particular_impl(md, t, m0, mdot, accel_dir_ve, sincos_p, sincos_pz);
}

/// Thrust part of an exponential-mass thrust arc under the SS model (parameters, preconditions and
/// physics of the CW exponential_mass_particular, cw/exponential_mass.hpp).
template <typename Scalar>
Vec6<Scalar> exponential_mass_particular(Scalar t, const SchweighartSedwick<Scalar>& m, Scalar chi,
                                         Scalar gamma, const Vec3<Scalar>& accel_dir_ve) noexcept {
  static_assert(std::is_same_v<Scalar, float> || std::is_same_v<Scalar, double>,
                "cw::exponential_mass_particular (Schweighart-Sedwick): Scalar must be float or double");
  const SchweighartSedwick<double> md = detail::ss_in_double(m);
  const double td = static_cast<double>(t);
  if (!(td != 0.0)) return Vec6<Scalar>::Zero();
  const double chid = static_cast<double>(chi), gd = static_cast<double>(gamma);
  const double w = md.in_plane_frequency, q = md.cross_track_frequency;
  const double az = static_cast<double>(accel_dir_ve(2));
  const double p = w * td;
  const detail::EmKernels k = detail::em_kernels(w, td, chid, gd, p, std::fma(w, td, -p));
  detail::EmKernels kz{};
  if (az != 0.0) {
    const double pz = q * td;
    kz = detail::em_kernels(q, td, chid, gd, pz, std::fma(q, td, -pz));
  }
  double out[6];
  detail::ss_thrust_state(k, kz, w, q, md.coupling, static_cast<double>(accel_dir_ve(0)),
                          static_cast<double>(accel_dir_ve(1)), az, out);
  return Eigen::Map<const Vec6<double>>(out).template cast<Scalar>();
}

/// State after an exponential-mass thrust arc under the SS model.
template <typename Scalar>
Vec6<Scalar> exponential_mass_propagate(const Vec6<Scalar>& x0, Scalar t,
                                        const SchweighartSedwick<Scalar>& m, Scalar chi, Scalar gamma,
                                        const Vec3<Scalar>& accel_dir_ve) noexcept {
  return propagate(x0, t, m) + exponential_mass_particular(t, m, chi, gamma, accel_dir_ve);
}

}  // namespace cw
