#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "cw/collision.hpp"
#include "cw/targeting.hpp"

// The extrema over a burn plan (cw/collision.hpp plan_extremum) against an independent
// computation: the variable-mass CW equations integrated in long double by classical RK4 on a
// step <= 0.02 s that divides every piece between arc boundaries (no closed form involved), sampled
// at every step, and the best sample refined by golden section, each trial point one RK4 step from
// the sample before it.

namespace {

using LD = long double;
using VecLD = Eigen::Matrix<LD, 6, 1>;

constexpr double kN = 0.0011313;  // rad/s, ~400 km LEO

/// The arc thrusting at time `mid` (null between arcs).
const cw::BurnArc<double>* active_arc(const cw::BurnPlan<double>& plan, LD mid) {
  for (const cw::BurnArc<double>& arc : plan) {
    if (mid >= LD(arc.start()) && mid < LD(arc.end())) return &arc;
  }
  return nullptr;
}

/// CW equations with the relative thrust acceleration of `arc` (if any) at time t, from its mass law.
VecLD derivative(const cw::BurnArc<double>* arc, LD n, LD t, const VecLD& x) {
  Eigen::Matrix<LD, 3, 1> f = Eigen::Matrix<LD, 3, 1>::Zero();
  if (arc) {
    const LD s = t - LD(arc->start());
    const LD sgn = arc->thruster() == cw::Thruster::kChief ? 1 : -1;
    if (arc->kind == cw::ArcKind::kLinearMass) {
      const auto& a = arc->linear;
      f = sgn * a.ve.cast<LD>() * (LD(a.mdot) / (LD(a.m0) - LD(a.mdot) * s));
    } else if (arc->kind == cw::ArcKind::kExponentialMass) {
      const auto& a = arc->exponential;
      f = sgn * a.ve.cast<LD>() * (LD(a.gamma) / (LD(a.chi) * std::exp(LD(a.gamma) * s) + 1));
    } else {
      f = -sgn * arc->constant.accel.cast<LD>();
    }
  }
  VecLD d;
  d << x(3), x(4), x(5), 3 * n * n * x(0) + 2 * n * x(4) + f(0), -2 * n * x(3) + f(1),
      -n * n * x(2) + f(2);
  return d;
}

/// One RK4 step from (t, x) of length h; the thrusting arc is the one active at the step's middle
/// (pieces never straddle an arc boundary, so the force is smooth over the step).
VecLD rk4(const cw::BurnPlan<double>& plan, LD n, LD t, LD h, const VecLD& x) {
  const cw::BurnArc<double>* arc = active_arc(plan, t + h / 2);
  const VecLD k1 = derivative(arc, n, t, x);
  const VecLD k2 = derivative(arc, n, t + h / 2, x + h / 2 * k1);
  const VecLD k3 = derivative(arc, n, t + h / 2, x + h / 2 * k2);
  const VecLD k4 = derivative(arc, n, t + h, x + h * k3);
  return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

struct Reference {
  LD t, value;
};

LD objective(cw::PlanExtremumKind kind, const VecLD& x) {
  return kind == cw::PlanExtremumKind::kMaxRadial ? x(0) : x.head<3>().norm();
}

Reference reference_extremum(cw::PlanExtremumKind kind, const cw::Vec6<double>& x0,
                             const cw::BurnPlan<double>& plan, double t0, double t1) {
  const bool maximize = kind != cw::PlanExtremumKind::kMinRange;
  std::vector<LD> cuts{0, LD(t0), LD(t1)};
  for (const cw::BurnArc<double>& a : plan) {
    cuts.push_back(LD(a.start()));
    cuts.push_back(LD(a.end()));
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  VecLD x = x0.cast<LD>();
  bool found = false;
  Reference best{0, 0};
  LD best_prev_t = 0, best_hi = 0;
  VecLD best_prev_x = x;
  auto better = [&](LD v) { return !found || (maximize ? v > best.value : v < best.value); };
  const LD n = kN;
  for (std::size_t i = 0; i + 1 < cuts.size() && cuts[i] < LD(t1); ++i) {
    const LD a = cuts[i], b = cuts[i + 1];
    const long steps = std::max(1L, long(std::ceil((b - a) / 0.02L)));
    const LD h = (b - a) / LD(steps);
    const bool inside = a >= LD(t0);
    LD tp = a;
    VecLD xp = x;
    // A sample at t (state xs) that beats the best so far, with the sample before it.
    auto record = [&](LD t, const VecLD& xs, LD prev_t, const VecLD& prev_x) {
      if (!inside || !better(objective(kind, xs))) return;
      found = true;
      best = {t, objective(kind, xs)};
      best_prev_t = prev_t;
      best_prev_x = prev_x;
      best_hi = std::min(b, t + h);
    };
    record(a, x, a, x);
    for (long k = 1; k <= steps; ++k) {
      const LD t = k == steps ? b : a + LD(k) * h;
      const VecLD xn = rk4(plan, n, tp, t - tp, xp);
      record(t, xn, tp, xp);
      tp = t;
      xp = xn;
    }
    x = xp;
  }
  // Golden section on [prev sample, next sample], each point one RK4 step from the prev sample.
  auto f = [&](LD t) {
    const LD v = objective(kind, rk4(plan, n, best_prev_t, t - best_prev_t, best_prev_x));
    return maximize ? -v : v;
  };
  LD lo = best_prev_t, hi = best_hi;
  const LD ratio = (std::sqrt(5.0L) - 1) / 2;
  for (int it = 0; it < 100; ++it) {
    const LD c = hi - ratio * (hi - lo), d = lo + ratio * (hi - lo);
    if (f(c) < f(d)) hi = d; else lo = c;
  }
  const LD tm = (lo + hi) / 2;
  const LD vm = maximize ? -f(tm) : f(tm);
  if (maximize ? vm > best.value : vm < best.value) best = {tm, vm};
  return best;
}

template <typename S>
cw::BurnPlan<S> cast_plan(const cw::BurnPlan<double>& p) {
  cw::BurnPlan<S> out;
  for (const cw::BurnArc<double>& a : p) {
    cw::BurnArc<S> b;
    b.kind = a.kind;
    b.linear = {S(a.linear.start), S(a.linear.duration), S(a.linear.m0), S(a.linear.mdot),
                a.linear.ve.cast<S>(), a.linear.thruster, S(a.linear.dry_mass)};
    b.exponential = {S(a.exponential.start), S(a.exponential.duration), S(a.exponential.chi),
                     S(a.exponential.gamma), a.exponential.ve.cast<S>(), a.exponential.thruster,
                     S(a.exponential.m0)};
    b.constant = {S(a.constant.start), S(a.constant.duration), a.constant.accel.cast<S>(),
                  a.constant.thruster};
    REQUIRE(out.add(b).ok());
  }
  return out;
}

struct Case {
  const char* name;
  cw::PlanExtremumKind kind;
  cw::Vec6<double> x0;
  cw::BurnPlan<double> plan;
  double t0, t1;
};

/// A debris on a collision course at tc (coast), and a chief burn that moves the closest approach.
std::vector<Case> cases() {
  std::vector<Case> out;
  const cw::Vec3<double> r0(2.0, -8.0, 1.0);
  const cw::Vec3<double> v0 = cw::collision_velocity<double>(r0, 900.0, cw::MeanMotion<double>(kN)).value;
  cw::Vec6<double> x0;
  x0 << r0, v0;
  {
    cw::BurnPlan<double> p;
    cw::LinearMassArc<double> a;
    a.start = 600.0;
    a.duration = 500.0;
    a.m0 = 1200.0;
    a.mdot = 0.8;
    a.ve = cw::Vec3<double>(0.4, -2.5, 1.2);
    a.thruster = cw::Thruster::kChief;
    REQUIRE(p.add(a).ok());
    out.push_back({"closest approach inside a linear-mass burn", cw::PlanExtremumKind::kMinRange, x0,
                   p, 0.0, 2000.0});
    out.push_back({"max range over a linear-mass burn", cw::PlanExtremumKind::kMaxRange, x0, p,
                   100.0, 1100.0});
  }
  {
    cw::BurnPlan<double> p;
    cw::ExponentialMassArc<double> e;
    e.start = 200.0;
    e.duration = 700.0;
    e.chi = 1.5;
    e.gamma = 2e-3;
    e.ve = cw::Vec3<double>(-1.0, 0.5, 0.3);
    e.thruster = cw::Thruster::kDeputy;
    REQUIRE(p.add(e).ok());
    cw::ConstantAccelerationArc<double> c;
    c.start = 1500.0;
    c.duration = 3000.0;
    c.accel = cw::Vec3<double>(2e-5, -1e-5, 0.0);
    c.thruster = cw::Thruster::kChief;
    REQUIRE(p.add(c).ok());
    cw::LinearMassArc<double> a;  // to burnout: the arc ends before its cut-off
    a.start = 5000.0;
    a.duration = 2000.0;
    a.m0 = 500.0;
    a.mdot = 0.5;
    a.dry_mass = 200.0;
    a.ve = cw::Vec3<double>(-2.0, 0.0, 0.0);
    a.thruster = cw::Thruster::kChief;
    REQUIRE(p.add(a).ok());
    out.push_back({"closest approach, three arc types", cw::PlanExtremumKind::kMinRange, x0, p,
                   0.0, 7000.0});
    out.push_back({"max range, three arc types", cw::PlanExtremumKind::kMaxRange, x0, p, 0.0,
                   7000.0});
    out.push_back({"max radial, three arc types", cw::PlanExtremumKind::kMaxRadial, x0, p, 0.0,
                   7000.0});
    out.push_back({"max radial, window ends inside the burnout arc", cw::PlanExtremumKind::kMaxRadial,
                   x0, p, 1000.0, 5400.0});
  }
  return out;
}

}  // namespace

TEMPLATE_TEST_CASE("plan_extremum: against a long-double RK4 integration", "[collision][plan]",
                   float, double) {
  using S = TestType;
  const bool is_float = std::is_same_v<S, float>;
  // Measured worst relative value errors: 4.3e-16 (double), 1.8e-7 (float); times within 6.7e-8 s
  // (double; the reference's golden section locates a smooth extremum only to ~1e-7 s) and
  // 1.6e-5 s (float). Tolerances ~4x those.
  const double value_tol = is_float ? 8e-7 : 2e-15;
  const double time_tol = is_float ? 1e-4 : 3e-7;
  double worst_value = 0.0;
  for (const Case& c : cases()) {
    INFO(c.name);
    const Reference ref = reference_extremum(c.kind, c.x0, c.plan, c.t0, c.t1);
    const cw::BurnPlan<S> plan = cast_plan<S>(c.plan);
    const auto r = cw::plan_extremum<S>(c.x0.template cast<S>(), S(c.t0), S(c.t1), cw::MeanMotion<S>(S(kN)), plan, c.kind, S(1));
    REQUIRE(r.ok());
    const double scale = std::max(1.0, double(std::abs(ref.value)));
    const double err = std::abs(double(r.value.value) - double(ref.value)) / scale;
    worst_value = std::max(worst_value, err);
    std::printf("plan_extremum %s %s: t %.9f (ref %.9Lf) value %.15g (ref %.15Lg) rel err %.2e\n",
                is_float ? "float" : "double", c.name, double(r.value.t), ref.t,
                double(r.value.value), ref.value, err);
    CHECK(err <= value_tol);
    // Where: the extremum is a stationary point (time ill-conditioned, ~sqrt(value error)) or an end.
    CHECK(std::abs(double(r.value.t) - double(ref.t)) <= time_tol);
  }
  std::printf("plan_extremum %s worst relative value error %.2e\n", is_float ? "float" : "double",
              worst_value);
}

TEMPLATE_TEST_CASE("plan_extremum: the overloads and the coast agree", "[collision][plan]", float,
                   double) {
  using S = TestType;
  cw::Vec6<S> x0;
  x0 << S(1), S(-3), S(0.5), S(0.002), S(0.001), S(-0.001);
  const cw::BurnPlan<S> empty;
  const auto coast = cw::closest_approach<S>(x0, S(0), S(3000), cw::MeanMotion<S>(S(kN)));
  const auto plan = cw::closest_approach(x0, S(0), S(3000), cw::MeanMotion(S(kN)), empty);
  REQUIRE(coast.ok());
  REQUIRE(plan.ok());
  CHECK(plan.value.value == coast.value.value);
  CHECK(plan.value.t == coast.value.t);
  const auto rmax = cw::max_range(x0, S(0), S(3000), cw::MeanMotion(S(kN)), empty);
  REQUIRE(rmax.ok());
  CHECK(rmax.value.value == cw::max_range<S>(x0, S(0), S(3000), cw::MeanMotion<S>(S(kN))).value.value);
  const auto ymax = cw::max_radial(x0, S(0), S(3000), cw::MeanMotion(S(kN)), empty);
  REQUIRE(ymax.ok());
  CHECK(ymax.value.value == cw::max_radial<S>(x0, S(0), S(3000), cw::MeanMotion<S>(S(kN))).value.value);
  // A zero-length window is its own extremum.
  const auto point = cw::max_range(x0, S(500), S(500), cw::MeanMotion(S(kN)), empty);
  REQUIRE(point.ok());
  CHECK(point.value.t == S(500));
}

TEST_CASE("plan_extremum: bad input names the parameter", "[collision][plan]") {
  cw::Vec6<double> x0;
  x0 << 1, -3, 0.5, 0.002, 0.001, -0.001;
  cw::BurnPlan<double> plan;
  cw::ConstantAccelerationArc<double> c;
  c.start = 10.0;
  c.duration = 100.0;
  c.accel = cw::Vec3<double>(1e-5, 0, 0);
  c.thruster = cw::Thruster::kChief;
  REQUIRE(plan.add(c).ok());
  using K = cw::PlanExtremumKind;
  auto msg = [&](K kind, double n, double t0, double t1, double step, const cw::BurnPlan<double>& p) {
    const auto r = cw::plan_extremum(x0, t0, t1, cw::MeanMotion(n), p, kind, step);
    REQUIRE_FALSE(r.ok());
    CHECK(r.status == cw::Status::kInvalidArgument);
    return std::string(r.message);
  };
  CHECK(msg(static_cast<K>(7), kN, 0, 100, 1, plan).rfind("kind:", 0) == 0);
  CHECK(msg(K::kMinRange, -1.0, 0, 100, 1, plan).rfind("n:", 0) == 0);
  CHECK(msg(K::kMinRange, kN, 100, 0, 1, plan).rfind("t0, t1:", 0) == 0);
  CHECK(msg(K::kMinRange, kN, 0, 100, 0, plan).rfind("max_step:", 0) == 0);
  CHECK(msg(K::kMinRange, kN, 0, 100, 1e-8, plan).rfind("max_step:", 0) == 0);
  cw::BurnPlan<double> bad;
  cw::ConstantAccelerationArc<double> unset;  // no thruster, NaN fields
  REQUIRE(bad.add(unset).ok());
  CHECK(!msg(K::kMinRange, kN, 0, 100, 1, bad).empty());
  x0(0) = std::nan("");
  CHECK(msg(K::kMinRange, kN, 0, 100, 1, plan).rfind("x0:", 0) == 0);
}
