#pragma once
/// @file cvode_burns.hpp
/// Deprecated, removed in 0.3: the CVODE reference for burn plans is cw/reference_burn_plan.hpp
/// (frame RSW, state [x, y, z, vx, vy, vz], km, s, kg there).
#include "cw/reference_burn_plan.hpp"
