#pragma once
/// @file cw.hpp
/// Umbrella header of the header-only cw library (link target cw::cw).
/// The CVODE reference integrator (cw/cvode_reference.hpp, target cw::reference) is not included:
/// it is compiled and needs SUNDIALS.

#include "cw/constant_acceleration.hpp"
#include "cw/constants.hpp"
#include "cw/exponential_mass.hpp"
#include "cw/frames.hpp"
#include "cw/linear_mass.hpp"
#include "cw/orbit.hpp"
#include "cw/sici.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/targeting.hpp"
#include "cw/types.hpp"
#include "cw/uncertainty.hpp"
