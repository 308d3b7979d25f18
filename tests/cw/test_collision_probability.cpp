// Tests for cw/collision_probability.hpp: the short-encounter Pc (Foster's quadrature, Chan's
// series) against published values and a high-precision mpmath reference
// (tests/data/collision_probability_reference.txt, written by tests/data/gen_collision_probability.py).
//
// Published cases (the sources print the values asserted here; "to printed precision" means our
// value rounds to the printed digits):
//  * Chan's 12 test cases (Chan 2008, "Spacecraft Collision Probability", Aerospace Press; also
//    Alfano 2007, AAS 07-148), encounter-plane miss/sigma/HBR, with the exact (numerically
//    integrated) Pc and Chan's series Pc to 4 digits, as transcribed in the Orekit test suite
//    (CS-SI/Orekit, src/test/java/org/orekit/ssa/collision/shorttermencounter/probability/twod/
//    Patera2005Test.java and Chan1997Test.java), with Alfano (2009, AAS 09-233) cases 3 and 5 in
//    the encounter plane from the same files.
//  * NASA CARA Analysis Tools (github nasa/CARA_Analysis_Tools, DistributedMatlab/
//    ProbabilityOfCollision/UnitTests/PcCircle_UnitTest.m): Omitron cases 1 and 2 (ECI states and
//    covariances, 16 printed digits) and the multi-HBR case (m, m^2). CARA takes |r| itself as the
//    miss distance (r is not exactly perpendicular to v in these files: cos(r, v) = 1.4e-4 in
//    Omitron 1), we take the component of r perpendicular to v (the rectilinear closest approach);
//    the published numbers are reproduced by feeding CARA's convention to collision_probability_2d.
// Published values we do NOT reproduce, and why (each checked against mpmath):
//  * CARA multi-HBR case, HBR >= 1 km: PcCircle's printed values are 1.1e-4..2.8e-4 relative off
//    the exact integral (mpmath 50 digits agrees with us to 4e-16); HBR 10 m and 100 m agree.
//  * Orekit's Chan value for Alfano case 5, 1.7346e-202, is a truncated series; the converged
//    series is 8.7618497076e-184 (mpmath, 400 digits), asserted below. Both are far from the true
//    Pc 0.0445: Chan's equivalent-area approximation fails for aspect ratio 4800 with R >> sigma_y.
//  * Patera's 4.4509e-2 for Alfano 5 (a test disabled in Orekit as numerically unstable): the exact
//    integral is 4.45098595e-2 (mpmath row below), which rounds to 4.4510e-2.
//
// Measured accuracy against the mpmath table (gcc 12 -O2, x86-64; CW_TEST_REPORT=1 prints it):
//   double: worst relative error 3.1e-14 (all 39 rows in range, down to Pc ~ 1e-173), 1.1e-14 for
//           Pc > 1e-30;  float: 1.1e-5 against Pc at the float-rounded inputs (35 rows).

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "cw/collision_probability.hpp"
#include "test_support.hpp"

