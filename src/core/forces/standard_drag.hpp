#pragma once
// Drag from a standard drag function and a ballistic coefficient (definition:
// StandardDrag in include/traj/forces/drag.hpp). Private to the core.
//
// The standard projectile of a drag function (G1, G7, ...) has mass 1 lb and
// diameter 1 in; a body of mass m, diameter d and form factor i (its C_D over
// the standard's at the same Mach) has C_D = i C_D,std(M) on its frontal area
// pi d^2 / 4, so its deceleration is
//   a = 1/2 rho v^2 (pi d^2 / 4) i C_D,std(M) / m = rho v^2 C_D,std(M) pi / (8 BC),
// BC = m / (i d^2) in kg/m^2 (1 lb/in^2 = 703.0696 kg/m^2), rho the actual air
// density at the body (no reference density: see docs/physics.md "Standard drag functions").
#include "forces/drag.hpp"
#include "forces/force.hpp"
#include "traj/forces/drag.hpp"
#include "traj/result.hpp"

namespace traj {

class StandardDragForce {
 public:
  // diameter (m, 0 = unknown) and def.form_factor (0 = unknown) only feed the
  // re and cd diagnostics; the force needs the ballistic coefficient alone.
  StandardDragForce(const StandardDrag& def, double diameter);

  // Inline, so that the force model's one pass inlines it (force_model.cpp).
  void apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const {
    const double cd = cd_std_.at_x(in.speed_rel / in.air.speed_of_sound);
    // F = m a along -v_rel: the deceleration does not depend on the mass (a BC's convention).
    sum.drag -= (in.mass * k_ * in.air.density * in.speed_rel * cd) * in.v_rel;
    if (diag) {
      diag->cd = form_factor_ * cd;  // the body's own C_D on its frontal area (0 when i is unknown)
      diag->reynolds = diameter_ > 0.0 ? reynolds(in.speed_rel, diameter_, in.air.kinematic_viscosity()) : 0.0;
    }
  }

 private:
  TableCd cd_std_;       // C_D,std against Mach
  double k_;             // m^2/kg, pi / (8 BC)
  double diameter_;      // m
  double form_factor_;   // i
};

}  // namespace traj
