// Tests for cw/sici.hpp: Si, Ci and the auxiliary functions f, g against a 50+ digit mpmath
// reference (tests/data/sici_reference.txt, written by tests/data/gen_sici.py), plus identities,
// limits and the large-x asymptotic series.
//
// Error measure. For every function the error is counted in ulps of the tested type, measured at
// the reference value: err = |computed - ref| / ulp_T(ref), with ulp_T(y) = 2^(floor(log2|y|) - p + 1)
// (p = 53 or 24) and floored at the smallest subnormal, so results that underflow (g ~ 1/x^2 for
// x > 1e154 in double, > 1e19 in float) are compared in absolute terms against the denormal grid.
// The reference is read as long double (64-bit significand on x86), so the measured errors are
// resolved to ~1e-3 ulp in double.
//
// Ci near its zeros. Ci(x) = A(x) sin(x - phi(x)) with envelope A = sqrt(f^2 + g^2) ~ 1/x (DLMF
// 6.2.19). For x >= 4 the implementation forms Ci = f sin x - g cos x, whose rounding error is a
// fraction of an ulp of A no matter how close x is to a zero; relative accuracy there would need the
// zero itself to ~1e-32 precision. So for x >= 4 the Ci criterion is absolute, in ulps of A(x):
// err = |computed - ref| / ulp_T(A). Away from zeros |Ci| is comparable to A, so this is close to
// the relative criterion. Below x = 4 (which contains the first two zeros, 0.6165... and 3.3842...)
// the implementation uses zero-factored fits and the criterion stays relative, zeros included.
//
// Measured worst errors over the data file (all 12995 points for double; for float the 2005
// points whose x is a float in the normal float range), gcc 12 -O2, x86-64, glibc 2.36:
//            Si     Ci (x<4, rel)   Ci (x>=4, env)   f      g
//   double   0.94   2.67            1.94             1.73   1.98   ulp
//            1.5e-16 3.3e-16        2.6e-16          2.6e-16 2.8e-16  relative (Ci x>=4: / envelope)
//   float    0.50   0.50            0.50             0.50   0.50   ulp (float = rounded double)
// The tolerances in Tol<> below are these values rounded up a little. Run with CW_SICI_REPORT=1 in
// the environment to print the measured values.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cw/sici.hpp"

namespace {

struct RefRow {
  double x;
  long double si, ci, f, g;
};

const std::vector<RefRow>& reference_rows() {
  static const std::vector<RefRow> rows = [] {
    std::vector<RefRow> out;
    std::ifstream in(std::string(CW_TEST_DATA_DIR) + "/sici_reference.txt");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      std::string xs, s1, s2, s3, s4;
      ls >> xs >> s1 >> s2 >> s3 >> s4;
      RefRow r{};
      r.x = std::strtod(xs.c_str(), nullptr);
      r.si = std::strtold(s1.c_str(), nullptr);
      r.ci = std::strtold(s2.c_str(), nullptr);
      r.f = std::strtold(s3.c_str(), nullptr);
      r.g = std::strtold(s4.c_str(), nullptr);
      out.push_back(r);
    }
    return out;
  }();
  return rows;
}

/// Spacing of T at |y| (floored at the smallest subnormal of T).
template <typename T>
long double ulp_of(long double y) {
  using L = std::numeric_limits<T>;
  const long double ay = std::fabs(y);
  if (ay < static_cast<long double>(L::min())) return static_cast<long double>(L::denorm_min());
  const int e = std::ilogb(ay);
  return std::ldexp(1.0L, e - (L::digits - 1));
}

template <typename T>
long double ulp_err(T computed, long double ref, long double scale) {
  return std::fabs(static_cast<long double>(computed) - ref) / ulp_of<T>(scale);
}

/// Inputs usable for T: every row for double; for float, rows whose x is a float (in range).
template <typename T>
bool usable(double x) {
  if (x > static_cast<double>(std::numeric_limits<T>::max())) return false;
  if (x < static_cast<double>(std::numeric_limits<T>::min())) return false;
  return static_cast<double>(static_cast<T>(x)) == x;
}

struct Worst {
  long double ulp = 0;
  double at = 0;
  void update(long double e, double x) {
    if (e > ulp) {
      ulp = e;
      at = x;
    }
  }
};

