// Collision conditions (Strategy II grid), extrema of the range on a coast arc, counts/histograms.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "burn_plan.hpp"
#include "common.hpp"
#include "cw/collision.hpp"
#include "cw/collision_batch.hpp"

namespace cwpy {

namespace {

Array empty(std::vector<py::ssize_t> shape) { return Array(shape); }

/// Output bytes of one case of collision_map: v0 (3), speed, r_max, t_r_max, y_max, status.
constexpr double kMapBytesPerCase = 7 * sizeof(double) + sizeof(std::uint8_t);

/// Grid (theta_deg, phi_deg, tc) -> dict of arrays of shape (n_theta, n_phi, n_tc) (v0: + (3,)).
/// The GIL is released during the scan.
py::dict collision_map(double r0, const Array& theta, const Array& phi, const Array& tc, double n,
                       unsigned threads) {
  require_shape(theta, "theta_deg", 1, -1);
  require_shape(phi, "phi_deg", 1, -1);
  require_shape(tc, "tc", 1, -1);
  const py::ssize_t nt = theta.shape(0), np_ = phi.shape(0), nc = tc.shape(0);
  check_output_size("theta_deg, phi_deg, tc: " + std::to_string(nt) + " x " + std::to_string(np_) +
                        " x " + std::to_string(nc) + " cases",
                    double(nt) * double(np_) * double(nc), kMapBytesPerCase);
  Array v0 = empty({nt, np_, nc, 3}), speed = empty({nt, np_, nc}), r_max = empty({nt, np_, nc}),
        t_r_max = empty({nt, np_, nc}), y_max = empty({nt, np_, nc});
  py::array_t<std::uint8_t> status(std::vector<py::ssize_t>{nt, np_, nc});
  cw::CollisionGrid<double> grid{theta.data(), std::size_t(nt), phi.data(), std::size_t(np_),
                                 tc.data(),    std::size_t(nc), r0,          n};
  cw::CollisionMapOutput<double> out{v0.mutable_data(),  speed.mutable_data(),
                                     r_max.mutable_data(), t_r_max.mutable_data(),
                                     y_max.mutable_data(), status.mutable_data()};
  raise_if(run_interruptible([&](cw::Cancellation* cancel) {
    return cw::collision_map(grid, out, threads, cancel);
  }));
  py::dict d;
  d["v0"] = v0;
  d["speed"] = speed;
  d["r_max"] = r_max;
  d["t_r_max"] = t_r_max;
  d["y_max"] = y_max;
  d["status"] = status;
  return d;
}

py::tuple collision_case(const Array& r0, double tc, double n) {
  const auto c = value_or_raise(cw::collision_case<double>(vec3(r0, "r0"), tc, cw::MeanMotion<double>(n)));
  return py::make_tuple(to_array(c.v0), c.speed, c.r_max, c.t_r_max, c.y_max, c.t_y_max);
}

py::tuple range_extremum(const Array& x0, double n, double t0, double t1, bool want_max) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  const auto r = value_or_raise(want_max ? cw::max_range<double>(x, t0, t1, cw::MeanMotion<double>(n))
                                         : cw::closest_approach<double>(x, t0, t1, cw::MeanMotion<double>(n)));
  return py::make_tuple(r.t, r.value);
}

py::tuple max_radial(const Array& x0, double n, double t0, double t1) {
  const auto r = value_or_raise(cw::max_radial<double>(vec6(x0, "x0"), t0, t1, cw::MeanMotion<double>(n)));
  return py::make_tuple(r.t, r.value);
}

/// (t, value) of the extremum `kind` over [t0, t1] with the burn plan (cw::plan_extremum).
py::tuple plan_extremum(cw::PlanExtremumKind kind, const Array& x0, double n, double t0, double t1,
                        py::handle burns, double max_step) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  const cw::BurnPlan<double> plan = plan_from(burns);
  const auto r = run_interruptible([&](cw::Cancellation* cancel) {
    return cw::plan_extremum(x, t0, t1, cw::MeanMotion(n), plan, kind, max_step, cancel);
  });
  const auto& e = value_or_raise(r);
  return py::make_tuple(e.t, e.value);
}

using SsModel = cw::SchweighartSedwick<double>;

py::tuple ss_range_extremum(const Array& x0, const SsModel& model, double t0, double t1, bool want_max) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  const auto r = value_or_raise(want_max ? cw::max_range<double>(x, t0, t1, model)
                                         : cw::closest_approach<double>(x, t0, t1, model));
  return py::make_tuple(r.t, r.value);
}

py::tuple ss_max_radial(const Array& x0, const SsModel& model, double t0, double t1) {
  const auto r = value_or_raise(cw::max_radial<double>(vec6(x0, "x0"), t0, t1, model));
  return py::make_tuple(r.t, r.value);
}

