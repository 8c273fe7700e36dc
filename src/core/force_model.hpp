#pragma once
// The right-hand side dx/dt = f(t, x), assembled once per problem from a
// closed set of small force models (gravity is always on): the one place that
// visits them. The models receive an environment snapshot; they never look up
// the atmosphere themselves. Private to the core.
#include <cmath>
#include <optional>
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
#include "traj/atmosphere.hpp"
#include "traj/problem.hpp"
#include "traj/result.hpp"
#include "traj/vec.hpp"

namespace traj {

using ForceModel = std::variant<DragForce, StandardDragForce, MagnusForce, ThrustForce, MassRateForce, CoriolisForce,
                                RecoveryForce>;

// Adds a rocket's thrust model, its breakpoints (each stage's ignition,
// curve points and burnout, liftoff) and its launch guide (src/core/forces/thrust.cpp).
void add_rocket(const Problem& p, std::vector<ForceModel>& forces, std::vector<double>& breakpoints,
                std::optional<LaunchGuide>& guide);

class System {
 public:
  explicit System(const Problem& p);

  // Whether p's evaluation takes the plain-drag fast path (simple_drag):
  // drag, linear or with a constant C_D, and at most a constant-C_L lift, as
  // the only forces, in constant air and a uniform wind.
  static bool plain_drag(const Problem& p);

  // Inline, so that steppers keep plain drag's evaluation in registers.
  StateVec operator()(double t, const StateVec& x) const {
    switch (fast_) {
      case Fast::drag: return simple_drag<false>(x);
      case Fast::drag_lift: return simple_drag<true>(x);
      case Fast::none: break;
    }
    return eval(t, x, nullptr);
  }
  Diagnostics diagnostics(double t, const StateVec& x, bool left = false) const;
  // Mach number of the air-relative velocity at state x: |v - wind(r)| / c(y).
  double mach(const StateVec& x) const;
  // dx/dt just before t (differs from operator() only at a breakpoint).
  StateVec left_limit(double t, const StateVec& x) const { return eval(t, x, nullptr, true); }

  // Times (s) where the right-hand side is not smooth; the driver ends steps on them.
  const std::vector<double>& breakpoints() const { return breakpoints_; }
  const std::optional<LaunchGuide>& guide() const { return guide_; }
  // The rocket left the rail at t: from then on the rail no longer guides it.
  void leave_rail(double t) {
    if (guide_) guide_->left_rail = t;
  }

  // The recovery devices (none: nullptr), and switching device i on at time t
  // (its deployment and the end of its inflation become breakpoints).
  const RecoveryForce* recovery() const;
  void deploy(std::size_t i, double t);
  // s, the rocket's ejection (the last stage's burnout + delay; infinity without one).
  double ejection_time() const { return ejection_; }

 private:
  StateVec eval(double t, const StateVec& x, Diagnostics* diag, bool left = false) const;
  StateVec eval_general(double t, const StateVec& x, Diagnostics* diag, bool left) const;

  // The same forces as the general pass for plain drag, and optionally a
  // constant-C_L lift (fast_), as a direct formula: most of the time of such a
  // trajectory is spent here.
  template <bool Lift>
  StateVec simple_drag(const StateVec& x) const {
    // Everything but the square root is off its dependency chain.
    const double inv_m = 1.0 / x[6];
    const double lin_m = lin_ * inv_m, quad_m = quad_ * inv_m;
    const double ux = x[3] - wind_.velocity[0], uy = x[4] - wind_.velocity[1], uz = x[5] - wind_.velocity[2];
    const double u = std::sqrt(ux * ux + uy * uy + uz * uz);
    const double c = lin_m + quad_m * u;
    StateVec dx;  // direct stores: Eigen's comma initializer costs ~10 instructions more here
    dx[0] = x[3];
    dx[1] = x[4];
    dx[2] = x[5];
    dx[3] = -c * ux;
    dx[4] = -c * uy - gravity_;
    dx[5] = -c * uz;
    if constexpr (Lift) {
      // 1/2 rho |u|^2 A C_L along axis x u^: (lift_ |u| / m) (axis x u).
      const double l = u * inv_m;
      dx[3] += l * (lift_[1] * uz - lift_[2] * uy);
      dx[4] += l * (lift_[2] * ux - lift_[0] * uz);
      dx[5] += l * (lift_[0] * uy - lift_[1] * ux);
    }
    dx[6] = 0.0;
    dx[7] = 0.0;
    return dx;
  }

  double gravity_;
  AtmosphereDef atmosphere_;
  bool constant_air_;
  WindDef wind_;
  bool wind_varies_;  // layers or segments: the wind depends on the position
  double cd_scale_;   // DragDef::cd_scale (1 without drag)
  std::vector<ForceModel> forces_;
  std::vector<double> breakpoints_;
  std::optional<LaunchGuide> guide_;
  double ejection_ = kNever;
  void add_breakpoint(double t);
  // Fast path, decided once: constant air, a uniform wind and drag as the only
  // force, linear (F = -lin v_rel) or with constant Cd (F = -quad |v_rel| v_rel).
  enum class Fast { none, drag, drag_lift };
  Fast fast_ = Fast::none;
  Vec3 lift_ = Vec3::Zero();  // kg/m, 1/2 rho A C_L sign(omega) along the spin axis
  double lin_ = 0.0;   // kg/s
  double quad_ = 0.0;  // kg/m, 1/2 rho A Cd
};

}  // namespace traj
