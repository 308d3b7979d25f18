#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "cw/detail/trig.hpp"
#include "../test_support.hpp"

// Reference: Taylor series in long double (for |x| < 2) or long double libm, both independent of
// the Scalar-precision implementation under test.
static long double x_minus_sin_ref(long double x) {
  if (std::fabs(x) >= 2.0L) return x - std::sin(x);
  long double term = x * x * x / 6.0L, sum = term;
  for (int k = 2; k < 30; ++k) {
    term *= -x * x / static_cast<long double>((2 * k) * (2 * k + 1));
    sum += term;
  }
  return sum;
}

TEMPLATE_TEST_CASE("x_minus_sin and one_minus_cos keep full relative precision", "[trig]", float,
                   double) {
  using S = TestType;
  const S eps = std::numeric_limits<S>::epsilon();
  double worst_xms = 0, worst_omc = 0;
  for (double lx = -30; lx <= 3; lx += 0.01) {
    for (double sign : {-1.0, 1.0}) {
      const S x = static_cast<S>(sign * std::pow(10.0, lx));
      const long double xl = x;
      const long double ref_xms = x_minus_sin_ref(xl);
      const long double ref_omc = 2.0L * std::sin(xl / 2) * std::sin(xl / 2);
      if (ref_xms != 0 && std::isnormal(static_cast<S>(ref_xms))) {
        worst_xms = std::max(worst_xms, double(std::fabs((cw::detail::x_minus_sin(x) - ref_xms) / ref_xms)));
      }
      if (ref_omc != 0 && std::isnormal(static_cast<S>(ref_omc))) {
        worst_omc = std::max(worst_omc, double(std::fabs((cw::detail::one_minus_cos(x) - ref_omc) / ref_omc)));
      }
    }
  }
  // Measured: x - sin x 2.4 eps (double) / 1.5 eps (float); 1 - cos x 1.3 eps / 1.2 eps.
  cw_test::report<S>("x - sin x relative", worst_xms);
  cw_test::report<S>("1 - cos x relative", worst_omc);
  CHECK(worst_xms <= 4 * eps);
  CHECK(worst_omc <= 4 * eps);
}

TEMPLATE_TEST_CASE("product_error is the exact rounding error of a product", "[trig]", float, double,
                   long double) {
  // Independent reference: the correctly rounded fma of the C library computes a * b - p
  // exactly (the error of a product is representable), whichever path product_error takes.
  using S = TestType;
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> mant(0.5, 1.0);
  std::uniform_int_distribution<int> expo(-40, 40);  // no underflow of the error, even in float
  for (int i = 0; i < 20000; ++i) {
    const S a = static_cast<S>(std::ldexp(mant(rng), expo(rng))) * (i % 2 ? S(1) : S(-1));
    const S b = static_cast<S>(std::ldexp(mant(rng), expo(rng)));
    const S p = a * b;
    CHECK(cw::detail::product_error(a, b, p) == std::fma(a, b, -p));
  }
}
