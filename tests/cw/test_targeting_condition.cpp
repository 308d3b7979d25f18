// Conditioning of the targeting solve (cw::targeting_solve, kIllConditionedRcond): the reported
// rcond against an independent SVD, and its meaning (the sensitivity of v0 to the transfer time).
#include <catch2/catch.hpp>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "cw/orbit.hpp"
#include "cw/stm.hpp"
#include "cw/targeting.hpp"
#include "test_support.hpp"

namespace {

// 220 km over the dissertation's R_E = 6378 km: T = 5333.7106 s.
double leo220_n() { return cw::mean_motion(6378.0 + 220.0).value; }

// sigma_min / sigma_max of the in-plane block by Eigen's SVD in long double (independent of the
// closed form rcond_2x2), and |sin nt| / |nt| out of plane.
long double reference_rcond(long double n, long double t, bool out_of_plane) {
  const auto phi = cw_test::cw_expm(n, t);
  const Eigen::Matrix<long double, 2, 2> a = phi.block<2, 2>(0, 3);
  Eigen::JacobiSVD<Eigen::Matrix<long double, 2, 2>> svd(a);
  long double r = svd.singularValues()(1) / svd.singularValues()(0);
  if (out_of_plane) r = std::min(r, std::fabs(std::sin(n * t)) / std::fabs(n * t));
  return r;
}

}  // namespace

TEMPLATE_TEST_CASE("targeting_solve: rcond of the blocks it solved", "[targeting][condition]",
                   float, double) {
  using T = TestType;
  const T n = T(leo220_n());
  const cw::Vec3<T> r0(T(1), T(-2), T(0.5));
  // Measured against the long-double SVD at the same (rounded) n and t: float 2.0e-7, double
  // 1.5e-15 relative (the phase correction of stm_terms keeps sin(nt) accurate near nt = pi).
  const T tol = std::is_same<T, float>::value ? T(4e-7) : T(4e-15);
  for (const double t : {300.0, 1500.0, 2000.0, 2600.0, 2667.0, 2700.0, 4000.0, 5300.0}) {
    const auto s = cw::targeting_solve<T>(r0, cw::Vec3<T>::Zero(), T(t), cw::MeanMotion<T>(n));
    const auto ref = reference_rcond(n, T(t), true);
    if (!s.ok()) {  // float at 2667 s: rcond 5e-5 is below sqrt(eps) = 3.5e-4, refused as singular
      CHECK(ref < std::sqrt(std::numeric_limits<T>::epsilon()));
      continue;
    }
    CHECK(double(s.value.rcond) == Approx(double(ref)).epsilon(double(tol)));
    const auto v = cw::collision_velocity<T>(r0, T(t), cw::MeanMotion<T>(n));
    REQUIRE(v.ok());
    CHECK((v.value - s.value.v).norm() == T(0));  // the same solve
  }
}

TEMPLATE_TEST_CASE("targeting_solve: a block with nothing to solve does not count",
                   "[targeting][condition]", float, double) {
  using T = TestType;
  const T n = T(leo220_n());
  const T t = T(2672.0);  // 5 s after half a period: |sin nt| / nt = 1.9e-3
  // z0 = 0: the out-of-plane row is met by vz = 0 whatever sin(nt), only the in-plane block counts.
  const auto in_only = cw::targeting_solve<T>(cw::Vec3<T>(T(1), T(-2), T(0)), cw::Vec3<T>::Zero(), t, cw::MeanMotion<T>(n));
  REQUIRE(in_only.ok());
  CHECK(double(in_only.value.rcond) ==
        Approx(double(reference_rcond(n, t, false))).epsilon(std::is_same<T, float>::value ? 4e-7 : 4e-15));
  CHECK(in_only.value.rcond > cw::kIllConditionedRcond<T>);
  const auto with_z = cw::targeting_solve<T>(cw::Vec3<T>(T(1), T(-2), T(0.5)), cw::Vec3<T>::Zero(), t, cw::MeanMotion<T>(n));
  REQUIRE(with_z.ok());
  CHECK(with_z.value.rcond < cw::kIllConditionedRcond<T>);
  // The target coasting already reaches: no block solved, rcond 1.
  const auto blk = cw::stm_blocks(t, cw::MeanMotion(n));
  const cw::Vec3<T> r0(T(1), T(-2), T(0.5));
  const cw::Vec3<T> rf = blk.rr * r0;
  const auto none = cw::targeting_solve<T>(r0, rf, t, cw::MeanMotion<T>(n));
  REQUIRE(none.ok());
  CHECK(none.value.rcond == T(1));
}

TEST_CASE("targeting_solve: 1 / rcond is the sensitivity of |v0| to the transfer time",
          "[targeting][condition]") {
  // The bound kIllConditionedRcond is stated as a sensitivity: |d ln |v0| / d ln t| <= ~1 / rcond,
  // with equality near a singular time. Measured by central differences in double (step 1e-7 t):
  // the product rcond |d ln V0 / d ln t| is 0.98 .. 1.00 within 30 s of half a period, 0.01 .. 0.3
  // away from it, never above 1.0 + 1e-3.
  const double n = leo220_n();
  const double half = cw::kPi / n;
  const cw::Vec3<double> r0(1.0, -2.0, 0.5);
  double worst = 0.0, nearest = 2.0;
  for (const double t : {1200.0, 1500.0, 2000.0, 2500.0, half - 30.0, half - 5.0, half + 0.145,
                         half + 5.0, half + 30.0, 3000.0, 4000.0, 5000.0}) {
    const auto s = cw::targeting_solve<double>(r0, cw::Vec3<double>::Zero(), t, cw::MeanMotion<double>(n));
    REQUIRE(s.ok());
    const double h = 1e-7 * t;
    const double vp = cw::collision_velocity<double>(r0, t + h, cw::MeanMotion<double>(n)).value.norm();
    const double vm = cw::collision_velocity<double>(r0, t - h, cw::MeanMotion<double>(n)).value.norm();
    const double sens = std::fabs((vp - vm) / (2.0 * h)) * t / s.value.v.norm();
    const double product = sens * s.value.rcond;
    worst = std::max(worst, product);
    if (std::fabs(t - half) <= 30.0) nearest = std::min(nearest, product);
  }
  CHECK(worst <= 1.0 + 1e-3);
  CHECK(nearest >= 0.97);
}
