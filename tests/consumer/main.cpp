// A downstream program: one collision velocity, checked against v0 -> -r0 / t for a short transfer.
#include <cw/cw.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const auto n = cw::mean_motion(6378.0 + 400.0);
  if (!n) return 1;
  const auto v = cw::collision_velocity<double>(cw::Vec3<double>(1.0, 2.0, 3.0), 1e-3, cw::MeanMotion<double>(n.value));
  if (!v || std::abs(v.value(0) + 1000.0) > 0.1) return 2;  // -r0 / t plus O(n |r0|)
  std::printf("cw consumer ok: v0 = (%.6f, %.6f, %.6f) km/s\n", v.value(0), v.value(1), v.value(2));
  return 0;
}
