#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "cw/collision.hpp"
#include "cw/inertial.hpp"
#include "cw/stm.hpp"

TEST_CASE("equatorial chief reproduces the dissertation's (118)-(119)", "[inertial]") {
  const double a = 6378.0 + 220.0, n = cw::mean_motion(a).value, t = 1234.5;
  cw::Vec6<double> rel;
  rel << 1.5, -2.0, 0.7, 1e-3, 2e-3, -3e-3;
  const auto p = cw::inertial_from_relative<double>(rel, t, cw::CircularOrbit<double>{a, 0, 0, 0});
  REQUIRE(p.ok());
  const double phi = n * t;           // Phi = Phi0 + w t, Phi0 = 0
  const double xd = -rel(1), yd = rel(0);  // CW1960: x along-track opposite to motion, y radial
  CHECK(p.value.deputy(0) == Approx((a + yd) * std::cos(phi) + xd * std::sin(phi)).epsilon(1e-14));
  CHECK(p.value.deputy(1) == Approx((a + yd) * std::sin(phi) - xd * std::cos(phi)).epsilon(1e-14));
  CHECK(p.value.deputy(2) == Approx(rel(2)).epsilon(1e-14));
}

TEST_CASE("round trips and the transport term", "[inertial]") {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    cw::CircularOrbit<double> o{7000.0 + 500 * u(gen), 1.5 * (1 + u(gen)), 3 * u(gen), 3 * u(gen)};
    cw::Vec6<double> rel;
    rel << 10 * u(gen), 10 * u(gen), 10 * u(gen), 1e-2 * u(gen), 1e-2 * u(gen), 1e-2 * u(gen);
    const double t = 3000 * u(gen);
    const auto p = cw::inertial_from_relative(rel, t, o);
    REQUIRE(p.ok());
    const auto back = cw::relative_from_inertial(p.value.deputy, t, o);
    REQUIRE(back.ok());
    CHECK((back.value - rel).head<3>().norm() < 1e-11);
    CHECK((back.value - rel).tail<3>().norm() < 1e-14);
    // exact nonlinear conversion agrees for a circular chief (omega = h / r^2 = n)
    const auto ex = cw::relative_state_from_inertial(p.value.chief, p.value.deputy);
    REQUIRE(ex.ok());
    CHECK((ex.value - rel).head<3>().norm() < 1e-11);
    CHECK((ex.value - rel).tail<3>().norm() < 1e-14);
    const auto inv = cw::inertial_state_from_relative(p.value.chief, rel);
    REQUIRE(inv.ok());
    CHECK((inv.value - p.value.deputy).norm() < 1e-11);
    // velocity = time derivative of the inertial position (central differences, CW propagation)
    const double n = cw::mean_motion(o.a).value, h = 0.01;
    auto pos = [&](double dt) {
      return cw::inertial_from_relative<double>(cw::propagate(rel, dt, cw::MeanMotion(n)), t + dt, o).value.deputy;
    };
    const cw::Vec3<double> fd = (pos(h) - pos(-h)).head<3>() / (2 * h);
    CHECK((fd - p.value.deputy.tail<3>()).norm() < 1e-8);
  }
}

TEST_CASE("inertial conversions reject bad input", "[inertial]") {
  cw::Vec6<double> z = cw::Vec6<double>::Zero();
  const auto r = cw::relative_state_from_inertial(z, z);
  CHECK(r.status == cw::Status::kInvalidArgument);
  CHECK(std::string(r.message).rfind("chief:", 0) == 0);
  const auto q = cw::inertial_from_relative<double>(z, 0.0, cw::CircularOrbit<double>{-1.0, 0, 0, 0});
  CHECK(std::string(q.message).rfind("a:", 0) == 0);
}
