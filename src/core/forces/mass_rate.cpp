#include "forces/mass_rate.hpp"

namespace traj {

void MassRateForce::apply(const ForceInputs& in, ForceSum& sum, Diagnostics*) const {
  if (!(in.t < def.duration || (in.left && in.t == def.duration))) return;
  // d(mv)/dt = F: the gathered (or shed) mass is at rest, so it costs (or gives) momentum -dm/dt v.
  sum.mass_rate += def.rate;
  sum.force -= def.rate * in.v;
}

}  // namespace traj
