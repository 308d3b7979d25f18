// Tests for cw/pc_dilution.hpp: the maximum Pc over covariance scaling (Alfano's dilution).
//
// Independent checks: (1) the small-HBR closed form (A) of the file comment, k* = d^2 / 2 and
// Pc_max = R^2 / (e d^2 sqrt(det C2)), which the exact maximum approaches as (R / sigma)^2;
// (2) a brute-force scan of Pc(k) over 4001 log-spaced scales; (3) the limits (miss inside the
// disk; diluted or not); (4) the error messages.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>

#include "cw/pc_dilution.hpp"

namespace {

template <typename S>
struct DilutionTol;
// Measured (gcc 12 -O2): against (A) at R / sigma_y = 1e-3, Pc_max 2.1e-8 (double), 1.7e-7
// (float) relative, k* 4.2e-8 and 1.5e-3 (float locates the flat maximum to ~sqrt(eps) in ln k);
// against the scan, ours is never below the best grid point and above it by at most 2.0e-6 (a
// grid point is at most 0.0025 off in ln k, where ln Pc drops by 0.0025^2 / 2 |d^2 ln Pc / du^2|
// = 3.1e-6 for the small-HBR shape, whose curvature at the maximum is -1).
template <>
struct DilutionTol<double> {
  static constexpr double kBelowScan = 1e-12;
  static constexpr double kSmallHbr = 1e-7;
  static constexpr double kScale = 1e-6;
};
template <>
struct DilutionTol<float> {
  static constexpr double kBelowScan = 1e-6;
  static constexpr double kSmallHbr = 1e-6;
  static constexpr double kScale = 5e-3;
};
constexpr double kAboveScan = 1e-5;

}  // namespace

TEMPLATE_TEST_CASE("Dilution maximum approaches the small-HBR closed form", "[pc_dilution]", float,
                   double) {
  using S = TestType;
  cw::Mat2<S> cov;
  cov << S(0.04), S(0.012), S(0.012), S(0.01);  // km^2
  const cw::Vec2<S> miss(S(0.3), S(-0.2));
  const S hbr = S(1e-4);  // R / sigma_y ~ 1e-3
  const auto out = cw::pc_dilution_2d<S>(miss, cov, hbr);
  REQUIRE(out.ok());
  const double det = 0.04 * 0.01 - 0.012 * 0.012;
  // d^2 = m^T C^-1 m with C^-1 = [0.01 -0.012; -0.012 0.04] / det.
  const double d2 = (0.01 * 0.09 - 2 * 0.012 * 0.3 * -0.2 + 0.04 * 0.04) / det;
  const double pc_max = 1e-8 / (std::exp(1.0) * d2 * std::sqrt(det));
  CHECK(double(out.value.pc_max) == Approx(pc_max).epsilon(DilutionTol<S>::kSmallHbr));
  CHECK(double(out.value.scale) == Approx(d2 / 2).epsilon(DilutionTol<S>::kScale));
  CHECK(out.value.diluted == (d2 / 2 < 1));
}

TEMPLATE_TEST_CASE("Dilution maximum against a brute-force scan of the scale", "[pc_dilution]",
                   float, double) {
  using S = TestType;
  struct Case {
    double c11, c12, c22, mx, my, r;
  };
  // Elongated, HBR comparable to the minor sigma; isotropic with a large HBR; a disk almost
  // touching the miss point.
  const Case cases[] = {{1.0, 0.0, 1e-4, 0.05, 0.03, 0.02},
                        {0.01, 0.0, 0.01, 0.5, 0.0, 0.2},
                        {0.25, 0.1, 0.09, 0.31, 0.0, 0.3}};
  for (const Case& c : cases) {
    cw::Mat2<S> cov;
    cov << S(c.c11), S(c.c12), S(c.c12), S(c.c22);
    const cw::Vec2<S> miss(S(c.mx), S(c.my));
    const auto out = cw::pc_dilution_2d<S>(miss, cov, S(c.r));
    REQUIRE(out.ok());
    double best = 0;
    for (int i = 0; i <= 4000; ++i) {
      const double k = std::exp(-15.0 + 0.005 * i);
      const auto pc = cw::collision_probability_2d<S>(miss, cw::Mat2<S>(S(k) * cov), S(c.r));
      REQUIRE(pc.ok());
      best = std::max(best, double(pc.value));
    }
    INFO("case " << c.c11 << " " << c.mx << " max " << double(out.value.pc_max) << " scan " << best);
    CHECK(double(out.value.pc_max) >= best * (1 - DilutionTol<S>::kBelowScan));
    CHECK(double(out.value.pc_max) <= best * (1 + kAboveScan));
    const auto at = cw::collision_probability_2d<S>(miss, cw::Mat2<S>(out.value.scale * cov), S(c.r));
    CHECK(at.value == out.value.pc_max);  // the reported scale gives the reported maximum
  }
}

