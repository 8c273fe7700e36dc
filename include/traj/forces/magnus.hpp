#pragma once
// Magnus lift on a spinning body. The force acts along omega x v_rel and
// scales with the sine of the angle between the spin axis and the flow, so
// spin about the direction of travel (a "gyro" spin) gives no lift.
//
// Models (see docs/physics.md "Spin (Magnus lift)"):
//   kutta_sphere    F = pi^2 rho r^3 (omega x v)          the book's (2 pi^2 rho v r^4 w)/(2r)
//   kutta_cylinder  F = 2 pi rho L r^2 (omega x v)        the book's 2 pi rho L v r^2 w
//   cl              F = 1/2 rho v^2 A C_L (w^ x v^)       C_L constant
//   nathan, sawicki, ferguson: as cl with C_L(S), S = r |omega| / |v_rel|;
//   nathan and ferguson also give C_D, which then replaces drag.cd.
#include <string_view>
#include <variant>

#include "traj/vec.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

struct KuttaSphereLift {};
struct KuttaCylinderLift {};
struct ConstantCl {
  double cl = 0.0;  // dimensionless
};
// Nathan's baseball trajectory calculator: C_L = 1.120 S / (0.583 + 2.333 S),
// C_D = 0.3008 + 0.0292 (spin in rpm) / 1000.
struct NathanLift {};
// Sawicki, Hubbard & Stronge (2003): C_L = 1.5 S for S < 0.1, else 0.09 + 0.6 S.
struct SawickiLift {};
// Ferguson (2022) golf fit: C_D = 0.1304 + 0.9287 S - 0.8259 S^2,
// C_L = 0.0504 + 1.2031 S - 1.1490 S^2. S is held at kMaxS above it (both
// quadratics peak just past there and turn down).
struct FergusonLift {
  static constexpr double kMaxS = 0.5;
};

using LiftModel = std::variant<KuttaSphereLift, KuttaCylinderLift, ConstantCl, NathanLift, SawickiLift, FergusonLift>;

struct SpinDef {
  double rate = 0.0;              // rad/s, signed: positive is right-handed about `axis`
  Vec3 axis = Vec3::UnitZ();      // unit vector; +z is backspin for flight along +x
  double decay_time = 0.0;        // s, e-folding time of the spin; 0 = no decay
  LiftModel model = KuttaSphereLift{};
  bool use_model_cd = true;       // a model with a C_D fit replaces drag.cd (quadratic drag)
};

std::string_view lift_model_name(const LiftModel& m);  // "kutta_sphere", "nathan", ...
bool lift_model_has_cd(const LiftModel& m);             // nathan, ferguson

}  // namespace traj
