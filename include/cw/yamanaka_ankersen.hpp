#pragma once
/// @file yamanaka_ankersen.hpp
/// Yamanaka-Ankersen state-transition matrix: linearized relative motion about a chief on an
/// elliptic (Keplerian) orbit. Reduces to the Clohessy-Wiltshire matrix (cw/stm.hpp) at e = 0.
///
/// Frame: RSW of the chief (x radial outward, y along-track, z along the orbit normal), rotating
/// with the chief's true anomaly nu(t). State order: [x, y, z, vx, vy, vz] (deputy minus chief),
/// velocities relative to the rotating frame. Units: km, s, km/s; mean motion n in rad/s.
/// The chief: mean motion n = sqrt(mu / a^3) (cw::mean_motion(a, mu)), eccentricity e in [0, 1),
/// true anomaly nu0 at the initial time; t is the time since then (s, either sign). The linearized
/// dynamics only depend on n, e and nu0 (mu and a drop out).
///
/// Equations of motion (linearized relative motion about a Keplerian chief, r = |r_chief|,
/// omega = dnu/dt = h / r^2, mu / r^3 from the chief's orbit; dots are d/dt):
///   x.. = 2 omega y. + omega. y + (omega^2 + 2 mu / r^3) x,
///   y.. = -2 omega x. - omega. x + (omega^2 - mu / r^3) y,   z.. = -mu / r^3 z.
/// With rho = 1 + e cos nu, (u, w, zt) = rho (x, y, z) and d/dnu denoted by ' these become the
/// Tschauner-Hempel equations (RSW form):
///   u'' = 3 u / rho + 2 w',   w'' = -2 u',   zt'' = -zt.
/// Fundamental solutions (Yamanaka & Ankersen 2002, J. Guid. Control Dyn. 25(1) 60-66, their
/// fundamental matrix mapped to RSW; each checked by substitution into the equations, mpmath at
/// 40 digits, and the assembled matrix against its ODE in tests/cw/test_yamanaka_ankersen.cpp):
/// with s = rho sin nu,
/// c = rho cos nu, s' = cos nu + e cos 2nu, c' = -(sin nu + e sin 2nu),
///   (u, w) = (0, 1), (-s, -c (1 + 1/rho)), (-c, s (1 + 1/rho)), (3 e s J - 2, 3 rho^2 J),
/// and J = integral of dnu / rho^2 from nu0 to nu = k^2 t, k^2 = h / p^2 = n / (1 - e^2)^(3/2)
/// (the "J integral" is the elapsed time itself: no quadrature, no 1/e term, exact for any e in
/// [0, 1) and any number of revolutions). Out of plane: zt = rotation by nu - nu0.
/// Physical <-> Tschauner-Hempel: u = rho x, u' = -e sin(nu) x + vx / (k^2 rho) (same for y, z);
/// x = u / rho, vx = k^2 (rho u' + e sin(nu) u).
///
/// Frame conventions of the paper: its LVLH has x along-track, y opposite the orbit normal and z
/// toward the attracting centre, so (x, y, z)_YA = (y, -z, -x)_RSW. Our solutions are the paper's
/// columns with the rows permuted and negated accordingly; the paper's closed-form inverse at
/// J = 0 becomes `inverse_fundamental` below, whose columns are the paper's permuted and negated.
/// It was verified numerically (Phi(nu0) Phi^-1(nu0) = I, mpmath at 30 digits): the transcription
/// first used here had the wrong sign on entry (1, 3), e c - 2; the matrix below is the checked one.
///
/// Numerics: every factor is O(1) in scaled units (lengths, lengths / k^2), so the absolute error
/// of each entry is a few eps (1 + J), for every e in [0, 1). Entries that are small because t is
/// small (Phi_rv ~ t) are formed as differences of O(1) terms: their *relative* error grows like
/// eps / (n t) for n t << 1 (measured: tests/cw/test_yamanaka_ankersen.cpp). cw::stm is
/// cancellation-free there and is the better choice for e = 0 and tiny n t.
///
/// Preconditions of the detail:: kernel: n finite > 0, e in [0, 1), nu0 and t finite; the public
/// functions check them.

#include <cmath>

#include "cw/kepler.hpp"
#include "cw/orbit.hpp"
#include "cw/status.hpp"
#include "cw/types.hpp"

