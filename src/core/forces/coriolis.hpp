#pragma once
// The Coriolis acceleration of the rotating Earth (definition and frame:
// include/traj/forces/coriolis.hpp). Private to the core.
#include "forces/force.hpp"
#include "traj/forces/coriolis.hpp"
#include "traj/result.hpp"

namespace traj {

// a = -2 Omega x v, independent of the mass; v is the velocity relative to
// the ground (the rotating frame), not to the air.
struct CoriolisForce {
  Vec3 two_omega;  // rad/s, 2 Omega in traj's frame
  explicit CoriolisForce(const EarthDef& e) : two_omega(2.0 * earth_rotation_vector(e)) {}
  void apply(const ForceInputs& in, ForceSum& sum, Diagnostics*) const {
    const Vec3& w = two_omega;
    const Vec3& v = in.v;
    sum.acceleration -= Vec3(w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2], w[0] * v[1] - w[1] * v[0]);
  }
};

}  // namespace traj
