// cw/cam.hpp with the Schweighart-Sedwick deviation model (CamOptions::model, issue 16).
//
// Independent references: at J2 = 0 the SS design against the CW design of the same encounter
// (the SS closed forms reduce to CW there, through different code: three kernel evaluations per
// response instead of CW's two, the SS STM); with Earth's J2 the post-burn TCA position against
// the SS propagation of the designed burn from the back-mapped state (coast, SS linear-mass arc,
// coast: cw/schweighart_sedwick_burns.hpp, not the design's response matrices), and the impulse
// against the first impulse of the SS two-impulse transfer (Phi_rv^-1 of the SS STM, by LU).
// Tolerances measured (CW_TEST_REPORT=1 prints them); float results are the double ones rounded.
#include <catch2/catch.hpp>

#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "cw/cam.hpp"
#include "cw/schweighart_sedwick.hpp"
#include "cw/schweighart_sedwick_burns.hpp"

#include "cam_fixture.hpp"

namespace {

using cam_fixture::report;
using cam_fixture::vehicle;

constexpr double kMu = 398600.4418;
constexpr double kRadius = 6378.137 + 700.0;
constexpr double kInclination = 98.2 * 3.14159265358979323846 / 180.0;

/// A fast LEO conjunction at 700 km (sun-synchronous inclination), 60 m miss, sigmas 50-300 m.
template <typename Scalar>
cw::CamEncounter<Scalar> encounter() {
  const double n = std::sqrt(kMu / kRadius) / kRadius;  // the SS model's n, rounded the same way
  return cam_fixture::encounter<Scalar>(n, n, cw::Vec3<double>(0.2, -7.5, 7.8));
}

template <typename Scalar>
cw::CamOptions<Scalar> options(double j2) {
  cw::CamOptions<Scalar> o = cam_fixture::options<Scalar>();
  o.start_samples = 16;
  o.duration_samples = 12;
  const auto m = cw::make_schweighart_sedwick<Scalar>(Scalar(kRadius), Scalar(kInclination),
                                                      Scalar(j2));
  REQUIRE(m.ok());
  o.model = m.value;
  return o;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

}  // namespace

TEMPLATE_TEST_CASE("design_cam under SS: at J2 = 0 it is the CW design", "[cam][ss]", float,
                   double) {
  using S = TestType;
  const auto enc = encounter<S>();
  const auto ss_opt = options<S>(0.0);
  auto cw_opt = ss_opt;
  cw_opt.model.reset();
  const auto ss = cw::design_cam(enc, vehicle<S>(), ss_opt);
  const auto cw = cw::design_cam(enc, vehicle<S>(), cw_opt);
  REQUIRE(ss.ok());
  REQUIRE(cw.ok());
  const cw::CamPlan<S>& a = ss.value;
  const cw::CamPlan<S>& b = cw.value;
  CHECK(a.model == cw::CamModel::kSchweighartSedwick);
  CHECK(b.model == cw::CamModel::kCw);
  REQUIRE(a.feasible);
  REQUIRE(b.feasible);
  const double e_prop = relative(double(a.propellant), double(b.propellant));
  const double e_start = relative(double(a.start_before_tca), double(b.start_before_tca));
  const double e_dir = double((a.direction - b.direction).norm());
  const double e_pos = double((a.position_after - b.position_after).norm() / b.position_after.norm());
  const double e_imp = relative(double(a.impulsive.delta_v), double(b.impulsive.delta_v));
  if (report()) {
    std::printf("SS(J2=0) vs CW design: propellant %.3g, start %.3g, direction %.3g, position "
                "%.3g, impulse %.3g\n", e_prop, e_start, e_dir, e_pos, e_imp);
  }
  // Measured: all 0, float and double (the SS kernels at J2 = 0 reproduce CW's to the last bit on
  // this case). The bounds allow a rounding difference: the propellant and the impulse then move
  // by rounding, the start (and with it the direction and the position) sits on a flat minimum
  // and moves by ~sqrt of it (measured 2.2e-8 with an ulp change of n, tests/python/test_cam_ss.py).
  CHECK(e_prop <= 1e-10);
  CHECK(e_imp <= 1e-10);
  CHECK(e_start <= 1e-7);
  CHECK(e_dir <= 1e-7);
  CHECK(e_pos <= 1e-7);
  CHECK(a.pc_after <= S(ss_opt.pc_max));
}

TEST_CASE("design_cam under SS with Earth's J2: the burn flown in the SS model meets the design",
          "[cam][ss]") {
  const auto enc = encounter<double>();
  const auto opt = options<double>(cw::kJ2Earth);
  const cw::SchweighartSedwick<double>& m = *opt.model;
  const auto res = cw::design_cam(enc, vehicle<double>(), opt);
  REQUIRE(res.ok());
  const cw::CamPlan<double>& p = res.value;
  REQUIRE(p.feasible);
  CHECK(p.model == cw::CamModel::kSchweighartSedwick);
  CHECK(p.pc_after <= opt.pc_max);
  // The post-burn position at TCA: the back-mapped state flown through coast, the SS linear-mass
  // arc and coast, with the SS closed forms of the state (not the design's response matrices).
  cw::Vec6<double> x;
  x << enc.r, enc.v_rot;
  const double lead = p.start_before_tca;
  cw::Vec6<double> xs = cw::propagate(x, -lead, m);
  xs = cw::linear_mass_propagate(xs, p.duration, m, 1000.0, p.mdot,
                                 cw::Vec3<double>(2.2 * p.direction));
  const cw::Vec3<double> r_ss = cw::propagate(xs, lead - p.duration, m).head<3>();
  // The same burn in CW: the design is not CW's (the J2 terms move the TCA position by more
  // than the rounding bound).
  const cw::MeanMotion<double> n(enc.n);
  cw::Vec6<double> xc = cw::propagate(x, -lead, n);
  xc = cw::linear_mass_propagate(xc, p.duration, n, 1000.0, p.mdot,
                                 cw::Vec3<double>(2.2 * p.direction));
  const cw::Vec3<double> r_cw = cw::propagate(xc, lead - p.duration, n).head<3>();
  const double err = (r_ss - p.position_after).norm() / r_ss.norm();
  const double j2_shift = (r_cw - r_ss).norm() / r_ss.norm();
  // The formal back-mapped state is |x0| ~ |v| lead: rounding eps |x0| / |r| relative (the CW
  // test's bound, tests/cw/test_cam.cpp).
  const double bound = 8.0 * std::numeric_limits<double>::epsilon() *
                       cw::propagate(x, -lead, m).norm() / enc.r.norm();
  if (report()) {
    std::printf("SS design: position rel err %.3g (bound %.3g), CW vs SS flight of the burn %.3g, "
                "propellant %.6g kg\n", err, bound, j2_shift, p.propellant);
  }
  CHECK(err < bound);
  CHECK(j2_shift > 100.0 * bound);
  // The impulsive limit: the first impulse of the SS two-impulse transfer from 0 to
  // delta(TCA) = r - r_after, Phi_rv^-1 of the SS STM.
  const cw::CamImpulse<double>& imp = p.impulsive;
  REQUIRE(imp.feasible);
  const cw::Mat3<double> rv = cw::stm_blocks(imp.start_before_tca, m).rv;
  const cw::Vec3<double> dv_ref = rv.fullPivLu().solve(enc.r - imp.miss_vector_after);
  const double dv_err = (dv_ref - imp.delta_v_vector).norm() / imp.delta_v;
  if (report()) std::printf("SS impulse: two-impulse rel err %.3g\n", dv_err);
  CHECK(dv_err < 1e-10);
}

TEMPLATE_TEST_CASE("design_cam under SS: an eccentric object 1 is refused, naming model", "[cam][ss]",
                   float, double) {
  using S = TestType;
  auto enc = encounter<S>();
  enc.e = S(0.02);
  enc.nu = S(1);
  auto opt = options<S>(cw::kJ2Earth);
  auto starts = [](const char* msg, const char* name) {
    return std::strncmp(msg, name, std::strlen(name)) == 0;
  };
  const auto r = cw::design_cam(enc, vehicle<S>(), opt);
  CHECK(r.status == cw::Status::kInvalidArgument);
  CHECK(starts(r.message, "model:"));
  const auto i = cw::impulsive_cam(enc, vehicle<S>(), S(1500), opt);
  CHECK(starts(i.message, "model:"));
  // a hand-filled model with a zero frequency
  enc.e = S(0);
  opt.model->in_plane_frequency = S(0);
  const auto bad = cw::design_cam(enc, vehicle<S>(), opt);
  CHECK(starts(bad.message, "model:"));
}
