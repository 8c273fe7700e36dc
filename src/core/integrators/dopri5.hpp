#pragma once
// Dormand-Prince 5(4) (Dormand & Prince 1980; Hairer, Norsett & Wanner,
// Solving ODEs I, II.5): seven stages, first-same-as-last, error estimate of
// order 4, and a fourth-order continuous extension for dense output.
#include "integrators/dense.hpp"
#include "integrators/step_control.hpp"
#include "traj/vec.hpp"

namespace traj {

struct Dopri5 {
  static constexpr const char* kDescription = "Dormand-Prince 5(4), adaptive, FSAL, 4th-order dense output";
  static constexpr bool kAdaptive = true;

  // One trial step of size h from (t, x) with k1 = f(t, x). Writes the
  // fifth-order solution x1, k7 = f(t + h, x1) and the error vector.
  // The stages are kept for dense output of an accepted step.
  template <class Sys>
  void step(const Sys& f, double t, const StateVec& x, const StateVec& k1, double h, StateVec& x1,
            StateVec& k7, StateVec& err) {
    constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561,
                     a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247,
                     a64 = 49.0 / 176, a65 = -5103.0 / 18656;
    constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192,
                     a75 = -2187.0 / 6784, a76 = 11.0 / 84;
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920,
                     e5 = -17253.0 / 339200, e6 = 22.0 / 525, e7 = -1.0 / 40;
    // Stage points as (x + h * older stages) + (h a) * newest stage: only one
    // multiply-add waits for the newest derivative (the stages are a chain).
    k1_ = k1;
    k2_ = f(t + c2 * h, StateVec(x + (h * a21) * k1));
    k3_ = f(t + c3 * h, StateVec((x + (h * a31) * k1) + (h * a32) * k2_));
    k4_ = f(t + c4 * h, StateVec((x + h * (a41 * k1 + a42 * k2_)) + (h * a43) * k3_));
    k5_ = f(t + c5 * h, StateVec((x + h * (a51 * k1 + a52 * k2_ + a53 * k3_)) + (h * a54) * k4_));
    k6_ = f(t + h, StateVec((x + h * (a61 * k1 + a62 * k2_ + a63 * k3_ + a64 * k4_)) + (h * a65) * k5_));
    x1 = (x + h * (a71 * k1 + a73 * k3_ + a74 * k4_ + a75 * k5_)) + (h * a76) * k6_;
    k7 = f(t + h, x1);
    k7_ = k7;
    err = h * (e1 * k1 + e3 * k3_ + e4 * k4_ + e5 * k5_ + e6 * k6_ + e7 * k7);
  }

  // The driver's interface: one trial step, returning its scaled error
  // norm (<= 1 accepts).
  template <class Sys>
  double attempt(const Sys& f, double t, const StateVec& x, const StateVec& k1, double h, StateVec& x1,
                 StateVec& k7, const StepControl& c) {
    step(f, t, x, k1, h, x1, k7, err_);
    return c.norm(err_, x, x1);
  }

  // Dense output of the last step (call after an accepted step(), before the
  // next one). Costs no evaluation; the driver still builds it only for steps
  // that hold an event or an output sample.
  void dense(double t, double h, const StateVec& x, const StateVec& x1, DenseSegment& d) const {
    constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                     d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                     d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    d.set_hermite(t, h, x, k1_, x1, k7_);
    d.n = 5;
    d.r[4] = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
  }

  DenseSegment dense(double t, double h, const StateVec& x, const StateVec& x1) const {
    DenseSegment d;
    dense(t, h, x, x1, d);
    return d;
  }

  // Same, in the interface shared with steppers whose dense output needs the system.
  template <class Sys>
  void dense(const Sys&, double t, double h, const StateVec& x, const StateVec& x1, DenseSegment& d) const {
    dense(t, h, x, x1, d);
  }

  // Step control suited to this pair (Hairer's DOPRI5 defaults).
  static StepControl control(double rtol, double atol) {
    StepControl c;
    c.rtol = rtol;
    c.atol = atol;
    c.order = 5;
    c.beta = 0.04;
    return c;
  }

  static constexpr int kEvalsPerStep = 6;  // k1 comes from the previous step (FSAL)
  static constexpr int kDenseEvals = 0;    // the dense output reuses the stages

 private:
  StateVec k1_, k2_, k3_, k4_, k5_, k6_, k7_, err_;
};

}  // namespace traj
