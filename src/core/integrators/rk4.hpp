#pragma once
// Classical fourth-order Runge-Kutta, fixed step.
#include "traj/vec.hpp"

namespace traj {

struct Rk4 {
  static constexpr const char* kDescription = "classical Runge-Kutta, 4th order, fixed step";
  static constexpr int kStages = 3;  // besides k1 = f(t, x), shared with the previous step's end

  template <class Sys>
  StateVec step(const Sys& f, double t, const StateVec& x, const StateVec& k1, double h) const {
    const StateVec k2 = f(t + 0.5 * h, StateVec(x + 0.5 * h * k1));
    const StateVec k3 = f(t + 0.5 * h, StateVec(x + 0.5 * h * k2));
    const StateVec k4 = f(t + h, StateVec(x + h * k3));
    return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
};

}  // namespace traj
