#pragma once
// The right-hand side dx/dt = f(t, x), assembled once per problem from a
// closed set of small force models (gravity is always on): the one place that
// visits them, written once over the number type (number.hpp). System is one
// trajectory's; LaneSystem is kLanes trajectories' in SIMD lanes (the
// ensemble, ensemble.cpp), built from their Systems, whose every model runs
// in lanes by its formula over Lanes or lane by lane (its `Lane` type), so a
// lane computes what its System computes, to the last bit (ensemble_test).
// The models receive an environment snapshot; they never look up the
// atmosphere themselves. Private to the core.
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <variant>
#include <vector>

#include "forces/coriolis.hpp"
#include "forces/drag.hpp"
#include "forces/force.hpp"
#include "forces/magnus.hpp"
#include "forces/mass_rate.hpp"
#include "forces/recovery.hpp"
#include "forces/standard_drag.hpp"
#include "forces/thrust.hpp"
#include "mode.hpp"
#include "number.hpp"
#include "traj/atmosphere.hpp"
#include "traj/problem.hpp"
#include "traj/result.hpp"
#include "traj/vec.hpp"

namespace traj {

// The closed set of force models. A new alternative must say how it runs in
// lanes (its `Lane` type) and be handled by every visit below, or this does
// not compile.
using ForceModel = std::variant<DragForce, StandardDragForce, MagnusForce, ThrustForce, MassRateForce, CoriolisForce,
                                RecoveryForce>;

template <class V>
struct LaneModels;
template <class... Ms>
struct LaneModels<std::variant<Ms...>> {
  using type = std::variant<typename Ms::Lane...>;
};
// Each model's way of running in lanes, alternative for alternative.
using LaneForceModel = LaneModels<ForceModel>::type;

// The body's own drag model of a drag definition (none when a spin model's C_D fit owns it).
ForceModel body_drag_model(const DragDef& def, const BodyDef& body);

// Adds a rocket's thrust model, its breakpoints (each stage's ignition,
// curve points and burnout, liftoff) and its launch guide (src/core/forces/thrust.cpp).
void add_rocket(const Problem& p, std::vector<ForceModel>& forces, std::vector<double>& breakpoints,
                std::optional<LaunchGuide>& guide);

// The right-hand side's fast path, decided once: constant air, a uniform wind
// and drag as the only force, linear (F = -lin v_rel) or with constant Cd
// (F = -quad |v_rel| v_rel), and a constant-C_L lift (drag_lift).
enum class FastPath { none, drag, drag_lift };

// Tag of LaneSystem's constructor from a prototype System.
struct LanesOf {};
inline constexpr LanesOf kLanesOf{};

template <class T>
class SystemT {
 public:
  using Model = std::conditional_t<kIsLanes<T>, LaneForceModel, ForceModel>;

  // One trajectory's system.
  explicit SystemT(const Problem& p)
    requires(!kIsLanes<T>);
  // kLanes trajectories', every lane `proto`'s until set_lane(); proto stays alive.
  SystemT(LanesOf, const SystemT<double>& proto)
    requires kIsLanes<T>
  {
    fast_ = proto.fast_;
    constant_air_ = proto.constant_air_;
    wind_varies_ = proto.wind_varies_;
    guided_ = proto.guided_;
    for (const ForceModel& f : proto.forces_) {
      std::visit([&](const auto& m) { forces_.emplace_back(std::in_place_type<typename std::decay_t<decltype(m)>::Lane>); },
                 f);
    }
    for (int l = 0; l < kLanes; ++l) set_lane(l, proto);
  }

  // Whether `one` can join these lanes: the same models in the same order,
  // each of the same kind, the same fast path, air and wind models.
  bool same_kind(const SystemT<double>& one) const
    requires kIsLanes<T>
  {
    if (one.fast_ != fast_ || one.constant_air_ != constant_air_ || one.wind_varies_ != wind_varies_ ||
        one.guided_ != guided_ || one.forces_.size() != forces_.size())
      return false;
    for (std::size_t i = 0; i < forces_.size(); ++i) {
      const bool same = std::visit(
          [](const auto& mine, const auto& theirs) {
            if constexpr (std::is_same_v<std::decay_t<decltype(mine)>, typename std::decay_t<decltype(theirs)>::Lane>) {
              return mine.same_kind(theirs);
            } else {
              return false;
            }
          },
          forces_[i], one.forces_[i]);
      if (!same) return false;
    }
    return true;
  }

