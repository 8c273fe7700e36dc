#pragma once
// A fixed-step scheme (rk4, euler) in the stepper interface of the driver
// (src/core/driver.hpp), so one loop serves every method: every step is
// accepted (error norm 0, NaN when the derivative at its end is not finite),
// and the dense output is the cubic Hermite through the step's end points and
// end derivatives, which costs no evaluation. The end derivative is also the
// next step's first stage (first same as last).
#include <limits>

#include "integrators/dense.hpp"
#include "integrators/step_control.hpp"
#include "traj/vec.hpp"

namespace traj {

// Scheme: kDescription, kStages (evaluations besides k1 = f(t, x)), and
// step(f, t, x, k1, h) -> x1.
template <class Scheme>
struct FixedStep {
  static constexpr const char* kDescription = Scheme::kDescription;
  static constexpr bool kAdaptive = false;
  static constexpr int kEvalsPerStep = Scheme::kStages + 1;  // the stages and f(t + h, x1); k1 is the previous one
  static constexpr int kDenseEvals = 0;                      // the Hermite reuses k1 and f(t + h, x1)

  template <class Sys>
  double attempt(const Sys& f, double t, const StateVec& x, const StateVec& k1, double h, StateVec& x1,
                 StateVec& k_end, const StepControl&) {
    x1 = scheme_.step(f, t, x, k1, h);
    k_end = f(t + h, x1);
    k0_ = &k1;
    k1_ = &k_end;
    return k_end.allFinite() ? 0.0 : std::numeric_limits<double>::quiet_NaN();
  }

  // The driver calls this only for the step just attempted, while its k1 and
  // k_end still hold that step's end derivatives (they are not copied).
  template <class Sys>
  void dense(const Sys&, double t, double h, const StateVec& x, const StateVec& x1, DenseSegment& d) const {
    d.set_hermite(t, h, x, *k0_, x1, *k1_);
  }

  // Unused by a fixed-step method (the driver steps by solver.dt), present for the common interface.
  static StepControl control(double rtol, double atol) {
    StepControl c;
    c.rtol = rtol;
    c.atol = atol;
    return c;
  }

 private:
  Scheme scheme_;
  const StateVec* k0_ = nullptr;  // the derivatives at the ends of the last step (the driver's)
  const StateVec* k1_ = nullptr;
};

}  // namespace traj
