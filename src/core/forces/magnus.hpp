#pragma once
// The Magnus force model and its coefficients (definitions and the list of
// models: include/traj/forces/magnus.hpp), written once over the number type
// (number.hpp). Private to the core.
#include <cmath>
#include <numbers>

#include "forces/drag.hpp"
#include "forces/force.hpp"
#include "number.hpp"
#include "traj/forces/magnus.hpp"
#include "traj/problem.hpp"
#include "traj/result.hpp"

namespace traj {

inline constexpr double kRadPerSecToRpm = 60.0 / (2.0 * std::numbers::pi);

// Spin factor S = r |omega| / v (0 when v = 0 and omega = 0; +inf when only v = 0).
template <class T>
T spin_factor(T radius, T omega, T speed) {
  const T num = radius * abs_of(omega);
  return select(num == 0.0, T(0.0), num / speed);
}

// C_L(S) of the coefficient models (cl: `cl`, the model's constant; nathan,
// sawicki, ferguson: their fits); 0 for the Kutta models (a force, no C_L). S >= 0.
template <class T>
T lift_coefficient(const LiftModel& m, T s, T cl) {
  return std::visit(Overloaded{[](const KuttaSphereLift&) { return T(0.0); },
                               [](const KuttaCylinderLift&) { return T(0.0); },
                               [cl](const ConstantCl&) { return cl; },
                               [s](const NathanLift&) {  // the limit S -> inf where S is
                                 return select(isinf_of(s), T(1.120 / 2.333), 1.120 * s / (0.583 + 2.333 * s));
                               },
                               [s](const SawickiLift&) { return select(s < 0.1, 1.5 * s, 0.09 + 0.6 * s); },
                               [s](const FergusonLift&) {
                                 const T x = min_of(s, T(FergusonLift::kMaxS));
                                 return 0.0504 + 1.2031 * x - 1.1490 * x * x;
                               }},
                    m);
}
double lift_coefficient(const LiftModel& m, double s);  // cl: its own constant

// C_D of the models that have a fit (nathan: from the spin in rad/s;
// ferguson: from S); 0 for the others (they have none: lift_model_has_cd).
template <class T>
T spin_drag_coefficient(const LiftModel& m, T s, T omega) {
  return std::visit(Overloaded{[](const KuttaSphereLift&) { return T(0.0); },
                               [](const KuttaCylinderLift&) { return T(0.0); },
                               [](const ConstantCl&) { return T(0.0); },
                               [omega](const NathanLift&) {
                                 return 0.3008 + 0.0292 * (abs_of(omega) * kRadPerSecToRpm) / 1000.0;
                               },
                               [](const SawickiLift&) { return T(0.0); },
                               [s](const FergusonLift&) {
                                 const T x = min_of(s, T(FergusonLift::kMaxS));
                                 return 0.1304 + 0.9287 * x - 0.8259 * x * x;
                               }},
                    m);
}

// Spin rate (rad/s) at time t (s) after launch.
double spin_rate_at(const SpinDef& spin, double t);

// True when the spin model's C_D fit replaces drag.cd (quadratic drag on,
// spin.use_model_cd): the drag is then computed by MagnusForce.
bool magnus_owns_drag(const Problem& p);

// Spin factor S = r |omega0| / |v0 - wind| at launch (p.spin must be set).
double launch_spin_factor(const Problem& p);

// Magnus lift and, for a model with a C_D fit (magnus_owns_drag), the drag as
// well, so C_D can follow the spin factor; DragForce is then left out.
// Derived constants fixed at construction; T = Lanes holds kLanes
// trajectories of the same model (same_kind()).
template <class T>
class MagnusForceT {
 public:
  MagnusForceT() = default;
  explicit MagnusForceT(const Problem& p)  // p.spin must be set
      : model_(p.spin->model),
        kutta_model_(std::holds_alternative<KuttaSphereLift>(model_) ||
                     std::holds_alternative<KuttaCylinderLift>(model_)),
        owns_drag_(magnus_owns_drag(p)),
        decay_(p.spin->decay_time > 0.0),
        rate_(p.spin->rate),
        axis_(p.spin->axis),
        radius_(p.body.diameter / 2.0),
        area_(p.body.area),
        inv_decay_(decay_ ? 1.0 / p.spin->decay_time : 0.0) {
    const double r = radius_;
    if (const auto* c = std::get_if<ConstantCl>(&model_)) cl_ = c->cl;
    if (std::holds_alternative<KuttaSphereLift>(model_)) {
      // The book's F_L = (2 pi^2 rho v r^4 omega) / (2 r) = pi^2 rho r^3 omega v.
      kutta_ = std::numbers::pi * std::numbers::pi * r * r * r;
    } else if (std::holds_alternative<KuttaCylinderLift>(model_)) {
      kutta_ = 2.0 * std::numbers::pi * p.body.length * r * r;  // F_L = 2 pi rho L v r^2 omega
    }
  }