py::tuple ss_plan_extremum(cw::PlanExtremumKind kind, const Array& x0, const SsModel& model, double t0,
                           double t1, py::handle burns, double max_step) {
  const cw::Vec6<double> x = vec6(x0, "x0");
  const cw::BurnPlan<double> plan = plan_from(burns);
  const auto r = run_interruptible([&](cw::Cancellation* cancel) {
    return cw::plan_extremum(x, t0, t1, model, plan, kind, max_step, cancel);
  });
  const auto& e = value_or_raise(r);
  return py::make_tuple(e.t, e.value);
}

py::tuple ss_collision_case(const Array& r0, double tc, const SsModel& model) {
  const auto c = value_or_raise(cw::collision_case<double>(vec3(r0, "r0"), tc, model));
  return py::make_tuple(to_array(c.v0), c.speed, c.r_max, c.t_r_max, c.y_max, c.t_y_max);
}

/// collision_map under the Schweighart-Sedwick model: every case by cw::collision_case(r0, tc,
/// model) (the certified SS scan per case; the CW grid engine's shared one-frequency phase table
/// does not apply), threaded with the GIL released, a failed case's status code and NaNs as there.
py::dict ss_collision_map(double r0, const Array& theta, const Array& phi, const Array& tc,
                          const SsModel& model, unsigned threads) {
  require_shape(theta, "theta_deg", 1, -1);
  require_shape(phi, "phi_deg", 1, -1);
  require_shape(tc, "tc", 1, -1);
  raise_if(cw::check_model(model));
  if (!(std::isfinite(r0) && r0 >= 0.0)) throw py::value_error("r0: sphere radius must be finite and >= 0 (km)");
  const py::ssize_t nt = theta.shape(0), np_ = phi.shape(0), nc = tc.shape(0);
  check_output_size("theta_deg, phi_deg, tc: " + std::to_string(nt) + " x " + std::to_string(np_) +
                        " x " + std::to_string(nc) + " cases",
                    double(nt) * double(np_) * double(nc), kMapBytesPerCase);
  Array v0 = empty({nt, np_, nc, 3}), speed = empty({nt, np_, nc}), r_max = empty({nt, np_, nc}),
        t_r_max = empty({nt, np_, nc}), y_max = empty({nt, np_, nc});
  py::array_t<std::uint8_t> status(std::vector<py::ssize_t>{nt, np_, nc});
  const double *th = theta.data(), *ph = phi.data(), *tcp = tc.data();
  double *vp = v0.mutable_data(), *sp = speed.mutable_data(), *rp = r_max.mutable_data(),
         *tp = t_r_max.mutable_data(), *yp = y_max.mutable_data();
  std::uint8_t* stp = status.mutable_data();
  (void)threads;  // batch_for picks the thread count (cases are independent)
  const double nan = std::numeric_limits<double>::quiet_NaN();
  batch_for(nt * np_ * nc, [=, &model](py::ssize_t b, py::ssize_t e) {
    for (py::ssize_t i = b; i < e; ++i) {
      const py::ssize_t k = i % nc, j = (i / nc) % np_, l = i / (nc * np_);
      const auto c = cw::collision_case<double>(cw::sphere_point_rsw(r0, th[l], ph[j]), tcp[k], model);
      stp[i] = static_cast<std::uint8_t>(c.ok() ? cw::Status::kOk : c.status);
      const cw::CollisionCase<double> v = c.ok() ? c.value : cw::CollisionCase<double>{
          cw::Vec3<double>::Constant(nan), nan, nan, nan, nan, nan};
      for (int m = 0; m < 3; ++m) vp[3 * i + m] = v.v0(m);
      sp[i] = v.speed;
      rp[i] = v.r_max;
      tp[i] = v.t_r_max;
      yp[i] = v.y_max;
    }
    return 0;
  });
  py::dict d;
  d["v0"] = v0;
  d["speed"] = speed;
  d["r_max"] = r_max;
  d["t_r_max"] = t_r_max;
  d["y_max"] = y_max;
  d["status"] = status;
  return d;
}

/// Cases per stop check of the scans over a map's cases (~0.1 ms).
constexpr std::size_t kScanGrain = 65536;

/// (count r_max <= limit, count also V0 >= threshold) over flattened arrays.
py::tuple collision_counts(const Array& r_max, const Array& speed,
                           const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& status,
                           double limit, double threshold) {
  const auto count = std::size_t(r_max.size());
  if (std::size_t(speed.size()) != count || std::size_t(status.size()) != count) {
    throw py::value_error("speed, status: must have as many entries as r_max");
  }
  cw::CollisionCounts counts;
  raise_if(run_interruptible([&](cw::Cancellation* cancel) {
    return cw::collision_counts(r_max.data(), speed.data(), status.data(), count, limit, threshold,
                                counts, cancel);
  }));
  return py::make_tuple(counts.within, counts.fast);
}

