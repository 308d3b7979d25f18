# Compiled CVODE reference integrator: cw::reference (include/cw/reference_integrator.hpp,
# cw/reference_burn_plan.hpp, cw/reference_encounter.hpp; private helpers in src/cvode_support.hpp).
#
# Linked into the Python extension, so it is position-independent. SUNDIALS is linked statically and
# PRIVATE: consumers see only cw::cw. Note: in SUNDIALS 6.x, libsundials_cvode.a already bundles the
# serial N_Vector, the dense SUNMatrix/SUNLinearSolver and the nonlinear solvers. We do not link
# SUNDIALS::sunlinsoldense_static: its Debian export drags in SUNDIALS::sunmatrixdense_shared (a
# runtime dependency on libsundials_sunmatrixdense.so), and cvode_static already provides it.
add_library(cw_reference STATIC reference_integrator.cpp reference_burn_plan.cpp reference_encounter.cpp)
add_library(cw::reference ALIAS cw_reference)
set_target_properties(cw_reference PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(cw_reference
  PUBLIC cw::cw
  PRIVATE SUNDIALS::cvode_static SUNDIALS::nvecserial_static SUNDIALS::sunmatrixdense_static
          $<BUILD_INTERFACE:cw::warnings>)