namespace {

template <typename S>
struct Tol;
template <>
struct Tol<double> {
  static constexpr double kTable = 1e-13;          // measured 3.1e-14
  static constexpr double kTableModerate = 5e-14;  // Pc > 1e-30: measured 1.1e-14
  static constexpr double kIsotropic = 5e-14;      // Chan == Foster, measured 4.4e-15
  static constexpr double kRotation = 1e-14;       // measured 5.6e-16
};
template <>
struct Tol<float> {
  static constexpr double kTable = 5e-5;           // measured 1.1e-5
  static constexpr double kTableModerate = 5e-5;   // measured 1.1e-5
  static constexpr double kIsotropic = 1e-5;       // measured 1.5e-6
  static constexpr double kRotation = 2e-6;        // measured 3.0e-7
};

/// Does `value` round to `printed` given with `digits` significant digits? Allows a relative
/// slack for the tested type's own measured error (kTableModerate).
bool rounds_to(double value, double printed, int digits, double slack) {
  const double unit = std::pow(10.0, std::floor(std::log10(std::abs(printed))) - digits + 1);
  return std::abs(value - printed) <= 0.5 * unit * (1 + 1e-9) + slack * std::abs(printed);
}

struct PlaneCase {
  double xm, ym, sx, sy, r;
  double exact;  // printed exact Pc (Patera / numerical integration)
  double chan;   // printed Chan series Pc
  int digits;
};

// Chan (2008) cases 1-12 and Alfano (2009) cases 3, 5 in the encounter plane (see file comment).
const PlaneCase kPlaneCases[] = {
    // case 1 is checked separately: its printed exact value is one unit low in the last digit
    {10, 0, 25, 50, 5, 9.181e-3, 9.189e-3, 4},
    {0, 10, 25, 75, 5, 6.571e-3, 6.586e-3, 4},
    {10, 0, 25, 75, 5, 6.125e-3, 6.135e-3, 4},
    {0, 1000, 1000, 3000, 10, 1.577e-5, 1.577e-5, 4},
    {1000, 0, 1000, 3000, 10, 1.011e-5, 1.011e-5, 4},
    {0, 10000, 1000, 3000, 10, 6.443e-8, 6.443e-8, 4},
    {10000, 0, 1000, 3000, 10, 3.219e-27, 3.216e-27, 4},
    {0, 10000, 1000, 10000, 10, 3.033e-6, 3.033e-6, 4},
    {10000, 0, 1000, 10000, 10, 9.656e-28, 9.645e-28, 4},
    {0, 5000, 1000, 3000, 50, 1.039e-4, 1.039e-4, 4},
    {5000, 0, 1000, 3000, 50, 1.564e-9, 1.556e-9, 4},
    {-3.8872073, 0.1591646, 1.4101830, 114.2585190, 15, 1.0038e-1, 3.1264e-2, 5},
};

template <typename S>
cw::Result<S> pc_plane(const PlaneCase& c, cw::PcMethod method) {
  const cw::Vec2<S> m{S(c.xm), S(c.ym)};
  cw::Mat2<S> cov;
  cov << S(c.sx * c.sx), S(0), S(0), S(c.sy * c.sy);
  return cw::collision_probability_2d<S>(m, cov, S(c.r), method);
}

struct TableRow {
  double mx, my, cxx, cxy, cyy, hbr;
  long double pc, pc_float;
};

const std::vector<TableRow>& table() {
  static const std::vector<TableRow> rows = [] {
    std::vector<TableRow> out;
    std::ifstream in(std::string(CW_TEST_DATA_DIR) + "/collision_probability_reference.txt");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      std::string f[8];
      for (auto& s : f) ls >> s;
      TableRow r{};
      double* d[6] = {&r.mx, &r.my, &r.cxx, &r.cxy, &r.cyy, &r.hbr};
      for (int i = 0; i < 6; ++i) *d[i] = std::strtod(f[i].c_str(), nullptr);
      r.pc = std::strtold(f[6].c_str(), nullptr);
      r.pc_float = f[7] == "nan" ? std::numeric_limits<long double>::quiet_NaN()
                                 : std::strtold(f[7].c_str(), nullptr);
      out.push_back(r);
    }
    return out;
  }();
  return rows;
}

// The state vectors and covariances of CARA's PcCircle_UnitTest.m (see file comment).
struct CaraCase {
  cw::Vec3<double> r1, v1, r2, v2;
  cw::Mat3<double> c1, c2;
};

CaraCase omitron1() {
  CaraCase c;
  c.r1 << 378.39559, 4305.721887, 5752.767554;
  c.v1 << 2.360800244, 5.580331936, -4.322349039;
  c.r2 << 374.5180598, 4307.560983, 5751.130418;
  c.v2 << -5.388125081, -3.946827739, 3.322820358;
  c.c1 << 44.5757544811362, 81.6751751052616, -67.8687662707124, 81.6751751052616,
      158.453402956163, -128.616921644857, -67.8687662707124, -128.616921644858, 105.490542562701;
  c.c2 << 2.31067077720423, 1.69905293875632, -1.4170164577661, 1.69905293875632,
      1.24957388457206, -1.04174164279599, -1.4170164577661, -1.04174164279599, 0.869260558223714;
  return c;
}

CaraCase omitron2() {
  CaraCase c;
  c.r1 << -3239.128337196251, 2404.575152356222, 5703.228541709001;
  c.v1 << -3.745768373154199, 5.012339015927846, -4.231864565717194;
  c.r2 << -3239.138264917246, 2404.568320465936, 5703.235605231182;
  c.v2 << 6.110192790100711, -1.767321407894830, 4.140369261741708;
  c.c1 << 0.342072996423899, -0.412677096778269, 0.371500417511149, -0.412677096778269,
      0.609905946319294, -0.540401385544286, 0.371500417511149, -0.540401385544286,
      0.521238634755377;
  c.c1 *= 1e-3;
  c.c2 << 0.028351300975134, -0.008204103437377, 0.019253747960155, -0.008204103437377,
      0.002404377774847, -0.005586512197914, 0.019253747960155, -0.005586512197914,
      0.013289250260317;
  return c;
}

