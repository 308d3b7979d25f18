// Tests of the CVODE reference integrator (cw::reference::integrate_reference) against closed forms that
// are transcribed here independently of the library's own STM header:
//  - homogeneous CW: the RSW solution of the homework (seeds/001, eq. (3) and the STM blocks (10)-(11));
//  - constant acceleration: the particular solution derived by hand (checked with sympy dsolve):
//      x_p = ax (1 - cos nt)/n^2 + 2 ay (nt - sin nt)/n^2
//      y_p = -2 ax (nt - sin nt)/n^2 + ay (4 (1 - cos nt) - 1.5 (nt)^2)/n^2
//      z_p = az (1 - cos nt)/n^2
//    and its time derivative.
// Frame RSW, state [x y z vx vy vz] in km, km/s; mass in kg.

#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "cw/cvode_burns.hpp"      // deprecated forwarding header, still compiles
#include "cw/cvode_reference.hpp"  // deprecated forwarding header, still compiles
#include "cw/reference_integrator.hpp"

namespace {

using cw::Vec6;
using cw::reference::Forcing;
using cw::reference::integrate_reference;
using cw::reference::Method;
using cw::reference::Options;

constexpr double kTwoPi = 6.283185307179586476925286766559;

// Homogeneous CW solution in RSW after time tau (homework eq. (3), velocities by differentiation).
Vec6<double> cw_coast(const Vec6<double>& s, double n, double tau) {
  const double c = std::cos(n * tau);
  const double sn = std::sin(n * tau);
  const double nt = n * tau;
  const double x0 = s[0], y0 = s[1], z0 = s[2], vx0 = s[3], vy0 = s[4], vz0 = s[5];
  Vec6<double> r;
  r[0] = (4.0 - 3.0 * c) * x0 + sn / n * vx0 + 2.0 / n * (1.0 - c) * vy0;
  r[1] = 6.0 * (sn - nt) * x0 + y0 + 2.0 / n * (c - 1.0) * vx0 + (4.0 * sn - 3.0 * nt) / n * vy0;
  r[2] = c * z0 + sn / n * vz0;
  r[3] = 3.0 * n * sn * x0 + c * vx0 + 2.0 * sn * vy0;
  r[4] = 6.0 * n * (c - 1.0) * x0 - 2.0 * sn * vx0 + (4.0 * c - 3.0) * vy0;
  r[5] = -n * sn * z0 + c * vz0;
  return r;
}

// Exact CW solution under a constant acceleration a (km/s^2) for time tau from state s.
Vec6<double> cw_constant_accel(const Vec6<double>& s, double n, double tau, const double a[3]) {
  Vec6<double> r = cw_coast(s, n, tau);
  const double nt = n * tau;
  const double n2 = n * n;
  const double omc = 2.0 * std::sin(0.5 * nt) * std::sin(0.5 * nt);  // 1 - cos(nt), no cancellation
  const double sn = std::sin(nt);
  const double tms = nt - sn;
  r[0] += a[0] * omc / n2 + 2.0 * a[1] * tms / n2;
  r[1] += -2.0 * a[0] * tms / n2 + a[1] * (4.0 * omc - 1.5 * nt * nt) / n2;
  r[2] += a[2] * omc / n2;
  r[3] += (a[0] * sn + 2.0 * a[1] * omc) / n;
  r[4] += (-2.0 * a[0] * omc - a[1] * (3.0 * nt - 4.0 * sn)) / n;
  r[5] += a[2] * sn / n;
  return r;
}

struct BlockError {
  double pos = 0.0;  // |dr| / |r|
  double vel = 0.0;  // |dv| / |v|
};

BlockError rel_error(const Vec6<double>& got, const Vec6<double>& want) {
  BlockError e;
  e.pos = (got.head<3>() - want.head<3>()).norm() / want.head<3>().norm();
  e.vel = (got.tail<3>() - want.tail<3>()).norm() / want.tail<3>().norm();
  return e;
}

// A forcing that is constant inside [on, off] and zero outside (breakpoints at on and off).
class ConstantBurn final : public Forcing {
 public:
  ConstantBurn(const double a[3], double mass_flow, double on, double off)
      : a_{a[0], a[1], a[2]}, flow_(mass_flow), on_(on), off_(off) {}
  void evaluate(double t, double /*mass*/, double accel[3], double* mass_flow) const noexcept override {
    const bool burning = t >= on_ && t < off_;
    for (int k = 0; k < 3; ++k) accel[k] = burning ? a_[k] : 0.0;
    *mass_flow = burning ? flow_ : 0.0;
  }
  std::vector<double> breakpoints() const override { return {on_, off_}; }

