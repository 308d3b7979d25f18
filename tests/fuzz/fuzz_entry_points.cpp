// libFuzzer target over the header-only entry points of cw, with fuzzed doubles (raw bit patterns,
// so NaN, +-inf, subnormals, huge and tiny values all occur, plus a table of special values and
// plain ranges). Built with -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all by
// tests/fuzz/run.sh; any sanitizer report or failed check aborts the run.
//
// Checks (docs/contract.md):
//  - no crash, no UB, no hang (every entry point's work is bounded);
//  - a non-finite input that the contract says is rejected gives a failure Result whose message
//    starts with the parameter's name ("n: ", "t: ", ...);
//  - inside the "physical box" of the contract (|n t| <= 1e9, n in [1e-6, 1e-1] rad/s, positions
//    <= 1e6 km, velocities <= 1e2 km/s, every non-zero magnitude >= 1e-6) every successful result
//    is finite (and in its documented range);
//  - hostile integers (fuzz_hostile): any int for an enumeration or a count (a starts of -2^31, a
//    direction mode of 2^31 - 1) fails with a message naming it, never runs;
//  - the scaled forms (issue 13, class 5): gibbs_coplanarity, best_direction and the inertial state
//    conversions succeed with finite values, or fail naming a parameter, for every finite input
//    (no box), as the Python layer's finite-output guard requires.
#include <fuzzer/FuzzedDataProvider.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "cw/collision.hpp"
#include "cw/collision_probability.hpp"
#include "cw/constant_acceleration.hpp"
#include "cw/frames.hpp"
#include "cw/inertial.hpp"
#include "cw/linear_mass.hpp"
#include "cw/maneuver.hpp"
#include "cw/orbit.hpp"
#include "cw/orbit_determination.hpp"
#include "cw/rocket.hpp"
#include "cw/sici.hpp"
#include "cw/stm.hpp"
#include "cw/targeting.hpp"
#include "cw/uncertainty.hpp"

