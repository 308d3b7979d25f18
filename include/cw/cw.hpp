#pragma once
/// @file cw.hpp
/// Umbrella header of the header-only cw library (link target cw::cw).
/// Not included: the CVODE reference integrator (cw/reference_integrator.hpp, cw/reference_burn_plan.hpp,
/// target cw::reference: compiled, needs SUNDIALS), the multi-threaded collision-map engine and
/// the thread pool it runs on (cw/collision_batch.hpp, cw/parallel.hpp: pull in std::thread).

#include "cw/burn.hpp"
#include "cw/cam.hpp"
#include "cw/cam_trade.hpp"
#include "cw/collision.hpp"
#include "cw/collision_probability.hpp"
#include "cw/pc_dilution.hpp"
#include "cw/constant_acceleration.hpp"
#include "cw/constants.hpp"
#include "cw/eccentric_burn.hpp"
#include "cw/exponential_mass.hpp"
#include "cw/frames.hpp"
#include "cw/inertial.hpp"
#include "cw/kepler.hpp"
#include "cw/linear_mass.hpp"
#include "cw/maneuver.hpp"
#include "cw/orbit.hpp"
#include "cw/orbit_determination.hpp"
#include "cw/rocket.hpp"
#include "cw/sici.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/targeting.hpp"
#include "cw/types.hpp"
#include "cw/uncertainty.hpp"
#include "cw/yamanaka_ankersen.hpp"