 private:
  double a_[3];
  double flow_;
  double on_;
  double off_;
};

// Same, but hides its breakpoints from the integrator (to show why they matter).
class HiddenBurn final : public Forcing {
 public:
  explicit HiddenBurn(const ConstantBurn& b) : b_(b) {}
  void evaluate(double t, double m, double a[3], double* f) const noexcept override { b_.evaluate(t, m, a, f); }
  std::vector<double> breakpoints() const override { return {}; }

 private:
  const ConstantBurn& b_;
};

// Rocket thrust: a = v_e * mass_flow / m along a fixed RSW direction, constant mass flow.
class Rocket final : public Forcing {
 public:
  Rocket(const double ve[3], double mass_flow) : ve_{ve[0], ve[1], ve[2]}, flow_(mass_flow) {}
  void evaluate(double /*t*/, double mass, double accel[3], double* mass_flow) const noexcept override {
    for (int k = 0; k < 3; ++k) accel[k] = ve_[k] * flow_ / mass;
    *mass_flow = flow_;
  }
  std::vector<double> breakpoints() const override { return {}; }

 private:
  double ve_[3];
  double flow_;
};

class NanForcing final : public Forcing {
 public:
  void evaluate(double, double, double accel[3], double* mass_flow) const noexcept override {
    accel[0] = std::numeric_limits<double>::quiet_NaN();
    accel[1] = accel[2] = 0.0;
    *mass_flow = 0.0;
  }
  std::vector<double> breakpoints() const override { return {}; }
};

class BadBreakpoints final : public Forcing {
 public:
  void evaluate(double, double, double accel[3], double* mass_flow) const noexcept override {
    accel[0] = accel[1] = accel[2] = 0.0;
    *mass_flow = 0.0;
  }
  std::vector<double> breakpoints() const override {
    return {std::numeric_limits<double>::infinity()};
  }
};

// A few representative initial states for mean motion n: positions of 1-100 km, velocities O(n r).
std::vector<Vec6<double>> sample_states(double n) {
  std::vector<Vec6<double>> v;
  Vec6<double> s;
  s << 1.0, -2.0, 0.5, 0.3 * n, -2.0 * n * 1.0, -0.7 * n;  // near drift-free
  v.push_back(s);
  s << 0.0, -1.0, 1.0, 0.0, 0.0, -0.74267 * n;  // homework case
  v.push_back(s);
  s << -30.0, 100.0, -20.0, 5.0 * n, 40.0 * n, 10.0 * n;  // drifting
  v.push_back(s);
  return v;
}

}  // namespace

TEST_CASE("homogeneous CW matches the analytic solution, forward and backward", "[cvode]") {
  const double t0 = 1000.0;  // a nonzero epoch: only t - t0 must matter
  double worst_pos = 0.0;
  double worst_vel = 0.0;
  for (const double n : {1.2e-3, 7.3e-5, 1.1e-3 * 0.5}) {
    const double period = kTwoPi / n;
    for (const auto method : {Method::kAdams, Method::kBdf}) {
      Options opt;
      opt.method = method;
      for (const Vec6<double>& x0 : sample_states(n)) {
        for (const int dir : {+1, -1}) {
          std::vector<double> times;
          for (const double f : {0.0, 0.01, 0.25, 0.5, 1.0, 1.0, 2.3, 3.0, 5.0}) {
            times.push_back(t0 + dir * f * period);
          }
          std::vector<double> out(6 * times.size());
          std::vector<double> mass(times.size());
          const auto r = integrate_reference(x0, 500.0, t0, times.data(), times.size(), n, nullptr, opt,
                                      out.data(), mass.data());
          REQUIRE(r.ok());
          for (std::size_t i = 0; i < times.size(); ++i) {
            const Vec6<double> got = Eigen::Map<const Vec6<double>>(&out[6 * i]);
            const Vec6<double> want = cw_coast(x0, n, times[i] - t0);
            const BlockError e = rel_error(got, want);
            CAPTURE(n, static_cast<int>(method), dir, i, times[i] - t0, e.pos, e.vel);
            // Adams at the default tolerances: measured worst 1.1e-11. BDF (cross-check only) is
            // much less accurate at the same rtol: measured worst 3.8e-10.
            const double bound = method == Method::kAdams ? 1e-10 : 2e-9;
            CHECK(e.pos < bound);
            CHECK(e.vel < bound);
            CHECK(mass[i] == 500.0);  // coast: mass untouched
            if (method == Method::kAdams) {
              worst_pos = std::max(worst_pos, e.pos);
              worst_vel = std::max(worst_vel, e.vel);
            }
          }
          // The time equal to t0 returns x0 itself.
          CHECK(Eigen::Map<const Vec6<double>>(out.data()) == x0);
        }
      }
    }
  }
  WARN("homogeneous (Adams, default tolerances): worst relative error pos " << worst_pos << ", vel "
                                                                     << worst_vel);
}