CaraCase multi_hbr() {  // metres
  CaraCase c;
  c.r1 << -6.227006552549310e+06, -3.000839638747010e+06, -1.932569099062626e+05;
  c.v1 << 2.983983865443772e+03, -5.973188938878403e+03, -3.622262843716804e+03;
  c.r2 << -6.231009268962734e+06, -2.993196148130401e+06, -1.761401651747054e+05;
  c.v2 << -3.255968208692156e+02, 9.946514541875586e+02, -7.507340539210305e+03;
  c.c1 << 2.329248149898317e+04, -4.624097512511387e+04, -2.810352472705708e+04,
      -4.624097512511387e+04, 9.189373058443272e+04, 5.583858286675660e+04,
      -2.810352472705708e+04, 5.583858286675660e+04, 3.396506000245927e+04;
  c.c2 << 3.689149893147051e+07, -1.200669748208798e+08, 9.002535247181211e+08,
      -1.200669748208798e+08, 3.907735722225543e+08, -2.929990982074453e+09,
      9.002535247181211e+08, -2.929990982074453e+09, 2.196888928197153e+10;
  return c;
}

/// Pc with CARA's convention (miss = |r|, plane and covariance as ours).
double pc_cara(const CaraCase& c, double hbr) {
  const cw::Vec3<double> r = c.r2 - c.r1;
  const auto ep = cw::encounter_plane<double>(r, c.v2 - c.v1, c.c1 + c.c2);
  REQUIRE(ep.ok());
  const auto pc = cw::collision_probability_2d<double>(cw::Vec2<double>(r.norm(), 0.0), ep.value.cov, hbr);
  REQUIRE(pc.ok());
  return pc.value;
}

}  // namespace

TEMPLATE_TEST_CASE("Foster and Chan reproduce Chan's and Alfano's published cases", "[collision_probability]",
                   float, double) {
  using S = TestType;
  for (const PlaneCase& c : kPlaneCases) {
    const auto foster = pc_plane<S>(c, cw::PcMethod::kFoster);
    const auto chan = pc_plane<S>(c, cw::PcMethod::kChan);
    REQUIRE(foster.ok());
    REQUIRE(chan.ok());
    INFO("case xm=" << c.xm << " ym=" << c.ym << " foster " << double(foster.value) << " chan "
                    << double(chan.value));
    CHECK(rounds_to(double(foster.value), c.exact, c.digits, Tol<S>::kTableModerate));
    CHECK(rounds_to(double(chan.value), c.chan, c.digits, Tol<S>::kTableModerate));
  }
}

TEST_CASE("Chan case 1: the printed exact value 9.741e-3 is one unit low; mpmath says 9.7415e-3",
          "[collision_probability]") {
  const PlaneCase c{0, 10, 25, 50, 5, 0, 9.754e-3, 4};
  const auto foster = pc_plane<double>(c, cw::PcMethod::kFoster);
  const auto chan = pc_plane<double>(c, cw::PcMethod::kChan);
  REQUIRE(foster.ok());
  REQUIRE(chan.ok());
  // gen_collision_probability.py's pc_theta at 30 digits: 9.74151155827776e-3, which rounds to
  // 9.742e-3; the printed 9.741e-3 (truncated?) is 5e-5 relative below it.
  CHECK(foster.value == Approx(9.74151155827776e-3).epsilon(1e-13));
  CHECK(rounds_to(chan.value, c.chan, c.digits, 0));
}

TEST_CASE("Alfano case 5: exact integral, and Chan's converged series", "[collision_probability]") {
  const PlaneCase c{-1.2217895, 2.1230067, 0.0373279, 177.8109003, 10, 0, 0, 5};
  const auto foster = pc_plane<double>(c, cw::PcMethod::kFoster);
  const auto chan = pc_plane<double>(c, cw::PcMethod::kChan);
  REQUIRE(foster.ok());
  REQUIRE(chan.ok());
  // mpmath: gen_collision_probability.py's pc_theta at 30 digits on these inputs.
  CHECK(foster.value == Approx(4.45098595229201e-2).epsilon(1e-12));
  // mpmath, 400 digits, the series summed to convergence (see the file comment).
  CHECK(chan.value == Approx(8.7618497076272996e-184).epsilon(1e-11));
}