// Tolerances in ulps of the tested type: measured worst + a little (see measured values in the
// comments; the numbers are printed when CW_SICI_REPORT is set in the environment).
template <typename T>
struct Tol;
template <>
struct Tol<double> {
  static constexpr long double kSi = 1.0L;       // measured 0.94 (x = 0.1243)
  static constexpr long double kCi = 3.0L;       // relative, x < 4; measured 2.67 (x = 3.0077)
  static constexpr long double kCiEnv = 2.25L;  // ulps of the envelope, x >= 4; measured 1.94 (x = 4.383)
  static constexpr long double kF = 2.0L;        // measured 1.73 (x = 0.4574)
  static constexpr long double kG = 2.25L;       // measured 1.98 (x = 2.428)
};
// float is the double result rounded, so every float error is 0.5 ulp + (double error, ~1e-8 float
// ulp); measured 0.4999 for all five. 0.505 leaves room for a result sitting on a rounding midpoint.
template <>
struct Tol<float> {
  static constexpr long double kSi = 0.505L;
  static constexpr long double kCi = 0.505L;
  static constexpr long double kCiEnv = 0.505L;
  static constexpr long double kF = 0.505L;
  static constexpr long double kG = 0.505L;
};

}  // namespace

TEMPLATE_TEST_CASE("sici: Si, Ci, f, g against the mpmath reference", "[sici]", float, double) {
  using T = TestType;
  const auto& rows = reference_rows();
  REQUIRE(rows.size() > 12000);

  Worst si_w, ci_w, ci_env_w, ci_far_w, f_w, g_w;
  std::size_t n = 0;
  for (const RefRow& r : rows) {
    if (!usable<T>(r.x)) continue;
    ++n;
    const T x = static_cast<T>(r.x);
    const cw::SiCi<T> sc = cw::sici(x);
    const cw::AuxFG<T> fg = cw::sici_aux(x);
    si_w.update(ulp_err(sc.si, r.si, r.si), r.x);
    f_w.update(ulp_err(fg.f, r.f, r.f), r.x);
    g_w.update(ulp_err(fg.g, r.g, r.g), r.x);
    if (r.x < 4.0) {
      ci_w.update(ulp_err(sc.ci, r.ci, r.ci), r.x);
    } else {
      const long double env = std::hypot(r.f, r.g);
      ci_env_w.update(ulp_err(sc.ci, r.ci, env), r.x);
      // for information: the plain relative error where |Ci| is at least half its envelope
      if (std::fabs(r.ci) >= env / 2) ci_far_w.update(ulp_err(sc.ci, r.ci, r.ci), r.x);
    }
  }
  if (std::getenv("CW_SICI_REPORT") != nullptr) {
    std::printf("sici %s over %zu points (worst ulp, at x):\n", sizeof(T) == 4 ? "float" : "double", n);
    std::printf("  Si                 %.3Lf  at %.17g\n", si_w.ulp, si_w.at);
    std::printf("  Ci (x<4, rel)      %.3Lf  at %.17g\n", ci_w.ulp, ci_w.at);
    std::printf("  Ci (x>=4, env)     %.3Lf  at %.17g\n", ci_env_w.ulp, ci_env_w.at);
    std::printf("  Ci (x>=4, rel, |Ci|>=env/2) %.3Lf  at %.17g\n", ci_far_w.ulp, ci_far_w.at);
    std::printf("  f                  %.3Lf  at %.17g\n", f_w.ulp, f_w.at);
    std::printf("  g                  %.3Lf  at %.17g\n", g_w.ulp, g_w.at);
  }
  CHECK(si_w.ulp <= Tol<T>::kSi);
  CHECK(ci_w.ulp <= Tol<T>::kCi);
  CHECK(ci_env_w.ulp <= Tol<T>::kCiEnv);
  CHECK(f_w.ulp <= Tol<T>::kF);
  CHECK(g_w.ulp <= Tol<T>::kG);
}