TEST_CASE("constant acceleration matches the exact constant-forcing CW solution", "[cvode]") {
  double worst_pos = 0.0;
  double worst_vel = 0.0;
  for (const double n : {1.2e-3, 7.3e-5}) {
    const double period = kTwoPi / n;
    const double a[3] = {2e-7, -5e-7, 1e-7};  // 0.2-0.5 mm/s^2
    // Forcing smooth everywhere: one arc that spans the whole integration.
    const ConstantBurn burn(a, 0.0, -1e30, 1e30);
    for (const Vec6<double>& x0 : sample_states(n)) {
      for (const int dir : {+1, -1}) {
        std::vector<double> times;
        for (const double f : {0.05, 0.5, 1.0, 2.0, 3.0}) times.push_back(dir * f * period);
        const auto r = integrate_reference(x0, 100.0, 0.0, times, n, &burn);
        REQUIRE(r.ok());
        for (std::size_t i = 0; i < times.size(); ++i) {
          const Vec6<double> want = cw_constant_accel(x0, n, times[i], a);
          const BlockError e = rel_error(r.value.states[i], want);
          CAPTURE(n, dir, i, times[i], e.pos, e.vel);
          // Measured worst (default tolerances): pos 3.1e-13, vel 2.6e-12; bound = ~10x margin.
          CHECK(e.pos < 3e-11);
          CHECK(e.vel < 3e-11);
          worst_pos = std::max(worst_pos, e.pos);
          worst_vel = std::max(worst_vel, e.vel);
        }
      }
    }
  }
  WARN("constant acceleration: worst relative error pos " << worst_pos << ", vel " << worst_vel);
}

TEST_CASE("a burn with breakpoints matches coast + burn + coast composition", "[cvode]") {
  const double n = 1.2e-3;
  const double a[3] = {1e-6, 3e-6, -2e-6};
  const double on = 700.0;
  const double off = 1900.0;
  const double flow = 0.02;  // kg/s
  const ConstantBurn burn(a, flow, on, off);
  Vec6<double> x0;
  x0 << 1.0, -2.0, 0.5, 3e-4, -2.4e-3, -8e-4;
  const double m0 = 800.0;

  // Output times before, at, inside and after the burn.
  const std::vector<double> times = {300.0, on, 1000.0, off, 2500.0, 6000.0};
  const auto r = integrate_reference(x0, m0, 0.0, times, n, &burn);
  REQUIRE(r.ok());
  CHECK(r.value.stats.restarts == 2);

  auto exact = [&](double t) {
    if (t <= on) return cw_coast(x0, n, t);
    const Vec6<double> s_on = cw_coast(x0, n, on);
    if (t <= off) return cw_constant_accel(s_on, n, t - on, a);
    return cw_coast(cw_constant_accel(s_on, n, off - on, a), n, t - off);
  };
  auto exact_mass = [&](double t) { return m0 - flow * (std::min(std::max(t, on), off) - on); };

  double worst = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const BlockError e = rel_error(r.value.states[i], exact(times[i]));
    CAPTURE(i, times[i], e.pos, e.vel);
    // Measured worst 1.5e-12 (hiding the breakpoints instead gives ~8e-10, see below).
    CHECK(e.pos < 2e-11);
    CHECK(e.vel < 2e-11);
    CHECK(r.value.masses[i] == Approx(exact_mass(times[i])).epsilon(1e-13));
    worst = std::max({worst, e.pos, e.vel});
  }
  WARN("burn with breakpoints: worst relative error " << worst);

  // Backward from the final state across the burn recovers the initial state and mass.
  const Vec6<double> xf = r.value.states.back();
  const double mf = r.value.masses.back();
  const std::vector<double> back = {off, 1000.0, on, 0.0};
  const auto rb = integrate_reference(xf, mf, 6000.0, back, n, &burn);
  REQUIRE(rb.ok());
  const BlockError eb = rel_error(rb.value.states.back(), x0);
  CAPTURE(eb.pos, eb.vel);
  WARN("burn, backward round trip: relative error pos " << eb.pos << ", vel " << eb.vel);
  CHECK(eb.pos < 2e-11);
  CHECK(eb.vel < 2e-11);
  CHECK(rb.value.masses.back() == Approx(m0).epsilon(1e-13));

  // Without breakpoints, CVODE steps across the discontinuities: still converges (error control),
  // but needs more steps and its error is not better. Documenting, not requiring, the difference.
  const HiddenBurn hidden(burn);
  const auto rh = integrate_reference(x0, m0, 0.0, times, n, &hidden);
  REQUIRE(rh.ok());
  const BlockError eh = rel_error(rh.value.states.back(), exact(times.back()));
  WARN("same burn with hidden breakpoints: final relative error pos " << eh.pos << ", vel "
                                                                        << eh.vel << ", steps "
                                                                        << rh.value.stats.steps
                                                                        << " vs "
                                                                        << r.value.stats.steps);
}