  // Lane l takes `one`'s values (same_kind(one)); `one` stays alive while the lane is in use.
  void set_lane(int l, const SystemT<double>& one)
    requires kIsLanes<T>
  {
    gravity_.set(l, one.gravity_);
    cd_scale_.set(l, one.cd_scale_);
    air_.set_lane(l, one.air_);
    atmosphere_.set_lane(l, one.atmosphere_);
    wind_.set_lane(l, one.wind_);
    wind_u_.set_lane(l, one.wind_u_);
    guide_.set_lane(l, one.guide_);
    lin_.set(l, one.lin_);
    quad_.set(l, one.quad_);
    lift_.set_lane(l, one.lift_);
    for (std::size_t i = 0; i < forces_.size(); ++i) {
      std::visit(
          [l](auto& mine, const auto& theirs) {
            if constexpr (std::is_same_v<std::decay_t<decltype(mine)>, typename std::decay_t<decltype(theirs)>::Lane>) {
              mine.set_lane(l, theirs);
            } else {
              throw std::logic_error("SystemT::set_lane: a lane of another kind (same_kind() was not asked)");
            }
          },
          forces_[i], one.forces_[i]);
    }
  }

  // Whether p's evaluation takes the plain-drag fast path (simple_drag):
  // drag, linear or with a constant C_D, and at most a constant-C_L lift, as
  // the only forces, in constant air and a uniform wind.
  static bool plain_drag(const Problem& p);

  // dx/dt at (t, x) in the flight's mode (mode.hpp). Inline, so that
  // steppers keep plain drag's evaluation in registers.
  StateOf<T> operator()(T t, const StateOf<T>& x, const ModeOf<T>& mode) const {
    switch (fast_) {
      case Fast::drag: return simple_drag<false>(x);
      case Fast::drag_lift: return simple_drag<true>(x);
      case Fast::none: break;
    }
    if constexpr (kIsLanes<T>) {
      return eval_general(t, x, mode, nullptr, MaskOf<T>{});
    } else {
      return eval_general(t, x, &mode, nullptr, MaskOf<T>{});
    }
  }
  // The fast path's evaluation alone (fast_path() != FastPath::none), for
  // a stepper that decides the path once per step rather than per stage.
  FastPath fast_path() const { return fast_; }
  StateOf<T> fast(const StateOf<T>& x) const {
    return fast_ == Fast::drag_lift ? simple_drag<true>(x) : simple_drag<false>(x);
  }
  // dx/dt, at a lane's step limit `lim` (a breakpoint; +inf: none) and past
  // it the left limit there, as drive() evaluates a step that ends on a breakpoint.
  StateOf<T> up_to(T t, const StateOf<T>& x, T lim, const LaneModes& modes) const
    requires kIsLanes<T>
  {
    if (fast_ != Fast::none) return (*this)(t, x, modes);  // no breakpoints
    const MaskOf<T> past = t >= lim;
    return eval_general(select(past, lim, t), x, modes, nullptr, past);
  }

  Diagnostics diagnostics(double t, const StateVec& x, const FlightMode& mode, bool left = false) const
    requires(!kIsLanes<T>)
  {
    Diagnostics d;
    eval_general(t, x, &mode, &d, left);
    return d;
  }
  // Mach number of the air-relative velocity at state x: |v - wind(r)| / c(y).
  double mach(const StateVec& x) const
    requires(!kIsLanes<T>);
  // dM/dt at state x along dx/dt = f, exactly, in constant air and a uniform
  // wind: (v_rel . a) / (|v_rel| c); none where the air or the wind vary with
  // the position (a central difference is the caller's).
  std::optional<double> mach_rate(const StateVec& x, const StateVec& f) const
    requires(!kIsLanes<T>)
  {
    if (!constant_air_ || wind_varies_) return std::nullopt;
    const Vec3 v_rel = x.segment<3>(3) - wind_u_;
    const double speed = v_rel.norm();
    if (!(speed > 0.0)) return std::nullopt;
    return v_rel.dot(f.segment<3>(3)) / (speed * air_.speed_of_sound);
  }
  // Whether a model interpolates a table (C_D against Mach or Re), whose rows
  // are kinks of the right-hand side that no step should straddle.
  bool has_rows() const { return has_rows_; }
  // The fraction s in (0, 1] of the straight way from state a to state b at
  // which the first table row is crossed (1: none): the driver ends a step
  // there rather than straddle the row (driver.hpp).
  double row_fraction(const StateVec& a, const StateVec& b) const
    requires(!kIsLanes<T>);
  // dx/dt just before t (differs from operator() only at a breakpoint).
  StateVec left_limit(double t, const StateVec& x, const FlightMode& mode) const
    requires(!kIsLanes<T>)
  {
    if (fast_ != Fast::none) return (*this)(t, x, mode);
    return eval_general(t, x, &mode, nullptr, true);
  }

