#pragma once
// The Coriolis acceleration of the rotating Earth (definition and frame:
// include/traj/forces/coriolis.hpp), written once over the number type
// (number.hpp). Private to the core.
#include "forces/force.hpp"
#include "number.hpp"
#include "traj/forces/coriolis.hpp"
#include "traj/result.hpp"

namespace traj {

// a = -2 Omega x v, independent of the mass; v is the velocity relative to
// the ground (the rotating frame), not to the air.
template <class T>
class CoriolisForceT {
 public:
  CoriolisForceT() = default;
  explicit CoriolisForceT(const EarthDef& e) : two_omega_(2.0 * earth_rotation_vector(e)) {}

  void set_lane(int l, const CoriolisForceT<double>& one)
    requires kIsLanes<T>
  {
    two_omega_.set_lane(l, one.two_omega_);
  }
  bool same_kind(const CoriolisForceT<double>&) const { return true; }

  using Lane = CoriolisForceT<Lanes>;  // in SIMD lanes: this formula over Lanes

  void apply(const ForceInputsT<T>& in, ForceSumT<T>& sum, Diagnostics*) const {
    const Vec3Of<T>& w = two_omega_;
    const Vec3Of<T>& v = in.v;
    sum.acceleration -= Vec3Of<T>(w[1] * v[2] - w[2] * v[1], w[2] * v[0] - w[0] * v[2], w[0] * v[1] - w[1] * v[0]);
  }

 private:
  template <class>
  friend class CoriolisForceT;
  Vec3Of<T> two_omega_{};  // rad/s, 2 Omega in traj's frame
};
using CoriolisForce = CoriolisForceT<double>;

}  // namespace traj