  void set_lane(int l, const MagnusForceT<double>& one)
    requires kIsLanes<T>
  {
    model_ = one.model_;
    kutta_model_ = one.kutta_model_;
    owns_drag_ = one.owns_drag_;
    decay_ = one.decay_;
    rate_.set(l, one.rate_);
    axis_.set_lane(l, one.axis_);
    radius_.set(l, one.radius_);
    area_.set(l, one.area_);
    kutta_.set(l, one.kutta_);
    inv_decay_.set(l, one.inv_decay_);
    cl_.set(l, one.cl_);
  }
  bool same_kind(const MagnusForceT<double>& o) const {
    return model_.index() == o.model_.index() && owns_drag_ == o.owns_drag_ && decay_ == o.decay_;
  }

  using Lane = MagnusForceT<Lanes>;  // in SIMD lanes: this formula over Lanes

  void apply(const ForceInputsT<T>& in, ForceSumT<T>& sum, Diagnostics* diag) const {
    const T omega = decay_ ? rate_ * exp_of(-in.t * inv_decay_) : rate_;
    const T v = in.speed_rel;
    const T rho = in.air.density;
    const T q = 0.5 * rho * v * v;
    const T s = spin_factor(radius_, omega, v);
    // |omega x v_rel| = |omega| v sin(theta); zero when the axis is along the flow.
    const auto lift = [&] {
      const Vec3Of<T> wxv = cross_of(Vec3Of<T>(omega * axis_), in.v_rel);
      if (kutta_model_) return Vec3Of<T>((rho * kutta_) * wxv);
      // 1/2 rho v^2 A C_L along (omega^ x v^), whose length is sin(theta).
      return Vec3Of<T>((q * area_ * lift_coefficient(model_, s, cl_) / (abs_of(omega) * v)) * wxv);
    };
    double cl = 0.0;  // output only
    if constexpr (kIsLanes<T>) {
      add_where(both(v > 0.0, omega != 0.0), sum.force, lift());
    } else if (v > 0.0 && omega != 0.0) {
      const Vec3 f = lift();
      sum.force += f;
      if (diag && q * area_ > 0.0) cl = std::copysign(f.norm() / (q * area_), omega);
    }
    if (owns_drag_) {
      const T cd = spin_drag_coefficient(model_, s, omega);
      sum.drag -= (0.5 * rho * v * area_ * cd) * in.v_rel;
      if constexpr (!kIsLanes<T>) {
        if (diag) {
          diag->reynolds = reynolds(v, 2.0 * radius_, in.air.kinematic_viscosity());
          diag->cd = cd;
        }
      }
    }
    if constexpr (!kIsLanes<T>) {
      if (diag) {
        diag->spin = omega;
        diag->cl = cl;
      }
    }
  }

 private:
  template <class>
  friend class MagnusForceT;
  LiftModel model_ = KuttaSphereLift{};  // the same alternative in every lane (cl_ holds each lane's constant)
  bool kutta_model_ = false;
  bool owns_drag_ = false;
  bool decay_ = false;
  T rate_ = 0.0;        // rad/s, at launch, signed about axis_
  Vec3Of<T> axis_{};    // unit spin axis
  T radius_ = 0.0;      // m
  T area_ = 0.0;        // m^2, reference area for C_L and C_D
  T kutta_ = 0.0;       // m^3: pi^2 r^3 (sphere), 2 pi L r^2 (cylinder); F = rho kutta (omega x v)
  T inv_decay_ = 0.0;   // 1/s (decay_)
  T cl_ = 0.0;          // the constant C_L (model cl)
};
using MagnusForce = MagnusForceT<double>;

}  // namespace traj
