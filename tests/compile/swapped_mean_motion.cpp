// Compile checks of the argument order (docs/conventions.md), one case per CW_CASE value, built by
// the ctests "compile:mean_motion:*" (tests/CMakeLists.txt):
//   0  the documented order compiles (the control: the other cases fail for their own reason);
//   1  time and mean motion swapped in propagate: no matching function;
//   2  the same in stm;
//   3  a bare number for the mean motion (the deprecated overload) is an error under -Werror.
#include "cw/burn.hpp"
#include "cw/stm.hpp"
#include "cw/targeting.hpp"

double use_order() {
  const cw::MeanMotion<double> n(1.1e-3);
  const cw::Vec6<double> x0 = cw::Vec6<double>::Ones();
  const double t = 600.0;
#if CW_CASE == 0
  return cw::propagate(x0, t, n).sum() + cw::stm(t, n).sum() +
         cw::targeting_velocity<double>(x0.head<3>(), cw::Vec3<double>::Zero(), t, n).value.sum();
#elif CW_CASE == 1
  return cw::propagate(x0, n, t).sum();
#elif CW_CASE == 2
  return cw::stm(n, t).sum();
#elif CW_CASE == 3
  return cw::propagate(x0, n.value, t).sum();
#endif
}