TEST_CASE("CARA Omitron cases reproduce all printed digits with CARA's miss convention",
          "[collision_probability]") {
  // PcCircle_UnitTest.m: testOmitronCase1b, testOmitronCase2 (HBR 20 m, km units).
  const double pc1 = pc_cara(omitron1(), 0.020);
  const double pc2 = pc_cara(omitron2(), 0.020);
  cw_test::report<double>("CARA Omitron 1 relative difference", std::abs(pc1 / 2.706023476569786e-05 - 1));
  cw_test::report<double>("CARA Omitron 2 relative difference", std::abs(pc2 / 1.807363058494765e-01 - 1));
  CHECK(pc1 == Approx(2.706023476569786e-05).epsilon(1e-12));  // measured 4.3e-14
  CHECK(pc2 == Approx(1.807363058494765e-01).epsilon(1e-13));  // measured 1.1e-15
  // Our default (perpendicular miss) differs by the tilt of r against the plane: 1.9e-8 and 1.6e-4.
  const CaraCase c = omitron1();
  const auto ours = cw::collision_probability<double>(c.r2 - c.r1, c.v2 - c.v1, c.c1 + c.c2, 0.020);
  REQUIRE(ours.ok());
  CHECK(ours.value == Approx(pc1).epsilon(1e-7));
  CHECK(ours.value != pc1);
}

TEST_CASE("CARA multi-HBR case: printed values up to 100 m, mpmath beyond", "[collision_probability]") {
  const CaraCase c = multi_hbr();
  // PcCircle_UnitTest.m testMultipleElements; printed to 16 digits, CARA asserts 1e-10 against
  // its own output. HBR 10 m, 100 m: measured 2.0e-8 and 1.9e-9 from the printed values.
  CHECK(pc_cara(c, 10.0) == Approx(2.514939701718358e-15).epsilon(5e-8));
  CHECK(pc_cara(c, 100.0) == Approx(1.232312816404174e-05).epsilon(5e-9));
  // HBR 1, 3, 10, 30 km: the printed values are 1e-4 off; mpmath (50 digits) on the same plane
  // (miss 19168.402064276903 m, cov [15180039143.219627, -102751635.01567554, 695859.60008187452]).
  CHECK(pc_cara(c, 10.0) == Approx(2.5149396503460818e-15).epsilon(1e-12));
  CHECK(pc_cara(c, 1000.0) == Approx(6.3426234962403201e-03).epsilon(1e-13));
  CHECK(pc_cara(c, 30000.0) == Approx(1.9010086207608546e-01).epsilon(1e-13));
}

TEMPLATE_TEST_CASE("Foster matches the mpmath reference table", "[collision_probability]", float,
                   double) {
  using S = TestType;
  double worst = 0, worst_moderate = 0;
  std::size_t checked = 0;
  for (const TableRow& row : table()) {
    const cw::Vec2<S> m{S(row.mx), S(row.my)};
    cw::Mat2<S> cov;
    cov << S(row.cxx), S(row.cxy), S(row.cxy), S(row.cyy);
    const auto pc = cw::collision_probability_2d<S>(m, cov, S(row.hbr));
    const long double ref = sizeof(S) == 4 ? row.pc_float : row.pc;
    INFO("row hbr=" << row.hbr << " cxx=" << row.cxx << " ref " << double(ref));
    if (std::isnan(ref)) {  // the float-rounded covariance is not positive definite
      CHECK_FALSE(pc.ok());
      continue;
    }
    REQUIRE(pc.ok());
    if (ref < std::numeric_limits<S>::min() * 1e6L) {  // under the type's range: 0 or tiny
      CHECK(double(pc.value) <= double(std::numeric_limits<S>::min()) * 1e7);
      continue;
    }
    const double err = double(std::abs((static_cast<long double>(pc.value) - ref) / ref));
    worst = std::max(worst, err);
    if (ref > 1e-30L) worst_moderate = std::max(worst_moderate, err);
    CHECK(err <= Tol<S>::kTable);
    ++checked;
  }
  CHECK(checked >= 35);  // the rest of the 70 rows underflow the type (see the generator's STATUS)
  CHECK(worst_moderate <= Tol<S>::kTableModerate);
  cw_test::report<S>("Foster vs mpmath table, worst relative error", worst);
  cw_test::report<S>("Foster vs mpmath table, worst relative error (Pc > 1e-30)", worst_moderate);
}

