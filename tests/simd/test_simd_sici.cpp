// cw::simd::sici_batch (detail/simd_sici.hpp) against the mpmath reference of tests/cw/test_sici.cpp
// (tests/data/sici_reference.txt) with that file's ulp bounds, and against the scalar cw::sici, at
// every instruction-set level (CW_SIMD forces one: the ctest entries simd:<level>).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cw/sici.hpp"
#include "simd_dispatch.hpp"
#include "simd_levels.hpp"

namespace {

using cw::simd::Isa;

struct Row {
  double x;
  long double si, ci, f, g;
};

std::vector<Row> reference() {
  std::vector<Row> out;
  std::ifstream in(std::string(CW_TEST_DATA_DIR) + "/sici_reference.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string xs, s1, s2, s3, s4;
    ls >> xs >> s1 >> s2 >> s3 >> s4;
    out.push_back({std::strtod(xs.c_str(), nullptr), std::strtold(s1.c_str(), nullptr),
                   std::strtold(s2.c_str(), nullptr), std::strtold(s3.c_str(), nullptr),
                   std::strtold(s4.c_str(), nullptr)});
  }
  return out;
}

/// test_sici.cpp's measure: |computed - ref| in ulps of double at `scale` (floored at denorm_min).
long double ulp_err(double computed, long double ref, long double scale) {
  const long double ay = std::fabs(scale);
  const long double ulp = ay < 0x1p-1022L ? 0x1p-1074L : std::ldexp(1.0L, std::ilogb(ay) - 52);
  return std::fabs((long double)computed - ref) / ulp;
}

}  // namespace

TEST_CASE("sici_batch: within test_sici.cpp's ulp bounds of mpmath, at every level", "[simd][sici]") {
  const std::vector<Row> rows = reference();
  REQUIRE(rows.size() > 12000);
  // Both signs, shuffled (batches mixing ranges and scalar lanes) and in file order (one range per batch).
  std::vector<double> x;
  std::vector<std::size_t> row_of;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    for (double sgn : {1.0, -1.0}) {
      x.push_back(sgn * rows[i].x);
      row_of.push_back(i);
    }
  }
  std::vector<std::size_t> order(x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin() + std::ptrdiff_t(order.size() / 2), order.end(), std::mt19937(5));
  std::vector<double> xs(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) xs[i] = x[order[i]];
  std::vector<double> si(xs.size()), ci(xs.size());
  for (Isa isa : cw_test::simd_levels()) {
    REQUIRE(cw::simd::set_isa(isa));
    cw::simd::sici_batch(xs.data(), si.data(), ci.data(), xs.size() - 3);  // an odd tail
    cw::simd::sici_batch(xs.data() + xs.size() - 3, si.data() + xs.size() - 3, ci.data() + xs.size() - 3, 3);
    long double w_si = 0, w_ci = 0, w_env = 0;
    std::size_t odd_violations = 0, below_two_differ = 0;
    for (std::size_t i = 0; i < xs.size(); ++i) {
      const Row& r = rows[row_of[order[i]]];
      const bool negative = xs[i] < 0;
      w_si = std::max(w_si, ulp_err(negative ? -si[i] : si[i], r.si, r.si));
      if (r.x < 4.0) {
        w_ci = std::max(w_ci, ulp_err(ci[i], r.ci, r.ci));
      } else {
        w_env = std::max(w_env, ulp_err(ci[i], r.ci, std::hypot(r.f, r.g)));
      }
      const cw::SiCi<double> s = cw::sici(xs[i]);
      if (r.x < 2.0 && (s.si != si[i] || s.ci != ci[i])) ++below_two_differ;
      if (negative && (std::signbit(si[i]) != (r.si > 0))) ++odd_violations;
    }
    const char* name = cw::simd::isa_name(isa);
    if (std::getenv("CW_TEST_REPORT")) {
      std::fprintf(stderr, "measured [%s] sici_batch ulp: Si %.3Lf, Ci (x<4) %.3Lf, Ci (x>=4, env) %.3Lf\n", name,
                   w_si, w_ci, w_env);
    }
    INFO(name);
    // test_sici.cpp's Tol<double> (scalar measured 0.94, 2.67, 1.94)
    CHECK(w_si <= 1.0L);
    CHECK(w_ci <= 3.0L);
    CHECK(w_env <= 2.25L);
    CHECK(below_two_differ == 0);  // below x = 2 the same operations as cw::sici
    CHECK(odd_violations == 0);
  }
  cw::simd::set_isa(cw::simd::best_isa());
}

