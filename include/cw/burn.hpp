#pragma once
/// @file burn.hpp
/// Burn plans: any number (up to a fixed capacity) of thrust arcs in sequence, with coasts between
/// them, propagated in closed form.
///
/// Frame: RSW (x radial outward, y along-track, z orbit normal); state [x, y, z, vx, vy, vz] of the
/// deputy relative to the chief (deputy minus chief). Units: km, s, kg, km/s.
///
/// Time origin: every arc's `start` is an absolute time on the plan's axis, whose origin t = 0 is
/// the epoch of the initial state x0 of `propagate(x0, n, t, plan)`; starts are >= 0.
///
/// Who thrusts is explicit (`Thruster`): the thrust acceleration of the thrusting vehicle itself is
/// -ve mdot / m (it moves opposite its exhaust), so a thrusting chief pushes the relative state along
/// +ve, a thrusting deputy along -ve: the relative acceleration is sgn ve mdot / m, sgn = +1 (chief)
/// or -1 (deputy) (dissertation eq. (38), f = -ve d/dt ln M, written for the relative state). The
/// exhaust-velocity vector ve (km/s) is fixed in RSW for the arc.
///
/// Arc types:
///  - LinearMassArc: m(s) = m0 - mdot s, s = t - start (cw/linear_mass.hpp). Burnout: with a dry mass
///    > 0 the arc ends at the earlier of start + duration and the depletion time
///    start + (m0 - dry_mass) / mdot; burnout is an ordinary end of the arc (the vehicle then
///    coasts), not an error. duration = +inf means "burn to depletion" (needs a dry mass).
///    dry_mass = 0 means no dry-mass limit (the dissertation's convention, where the mass may go
///    below the vehicle's dry mass): then only the log-existence condition (108),
///    m0 - mdot duration > 0, is required.
///  - ExponentialMassArc: m(s) = m0 (chi + e^(-gamma s)) (dissertation eq. (39), Jesus et al. 2012),
///    relative acceleration sgn ve gamma / (chi e^(gamma s) + 1) (cw/exponential_mass.hpp). The
///    mass tends to chi m0 and never reaches it: no burnout. m0 (the dissertation's m0: the
///    propellant mass at the arc start; total mass m0 (chi + 1), dry mass chi m0) only matters for
///    mass queries and mass bookkeeping; 0 = unspecified.
///  - ConstantAccelerationArc: `accel` (km/s^2, fixed in RSW) is the thrusting vehicle's own
///    thrust acceleration, so the relative state receives -sgn accel: -accel when the chief thrusts,
///    +accel when the deputy does (cw/constant_acceleration.hpp). This is the mdot -> 0 limit of a
///    linear-mass arc with accel = -ve mdot / m0 (a vehicle moves opposite its exhaust). No mass
///    model.
///
/// Mass bookkeeping: each mass-flow arc states the thrusting vehicle's total mass at its own start
/// (m0); arcs do not inherit masses. `validate()` checks that a vehicle's mass never increases from
/// the end of one of its arcs to the start of its next one (jettisoning mass between arcs is
/// allowed), with a relative slack of 64 eps for masses computed by the caller.
///
/// Ordering: arcs are stored in order of start time and must not overlap, using their effective
/// ends (burnout included); an arc may start exactly where the previous one ends. Two arcs never
/// thrust at the same time, whichever vehicle they belong to.
///
/// Model: arc_propagate, propagate and propagate_checked take the relative-dynamics model
/// (cw/relative_model.hpp): MeanMotion(n) for CW, a SchweighartSedwick for J2 (the arcs' SS closed
/// forms of cw/schweighart_sedwick_burns.hpp).
///
/// Everything is templated on Scalar (float, double), noexcept and heap-free: BurnPlan holds its
/// arcs in a std::array of fixed capacity kMaxArcs (default 16).

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include "cw/constant_acceleration.hpp"
#include "cw/exponential_mass.hpp"
#include "cw/linear_mass.hpp"
#include "cw/orbit.hpp"
#include "cw/relative_model.hpp"
#include "cw/status.hpp"
#include "cw/stm.hpp"
#include "cw/types.hpp"

