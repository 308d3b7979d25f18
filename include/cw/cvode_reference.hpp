#pragma once
/// @file cvode_reference.hpp
/// Deprecated, removed in 0.3: the CVODE reference integrator is cw/reference_integrator.hpp
/// (frame RSW, state [x, y, z, vx, vy, vz], km, s, kg there).
#include "cw/reference_integrator.hpp"