namespace cw {

/// Checks a chief orbit (n, e, nu0) for the eccentric functions.
template <typename Scalar>
Error check_eccentric_chief(Scalar n, Scalar e, Scalar nu0) noexcept {
  if (const Error err = check_mean_motion(n); !err.ok()) return err;
  if (const Error err = check_eccentricity(e); !err.ok()) return err;
  if (!std::isfinite(nu0)) return {Status::kInvalidArgument, "nu0: true anomaly must be finite (rad)"};
  return {};
}

namespace detail {

/// Trigonometric ingredients of the Tschauner-Hempel solution at one true anomaly.
template <typename Scalar>
struct AnomalyTerms {
  Scalar sin_nu, cos_nu, rho, s, c, ds, dc;
};

template <typename Scalar>
AnomalyTerms<Scalar> anomaly_terms(Scalar nu, Scalar e) noexcept {
  using std::cos;
  using std::sin;
  AnomalyTerms<Scalar> a;
  a.sin_nu = sin(nu);
  a.cos_nu = cos(nu);
  a.rho = Scalar(1) + e * a.cos_nu;
  a.s = a.rho * a.sin_nu;
  a.c = a.rho * a.cos_nu;
  const Scalar cos2 = Scalar(1) - Scalar(2) * a.sin_nu * a.sin_nu;
  const Scalar sin2 = Scalar(2) * a.sin_nu * a.cos_nu;
  a.ds = a.cos_nu + e * cos2;     // d s / d nu
  a.dc = -(a.sin_nu + e * sin2);  // d c / d nu
  return a;
}

/// In-plane fundamental matrix, rows (u, w, u', w'), columns the four solutions, at J.
template <typename Scalar>
Mat4<Scalar> fundamental(const AnomalyTerms<Scalar>& a, Scalar e, Scalar j) noexcept {
  const Scalar inv_rho = Scalar(1) / a.rho;
  Mat4<Scalar> f;
  f << Scalar(0), -a.s, -a.c, Scalar(3) * e * a.s * j - Scalar(2),                             //
      Scalar(1), -a.c * (Scalar(1) + inv_rho), a.s * (Scalar(1) + inv_rho), Scalar(3) * a.rho * a.rho * j,  //
      Scalar(0), -a.ds, -a.dc, Scalar(3) * e * (a.ds * j + a.s * inv_rho * inv_rho),            //
      Scalar(0), Scalar(2) * a.s, Scalar(2) * a.c - e, Scalar(3) * (Scalar(1) - Scalar(2) * e * a.s * j);
  return f;
}

/// Inverse of `fundamental` at J = 0 (closed form; det = 1 - e^2, never small for e < 1).
template <typename Scalar>
Mat4<Scalar> inverse_fundamental(const AnomalyTerms<Scalar>& a, Scalar e, Scalar one_minus_e2) noexcept {
  const Scalar inv_rho = Scalar(1) / a.rho;
  const Scalar z = Scalar(0);
  Mat4<Scalar> g;
  g << -Scalar(3) * e * a.s * (inv_rho + inv_rho * inv_rho), one_minus_e2, e * a.c - Scalar(2),
      -e * a.s * (Scalar(1) + inv_rho),                                                      //
      Scalar(3) * a.s * (inv_rho + e * e * inv_rho * inv_rho), z, Scalar(2) * e - a.c,
      a.s * (Scalar(1) + inv_rho),                                                           //
      Scalar(3) * (a.c * inv_rho + e), z, a.s, a.c * (Scalar(1) + inv_rho) + e,            //
      -(Scalar(3) * a.rho - one_minus_e2), z, -e * a.s, -a.rho * a.rho;
  return g / one_minus_e2;
}

/// The YA state-transition matrix, RSW (see the file comment). Unchecked.
template <typename Scalar>
Mat6<Scalar> ya_stm(Scalar n, Scalar e, Scalar nu0, Scalar t) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Scalar one_minus_e2 = (Scalar(1) - e) * (Scalar(1) + e);
  const Scalar k2 = n / (one_minus_e2 * sqrt(one_minus_e2));  // h / p^2 (1/s)
  const Scalar j = k2 * t;
  const Scalar nu = true_anomaly_at(n, e, nu0, t);
  const AnomalyTerms<Scalar> a0 = anomaly_terms(nu0, e);
  const AnomalyTerms<Scalar> a1 = anomaly_terms(nu, e);

