#pragma once
// The drag force model (definitions: include/traj/forces/drag.hpp), written
// once over the number type (number.hpp). Private to the core.
#include "forces/force.hpp"
#include "number.hpp"
#include "traj/forces/drag.hpp"
#include "traj/result.hpp"

namespace traj {

// C_D at Reynolds number re and Mach number mach (each model reads the one it depends on).
double cd_at(const CdModel& model, double re, double mach);

// Reynolds number Re = v L / nu.
template <class T, class L>
T reynolds(T speed, L length, T kinematic_viscosity) {
  return speed * length / kinematic_viscosity;
}

// What a DragForce computes: linear drag, a constant C_D, or C_D(Re) / C_D(Mach).
enum class DragKind { linear, constant_cd, cd_of_flow };

// Drag on the air-relative velocity: linear, or quadratic with a constant
// C_D or a C_D(Re) / C_D(Mach) model. Derived constants fixed at
// construction; T = Lanes holds kLanes trajectories of the same kind.
template <class T>
class DragForceT {
 public:
  DragForceT() = default;
  DragForceT(const LinearDrag& lin, double area, double diameter)
      : kind_(Kind::linear), k_(lin.k), half_area_(0.5 * area), diameter_(diameter) {}
  DragForceT(const QuadraticDrag& q, double area, double diameter)
      : kind_(Kind::constant_cd), half_area_(0.5 * area), diameter_(diameter) {
    if (const auto* c = std::get_if<ConstantCd>(&q.cd)) {
      k_ = half_area_ * c->cd;
    } else {
      kind_ = Kind::cd_of_flow;
      cd_.value = q.cd;
    }
  }

  // Lane l takes one trajectory's drag (of the same kind: same_kind()).
  void set_lane(int l, const DragForceT<double>& one)
    requires kIsLanes<T>
  {
    kind_ = one.kind_;
    k_.set(l, one.k_);
    half_area_.set(l, one.half_area_);
    diameter_.set(l, one.diameter_);
    cd_.set_lane(l, one.cd_);
  }
  bool same_kind(const DragForceT<double>& other) const { return kind_ == other.kind_; }

  using Lane = DragForceT<Lanes>;  // in SIMD lanes: this formula over Lanes

  // Whether C_D is a table, and the fraction of the way from inputs a to b at
  // which its row is crossed, linearly in its abscissa (TableCd::row_fraction); 1 without one.
  bool has_rows() const
    requires(!kIsLanes<T>)
  {
    const auto* t = kind_ == Kind::cd_of_flow ? std::get_if<TableCd>(&cd_.value) : nullptr;
    return t && !t->kinks.empty();
  }
  double row_fraction(const ForceInputs& a, const ForceInputs& b) const
    requires(!kIsLanes<T>)
  {
    if (!has_rows()) return 1.0;
    const TableCd* table = std::get_if<TableCd>(&cd_.value);
    const auto q = [&](const ForceInputs& in) {
      return table->abscissa(reynolds(in.speed_rel, diameter_, in.air.kinematic_viscosity()),
                             in.speed_rel / in.air.speed_of_sound);
    };
    return table->row_fraction(q(a), q(b));
  }

  void apply(const ForceInputsT<T>& in, ForceSumT<T>& sum, Diagnostics* diag) const {
    // Quadratic drag -1/2 rho |v| v A Cd: magnitude 1/2 rho v^2 A Cd against the relative velocity.
    switch (kind_) {
      case Kind::linear:
        sum.drag -= k_ * in.v_rel;
        return;
      case Kind::constant_cd:
        sum.drag -= (in.air.density * in.speed_rel * k_) * in.v_rel;
        break;
      case Kind::cd_of_flow: {
        const T re = reynolds(in.speed_rel, diameter_, in.air.kinematic_viscosity());
        const T mach = in.speed_rel / in.air.speed_of_sound;
        const T cd = lanewise<T>([&](int l) { return cd_at(cd_.at(l), lane_of(re, l), lane_of(mach, l)); });
        sum.drag -= (in.air.density * in.speed_rel * half_area_ * cd) * in.v_rel;
        if constexpr (!kIsLanes<T>) {
          if (diag) {
            diag->reynolds = re;
            diag->cd = cd;
          }
        }
        return;
      }
    }
    if constexpr (!kIsLanes<T>) {
      if (diag) {
        diag->reynolds = reynolds(in.speed_rel, diameter_, in.air.kinematic_viscosity());
        diag->cd = k_ / half_area_;
      }
    }
  }

 private:
  template <class>
  friend class DragForceT;
  using Kind = DragKind;
  Kind kind_ = Kind::linear;
  T k_ = 0.0;          // kg/s (linear) or 1/2 A Cd in m^2 (constant Cd)
  T half_area_ = 0.0;  // m^2, A / 2
  T diameter_ = 0.0;   // m
  PerTrajectory<T, CdModel> cd_;  // C_D(Re) or C_D(Mach) (cd_of_flow)
};
using DragForce = DragForceT<double>;

}  // namespace traj
