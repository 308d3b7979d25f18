// The enumerations of the core as py::enum_ classes (spellings in enums.hpp), and the facts the
// Python layer reads from C++ instead of copying: the thread cap of the batch engine and
// the dissertation's equal-components direction.
#include "common.hpp"
#include "cw/maneuver.hpp"
#include "cw/parallel.hpp"
#include "enums.hpp"

namespace cwpy {

namespace {

/// Binds E with one member per spelling, a `label` property (the string the Python API accepts)
/// (each enum that an argument takes also gets a `parse` static method: string or member -> member).
template <typename E, std::size_t N>
py::enum_<E> bind_enum(py::module_& m, const char* name, const char* doc,
                       const std::array<Spelling<E>, N>& table) {
  py::enum_<E> e(m, name, doc);
  for (const Spelling<E>& s : table) e.value(s.member, s.value);
  e.def_property_readonly(
      "label", [&table](E v) { return label_of(v, table); },
      "The string spelling accepted by the cwpy functions.");
  return e;
}

}  // namespace

void wrap_types(py::module_& m) {
  bind_enum(m, "Thruster", "Which object fires its engine (cw::Thruster).", kThrusterNames)
      .def_static("parse", &parse_thruster, py::arg("on"),
                  "The member for 'chief' / 'deputy' (or a member); ValueError 'on: ...' else.");
  bind_enum(m, "DirectionMode", "How the thrust direction is chosen (cw::DirectionMode).",
            kDirectionModeNames)
      .def_static("parse", [](py::handle v) {
        return parse_enum(v, kDirectionModeNames, "direction", "direction mode");
      }, py::arg("direction"));
  bind_enum(m, "MissMetric", "What the miss requirement constrains (cw::MissMetric).",
            kMissMetricNames)
      .def_static("parse", &parse_miss_metric, py::arg("metric"));
  bind_enum(m, "PcMethod", "Evaluation of the 2D encounter-plane integral (cw::PcMethod).",
            kPcMethodNames)
      .def_static("parse", &parse_pc_method, py::arg("method"));
  bind_enum(m, "CvodeMethod", "CVODE linear multistep family (cw::reference::Method).",
            kCvodeMethodNames)
      .def_static("parse", &parse_cvode_method, py::arg("method"));
  bind_enum(m, "Model", "Dynamics of the CVODE reference (cw::reference::Model).", kModelNames);
  bind_enum(m, "Status", "Why a core operation failed (cw::Status); OK when it did not.",
            kStatusNames);

  m.attr("MAX_THREADS") = cw::kMaxThreads;
  m.def("equal_components_direction", [] { return to_array(cw::equal_components_direction<double>()); },
        "The dissertation's thrust direction (equal CW1960 components, sec. 6.3) in RSW, unit.");
}

}  // namespace cwpy