TEMPLATE_TEST_CASE("Chan's series is exact for an isotropic covariance", "[collision_probability]",
                   float, double) {
  using S = TestType;
  double worst = 0;
  for (double miss : {0.0, 0.3, 1.0, 3.0, 8.0}) {
    for (double hbr : {1e-3, 0.1, 1.0, 4.0}) {
      const cw::Vec2<S> m{S(miss * 0.6), S(miss * 0.8)};
      const cw::Mat2<S> cov = cw::Mat2<S>::Identity() * S(2.25);
      const auto f = cw::collision_probability_2d<S>(m, cov, S(hbr));
      const auto c = cw::collision_probability_2d<S>(m, cov, S(hbr), cw::PcMethod::kChan);
      REQUIRE(f.ok());
      REQUIRE(c.ok());
      worst = std::max(worst, std::abs(double(c.value) / double(f.value) - 1));
    }
  }
  cw_test::report<S>("Chan vs Foster, isotropic (Rician, exact)", worst);
  CHECK(worst <= Tol<S>::kIsotropic);
}

TEMPLATE_TEST_CASE("Pc is invariant under rotation of the plane basis and of the miss sign",
                   "[collision_probability]", float, double) {
  using S = TestType;
  const cw::Vec2<S> m{S(0.7), S(-0.2)};
  cw::Mat2<S> cov;
  cov << S(0.5), S(0.3), S(0.3), S(0.4);
  const S base = cw::collision_probability_2d<S>(m, cov, S(0.3)).value;
  double worst = 0;
  for (double angle : {0.3, 1.1, 2.5, 3.14159}) {
    const Eigen::Rotation2D<S> rot{S(angle)};
    const cw::Mat2<S> q = rot.toRotationMatrix();
    const S pc = cw::collision_probability_2d<S>(q * m, q * cov * q.transpose(), S(0.3)).value;
    const S flipped = cw::collision_probability_2d<S>(-(q * m), q * cov * q.transpose(), S(0.3)).value;
    worst = std::max({worst, std::abs(double(pc / base) - 1), std::abs(double(flipped / base) - 1)});
  }
  cw_test::report<S>("rotation invariance", worst);
  CHECK(worst <= Tol<S>::kRotation);
}

TEMPLATE_TEST_CASE("Corners: underflow returns 0, tiny sigma gives 0 or 1, huge sigma the area rule",
                   "[collision_probability]", float, double) {
  using S = TestType;
  const cw::Mat2<S> unit = cw::Mat2<S>::Identity();
  // Miss 60 sigma: e^-1800 underflows in both types; the result is exactly 0, not NaN.
  const auto far = cw::collision_probability_2d<S>(cw::Vec2<S>(S(60), S(0)), unit, S(0.5));
  REQUIRE(far.ok());
  CHECK(far.value == S(0));
  const auto far_chan =
      cw::collision_probability_2d<S>(cw::Vec2<S>(S(60), S(0)), unit, S(0.5), cw::PcMethod::kChan);
  REQUIRE(far_chan.ok());
  CHECK(far_chan.value == S(0));
  // sigma << HBR: the Gaussian is a point, inside (Pc = 1) or outside (Pc = 0) the disk. sigma/R
  // = 1e-6 in double; in float 1e-3, because x = x_m + R sin t cancels to R eps_float = 1.2e-7 R
  // near the peak, a sizeable fraction of sigma below that (sigma/R = 1e-6 in float: Pc = 0.99953).
  const S tiny_sigma = sizeof(S) == 4 ? S(1e-3) : S(1e-6);
  const cw::Mat2<S> tiny = unit * (tiny_sigma * tiny_sigma);
  CHECK(cw::collision_probability_2d<S>(cw::Vec2<S>(S(0.5), S(0.2)), tiny, S(1)).value ==
        Approx(1).epsilon(sizeof(S) == 4 ? 1e-5 : 2e-11));  // measured 1.1e-6 float, 6.8e-12 double
  CHECK(cw::collision_probability_2d<S>(cw::Vec2<S>(S(1.5), S(0)), tiny, S(1)).value == S(0));
  // sigma 1e6 of the HBR: density constant over the disk, Pc = R^2 / (2 sx sy) e^(-v/2) to O(R^2/s^2).
  cw::Mat2<S> huge;
  huge << S(1e12), S(0), S(0), S(4e12);
  const S expected = S(1) / (S(2) * S(1e6) * S(2e6)) * std::exp(-S(0.5) * S(1e6 * 1e6) / S(1e12));
  CHECK(cw::collision_probability_2d<S>(cw::Vec2<S>(S(1e6), S(0)), huge, S(1)).value ==
        Approx(expected).epsilon(sizeof(S) == 4 ? 1e-4 : 1e-11));
}

