// Tests for cw/rocket.hpp: rocket relations against values computed independently here (long
// double arithmetic, hand-worked numbers from the dissertation's vehicles), and the error messages.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "cw/rocket.hpp"

namespace {

template <typename S>
constexpr double rel_tol() {
  return sizeof(S) == 4 ? 4e-7 : 4e-16;
}

bool starts_with(const char* s, const char* prefix) {
  return std::strncmp(s, prefix, std::strlen(prefix)) == 0;
}

}  // namespace

TEMPLATE_TEST_CASE("Tsiolkovsky delta v", "[rocket]", float, double) {
  using S = TestType;
  // 3 km/s, half the mass burnt: 3 ln 2
  const auto dv = cw::delta_v(S(3), S(1000), S(500));
  REQUIRE(dv.ok());
  CHECK(std::fabs(double(dv.value) - 3.0 * std::log(2.0)) <= rel_tol<S>() * 3.0 * std::log(2.0) * 2);
  // Little propellant burnt: relative precision is kept (ln(m0/m1) would lose it in float).
  const S m0 = S(1000);
  const S m1 = S(999.9375);  // exact in float and double
  const long double want = 1.7L * std::log1p((1000.0L - 999.9375L) / 999.9375L);
  const auto small = cw::delta_v(S(1.7), m0, m1);
  REQUIRE(small.ok());
  CHECK(std::fabs(static_cast<long double>(small.value) - want) <= 4 * rel_tol<S>() * want);
  // No burn, no delta v.
  CHECK(cw::delta_v(S(2), S(5), S(5)).value == S(0));
  // Vector form: componentwise (dissertation eq. 112).
  const cw::Vec3<S> ve(S(1), S(-2), S(0.5));
  const auto dvv = cw::delta_v(ve, S(800), S(650));
  REQUIRE(dvv.ok());
  const double f = std::log(800.0 / 650.0);
  CHECK(std::fabs(double(dvv.value(1)) + 2.0 * f) <= 4 * rel_tol<S>() * 2.0 * f);
}

TEMPLATE_TEST_CASE("Isp, exhaust velocity and thrust", "[rocket]", float, double) {
  using S = TestType;
  const auto ve = cw::exhaust_velocity_from_isp(S(300));
  REQUIRE(ve.ok());
  CHECK(std::fabs(double(ve.value) - 300.0 * 9.80665e-3) <= rel_tol<S>() * 3.0);
  const auto isp = cw::isp_from_exhaust_velocity(ve.value);
  REQUIRE(isp.ok());
  CHECK(std::fabs(double(isp.value) - 300.0) <= 4 * rel_tol<S>() * 300.0);
  // g0 overridable (here: "Isp" in units of 1 km/s^2)
  CHECK(cw::exhaust_velocity_from_isp(S(2), S(1)).value == S(2));
  // T = mdot ve: 0.05 kg/s at 1.7 km/s = 0.085 kN = 85 N (dissertation eq. 6)
  const auto t = cw::thrust(S(0.05), S(1.7));
  REQUIRE(t.ok());
  CHECK(std::fabs(double(t.value) - 0.085) <= 4 * rel_tol<S>() * 0.085);
}

TEMPLATE_TEST_CASE("Depletion time and propellant used", "[rocket]", float, double) {
  using S = TestType;
  // Marte 1M-like: dry 650 kg, M0 = 1.2 x 650 = 780 kg, mdot = 0.05 kg/s -> 2600 s to depletion
  const auto td = cw::time_to_depletion(S(780), S(650), S(0.05));
  REQUIRE(td.ok());
  CHECK(std::fabs(double(td.value) - 2600.0) <= 4 * rel_tol<S>() * 2600.0);
  CHECK(std::fabs(double(cw::propellant_used(S(780), S(650), S(0.05), S(1000)).value) - 50.0) <=
        4 * rel_tol<S>() * 50.0);
  // capped at burnout
  CHECK(cw::propellant_used(S(780), S(650), S(0.05), S(3000)).value == S(130));
  CHECK(cw::propellant_used(S(780), S(650), S(0.05), std::numeric_limits<S>::infinity()).value ==
        S(130));
  CHECK(cw::propellant_used(S(780), S(650), S(0.05), S(0)).value == S(0));
}

TEMPLATE_TEST_CASE("Dissertation log-existence condition (108)", "[rocket]", float, double) {
  using S = TestType;
  // its sign convention: mdot = dM/dt < 0
  CHECK(cw::check_log_existence(S(780), S(-0.05), S(2667)).ok());       // 780 - 133.35 > 0
  CHECK(cw::check_log_existence(S(780), S(-0.05), S(15599)).ok());      // 0.05 kg left
  CHECK_FALSE(cw::check_log_existence(S(780), S(-0.05), S(15600)).ok());  // exactly 0
  CHECK_FALSE(cw::check_log_existence(S(780), S(-0.05), S(20000)).ok());
  CHECK(cw::check_log_existence(S(780), S(0.05), S(1e9)).ok());  // a growing mass never fails
  const cw::Error e = cw::check_log_existence(S(780), S(-1), S(1000));
  CHECK(starts_with(e.message, "t:"));
  CHECK(e.status == cw::Status::kInvalidArgument);
}

TEMPLATE_TEST_CASE("Rocket relations reject bad input with the parameter's name", "[rocket]", float,
                   double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  CHECK(std::strcmp(cw::thrust(S(0), S(1)).message, "mdot: mass flow must be finite and > 0 (kg/s)") ==
        0);
  CHECK(starts_with(cw::thrust(S(-1), S(1)).message, "mdot:"));
  CHECK(starts_with(cw::thrust(nan, S(1)).message, "mdot:"));
  CHECK(starts_with(cw::thrust(S(1), S(0)).message, "ve:"));
  CHECK(starts_with(cw::time_to_depletion(S(650), S(650), S(1)).message, "m0:"));
  CHECK(starts_with(cw::time_to_depletion(S(600), S(650), S(1)).message, "m0:"));
  CHECK(starts_with(cw::time_to_depletion(S(700), S(-1), S(1)).message, "dry_mass:"));
  CHECK(starts_with(cw::time_to_depletion(inf, S(1), S(1)).message, "m0:"));
  CHECK(starts_with(cw::time_to_depletion(S(700), S(650), S(0)).message, "mdot:"));
  CHECK(starts_with(cw::propellant_used(S(700), S(650), S(1), S(-1)).message, "duration:"));
  CHECK(starts_with(cw::delta_v(S(1), S(500), S(600)).message, "m1:"));
  CHECK(starts_with(cw::delta_v(S(1), S(0), S(0)).message, "m0:"));
  CHECK(starts_with(cw::delta_v(S(0), S(2), S(1)).message, "ve:"));
  CHECK(starts_with(cw::delta_v(cw::Vec3<S>::Zero().eval(), S(2), S(1)).message, "ve:"));
  CHECK(starts_with(cw::exhaust_velocity_from_isp(S(0)).message, "isp:"));
  CHECK(starts_with(cw::exhaust_velocity_from_isp(S(300), S(0)).message, "g0:"));
  CHECK(starts_with(cw::isp_from_exhaust_velocity(nan).message, "ve:"));
  CHECK(starts_with(cw::check_log_existence(S(0), S(-1), S(1)).message, "M0:"));
  CHECK(starts_with(cw::check_log_existence(S(1), nan, S(1)).message, "mdot:"));
  CHECK(starts_with(cw::check_log_existence(S(1), S(-1), S(-1)).message, "t:"));
}
