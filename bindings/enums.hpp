#pragma once
// The enumerations of the C++ core as they cross the Python boundary (wrap_types.cpp binds them
// with py::enum_). Each enumeration has one spelling table here: the bound member name (CHIEF)
// and the string the Python API has always accepted ("chief"). parse_enum() is the one place that
// maps a Python argument (a bound enum member or its string) to the C++ value; every binding that
// takes an enumeration goes through it, so `on="chief"` and `on=cwpy.Thruster.CHIEF` are the same.

#include <array>
#include <cstddef>
#include <string>

#include "common.hpp"
#include "cw/burn.hpp"
#include "cw/collision_probability.hpp"
#include "cw/reference_integrator.hpp"
#include "cw/maneuver.hpp"
#include "cw/status.hpp"

namespace cwpy {

/// One member of a bound enumeration: its C++ value, Python member name and string spelling.
template <typename E>
struct Spelling {
  E value;
  const char* member;  ///< name of the py::enum_ member (UPPER_CASE)
  const char* label;   ///< the string accepted (and reported) by the Python API
};

inline constexpr std::array<Spelling<cw::Thruster>, 2> kThrusterNames{{
    {cw::Thruster::kChief, "CHIEF", "chief"},
    {cw::Thruster::kDeputy, "DEPUTY", "deputy"},
}};

inline constexpr std::array<Spelling<cw::DirectionMode>, 6> kDirectionModeNames{{
    {cw::DirectionMode::kFree, "FREE", "free"},
    {cw::DirectionMode::kRadial, "RADIAL", "radial"},
    {cw::DirectionMode::kAlongTrack, "ALONG_TRACK", "along-track"},
    {cw::DirectionMode::kNormal, "NORMAL", "normal"},
    {cw::DirectionMode::kBestAxis, "BEST_AXIS", "best-axis"},
    {cw::DirectionMode::kFixed, "FIXED", "fixed"},
}};

inline constexpr std::array<Spelling<cw::MissMetric>, 3> kMissMetricNames{{
    {cw::MissMetric::kAtTc, "AT_TC", "tc"},
    {cw::MissMetric::kEncounterPlane, "ENCOUNTER_PLANE", "encounter-plane"},
    {cw::MissMetric::kClosestApproach, "CLOSEST_APPROACH", "closest-approach"},
}};

inline constexpr std::array<Spelling<cw::PcMethod>, 2> kPcMethodNames{{
    {cw::PcMethod::kFoster, "FOSTER", "foster"},
    {cw::PcMethod::kChan, "CHAN", "chan"},
}};

inline constexpr std::array<Spelling<cw::reference::Method>, 2> kCvodeMethodNames{{
    {cw::reference::Method::kAdams, "ADAMS", "adams"},
    {cw::reference::Method::kBdf, "BDF", "bdf"},
}};

/// All four models of the CVODE reference (the bound enum). The integrators of circular and of
/// eccentric chief orbits each accept two of them, spelled by the tables below.
inline constexpr std::array<Spelling<cw::reference::Model>, 4> kModelNames{{
    {cw::reference::Model::kClohessyWiltshire, "CLOHESSY_WILTSHIRE", "cw"},
    {cw::reference::Model::kNonlinear, "NONLINEAR", "nonlinear"},
    {cw::reference::Model::kEccentricLinear, "ECCENTRIC_LINEAR", "linear"},
    {cw::reference::Model::kEccentricNonlinear, "ECCENTRIC_NONLINEAR", "nonlinear"},
}};
inline constexpr std::array<Spelling<cw::reference::Model>, 2> kCircularModelNames{
    {kModelNames[0], kModelNames[1]}};
inline constexpr std::array<Spelling<cw::reference::Model>, 2> kEccentricModelNames{
    {kModelNames[2], kModelNames[3]}};

inline constexpr std::array<Spelling<cw::Status>, 8> kStatusNames{{
    {cw::Status::kOk, "OK", "ok"},
    {cw::Status::kInvalidArgument, "INVALID_ARGUMENT", "invalid argument"},
    {cw::Status::kSingularInPlane, "SINGULAR_IN_PLANE", "singular in plane"},
    {cw::Status::kSingularOutOfPlane, "SINGULAR_OUT_OF_PLANE", "singular out of plane"},
    {cw::Status::kUnreachable, "UNREACHABLE", "unreachable"},
    {cw::Status::kIntegratorFailure, "INTEGRATOR_FAILURE", "integrator failure"},
    {cw::Status::kUnavailable, "UNAVAILABLE", "unavailable"},
    {cw::Status::kCancelled, "CANCELLED", "cancelled"},
}};

/// "'a' or 'b'", "'a', 'b' or 'c'": the accepted strings of `table`, for error messages.
template <typename E, std::size_t N>
std::string expected_labels(const std::array<Spelling<E>, N>& table) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? " or " : ", ";
    out += "'" + std::string(table[i].label) + "'";
  }
  return out;
}

/// The C++ value of a Python argument: a bound member of E listed in `table`, or the string
/// spelling of one. Anything else raises ValueError "<param>: unknown <what> <repr> (expected
/// ...)", or "<param>: <rule>" when a rule is given.
template <typename E, std::size_t N>
E parse_enum(py::handle value, const std::array<Spelling<E>, N>& table, const char* param,
             const char* what, const char* rule = nullptr) {
  if (PyUnicode_Check(value.ptr())) {
    const std::string s = value.cast<std::string>();
    for (const Spelling<E>& e : table) {
      if (s == e.label) return e.value;
    }
  } else if (py::isinstance<E>(value)) {
    const E v = value.cast<E>();
    for (const Spelling<E>& e : table) {
      if (v == e.value) return v;
    }
  }
  if (rule != nullptr) throw py::value_error(std::string(param) + ": " + rule);
  throw py::value_error(std::string(param) + ": unknown " + what + " " +
                        std::string(py::repr(value)) + " (expected " + expected_labels(table) +
                        ")");
}

/// The string spelling of a value of E.
template <typename E, std::size_t N>
const char* label_of(E value, const std::array<Spelling<E>, N>& table) {
  for (const Spelling<E>& e : table) {
    if (e.value == value) return e.label;
  }
  return "?";
}

inline cw::Thruster parse_thruster(py::handle on) {
  return parse_enum(on, kThrusterNames, "on", "thruster",
                    "who thrusts must be given explicitly: 'chief' or 'deputy'");
}

inline cw::reference::Method parse_cvode_method(py::handle method) {
  return parse_enum(method, kCvodeMethodNames, "method", "method");
}

inline cw::PcMethod parse_pc_method(py::handle method) {
  return parse_enum(method, kPcMethodNames, "method", "Pc method", "must be 'foster' or 'chan'");
}

inline cw::MissMetric parse_miss_metric(py::handle metric) {
  return parse_enum(metric, kMissMetricNames, "metric", "miss metric");
}

}  // namespace cwpy
