#pragma once
// Recovery devices (parachutes, streamers, a skydiver's canopy): drag
// 1/2 rho |v_rel| v_rel C_D A added to the body's with the same relative
// wind once deployed, ramped linearly from 0 over the inflation time (or
// taking over from the body drag, which ramps down over the same time).
// A device deploys on an event located inside the step (apogee, a descending
// altitude), at the ejection (burnout + the rocket's delay) or at a time,
// each plus an optional delay. The definitions only; the force model and its
// deployment state are the core's (src/core/forces/recovery.hpp).
#include <string>
#include <vector>

#include "traj/api.hpp"

namespace traj TRAJ_API {

enum class DeployKind { apogee, ejection, altitude, time };

struct RecoveryDevice {
  std::string name;
  double cd_area = 0.0;         // m^2, C_D * A, > 0
  DeployKind kind = DeployKind::apogee;
  double altitude = 0.0;        // m, kind altitude: deploys descending through it
  double time = 0.0;            // s, kind time
  double delay = 0.0;           // s, >= 0, after the trigger
  double inflation_time = 0.0;  // s, >= 0, linear ramp of the drag
  bool replaces_body_drag = false;
};

}  // namespace traj
