// The vectorized batch kernels (src/simd, include/cw/detail/simd_*.hpp) against the scalar paths and
// long double, at every instruction-set level this machine has (or the one CW_SIMD names: the ctest
// entries simd:<level> force each level in turn). Frame RSW, state [x, y, z, vx, vy, vz], km, km/s.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "cw/detail/phase_kernel.hpp"
#include "cw/stm.hpp"
#include "simd_dispatch.hpp"
#include "simd_levels.hpp"

namespace {

using cw::simd::Isa;

void report(const char* isa, const char* what, double value) {
  if (std::getenv("CW_TEST_REPORT")) std::fprintf(stderr, "measured [%s] %-50s %.3e\n", isa, what, value);
}

/// Relative error in ulp of the double a against the long double reference r (|r| >= tiny).
double ulps(double a, long double r) {
  const double rd = double(r);
  const double ulp = std::nextafter(std::fabs(rd), std::numeric_limits<double>::infinity()) - std::fabs(rd);
  return double(std::fabs((long double)a - r) / (long double)ulp);
}

// Phases: uniform in [-1e6, 1e6], log-spaced tiny ones, within 1e-12 of multiples of pi/2, and
// beyond the vector reduction (1e9: the per-lane std::sin path).
std::vector<double> phases() {
  std::vector<double> x;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> wide(-1e6, 1e6), unit(-1.0, 1.0);
  for (int i = 0; i < 200000; ++i) x.push_back(wide(rng));
  for (double l = -300; l <= 1; l += 0.01) x.push_back(std::pow(10.0, l));
  for (int k = -10000; k <= 10000; ++k) {
    const double near = double((long double)k * 1.5707963267948966192313216916397514L);
    x.push_back(near);
    x.push_back(near + 1e-12 * unit(rng));
  }
  for (double b : {1.0e6, 1.0e6 + 1.0, 1e9, -3.0e12}) x.push_back(b);
  return x;
}

}  // namespace

TEST_CASE("phase sin, cos, 1 - cos: within 1 ulp (1 - cos 2 ulp) of long double, same bits per level",
          "[simd]") {
  const std::vector<double> x = phases();
  std::vector<double> s(x.size()), c(x.size()), omc(x.size());
  for (Isa isa : cw_test::simd_levels()) {
    REQUIRE(cw::simd::set_isa(isa));
    cw::simd::sincos_omc(x.data(), s.data(), c.data(), omc.data(), x.size());
    double worst_s = 0, worst_c = 0, worst_omc = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const long double xl = x[i];
      const long double rs = std::sin(xl), rc = std::cos(xl), h = std::sin(xl / 2);
      const long double romc = 2 * h * h;
      if (std::fabs(rs) > 1e-300L) worst_s = std::max(worst_s, ulps(s[i], rs));
      if (std::fabs(rc) > 1e-300L) worst_c = std::max(worst_c, ulps(c[i], rc));
      if (romc > 1e-300L) worst_omc = std::max(worst_omc, ulps(omc[i], romc));
    }
    const char* name = cw::simd::isa_name(isa);
    report(name, "sin (ulp)", worst_s);
    report(name, "cos (ulp)", worst_c);
    report(name, "1 - cos (ulp)", worst_omc);
    INFO(name);
    // measured 0.992, 0.995, 1.64 ulp at every level (glibc's sin, cos 0.51; 1 - cos from them 2.9)
    CHECK(worst_s <= 1.0);
    CHECK(worst_c <= 1.0);
    CHECK(worst_omc <= 2.0);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const cw::detail::SinCosOmc<double> k = cw::detail::phase_sincos(x[i]);
      differ += (k.s != s[i] || k.c != c[i] || k.omc != omc[i]) ? 1 : 0;
    }
    CHECK(differ == 0);
  }
  cw::simd::set_isa(cw::simd::best_isa());
}

