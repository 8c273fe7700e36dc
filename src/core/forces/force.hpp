#pragma once
// What every force model reads at one evaluation and what it adds to. The
// models receive this snapshot; they never look up the atmosphere or the
// wind themselves (JSBSim's Inputs pattern). Private to the core.
#include "traj/atmosphere.hpp"
#include "traj/vec.hpp"

namespace traj {

struct ForceInputs {
  double t;          // s
  Vec3 r;            // m
  Vec3 v;            // m/s, inertial velocity
  Vec3 v_rel;        // m/s, velocity relative to the air
  double speed_rel;  // m/s, |v_rel|
  double mass;       // kg
  AirState air;
  bool left = false; // evaluate the left limit at a breakpoint (e.g. thrust just before burnout)
};

// What the models add up to.
struct ForceSum {
  Vec3 force = Vec3::Zero();  // N
  Vec3 drag = Vec3::Zero();   // N, the body's drag (any model): scaled by DragDef::cd_scale once summed
  Vec3 acceleration = Vec3::Zero();  // m/s^2, independent of the mass (Coriolis)
  double mass_rate = 0.0;     // kg/s, dm/dt
};

}  // namespace traj
