// Issue 13, classes 4-6 on the C++ side: checked functions return a representable answer or a
// named error, never NaN or inf; Foster's and Chan's Pc over the whole positive domain. Reference
// values are computed here independently (long double logs, exact limits of the Pc integral).

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "cw/collision_probability.hpp"
#include "cw/inertial.hpp"
#include "cw/orbit.hpp"
#include "cw/rocket.hpp"

namespace {

bool starts_with(const char* s, const char* prefix) {
  return std::strncmp(s, prefix, std::strlen(prefix)) == 0;
}

template <typename S>
cw::Result<S> pc2(S xm, S ym, S sx, S sy, S hbr, cw::PcMethod method) {
  cw::Mat2<S> cov;
  cov << sx * sx, S(0), S(0), sy * sy;
  return cw::collision_probability_2d(cw::Vec2<S>(xm, ym), cov, hbr, method);
}

}  // namespace

TEMPLATE_TEST_CASE("delta_v of a subnormal final mass is the log form, not inf", "[contract]",
                   float, double) {
  using S = TestType;
  const S m1 = std::numeric_limits<S>::denorm_min();
  const auto dv = cw::delta_v(S(3), S(1000), m1);
  REQUIRE(dv.ok());
  const long double want = 3.0L * (std::log(1000.0L) - std::log(static_cast<long double>(m1)));
  CHECK(static_cast<long double>(dv.value) ==
        Approx(want).epsilon(4 * std::numeric_limits<S>::epsilon()));
  // beyond the largest Scalar: named
  const auto big = cw::delta_v(std::numeric_limits<S>::max() / S(2), S(1000), m1);
  CHECK(starts_with(big.message, "ve: too large"));
}

TEMPLATE_TEST_CASE("rocket relations that overflow fail naming the input", "[contract]", float,
                   double) {
  using S = TestType;
  const S huge = std::numeric_limits<S>::max(), tiny = std::numeric_limits<S>::denorm_min();
  CHECK(starts_with(cw::thrust(huge, huge).message, "mdot, ve: too large"));
  CHECK(starts_with(cw::time_to_depletion(S(780), S(700), tiny).message, "mdot: too small"));
  CHECK(starts_with(cw::exhaust_velocity_from_isp(huge, S(2)).message, "isp: too large"));
  CHECK(starts_with(cw::isp_from_exhaust_velocity(S(3), tiny).message, "g0: too small"));
  // the propellant used is a mass: a time to depletion that overflows does not matter
  const auto used = cw::propellant_used(S(780), S(700), tiny, S(10));
  REQUIRE(used.ok());
  CHECK(used.value == tiny * S(10));
  CHECK(cw::propellant_used(S(780), S(700), S(0.05), std::numeric_limits<S>::infinity()).value ==
        S(80));
}

TEMPLATE_TEST_CASE("mean motion of a tiny radius and inertial states fail by name", "[contract]",
                   float, double) {
  using S = TestType;
  const S tiny_a = sizeof(S) == 4 ? S(1e-30) : S(1e-300);  // sqrt(mu / a) / a overflows
  CHECK(starts_with(cw::mean_motion(tiny_a).message, "a: too small"));
  cw::CircularOrbit<S> orbit;
  orbit.a = tiny_a;
  const cw::Vec6<S> rel = cw::Vec6<S>::Constant(S(1));
  CHECK(starts_with(cw::inertial_from_relative(rel, S(0), orbit).message, "a: too small"));
  CHECK(starts_with(cw::relative_from_inertial(rel, S(0), orbit).message, "a: too small"));
  orbit.a = S(10);  // n = 20 rad/s: n t overflows for the largest t
  const S largest = std::numeric_limits<S>::max();
  CHECK(starts_with(cw::inertial_from_relative(rel, largest, orbit).message, "t: too large"));
  orbit.a = S(7000);
  orbit.u0 = S(0.7);  // the rotation adds two components of the largest size: overflow
  const cw::Vec6<S> huge_rel = cw::Vec6<S>::Constant(largest);
  CHECK(starts_with(cw::inertial_from_relative(huge_rel, S(0), orbit).message, "rel: too large"));
}

TEMPLATE_TEST_CASE("Pc over the whole positive domain: exact limits at extreme HBR / sigma",
                   "[contract][pc]", float, double) {
  using S = TestType;
  const S big = sizeof(S) == 4 ? S(1e30) : S(1e300);
  for (const S ratio : {S(1e3), S(1e8), S(1e16), S(1e18), S(1e25), big}) {
    for (const S aspect : {S(1), S(1e3)}) {
      const S sx = S(1), sy = sx / aspect, r = ratio;
      for (const auto method : {cw::PcMethod::kFoster, cw::PcMethod::kChan}) {
        // deep inside (centre, a third of the radius along the major axis): certain
        for (const S xm : {S(0), r / S(3)}) {
          const auto p = pc2(xm, S(0), sx, sy, r, method);
          REQUIRE(p.ok());
          CHECK(p.value == Approx(1.0).margin(4 * std::numeric_limits<S>::epsilon()));
        }
        if (aspect == S(1)) {  // Chan's equal-area circle moves an elongated miss (his model)
          const auto out = pc2(S(1.1) * r + S(60), S(0), sx, sy, r, method);
          REQUIRE(out.ok());
          CHECK(out.value == S(0));
        }
      }
      // on the edge along the major axis: the half-plane, Pc = Phi(k) + O(sigma / r)
      for (const S k : {S(-2), S(0), S(1)}) {
        const S d = r - k * sx;
        const S k_exact = (r - d) / sx;  // d rounds for huge r: the k it represents
        const auto p = pc2(d, S(0), sx, sy, r, cw::PcMethod::kFoster);
        REQUIRE(p.ok());
        const double want = 0.5 * std::erfc(-double(k_exact) / std::sqrt(2.0));
        CHECK(double(p.value) ==
              Approx(want).epsilon(sizeof(S) == 4 ? 2e-5 : 1e-9).margin(2.0 / double(ratio)));
      }
    }
  }
}