namespace cw {

/// Which object fires its engine.
enum class Thruster {
  kChief = 0,   ///< the reference vehicle: the relative state is pushed along +ve
  kDeputy = 1,  ///< the other object: the relative state is pushed along -ve
};

namespace detail {
/// Default of the arcs' `thruster` member: not a valid Thruster, so that validate() rejects an arc
/// whose thruster was never set (who thrusts must be explicit).
inline constexpr Thruster kThrusterUnset = static_cast<Thruster>(-1);

template <typename Scalar>
constexpr Scalar kNaN = std::numeric_limits<Scalar>::quiet_NaN();
}  // namespace detail

/// +1 for the chief, -1 for the deputy: the factor of the relative-state acceleration.
template <typename Scalar>
constexpr Scalar thrust_sign(Thruster who) noexcept {
  return who == Thruster::kDeputy ? Scalar(-1) : Scalar(1);
}

/// A thrust arc with linearly decreasing mass m(s) = m0 - mdot s. Required members default to NaN
/// (and the thruster to an invalid value) so that an arc left incomplete fails validation.
template <typename Scalar>
struct LinearMassArc {
  Scalar start = Scalar(0);                                   ///< arc start (s, >= 0, plan time)
  Scalar duration = std::numeric_limits<Scalar>::infinity();  ///< cut-off (s, >= 0); +inf = to burnout
  Scalar m0 = detail::kNaN<Scalar>;                           ///< total mass at the start (kg, > dry_mass)
  Scalar mdot = detail::kNaN<Scalar>;                         ///< propellant flow (kg/s, > 0)
  Vec3<Scalar> ve = Vec3<Scalar>::Constant(detail::kNaN<Scalar>);  ///< exhaust velocity (km/s, RSW, != 0)
  Thruster thruster = detail::kThrusterUnset;                 ///< who thrusts (required)
  Scalar dry_mass = Scalar(0);  ///< burnout mass (kg, >= 0); 0 = no limit (dissertation)
};

/// A thrust arc with exponentially decaying mass m(s) = m0 (chi + e^(-gamma s)).
template <typename Scalar>
struct ExponentialMassArc {
  Scalar start = Scalar(0);              ///< arc start (s, >= 0)
  Scalar duration = detail::kNaN<Scalar>;  ///< length (s, finite, >= 0)
  Scalar chi = detail::kNaN<Scalar>;     ///< dry / propellant mass ratio M_V / m0 (> 0)
  Scalar gamma = detail::kNaN<Scalar>;   ///< mass decay rate (1/s, > 0)
  Vec3<Scalar> ve = Vec3<Scalar>::Constant(detail::kNaN<Scalar>);  ///< exhaust velocity (km/s, != 0)
  Thruster thruster = detail::kThrusterUnset;
  Scalar m0 = Scalar(0);  ///< propellant mass at the start (kg, >= 0); 0 = unspecified
};

/// A thrust arc of constant acceleration fixed in RSW (no mass model).
template <typename Scalar>
struct ConstantAccelerationArc {
  Scalar start = Scalar(0);                ///< arc start (s, >= 0)
  Scalar duration = detail::kNaN<Scalar>;  ///< length (s, finite, >= 0)
  Vec3<Scalar> accel = Vec3<Scalar>::Constant(detail::kNaN<Scalar>);  ///< thruster's own (km/s^2, RSW)
  Thruster thruster = detail::kThrusterUnset;
};

enum class ArcKind { kLinearMass = 0, kExponentialMass = 1, kConstantAcceleration = 2 };

/// One arc of a plan: a tagged holder of the three arc types (only the member named by `kind`
/// is meaningful).
template <typename Scalar>
struct BurnArc {
  ArcKind kind = ArcKind::kConstantAcceleration;
  LinearMassArc<Scalar> linear{};
  ExponentialMassArc<Scalar> exponential{};
  ConstantAccelerationArc<Scalar> constant{};

