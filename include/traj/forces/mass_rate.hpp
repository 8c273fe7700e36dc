#pragma once
// Mass taken in or expelled with zero absolute velocity (the book's
// "Variable Mass", first case, e.g. a drop gathering still mist or a body
// shedding mass that is left at rest): sum F = d(mv)/dt, so
//   m dv/dt = sum F - (dm/dt) v.
// Distinct from a rocket, whose mass leaves at a relative velocity u and so
// pushes it (thrust.hpp). The rate is constant until `duration`.
#include "traj/vec.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

struct MassRateDef {
  double rate = 0.0;      // kg/s, dm/dt: > 0 gathers mass, < 0 sheds it
  double duration = 0.0;  // s, > 0; the mass stays constant afterwards
};

}  // namespace traj