TEMPLATE_TEST_CASE("sici: symmetry and special values", "[sici]", float, double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T half_pi = static_cast<T>(1.57079632679489661923L);

  SECTION("Si is odd and ci(-x) is Ci(|x|), bit for bit") {
    for (const T x : {T(1e-30), T(1e-5), T(0.3), T(0.6165054856207163), T(1), T(2.5), T(3.5),
                      T(7), T(33), T(100), T(1e4), T(1e12), T(3e37)}) {
      const cw::SiCi<T> p = cw::sici(x);
      const cw::SiCi<T> m = cw::sici(-x);
      CHECK(m.si == -p.si);
      CHECK(m.ci == p.ci);
      CHECK(cw::si(-x) == -cw::si(x));
      CHECK(cw::ci(-x) == cw::ci(x));
    }
  }
  SECTION("x = 0") {
    const cw::SiCi<T> z = cw::sici(T(0));
    CHECK(z.si == T(0));
    CHECK_FALSE(std::signbit(z.si));
    CHECK(z.ci == -inf);
    const cw::SiCi<T> mz = cw::sici(-T(0));
    CHECK(mz.si == T(0));
    CHECK(std::signbit(mz.si));
    CHECK(mz.ci == -inf);
    const cw::AuxFG<T> a = cw::sici_aux(T(0));
    CHECK(a.f == half_pi);
    CHECK(a.g == inf);
  }
  SECTION("x = +-inf") {
    const cw::SiCi<T> p = cw::sici(inf);
    CHECK(p.si == half_pi);
    CHECK(p.ci == T(0));
    const cw::SiCi<T> m = cw::sici(-inf);
    CHECK(m.si == -half_pi);
    CHECK(m.ci == T(0));
    const cw::AuxFG<T> a = cw::sici_aux(inf);
    CHECK(a.f == T(0));
    CHECK(a.g == T(0));
  }
  SECTION("NaN in, NaN out; sici_aux outside its domain") {
    CHECK(std::isnan(cw::sici(nan).si));
    CHECK(std::isnan(cw::sici(nan).ci));
    CHECK(std::isnan(cw::sici_aux(nan).f));
    CHECK(std::isnan(cw::sici_aux(nan).g));
    CHECK(std::isnan(cw::sici_aux(T(-1)).f));
    CHECK(std::isnan(cw::sici_aux(T(-1)).g));
  }
  SECTION("results keep the tested type") {
    STATIC_REQUIRE(std::is_same_v<decltype(cw::sici(T(1)).si), T>);
    STATIC_REQUIRE(std::is_same_v<decltype(cw::sici_aux(T(1)).g), T>);
    STATIC_REQUIRE(std::is_same_v<decltype(cw::si(T(1))), T>);
    STATIC_REQUIRE(std::is_same_v<decltype(cw::ci(T(1))), T>);
  }
}

TEMPLATE_TEST_CASE("sici: small-x limits", "[sici]", float, double) {
  // Independent of the implementation's series: leading terms of DLMF 6.6.5-6.6.6 evaluated in
  // long double. Si(x) = x (1 - x^2/18 + ...), Ci(x) = gamma + ln x - x^2/4 + ..., and from
  // DLMF 6.2.17-6.2.18, f -> pi/2 and g -> -(gamma + ln x) as x -> 0.
  using T = TestType;
  const long double gamma = 0.57721566490153286060651209008240243L;
  const long double half_pi = 1.57079632679489661923132169163975144L;
  const long double eps = std::numeric_limits<T>::epsilon();
  for (const long double xl : {1e-300L, 1e-200L, 1e-100L, 1e-30L, 1e-20L, 1e-12L, 1e-9L}) {
    if (xl < static_cast<long double>(std::numeric_limits<T>::min())) continue;
    const T x = static_cast<T>(xl);
    const long double xe = static_cast<long double>(x);
    const cw::SiCi<T> sc = cw::sici(x);
    CHECK(sc.si == x);  // x^2/18 is far below half an ulp
    const long double ci_ref = gamma + std::log(xe) - xe * xe / 4;
    CHECK(std::fabs(sc.ci - ci_ref) <= 2 * eps * std::fabs(ci_ref));
    const cw::AuxFG<T> fg = cw::sici_aux(x);
    // f = pi/2 - (1 - gamma - ln x) x + O(x^2 ln x): the linear term is below 1e-8 relative here
    const long double f_ref = half_pi - (1 - gamma - std::log(xe)) * xe;
    CHECK(std::fabs(fg.f - f_ref) <= 2 * eps * f_ref + 1e-15L * half_pi);
    CHECK(std::fabs(fg.g + ci_ref) <= 2 * eps * std::fabs(ci_ref) + 2 * xe);
  }
}

