#pragma once
// The number types the force models and the right-hand side are written
// over, once: double (one trajectory: System) or Lanes (kLanes trajectories
// in SIMD lanes: LaneSystem, src/core/ensemble.cpp). Each function has one
// name for both; for double it is the very operation the one-trajectory code
// uses, so a model written over T computes in each lane the bits it computes
// alone. Private to the core.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include <Eigen/Geometry>

#include "lanes.hpp"
#include "traj/vec.hpp"

namespace traj {

template <class T>
inline constexpr bool kIsLanes = std::is_same_v<T, Lanes>;

template <class T>
struct NumberTraits;
template <>
struct NumberTraits<double> {
  using Vec = Vec3;
  using State = StateVec;
  using Mask = bool;
};
template <>
struct NumberTraits<Lanes> {
  using Vec = LaneVec3;
  using State = LaneState;
  using Mask = Lanes::M;  // -1 true, 0 false, per lane
};
template <class T>
using Vec3Of = typename NumberTraits<T>::Vec;
template <class T>
using StateOf = typename NumberTraits<T>::State;
template <class T>
using MaskOf = typename NumberTraits<T>::Mask;

// One trajectory.
inline double select(bool m, double a, double b) { return m ? a : b; }
inline double abs_of(double a) { return std::fabs(a); }
inline double sqrt_of(double a) { return std::sqrt(a); }
inline double exp_of(double a) { return std::exp(a); }
inline double min_of(double a, double b) { return std::min(a, b); }
inline bool isinf_of(double a) { return std::isinf(a); }
inline bool both(bool a, bool b) { return a && b; }
inline double dot_of(const Vec3& a, const Vec3& b) { return a.dot(b); }
inline double norm_of(const Vec3& a) { return a.norm(); }
inline Vec3 cross_of(const Vec3& a, const Vec3& b) { return a.cross(b); }
inline void add_where(bool m, Vec3& acc, const Vec3& x) {
  if (m) acc += x;
}
inline void add_where(bool m, double& acc, double x) {
  if (m) acc += x;
}

// kLanes trajectories: lane by lane the same operations in the same order
// (Eigen's dot, norm and cross on a Vec3 are these sums, as ensemble_test holds).
inline Lanes abs_of(Lanes a) { return lane_abs(a); }
inline Lanes sqrt_of(Lanes a) { return lane_sqrt(a); }
inline Lanes exp_of(Lanes a) { return lane_exp(a); }
inline Lanes min_of(Lanes a, Lanes b) { return lane_min(a, b); }
inline Lanes::M isinf_of(Lanes a) { return lane_abs(a) == Lanes(__builtin_inf()); }
inline Lanes::M both(Lanes::M a, Lanes::M b) { return a & b; }
inline Lanes dot_of(const LaneVec3& a, const LaneVec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Lanes norm_of(const LaneVec3& a) { return lane_sqrt(dot_of(a, a)); }
inline LaneVec3 cross_of(const LaneVec3& a, const LaneVec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline void add_where(Lanes::M m, LaneVec3& acc, const LaneVec3& x) {
  for (int i = 0; i < 3; ++i) acc[i] += select(m, x[i], Lanes(0.0));
}
inline void add_where(Lanes::M m, Lanes& acc, Lanes x) { acc += select(m, x, Lanes(0.0)); }

// Lane l of x (for one trajectory, x itself).
inline double lane_of(double x, int) { return x; }
inline double lane_of(Lanes x, int l) { return x[l]; }

// f(l) for each lane l: a value no formula gives in lanes (a table lookup, a
// curve) computed lane by lane; for one trajectory, f(0).
template <class T, class F>
T lanewise(F&& f) {
  if constexpr (kIsLanes<T>) {
    Lanes r;
    for (int l = 0; l < kLanes; ++l) r.set(l, f(l));
    return r;
  } else {
    return f(0);
  }
}

// The part of a model's definition that is no number (a C_D table, a thrust
// curve, the device list): one trajectory owns it; kLanes trajectories point
// to each lane's owner (LaneSystem keeps the owners alive).
template <class T, class X>
struct PerTrajectory;
template <class X>
struct PerTrajectory<double, X> {
  X value;
  const X& at(int) const { return value; }
};
template <class X>
struct PerTrajectory<Lanes, X> {
  const X* lanes[kLanes] = {};
  const X& at(int l) const { return *lanes[l]; }
  void set_lane(int l, const PerTrajectory<double, X>& one) { lanes[l] = &one.value; }
};

// An overload set for std::visit: a visit that misses an alternative does not compile.
template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

}  // namespace traj
