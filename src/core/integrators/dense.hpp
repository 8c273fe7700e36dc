#pragma once
// Dense output over one accepted step, in Hairer's nested form
//   x(t0 + th h) = r[0] + th (r[1] + (1-th) (r[2] + th (r[3] + (1-th) (r[4] + ...))))
// with the factors th and 1-th alternating, over n = 4..8 coefficients:
//   n = 4  cubic Hermite through (x0, f0) and (x1, f1),
//   n = 5  Dormand-Prince 5(4)'s fourth-order continuous extension,
//   n = 8  DOP853's seventh-order continuous extension
// (any other n is treated as 8: the unused coefficients must then be zero).
#include <array>
#include <type_traits>
#include <utility>

#include "traj/vec.hpp"

namespace traj {

namespace detail {
// c(0) + th (c(1) + (1-th) (c(2) + ...)) over N coefficients, unrolled.
template <int N, class Coeff>
auto nested(double th, Coeff c) {
  const double th1 = 1.0 - th;
  std::decay_t<decltype(c(0))> acc = c(N - 1);
  for (int k = N - 2; k >= 0; --k) acc = c(k) + (k % 2 == 0 ? th : th1) * acc;
  return acc;
}

// The same and its derivative with respect to th, for scalar coefficients.
template <int N, class Coeff>
std::pair<double, double> nested_with_slope(double th, Coeff c) {
  const double th1 = 1.0 - th;
  double acc = c(N - 1), slope = 0.0;
  for (int k = N - 2; k >= 0; --k) {
    const bool even = k % 2 == 0;
    slope = (even ? acc : -acc) + (even ? th : th1) * slope;
    acc = c(k) + (even ? th : th1) * acc;
  }
  return {acc, slope};
}
}  // namespace detail

struct DenseSegment {
  static constexpr int kMaxCoeffs = 8;

  double t0 = 0.0;  // s
  double h = 0.0;   // s
  int n = 0;        // coefficients in use, r[0..n)
  std::array<StateVec, kMaxCoeffs> r;

  double t1() const { return t0 + h; }

  StateVec at(double t) const {
    const double th = (t - t0) / h;
    switch (n) {
      case 4: return detail::nested<4>(th, [&](int k) -> const StateVec& { return r[k]; });
      case 5: return detail::nested<5>(th, [&](int k) -> const StateVec& { return r[k]; });
      default: return detail::nested<8>(th, [&](int k) -> const StateVec& { return r[k]; });
    }
  }

  // One component only (cheaper for event functions).
  double at(double t, int i) const {
    const double th = (t - t0) / h;
    switch (n) {
      case 4: return detail::nested<4>(th, [&](int k) { return r[k][i]; });
      case 5: return detail::nested<5>(th, [&](int k) { return r[k][i]; });
      default: return detail::nested<8>(th, [&](int k) { return r[k][i]; });
    }
  }

  // Component i and its time derivative d/dt at t (for Newton's method on events).
  std::pair<double, double> at_with_slope(double t, int i) const {
    const double th = (t - t0) / h;
    auto c = [&](int k) { return r[k][i]; };
    std::pair<double, double> v;
    switch (n) {
      case 4: v = detail::nested_with_slope<4>(th, c); break;
      case 5: v = detail::nested_with_slope<5>(th, c); break;
      default: v = detail::nested_with_slope<8>(th, c); break;
    }
    v.second /= h;
    return v;
  }

  // The first four coefficients shared by every form: the cubic Hermite
  // through the step's end points and end derivatives.
  void set_hermite(double t0_, double h_, const StateVec& x0, const StateVec& f0, const StateVec& x1,
                   const StateVec& f1) {
    t0 = t0_;
    h = h_;
    n = 4;
    r[0] = x0;
    r[1] = x1 - x0;
    r[2] = h * f0 - r[1];
    r[3] = r[1] - h * f1 - r[2];
  }

  static DenseSegment hermite(double t0, double h, const StateVec& x0, const StateVec& f0,
                              const StateVec& x1, const StateVec& f1) {
    DenseSegment d;
    d.set_hermite(t0, h, x0, f0, x1, f1);
    return d;
  }

};

}  // namespace traj
