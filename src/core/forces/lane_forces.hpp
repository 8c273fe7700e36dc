#pragma once
// The right-hand side of kLanes trajectories at once, in SIMD lanes, for the
// problems an ensemble integrates in lanes (accepts()): gravity, drag
// (linear, or quadratic with a constant C_D, times drag.cd_scale) and the
// Magnus force of a coefficient model (cl, nathan, sawicki, ferguson, with
// its C_D fit and spin decay), in constant air and a uniform wind. The same
// formulas as the general pass (System::eval_general with DragForce and
// MagnusForce); each lane has its own values, all lanes the same models.
// tests/unit/ensemble_test.cpp holds it to System's evaluation. Private to the core.
#include <numbers>

#include "lanes.hpp"
#include "traj/problem.hpp"

namespace traj {

class LaneForces {
 public:
  // Whether p's right-hand side is one this computes (and p is integrated numerically with dop853).
  static bool accepts(const Problem& p);

  // The models of p, for every lane; p must be accepted.
  explicit LaneForces(const Problem& p);
  // Whether p (accepted) has the same models, so it can join the lanes.
  bool same_models(const Problem& p) const;
  // Lane l takes p's values.
  void set_lane(int l, const Problem& p);

  // The same operations in the same order as System's evaluation of each
  // lane's problem (its plain-drag fast path, or the general pass over
  // DragForce and MagnusForce), so that with no fused multiply-adds
  // (ensemble.cpp is built with -ffp-contract=off) every lane's derivative
  // is the one System computes, to the last bit.
  LaneState operator()(Lanes t, const LaneState& x) const {
    const Lanes ux = x[3] - wind_[0], uy = x[4] - wind_[1], uz = x[5] - wind_[2];
    const Lanes u = lane_sqrt(ux * ux + uy * uy + uz * uz);
    const Lanes inv_m = 1.0 / x[6];
    LaneState dx;
    dx[0] = x[3];
    dx[1] = x[4];
    dx[2] = x[5];
    dx[6] = 0.0;
    dx[7] = 0.0;
    if (plain_) {  // System::simple_drag
      const Lanes c = lin_ * inv_m + quad_ * inv_m * u;
      dx[3] = -c * ux;
      dx[4] = -c * uy - gravity_;
      dx[5] = -c * uz;
      if (lift_ == Lift::cl) {
        const Lanes l = u * inv_m;
        dx[3] += l * (lift_axis_[1] * uz - lift_axis_[2] * uy);
        dx[4] += l * (lift_axis_[2] * ux - lift_axis_[0] * uz);
        dx[5] += l * (lift_axis_[0] * uy - lift_axis_[1] * ux);
      }
      return dx;
    }
    // System::eval_general: DragForce, then MagnusForce, into the force sums.
    Lanes fx = 0.0, fy = 0.0, fz = 0.0, kd = 0.0;  // kd: the drag is -kd v_rel
    if (drag_ == Drag::linear) kd = lin_;
    if (drag_ == Drag::quadratic) kd = rho_ * u * quad_;
    if (lift_ != Lift::none) {
      Lanes omega = rate_;
      if (decay_) omega = rate_ * lane_exp(-t * inv_decay_);
      const Lanes w_abs = lane_abs(omega);
      const Lanes q = 0.5 * rho_ * u * u;
      const Lanes num = radius_ * w_abs;
      const Lanes s = select(num == 0.0, Lanes(0.0), num / u);  // spin_factor (+inf at u = 0)
      Lanes cl = cl_, cd = 0.0;
      switch (lift_) {
        case Lift::nathan:
          cl = 1.120 * s / (0.583 + 2.333 * s);
          cd = 0.3008 + 0.0292 * (w_abs * kRadPerSecToRpm) / 1000.0;
          break;
        case Lift::sawicki: cl = select(s < 0.1, 1.5 * s, 0.09 + 0.6 * s); break;
        case Lift::ferguson: {
          const Lanes m = lane_min(s, Lanes(kFergusonMaxS));
          cl = 0.0504 + 1.2031 * m - 1.1490 * m * m;
          cd = 0.1304 + 0.9287 * m - 0.8259 * m * m;
          break;
        }
        case Lift::cl:
        case Lift::none: break;
      }
      // (q A C_L / (|omega| v)) (omega x v_rel), where v > 0 and omega != 0.
      const Lanes c = q * area_ * cl / (w_abs * u);
      const Lanes wx = omega * axis_[0], wy = omega * axis_[1], wz = omega * axis_[2];
      const auto on = (u > 0.0) & (omega != 0.0);
      fx = select(on, c * (wy * uz - wz * uy), Lanes(0.0));
      fy = select(on, c * (wz * ux - wx * uz), Lanes(0.0));
      fz = select(on, c * (wx * uy - wy * ux), Lanes(0.0));
      if (owns_drag_) kd = 0.5 * rho_ * u * area_ * cd;
    }
    // force = sum.force + cd_scale * sum.drag, with sum.drag = 0 - kd v_rel.
    const Lanes zero = 0.0;
    dx[3] = (fx + cd_scale_ * (zero - kd * ux)) * inv_m + zero;
    dx[4] = (fy + cd_scale_ * (zero - kd * uy)) * inv_m + zero - gravity_;
    dx[5] = (fz + cd_scale_ * (zero - kd * uz)) * inv_m + zero;
    return dx;
  }

 private:
  static constexpr double kRadPerSecToRpm = 60.0 / (2.0 * std::numbers::pi);  // as forces/magnus.cpp
  static constexpr double kFergusonMaxS = 0.5;                       // FergusonLift::kMaxS
  enum class Drag { none, linear, quadratic };
  enum class Lift { none, cl, nathan, sawicki, ferguson };
  static Drag drag_of(const Problem& p);
  static Lift lift_of(const Problem& p);

  Drag drag_ = Drag::none;
  Lift lift_ = Lift::none;
  bool plain_ = false;      // System::plain_drag: its fast path's formula
  bool owns_drag_ = false;  // the spin model's C_D fit replaces drag.cd
  bool decay_ = false;      // spin.decay_time > 0
  Lanes gravity_ = 0.0;     // m/s^2
  Lanes wind_[3] = {0.0, 0.0, 0.0};  // m/s
  Lanes rho_ = 0.0;         // kg/m^3
  Lanes area_ = 0.0;        // m^2
  // Plain drag: k cd_scale (linear) and 1/2 rho A C_D cd_scale (kg/m), as
  // System's lin_ and quad_; otherwise k (kg/s) and 1/2 A C_D (m^2), as DragForce's.
  Lanes lin_ = 0.0;
  Lanes quad_ = 0.0;
  Lanes lift_axis_[3] = {0.0, 0.0, 0.0};  // kg/m, plain drag's constant-C_L lift (System's lift_)
  Lanes cd_scale_ = 1.0;
  Lanes radius_ = 0.0;      // m
  Lanes rate_ = 0.0;        // rad/s, the spin at launch
  Lanes inv_decay_ = 0.0;   // 1/s
  Lanes axis_[3] = {0.0, 0.0, 0.0};
  Lanes cl_ = 0.0;          // the constant C_L (model cl)
};

}  // namespace traj
