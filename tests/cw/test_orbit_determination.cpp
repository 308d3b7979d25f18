#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "cw/collision.hpp"
#include "cw/inertial.hpp"
#include "cw/orbit_determination.hpp"
#include "test_support.hpp"

namespace {

// Independent Kepler propagation: solve M = E - e sin E by Newton, perifocal frame, 3-1-3 rotation.
struct Kepler {
  double a, e, i, raan, argp, nu0, mu = cw::kMuEarth;

  cw::Vec6<double> state(double t) const {
    const double n = std::sqrt(mu / (a * a * a));
    const double E0 = 2 * std::atan(std::sqrt((1 - e) / (1 + e)) * std::tan(nu0 / 2));
    const double M = E0 - e * std::sin(E0) + n * t;
    double E = M;
    for (int k = 0; k < 50; ++k) E -= (E - e * std::sin(E) - M) / (1 - e * std::cos(E));
    const double nu = 2 * std::atan2(std::sqrt(1 + e) * std::sin(E / 2), std::sqrt(1 - e) * std::cos(E / 2));
    const double p = a * (1 - e * e), r = p / (1 + e * std::cos(nu));
    const Eigen::Vector3d rp(r * std::cos(nu), r * std::sin(nu), 0);
    const Eigen::Vector3d vp(-std::sqrt(mu / p) * std::sin(nu), std::sqrt(mu / p) * (e + std::cos(nu)), 0);
    const Eigen::Matrix3d q = (Eigen::AngleAxisd(raan, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(i, Eigen::Vector3d::UnitX()) *
                               Eigen::AngleAxisd(argp, Eigen::Vector3d::UnitZ())).toRotationMatrix();
    cw::Vec6<double> x;
    x << q * rp, q * vp;
    return x;
  }
};

double angle_diff(double a, double b) { return std::abs(std::remainder(a - b, 2 * cw::kPi)); }

}  // namespace

TEST_CASE("Gibbs and elements recover a Kepler orbit in every quadrant", "[orbit_determination]") {
  std::mt19937_64 gen(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int cases = 0;
  for (int qr = 0; qr < 4; ++qr)
    for (int qw = 0; qw < 4; ++qw)
      for (int qn = 0; qn < 4; ++qn) {
        const double h = cw::kPi / 2;
        Kepler k{7000 + 3000 * u(gen), 0.05 + 0.5 * u(gen), 0.1 + 2.9 * u(gen),
                 h * (qr + 0.05 + 0.9 * u(gen)), h * (qw + 0.05 + 0.9 * u(gen)),
                 h * (qn + 0.05 + 0.9 * u(gen))};
        const auto x1 = k.state(-300.0), x2 = k.state(0.0), x3 = k.state(400.0);
        const auto v2 = cw::gibbs<double>(x1.head<3>(), x2.head<3>(), x3.head<3>());
        REQUIRE(v2.ok());
        CHECK((v2.value - x2.tail<3>()).norm() < 1e-9 * x2.tail<3>().norm());
        const auto el = cw::orbital_elements<double>(x2.head<3>(), x2.tail<3>());
        REQUIRE(el.ok());
        CHECK(el.value.a == Approx(k.a).epsilon(1e-9));
        CHECK(std::abs(el.value.e - k.e) < 1e-9);
        CHECK(std::abs(el.value.inc - k.i) < 1e-9);
        CHECK(angle_diff(el.value.raan, k.raan) < 1e-9);
        CHECK(angle_diff(el.value.argp, k.argp) < 1e-9);
        CHECK(angle_diff(el.value.nu, k.nu0) < 1e-9);
        CHECK_FALSE(el.value.circular);
        CHECK_FALSE(el.value.equatorial);
        ++cases;
      }
  CHECK(cases == 64);
}

TEST_CASE("elements: circular and equatorial conventions", "[orbit_determination]") {
  const double a = 7000, v = std::sqrt(cw::kMuEarth / a), s = std::sqrt(0.5);
  SECTION("circular inclined: argp = 0, nu = argument of latitude") {
    // node on X, i = 45 deg, at u = 90 deg + 45 deg
    const cw::Vec3<double> r = a * cw::Vec3<double>(-s, 0.5, 0.5);
    const cw::Vec3<double> w(0, -s, s);
    const auto el = cw::orbital_elements<double>(r, v * w.cross(r).normalized()).value;
    CHECK(el.circular);
    CHECK_FALSE(el.equatorial);
    CHECK(el.argp == 0.0);
    CHECK(el.raan == Approx(0.0).margin(1e-12));
    CHECK(el.nu == Approx(0.75 * cw::kPi).epsilon(1e-12));
  }
  SECTION("circular equatorial, retrograde: nu = true longitude in the sense of motion") {
    const cw::Vec3<double> r(0, a, 0);
    const auto el = cw::orbital_elements<double>(r, cw::Vec3<double>(v, 0, 0)).value;  // h = -Z
    CHECK(el.equatorial);
    CHECK(el.circular);
    CHECK(el.inc == Approx(cw::kPi));
    CHECK(el.nu == Approx(1.5 * cw::kPi));
  }
  SECTION("elliptic equatorial: argp = longitude of periapsis") {
    Kepler k{8000, 0.2, 0.0, 0.0, 2.5, 1.0};
    const auto x = k.state(0);
    const auto el = cw::orbital_elements<double>(x.head<3>(), x.tail<3>()).value;
    CHECK(el.equatorial);
    CHECK(el.argp == Approx(2.5).epsilon(1e-12));
    CHECK(el.nu == Approx(1.0).epsilon(1e-12));
  }
  CHECK(cw::principal_value(1.5 * cw::kPi) == Approx(0.5 * cw::kPi));
}

TEST_CASE("Gibbs degeneracy checks", "[orbit_determination]") {
  const cw::Vec3<double> r1(7000, 0, 0), r2(0, 7000, 0), r3(-7000, 0, 10);
  const auto np = cw::gibbs<double>(r1, r2, r3);
  CHECK(np.status == cw::Status::kInvalidArgument);
  CHECK(std::string(np.message).find("coplanar") != std::string::npos);
  const auto col = cw::gibbs<double>(r1, 2 * r1, 3 * r1);
  CHECK_FALSE(col.ok());
  const auto zero = cw::gibbs<double>(cw::Vec3<double>::Zero(), r2, r1);
  CHECK_FALSE(zero.ok());
}

TEMPLATE_TEST_CASE("elements: a mu so small that e and p overflow is refused, not returned as inf",
                   "[orbit_determination]", float, double) {
  // Found by the fuzzer: r = (2 pi, 2 pi, 0) km, v = (-1e4, 0, 0) km/s, mu = the smallest denormal.
  using S = TestType;
  const cw::Vec3<S> r(S(6.2831853), S(6.2831853), S(0)), v(S(-9999.76), S(0), S(0));
  const auto el = cw::orbital_elements<S>(r, v, std::numeric_limits<S>::denorm_min());
  CHECK(el.status == cw::Status::kInvalidArgument);
  CHECK(std::string(el.message).rfind("mu: too small", 0) == 0);
  CHECK(cw::orbital_elements<S>(r, v, S(1e3)).ok());  // the same state with an ordinary mu
}

TEMPLATE_TEST_CASE("Gibbs accepts textbook positions rounded to 5 digits (Curtis Example 5.1)",
                   "[orbit_determination]", float, double) {
  using S = TestType;
  // Curtis (2013), Example 5.1, positions as printed (km); mu = 398600 km^3/s^2 as in the book.
  const cw::Vec3<S> r1(S(-294.32), S(4265.1), S(5986.7)), r2(S(-1365.5), S(3637.6), S(6346.8)),
      r3(S(-2940.3), S(2473.7), S(6555.8));
  const auto cop = cw::gibbs_coplanarity(r1, r2, r3);
  REQUIRE(cop.ok());
  // mpmath (40 digits) on the printed positions: -6.118058187536811e-6 (the rounding's trace)
  CHECK(double(cop.value) == Approx(-6.118058187536811e-6).epsilon(sizeof(S) == 4 ? 0.05 : 1e-9));
  const auto v2 = cw::gibbs<S>(r1, r2, r3, S(398600));  // default tolerance
  REQUIRE(v2.ok());
  // mpmath (40 digits) on the same positions; the book prints (-6.2174, -4.0122, 1.5990) km/s
  const Eigen::Vector3d ref(-6.2174018949467043, -4.0121652360703263, 1.5989847283756949);
  const Eigen::Vector3d book(-6.2174, -4.0122, 1.5990);
  const double err = (v2.value.template cast<double>() - ref).norm() / ref.norm();
  cw_test::report<S>("Gibbs on Curtis Example 5.1 vs mpmath", err);
  CHECK(err <= (sizeof(S) == 4 ? 1e-5 : 2e-14));  // measured 1.5e-6 (float), 2.2e-15 (double)
  CHECK((v2.value.template cast<double>() - book).cwiseAbs().maxCoeff() <= 5e-5);
  // the old 1e-6 tolerance refuses the same data: the reason the default moved
  cw::GibbsOptions<S> strict;
  strict.coplanar_tol = S(1e-6);
  CHECK_FALSE(cw::gibbs<S>(r1, r2, r3, S(398600), strict).ok());
}

TEST_CASE("Fig 19: the debris elements of the 220-km scenario", "[orbit_determination]") {
  const double a = cw::kEarthRadiusDissertation + 220.0, n = cw::mean_motion(a).value;
  const cw::Vec3<double> r0 = cw::sphere_point_rsw(3.0, 27.0, 84.0);
  const auto c = cw::collision_case(r0, 2667.0, cw::MeanMotion(n));
  REQUIRE(c.ok());
  cw::Vec6<double> x0;
  x0 << r0, c.value.v0;
  cw::Vec3<double> r[3];
  for (int k = 0; k < 3; ++k) {
    const double t = 1000.0 + k;
    r[k] = cw::inertial_from_relative<double>(cw::propagate(x0, t, cw::MeanMotion(n)), t, cw::CircularOrbit<double>{a, 0, 0, 0})
               .value.deputy.head<3>();
  }
  const auto v2 = cw::gibbs<double>(r[0], r[1], r[2]);
  REQUIRE(v2.ok());
  const auto el = cw::orbital_elements<double>(r[1], v2.value).value;
  const double d = 180 / cw::kPi;
  CHECK(std::abs(el.a - 6479.6) < 0.05);
  CHECK(std::abs(el.e - 0.06) < 0.005);
  CHECK(std::abs(el.inc * d - 15.6) < 0.05);
  CHECK(std::abs(el.raan * d - 180) < 0.5);
  CHECK(std::abs(el.argp * d - 94) < 0.5);
  CHECK(std::abs(el.nu * d - 154.5) < 0.05);
}
