// A downstream program of the compiled reference: one CVODE coast against the closed-form STM.
#include <cw/reference_integrator.hpp>
#include <cw/cw.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

int main() {
  const auto n = cw::mean_motion(6378.0 + 400.0);
  if (!n) return 1;
  cw::Vec6<double> x0;
  x0 << 1.0, -2.0, 0.5, 1e-3, 0.0, -1e-3;
  const auto ref = cw::reference::integrate_reference(x0, 500.0, 0.0, std::vector<double>{1000.0}, n.value);
  if (!ref) return 2;
  const cw::Vec6<double> closed = cw::propagate(x0, 1000.0, cw::MeanMotion(n.value));
  const double err = (ref.value.states[0] - closed).norm();
  // Measured 9.8e-14 km with the default Options (g++ 12, x86-64); 1e-10 leaves room for other
  // compilers and SUNDIALS builds while still catching a wrong model or a broken link.
  if (!(err < 1e-10)) return 3;
  std::printf("cw::reference consumer ok: |CVODE - closed form| = %.2e km\n", err);
  return 0;
}
