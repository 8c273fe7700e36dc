#pragma once
// The one integration loop, for every method (after Boost.Odeint's
// integrate_* functions: a stepper, a system and an observer; the loop knows
// no physics and no output). Private to the core.
//
// A stepper supplies (integrators/dopri5.hpp, dop853.hpp, and fixed_step.hpp
// for rk4 and euler):
//   kAdaptive      whether its error estimate controls the step size
//   kEvalsPerStep  evaluations of the system per attempted step (k1 comes from the previous step)
//   kDenseEvals    extra evaluations to build a step's dense output
//   control(rtol, atol) -> StepControl
//   attempt(f, t, x, k1, h, x1, k_end, ctl) -> the step's scaled error norm:
//       <= 1 accepts, > 1 rejects, non-finite when the step failed;
//       writes x1 = x(t + h) and k_end = f(t + h, x1)
//   dense(f, t, h, x, x1, seg): the dense output of the step just accepted
// A fixed-step method accepts every step (error 0) and steps by solver.dt; its
// dense output is the cubic Hermite through the step's ends.
//
// The observer (tracker.hpp) receives each accepted step with a callable that
// builds its dense output on demand, and places every event inside the step
// on it; it says when the run is over.
#include <algorithm>
#include <cmath>

#include "force_model.hpp"
#include "integrators/dense.hpp"
#include "integrators/step_control.hpp"
#include "traj/problem.hpp"
#include "traj/status.hpp"
#include "traj/vec.hpp"

namespace traj {

namespace driver_detail {

// Hairer's starting step (Solving ODEs I, II.4).
inline double initial_step(const System& f, const StateVec& x0, const StateVec& f0, const StepControl& c) {
  const StateVec sc = (x0.cwiseAbs() * c.rtol).array() + c.atol;
  const double d0 = x0.cwiseQuotient(sc).norm(), d1 = f0.cwiseQuotient(sc).norm();
  double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
  const StateVec x1 = x0 + h0 * f0;
  const double d2 = (f(h0, x1) - f0).cwiseQuotient(sc).norm() / h0;
  const double dm = std::max(d1, d2);
  const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 1.0 / c.order);
  return std::min(100.0 * h0, h1);
}

// The right-hand side for a step ending at `lim`: at (or, by rounding, past)
// lim it is the left limit, so a step ending on burnout still sees the burn.
inline auto left_at(const System& sys, double lim) {
  return [&sys, lim](double t, const StateVec& x) -> StateVec {
    return t >= lim ? sys.left_limit(lim, x) : sys(t, x);
  };
}

// The next time the step must end on: max_time or a breakpoint of the system.
inline double step_limit(const System& sys, const SolverDef& sd, double t) {
  double lim = sd.max_time;
  for (double b : sys.breakpoints())
    if (b > t && b < lim) lim = b;
  return lim;
}

}  // namespace driver_detail

struct DriveCounts {
  long steps = 0;      // accepted steps
  long rhs_evals = 0;  // evaluations of the system
};

// Integrates p from its launch state with Stepper until the observer reports
// the end of the run, or max_time, max_steps, step-size underflow or a
// non-finite state ends it (then observer.finish(why, t, x)).
template <class Stepper, class Observer>
DriveCounts drive(const Problem& p, const System& sys, Observer& observer) {
  using namespace driver_detail;
  const SolverDef& sd = p.solver;
  StepControl ctl = Stepper::control(sd.rtol, sd.atol);
  if (sd.initial_step > 0.0) ctl.fac_max_first = ctl.fac_max;  // the user's first step is not a guess
  PiController pi(ctl);
  Stepper stepper;
  DenseSegment seg;

  double t = 0.0;
  StateVec x = make_state(p.launch.position, p.launch.velocity, p.body.mass);
  StateVec k1 = sys(t, x), x1, k_end;
  long evals = 1, steps = 0;
  double h = sd.dt;
  if constexpr (Stepper::kAdaptive) {
    h = sd.initial_step > 0.0 ? sd.initial_step : initial_step(sys, x, k1, ctl);
    ++evals;  // initial_step's evaluation (also counted for a user's initial_step, as before the loops merged)
  }
  Status why = Status::max_time;
  bool done = observer.starts_on_target();
  while (!done) {
    if (t >= sd.max_time) break;
    if (steps >= sd.max_steps) {
      why = Status::max_steps;
      break;
    }
    const double lim = step_limit(sys, sd, t);
    const bool clipped = h >= lim - t;
    const double hs = clipped ? lim - t : h;
    // A step ending on a breakpoint sees the left limit there (the burn up to burnout).
    const bool on_breakpoint = clipped && lim < sd.max_time;
    const double en = on_breakpoint ? stepper.attempt(left_at(sys, lim), t, x, k1, hs, x1, k_end, ctl)
                                    : stepper.attempt(sys, t, x, k1, hs, x1, k_end, ctl);
    evals += Stepper::kEvalsPerStep;
    if (!std::isfinite(en) || !x1.allFinite()) {
      // An adaptive method retries smaller; a fixed step has no smaller one to try.
      // (!(hs > min_step) is also true for a NaN step: a non-finite derivative at the start.)
      if (!Stepper::kAdaptive || !(hs > sd.min_step)) {
        why = Status::non_finite;
        break;
      }
      h = hs * ctl.fac_min;
      continue;
    }
    if constexpr (Stepper::kAdaptive) {
      if (en > 1.0) {  // rejected: retry smaller
        h = pi.next(hs, en, false);
        if (!(h >= sd.min_step)) {
          why = Status::step_underflow;
          break;
        }
        continue;
      }
    }
    double t1 = clipped ? lim : t + hs;
    if (!(t1 > t)) {  // the step is below the resolution of t (h < ulp(t)): no progress is possible
      why = Status::step_underflow;
      break;
    }
    bool built = false;
    auto dense = [&]() -> const DenseSegment& {
      if (!built) {
        stepper.dense(sys, t, hs, x, x1, seg);
        evals += Stepper::kDenseEvals;
        built = true;
      }
      return seg;
    };
    ++steps;
    done = observer.step(t, t1, x, x1, k_end, dense);
    // An event inside the step that changed the system (a deployment) ends the step on it.
    const bool cut = !done && observer.cut(t1, x1);
    if constexpr (Stepper::kAdaptive) {
      const double h_next = pi.next(hs, en, true);
      h = clipped ? std::max(h, h_next) : h_next;
    }
    t = t1;
    x = x1;
    if (on_breakpoint || cut) {
      k1 = sys(t, x);  // the derivative jumps at a breakpoint: FSAL does not carry over
      ++evals;
    } else {
      k1 = k_end;
    }
  }
  if (!done) observer.finish(why, t, x);
  return {steps, evals};
}

}  // namespace traj
