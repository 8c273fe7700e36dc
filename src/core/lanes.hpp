#pragma once
// SIMD lanes for ensembles: a pack of kLanes doubles, one per trajectory,
// with elementwise arithmetic (GCC vector extensions: the compiler emits
// AVX-512, AVX2 or SSE2 instructions for the target each function is built
// for, so one source serves every clone in ensemble.cpp), and a state of
// eight such packs (LaneState) with the operators the steppers use on
// StateVec. Private to the core.
#include <cmath>
#include <cstddef>

#include "traj/vec.hpp"

namespace traj {

inline constexpr int kLanes = 8;

// Aligned to their size in every clone: the baseline build would give them
// 16 bytes (its widest vector), but the AVX2 and AVX-512 clones load them
// with instructions that need 32 and 64; the models in a LaneSystem live on
// the heap, where only the type's own alignment holds.
struct alignas(64) Lanes {
  using V = double __attribute__((vector_size(kLanes * sizeof(double)), aligned(64)));
  using M = long __attribute__((vector_size(kLanes * sizeof(long)), aligned(64)));  // comparison masks: -1 true, 0 false
  V v;

  Lanes() = default;
  constexpr Lanes(V x) : v(x) {}
  Lanes(double x) : v(V{} + x) {}  // NOLINT: a scalar broadcasts, as in the steppers' formulas

  double operator[](int i) const { return v[i]; }
  void set(int i, double x) { v[i] = x; }

  friend Lanes operator+(Lanes a, Lanes b) { return a.v + b.v; }
  friend Lanes operator-(Lanes a, Lanes b) { return a.v - b.v; }
  friend Lanes operator*(Lanes a, Lanes b) { return a.v * b.v; }
  friend Lanes operator/(Lanes a, Lanes b) { return a.v / b.v; }
  friend Lanes operator-(Lanes a) { return -a.v; }
  friend Lanes operator*(double a, Lanes b) { return a * b.v; }
  friend Lanes operator*(Lanes a, double b) { return a.v * b; }
  friend Lanes operator+(Lanes a, double b) { return a.v + b; }
  friend Lanes operator-(Lanes a, double b) { return a.v - b; }
  Lanes& operator+=(Lanes b) {
    v += b.v;
    return *this;
  }
  Lanes& operator-=(Lanes b) {
    v -= b.v;
    return *this;
  }
};

// Lane-wise select, comparisons and functions.
inline Lanes::M operator>(Lanes a, Lanes b) { return a.v > b.v; }
inline Lanes::M operator<(Lanes a, Lanes b) { return a.v < b.v; }
inline Lanes::M operator<=(Lanes a, Lanes b) { return a.v <= b.v; }
inline Lanes::M operator>=(Lanes a, Lanes b) { return a.v >= b.v; }
inline Lanes::M operator==(Lanes a, Lanes b) { return a.v == b.v; }
inline Lanes::M operator!=(Lanes a, Lanes b) { return a.v != b.v; }
inline Lanes select(Lanes::M m, Lanes a, Lanes b) { return m ? a.v : b.v; }
inline Lanes lane_abs(Lanes a) { return select(a.v < 0.0, -a.v, a.v); }
inline Lanes lane_max(Lanes a, Lanes b) { return select(a.v < b.v, b, a); }  // std::max(a, b) lane-wise
inline Lanes lane_min(Lanes a, Lanes b) { return select(b.v < a.v, b, a); }  // std::min(a, b) lane-wise
inline Lanes lane_sqrt(Lanes a) {
  Lanes r;
  for (int i = 0; i < kLanes; ++i) r.v[i] = __builtin_sqrt(a.v[i]);
  return r;
}
inline Lanes lane_exp(Lanes a) {
  Lanes r;
  for (int i = 0; i < kLanes; ++i) r.v[i] = std::exp(a.v[i]);
  return r;
}

// A 3-vector of lanes (position, velocity, a force): component i of every lane in c[i],
// with the arithmetic the force models use on Vec3.
struct LaneVec3 {
  Lanes c[3];

  LaneVec3() = default;
  LaneVec3(Lanes x, Lanes y, Lanes z) : c{x, y, z} {}
  static LaneVec3 zero() { return LaneVec3(0.0, 0.0, 0.0); }
  Lanes& operator[](int i) { return c[i]; }
  const Lanes& operator[](int i) const { return c[i]; }

  Vec3 lane(int l) const { return Vec3(c[0][l], c[1][l], c[2][l]); }
  void set_lane(int l, const Vec3& v) {
    for (int i = 0; i < 3; ++i) c[i].set(l, v[i]);
  }
  LaneVec3& operator+=(const LaneVec3& b) {
    for (int i = 0; i < 3; ++i) c[i] += b.c[i];
    return *this;
  }
  LaneVec3& operator-=(const LaneVec3& b) {
    for (int i = 0; i < 3; ++i) c[i] -= b.c[i];
    return *this;
  }
  friend LaneVec3 operator+(const LaneVec3& a, const LaneVec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
  friend LaneVec3 operator-(const LaneVec3& a, const LaneVec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
  friend LaneVec3 operator*(Lanes k, const LaneVec3& a) { return {k * a[0], k * a[1], k * a[2]}; }
  friend LaneVec3 operator*(double k, const LaneVec3& a) { return {k * a[0], k * a[1], k * a[2]}; }
};

// The integrated state of kLanes trajectories: component i of every lane in c[i].
struct LaneState {
  Lanes c[8];

  Lanes& operator[](int i) { return c[i]; }
  const Lanes& operator[](int i) const { return c[i]; }

  StateVec lane(int l) const {
    StateVec s;
    for (int i = 0; i < 8; ++i) s[i] = c[i][l];
    return s;
  }
  void set_lane(int l, const StateVec& s) {
    for (int i = 0; i < 8; ++i) c[i].set(l, s[i]);
  }
};

#define TRAJ_LANE_STATE_OP(EXPR)      \
  LaneState r;                        \
  for (int i = 0; i < 8; ++i) r.c[i] = EXPR; \
  return r
inline LaneState operator+(const LaneState& a, const LaneState& b) { TRAJ_LANE_STATE_OP(a.c[i] + b.c[i]); }
inline LaneState operator-(const LaneState& a, const LaneState& b) { TRAJ_LANE_STATE_OP(a.c[i] - b.c[i]); }
inline LaneState operator*(Lanes h, const LaneState& a) { TRAJ_LANE_STATE_OP(h * a.c[i]); }
inline LaneState operator*(double k, const LaneState& a) { TRAJ_LANE_STATE_OP(k * a.c[i]); }
#undef TRAJ_LANE_STATE_OP

}  // namespace traj