/// 1 - Pc <= exp(-d^2 / (2 sx^2)), d = hbr - |miss|, sx the major standard deviation (the Gaussian
/// mass outside the disk of radius d about the mean, bounded by P(sx^2 chi2_2 > d^2)); in long
/// double from the inputs, independent of the integrator.
long double swallow_tail_bound(long double xm, long double ym, long double sx, long double hbr) {
  const long double d = hbr - std::hypot(xm, ym);
  return std::exp(-d * d / (2.0L * sx * sx));
}

TEMPLATE_TEST_CASE("Pc is exactly 1 where the disk swallows the distribution",
                   "[collision_probability]", float, double) {
  using S = TestType;
  // The tail bound below eps/4 (the half-spacing of the numbers below 1): the true Pc rounds to 1.
  // Foster's quadrature alone landed an ulp or two low (the fuzzer: 1 - 1.1e-16 at sigma 1e9, HBR
  // 1e15; measured on the cases marked below, and 84 of 270 of a scan of HBR/sigma 10..1e16).
  const long double half_spacing = std::numeric_limits<S>::epsilon() / 4.0L;
  struct Swallow {
    double xm, ym, sx, sy, hbr;
  };
  const Swallow cases[] = {
      {3e14, -2e14, 1e9, 1e9, 1e15},       // the fuzzer's scale
      {0, 0, 1e9, 1e9, 1e15},              // quadrature alone: 1 ulp low in float
      {0, 0, 1e9, 5e8, 1e11},              // 1 ulp low in double
      {7e10, 0, 1e9, 1e9, 1e11},           // 2 ulps low in double
      {0, 0, 1, 1, sizeof(S) == 4 ? 6.1 : 8.8},  // isotropic, just past the bound
      {0.2, 0, 0.1, 0.1, 1.2},             // d = 10 sx
      {5, 3, 1, 1e-4, 30},                 // elongated, miss off both axes
      {0, 40, 2, 1e-3, 100},               // miss along the minor axis, d = 30 sx
      {1e-73, 0, 1e-75, 1e-76, 2e-73}      // tiny scale (double; float: 0, skipped)
  };
  for (const Swallow& c : cases) {
    if (!(S(c.sy) > S(0)) || !(S(c.hbr) > S(0))) continue;  // outside the type's range
    CAPTURE(c.xm, c.ym, c.sx, c.sy, c.hbr);
    REQUIRE(swallow_tail_bound(c.xm, c.ym, c.sx, c.hbr) <= half_spacing);
    cw::Mat2<S> cov;
    cov << S(c.sx) * S(c.sx), S(0), S(0), S(c.sy) * S(c.sy);
    const auto pc = cw::collision_probability_2d<S>(cw::Vec2<S>(S(c.xm), S(c.ym)), cov, S(c.hbr));
    REQUIRE(pc.ok());
    CHECK(pc.value == S(1));
    // Rotated basis: the same encounter, the same exact 1 (where the rotated covariance keeps
    // its minor axis in the type's precision).
    if (c.sy < 1e-2 * c.sx) continue;
    const Eigen::Rotation2D<S> rot{S(0.7)};
    const cw::Mat2<S> q = rot.toRotationMatrix();
    const auto turned = cw::collision_probability_2d<S>(q * cw::Vec2<S>(S(c.xm), S(c.ym)),
                                                        q * cov * q.transpose(), S(c.hbr));
    REQUIRE(turned.ok());
    CHECK(turned.value == S(1));
  }
  // Chan's series is 1 where its equivalent circle swallows its Rician (isotropic, or the miss on
  // the major axis). With a miss off the major axis of an elongated covariance it is not (1 - 1 in
  // both elongated cases above: Pc ~ 0): its equivalent-area approximation fails for R >> sigma_y
  // (file comment).
  for (const Swallow& c : cases) {
    if (!(S(c.sy) > S(0)) || !(c.sx == c.sy || c.ym == 0.0)) continue;
    cw::Mat2<S> cov;
    cov << S(c.sx) * S(c.sx), S(0), S(0), S(c.sy) * S(c.sy);
    const auto chan = cw::collision_probability_2d<S>(cw::Vec2<S>(S(c.xm), S(c.ym)), cov, S(c.hbr),
                                                      cw::PcMethod::kChan);
    REQUIRE(chan.ok());
    CHECK(chan.value == S(1));
  }
}

