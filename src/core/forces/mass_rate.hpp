#pragma once
// The mass-rate force model (definition: include/traj/forces/mass_rate.hpp).
// Private to the core.
#include "forces/force.hpp"
#include "traj/forces/mass_rate.hpp"
#include "traj/result.hpp"

namespace traj {

struct MassRateForce {
  MassRateDef def;
  void apply(const ForceInputs& in, ForceSum& sum, Diagnostics* diag) const;
  using Lane = ByLane<MassRateForce>;  // in SIMD lanes: lane by lane
};

}  // namespace traj
