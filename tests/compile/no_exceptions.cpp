// Compiled with -fno-exceptions -fno-rtti: the whole header-only core must build like flight
// software does. Instantiates every entry point for float and double.
#include <cw/cw.hpp>

template <typename S>
S exercise() {
  const S n = cw::mean_motion<S>(S(7000)).value;
  const cw::Vec3<S> r0(S(1), S(2), S(3));
  cw::Vec6<S> x0;
  x0 << r0, cw::Vec3<S>::Zero();
  S acc = cw::stm<S>(S(10), cw::MeanMotion<S>(n)).sum() + cw::propagate<S>(x0, S(5), cw::MeanMotion<S>(n)).sum();
  acc += cw::collision_velocity<S>(r0, S(100), cw::MeanMotion<S>(n)).value.sum();
  acc += cw::rendezvous<S>(x0, cw::Vec6<S>::Zero(), S(100), cw::MeanMotion<S>(n)).value.depart.sum();
  acc += cw::along_track_velocity<S>(r0, S(0), cw::Vec3<S>::Zero(), S(100), cw::MeanMotion<S>(n)).value.sum();
  acc += cw::null_out_of_plane<S>(S(1), S(0), cw::MeanMotion<S>(n)).value.t;
  acc += cw::worst_case_miss<S>(r0, r0, S(10), cw::MeanMotion<S>(n)).sum();
  acc += cw::propagate_covariance<S>(cw::Mat6<S>::Identity(), S(1), cw::MeanMotion<S>(n)).sum();
  acc += cw::convert_state<S>(x0, cw::Frame::kRsw, cw::Frame::kLvlh).sum();
  acc += cw::sici<S>(S(2)).si + cw::sici_aux<S>(S(2)).f;
  acc += cw::linear_mass_propagate<S>(x0, S(100), cw::MeanMotion<S>(n), S(1000), S(1), r0).sum();
  acc += cw::constant_acceleration_particular<S>(S(100), cw::MeanMotion<S>(n), r0).sum();
  acc += cw::exponential_mass_propagate<S>(x0, S(100), cw::MeanMotion<S>(n), S(5), S(1e-3), r0).sum();
  acc += cw::delta_v<S>(S(0.5), S(780), S(700)).value + cw::time_to_depletion<S>(S(780), S(650), S(0.03)).value;
  cw::LinearMassArc<S> arc;
  arc.start = S(0);
  arc.duration = S(100);
  arc.m0 = S(780);
  arc.mdot = S(0.03);
  arc.ve = r0;
  arc.thruster = cw::Thruster::kChief;
  arc.dry_mass = S(650);
  cw::BurnPlan<S> plan;
  acc += S(plan.add(arc).ok());
  acc += cw::propagate_checked<S>(x0, S(50), cw::MeanMotion<S>(n), plan).value.sum();
  acc += cw::plan_extremum<S>(x0, S(0), S(100), cw::MeanMotion<S>(n), plan, cw::PlanExtremumKind::kMinRange, S(1)).value.value;
  // eccentric chief orbits (kepler.hpp, yamanaka_ankersen.hpp)
  acc += cw::eccentric_from_mean<S>(S(1), S(0.5)).value + cw::true_from_mean<S>(S(1), S(0.5)).value;
  acc += cw::mean_from_true<S>(S(1), S(0.5)).value + cw::true_anomaly_at<S>(S(9), cw::MeanMotion<S>(n), S(0.5), S(0)).value;
  acc += cw::ya_stm<S>(S(100), cw::MeanMotion<S>(n), S(0.3), S(1)).value.sum();
  acc += cw::propagate_eccentric<S>(x0, S(100), cw::MeanMotion<S>(n), S(0.3), S(1)).value.sum();
  // maneuver design (cw/maneuver.hpp)
  acc += cw::burn_response<S>(S(100), cw::MeanMotion<S>(n), S(0), S(50), S(780), S(0.03), cw::Thruster::kChief).m.sum();
  acc += cw::best_direction<S>(r0, cw::Mat3<S>::Identity(), cw::DirectionMode::kFree).value.miss;
  acc += cw::equal_components_direction<S>().sum();
  cw::Encounter<S> enc{x0, n, S(100)};
  const cw::ManeuverVehicle<S> veh{S(780), S(650), S(0.01), S(0.1), S(0.5), cw::Thruster::kChief};
  acc += cw::evaluate_burn<S>(enc, veh, S(0), S(10), S(0.05)).value.miss;
  acc += cw::design_min_propellant<S>(enc, veh, S(0.001)).value.propellant;
  acc += cw::max_min_direction<S>(enc, veh, S(0), S(10), S(0.05), S(20), S(100), 16).value.distance;
  cw::Mat3<S> c3 = cw::Mat3<S>::Identity() * S(0.01);
  acc += cw::collision_probability<S>(r0, cw::Vec3<S>(S(0), S(7), S(0)), c3, S(0.01)).value;
  acc += cw::collision_probability_2d<S>(cw::Vec2<S>(S(0.1), S(0)), cw::Mat2<S>::Identity(), S(0.01),
                                         cw::PcMethod::kChan).value;
  acc += cw::encounter_plane<S>(r0, cw::Vec3<S>(S(0), S(7), S(0)), c3).value.miss(0);
  acc += cw::collision_probability_cw<S>(x0, cw::Mat6<S>::Identity() * S(1e-4), S(10), cw::MeanMotion<S>(n), S(0.01)).value;
  acc += cw::pc_dilution<S>(r0, cw::Vec3<S>(S(0), S(7), S(0)), c3, S(0.01)).value.pc_max;
  return acc;
}

float exercise_float() { return exercise<float>(); }
double exercise_double() { return exercise<double>(); }
