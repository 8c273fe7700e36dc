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
// A rocket is a stack of stages (RocketDef::stages, bottom up; a rocket with
// one motor is one stage): each burns in turn, the next igniting its
// ignition_delay after the previous one's burnout, when the spent stage
// separates and takes its dropped_mass with it.
// The definitions only; the thrust model and the launch guide (the pad and
// the rail) are the core's (src/core/forces/thrust.hpp).
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "traj/vec.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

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

// One stage of a rocket: its motor, the propellant it burns, and what it
// leaves behind when it separates. A rocket with one motor is one stage.
struct StageDef {
  Motor motor;
  double propellant_mass = 0.0;  // kg, burned by the stage's burnout
  double ignition_delay = 0.0;   // s after the previous stage's burnout (the first stage ignites at t = 0)
  double dropped_mass = 0.0;     // kg left behind at separation: its dry mass, motor case, unburned propellant (not the last stage's)
  std::string motor_name;        // for the summary ("" for a constant burn)
};

// A stage of `motor` burning `propellant_mass` kg, ignited at once, dropping nothing.
inline StageDef make_stage(Motor motor, double propellant_mass) {
  StageDef s;
  s.motor = std::move(motor);
  s.propellant_mass = propellant_mass;
  return s;
}

// A stage's times on the flight clock (t = 0 at launch).
struct StageClock {
  double ignition = 0.0;  // s, the previous stage separates here (the spent stage drops at the upper stage's ignition)
  double burnout = 0.0;   // s, ignition + the motor's burn time
};

struct RocketDef {
  std::vector<StageDef> stages;  // from the bottom up; at least one
  double rail_length = 0.0;      // m, guided along the launch direction for this distance (0 = no rail)
  bool wait_for_liftoff = true;  // launched at rest: held on the pad until thrust exceeds the weight component along d
  std::optional<double> ejection_delay;  // s after the last stage's burnout: the ejection charge (the 5 of a C6-5)
  bool track_spent_stages = false;       // fly each dropped stage on to the ground (Summary::rocket->spent_stages)
};

double burn_time(const Motor& m);      // s
double total_impulse(const Motor& m);  // N s

// Each stage's ignition and burnout, bottom up: stage 1 ignites at 0, stage
// i + 1 at stage i's burnout + its ignition_delay.
std::vector<StageClock> stage_clock(const RocketDef& r);
double last_burnout_time(const RocketDef& r);  // s, the last stage's burnout
double total_impulse(const RocketDef& r);      // N s, all stages
double total_propellant(const RocketDef& r);   // kg, all stages
// The mass after the last stage's burnout, from the launch mass m0 (kg): m0
// less every stage's propellant and every spent stage's dropped mass.
double burnout_mass(const RocketDef& r, double m0);

inline constexpr double kNever = std::numeric_limits<double>::infinity();

}  // namespace traj
