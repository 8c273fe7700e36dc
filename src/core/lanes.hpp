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

struct Lanes {
  using V = double __attribute__((vector_size(kLanes * sizeof(double))));
  using M = long __attribute__((vector_size(kLanes * sizeof(long))));  // comparison masks: -1 true, 0 false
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
