#pragma once
/// @file reference_burn_plan.hpp
/// (formerly cw/cvode_burns.hpp).
/// CVODE reference for burn plans (cw/burn.hpp): a cw::reference::Forcing built from a
/// BurnPlan<double>, and a driver that integrates any plan with the CW or the nonlinear model.
///
/// Frame RSW, state [x y z vx vy vz] (deputy minus chief, km, km/s), plan time axis of cw/burn.hpp.
/// Compiled (target cw::reference, needs SUNDIALS).
///
/// Independence from the closed form: the forcing integrates the mass. The integrator's single mass
/// state m (the 7th component) is the plan's running mass: it starts at the analytic value of
/// `BurnForcing::integrated_mass(t0)` and decreases by each arc's flow (m' = -mdot for a linear
/// arc, m' = -gamma (M - chi m0) for an exponential arc, with M the integrated vehicle mass). In
/// arc i the thrusting vehicle's mass is M = m - offset_i, with offset_i chosen so that M equals
/// the arc's m0 at its start; the thrust acceleration on the relative state is then
/// sgn ve mdot / M (linear) or sgn ve gamma (M - chi m0) / M (exponential) with this *integrated*
/// M, not the closed form's m0 - mdot s. Burnout: a linear arc thrusts until its effective end,
/// the earlier of the cut-off and the analytic burnout time start + (m0 - dry_mass) / mdot, which is
/// a breakpoint, so CVODE stops and restarts exactly there; the integrated mass is then checked to
/// equal the dry mass there (tests/reference/test_burn_plan_cvode.cpp), which verifies the burnout
/// time independently. (Switching the thrust off when the integrated M reaches the dry mass was
/// tried and rejected: when the burnout coincides with a breakpoint the switch flips inside CVODE's
/// last step.) The first arc's offset is 0: for a single vehicle, m is that vehicle's mass.
///
/// Objects (Model::kNonlinear): a linear/exponential arc's thrusting vehicle accelerates by
/// -ve mdot / M (it moves opposite its exhaust); a constant-acceleration arc's vehicle by `accel`.

#include <cstddef>
#include <vector>

#include "cw/burn.hpp"
#include "cw/reference_integrator.hpp"

namespace cw::reference {

/// Forcing of a validated BurnPlan<double> (the constructor copies the plan; it does not check it).
class BurnForcing final : public Forcing {
 public:
  explicit BurnForcing(const BurnPlan<double>& plan) noexcept;

  void evaluate(double t, double mass, double accel[3], double* mass_flow) const noexcept override;
  void evaluate_objects(double t, double mass, double chief[3], double deputy[3],
                        double* mass_flow) const noexcept override;
  /// Arc starts, cut-offs and burnouts.
  [[nodiscard]] std::vector<double> breakpoints() const override;

  /// Analytic value of the integrated mass state at plan time t (kg), from the arcs' closed-form
  /// mass laws: the initial mass to pass to integrate_reference when starting at t.
  [[nodiscard]] double integrated_mass(double t) const noexcept;

 private:
  /// Own thrust acceleration of the thrusting vehicle and the flow, inside arc i.
  void arc_terms(std::size_t i, double t, double mass, double own[3], double* flow) const noexcept;
  /// Index of the arc whose open interval (start, effective end) contains t, or size().
  [[nodiscard]] std::size_t arc_at(double t) const noexcept;

  BurnPlan<double> plan_;
  double offset_[BurnPlan<double>::kCapacity] = {};  // M = m - offset_i in arc i
  double mass_start_ = 0.0;                          // integrated mass at plan time -inf
  double before_[BurnPlan<double>::kCapacity] = {};  // integrated mass at arc i's start
};

/// Integrates x0 (at plan time t0) under `plan` to each of `count` times (same rules as
/// integrate_reference: sorted in the direction of integration), with options.model kClohessyWiltshire
/// or kNonlinear. Writes count x 6 states (row-major). Validates the plan (its message on failure).
[[nodiscard]] Result<Stats> integrate_burns(const Vec6<double>& x0, double t0, const double* times,
                                            std::size_t count, double n,
                                            const BurnPlan<double>& plan, const Options& options,
                                            double* states_out, double* masses_out = nullptr) noexcept;

}  // namespace cw::reference