  [[nodiscard]] Scalar start() const noexcept {
    switch (kind) {
      case ArcKind::kLinearMass: return linear.start;
      case ArcKind::kExponentialMass: return exponential.start;
      case ArcKind::kConstantAcceleration: break;
    }
    return constant.start;
  }
  [[nodiscard]] Thruster thruster() const noexcept {
    switch (kind) {
      case ArcKind::kLinearMass: return linear.thruster;
      case ArcKind::kExponentialMass: return exponential.thruster;
      case ArcKind::kConstantAcceleration: break;
    }
    return constant.thruster;
  }
  /// Length actually flown (s): the cut-off, or the burnout if earlier (linear arcs with a dry mass).
  [[nodiscard]] Scalar effective_duration() const noexcept {
    switch (kind) {
      case ArcKind::kLinearMass: {
        if (linear.dry_mass > Scalar(0)) {
          const Scalar depletion = (linear.m0 - linear.dry_mass) / linear.mdot;
          return depletion < linear.duration ? depletion : linear.duration;
        }
        return linear.duration;
      }
      case ArcKind::kExponentialMass: return exponential.duration;
      case ArcKind::kConstantAcceleration: break;
    }
    return constant.duration;
  }
  /// True when a linear arc ends by burnout (depletion to its dry mass) before its cut-off.
  [[nodiscard]] bool burns_out() const noexcept {
    return kind == ArcKind::kLinearMass && linear.dry_mass > Scalar(0) &&
           (linear.m0 - linear.dry_mass) / linear.mdot <= linear.duration;
  }
  /// Effective end time (s, plan axis).
  [[nodiscard]] Scalar end() const noexcept { return start() + effective_duration(); }
  /// True for arcs with a mass model whose absolute mass is known (linear; exponential with m0 > 0).
  [[nodiscard]] bool has_mass() const noexcept {
    return kind == ArcKind::kLinearMass ||
           (kind == ArcKind::kExponentialMass && exponential.m0 > Scalar(0));
  }
  /// Thrusting vehicle's total mass (kg) at plan time t: its start mass before the arc, the arc's
  /// mass law inside, the end (burnout) mass after. NaN for arcs without has_mass().
  [[nodiscard]] Scalar mass_at(Scalar t) const noexcept {
    using std::exp;
    using std::fma;
    Scalar s = t - start();
    if (s < Scalar(0)) s = Scalar(0);
    const Scalar d = effective_duration();
    if (s > d) s = d;
    if (kind == ArcKind::kLinearMass) {
      if (burns_out() && s == d) return linear.dry_mass;
      return fma(-linear.mdot, s, linear.m0);
    }
    if (has_mass()) return exponential.m0 * (exponential.chi + exp(-exponential.gamma * s));
    return detail::kNaN<Scalar>;
  }
  /// Propellant expelled over the whole arc (kg); 0 for constant-acceleration arcs. For exponential
  /// arcs without m0, per unit m0.
  [[nodiscard]] Scalar propellant() const noexcept {
    using std::expm1;
    switch (kind) {
      case ArcKind::kLinearMass:
        return burns_out() ? linear.m0 - linear.dry_mass : linear.mdot * linear.duration;
      case ArcKind::kExponentialMass: {
        const Scalar m = exponential.m0 > Scalar(0) ? exponential.m0 : Scalar(1);
        return -m * expm1(-exponential.gamma * exponential.duration);
      }
      case ArcKind::kConstantAcceleration: break;
    }
    return Scalar(0);
  }
};

namespace detail {

template <typename Scalar>
bool finite_nonneg(Scalar v) noexcept {
  using std::isfinite;
  return isfinite(v) && v >= Scalar(0);
}

inline bool valid_thruster(Thruster t) noexcept {
  return t == Thruster::kChief || t == Thruster::kDeputy;
}

template <typename Scalar>
bool nonzero_finite(const Vec3<Scalar>& v) noexcept {
  return v.allFinite() && v.cwiseAbs().maxCoeff() > Scalar(0);
}

}  // namespace detail

/// Checks one arc on its own (no ordering). Messages name the member.
template <typename Scalar>
Error validate_arc(const BurnArc<Scalar>& arc) noexcept {
  using std::isfinite;
  using std::isnan;
  constexpr Status kBad = Status::kInvalidArgument;
  switch (arc.kind) {
    case ArcKind::kLinearMass: {
      const LinearMassArc<Scalar>& a = arc.linear;
      if (!detail::finite_nonneg(a.start)) return {kBad, "start: arc start must be finite and >= 0 (s)"};
      if (isnan(a.duration) || a.duration < Scalar(0)) {
        return {kBad, "duration: must be >= 0 (s); +inf (None) burns to the dry mass"};
      }
      if (!(isfinite(a.m0) && a.m0 > Scalar(0))) {
        return {kBad, "m0: initial mass must be finite and > 0 (kg)"};
      }
      if (!(isfinite(a.mdot) && a.mdot > Scalar(0))) {
        return {kBad, "mdot: mass flow must be finite and > 0 (kg/s)"};
      }
      if (!detail::finite_nonneg(a.dry_mass)) {
        return {kBad, "dry_mass: must be finite and >= 0 (kg); 0 = no dry-mass limit"};
      }
      if (!(a.m0 > a.dry_mass)) return {kBad, "m0: initial mass must exceed the dry mass (kg)"};
      if (!detail::nonzero_finite(a.ve)) {
        return {kBad, "ve: exhaust velocity must be finite and non-zero (km/s)"};
      }
      if (!detail::valid_thruster(a.thruster)) {
        return {kBad, "on: who thrusts must be given explicitly (chief or deputy)"};
      }
      if (a.dry_mass == Scalar(0)) {
        if (!isfinite(a.duration)) {
          return {kBad, "duration: a burn to depletion (no cut-off) needs a dry mass > 0 (kg)"};
        }
        if (!(a.m0 - a.mdot * a.duration > Scalar(0))) {
          return {kBad,
                  "duration: the mass m0 - mdot duration must stay > 0 (dissertation eq. (108)); "
                  "give a dry mass or a shorter duration"};
        }
      }
      if (!isfinite(a.start + arc.effective_duration())) {
        return {kBad, "duration: the arc's end time must be finite (s)"};
      }
      return {};
    }
    case ArcKind::kExponentialMass: {
      const ExponentialMassArc<Scalar>& a = arc.exponential;
      if (!detail::finite_nonneg(a.start)) return {kBad, "start: arc start must be finite and >= 0 (s)"};
      if (!detail::finite_nonneg(a.duration)) {
        return {kBad, "duration: must be finite and >= 0 (s) (an exponential-mass burn never burns out)"};
      }
      if (!(isfinite(a.chi) && a.chi > Scalar(0))) {
        return {kBad, "chi: dry-to-propellant mass ratio must be finite and > 0"};
      }
      if (!(isfinite(a.gamma) && a.gamma > Scalar(0))) {
        return {kBad, "gamma: mass decay rate must be finite and > 0 (1/s)"};
      }
      if (!detail::finite_nonneg(a.m0)) {
        return {kBad, "m0: propellant mass must be finite and >= 0 (kg); 0 = unspecified"};
      }
      if (!detail::nonzero_finite(a.ve)) {
        return {kBad, "ve: exhaust velocity must be finite and non-zero (km/s)"};
      }
      if (!detail::valid_thruster(a.thruster)) {
        return {kBad, "on: who thrusts must be given explicitly (chief or deputy)"};
      }
      if (!isfinite(a.start + a.duration)) return {kBad, "duration: the arc's end time must be finite (s)"};
      return {};
    }
    case ArcKind::kConstantAcceleration: {
      const ConstantAccelerationArc<Scalar>& a = arc.constant;
      if (!detail::finite_nonneg(a.start)) return {kBad, "start: arc start must be finite and >= 0 (s)"};
      if (!detail::finite_nonneg(a.duration)) return {kBad, "duration: must be finite and >= 0 (s)"};
      if (!a.accel.allFinite()) return {kBad, "accel: acceleration must be finite (km/s^2)"};
      if (!detail::valid_thruster(a.thruster)) {
        return {kBad, "on: who thrusts must be given explicitly (chief or deputy)"};
      }
      if (!isfinite(a.start + a.duration)) return {kBad, "duration: the arc's end time must be finite (s)"};
      return {};
    }
  }
  return {kBad, "kind: unknown arc kind"};
}

/// A sequence of at most kMaxArcs thrust arcs, stored in a fixed array (no heap).
template <typename Scalar, std::size_t kMaxArcs = 16>
class BurnPlan {
 public:
  static constexpr std::size_t kCapacity = kMaxArcs;