  // Times (s) where the right-hand side is not smooth whatever the mode
  // (the mode's own: FlightMode::breakpoints); the driver ends steps on them.
  const std::vector<double>& breakpoints() const { return breakpoints_; }
  // The mode at launch: the devices deployed at a known time (a time, the
  // ejection) deployed from the start.
  const FlightMode& launch_mode() const
    requires(!kIsLanes<T>)
  {
    return launch_mode_;
  }
  const std::optional<LaunchGuide>& guide() const
    requires(!kIsLanes<T>)
  {
    return guide_.value;
  }
  // The recovery devices (none: nullptr).
  const RecoveryForce* recovery() const
    requires(!kIsLanes<T>);
  // s, the rocket's ejection (the last stage's burnout + delay; infinity without one).
  double ejection_time() const { return ejection_; }

 private:
  template <class>
  friend class SystemT;

  // One pass with the models' apply() inlined (flatten: measured ~25% fewer
  // instructions per evaluation than a call per model), a single division by
  // the mass and direct stores.
  [[gnu::flatten]] StateOf<T> eval_general(T t, const StateOf<T>& x, const ModeRefOf<T>& mode, Diagnostics* diag,
                                           MaskOf<T> left) const {
    ForceInputsT<T> in;
    in.t = t;
    in.left = left;
    in.mode = mode;
    in.r = Vec3Of<T>(x[kPosX], x[kPosY], x[kPosZ]);
    in.v = Vec3Of<T>(x[kVelX], x[kVelY], x[kVelZ]);
    in.mass = x[kMass];
    in.v_rel = in.v - wind_at(in.r);
    in.speed_rel = norm_of(in.v_rel);
    in.air = air_at(in.r[1]);

    if constexpr (!kIsLanes<T>) {
      if (diag) diag->mach = in.speed_rel / in.air.speed_of_sound;
    }
    ForceSumT<T> sum;
    for (const Model& f : forces_) {
      std::visit([&](const auto& model) { model.apply(in, sum, diag); }, f);
    }
    // The one place DragDef::cd_scale acts: on the body's drag of whichever model.
    const Vec3Of<T> force = sum.force + cd_scale_ * sum.drag;
    if constexpr (!kIsLanes<T>) {
      if (diag) diag->cd *= cd_scale_;
    }
    const T inv_m = 1.0 / in.mass;
    StateOf<T> dx;
    dx[kPosX] = in.v[0];
    dx[kPosY] = in.v[1];
    dx[kPosZ] = in.v[2];
    dx[kVelX] = force[0] * inv_m + sum.acceleration[0];
    dx[kVelY] = force[1] * inv_m + sum.acceleration[1] - gravity_;
    dx[kVelZ] = force[2] * inv_m + sum.acceleration[2];
    dx[kMass] = sum.mass_rate;
    dx[7] = 0.0;  // padding (vec.hpp)
    if (guided_) {
      for (int l = 0; l < (kIsLanes<T> ? kLanes : 1); ++l) {
        const std::optional<LaunchGuide>& g = guide_.at(l);
        if (!g) continue;
        Vec3 a(lane_of(dx[kVelX], l), lane_of(dx[kVelY], l), lane_of(dx[kVelZ], l));
        Vec3 v(lane_of(in.v[0], l), lane_of(in.v[1], l), lane_of(in.v[2], l));
        g->constrain(lane_of(t, l), Vec3(lane_of(in.r[0], l), lane_of(in.r[1], l), lane_of(in.r[2], l)),
                     mode_of(mode, l).left_rail, a, v);
        for (int i = 0; i < 3; ++i) {
          set_lane_of(dx[i], l, v[i]);
          set_lane_of(dx[3 + i], l, a[i]);
        }
      }
    }
    return dx;
  }