namespace {

using V3 = cw::Vec3<double>;
using V6 = cw::Vec6<double>;

[[noreturn]] void fail(const char* what, int line) {
  std::fprintf(stderr, "contract violation at line %d: %s\n", line, what);
  std::abort();
}
#define CHECK(cond)                   \
  do {                                \
    if (!(cond)) fail(#cond, __LINE__); \
  } while (0)

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kSpecial[] = {0.0, -0.0, 1.0, -1.0, kNaN, kInf, -kInf, 1e308, -1e308, 5e-324,
                           -5e-324, 1e-300, 2.2250738585072014e-308, 1e9, -1e9, 1e15, 1e-3,
                           2 * cw::kPi, cw::kPi, 8.83874284415204, 1.1e-3, 6600.0, 398600.4418, 1e6};

double dbl(FuzzedDataProvider& f) {
  switch (f.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: {  // raw bits
      const auto bits = f.ConsumeIntegral<std::uint64_t>();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    case 1:
      return kSpecial[f.ConsumeIntegralInRange<std::size_t>(0, sizeof kSpecial / sizeof kSpecial[0] - 1)];
    case 2:
      return f.ConsumeFloatingPointInRange<double>(-1e4, 1e4);
    default:
      return f.ConsumeFloatingPointInRange<double>(-10.0, 10.0);
  }
}
V3 v3(FuzzedDataProvider& f) { return V3(dbl(f), dbl(f), dbl(f)); }
V6 v6(FuzzedDataProvider& f) {
  V6 x;
  for (int i = 0; i < 6; ++i) x(i) = dbl(f);
  return x;
}

/// A finite magnitude inside the box: 0 or within [1e-6, hi].
bool mag_ok(double v, double hi) { return v == 0.0 || (std::abs(v) >= 1e-6 && std::abs(v) <= hi); }
bool box3(const V3& v, double hi) { return mag_ok(v(0), hi) && mag_ok(v(1), hi) && mag_ok(v(2), hi); }
bool box6(const V6& x) {
  return box3(x.head<3>(), 1e6) && box3(x.tail<3>(), 1e2);
}
bool n_ok(double n) { return n >= 1e-6 && n <= 1e-1; }
bool nt_ok(double n, double t) { return mag_ok(t, 1e15) && std::abs(n * t) <= 1e9; }
bool finite_input(double v) { return std::isfinite(v); }

bool starts_with(const char* msg, const char* prefix) {
  return std::strncmp(msg, prefix, std::strlen(prefix)) == 0;
}
/// A failure's message names a parameter: "<name>: rule" with a non-empty rule.
bool names_parameter(const char* msg) {
  const char* colon = std::strchr(msg, ':');
  return msg[0] != '\0' && colon != nullptr && colon != msg && colon[1] == ' ' && colon[2] != '\0';
}
template <typename T>
void check_failure_shape(const cw::Result<T>& r) {
  if (!r.ok()) {
    CHECK(r.message != nullptr);
    CHECK(names_parameter(r.message));
  }
}

void fuzz_stm(FuzzedDataProvider& f) {
  const double n = dbl(f), t = dbl(f);
  const V6 x0 = v6(f);
  const cw::Mat6<double> phi = cw::stm(t, cw::MeanMotion(n));
  const V6 x = cw::propagate(x0, t, cw::MeanMotion(n));
  const cw::Mat6<double> p = cw::propagate_covariance(cw::Mat6<double>::Identity().eval(), t, cw::MeanMotion(n));
  const cw::Mat4<double> ip = cw::stm_in_plane(t, cw::MeanMotion(n));
  const cw::Mat2<double> op = cw::stm_out_of_plane(t, cw::MeanMotion(n));
  if (n_ok(n) && nt_ok(n, t)) {
    CHECK(phi.allFinite());
    CHECK(ip.allFinite());
    CHECK(op.allFinite());
    CHECK(p.allFinite() || std::abs(n * t) > 1e7);  // Phi Phi^T entries ~ (n t / n)^2 may overflow
    if (box6(x0)) CHECK(x.allFinite());
  }
}

void fuzz_targeting(FuzzedDataProvider& f) {
  const V3 r0 = v3(f), rf = v3(f);
  const double t = dbl(f), n = dbl(f);
  const bool radial = f.ConsumeBool(), oop = f.ConsumeBool();
  const auto v = cw::targeting_velocity(r0, rf, t, cw::MeanMotion(n));
  const auto c = cw::collision_velocity(r0, t, cw::MeanMotion(n));
  const auto a = cw::along_track_velocity(r0, dbl(f), rf, t, cw::MeanMotion(n));
  V6 x0, xf;
  x0 << r0, v3(f);
  xf << rf, v3(f);
  const auto rv = cw::rendezvous(x0, xf, t, cw::MeanMotion(n), radial, oop);
  check_failure_shape(v);
  check_failure_shape(c);
  check_failure_shape(a);
  check_failure_shape(rv);
  if (!std::isfinite(n) || !(n > 0)) {
    CHECK(!v.ok() && starts_with(v.message, "n: "));
    CHECK(!c.ok() && starts_with(c.message, "n: "));
  }
  if (!std::isfinite(t) || t == 0.0) CHECK(!v.ok() && !c.ok() && !rv.ok());
  if (!r0.allFinite()) CHECK(!v.ok() && !c.ok() && !rv.ok());
  if (!xf.allFinite() || !x0.allFinite()) CHECK(!rv.ok());
  for (const auto* s : {&v.status, &c.status}) {
    CHECK(*s == cw::Status::kOk || *s == cw::Status::kInvalidArgument ||
          *s == cw::Status::kSingularInPlane || *s == cw::Status::kSingularOutOfPlane);
  }
  if (n_ok(n) && nt_ok(n, t) && box3(r0, 1e6) && box3(rf, 1e6)) {
    if (v.ok()) CHECK(v.value.allFinite());
    if (c.ok()) CHECK(c.value.allFinite());
    if (a.ok()) CHECK(a.value.allFinite());
    if (rv.ok() && box6(x0) && box6(xf)) CHECK(rv.value.depart.allFinite() && rv.value.arrive.allFinite());
  }
  const double z0 = dbl(f), vz0 = dbl(f);
  const auto nu = cw::null_out_of_plane(z0, vz0, cw::MeanMotion(n));
  check_failure_shape(nu);
  if (!(std::isfinite(z0) && std::isfinite(vz0) && std::isfinite(n) && n > 0)) CHECK(!nu.ok());
  if (n_ok(n) && mag_ok(z0, 1e6) && mag_ok(vz0, 1e2)) {
    CHECK(nu.ok());
    CHECK(std::isfinite(nu.value.t) && std::isfinite(nu.value.dvz));
    CHECK(nu.value.t >= 0.0 && nu.value.t <= cw::kPi / n * (1 + 1e-12));
  }
}

void fuzz_uncertainty_sici(FuzzedDataProvider& f) {
  const double t = dbl(f), n = dbl(f);
  const V3 dr = v3(f), dv = v3(f);
  const V6 d = cw::worst_case_deviation(dr, dv, t, cw::MeanMotion(n));
  const V3 m = cw::worst_case_miss(dr, dv, t, cw::MeanMotion(n));
  if (n_ok(n) && nt_ok(n, t) && box3(dr, 1e6) && box3(dv, 1e2)) {
    CHECK(d.allFinite() && (d.array() >= 0).all());
    CHECK(m.allFinite());
  }
  const double x = dbl(f);
  const auto sc = cw::sici(x);
  const auto sf = cw::sici(static_cast<float>(x));
  (void)sf;
  if (std::isnan(x)) {
    CHECK(std::isnan(sc.si) && std::isnan(sc.ci));
  } else if (x == 0.0) {
    CHECK(sc.si == 0.0 && sc.ci == -kInf);
  } else {
    CHECK(std::isfinite(sc.si) && std::isfinite(sc.ci));
    CHECK(std::abs(sc.si) <= 1.8519370519824663);  // |Si| <= Si(pi)
  }
  const auto fg = cw::sici_aux(x);
  if (x > 0.0 && std::isfinite(x)) CHECK(std::isfinite(fg.f) && std::isfinite(fg.g) && fg.f > 0.0);
  if (x < 0.0 || std::isnan(x)) CHECK(std::isnan(fg.f) && std::isnan(fg.g));
}

void fuzz_thrust(FuzzedDataProvider& f) {
  const double n = dbl(f), m0 = dbl(f), mdot = dbl(f);
  const double frac = f.ConsumeProbability<double>();  // burnt fraction mdot t / m0 in [0, 1]
  const V3 ve = v3(f), acc = v3(f);
  const V6 x0 = v6(f);
  const double tc = dbl(f);
  const V6 ca = cw::constant_acceleration_particular(tc, cw::MeanMotion(n), acc);
  if (n_ok(n) && nt_ok(n, tc) && box3(acc, 1e-1)) CHECK(ca.allFinite());
  // linear_mass_propagate: preconditions unchecked (contract): call it inside its domain only.
  if (std::isfinite(n) && n > 0 && std::isfinite(m0) && m0 > 0 && std::isfinite(mdot) && mdot > 0 &&
      ve.allFinite() && x0.allFinite()) {
    const double t = frac * (1.0 - 1e-9) * (m0 / mdot);
    if (std::isfinite(t)) {
      const V6 x = cw::linear_mass_propagate(x0, t, cw::MeanMotion(n), m0, mdot, ve);
      if (n_ok(n) && nt_ok(n, t) && box3(ve, 1e2) && box6(x0) && m0 <= 1e9 && mdot >= 1e-6 &&
          m0 >= 1e-6 && mdot <= 1e6) {
        CHECK(x.allFinite());
      }
    }
  }
}

void fuzz_collision(FuzzedDataProvider& f) {
  const V3 r0 = v3(f);
  const double n = dbl(f);
  // Times: mostly modest phases so the certified scan stays cheap, sometimes raw.
  const bool raw = f.ConsumeBool();
  const double tc = raw ? dbl(f) : f.ConsumeFloatingPointInRange<double>(-1e3, 1e4);
  const auto c = cw::collision_case(r0, tc, cw::MeanMotion(n));
  check_failure_shape(c);
  if (!(tc > 0.0) || !std::isfinite(tc) || !std::isfinite(n) || !(n > 0) || !r0.allFinite()) {
    CHECK(!c.ok());
  }
  if (c.ok() && n_ok(n) && box3(r0, 1e6)) {
    CHECK(c.value.v0.allFinite() && std::isfinite(c.value.speed) && std::isfinite(c.value.r_max) &&
          std::isfinite(c.value.t_r_max) && std::isfinite(c.value.y_max) &&
          std::isfinite(c.value.t_y_max));
    CHECK(c.value.r_max >= r0.norm());  // the exact start (found at n t_c = 1e-6: 1.4e-10 below)
    CHECK(c.value.y_max >= r0(0));
    CHECK(c.value.t_r_max >= 0.0 && c.value.t_r_max <= tc);
  }
  const V6 x0 = v6(f);
  double t0 = raw ? dbl(f) : f.ConsumeFloatingPointInRange<double>(-1e4, 1e4);
  double t1 = raw ? dbl(f) : f.ConsumeFloatingPointInRange<double>(-1e4, 1e4);
  if (f.ConsumeBool() && t0 > t1) std::swap(t0, t1);
  const auto mx = cw::max_range(x0, t0, t1, cw::MeanMotion(n));
  const auto mn = cw::closest_approach(x0, t0, t1, cw::MeanMotion(n));
  const auto mr = cw::max_radial(x0, t0, t1, cw::MeanMotion(n));
  check_failure_shape(mx);
  check_failure_shape(mn);
  check_failure_shape(mr);
  if (!(t0 <= t1) || !x0.allFinite() || !std::isfinite(n) || !(n > 0)) {
    CHECK(!mx.ok() && !mn.ok() && !mr.ok());
  }
  if (n_ok(n) && box6(x0) && mx.ok()) {
    CHECK(std::isfinite(mx.value.t) && std::isfinite(mx.value.value));
    CHECK(std::isfinite(mn.value.t) && std::isfinite(mn.value.value));
    CHECK(mx.value.t >= t0 && mx.value.t <= t1 && mn.value.t >= t0 && mn.value.t <= t1);
    CHECK(mn.value.value <= mx.value.value * (1 + 1e-9) + 1e-12);
    CHECK(mr.ok() && std::isfinite(mr.value.value));
    // its end values from the STM (the harmonic form's cancel on a short arc)
    CHECK(mr.value.value >= cw::propagate(x0, t0, cw::MeanMotion(n))(0));
    CHECK(mr.value.value >= cw::propagate(x0, t1, cw::MeanMotion(n))(0));
  }
  const V3 p = cw::sphere_point_rsw(dbl(f), dbl(f), dbl(f));
  (void)p;
}

void fuzz_frames_inertial(FuzzedDataProvider& f) {
  const V6 x = v6(f);
  const auto fr = static_cast<cw::Frame>(f.ConsumeIntegralInRange<int>(0, 2));
  const auto to = static_cast<cw::Frame>(f.ConsumeIntegralInRange<int>(0, 2));
  const V6 y = cw::convert_state(x, fr, to);
  const V6 back = cw::convert_state(y, to, fr);
  if (x.allFinite()) {
    for (int i = 0; i < 6; ++i) CHECK(back(i) == x(i));  // signed permutation: exact
  }
  cw::CircularOrbit<double> o;
  o.a = dbl(f);
  o.inc = dbl(f);
  o.raan = dbl(f);
  o.u0 = dbl(f);
  if (f.ConsumeBool()) o.mu = dbl(f);
  const double t = dbl(f);
  const auto ir = cw::inertial_from_relative(x, t, o);
  const auto ri = cw::relative_from_inertial(x, t, o);
  check_failure_shape(ir);
  check_failure_shape(ri);
  const bool orbit_finite = std::isfinite(o.a) && o.a > 0 && std::isfinite(o.inc) &&
                            std::isfinite(o.raan) && std::isfinite(o.u0) && std::isfinite(o.mu) && o.mu > 0;
  if (!orbit_finite || !x.allFinite() || !std::isfinite(t)) CHECK(!ir.ok() && !ri.ok());
  const bool orbit_box = o.a >= 1e2 && o.a <= 1e6 && std::abs(o.inc) <= 1e3 && std::abs(o.raan) <= 1e3 &&
                         std::abs(o.u0) <= 1e3 && o.mu >= 1e-3 && o.mu <= 1e7 && mag_ok(t, 1e12);
  if (orbit_box && box6(x)) {
    CHECK(ir.ok() && ir.value.chief.allFinite() && ir.value.deputy.allFinite());
    CHECK(ri.ok() && ri.value.allFinite());
  }
  const V6 chief = v6(f);
  const auto rs = cw::relative_state_from_inertial(chief, x);
  const auto is = cw::inertial_state_from_relative(chief, x);
  check_failure_shape(rs);
  check_failure_shape(is);
  if (!chief.allFinite() || !x.allFinite()) CHECK(!rs.ok() && !is.ok());
  if (box6(chief) && box6(x) && chief.head<3>().norm() >= 1.0 && rs.ok()) {
    CHECK(rs.value.allFinite() || chief.head<3>().cross(chief.tail<3>()).norm() < 1e-6);
  }
}

void fuzz_orbit_determination(FuzzedDataProvider& f) {
  const V3 r1 = v3(f), r2 = v3(f), r3 = v3(f);
  const double mu = f.ConsumeBool() ? dbl(f) : cw::kMuEarth;
  const auto g = cw::gibbs(r1, r2, r3, mu);
  check_failure_shape(g);
  if (!(r1.allFinite() && r2.allFinite() && r3.allFinite()) || !std::isfinite(mu) || !(mu > 0)) {
    CHECK(!g.ok());
  }
  if (g.ok() && box3(r1, 1e6) && box3(r2, 1e6) && box3(r3, 1e6) && mu >= 1e-3 && mu <= 1e7) {
    CHECK(g.value.allFinite());
  }
  const V3 v = v3(f);
  const auto el = cw::orbital_elements(r1, v, mu);
  check_failure_shape(el);
  if (!(r1.allFinite() && v.allFinite()) || !std::isfinite(mu) || !(mu > 0)) CHECK(!el.ok());
  if (el.ok()) {
    const auto& e = el.value;
    CHECK(!std::isnan(e.a) && std::isfinite(e.e) && std::isfinite(e.p));
    CHECK(e.inc >= 0.0 && e.inc <= cw::kPi);
    for (double ang : {e.raan, e.argp, e.nu}) CHECK(ang >= 0.0 && ang < 2 * cw::kPi);
  }
  const double a = dbl(f), period = dbl(f);
  const auto nm = cw::mean_motion(a, mu);
  const auto np = cw::mean_motion_from_period(period);
  const auto sa = cw::semi_major_axis_from_period(period, mu);
  check_failure_shape(nm);
  check_failure_shape(np);
  check_failure_shape(sa);
  if (nm.ok()) CHECK(std::isfinite(nm.value) && nm.value >= 0.0);
  if (np.ok()) CHECK(std::isfinite(np.value) && np.value > 0.0);
  if (sa.ok()) CHECK(std::isfinite(sa.value) && sa.value >= 0.0);
  if (!(std::isfinite(a) && a > 0)) CHECK(!nm.ok() && starts_with(nm.message, "a: "));
}


/// Checked functions never return NaN or inf (issue 13, class 4), and an answer that is
/// representable is returned, not an overflow error (class 5).
void fuzz_checked_results(FuzzedDataProvider& f) {
  const double period = dbl(f), mu = f.ConsumeBool() ? dbl(f) : cw::kMuEarth;
  const auto sa = cw::semi_major_axis_from_period(period, mu);
  check_failure_shape(sa);
  if (sa.ok()) CHECK(std::isfinite(sa.value) && sa.value > 0.0);
  if (std::isfinite(period) && period > 0 && std::isfinite(mu) && mu > 0) {
    // fails only when the true axis is below the smallest subnormal (both inputs tiny)
    CHECK(sa.ok() || (starts_with(sa.message, "period, mu: too small") && period < 1 && mu < 1));
  }
  const double ve = dbl(f), m0 = dbl(f), m1 = dbl(f), mdot = dbl(f), dry = dbl(f), dur = dbl(f);
  const auto dv = cw::delta_v(ve, m0, m1);
  check_failure_shape(dv);
  if (dv.ok()) CHECK(std::isfinite(dv.value) && dv.value >= 0.0);
  const bool masses = std::isfinite(m0) && std::isfinite(m1) && m1 > 0 && m0 >= m1;
  if (masses && std::isfinite(ve) && ve > 0 && ve <= 1e300) CHECK(dv.ok());  // ln ratio <= 1490
  for (const auto& r : {cw::thrust(mdot, ve), cw::time_to_depletion(m0, dry, mdot),
                        cw::propellant_used(m0, dry, mdot, dur),
                        cw::exhaust_velocity_from_isp(ve, mdot), cw::isp_from_exhaust_velocity(ve, mdot)}) {
    check_failure_shape(r);
    if (r.ok()) CHECK(std::isfinite(r.value));
  }
  // a time to depletion fails only beyond float64, naming the input further out of range
  const auto td = cw::time_to_depletion(m0, dry, mdot);
  if (cw::check_masses(m0, dry).ok() && cw::check_mass_flow(mdot).ok() && !td.ok()) {
    CHECK(std::log(m0 - dry) - std::log(mdot) > 709.7);  // ln(DBL_MAX) = 709.78
    CHECK(starts_with(td.message, "m0: too large") || starts_with(td.message, "mdot: too small"));
  }
  const cw::Vec2<double> miss(dbl(f), dbl(f));
  cw::Mat2<double> cov;
  const double sx = dbl(f), sy = dbl(f), hbr = dbl(f);
  cov << sx * sx, 0.0, 0.0, sy * sy;
  // A disk far larger than the covariance around the miss: Pc is exactly 1, the true value
  // rounded (HBR >> sigma, any size; the issue-13 bug gave 0.34). Foster: in the plane's units
  // (1 - Pc <= exp(-(hbr - |m|)^2 / (2 sigma_max^2))); Chan: in its equivalent circle's (radius
  // hbr / sqrt(sx sy), miss |(mx / sx, my / sy)|), where its Rician is the same bound; a miss
  // along the minor axis of an elongated covariance is beyond Chan's approximation.
  const double s = std::max(std::abs(sx), std::abs(sy));
  const bool swallowed = std::isfinite(s) && s > 0 && hbr > 1e3 * s && miss.norm() < 0.5 * hbr;
  const double root = std::sqrt(std::abs(sx)) * std::sqrt(std::abs(sy));
  const double hbr_c = hbr / root, miss_c = std::hypot(miss(0) / sx, miss(1) / sy);
  const bool chan_swallowed = root > 0 && hbr_c > 1e3 && miss_c < 0.5 * hbr_c;
  for (const auto method : {cw::PcMethod::kFoster, cw::PcMethod::kChan}) {
    const auto pc = cw::collision_probability_2d(miss, cov, hbr, method);
    check_failure_shape(pc);
    if (pc.ok()) CHECK(pc.value >= 0.0 && pc.value <= 1.0);
    if (pc.ok() && (method == cw::PcMethod::kFoster ? swallowed : chan_swallowed)) {
      CHECK(pc.value == 1.0);
    }
  }
  cw::CircularOrbit<double> orbit;
  orbit.a = dbl(f);
  const V6 rel = v6(f);
  const double t = dbl(f);
  const auto ir = cw::inertial_from_relative(rel, t, orbit);
  const auto ri = cw::relative_from_inertial(rel, t, orbit);
  check_failure_shape(ir);
  check_failure_shape(ri);
  if (ir.ok()) CHECK(ir.value.chief.allFinite() && ir.value.deputy.allFinite());
  if (ri.ok()) CHECK(ri.value.allFinite());
}

}  // namespace

/// A hostile int: the extremes of int, small negatives, or any value.
int hostile_int(FuzzedDataProvider& f) {
  switch (f.ConsumeIntegralInRange<int>(0, 2)) {
    case 0: return f.ConsumeBool() ? std::numeric_limits<int>::max() : std::numeric_limits<int>::min();
    case 1: return f.ConsumeIntegralInRange<int>(-3, 0);
    default: return f.ConsumeIntegral<int>();
  }
}

void fuzz_hostile(FuzzedDataProvider& f) {
  // enumerations and counts out of their range
  const int k = hostile_int(f);
  const auto mode = static_cast<cw::DirectionMode>(k);
  const auto d = cw::best_direction(v3(f), cw::Mat3<double>(cw::Mat3<double>::Identity() * dbl(f)), mode, v3(f));
  check_failure_shape(d);
  if (k < 0 || k > 5) CHECK(!d.ok() && std::strncmp(d.message, "mode: ", 6) == 0);
  if (d.ok()) CHECK(d.value.u.allFinite() && std::isfinite(d.value.miss));
  const int starts = hostile_int(f);
  if (starts < 1 || starts > 1000000) {
    cw::Encounter<double> enc;
    enc.x0 << 1.0, -2.0, 0.5, 1e-3, 2e-3, -1e-3;
    enc.n = 1.1e-3;
    const cw::ManeuverVehicle<double> veh{1000.0, 900.0, 0.05, 0.05, 2.2, cw::Thruster::kChief};
    const auto r = cw::max_min_direction(enc, veh, 0.0, 100.0, 0.05, 1900.0, 2100.0, starts);
    CHECK(!r.ok() && std::strncmp(r.message, "starts: ", 8) == 0);
  }
  // scaled forms: finite for every finite input
  const V3 r1 = v3(f), r2 = v3(f), r3 = v3(f);
  const auto c = cw::gibbs_coplanarity(r1, r2, r3);
  check_failure_shape(c);
  if (c.ok()) CHECK(std::isfinite(c.value) && std::abs(c.value) <= 1.0 + 1e-12);
  const cw::Mat3<double> g = (cw::Mat3<double>() << r1, r2, r3).finished();
  const auto b = cw::best_direction(v3(f), g, cw::DirectionMode::kFree);
  check_failure_shape(b);
  if (b.ok()) CHECK(b.value.u.allFinite() && std::isfinite(b.value.miss));
  const V6 chief = v6(f), x = v6(f);
  const auto rs = cw::relative_state_from_inertial(chief, x);
  const auto is = cw::inertial_state_from_relative(chief, x);
  check_failure_shape(rs);
  check_failure_shape(is);
  if (rs.ok()) CHECK(rs.value.allFinite());
  if (is.ok()) CHECK(is.value.allFinite());
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider f(data, size);
  switch (f.ConsumeIntegralInRange<int>(0, 8)) {
    case 0: fuzz_stm(f); break;
    case 1: fuzz_targeting(f); break;
    case 2: fuzz_uncertainty_sici(f); break;
    case 3: fuzz_thrust(f); break;
    case 4: fuzz_collision(f); break;
    case 5: fuzz_frames_inertial(f); break;
    case 6: fuzz_checked_results(f); break;
    case 7: fuzz_hostile(f); break;
    default: fuzz_orbit_determination(f); break;
  }
  return 0;
}
