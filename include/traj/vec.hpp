#pragma once
// Vector types used throughout the core. SI units everywhere.
#include <cmath>

#include <Eigen/Core>

#include "traj/api.hpp"

namespace traj TRAJ_API {

using Vec3 = Eigen::Vector3d;

// Integrated state: position (m), velocity (m/s), mass (kg), as one
// fixed-size vector so steppers treat it as a point in R^n. Component 7 is
// padding, always 0: an even size lets Eigen vectorise every stepper
// operation with SSE2 pairs (7 would be scalar), measured ~1.4x on the
// golf benchmark. Error norms use the first kStateDim components only.
constexpr int kStateDim = 7;
using StateVec = Eigen::Matrix<double, 8, 1>;

// The state's components by name, for code generic over the number type (a
// lane pack's state has no Vec3 accessors) and for a single component.
enum StateIndex : int { kPosX = 0, kPosY, kPosZ, kVelX, kVelY, kVelZ, kMass };

inline Vec3 position(const StateVec& s) { return s.segment<3>(0); }
inline Vec3 velocity(const StateVec& s) { return s.segment<3>(3); }
inline double mass(const StateVec& s) { return s[kMass]; }
inline void set_mass(StateVec& s, double m) { s[kMass] = m; }

// |v| of a state, for output: the plain norm wherever its squares stay within
// double's range (every ordinary speed, so bit for bit the same figure), else
// scaled by the largest component, so that a speed of 4e-320 m/s is not 0
// beside its vx, nor 1e200 m/s infinite.
inline double speed_of(const StateVec& s) {
  const Vec3 v = velocity(s);
  const double n = v.norm();
  if (n > 1e-150 && n < 1e150) return n;
  const double m = v.cwiseAbs().maxCoeff();
  if (!(m > 0.0) || !std::isfinite(m)) return n;  // 0, or not a number to scale
  return m * (v / m).norm();
}

inline StateVec make_state(const Vec3& r, const Vec3& v, double m) {
  StateVec s;
  s << r, v, m, 0.0;
  return s;
}

}  // namespace traj
