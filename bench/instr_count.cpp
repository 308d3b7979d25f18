// Instructions per state of the batch kernels, for callgrind (the machine is shared, so counts are
// the stable measure beside the times): `bench/instr_count KERNEL CALLS` runs KERNEL CALLS times on
// the bench's 4096 states; bench/count_instructions runs it under callgrind with CALLS = 20 and 0
// and prints (difference) / (20 x 4096). KERNEL: propagate, linear_mass, linear_mass_scalar, sici.
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <cstring>
#include <vector>

#include <cw/linear_mass.hpp>
#include <cw/sici.hpp>

#include "bench_common.hpp"
#include "simd_dispatch.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s propagate|linear_mass|linear_mass_scalar|sici CALLS\n", argv[0]);
    return 2;
  }
  const char* kernel = argv[1];
  const int calls = std::atoi(argv[2]);
  const std::vector<double> t = bench::spread(4096, 1.0, bench::kT);
  std::vector<double> x0(6 * t.size()), out(6 * t.size()), xs(t.size()), si(t.size()), ci(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (int c = 0; c < 6; ++c) x0[6 * i + c] = bench::x0()(c);
    xs[i] = 1e-3 * std::pow(1e6, double(i) / double(t.size()));  // log-spaced in [1e-3, 1e3]
  }
  const cw::Vec3<double> ve = bench::ve();
  const double ad[3] = {ve(0), ve(1), ve(2)};
  double sink = 0.0;
  for (int k = 0; k < calls; ++k) {
    if (std::strcmp(kernel, "propagate") == 0) {
      cw::simd::propagate_batch(x0.data(), t.data(), bench::kN, out.data(), t.size());
    } else if (std::strcmp(kernel, "linear_mass") == 0) {
      cw::simd::linear_mass_propagate_batch(x0.data(), t.data(), bench::kN, bench::kM0, bench::kMdot, ad, out.data(),
                                            t.size());
    } else if (std::strcmp(kernel, "linear_mass_scalar") == 0) {
      for (std::size_t i = 0; i < t.size(); ++i) {
        sink += cw::linear_mass_propagate<double>(bench::x0(), t[i], cw::MeanMotion<double>(bench::kN), bench::kM0,
                                                  bench::kMdot, ve)(0);
      }
    } else if (std::strcmp(kernel, "sici") == 0) {
      cw::simd::sici_batch(xs.data(), si.data(), ci.data(), xs.size());
    } else {
      std::fprintf(stderr, "unknown kernel %s\n", kernel);
      return 2;
    }
    sink += out[6 * (std::size_t(k) % t.size())] + si[0];
  }
  std::printf("%s %s %g\n", kernel, cw::simd::isa_name(cw::simd::active_isa()), sink);
  return 0;
}
