#pragma once
// Shared by wrap_cam.cpp and wrap_cam_trade.cpp: the CAM inputs from the Python arguments and a
// plan as the dict python/cwpy/cam.py turns into a CamDesign.
#include "common.hpp"
#include "cw/cam.hpp"

namespace cwpy {

struct CamInputs {
  cw::CamEncounter<double> enc;
  cw::ManeuverVehicle<double> veh;
  cw::CamOptions<double> opt;
};

/// Validates the arrays' shapes and parses method and direction (TypeError / ValueError).
CamInputs cam_inputs(const Array& r, const Array& v, const Array& v_rot, const Array& cov,
                     double hbr, double n, double m0, double dry_mass, double mdot_min,
                     double mdot_max, double ve, double pc_max, double lead_min, double lead_max,
                     double margin, py::handle method, py::handle direction, const Array& fixed,
                     double e, double nu);

/// The plan's fields by name (arrays for vectors and matrices, enums bound).
py::dict plan_dict(const cw::CamPlan<double>& p);

}  // namespace cwpy
