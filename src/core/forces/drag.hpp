#pragma once
// The drag force model (definitions: include/traj/forces/drag.hpp). Private to the core.
#include "forces/force.hpp"
#include "traj/forces/drag.hpp"
#include "traj/result.hpp"

namespace traj {

// C_D at Reynolds number re and Mach number mach (each model reads the one it depends on).
double cd_at(const CdModel& model, double re, double mach);
bool cd_is_constant(const CdModel& model);

// Reynolds number Re = v L / nu. Guarded to stay finite for v -> 0.
double reynolds(double speed, double length, double kinematic_viscosity);

// Drag on the air-relative velocity; derived constants fixed at construction.
class DragForce {
 public:
  DragForce(const DragDef& def, double area, double diameter);
  void apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const;

 private:
  enum class Kind { linear, constant_cd, cd_of_flow };  // cd_of_flow: C_D(Re) or C_D(Mach)
  DragDef def_;
  Kind kind_;
  double k_ = 0.0;         // kg/s (linear) or 1/2 A Cd in m^2 (constant Cd)
  double half_area_;       // m^2, A / 2
  double diameter_;        // m
};

}  // namespace traj
