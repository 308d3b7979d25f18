#pragma once
// The instruction-set levels the simd tests run at (tests/simd/*.cpp): the one CW_SIMD forces (the
// ctest entries simd:<level>), else every level this machine and build have.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "simd_dispatch.hpp"

namespace cw_test {

inline std::vector<cw::simd::Isa> simd_levels() {
  using cw::simd::Isa;
  std::vector<Isa> out;
  const char* env = std::getenv("CW_SIMD");
  for (Isa isa : {Isa::kScalar, Isa::kSse2, Isa::kAvx2, Isa::kAvx512}) {
    if (!cw::simd::isa_available(isa)) continue;
    if (env == nullptr || std::string(env) == cw::simd::isa_name(isa)) out.push_back(isa);
  }
  if (env != nullptr && out.empty()) {
    std::fprintf(stderr, "CW_SIMD=%s: not available on this machine or build; nothing tested\n", env);
  }
  return out;
}

}  // namespace cw_test
