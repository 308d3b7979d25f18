// Generates docs/j2_validity.md: the position error of the CW and Schweighart-Sedwick closed forms
// against the J2 truth (cw::reference::Model::kZonal, point mass + J2, CVODE) after 1, 5 and 15
// orbits, for separations 0.1, 1, 10 km, inclinations 0, 28.5, 51.6, 98 deg, altitudes 220, 400,
// 700 km.
//
//   g++ -std=c++17 -O2 -I include -I src -I /usr/include/eigen3 tools/j2_validity.cpp
//       src/reference_integrator.cpp -lsundials_cvode -lsundials_nvecserial
//       -lsundials_sunmatrixdense -lsundials_sunlinsoldense -o /tmp/j2_validity
//   /tmp/j2_validity          (prints the two tables of docs/j2_validity.md, ~10 s)
//
// The formation: the deputy starts at r0 = d (0.6, 0, 0.8) (km, chief RSW), a 2:1 in-plane ellipse
// plus a cross-track oscillation of amplitude 0.8 d; the chief on a circular orbit of radius
// a = R + h at inclination i (node 0, argument of latitude 0). Two initializations:
//  (A) "Keplerian": chief speed sqrt(mu / a), deputy v0 = (0, -2 n 0.6 d, 0) (CW's no-drift);
//  (B) "SS": chief speed a n c (the SS reference orbit), deputy v0 = (0, -2 n c 0.6 d, 0) (SS's
//      no-drift condition y' + 2 n c x = 0);
//  (C) as (B) without the cross-track component (r0 = d (0.6, 0, 0)).
// Both closed forms start from the same relative state as the truth: the table measures how well
// each predicts it.
#include <cmath>
#include <cstdio>
#include <vector>

#include "cw/reference_integrator.hpp"
#include "cw/schweighart_sedwick.hpp"
#include "cw/stm.hpp"

namespace {

constexpr double kDeg = cw::kPi / 180.0;

struct Row {
  double cw[3], ss[3], scale[3];  // position errors (m) and |r_truth| (m) at 1, 5, 15 orbits
  bool ok;
};

Row run(double alt, double inc_deg, double d, bool ss_init, bool cross_track) {
  Row row{};
  const double a = cw::kEarthRadiusWgs84 + alt;
  const auto model = cw::make_schweighart_sedwick<double>(a, inc_deg * kDeg).value;
  const double n = model.n, period = 2.0 * cw::kPi / n;
  cw::Vec6<double> x0;
  const double rate = ss_init ? n * model.c : n;
  x0 << 0.6 * d, 0.0, cross_track ? 0.8 * d : 0.0, 0.0, -2.0 * rate * 0.6 * d, 0.0;
  const std::vector<double> times = {period, 5 * period, 15 * period};
  cw::reference::Options opt;
  opt.model = cw::reference::Model::kZonal;
  opt.radius = a;
  opt.inclination = inc_deg * kDeg;
  opt.tol.rtol = 1e-12;
  if (ss_init) opt.chief_speed = a * n * model.c;
  const auto tr = cw::reference::integrate_reference(x0, 1.0, 0.0, times, n, nullptr, opt);
  row.ok = tr.ok();
  if (!row.ok) return row;
  for (int k = 0; k < 3; ++k) {
    const cw::Vec6<double>& truth = tr.value.states[std::size_t(k)];
    const cw::Vec6<double> xc = cw::propagate(x0, times[std::size_t(k)], cw::MeanMotion<double>(n));
    const cw::Vec6<double> xs = cw::propagate(x0, times[std::size_t(k)], model);
    row.cw[k] = 1e3 * (xc.head<3>() - truth.head<3>()).norm();
    row.ss[k] = 1e3 * (xs.head<3>() - truth.head<3>()).norm();
    row.scale[k] = 1e3 * truth.head<3>().norm();
  }
  return row;
}

}  // namespace

int main() {
  const char* const titles[3] = {
      "(A) Keplerian initialization: chief speed sqrt(mu/a), deputy r0 = d (0.6, 0, 0.8), vy0 = -2 n x0",
      "(B) SS initialization: chief speed a n c, deputy r0 = d (0.6, 0, 0.8), vy0 = -2 n c x0",
      "(C) SS initialization, in-plane formation: r0 = d (0.6, 0, 0), vy0 = -2 n c x0"};
  for (int setting = 0; setting < 3; ++setting) {
    const bool ss_init = setting > 0, cross_track = setting < 2;
    std::printf("\n%s\n\n", titles[setting]);
    std::printf("| altitude (km) | inclination (deg) | separation (km) | CW 1 orbit (m) | SS 1 orbit (m) | "
                "CW 5 orbits (m) | SS 5 orbits (m) | CW 15 orbits (m) | SS 15 orbits (m) |\n");
    std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
    for (double alt : {220.0, 400.0, 700.0}) {
      for (double inc : {0.0, 28.5, 51.6, 98.0}) {
        for (double d : {0.1, 1.0, 10.0}) {
          const Row r = run(alt, inc, d, ss_init, cross_track);
          if (!r.ok) {
            std::printf("| %.0f | %.1f | %g | integration failed |||||||\n", alt, inc, d);
            continue;
          }
          std::printf("| %.0f | %.1f | %g | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g |\n", alt, inc, d, r.cw[0],
                      r.ss[0], r.cw[1], r.ss[1], r.cw[2], r.ss[2]);
        }
      }
    }
  }
  return 0;
}
