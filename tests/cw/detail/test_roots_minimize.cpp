#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "cw/detail/minimize.hpp"
#include "cw/detail/roots.hpp"

using cw::detail::brent_minimize;
using cw::detail::brent_root;
using cw::detail::MinimizeStatus;
using cw::detail::RootStatus;

// Reference values are independent closed forms or published constants: the Dottie number
// (root of cos x = x, OEIS A003957), cbrt(2), pi.

TEMPLATE_TEST_CASE("brent_root: simple roots to a few ulp", "[roots]", float, double) {
  using S = TestType;
  const S eps = std::numeric_limits<S>::epsilon();
  const auto dottie = brent_root([](S x) { return std::cos(x) - x; }, S(0), S(1), S(0));
  REQUIRE(dottie.ok());
  CHECK(std::abs(dottie.x - S(0.7390851332151607)) <= S(4) * eps);
  const auto cube = brent_root([](S x) { return x * x * x - S(2); }, S(0), S(2), S(0));
  REQUIRE(cube.ok());
  CHECK(std::abs(cube.x - std::cbrt(S(2))) <= S(4) * eps * S(2));
  CHECK(cube.iterations < 20);
  // The returned bracket encloses the root.
  CHECK((cube.fx == S(0) || (cube.fx < S(0)) != (cube.f_other < S(0))));
  // An absolute tolerance stops earlier, still within it.
  const auto loose = brent_root([](S x) { return x * x * x - S(2); }, S(0), S(2), S(1e-3));
  REQUIRE(loose.ok());
  CHECK(std::abs(loose.x - std::cbrt(S(2))) <= S(1e-3));
}

TEMPLATE_TEST_CASE("brent_root: corner cases report a status", "[roots]", float, double) {
  using S = TestType;
  int calls = 0;
  auto line = [&](S x) { ++calls; return x; };
  const auto at_a = brent_root(line, S(0), S(1), S(0));
  CHECK(at_a.status == RootStatus::kConverged);
  CHECK(at_a.x == S(0));
  CHECK(at_a.iterations == 0);
  const auto at_b = brent_root(line, S(-1), S(0), S(0));
  CHECK(at_b.status == RootStatus::kConverged);
  CHECK(at_b.x == S(0));
  // Flat functions: identically zero is a root at the first end; a non-zero constant brackets none.
  const auto zero = brent_root([](S) { return S(0); }, S(2), S(3), S(0));
  CHECK(zero.ok());
  CHECK(zero.x == S(2));
  const auto flat = brent_root([](S) { return S(1); }, S(2), S(3), S(0));
  CHECK(flat.status == RootStatus::kNotBracketed);
  const auto none = brent_root([](S x) { return x * x + S(1); }, S(-1), S(2), S(0));
  CHECK(none.status == RootStatus::kNotBracketed);
  const S nan = std::numeric_limits<S>::quiet_NaN();
  CHECK(brent_root([&](S) { return nan; }, S(0), S(1), S(0)).status == RootStatus::kNotBracketed);
  // The cap is honoured.
  calls = 0;
  const auto capped = brent_root([&](S x) { ++calls; return std::cos(x) - x; }, S(0), S(1), S(0), 2);
  CHECK(capped.status == RootStatus::kMaxIterations);
  CHECK(calls == 4);  // both ends and two iterations
  CHECK((capped.x >= S(0) && capped.x <= S(1)));
}

TEMPLATE_TEST_CASE("brent_minimize: smooth minima to sqrt(eps)", "[minimize]", float, double) {
  using S = TestType;
  const S eps = std::numeric_limits<S>::epsilon();
  const S root_eps = std::sqrt(eps);
  const auto quad = brent_minimize([](S x) { return (x - S(0.3)) * (x - S(0.3)); }, S(0), S(1), S(0));
  REQUIRE(quad.ok());
  CHECK(std::abs(quad.x - S(0.3)) <= S(2) * root_eps);
  const auto trig = brent_minimize([](S x) { return std::cos(x); }, S(2), S(5), S(0));
  REQUIRE(trig.ok());
  CHECK(std::abs(trig.x - S(3.14159265358979324)) <= S(8) * root_eps);
  CHECK(std::abs(trig.fx + S(1)) <= S(4) * eps);
  // +inf where infeasible: the parabolic steps are skipped there.
  const S inf = std::numeric_limits<S>::infinity();
  const auto partial = brent_minimize(
      [&](S x) { return x < S(0.5) ? inf : (x - S(0.7)) * (x - S(0.7)); }, S(0), S(1), S(0));
  REQUIRE(partial.ok());
  CHECK(std::abs(partial.x - S(0.7)) <= S(4) * root_eps);
}

TEMPLATE_TEST_CASE("brent_minimize: corner cases", "[minimize]", float, double) {
  using S = TestType;
  // Minimum at an end: the search closes in on it to the tolerance.
  const auto end = brent_minimize([](S x) { return x; }, S(0), S(1), S(1e-4));
  REQUIRE(end.ok());
  CHECK(end.x <= S(2e-4));
  // Flat: converges somewhere inside with the flat value.
  const auto flat = brent_minimize([](S) { return S(1); }, S(-1), S(1), S(1e-3));
  REQUIRE(flat.ok());
  CHECK((flat.x >= S(-1) && flat.x <= S(1)));
  CHECK(flat.fx == S(1));
  CHECK(brent_minimize([](S x) { return x; }, S(1), S(0), S(0)).status ==
        MinimizeStatus::kInvalidInterval);
  const S nan = std::numeric_limits<S>::quiet_NaN();
  CHECK(brent_minimize([](S x) { return x; }, nan, S(0), S(0)).status ==
        MinimizeStatus::kInvalidInterval);
  const auto capped = brent_minimize([](S x) { return std::cos(x); }, S(2), S(5), S(0), 3);
  CHECK(capped.status == MinimizeStatus::kMaxIterations);
  // Degenerate interval: the point itself.
  const auto point = brent_minimize([](S x) { return x * x; }, S(2), S(2), S(0));
  REQUIRE(point.ok());
  CHECK(point.x == S(2));
}