TEST_CASE("sici_batch: special values and the lanes beyond the vector range as cw::sici", "[simd][sici]") {
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> xs = {0.0, -0.0, inf, -inf, std::nan(""), 1e6, 1.0000001e6, -3e9, 1e300,
                                  5e-324, 0x1p-1000, 0x1p-1001, 0.49999999999999994, 0.5, 1.0, 2.0,
                                  3.9999999999999996, 4.0, 64.0, 63.999999999999993, -7.5};
  std::vector<double> si(xs.size()), ci(xs.size());
  for (Isa isa : cw_test::simd_levels()) {
    REQUIRE(cw::simd::set_isa(isa));
    cw::simd::sici_batch(xs.data(), si.data(), ci.data(), xs.size());
    INFO(cw::simd::isa_name(isa));
    for (std::size_t i = 0; i < xs.size(); ++i) {
      INFO("x = " << xs[i]);
      const cw::SiCi<double> s = cw::sici(xs[i]);
      if (std::isnan(xs[i])) {
        CHECK((std::isnan(si[i]) && std::isnan(ci[i])));
      } else if (std::fabs(xs[i]) < 2.0 || !(std::fabs(xs[i]) <= 1e6)) {
        CHECK(std::signbit(si[i]) == std::signbit(s.si));
        CHECK(si[i] == s.si);  // the same operations, or the scalar lane itself
        CHECK(ci[i] == s.ci);
      } else {
        CHECK(std::fabs(si[i] - s.si) <= 2 * std::numeric_limits<double>::epsilon() * std::fabs(s.si));
        CHECK(std::fabs(ci[i] - s.ci) <= 4 * std::numeric_limits<double>::epsilon() / std::fabs(xs[i]));
      }
    }
  }
  cw::simd::set_isa(cw::simd::best_isa());
}

TEST_CASE("sici_aux_batch: f, g within test_sici.cpp's ulp bounds of mpmath, at every level", "[simd][sici]") {
  const std::vector<Row> rows = reference();
  std::vector<double> x;
  for (const Row& r : rows) x.push_back(r.x);
  std::shuffle(x.begin() + std::ptrdiff_t(x.size() / 2), x.end(), std::mt19937(9));
  std::vector<long double> rf(x.size()), rg(x.size());
  {
    // the reference of each (shuffled) argument: rows are sorted by x
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto it = std::lower_bound(rows.begin(), rows.end(), x[i], [](const Row& r, double v) { return r.x < v; });
      rf[i] = it->f;
      rg[i] = it->g;
    }
  }
  const double specials[] = {0.0, -1.0, std::numeric_limits<double>::infinity(), std::nan(""), 0.4999, 0.5, 2e6};
  std::vector<double> f(x.size()), g(x.size()), fs(7), gs(7);
  for (Isa isa : cw_test::simd_levels()) {
    REQUIRE(cw::simd::set_isa(isa));
    cw::simd::sici_aux_batch(x.data(), f.data(), g.data(), x.size());
    long double w_f = 0, w_g = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      w_f = std::max(w_f, ulp_err(f[i], rf[i], rf[i]));
      w_g = std::max(w_g, ulp_err(g[i], rg[i], rg[i]));
    }
    const char* name = cw::simd::isa_name(isa);
    if (std::getenv("CW_TEST_REPORT")) {
      std::fprintf(stderr, "measured [%s] sici_aux_batch ulp: f %.3Lf, g %.3Lf\n", name, w_f, w_g);
    }
    INFO(name);
    CHECK(w_f <= 2.0L);  // test_sici.cpp's Tol<double> (scalar measured 1.73, 1.98)
    CHECK(w_g <= 2.25L);
    cw::simd::sici_aux_batch(specials, fs.data(), gs.data(), 7);
    for (std::size_t i = 0; i < 7; ++i) {
      const cw::AuxFG<double> s = cw::sici_aux(specials[i]);
      INFO("x = " << specials[i]);
      CHECK((fs[i] == s.f || (std::isnan(fs[i]) && std::isnan(s.f))));
      CHECK((gs[i] == s.g || (std::isnan(gs[i]) && std::isnan(s.g))));
    }
  }
  cw::simd::set_isa(cw::simd::best_isa());
}