  /// Appends an arc. Fails (kInvalidArgument) when the plan is full; validity is checked by
  /// validate(), not here.
  Error add(const LinearMassArc<Scalar>& a) noexcept {
    BurnArc<Scalar> b;
    b.kind = ArcKind::kLinearMass;
    b.linear = a;
    return push(b);
  }
  Error add(const ExponentialMassArc<Scalar>& a) noexcept {
    BurnArc<Scalar> b;
    b.kind = ArcKind::kExponentialMass;
    b.exponential = a;
    return push(b);
  }
  Error add(const ConstantAccelerationArc<Scalar>& a) noexcept {
    BurnArc<Scalar> b;
    b.kind = ArcKind::kConstantAcceleration;
    b.constant = a;
    return push(b);
  }
  Error add(const BurnArc<Scalar>& b) noexcept { return push(b); }

  void clear() noexcept { count_ = 0; }
  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] bool empty() const noexcept { return count_ == 0; }
  [[nodiscard]] const BurnArc<Scalar>& operator[](std::size_t i) const noexcept { return arcs_[i]; }
  [[nodiscard]] const BurnArc<Scalar>* begin() const noexcept { return arcs_.data(); }
  [[nodiscard]] const BurnArc<Scalar>* end() const noexcept { return arcs_.data() + count_; }

