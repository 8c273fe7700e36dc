#pragma once
// Error control as a value (after Boost.Odeint's controlled steppers):
// tolerances, safety factor and step-change limits, plus the PI step-size
// controller of Hairer, Norsett & Wanner (Solving ODEs I, II.4, beta = 0.04).
#include <algorithm>
#include <cmath>

#include "traj/vec.hpp"

namespace traj {

struct StepControl {
  double rtol = 1e-10;
  double atol = 1e-10;
  double safety = 0.9;
  double fac_min = 0.2;   // smallest allowed h_new / h
  double fac_max = 10.0;  // largest allowed h_new / h
  double fac_max_first = 100.0;  // largest h_new / h after the first step, whose size is only a guess
  double beta = 0.04;     // PI feedback on the previous error
  int order = 5;          // order of the lower-order error estimate + 1

  // Root-mean-square error of `err` scaled by atol + rtol * max(|x0|, |x1|),
  // over the kStateDim physical components (the padding is always 0).
  double norm(const StateVec& err, const StateVec& x0, const StateVec& x1) const {
    const StateVec scale = (x0.cwiseAbs().cwiseMax(x1.cwiseAbs()) * rtol).array() + atol;
    return std::sqrt((err.cwiseQuotient(scale)).squaredNorm() / static_cast<double>(kStateDim));
  }
};

// Proposes the next step after an error estimate; keeps the PI memory.
class PiController {
 public:
  explicit PiController(const StepControl& c) : c_(c), eighth_root_(c.beta == 0.0 && c.order == 8) {}

  // err <= 1 accepts. Returns the next step size (for the retry when rejected).
  // Works in logarithms so a step costs one log and one exp, not two pow;
  // without PI feedback at order 8 (DOP853) err^(1/8) is three square roots.
  double next(double h, double err, bool accepted) {
    if (eighth_root_) {
      const double root = std::sqrt(std::sqrt(std::sqrt(std::max(err, 1e-300))));
      if (accepted) return h / std::clamp(root / c_.safety, 1.0 / grow_limit(), 1.0 / c_.fac_min);
      return h / std::min(1.0 / c_.fac_min, root / c_.safety);
    }
    const double expo = 1.0 / c_.order - 0.75 * c_.beta;
    const double log_err = std::log(std::max(err, 1e-300));
    if (accepted) {
      const double log_fac = expo * log_err - c_.beta * log_err_old_;
      const double fac = std::clamp(std::exp(log_fac) / c_.safety, 1.0 / grow_limit(), 1.0 / c_.fac_min);
      log_err_old_ = std::max(log_err, kLogErrFloor);
      return h / fac;
    }
    return h / std::min(1.0 / c_.fac_min, std::exp(expo * log_err) / c_.safety);
  }

 private:
  // The step-growth limit for this accepted step: the first step's size is a
  // guess (Hairer's starting-step heuristic), often far too small when a
  // component starts at 0 and atol dominates its scale; let the error
  // estimate of that step set the second one.
  double grow_limit() {
    if (!first_) return c_.fac_max;
    first_ = false;
    return std::max(c_.fac_max, c_.fac_max_first);
  }

  StepControl c_;
  bool first_ = true;
  bool eighth_root_;
  static constexpr double kLogErrFloor = -9.210340371976184;  // log(1e-4)
  double log_err_old_ = kLogErrFloor;
};

}  // namespace traj
