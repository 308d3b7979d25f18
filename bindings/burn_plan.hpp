#pragma once
// A burn plan from its Python argument (wrap_burns.cpp); used by every binding that takes burns.

#include "common.hpp"
#include "cw/burn.hpp"

namespace cwpy {

/// The validated plan of `burns`: None (empty plan), a bound cw::BurnPlan, one arc, or an iterable
/// of arcs, in any order (sorted here by start, stably). An arc is a bound LinearMassArc,
/// ExponentialMassArc or ConstantAccelerationArc, or a cwpy burn object holding one as `_arc`.
/// TypeError for anything else; ValueError with the core's message for an invalid plan.
cw::BurnPlan<double> plan_from(py::handle burns);

}  // namespace cwpy