TEMPLATE_TEST_CASE("Pc just short of the swallowing bound is the Rayleigh value, not 1",
                   "[collision_probability]", float, double) {
  using S = TestType;
  // Zero miss, isotropic sigma: Pc = 1 - exp(-R^2 / (2 sigma^2)) (Rayleigh), below the bound's
  // d = 8.73 sigma (double) / 6.00 sigma (float), where the quadrature still does the work.
  for (const double r : sizeof(S) == 4 ? std::vector<double>{3.0, 4.0, 5.0}
                                       : std::vector<double>{5.0, 7.0, 8.5}) {
    const double expected = -std::expm1(-r * r / 2.0);
    const auto pc = cw::collision_probability_2d<S>(cw::Vec2<S>::Zero(), cw::Mat2<S>::Identity(), S(r));
    REQUIRE(pc.ok());
    CAPTURE(r, double(pc.value) - expected);
    // measured: 1 eps (double, R = 8.5 sigma), 0.57 eps (float, R = 4 sigma)
    CHECK(std::abs(double(pc.value) - expected) <= 2.0 * double(std::numeric_limits<S>::epsilon()));
  }
}

TEST_CASE("Aspect ratio 1e5: the minor axis is a step, Pc is the chord fraction of the major axis",
          "[collision_probability]") {
  // sigma_y -> 0: Pc -> Int over the chord at y = 0 of the major-axis density, i.e.
  // P(|X - x_m| <= sqrt(R^2 - y_m^2)) with X ~ N(0, s_x^2); the correction is O(s_y^2 / R^2).
  const double sx = 1.0, sy = 1e-5, xm = 0.3, ym = 0.4, r = 0.5;
  cw::Mat2<double> cov;
  cov << sx * sx, 0, 0, sy * sy;
  const double half = std::sqrt(r * r - ym * ym);
  const double chord = 0.5 * (std::erf((xm + half) / std::sqrt(2.0)) - std::erf((xm - half) / std::sqrt(2.0)));
  const auto pc = cw::collision_probability_2d<double>(cw::Vec2<double>(xm, ym), cov, r);
  REQUIRE(pc.ok());
  CHECK(pc.value == Approx(chord).epsilon(1e-8));
}

TEMPLATE_TEST_CASE("encounter_plane projects along the relative velocity", "[collision_probability]",
                   float, double) {
  using S = TestType;
  const cw::Vec3<S> v(S(0.1), S(-7), S(0.3));
  const cw::Vec3<S> perp = cw::Vec3<S>(S(1), S(0.2), S(-0.4)).cross(v).normalized() * S(0.25);
  const cw::Vec3<S> r = perp + v * S(3);  // 3 s before/after TCA: same rectilinear encounter
  cw::Mat3<S> c;
  c << S(0.04), S(0.01), S(0), S(0.01), S(0.09), S(0.02), S(0), S(0.02), S(0.01);
  const auto ep = cw::encounter_plane<S>(r, v, c);
  REQUIRE(ep.ok());
  CHECK(double(ep.value.miss(0)) == Approx(0.25).epsilon(1e-5));
  // e1 comes from r - e3 (e3 . r), |r| = 21 km for a 0.25 km miss: a cancellation of 84 eps.
  const double plane_tol = 100 * double(std::numeric_limits<S>::epsilon());  // measured 45 eps float
  CHECK(double(std::abs(ep.value.e1.dot(v)) / v.norm()) <= plane_tol);
  CHECK(double(std::abs(ep.value.e2.dot(v)) / v.norm()) <= plane_tol);
  const auto at_tca = cw::collision_probability<S>(perp, v, c, S(0.05));
  const auto early = cw::collision_probability<S>(r, v, c, S(0.05));
  REQUIRE(at_tca.ok());
  REQUIRE(early.ok());
  CHECK(double(early.value) == Approx(double(at_tca.value)).epsilon(sizeof(S) == 4 ? 1e-4 : 1e-12));
  // Head-on (r parallel to v): any in-plane basis; Pc is the value at zero miss.
  const auto head_on = cw::encounter_plane<S>(v * S(2), v, c);
  REQUIRE(head_on.ok());
  CHECK(head_on.value.miss(0) <= S(4) * std::numeric_limits<S>::epsilon() * S(2) * v.norm());
}

