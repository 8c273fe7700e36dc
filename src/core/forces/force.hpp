#pragma once
// What every force model reads at one evaluation and what it adds to, for
// one trajectory (T = double) or kLanes of them (T = Lanes; number.hpp). The
// models receive this snapshot; they never look up the atmosphere or the
// wind themselves (JSBSim's Inputs pattern). Private to the core.
#include "mode.hpp"
#include "number.hpp"
#include "traj/result.hpp"
#include "traj/atmosphere.hpp"
#include "traj/vec.hpp"

namespace traj {

// The air of kLanes trajectories (AirState's fields, lane by lane).
struct LaneAir {
  Lanes density, viscosity, temperature, pressure, speed_of_sound;
  Lanes kinematic_viscosity() const { return viscosity / density; }
  AirState lane(int l) const {
    AirState a;
    a.density = density[l];
    a.viscosity = viscosity[l];
    a.temperature = temperature[l];
    a.pressure = pressure[l];
    a.speed_of_sound = speed_of_sound[l];
    return a;
  }
  void set_lane(int l, const AirState& a) {
    density.set(l, a.density);
    viscosity.set(l, a.viscosity);
    temperature.set(l, a.temperature);
    pressure.set(l, a.pressure);
    speed_of_sound.set(l, a.speed_of_sound);
  }
};
template <class T>
using AirOf = std::conditional_t<kIsLanes<T>, LaneAir, AirState>;

template <class T>
struct ForceInputsT {
  T t;                // s
  Vec3Of<T> r;        // m
  Vec3Of<T> v;        // m/s, inertial velocity
  Vec3Of<T> v_rel;    // m/s, velocity relative to the air
  T speed_rel;        // m/s, |v_rel|
  T mass;             // kg
  AirOf<T> air;
  MaskOf<T> left{};   // evaluate the left limit at a breakpoint (e.g. thrust just before burnout)
  ModeRefOf<T> mode{};  // the flight's mode (mode.hpp), each lane's in lanes; never null in an evaluation

  // One lane's inputs (T = Lanes), for a model evaluated lane by lane.
  ForceInputsT<double> lane(int l) const
    requires kIsLanes<T>
  {
    ForceInputsT<double> in;
    in.t = t[l];
    in.r = r.lane(l);
    in.v = v.lane(l);
    in.v_rel = v_rel.lane(l);
    in.speed_rel = speed_rel[l];
    in.mass = mass[l];
    in.air = air.lane(l);
    in.left = left[l] != 0;
    in.mode = mode[l];
    return in;
  }
};
using ForceInputs = ForceInputsT<double>;

// What the models add up to.
template <class T>
struct ForceSumT {
  Vec3Of<T> force = zero_vec();         // N
  Vec3Of<T> drag = zero_vec();          // N, the body's drag (any model): scaled by DragDef::cd_scale once summed
  Vec3Of<T> acceleration = zero_vec();  // m/s^2, independent of the mass (Coriolis)
  T mass_rate = 0.0;                    // kg/s, dm/dt

  static Vec3Of<T> zero_vec() {
    if constexpr (kIsLanes<T>) {
      return LaneVec3::zero();
    } else {
      return Vec3::Zero();
    }
  }
  ForceSumT<double> lane(int l) const
    requires kIsLanes<T>
  {
    ForceSumT<double> s;
    s.force = force.lane(l);
    s.drag = drag.lane(l);
    s.acceleration = acceleration.lane(l);
    s.mass_rate = mass_rate[l];
    return s;
  }
  void set_lane(int l, const ForceSumT<double>& s)
    requires kIsLanes<T>
  {
    force.set_lane(l, s.force);
    drag.set_lane(l, s.drag);
    acceleration.set_lane(l, s.acceleration);
    mass_rate.set(l, s.mass_rate);
  }
};
using ForceSum = ForceSumT<double>;

// How a model that has no formula over lanes runs in them: lane by lane,
// each lane through its own trajectory's model (alive in that trajectory's
// System), on that lane's inputs and running sum, so each lane adds exactly
// what the model adds alone. A model says which way it runs in lanes once,
// as its `Lane` type: MagnusForceT<Lanes>, or ByLane<ThrustForce>.
template <class M>
class ByLane {
 public:
  void set_lane(int l, const M& one) { lanes_[l] = &one; }
  bool same_kind(const M&) const { return true; }
  void apply(const ForceInputsT<Lanes>& in, ForceSumT<Lanes>& sum, Diagnostics*) const {
    for (int l = 0; l < kLanes; ++l) {
      const ForceInputs one = in.lane(l);
      ForceSum s = sum.lane(l);
      lanes_[l]->apply(one, s, nullptr);
      sum.set_lane(l, s);
    }
  }

 private:
  const M* lanes_[kLanes] = {};
};

}  // namespace traj
