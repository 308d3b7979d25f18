#include <string>

#include "common.hpp"
#include "cw/frames.hpp"

namespace cwpy {

namespace {

cw::Frame parse_frame(const std::string& name, const char* param) {
  if (name == "rsw") return cw::Frame::kRsw;
  if (name == "cw1960") return cw::Frame::kCw1960;
  if (name == "lvlh") return cw::Frame::kLvlh;
  throw py::value_error(std::string(param) + ": unknown frame '" + name +
                        "' (expected 'rsw', 'cw1960' or 'lvlh')");
}

}  // namespace

void wrap_frames(py::module_& m) {
  m.def(
      "frame_rotation",
      [](const std::string& frm, const std::string& to) {
        const cw::Mat3<double> c = cw::rotation<double>(parse_frame(frm, "frm"), parse_frame(to, "to"));
        Array out({3, 3});
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) out.mutable_data()[3 * i + j] = c(i, j);
        return out;
      },
      py::arg("frm"), py::arg("to"));
}

}  // namespace cwpy
