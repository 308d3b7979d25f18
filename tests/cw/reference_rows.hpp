#pragma once
// The reader of the mpmath reference files tests/data/*_reference.txt (written by
// tests/data/gen_*.py) shared by the thrust-arc tests, and the error measure they use.
//
// Line format: `kind input... particular[6] total[6]`, kind "d" (double inputs) or "f" (every input
// rounded to float first); inputs are exact doubles (Python repr), outputs 20 significant digits
// (RSW, state [x y z vx vy vz], km, km/s). Lines starting with '#' are comments.

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cw/detail/linear_mass_impl.hpp"

namespace cw_test {

/// The reference outputs of one line; a test's row type derives from it and adds its inputs.
struct ReferenceOutputs {
  bool is_float = false;
  long double part[6] = {0, 0, 0, 0, 0, 0};
  long double total[6] = {0, 0, 0, 0, 0, 0};
};

/// Every well-formed line of tests/data/`file` as a Row (derived from ReferenceOutputs); the
/// inputs are read in file order by read_inputs(row, next), where next() returns the next input as
/// a double. Empty when the file is missing.
template <class Row, class ReadInputs>
std::vector<Row> read_reference_rows(const std::string& file, ReadInputs read_inputs) {
  std::vector<Row> out;
  std::ifstream in(std::string(CW_TEST_DATA_DIR) + "/" + file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string kind, tok;
    ls >> kind;
    Row r;
    r.is_float = kind == "f";
    // inputs with strtod (exact: they are repr of doubles), outputs with strtold
    read_inputs(r, [&ls, &tok]() {
      ls >> tok;
      return std::strtod(tok.c_str(), nullptr);
    });
    for (long double* block : {r.part, r.total})
      for (int i = 0; i < 6; ++i) {
        ls >> tok;
        block[i] = std::strtold(tok.c_str(), nullptr);
      }
    if (ls) out.push_back(r);
  }
  return out;
}

/// The inputs every thrust-arc file ends with: the thrust vector a (A = sgn ve in km/s, or the
/// acceleration in km/s^2) and the initial state x0.
struct ArcRow : ReferenceOutputs {
  double a[3] = {0, 0, 0};
  double x0[6] = {0, 0, 0, 0, 0, 0};
};

/// read_reference_rows for a Row derived from ArcRow: read_params(row, next) reads the leading
/// inputs (the model and the arc), then a and x0 are read.
template <class Row, class ReadParams>
std::vector<Row> read_arc_rows(const std::string& file, ReadParams read_params) {
  return read_reference_rows<Row>(file, [&read_params](Row& r, auto next) {
    read_params(r, next);
    for (double& v : r.a) v = next();
    for (double& v : r.x0) v = next();
  });
}

/// Normwise relative error of a 3-block: |got - ref| / |ref| (position and velocity blocks are
/// measured separately: km and km/s are not commensurable).
template <typename V>
double block_err(const V& got, const long double* ref) {
  long double num = 0, den = 0;
  for (int i = 0; i < 3; ++i) {
    const long double d = static_cast<long double>(got(i)) - ref[i];
    num += d * d;
    den += ref[i] * ref[i];
  }
  return static_cast<double>(std::sqrt(num / den));
}

/// max of block_err over the position and velocity blocks of a 6-state.
template <typename V6>
double state_err(const V6& got, const long double* ref) {
  const double pos = block_err(got.template head<3>(), ref);
  const double vel = block_err(got.template tail<3>(), ref + 3);
  return pos > vel ? pos : vel;
}

/// The regime of cw/detail/linear_mass_impl.hpp a linear-mass arc of frequency f (the mean
/// motion, or an SS frequency), length t and mass m0 - mdot s falls in (index of kLmRegimeName).
inline int lm_regime(double f, double t, double m0, double mdot) {
  const double th = f * t;
  const double v = mdot * t / (m0 - mdot * t);
  const double b = f * ((m0 - mdot * t) / mdot);
  if (th >= cw::detail::kLmSmallPhase) return b >= cw::detail::kLmAsymptotic ? 3 : 2;
  return v >= cw::detail::kLmForwardMoments ? 1 : 0;
}

inline const char* const kLmRegimeName[4] = {"P- (nt<1, v<1/2)", "P+ (nt<1, v>=1/2)",
                                             "F- (nt>=1, b<48: f, g)", "F+ (nt>=1, b>=48: df, dg)"};

}  // namespace cw_test
