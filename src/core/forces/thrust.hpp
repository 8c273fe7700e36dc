#pragma once
// The thrust model and the launch guide (definitions: include/traj/forces/thrust.hpp).
// Private to the core.
#include <vector>

#include "event_def.hpp"
#include "forces/force.hpp"
#include "traj/forces/thrust.hpp"
#include "traj/result.hpp"
#include "traj/vec.hpp"

namespace traj {

// Propellant a stage has burned t after its ignition (kg).
double propellant_burned(const StageDef& s, double t);

// The first time the rocket can leave the pad on its first stage: thrust >
// m(t) g d_y (the weight component along the launch direction). 0 when it can
// at ignition, infinity when it never can before that stage's burnout. Needs
// the launch mass m0 (kg).
double liftoff_time(const StageDef& first, double m0, double gravity, const Vec3& direction);

// The burning stage's thrust along the rocket's attitude (attitude()); mass
// falls at its burn rate. Between
// a burnout and the next ignition nothing burns. (The mass a spent stage
// takes with it at separation is a jump of the state: the tracker's.)
class ThrustForce {
 public:
  ThrustForce(RocketDef def, const Vec3& origin, const Vec3& direction);
  void apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const;
  using Lane = ByLane<ThrustForce>;  // in SIMD lanes: lane by lane
  const RocketDef& def() const { return def_; }
  const std::vector<StageClock>& clock() const { return clock_; }
  // The unit vector the rocket points along (docs/physics.md "Rocket
  // attitude"): the launch direction d on the pad and the rail; off it, a
  // stable rocket weathercocks into the air-relative velocity v_rel, fully
  // from kWeathercockSpeed (thrust.cpp) and turning smoothly from d toward it below;
  // d again while v_rel . d <= 0 (still, or falling back).
  Vec3 attitude(const ForceInputs& in) const;

 private:
  RocketDef def_;
  Vec3 origin_;     // m, launch point (the foot of the rail)
  Vec3 direction_;  // unit launch direction
  std::vector<StageClock> clock_;
};

// The pad and the rail, applied to dx/dt after all forces are summed. It
// holds the rocket on the pad until thrust exceeds weight (optional) and
// constrains it to the launch direction along the rail, until it leaves it:
// a rocket coming down near the pad is not put back on the rail.
struct LaunchGuide {
  Vec3 origin = Vec3::Zero();  // m, launch point
  Vec3 direction = Vec3::UnitY();
  double rail_length = 0.0;    // m
  double liftoff = 0.0;        // s, held (dx/dt = 0 for position and velocity) before this
  bool on_rail(const Vec3& r) const { return (r - origin).dot(direction) < rail_length; }
  // left_rail: s, the rail exit once located (the flight's mode, FlightMode::left_rail).
  void constrain(double t, const Vec3& r, double left_rail, Vec3& accel, Vec3& vel_rate) const;
};

// The rocket's summary at launch: totals, stage 1 ignited, the liftoff time.
RocketSummary rocket_summary(const RocketDef& def, const LaunchGuide* guide, const StateVec& x0);

// The rocket's events (event_def.hpp): leaving the rail (a mode change),
// liftoff, each stage's burnout, separation (a jump: the stage's dropped
// mass) and the next one's ignition, the ejection (kNever: none). A first
// stage that burns out on the pad ends the run (no_liftoff).
std::vector<EventDef> rocket_events(const RocketDef& def, const LaunchGuide* guide, double ejection);

}  // namespace traj