  Vec3Of<T> wind_at(const Vec3Of<T>& r) const {
    if (!wind_varies_) return wind_u_;
    if constexpr (kIsLanes<T>) {
      LaneVec3 w;
      for (int l = 0; l < kLanes; ++l) w.set_lane(l, wind_.at(l).at(r.lane(l)));
      return w;
    } else {
      return wind_.value.at(r);
    }
  }
  AirOf<T> air_at(T y) const {
    if (constant_air_) return air_;
    if constexpr (kIsLanes<T>) {
      LaneAir a;
      for (int l = 0; l < kLanes; ++l) a.set_lane(l, atmosphere_.at(l).at(y[l]));
      return a;
    } else {
      return atmosphere_.value.at(y);
    }
  }
  static void set_lane_of(double& x, int, double v) { x = v; }
  static const FlightMode& mode_of(const FlightMode* m, int) { return *m; }
  static const FlightMode& mode_of(const LaneModes& m, int l) { return *m[l]; }
  static void set_lane_of(Lanes& x, int l, double v) { x.set(l, v); }

  // The same forces as the general pass for plain drag, and optionally a
  // constant-C_L lift (fast_), as a direct formula: most of the time of such a
  // trajectory is spent here.
  template <bool Lift>
  StateOf<T> simple_drag(const StateOf<T>& x) const {
    // Everything but the square root is off its dependency chain.
    const T inv_m = 1.0 / x[kMass];
    const T lin_m = lin_ * inv_m, quad_m = quad_ * inv_m;
    const T ux = x[kVelX] - wind_u_[0], uy = x[kVelY] - wind_u_[1], uz = x[kVelZ] - wind_u_[2];
    const T u = sqrt_of(ux * ux + uy * uy + uz * uz);
    const T c = lin_m + quad_m * u;
    StateOf<T> dx;  // direct stores: Eigen's comma initializer costs ~10 instructions more here
    dx[kPosX] = x[kVelX];
    dx[kPosY] = x[kVelY];
    dx[kPosZ] = x[kVelZ];
    dx[kVelX] = -c * ux;
    dx[kVelY] = -c * uy - gravity_;
    dx[kVelZ] = -c * uz;
    if constexpr (Lift) {
      // 1/2 rho |u|^2 A C_L along axis x u^: (lift_ |u| / m) (axis x u).
      const T l = u * inv_m;
      dx[kVelX] += l * (lift_[1] * uz - lift_[2] * uy);
      dx[kVelY] += l * (lift_[2] * ux - lift_[0] * uz);
      dx[kVelZ] += l * (lift_[0] * uy - lift_[1] * ux);
    }
    dx[kMass] = 0.0;
    dx[7] = 0.0;  // padding (vec.hpp)
    return dx;
  }


  T gravity_ = 9.8;    // m/s^2
  T cd_scale_ = 1.0;   // DragDef::cd_scale (1 without drag)
  bool constant_air_ = true;
  AirOf<T> air_{};     // the constant atmosphere's air (constant_air_)
  PerTrajectory<T, AtmosphereDef> atmosphere_;
  bool wind_varies_ = false;  // layers or segments: the wind depends on the position
  PerTrajectory<T, WindDef> wind_;
  Vec3Of<T> wind_u_{};        // m/s, the uniform wind (!wind_varies_)
  std::vector<Model> forces_;
  bool guided_ = false;       // a launch guide (pad, rail)
  PerTrajectory<T, std::optional<LaunchGuide>> guide_;
  std::vector<double> breakpoints_;  // one trajectory's (the ensemble's lanes each use their own System's)
  double ejection_ = kNever;
  bool has_rows_ = false;
  FlightMode launch_mode_;  // one trajectory's (launch_mode())
  using Fast = FastPath;
  Fast fast_ = Fast::none;
  Vec3Of<T> lift_{};  // kg/m, 1/2 rho A C_L sign(omega) along the spin axis
  T lin_ = 0.0;       // kg/s
  T quad_ = 0.0;      // kg/m, 1/2 rho A Cd
};

using System = SystemT<double>;
using LaneSystem = SystemT<Lanes>;

}  // namespace traj
