#pragma once
// The golf ball, shared by the Google Benchmark binary and the
// callgrind loop driver: 0.0459 kg, 42.7 mm, 70 m/s at 12 deg, Cd 0.25,
// 3 m/s crosswind, rho 1.225 kg/m^3, g 9.8 m/s^2, to impact on y = 0.
// traj's driver and Boost.Odeint's dense-output runge_kutta_dopri5 integrate
// the same forces and locate impact on their own dense output.
#include <array>
#include <cmath>
#include <numbers>

#include <boost/numeric/odeint.hpp>

#include "traj/solve.hpp"

namespace golf {

constexpr double kMass = 0.0459, kDiameter = 0.0427, kSpeed = 70.0, kAngleDeg = 12.0, kCd = 0.25;
constexpr double kWindZ = 3.0, kRho = 1.225, kG = 9.8;

inline traj::Problem problem(double tol, traj::Method method = traj::Method::dopri5) {
  traj::Problem p;
  p.gravity = kG;
  p.body.mass = kMass;
  p.body.diameter = kDiameter;
  p.body.area = std::numbers::pi * kDiameter * kDiameter / 4;
  const double a = kAngleDeg * std::numbers::pi / 180;
  p.launch.velocity = kSpeed * traj::Vec3(std::cos(a), std::sin(a), 0);
  p.drag = traj::DragDef{traj::QuadraticDrag{traj::ConstantCd{kCd}}};
  p.atmosphere.constant.density = kRho;
  p.wind.velocity = traj::Vec3(0, 0, kWindZ);
  p.solver.method = method;
  p.solver.rtol = tol;
  p.solver.atol = tol;
  return p;
}

// The full golf case of the spin issue: the same ball and wind, g = 9.81,
// constant C_L = 0.15 with backspin (axis +z: lift up for flight along +x).
constexpr double kCl = 0.15, kGSpin = 9.81;

inline traj::Problem spin_problem(double tol, traj::Method method = traj::Method::dopri5) {
  traj::Problem p = problem(tol, method);
  p.gravity = kGSpin;
  traj::SpinDef s;
  s.rate = 2 * std::numbers::pi * 50;  // rad/s; a constant C_L makes the lift independent of the rate
  s.axis = traj::Vec3::UnitZ();
  s.model = traj::ConstantCl{kCl};
  p.spin = s;
  return p;
}

inline double traj_range(double tol, traj::Method method = traj::Method::dopri5) {
  return traj::integrate(problem(tol, method), 0.0, nullptr).range.value();
}

// The reference range: dop853 at 1e-14 (agrees with dopri5 at 1e-14 to well
// below the errors measured here).
inline double reference_range() { return traj_range(1e-14, traj::Method::dop853); }

using OdeState = std::array<double, 6>;

struct OdeGolf {
  double k = 0.5 * kRho * std::numbers::pi * kDiameter * kDiameter / 4 * kCd / kMass;
  void operator()(const OdeState& s, OdeState& d, double) const {
    const double ux = s[3], uy = s[4], uz = s[5] - kWindZ;
    const double q = k * std::sqrt(ux * ux + uy * uy + uz * uz);
    d[0] = s[3];
    d[1] = s[4];
    d[2] = s[5];
    d[3] = -q * ux;
    d[4] = -q * uy - kG;
    d[5] = -q * uz;
  }
};

// The spin case for odeint: drag plus lift 1/2 rho |u|^2 A C_L along z^ x u^.
struct OdeGolfSpin {
  double k = 0.5 * kRho * std::numbers::pi * kDiameter * kDiameter / 4 * kCd / kMass;
  double kl = 0.5 * kRho * std::numbers::pi * kDiameter * kDiameter / 4 * kCl / kMass;
  void operator()(const OdeState& s, OdeState& d, double) const {
    const double ux = s[3], uy = s[4], uz = s[5] - kWindZ;
    const double u = std::sqrt(ux * ux + uy * uy + uz * uz);
    const double q = k * u, l = kl * u;
    d[0] = s[3];
    d[1] = s[4];
    d[2] = s[5];
    d[3] = -q * ux - l * uy;
    d[4] = -q * uy + l * ux - kGSpin;
    d[5] = -q * uz;
  }
};

// Odeint: step the dense-output stepper until y < 0, then bisect on its interpolant.
template <class Sys = OdeGolf>
inline double odeint_range(double tol) {
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_dense_output(tol, tol, odeint::runge_kutta_dopri5<OdeState>());
  const double a = kAngleDeg * std::numbers::pi / 180;
  OdeState s{0, 0, 0, kSpeed * std::cos(a), kSpeed * std::sin(a), 0};
  Sys sys;
  stepper.initialize(s, 0.0, 1e-3);
  for (;;) {
    stepper.do_step(sys);
    if (stepper.current_state()[1] < 0.0 && stepper.current_time() > 0.0) break;
  }
  double lo = stepper.previous_time(), hi = stepper.current_time();
  OdeState x;
  for (int i = 0; i < 60 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    stepper.calc_state(mid, x);
    (x[1] > 0.0 ? lo : hi) = mid;
  }
  stepper.calc_state(hi, x);
  return std::hypot(x[0], x[2]);
}

}  // namespace golf