TEMPLATE_TEST_CASE("sici: f and g against their asymptotic series at huge x", "[sici]", float, double) {
  // DLMF 6.12.3-6.12.4: x f ~ sum_k (-1)^k (2k)!/x^(2k), x^2 g ~ sum_k (-1)^k (2k+1)!/x^(2k). The
  // series envelope the functions; at x >= 1000 eight terms, summed here in long double, leave a
  // truncation error below 16!/x^16 ~ 2e-35.
  using T = TestType;
  const long double eps = std::numeric_limits<T>::epsilon();
  const long double half_pi = 1.57079632679489661923132169163975144L;
  for (const long double xl : {1e3L, 12345.678L, 1e5L, 3e7L, 1e10L, 1e15L, 1e20L, 1e30L, 1e37L, 1e100L,
                               1e150L, 1e300L}) {
    if (xl > static_cast<long double>(std::numeric_limits<T>::max())) continue;
    const T x = static_cast<T>(xl);
    const long double xe = static_cast<long double>(x);
    const long double t = 1 / (xe * xe);
    long double sf = 0;
    long double sg = 0;
    long double tf = 1;  // (-1)^k (2k)! t^k
    long double tg = 1;  // (-1)^k (2k+1)! t^k
    for (int k = 1; k <= 8; ++k) {
      sf += tf;
      sg += tg;
      tf *= -static_cast<long double>((2 * k - 1) * (2 * k)) * t;
      tg *= -static_cast<long double>((2 * k) * (2 * k + 1)) * t;
    }
    const long double f_as = sf / xe;
    const long double g_as = sg * t;
    const cw::AuxFG<T> fg = cw::sici_aux(x);
    CHECK(std::fabs(fg.f - f_as) <= 2 * eps * f_as);
    if (g_as >= static_cast<long double>(std::numeric_limits<T>::min())) {
      CHECK(std::fabs(fg.g - g_as) <= 3 * eps * g_as);
    } else {
      // underflow range: absolute, on the subnormal grid
      CHECK(std::fabs(fg.g - g_as) <= 2 * static_cast<long double>(std::numeric_limits<T>::denorm_min()));
    }
    // Si and Ci from the same asymptotics (DLMF 6.2.19-6.2.20), with sin/cos in long double.
    const long double s = std::sin(xe);
    const long double c = std::cos(xe);
    const long double env = f_as;  // >= sqrt(f^2 + g^2) up to O(1/x^3)
    const cw::SiCi<T> sc = cw::sici(x);
    CHECK(std::fabs(sc.ci - (f_as * s - g_as * c)) <= 3 * eps * env);
    CHECK(std::fabs(sc.si - (half_pi - f_as * c - g_as * s)) <= eps * half_pi);
  }
}

TEST_CASE("sici: derivative identities f' = -g, g' = f - 1/x", "[sici]") {
  // DLMF 6.2.17-6.2.18 differentiate to f'(x) = -g(x) and g'(x) = f(x) - 1/x; checked with a
  // fourth-order central difference, which exercises continuity across the internal breakpoints.
  for (const double x : {0.3, 0.5, 0.75, 1.0, 1.9, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 31.0, 32.0,
                         63.9, 64.0, 64.1, 200.0}) {
    const double h = 1e-3 * x;
    auto fd = [&](auto pick) {
      return (-pick(x + 2 * h) + 8 * pick(x + h) - 8 * pick(x - h) + pick(x - 2 * h)) / (12 * h);
    };
    const double df = fd([](double y) { return cw::sici_aux(y).f; });
    const double dg = fd([](double y) { return cw::sici_aux(y).g; });
    const cw::AuxFG<double> a = cw::sici_aux(x);
    CHECK(df == Approx(-a.g).epsilon(1e-9));
    CHECK(dg == Approx(a.f - 1 / x).epsilon(1e-9));
  }
}
