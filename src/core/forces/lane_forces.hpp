#pragma once
// The right-hand side of kLanes trajectories at once, in SIMD lanes, for the
// problems an ensemble integrates in lanes (accepts()): gravity, drag
// (linear, or quadratic with a constant C_D, times drag.cd_scale) and the
// Magnus force of a coefficient model (cl, nathan, sawicki, ferguson, with
// its C_D fit and spin decay), in constant air and a uniform wind. The same
// formulas as the general pass (System::eval_general with DragForce and
// MagnusForce); each lane has its own values, all lanes the same models.
// tests/unit/ensemble_test.cpp holds it to System's evaluation. Private to the core.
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

  LaneState operator()(Lanes t, const LaneState& x) const {
    const Lanes inv_m = 1.0 / x[6];
    const Lanes ux = x[3] - wind_[0], uy = x[4] - wind_[1], uz = x[5] - wind_[2];
    const Lanes u = lane_sqrt(ux * ux + uy * uy + uz * uz);
    // The drag per unit of relative velocity (N s/m), before cd_scale.
    Lanes k = 0.0;
    if (drag_ == Drag::linear) k = lin_;
    if (drag_ == Drag::quadratic) k = quad_ * u;
    Lanes fx = 0.0, fy = 0.0, fz = 0.0;
    if (lift_ != Lift::none) {
      Lanes omega = rate_;
      if (decay_) omega = rate_ * lane_exp(-t * inv_decay_);
      const Lanes w_abs = lane_abs(omega);
      const Lanes num = radius_ * w_abs;
      const Lanes s = select(num == 0.0, Lanes(0.0), num / u);  // spin factor (+inf at u = 0)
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
      // 1/2 rho v^2 A C_L along (omega^ x v^): (q A C_L / (|omega| v)) (omega x v_rel).
      const Lanes q = 0.5 * rho_ * u * u;
      const Lanes c = q * area_ * cl / (w_abs * u);
      const Lanes wx = omega * axis_[0], wy = omega * axis_[1], wz = omega * axis_[2];
      const auto on = (u > 0.0) & (omega != 0.0);
      fx = select(on, c * (wy * uz - wz * uy), Lanes(0.0));
      fy = select(on, c * (wz * ux - wx * uz), Lanes(0.0));
      fz = select(on, c * (wx * uy - wy * ux), Lanes(0.0));
      if (owns_drag_) k = 0.5 * rho_ * u * area_ * cd;
    }
    const Lanes kd = cd_scale_ * k;
    LaneState dx;
    dx[0] = x[3];
    dx[1] = x[4];
    dx[2] = x[5];
    dx[3] = (fx - kd * ux) * inv_m;
    dx[4] = (fy - kd * uy) * inv_m - gravity_;
    dx[5] = (fz - kd * uz) * inv_m;
    dx[6] = 0.0;
    dx[7] = 0.0;
    return dx;
  }

 private:
  static constexpr double kRadPerSecToRpm = 9.5492965855137201461;  // 60 / (2 pi)
  static constexpr double kFergusonMaxS = 0.5;                       // FergusonLift::kMaxS
  enum class Drag { none, linear, quadratic };
  enum class Lift { none, cl, nathan, sawicki, ferguson };
  static Drag drag_of(const Problem& p);
  static Lift lift_of(const Problem& p);

  Drag drag_ = Drag::none;
  Lift lift_ = Lift::none;
  bool owns_drag_ = false;  // the spin model's C_D fit replaces drag.cd
  bool decay_ = false;      // spin.decay_time > 0
  Lanes gravity_ = 0.0;     // m/s^2
  Lanes wind_[3] = {0.0, 0.0, 0.0};  // m/s
  Lanes rho_ = 0.0;         // kg/m^3
  Lanes area_ = 0.0;        // m^2
  Lanes lin_ = 0.0;         // kg/s, linear drag's k
  Lanes quad_ = 0.0;        // kg/m, 1/2 rho A C_D
  Lanes cd_scale_ = 1.0;
  Lanes radius_ = 0.0;      // m
  Lanes rate_ = 0.0;        // rad/s, the spin at launch
  Lanes inv_decay_ = 0.0;   // 1/s
  Lanes axis_[3] = {0.0, 0.0, 0.0};
  Lanes cl_ = 0.0;          // the constant C_L (model cl)
};

}  // namespace traj
