#pragma once
// A G7 bullet for the engine benchmark: the 6.5 Creedmoor 140 gr of
// scenarios/rifle_65cm_g7.json (G7 BC 0.305 lb/in^2, 2710 ft/s), fired at 1 deg
// from the ground in constant air (1.225 kg/m^3, c = 340.294 m/s) with a
// 10 mph crosswind, to impact on y = 0 (1250 m, 2.44 s, from Mach 2.4 to
// 1.0: the supersonic and transonic parts of the G7 curve). traj flies it with
// StandardDrag on the project's own G7 table (data/g7.csv, through
// traj::io::standard_drag_function); the Odeint right-hand side calls the same
// table's C_D(Mach) lookup (TableCd::at_x), so both integrate one ODE.
#include <array>
#include <cmath>
#include <numbers>

#include "odeint_impact.hpp"
#include "traj/io/tables.hpp"
#include "traj/solve.hpp"

namespace bullet {

constexpr double kGrain = 0.45359237 / 7000.0, kInch = 0.0254, kFoot = 0.3048;  // kg, m, m
constexpr double kLbPerIn2 = 0.45359237 / (kInch * kInch);                     // kg/m^2
constexpr double kMass = 140 * kGrain, kDiameter = 0.264 * kInch, kBc = 0.305 * kLbPerIn2;
constexpr double kSpeed = 2710 * kFoot, kAngleDeg = 1.0, kWindZ = 10 * 0.44704;  // m/s, deg, m/s
constexpr double kG = traj::kStandardGravity;
const traj::AirState kAir{};  // 1.225 kg/m^3, 340.294 m/s

inline const traj::TableCd& g7() {
  static const traj::TableCd& t = *traj::io::standard_drag_function("G7");
  return t;
}

inline traj::Vec3 launch_velocity() {
  const double a = kAngleDeg * std::numbers::pi / 180;
  return kSpeed * traj::Vec3(std::cos(a), std::sin(a), 0);
}

inline traj::Problem problem(double tol, traj::Method method = traj::Method::dopri5) {
  traj::Problem p;
  p.gravity = kG;
  p.body.mass = kMass;
  p.body.diameter = kDiameter;
  p.body.area = std::numbers::pi * kDiameter * kDiameter / 4;
  p.launch.velocity = launch_velocity();
  p.launch.direction = p.launch.velocity.normalized();
  traj::StandardDrag d;
  d.function = "G7";
  d.cd = g7();
  d.bc = kBc;
  p.drag = traj::DragDef{d};
  p.atmosphere.constant = kAir;
  p.wind.velocity = traj::Vec3(0, 0, kWindZ);
  p.solver.method = method;
  p.solver.rtol = tol;
  p.solver.atol = tol;
  return p;
}

using OdeState = std::array<double, 6>;

// a = -rho |u| C_D,G7(|u| / c) pi / (8 BC) u - g y^, u = v - wind (StandardDragForce's law).
struct OdeBullet {
  const traj::TableCd* cd = &g7();
  double k = kAir.density * std::numbers::pi / (8 * kBc);
  long* evals = nullptr;  // counts the evaluations when set
  void operator()(const OdeState& s, OdeState& d, double) const {
    if (evals) ++*evals;
    const double ux = s[3], uy = s[4], uz = s[5] - kWindZ;
    const double u = std::sqrt(ux * ux + uy * uy + uz * uz);
    const double q = k * u * cd->at_x(u / kAir.speed_of_sound);
    d[0] = s[3];
    d[1] = s[4];
    d[2] = s[5];
    d[3] = -q * ux;
    d[4] = -q * uy - kG;
    d[5] = -q * uz;
  }
};

inline odeint_bench::Impact odeint_impact(double tol, long* evals = nullptr) {
  const traj::Vec3 v = launch_velocity();
  OdeBullet sys;
  sys.evals = evals;
  return odeint_bench::dense_to_impact(sys, OdeState{0, 0, 0, v.x(), v.y(), v.z()}, 0.0, 1e-4, tol);
}

}  // namespace bullet