TEST_CASE("integration starting exactly on a breakpoint samples the integrated side", "[cvode]") {
  const double n = 1.2e-3;
  const double a[3] = {1e-6, 3e-6, -2e-6};
  const double on = 700.0;
  const double off = 1900.0;
  const ConstantBurn burn(a, 0.01, on, off);  // burning on [on, off)
  Vec6<double> x0;
  x0 << 1.0, -2.0, 0.5, 3e-4, -2.4e-3, -8e-4;
  // Forward from t0 = on: the burn is on from the start.
  const auto rf = integrate_reference(x0, 100.0, on, std::vector<double>{off}, n, &burn);
  REQUIRE(rf.ok());
  const BlockError ef = rel_error(rf.value.states[0], cw_constant_accel(x0, n, off - on, a));
  CAPTURE(ef.pos, ef.vel);
  CHECK(ef.pos < 2e-11);
  CHECK(ef.vel < 2e-11);
  CHECK(rf.value.masses[0] == Approx(100.0 - 0.01 * (off - on)).epsilon(1e-13));
  // Backward from t0 = off (where evaluate() already reports "off"): still the burning arc.
  const auto rb = integrate_reference(rf.value.states[0], rf.value.masses[0], off,
                               std::vector<double>{on}, n, &burn);
  REQUIRE(rb.ok());
  const BlockError eb = rel_error(rb.value.states[0], x0);
  CAPTURE(eb.pos, eb.vel);
  CHECK(eb.pos < 2e-11);
  CHECK(eb.vel < 2e-11);
  CHECK(rb.value.masses[0] == Approx(100.0).epsilon(1e-13));
}

TEST_CASE("linear mass flow gives m(t) = m0 - mdot t", "[cvode]") {
  const double n = 1.2e-3;
  const double ve[3] = {0.5 / std::sqrt(3.0), 0.5 / std::sqrt(3.0), 0.5 / std::sqrt(3.0)};
  const double m0 = 1.2 * 650.0;
  const double mdot = m0 / 2667.0 * 0.8;  // stays well above zero
  const Rocket rocket(ve, mdot);
  std::vector<double> times;
  for (int k = 1; k <= 20; ++k) times.push_back(2667.0 * k / 20.0);
  const auto r = integrate_reference(Vec6<double>::Zero(), m0, 0.0, times, n, &rocket);
  REQUIRE(r.ok());
  double worst = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double want = m0 - mdot * times[i];
    const double e = std::fabs(r.value.masses[i] - want) / want;
    CAPTURE(i, times[i], r.value.masses[i], want, e);
    CHECK(e < 1e-13);
    worst = std::max(worst, e);
  }
  WARN("linear mass: worst relative error " << worst);
  // The rocket pushes along +v_e: every component grows positive at first.
  CHECK(r.value.states[0][0] > 0.0);
  CHECK(r.value.states[0][2] > 0.0);
}