TEMPLATE_TEST_CASE("Dilution limits and flag", "[pc_dilution]", float, double) {
  using S = TestType;
  cw::Mat2<S> cov;
  cov << S(1), S(0), S(0), S(1);
  const auto inside = cw::pc_dilution_2d<S>(cw::Vec2<S>(S(0.01), S(0)), cov, S(0.02));
  REQUIRE(inside.ok());
  CHECK(inside.value.pc_max == S(1));
  CHECK(inside.value.scale == S(0));
  CHECK(inside.value.diluted);
  // Unit covariance, miss 0.1: k* ~ 0.005 < 1 (diluted); miss 10: k* ~ 50 (not).
  const auto near = cw::pc_dilution_2d<S>(cw::Vec2<S>(S(0.1), S(0)), cov, S(1e-3));
  const auto far = cw::pc_dilution_2d<S>(cw::Vec2<S>(S(10), S(0)), cov, S(1e-3));
  REQUIRE(near.ok());
  REQUIRE(far.ok());
  CHECK(near.value.diluted);
  CHECK_FALSE(far.value.diluted);
  CHECK(double(far.value.scale) == Approx(50).epsilon(DilutionTol<S>::kScale));
}

TEST_CASE("Dilution in 3D: the encounter plane of r, v and the 3x3 covariance", "[pc_dilution]") {
  // Relative velocity along z: the plane is x-y, the 2D case is the x-y block.
  const cw::Vec3<double> r(0.3, -0.2, 5.0), v(0, 0, 10);
  cw::Mat3<double> c3;
  c3 << 0.04, 0.012, 0.3, 0.012, 0.01, 0.0, 0.3, 0.0, 9.0;
  cw::Mat2<double> c2;
  c2 << 0.04, 0.012, 0.012, 0.01;
  const auto a = cw::pc_dilution<double>(r, v, c3, 0.01);
  const auto b = cw::pc_dilution_2d<double>(cw::Vec2<double>(0.3, -0.2), c2, 0.01);
  REQUIRE(a.ok());
  REQUIRE(b.ok());
  CHECK(a.value.pc_max == Approx(b.value.pc_max).epsilon(1e-12));
  CHECK(a.value.scale == Approx(b.value.scale).epsilon(1e-6));
}

TEST_CASE("Dilution rejects invalid input with the parameter's name", "[pc_dilution]") {
  cw::Mat2<double> cov;
  cov << 1, 0, 0, 1;
  const auto bad_hbr = cw::pc_dilution_2d<double>(cw::Vec2<double>(1, 0), cov, -1.0);
  REQUIRE_FALSE(bad_hbr.ok());
  CHECK(std::strncmp(bad_hbr.message, "hbr:", 4) == 0);
  cw::Mat2<double> singular;
  singular << 1, 1, 1, 1;
  const auto bad_cov = cw::pc_dilution_2d<double>(cw::Vec2<double>(1, 0), singular, 0.1);
  REQUIRE_FALSE(bad_cov.ok());
  CHECK(std::strncmp(bad_cov.message, "cov:", 4) == 0);
  const auto bad_v = cw::pc_dilution<double>(cw::Vec3<double>(1, 0, 0), cw::Vec3<double>(0, 0, 0),
                                             cw::Mat3<double>::Identity(), 0.1);
  REQUIRE_FALSE(bad_v.ok());
  CHECK(std::strncmp(bad_v.message, "v:", 2) == 0);
}
