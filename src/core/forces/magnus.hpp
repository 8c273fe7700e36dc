#pragma once
// The Magnus force model and its coefficients (definitions and the list of
// models: include/traj/forces/magnus.hpp). Private to the core.
#include "forces/force.hpp"
#include "traj/forces/magnus.hpp"
#include "traj/problem.hpp"
#include "traj/result.hpp"

namespace traj {

// Spin factor S = r |omega| / v (0 when v = 0 and omega = 0; +inf when only v = 0).
double spin_factor(double radius, double omega, double speed);

// C_L(S) of the coefficient models (cl, nathan, sawicki, ferguson); S >= 0.
double lift_coefficient(const LiftModel& m, double s);
// C_D of the models that have a fit (nathan: from the spin in rad/s; ferguson: from S).
double spin_drag_coefficient(const LiftModel& m, double s, double omega);

// Spin rate (rad/s) at time t (s) after launch.
double spin_rate_at(const SpinDef& spin, double t);

// True when the spin model's C_D fit replaces drag.cd (quadratic drag on,
// spin.use_model_cd): the drag is then computed by MagnusForce.
bool magnus_owns_drag(const Problem& p);

// Spin factor S = r |omega0| / |v0 - wind| at launch (p.spin must be set).
double launch_spin_factor(const Problem& p);

// Magnus lift and, for a model with a C_D fit (magnus_owns_drag), the drag as
// well, so C_D can follow the spin factor; DragForce is then left out.
// Derived constants fixed at construction.
struct MagnusForce {
  SpinDef spin;
  double radius = 0.0;     // m
  double area = 0.0;       // m^2, reference area for C_L and C_D
  double kutta = 0.0;      // m^3: pi^2 r^3 (sphere), 2 pi L r^2 (cylinder); F = rho kutta (omega x v)
  double inv_decay = 0.0;  // 1/s, 0 = no spin decay
  bool owns_drag = false;
  explicit MagnusForce(const Problem& p);  // p.spin must be set
  void apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const;
};

}  // namespace traj