TEST_CASE("bad input returns the documented failure", "[cvode]") {
  using cw::Status;
  const double n = 1.2e-3;
  Vec6<double> x0;
  x0 << 1, 2, 3, 1e-3, 2e-3, 3e-3;
  std::vector<double> times = {10.0, 20.0};
  std::vector<double> out(12, -7.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Options opt;

  auto run = [&](const Vec6<double>& s, double m, double t0, const std::vector<double>& ts,
                 double nn, const Options& o, const Forcing* f = nullptr) {
    std::vector<double> buf(6 * ts.size() + 1);
    return integrate_reference(s, m, t0, ts.data(), ts.size(), nn, f, o, buf.data(), nullptr);
  };
  auto expect = [](const cw::Result<cw::reference::Stats>& r, Status s, const char* msg) {
    CHECK_FALSE(r.ok());
    CHECK(r.status == s);
    CHECK(std::strcmp(r.message, msg) == 0);
  };

  expect(run(x0, 1.0, 0.0, times, 0.0, opt), Status::kInvalidArgument,
         "n: mean motion must be finite and > 0");
  expect(run(x0, 1.0, 0.0, times, -n, opt), Status::kInvalidArgument,
         "n: mean motion must be finite and > 0");
  expect(run(x0, 1.0, 0.0, times, nan, opt), Status::kInvalidArgument,
         "n: mean motion must be finite and > 0");
  Vec6<double> bad = x0;
  bad[4] = inf;
  expect(run(bad, 1.0, 0.0, times, n, opt), Status::kInvalidArgument, "x0: must be finite");
  expect(run(x0, 0.0, 0.0, times, n, opt), Status::kInvalidArgument, "mass0: must be finite and > 0");
  expect(run(x0, nan, 0.0, times, n, opt), Status::kInvalidArgument, "mass0: must be finite and > 0");
  expect(run(x0, 1.0, inf, times, n, opt), Status::kInvalidArgument, "t0: must be finite");
  expect(run(x0, 1.0, 0.0, {10.0, nan}, n, opt), Status::kInvalidArgument, "times: must be finite");
  expect(run(x0, 1.0, 0.0, {20.0, 10.0}, n, opt), Status::kInvalidArgument,
         "times: must be sorted in the direction of integration");
  expect(run(x0, 1.0, 0.0, {-10.0, -5.0}, n, opt), Status::kInvalidArgument,
         "times: must be sorted in the direction of integration");
  expect(run(x0, 1.0, 0.0, {-10.0, 5.0}, n, opt), Status::kInvalidArgument,
         "times: must all be >= t0 or all be <= t0");
  Options o = opt;
  o.tol.rtol = 0.0;
  expect(run(x0, 1.0, 0.0, times, n, o), Status::kInvalidArgument,
         "tolerances: rtol must be finite and > 0");
  o = opt;
  o.tol.atol_position = nan;
  expect(run(x0, 1.0, 0.0, times, n, o), Status::kInvalidArgument,
         "tolerances: atol_position must be finite and > 0");
  o = opt;
  o.tol.atol_velocity = -1e-18;
  expect(run(x0, 1.0, 0.0, times, n, o), Status::kInvalidArgument,
         "tolerances: atol_velocity must be finite and > 0");
  o = opt;
  o.tol.atol_mass = 0.0;
  expect(run(x0, 1.0, 0.0, times, n, o), Status::kInvalidArgument,
         "tolerances: atol_mass must be finite and > 0");
  o = opt;
  o.tol.max_steps = 0;
  expect(run(x0, 1.0, 0.0, times, n, o), Status::kInvalidArgument, "tolerances: max_steps must be > 0");
  o = opt;
  o.max_step = -1.0;
  expect(run(x0, 1.0, 0.0, times, n, o), Status::kInvalidArgument, "max_step: must be finite and >= 0");
  o = opt;
  o.model = static_cast<cw::reference::Model>(7);
  expect(run(x0, 1.0, 0.0, times, n, o), Status::kInvalidArgument,
         "model: unknown or unimplemented model");
  o = opt;
  o.method = static_cast<cw::reference::Method>(-1);
  expect(run(x0, 1.0, 0.0, times, n, o), Status::kInvalidArgument, "method: unknown method");

  // Null buffers.
  expect(integrate_reference(x0, 1.0, 0.0, nullptr, 2, n, nullptr, opt, out.data(), nullptr),
         Status::kInvalidArgument, "times: null pointer with count > 0");
  expect(integrate_reference(x0, 1.0, 0.0, times.data(), 2, n, nullptr, opt, nullptr, nullptr),
         Status::kInvalidArgument, "states_out: null pointer with count > 0");
  // Nothing was written on invalid input.
  for (double v : out) CHECK(v == -7.0);
  // count = 0 is a valid no-op.
  CHECK(integrate_reference(x0, 1.0, 0.0, nullptr, 0, n, nullptr, opt, nullptr, nullptr).ok());

  // Forcing faults.
  const NanForcing nanf;
  expect(run(x0, 1.0, 0.0, times, n, opt, &nanf), Status::kIntegratorFailure,
         "forcing: accel and mass_flow must be finite, mass_flow >= 0");
  const BadBreakpoints badb;
  expect(run(x0, 1.0, 0.0, times, n, opt, &badb), Status::kInvalidArgument,
         "forcing: breakpoints must be finite");
  // Mass exhausted: 1 kg at 0.1 kg/s runs out at t = 10 s.
  const double ve[3] = {0.5, 0.0, 0.0};
  const Rocket greedy(ve, 0.1);
  expect(run(x0, 1.0, 0.0, {5.0, 20.0}, n, opt, &greedy), Status::kIntegratorFailure,
         "mass: became <= 0 during integration (mass flow exhausted it)");
  // Too few steps allowed.
  o = opt;
  o.tol.max_steps = 5;
  expect(run(x0, 1.0, 0.0, {1e5}, n, o), Status::kIntegratorFailure,
         "integrator: max_steps reached before the requested time");
}

TEST_CASE("output times very close together and equal to breakpoints", "[cvode]") {
  const double n = 1.2e-3;
  const double a[3] = {1e-6, 0.0, 0.0};
  const ConstantBurn burn(a, 0.0, 100.0, 100.0 + 1e-12);  // a (nearly) empty arc
  Vec6<double> x0;
  x0 << 1.0, 0.0, 0.0, 0.0, -2.4e-3, 0.0;
  const std::vector<double> times = {100.0, 100.0, std::nextafter(100.0, 200.0), 100.0 + 1e-12, 5000.0};
  const auto r = integrate_reference(x0, 10.0, 0.0, times, n, &burn);
  REQUIRE(r.ok());
  const BlockError e = rel_error(r.value.states.back(), cw_coast(x0, n, 5000.0));
  CAPTURE(e.pos, e.vel);
  CHECK(e.pos < 1e-10);
  CHECK(e.vel < 1e-10);
}

TEST_CASE("timing: one period", "[cvode][.timing]") {
  for (const double rtol : {1e-12, 1e-13}) {
  for (const double n : {1.2e-3, 7.3e-5}) {
    for (const auto method : {Method::kAdams, Method::kBdf}) {
      Options opt;
      opt.method = method;
      opt.tol.rtol = rtol;
      const Vec6<double> x0 = sample_states(n)[2];
      const double t = kTwoPi / n;
      double out[6];
      const int reps = 200;
      long steps = 0;
      double err = 0.0;
      const auto start = std::chrono::steady_clock::now();
      for (int k = 0; k < reps; ++k) {
        const auto r = integrate_reference(x0, 1.0, 0.0, &t, 1, n, nullptr, opt, out, nullptr);
        steps = r.value.steps;
      }
      const auto stop = std::chrono::steady_clock::now();
      const BlockError e = rel_error(Eigen::Map<const Vec6<double>>(out), cw_coast(x0, n, t));
      err = std::max(e.pos, e.vel);
      const double us = std::chrono::duration<double, std::micro>(stop - start).count() / reps;
      WARN("rtol " << rtol << " n " << n << (method == Method::kAdams ? " Adams" : " BDF") << ": " << us
                << " us per period, " << steps << " steps, rel error " << err);
    }
  }
}
}

// The names before 0.2 keep working for a release (deprecated forwarders and headers).
TEST_CASE("deprecated integrate_cw forwards to integrate_reference", "[reference]") {
  const double n = 0.0011;
  cw::Vec6<double> x0;
  x0 << 1.0, -2.0, 0.5, 1e-3, 2e-3, -1e-3;
  const std::vector<double> times{0.0, 100.0, 2000.0};
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
  const auto old = cw::reference::integrate_cw(x0, 1.0, 0.0, times, n);
#pragma GCC diagnostic pop
  const auto now = cw::reference::integrate_reference(x0, 1.0, 0.0, times, n);
  REQUIRE(old.ok());
  REQUIRE(now.ok());
  for (std::size_t i = 0; i < times.size(); ++i) CHECK(old.value.states[i] == now.value.states[i]);
}