py::array_t<std::int64_t> speed_histogram(
    const Array& speed, const Array& r_max,
    const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& status, double limit,
    const Array& edges) {
  require_shape(edges, "edges", 1, -1);
  const auto count = std::size_t(r_max.size());
  if (std::size_t(speed.size()) != count || std::size_t(status.size()) != count) {
    throw py::value_error("speed, status: must have as many entries as r_max");
  }
  const auto ne = std::size_t(edges.shape(0));
  std::vector<std::size_t> bins(ne > 1 ? ne - 1 : 0);
  raise_if(cw::speed_histogram(speed.data(), r_max.data(), status.data(), 0, limit, edges.data(), ne,
                               bins.data()));  // checks the edges and zeroes the bins
  std::vector<std::size_t> block(bins.size());
  const double* vp = speed.data();
  const double* rp = r_max.data();
  const std::uint8_t* sp = status.data();
  const double* ep = edges.data();
  // In blocks on the calling thread (each block's counts added to the bins), Ctrl-C between them.
  serial_for(py::ssize_t(count), [&](py::ssize_t b, py::ssize_t e) {
    cw::speed_histogram(vp + b, rp + b, sp + b, std::size_t(e - b), limit, ep, ne, block.data());
    for (std::size_t j = 0; j < bins.size(); ++j) bins[j] += block[j];
    return 0;
  }, kScanGrain);
  py::array_t<std::int64_t> out(std::vector<py::ssize_t>{py::ssize_t(bins.size())});
  for (std::size_t j = 0; j < bins.size(); ++j) out.mutable_data()[j] = std::int64_t(bins[j]);
  return out;
}

}  // namespace

void wrap_collision(py::module_& m) {
  m.def("collision_map", &collision_map, py::arg("r0"), py::arg("theta_deg"), py::arg("phi_deg"),
        py::arg("tc"), py::arg("n"), py::arg("threads"));
  m.def("collision_case", &collision_case, py::arg("r0"), py::arg("tc"), py::arg("n"));
  m.def("collision_case", &ss_collision_case, py::arg("r0"), py::arg("tc"), py::arg("model"));
  m.def("collision_map", &ss_collision_map, py::arg("r0"), py::arg("theta_deg"), py::arg("phi_deg"),
        py::arg("tc"), py::arg("model"), py::arg("threads"));
  m.def("range_extremum", &range_extremum, py::arg("x0"), py::arg("n"), py::arg("t0"),
        py::arg("t1"), py::arg("want_max"));
  m.def("max_radial", &max_radial, py::arg("x0"), py::arg("n"), py::arg("t0"), py::arg("t1"));
  py::enum_<cw::PlanExtremumKind>(m, "PlanExtremumKind", "Which extremum over a burn plan.")
      .value("min_range", cw::PlanExtremumKind::kMinRange, "closest approach, min |r|")
      .value("max_range", cw::PlanExtremumKind::kMaxRange, "max |r|")
      .value("max_radial", cw::PlanExtremumKind::kMaxRadial, "max of the radial coordinate x");
  m.def("plan_extremum", &plan_extremum, py::arg("kind"), py::arg("x0"), py::arg("n"),
        py::arg("t0"), py::arg("t1"), py::arg("burns"), py::arg("max_step"));
  m.def("plan_extremum", &ss_plan_extremum, py::arg("kind"), py::arg("x0"), py::arg("model"),
        py::arg("t0"), py::arg("t1"), py::arg("burns"), py::arg("max_step"));
  m.def("range_extremum", &ss_range_extremum, py::arg("x0"), py::arg("model"), py::arg("t0"),
        py::arg("t1"), py::arg("want_max"));
  m.def("max_radial", &ss_max_radial, py::arg("x0"), py::arg("model"), py::arg("t0"), py::arg("t1"));
  m.def("collision_counts", &collision_counts, py::arg("r_max"), py::arg("speed"),
        py::arg("status"), py::arg("limit"), py::arg("threshold"));
  m.def("speed_histogram", &speed_histogram, py::arg("speed"), py::arg("r_max"), py::arg("status"),
        py::arg("limit"), py::arg("edges"));
  m.def("sphere_point_rsw", [](double r0, double theta_deg, double phi_deg) {
    return to_array(cw::sphere_point_rsw(r0, theta_deg, phi_deg));
  }, py::arg("r0"), py::arg("theta_deg"), py::arg("phi_deg"));
}

}  // namespace cwpy