namespace {

/// Phi(t) x0 in long double from the entries of homework eq. (3) (as tests/cw/test_stm.cpp).
cw::Vec6<long double> phi_x0_long_double(const cw::Vec6<double>& x0, double n, double t) {
  using L = long double;
  const L nl = n;
  const L x = nl * L(t);
  const L s = std::sin(x), c = std::cos(x);
  const L h = std::sin(x / 2);
  const L omc = 2 * h * h;
  L xms = x - s;
  if (std::fabs(x) < 2) {
    L term = x * x * x / 6, sum = term;
    for (int k = 2; k < 30; ++k) {
      term *= -x * x / L((2 * k) * (2 * k + 1));
      sum += term;
    }
    xms = sum;
  }
  const cw::Vec6<long double> v = x0.cast<long double>();
  cw::Vec6<long double> out;
  out(0) = (1 + 3 * omc) * v(0) + s / nl * v(3) + 2 * omc / nl * v(4);
  out(1) = -6 * xms * v(0) + v(1) - 2 * omc / nl * v(3) + (x - 4 * xms) / nl * v(4);
  out(2) = c * v(2) + s / nl * v(5);
  out(3) = 3 * nl * s * v(0) + c * v(3) + 2 * s * v(4);
  out(4) = -6 * nl * omc * v(0) - 2 * s * v(3) + (1 - 4 * omc) * v(4);
  out(5) = -nl * s * v(2) + c * v(5);
  return out;
}

template <typename S>
double rel(const cw::Vec6<S>& a, const cw::Vec6<long double>& b) {
  return double((a.template cast<long double>() - b).norm() / b.norm());
}

/// The corner-case sets of tests/cw/test_stm.cpp for one n: tiny n t (1e-12 .. 1e-3), random
/// states and times (forward and backward), t = 0, n t near multiples of pi (sin x = 0), and a
/// huge phase (1e9, the per-lane scalar path), in an odd count (a padded tail).
template <typename S>
void corner_cases(double n, std::vector<S>& x0, std::vector<S>& t) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  auto add = [&](double tt) {
    for (int i = 0; i < 3; ++i) x0.push_back(S(10 * g(rng)));
    for (int i = 3; i < 6; ++i) x0.push_back(S(10 * n * g(rng)));
    t.push_back(S(tt));
  };
  for (double lx = -12; lx <= -3; lx += 0.25) {
    add(std::pow(10.0, lx) / n);
    add(-std::pow(10.0, lx) / n);
  }
  for (int k = 0; k < 501; ++k) add(5 * g(rng) / n);
  add(0.0);
  for (int k = 1; k < 40; ++k) add(k * 3.141592653589793 / n);
  add(1e9 / n);
}

template <typename S>
struct Tol;
template <>
struct Tol<double> {
  // On these sets (n t up to 40 pi, tiny n t, near sin x = 0) cw::propagate measures 8.7e-15
  // against long double (CW_TEST_REPORT=1 prints it), as the vector levels do: they give its bits.
  static constexpr double kVsLong = 3e-14;
};
template <>
struct Tol<float> {
  // float is computed in double and rounded once: measured 5.8e-8 against long double.
  static constexpr double kVsLong = 2e-7;  // test_stm's kPropagate
};

}  // namespace

TEMPLATE_TEST_CASE("vectorized propagate_batch gives cw::propagate's bits, within its bound of long double", "[simd]",
                   float, double) {
  using S = TestType;
  const double kMeanMotions[] = {1.2e-3, 1.0471975511965976e-3, 7.2921e-5, 1e-6};
  for (Isa isa : cw_test::simd_levels()) {
    REQUIRE(cw::simd::set_isa(isa));
    const char* name = cw::simd::isa_name(isa);
    double worst_long = 0;
    std::size_t differ = 0;
    for (double n : kMeanMotions) {
      std::vector<S> x0, t;
      corner_cases<S>(n, x0, t);
      const std::size_t count = t.size();
      std::vector<S> out(6 * count);
      cw::simd::propagate_batch(x0.data(), t.data(), S(n), out.data(), count);
      for (std::size_t i = 0; i < count; ++i) {
        const cw::Vec6<S> xi = Eigen::Map<const cw::Vec6<S>>(x0.data() + 6 * i);
        const cw::Vec6<S> got = Eigen::Map<const cw::Vec6<S>>(out.data() + 6 * i);
        const cw::Vec6<S> scalar = cw::propagate<S>(xi, t[i], cw::MeanMotion<S>(S(n)));
        const auto ref = phi_x0_long_double(xi.template cast<double>(), double(S(n)), double(t[i]));
        if (std::fabs(double(S(n)) * double(t[i])) < 1e6) {  // test_stm's kVsLong grid: |n t| <= 1e3
          worst_long = std::max(worst_long, rel(got, ref));
        }
        if (!(got == scalar)) {  // the same bits as cw::propagate (phase_kernel.hpp)
          if (differ++ == 0) {
            std::fprintf(stderr, "[%s] first difference: n %.17g t %.17g, %zu of %zu, rel %.3e\n", name, n,
                         double(t[i]), i, count, rel(got, scalar.template cast<long double>().eval()));
          }
        }
        CHECK(got.allFinite());
      }
    }
    report(name, sizeof(S) == 4 ? "propagate float vs long double" : "propagate double vs long double",
           worst_long);
    INFO(name);
    CHECK(worst_long <= Tol<S>::kVsLong);
    CHECK(differ == 0);
  }
  cw::simd::set_isa(cw::simd::best_isa());
}

