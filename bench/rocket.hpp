#pragma once
// A rocket with a thrust curve for the engine benchmark: the airframe of
// scenarios/model_rocket.json (80 g dry, 34 mm, Cd 0.5, 85 deg) on the
// demo motor data/motors/traj_demo_D10.eng (read by traj::io::load_motor;
// loaded mass added, as a scenario's rocket.motor does), in constant air,
// no wind, to impact on y = 0. It leaves the launcher at 10 m/s along 85 deg
// (no pad, no rail: the launch guide is traj's alone and would need its
// liftoff root and rail-exit kink rebuilt on the Odeint side), so both sides
// integrate one ODE: thrust T(t) linear between the curve's points along
// the rocket's attitude (docs/physics.md "Rocket attitude": without wind, the
// velocity, turned smoothly from the launch direction below 15 m/s along it), mass
// falling at m_prop T / I_total, quadratic drag, gravity.
// traj's driver ends steps on the curve's points (its breakpoints); the
// Odeint side does the same with a controlled dopri5 stepped to each point,
// then its dense-output dopri5 from burnout to impact.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "odeint_impact.hpp"
#include "traj/io/motor.hpp"
#include "traj/solve.hpp"

#ifndef TRAJ_BENCH_DATA_DIR
#error "TRAJ_BENCH_DATA_DIR: the data/ directory (bench/CMakeLists.txt)"
#endif

namespace rocket {

constexpr double kDryMass = 0.080, kDiameter = 0.034, kCd = 0.5, kAngleDeg = 85.0, kSpeed = 10.0;
constexpr double kG = traj::kStandardGravity;
const traj::AirState kAir{};  // 1.225 kg/m^3

inline const traj::io::MotorFile& motor() {
  static const traj::io::MotorFile m = traj::io::load_motor(TRAJ_BENCH_DATA_DIR "/motors/traj_demo_D10.eng");
  return m;
}

inline traj::Vec3 direction() {
  const double a = kAngleDeg * std::numbers::pi / 180;
  return traj::Vec3(std::cos(a), std::sin(a), 0);
}

inline double launch_mass() { return kDryMass + motor().total_mass; }

inline traj::Problem problem(double tol, traj::Method method = traj::Method::dopri5) {
  traj::Problem p;
  p.gravity = kG;
  p.body.mass = launch_mass();
  p.body.diameter = kDiameter;
  p.body.area = std::numbers::pi * kDiameter * kDiameter / 4;
  p.launch.direction = direction();
  p.launch.velocity = kSpeed * direction();
  p.drag = traj::DragDef{traj::QuadraticDrag{traj::ConstantCd{kCd}}};
  p.atmosphere.constant = kAir;
  traj::RocketDef r;
  traj::StageDef stage = traj::make_stage(motor().curve, motor().propellant_mass);
  stage.motor_name = motor().name;
  r.stages = {stage};
  p.rocket = r;
  p.solver.method = method;
  p.solver.rtol = tol;
  p.solver.atol = tol;
  return p;
}

using OdeState = std::array<double, 7>;  // x, y, z, vx, vy, vz, mass

// ThrustForce's law without wind (along the launch direction d while
// u = v . d <= 0, along v from u = 15 m/s, turned from d toward v by
// smootherstep(u / 15) between) and DragForce's quadratic drag, without the pad or rail.
struct OdeRocket {
  const traj::ThrustCurve* curve = &motor().curve;
  double burn = motor().propellant_mass / motor().curve.total_impulse();  // kg per N s
  double k = 0.5 * kAir.density * std::numbers::pi * kDiameter * kDiameter / 4 * kCd;  // kg/m
  traj::Vec3 d = direction();
  long* evals = nullptr;  // counts the evaluations when set
  void operator()(const OdeState& s, OdeState& dx, double t) const {
    if (evals) ++*evals;
    const double vx = s[3], vy = s[4], vz = s[5], m = s[6];
    const double v = std::sqrt(vx * vx + vy * vy + vz * vz);
    const double q = k * v;
    double fx = -q * vx, fy = -q * vy, fz = -q * vz;
    const double thrust = curve->at(t);
    if (thrust > 0.0) {
      const double u = vx * d.x() + vy * d.y() + vz * d.z();
      double ax = d.x(), ay = d.y(), az = d.z();
      if (u > 0.0) {
        const double s = std::min(1.0, u / 15.0);
        const double w = s * s * s * (10.0 + s * (6.0 * s - 15.0));
        ax += w * (vx / v - ax);
        ay += w * (vy / v - ay);
        az += w * (vz / v - az);
        const double n = std::sqrt(ax * ax + ay * ay + az * az);
        ax /= n;
        ay /= n;
        az /= n;
      }
      fx += thrust * ax;
      fy += thrust * ay;
      fz += thrust * az;
    }
    dx[0] = vx;
    dx[1] = vy;
    dx[2] = vz;
    dx[3] = fx / m;
    dx[4] = fy / m - kG;
    dx[5] = fz / m;
    dx[6] = -burn * thrust;
  }
};

// The burn, one curve segment at a time (a controlled dopri5 clipped to end
// on each point, its step size carried over), then the coast to impact.
inline odeint_bench::Impact odeint_impact(double tol, long* evals = nullptr) {
  namespace odeint = boost::numeric::odeint;
  OdeRocket sys;
  sys.evals = evals;
  const traj::Vec3 v0 = kSpeed * direction();
  OdeState x{0, 0, 0, v0.x(), v0.y(), v0.z(), launch_mass()};
  auto stepper = odeint::make_controlled(tol, tol, odeint::runge_kutta_dopri5<OdeState>());
  double t = 0.0, dt = 1e-4;
  long steps = 0;
  const std::vector<double>& points = sys.curve->time;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double end = points[i];
    stepper.reset();  // a kink at each point: no first-same-as-last across it
    while (t < end) {
      const bool clipped = t + dt >= end;
      double h = clipped ? end - t : dt;
      if (stepper.try_step(sys, x, t, h) == odeint::success) {
        ++steps;
        if (clipped) t = end;  // exactly on the point (t + (end - t) may round off it)
        if (!clipped || h > dt) dt = h;  // the grown step, unless the clip made it small
      } else {
        dt = h;  // shrunk
      }
    }
  }
  return odeint_bench::dense_to_impact(sys, x, t, dt, tol, steps);
}

}  // namespace rocket