  /// Checks every arc (validate_arc), their order and non-overlap (effective ends), and that no
  /// vehicle's mass increases between two of its arcs. The first violation is reported.
  [[nodiscard]] Error validate() const noexcept {
    for (std::size_t i = 0; i < count_; ++i) {
      const Error e = validate_arc(arcs_[i]);
      if (!e.ok()) return e;
    }
    for (std::size_t i = 1; i < count_; ++i) {
      if (!(arcs_[i].start() >= arcs_[i - 1].end())) {
        return {Status::kInvalidArgument,
                "burns: arcs must be in order of start time and must not overlap (each starts at "
                "or after the previous one's end, burnout included)"};
      }
    }
    const Scalar slack = Scalar(1) + Scalar(64) * std::numeric_limits<Scalar>::epsilon();
    for (std::size_t i = 0; i < count_; ++i) {
      if (!arcs_[i].has_mass()) continue;
      for (std::size_t j = i + 1; j < count_; ++j) {
        if (arcs_[j].thruster() != arcs_[i].thruster() || !arcs_[j].has_mass()) continue;
        const Scalar before = arcs_[i].mass_at(arcs_[i].end());
        const Scalar after = arcs_[j].mass_at(arcs_[j].start());
        if (after > before * slack) {
          return {Status::kInvalidArgument,
                  "m0: a vehicle's mass at the start of an arc exceeds its mass at the end of its "
                  "previous arc (mass cannot increase between arcs)"};
        }
        break;  // only the next arc of the same vehicle
      }
    }
    return {};
  }

 private:
  Error push(const BurnArc<Scalar>& b) noexcept {
    if (count_ >= kMaxArcs) {
      return {Status::kInvalidArgument,
              "burns: too many arcs for the plan's fixed capacity (BurnPlan kMaxArcs, default 16)"};
    }
    arcs_[count_++] = b;
    return {};
  }

  std::array<BurnArc<Scalar>, kMaxArcs> arcs_{};
  std::size_t count_ = 0;
};

/// State after flying `s` seconds of `arc` (0 <= s <= effective duration) from the relative state
/// x at the arc start: homogeneous part plus the arc's closed-form particular solution.
/// `n` is the model (MeanMotion or SchweighartSedwick, cw/relative_model.hpp).
template <typename Scalar, class Model, std::enable_if_t<is_relative_model_v<Model>, int> = 0>
Vec6<Scalar> arc_propagate(const Vec6<Scalar>& x, Scalar s, const Model& n,
                           const BurnArc<Scalar>& arc) noexcept {
  const Scalar sgn = thrust_sign<Scalar>(arc.thruster());
  switch (arc.kind) {
    case ArcKind::kLinearMass: {
      const LinearMassArc<Scalar>& a = arc.linear;
      return linear_mass_propagate(x, s, n, a.m0, a.mdot, Vec3<Scalar>(sgn * a.ve));
    }
    case ArcKind::kExponentialMass: {
      const ExponentialMassArc<Scalar>& a = arc.exponential;
      const Vec6<Scalar> xp =
          exponential_mass_particular(s, n, a.chi, a.gamma, Vec3<Scalar>(sgn * a.ve));
      return propagate(x, s, n) + xp;
    }
    case ArcKind::kConstantAcceleration: break;
  }
  const Vec6<Scalar> xp =
      constant_acceleration_particular(s, n, Vec3<Scalar>(-sgn * arc.constant.accel));
  return propagate(x, s, n) + xp;
}

/// Relative state at plan time t from the state x0 at t = 0 under `plan`: coast (cw::propagate)
/// up to each arc, its closed form across it (a partial arc when t falls inside), coast after.
/// Times t < 0 (before every arc, since starts are >= 0) coast backward.
/// Preconditions (unchecked, see propagate_checked): plan.validate() ok, n finite and > 0, t and x0
/// finite. `n` is the model (MeanMotion or SchweighartSedwick, cw/relative_model.hpp).
template <typename Scalar, std::size_t K, class Model,
          std::enable_if_t<is_relative_model_v<Model>, int> = 0>
