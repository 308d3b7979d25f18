#include <catch2/catch.hpp>

#include <random>

#include "cw/frames.hpp"
#include "cw/stm.hpp"
#include "test_support.hpp"

namespace {
const cw::Frame kFrames[] = {cw::Frame::kRsw, cw::Frame::kCw1960, cw::Frame::kLvlh};
}

TEMPLATE_TEST_CASE("frame axes are the documented ones", "[frames]", float, double) {
  using S = TestType;
  const cw::Vec3<S> radial(S(1), S(0), S(0)), along(S(0), S(1), S(0)), normal(S(0), S(0), S(1));
  using cw::Frame;
  // CW1960: x along-track opposite to the motion, y radial, z normal
  CHECK(cw::convert_vector<S>(radial, Frame::kRsw, Frame::kCw1960) == cw::Vec3<S>(S(0), S(1), S(0)));
  CHECK(cw::convert_vector<S>(along, Frame::kRsw, Frame::kCw1960) == cw::Vec3<S>(S(-1), S(0), S(0)));
  CHECK(cw::convert_vector<S>(normal, Frame::kRsw, Frame::kCw1960) == cw::Vec3<S>(S(0), S(0), S(1)));
  // LVLH (CCSDS): z nadir, y opposite the orbit normal, x along-track
  CHECK(cw::convert_vector<S>(radial, Frame::kRsw, Frame::kLvlh) == cw::Vec3<S>(S(0), S(0), S(-1)));
  CHECK(cw::convert_vector<S>(along, Frame::kRsw, Frame::kLvlh) == cw::Vec3<S>(S(1), S(0), S(0)));
  CHECK(cw::convert_vector<S>(normal, Frame::kRsw, Frame::kLvlh) == cw::Vec3<S>(S(0), S(-1), S(0)));
  for (Frame f : kFrames) CHECK(cw::rotation_from_rsw<S>(f).determinant() == S(1));  // right-handed
}

TEMPLATE_TEST_CASE("frame round trips are exact", "[frames]", float, double) {
  using S = TestType;
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 100; ++k) {
    cw::Vec6<S> x;
    cw::Mat6<S> m;
    for (int i = 0; i < 6; ++i) x(i) = S(g(rng));
    for (int i = 0; i < 36; ++i) m(i) = S(g(rng));
    for (cw::Frame a : kFrames) {
      for (cw::Frame b : kFrames) {
        CHECK(cw::convert_state<S>(cw::convert_state<S>(x, a, b), b, a) == x);
        CHECK(cw::convert_matrix<S>(cw::convert_matrix<S>(m, a, b), b, a) == m);
      }
    }
  }
}

TEST_CASE("the STM converted to CW1960 is the dissertation's (28)-(30)", "[frames][stm]") {
  // Independent transcription of the dissertation's homogeneous solution in its own frame.
  const double w = 1.15e-3;
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  for (double t : {1.0, 600.0, 2667.0, 10000.0}) {
    cw::Vec6<double> xd;  // (x0, y0, z0, x0', y0', z0') in CW1960
    for (int i = 0; i < 3; ++i) xd(i) = g(rng);
    for (int i = 3; i < 6; ++i) xd(i) = w * g(rng);
    const double x0 = xd(0), y0 = xd(1), z0 = xd(2), u0 = xd(3), v0 = xd(4), s0 = xd(5);
    const double s = std::sin(w * t), c = std::cos(w * t);
    const cw::Vec3<double> ref(
        (4 * u0 / w - 6 * y0) * s - 2 * v0 / w * c + (6 * w * y0 - 3 * u0) * t + (x0 + 2 * v0 / w),
        (2 * u0 / w - 3 * y0) * c + v0 / w * s + (4 * y0 - 2 * u0 / w), z0 * c + s0 / w * s);
    const cw::Mat6<double> phi_d =
        cw::convert_matrix<double>(cw::stm<double>(t, cw::MeanMotion<double>(w)), cw::Frame::kRsw, cw::Frame::kCw1960);
    const cw::Vec6<double> x1 = phi_d * xd;
    CHECK(cw_test::rel_err(x1.head<3>(), ref) <= 1e-13);
  }
}