  // physical [x, y, vx, vy] at nu0 -> Tschauner-Hempel [u, w, u', w']
  const Scalar z = Scalar(0);
  Mat4<Scalar> to_th;
  to_th << a0.rho, z, z, z,  //
      z, a0.rho, z, z,       //
      -e * a0.sin_nu, z, Scalar(1) / (k2 * a0.rho), z,  //
      z, -e * a0.sin_nu, z, Scalar(1) / (k2 * a0.rho);
  Mat4<Scalar> from_th;
  from_th << Scalar(1) / a1.rho, z, z, z,  //
      z, Scalar(1) / a1.rho, z, z,         //
      k2 * e * a1.sin_nu, z, k2 * a1.rho, z,  //
      z, k2 * e * a1.sin_nu, z, k2 * a1.rho;
  const Mat4<Scalar> in_plane =
      from_th * (fundamental(a1, e, j) * (inverse_fundamental(a0, e, one_minus_e2) * to_th));

  // out of plane: zt(nu) = rotation of (zt, zt') by nu - nu0
  const Scalar dnu = nu - nu0;
  const Scalar sd = sin(dnu), cd = cos(dnu);
  Mat2<Scalar> out_th;
  out_th << cd, sd, -sd, cd;
  Mat2<Scalar> to_z;
  to_z << a0.rho, z, -e * a0.sin_nu, Scalar(1) / (k2 * a0.rho);
  Mat2<Scalar> from_z;
  from_z << Scalar(1) / a1.rho, z, k2 * e * a1.sin_nu, k2 * a1.rho;
  const Mat2<Scalar> out = from_z * (out_th * to_z);

  Mat6<Scalar> phi = Mat6<Scalar>::Zero();
  constexpr int kIn[4] = {0, 1, 3, 4};
  for (int r = 0; r < 4; ++r) {
    for (int col = 0; col < 4; ++col) phi(kIn[r], kIn[col]) = in_plane(r, col);
  }
  phi(2, 2) = out(0, 0);
  phi(2, 5) = out(0, 1);
  phi(5, 2) = out(1, 0);
  phi(5, 5) = out(1, 1);
  return phi;
}

}  // namespace detail

/// Yamanaka-Ankersen state-transition matrix Phi(t) (6x6, RSW, state [r; v]): maps the relative
/// state at the epoch where the chief's true anomaly is nu0 to the state t seconds later (t < 0:
/// earlier). Chief: mean motion n (rad/s), eccentricity e in [0, 1), true anomaly nu0 (rad).
/// At e = 0 this is cw::stm(t, n).
template <typename Scalar>
Result<Mat6<Scalar>> ya_stm(Scalar t, MeanMotion<Scalar> n, Scalar e, Scalar nu0) noexcept {
  using R = Result<Mat6<Scalar>>;
  if (const Error err = check_eccentric_chief(n.value, e, nu0); !err.ok()) {
    return R::failure(err.status, err.message);
  }
  if (const Error err = check_time(t); !err.ok()) return R::failure(err.status, err.message);
  return R::success(detail::ya_stm(n.value, e, nu0, t));
}

/// Propagates a relative state x0 (RSW, km, km/s, at chief true anomaly nu0) by t seconds on a
/// coast arc about the eccentric chief: Phi_YA(t) x0.
template <typename Scalar>
Result<Vec6<Scalar>> propagate_eccentric(const Vec6<Scalar>& x0, Scalar t, MeanMotion<Scalar> n,
                                         Scalar e, Scalar nu0) noexcept {
  using R = Result<Vec6<Scalar>>;
  if (!x0.allFinite()) return R::failure(Status::kInvalidArgument, "x0: relative state must be finite");
  const Result<Mat6<Scalar>> phi = ya_stm(t, n, e, nu0);
  if (!phi) return R::failure(phi.status, phi.message);
  return R::success(phi.value * x0);
}

// Deprecated spellings (the chief first, the mean motion as a bare number), kept for one release.

template <typename Scalar>
CW_DEPRECATED("use ya_stm(t, MeanMotion(n), e, nu0)")
Result<Mat6<Scalar>> ya_stm(Scalar n, Scalar e, Scalar nu0, Scalar t) noexcept {
  return ya_stm(t, MeanMotion<Scalar>(n), e, nu0);
}
template <typename Scalar>
CW_DEPRECATED("use propagate_eccentric(x0, t, MeanMotion(n), e, nu0)")
Result<Vec6<Scalar>> propagate_eccentric(const Vec6<Scalar>& x0, Scalar n, Scalar e, Scalar nu0,
                                         Scalar t) noexcept {
  return propagate_eccentric(x0, t, MeanMotion<Scalar>(n), e, nu0);
}

}  // namespace cw