Vec6<Scalar> propagate(const Vec6<Scalar>& x0, Scalar t, const Model& n,
                       const BurnPlan<Scalar, K>& plan) noexcept {
  Vec6<Scalar> x = x0;
  // The state x is at time last_start + last_len (kept unsummed, so the next coast length is
  // formed without the rounding of the sum).
  Scalar last_start = Scalar(0);
  Scalar last_len = Scalar(0);
  for (const BurnArc<Scalar>& arc : plan) {
    const Scalar a = arc.start();
    if (!(t > a)) break;
    const Scalar coast = (a - last_start) - last_len;
    if (coast != Scalar(0)) x = propagate(x, coast, n);
    const Scalar d = arc.effective_duration();
    const Scalar into = t - a;
    if (into < d) return arc_propagate(x, into, n, arc);
    x = arc_propagate(x, d, n, arc);
    last_start = a;
    last_len = d;
  }
  const Scalar coast = (t - last_start) - last_len;
  if (coast != Scalar(0)) x = propagate(x, coast, n);
  return x;
}

/// Checked propagate: validates the model (n), t, x0 and the plan first.
template <typename Scalar, std::size_t K, class Model,
          std::enable_if_t<is_relative_model_v<Model>, int> = 0>
Result<Vec6<Scalar>> propagate_checked(const Vec6<Scalar>& x0, Scalar t, const Model& n,
                                       const BurnPlan<Scalar, K>& plan) noexcept {
  using R = Result<Vec6<Scalar>>;
  if (const Error e = check_model(n); !e.ok()) return R::failure(e.status, e.message);
  if (const Error e = check_time(t); !e.ok()) return R::failure(e.status, e.message);
  if (!x0.allFinite()) return R::failure(Status::kInvalidArgument, "x0: state must be finite");
  if (const Error e = plan.validate(); !e.ok()) return R::failure(e.status, e.message);
  return R::success(propagate(x0, t, n, plan));
}

// Deprecated spellings (mean motion first, as a bare number), kept for one release.

template <typename Scalar>
CW_DEPRECATED("use arc_propagate(x, s, MeanMotion(n), arc)")
Vec6<Scalar> arc_propagate(const Vec6<Scalar>& x, Scalar n, Scalar s, const BurnArc<Scalar>& arc) noexcept {
  return arc_propagate(x, s, MeanMotion<Scalar>(n), arc);
}
template <typename Scalar, std::size_t K>
CW_DEPRECATED("use propagate(x0, t, MeanMotion(n), plan)")
Vec6<Scalar> propagate(const Vec6<Scalar>& x0, Scalar n, Scalar t, const BurnPlan<Scalar, K>& plan) noexcept {
  return propagate(x0, t, MeanMotion<Scalar>(n), plan);
}
template <typename Scalar, std::size_t K>
CW_DEPRECATED("use propagate_checked(x0, t, MeanMotion(n), plan)")
Result<Vec6<Scalar>> propagate_checked(const Vec6<Scalar>& x0, Scalar n, Scalar t,
                                       const BurnPlan<Scalar, K>& plan) noexcept {
  return propagate_checked(x0, t, MeanMotion<Scalar>(n), plan);
}

/// Total mass (kg) of vehicle `who` at plan time t, from the plan's mass-flow arcs of that vehicle
/// (linear arcs; exponential arcs with m0 > 0): before its first such arc, that arc's start mass;
/// afterwards the mass law of its latest arc started at or before t (end mass between arcs).
/// Fails when the plan has no such arc for that vehicle. Precondition: plan validated.
template <typename Scalar, std::size_t K>
Result<Scalar> vehicle_mass(const BurnPlan<Scalar, K>& plan, Thruster who, Scalar t) noexcept {
  const BurnArc<Scalar>* first = nullptr;
  const BurnArc<Scalar>* latest = nullptr;
  for (const BurnArc<Scalar>& arc : plan) {
    if (arc.thruster() != who || !arc.has_mass()) continue;
    if (first == nullptr) first = &arc;
    if (arc.start() <= t) latest = &arc;
  }
  if (first == nullptr) {
    return Result<Scalar>::failure(Status::kInvalidArgument,
                                   "on: the plan has no mass-flow arc of this vehicle (mass unknown)");
  }
  const BurnArc<Scalar>* arc = latest != nullptr ? latest : first;
  return Result<Scalar>::success(arc->mass_at(t));
}

}  // namespace cw
