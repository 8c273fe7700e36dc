#pragma once
// Drag from a standard drag function and a ballistic coefficient (definition:
// StandardDrag in include/traj/forces/drag.hpp), written once over the
// number type (number.hpp). Private to the core.
//
// The standard projectile of a drag function (G1, G7, ...) has mass 1 lb and
// diameter 1 in; a body of mass m, diameter d and form factor i (its C_D over
// the standard's at the same Mach) has C_D = i C_D,std(M) on its frontal area
// pi d^2 / 4, so its deceleration is
//   a = 1/2 rho v^2 (pi d^2 / 4) i C_D,std(M) / m = rho v^2 C_D,std(M) pi / (8 BC),
// BC = m / (i d^2) in kg/m^2 (1 lb/in^2 = 703.0696 kg/m^2), rho the actual air
// density at the body (no reference density: see docs/physics.md "Standard drag functions").
#include <numbers>

#include "forces/drag.hpp"
#include "forces/force.hpp"
#include "number.hpp"
#include "traj/forces/drag.hpp"
#include "traj/result.hpp"

namespace traj {

template <class T>
class StandardDragForceT {
 public:
  StandardDragForceT() = default;
  // diameter (m, 0 = unknown) and def.form_factor (0 = unknown) only feed the
  // re and cd diagnostics; the force needs the ballistic coefficient alone.
  StandardDragForceT(const StandardDrag& def, double diameter)
      : k_(std::numbers::pi / (8.0 * def.bc)), diameter_(diameter), form_factor_(def.form_factor) {
    cd_std_.value = def.cd;
  }

  void set_lane(int l, const StandardDragForceT<double>& one)
    requires kIsLanes<T>
  {
    k_.set(l, one.k_);
    cd_std_.set_lane(l, one.cd_std_);
  }
  bool same_kind(const StandardDragForceT<double>&) const { return true; }

  using Lane = StandardDragForceT<Lanes>;  // in SIMD lanes: this formula over Lanes

  // The function's Mach rows, and the fraction of the way from inputs a to b at which one is crossed.
  bool has_rows() const { return !cd_std_.value.kinks.empty(); }
  double row_fraction(const ForceInputs& a, const ForceInputs& b) const
    requires(!kIsLanes<T>)
  {
    return cd_std_.value.row_fraction(a.speed_rel / a.air.speed_of_sound, b.speed_rel / b.air.speed_of_sound);
  }

  void apply(const ForceInputsT<T>& in, ForceSumT<T>& sum, Diagnostics* diag) const {
    const T mach = in.speed_rel / in.air.speed_of_sound;
    const T cd = lanewise<T>([&](int l) { return cd_std_.at(l).at_x(lane_of(mach, l)); });
    // F = m a along -v_rel: the deceleration does not depend on the mass (a BC's convention).
    sum.drag -= (in.mass * k_ * in.air.density * in.speed_rel * cd) * in.v_rel;
    if constexpr (!kIsLanes<T>) {
      if (diag) {
        diag->cd = form_factor_ * cd;  // the body's own C_D on its frontal area (0 when i is unknown)
        diag->reynolds = diameter_ > 0.0 ? reynolds(in.speed_rel, diameter_, in.air.kinematic_viscosity()) : 0.0;
      }
    }
  }

 private:
  template <class>
  friend class StandardDragForceT;
  PerTrajectory<T, TableCd> cd_std_;  // C_D,std against Mach
  T k_ = 0.0;                 // m^2/kg, pi / (8 BC)
  double diameter_ = 0.0;     // m (diagnostics only)
  double form_factor_ = 0.0;  // i (diagnostics only)
};
using StandardDragForce = StandardDragForceT<double>;

}  // namespace traj