TEMPLATE_TEST_CASE("collision_probability_cw propagates state and covariance with the CW STM",
                   "[collision_probability]", float, double) {
  using S = TestType;
  const double n = 0.0011, t_ca = 900.0;
  // A pass 15 m from the chief at t_ca, crossing at 10 m/s; x0 is that state taken back to t = 0.
  cw::Vec6<double> x_ca;
  x_ca << 0.012, 0.0, 0.009, 0.001, -0.01, 0.002;
  const cw::Vec6<double> x0 = cw_test::cw_expm(n, -t_ca).cast<double>() * x_ca;
  cw::Mat6<double> p0 = cw::Mat6<double>::Zero();
  p0.diagonal() << 1e-5, 4e-5, 1e-5, 1e-11, 1e-11, 1e-11;
  p0(0, 4) = p0(4, 0) = 5e-9;
  // Independent propagation: the long-double matrix exponential of the CW system.
  const auto phi = cw_test::cw_expm(n, t_ca).cast<double>().eval();
  const cw::Vec6<double> x = phi * x0;
  const cw::Mat6<double> p = phi * p0 * phi.transpose();
  const auto ref = cw::collision_probability<double>(x.head<3>(), x.tail<3>(), p.topLeftCorner<3, 3>(), 0.02);
  const auto pc = cw::collision_probability_cw<S>(x0.cast<S>(), p0.cast<S>(), S(t_ca), cw::MeanMotion<S>(S(n)), S(0.02));
  REQUIRE(ref.ok());
  REQUIRE(pc.ok());
  CHECK(ref.value > 1e-3);
  cw_test::report<S>("CW-propagated Pc vs long-double expm route", std::abs(double(pc.value) / ref.value - 1));
  CHECK(double(pc.value) == Approx(ref.value).epsilon(sizeof(S) == 4 ? 2e-3 : 1e-9));
}

TEMPLATE_TEST_CASE("bad input is rejected with a message naming the parameter",
                   "[collision_probability]", float, double) {
  using S = TestType;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  const cw::Vec3<S> r(S(0.1), S(0), S(0)), v(S(0), S(7), S(0));
  const cw::Mat3<S> c = cw::Mat3<S>::Identity() * S(0.01);
  const auto msg = [](const auto& res) { return std::string(res.message); };
  CHECK(msg(cw::collision_probability<S>(r, v, c, S(0))) == "hbr: hard-body radius must be finite and > 0");
  CHECK(msg(cw::collision_probability<S>(r, v, c, -S(1))) == "hbr: hard-body radius must be finite and > 0");
  CHECK(msg(cw::collision_probability<S>(r, v, c, inf)) == "hbr: hard-body radius must be finite and > 0");
  CHECK(msg(cw::collision_probability<S>(r, cw::Vec3<S>::Zero(), c, S(0.01))) ==
        "v: relative velocity must be finite and non-zero");
  CHECK(msg(cw::collision_probability<S>(cw::Vec3<S>(nan, S(0), S(0)), v, c, S(0.01))) ==
        "r: relative position must be finite");
  cw::Mat3<S> indefinite = c;
  indefinite(0, 0) = -S(0.01);
  CHECK(msg(cw::collision_probability<S>(r, v, indefinite, S(0.01))) ==
        "cov: covariance must be positive semi-definite");
  cw::Mat3<S> asym = c;
  asym(0, 1) = S(0.001);
  CHECK(msg(cw::collision_probability<S>(r, v, asym, S(0.01))) == "cov: covariance must be finite and symmetric");
  // PSD but singular in the plane (all the uncertainty along v).
  cw::Mat3<S> along_v = cw::Mat3<S>::Zero();
  along_v(1, 1) = S(1);
  CHECK(msg(cw::collision_probability<S>(r, v, along_v, S(0.01))) ==
        "cov: covariance projected on the encounter plane must be positive definite");
  cw::Mat2<S> c2 = cw::Mat2<S>::Identity();
  c2(1, 1) = S(0);
  CHECK(msg(cw::collision_probability_2d<S>(cw::Vec2<S>(S(1), S(0)), c2, S(1))) ==
        "cov: encounter-plane covariance must be positive definite");
  CHECK(msg(cw::collision_probability_2d<S>(cw::Vec2<S>(nan, S(0)), cw::Mat2<S>::Identity(), S(1))) ==
        "miss: miss vector must be finite");
  const cw::Vec6<S> x0 = cw::Vec6<S>::Ones();
  CHECK(msg(cw::collision_probability_cw<S>(x0, -cw::Mat6<S>::Identity(), S(10), cw::MeanMotion<S>(S(0.001)), S(0.01))) ==
        "P0: relative covariance must be finite, symmetric and positive semi-definite");
  CHECK(msg(cw::collision_probability_cw<S>(x0, cw::Mat6<S>::Identity(), S(10), cw::MeanMotion<S>(S(0)), S(0.01))) ==
        "n: mean motion must be finite and > 0");
  CHECK(msg(cw::collision_probability_cw<S>(x0, cw::Mat6<S>::Identity(), nan, cw::MeanMotion<S>(S(0.001)), S(0.01))) ==
        "t_ca: time of closest approach must be finite");
}
