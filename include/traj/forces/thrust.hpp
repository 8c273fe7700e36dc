#pragma once
// Rocket thrust and the propellant it burns (the book's "Variable Mass",
// second case: mass expelled at a relative velocity u). The equation of
// motion is m dv/dt = sum F + T, with the thrust T = -(dm/dt) u along the
// flight path and m the current mass (the integrated state's seventh
// component). Two motors:
//   ConstantBurn: the book's constant burn rate m' and exhaust speed u,
//                 T = m' u, m = m0 - m' t until the burn time.
//   ThrustCurve:  a measured curve T(t) (RASP .eng / RockSim .rse), linear
//                 between points; propellant falls in proportion to the
//                 impulse delivered (OpenRocket/RocketPy convention), i.e. a
//                 constant effective exhaust speed u_eff = I_total / m_prop.
// The launch guide holds the rocket on the pad until thrust exceeds weight
// (optional) and constrains it to the launch direction along a rail.
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "traj/vec.hpp"

namespace traj {

inline constexpr double kStandardGravity = 9.80665;  // m/s^2, g0 for specific impulse

struct ConstantBurn {
  double burn_rate = 0.0;          // kg/s, m' > 0
  double exhaust_velocity = 0.0;   // m/s, u > 0 (relative to the rocket)
  double burn_time = 0.0;          // s, > 0
  double thrust() const { return burn_rate * exhaust_velocity; }  // N
};

// A piecewise-linear thrust curve starting at t = 0. Thrust is 0 before 0
// and after the last point (burnout). Built only by make_thrust_curve().
struct ThrustCurve {
  std::vector<double> time;     // s, strictly increasing, time[0] == 0
  std::vector<double> thrust;   // N, >= 0
  std::vector<double> impulse;  // N s, cumulative (trapezoid) at each point
  double propellant_mass = 0.0; // kg, burned in proportion to impulse

  double burn_time() const { return time.back(); }
  double total_impulse() const { return impulse.back(); }
  // Thrust at t; at the last point `left` gives the value before burnout.
  double at(double t, bool left = false) const;
  // Impulse delivered by time t (N s).
  double impulse_at(double t) const;
};

// Prepends the implicit (0, 0) point when times[0] > 0 (RASP convention) and
// integrates the cumulative impulse. Preconditions (checked by the parsers):
// times >= 0 strictly increasing, thrust >= 0 and finite, some thrust > 0.
ThrustCurve make_thrust_curve(std::vector<double> times, std::vector<double> thrust, double propellant_mass);

using Motor = std::variant<ConstantBurn, ThrustCurve>;

struct RocketDef {
  Motor motor;
  double propellant_mass = 0.0;  // kg, burned by burnout; < the launch mass
  double rail_length = 0.0;      // m, guided along the launch direction for this distance (0 = no rail)
  bool wait_for_liftoff = true;  // launched at rest: held on the pad until thrust exceeds the weight component along d
  std::string motor_name;        // for the summary ("" for a constant burn)
};

double burn_time(const Motor& m);      // s
double total_impulse(const Motor& m);  // N s
// Propellant burned by time t (kg).
double propellant_burned(const RocketDef& r, double t);

// The first time the rocket can leave the pad: thrust > m(t) g d_y (the weight
// component along the launch direction). 0 when it can at ignition, infinity
// when it never can before burnout. Needs the launch mass m0 (kg).
double liftoff_time(const RocketDef& r, double m0, double gravity, const Vec3& direction);

// Thrust along the velocity while it has a forward component (v . d > 0),
// else (at rest, or falling back before the thrust builds) along the launch
// direction d; mass falls at the burn rate.
struct ForceInputs;
struct ForceSum;
struct Diagnostics;
struct ThrustForce {
  RocketDef def;
  Vec3 direction;  // unit launch direction
  void apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const;
};

// The pad and the rail, applied to dx/dt after all forces are summed.
struct LaunchGuide {
  Vec3 origin = Vec3::Zero();  // m, launch point
  Vec3 direction = Vec3::UnitY();
  double rail_length = 0.0;    // m
  double liftoff = 0.0;        // s, held (dx/dt = 0 for position and velocity) before this
  bool on_rail(const Vec3& r) const { return (r - origin).dot(direction) < rail_length; }
  void constrain(double t, const Vec3& r, Vec3& accel, Vec3& vel_rate) const;
};

inline constexpr double kNever = std::numeric_limits<double>::infinity();

}  // namespace traj
