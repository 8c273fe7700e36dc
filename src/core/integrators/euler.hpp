#pragma once
// Explicit (forward) Euler, fixed step: first order, the book's samples' method.
#include "traj/vec.hpp"

namespace traj {

struct Euler {
  static constexpr const char* kDescription = "explicit Euler, 1st order, fixed step";
  static constexpr int kStages = 0;  // only k1 = f(t, x), shared with the previous step's end

  template <class Sys>
  StateVec step(const Sys&, double, const StateVec& x, const StateVec& k1, double h) const {
    return x + h * k1;
  }
};

}  // namespace traj