TEST_CASE("propagate_batch: each state independent of its neighbours and the chunking", "[simd]") {
  std::vector<double> x0, t;
  corner_cases<double>(1.1e-3, x0, t);
  const std::size_t count = t.size();
  for (Isa isa : cw_test::simd_levels()) {
    REQUIRE(cw::simd::set_isa(isa));
    std::vector<double> whole(6 * count), pieces(6 * count);
    cw::simd::propagate_batch(x0.data(), t.data(), 1.1e-3, whole.data(), count);
    for (std::size_t b = 0; b < count; b += 3) {  // chunks of 3 (every lane offset and tail)
      const std::size_t m = std::min<std::size_t>(3, count - b);
      cw::simd::propagate_batch(x0.data() + 6 * b, t.data() + b, 1.1e-3, pieces.data() + 6 * b, m);
    }
    INFO(cw::simd::isa_name(isa));
    CHECK(whole == pieces);
  }
  cw::simd::set_isa(cw::simd::best_isa());
}

TEST_CASE("propagate_batch tells whether every output is finite, at every level", "[simd]") {
  // 37 states (an odd tail at every width): finite, then one NaN time, one infinite velocity.
  std::vector<double> x0(6 * 37, 1.0), t(37, 100.0), out(6 * 37);
  for (Isa isa : cw_test::simd_levels()) {
    REQUIRE(cw::simd::set_isa(isa));
    INFO(cw::simd::isa_name(isa));
    CHECK(cw::simd::propagate_batch(x0.data(), t.data(), 1e-3, out.data(), 37));
    t[36] = std::numeric_limits<double>::quiet_NaN();
    CHECK_FALSE(cw::simd::propagate_batch(x0.data(), t.data(), 1e-3, out.data(), 37));
    t[36] = 100.0;
    x0[6 * 3 + 4] = std::numeric_limits<double>::infinity();
    CHECK_FALSE(cw::simd::propagate_batch(x0.data(), t.data(), 1e-3, out.data(), 37));
    x0[6 * 3 + 4] = 1.0;
  }
  cw::simd::set_isa(cw::simd::best_isa());
}

TEST_CASE("propagate_batch: streaming stores write the same bits, at every output alignment", "[simd]") {
  std::vector<double> x0, t;
  corner_cases<double>(1.1e-3, x0, t);
  const std::size_t count = t.size();
  for (Isa isa : cw_test::simd_levels()) {
    REQUIRE(cw::simd::set_isa(isa));
    INFO(cw::simd::isa_name(isa));
    std::vector<double> cached(6 * count);
    const bool finite = cw::simd::propagate_batch(x0.data(), t.data(), 1.1e-3, cached.data(), count,
                                                  cw::simd::Stores::kCached);
    // every 8-byte offset of the output within a 64-byte line (the head before the first aligned row)
    std::vector<double> buffer(6 * count + 8, -1.0);
    for (std::size_t offset = 0; offset < 8; ++offset) {
      INFO("offset " << offset);
      double* out = buffer.data() + offset;
      CHECK(cw::simd::propagate_batch(x0.data(), t.data(), 1.1e-3, out, count, cw::simd::Stores::kStreaming) ==
            finite);
      CHECK(std::equal(cached.begin(), cached.end(), out));
    }
  }
  cw::simd::set_isa(cw::simd::best_isa());
}
