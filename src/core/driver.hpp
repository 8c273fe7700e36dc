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
// The observer (observer.hpp) receives each accepted step with a callable that
// builds its dense output on demand, and places every event inside the step
// on it; it says when the run is over, and which changes of the flight's mode
// (mode.hpp) its events made. The loop applies them to the run's mode before
// the next step: the system the steppers evaluate receives the mode, and
// nothing else changes it.
#include <algorithm>
#include <cmath>

#include "integrators/dense.hpp"
#include "integrators/step_control.hpp"
#include "mode.hpp"
#include "rhs.hpp"
#include "traj/problem.hpp"
#include "traj/status.hpp"
#include "traj/vec.hpp"

namespace traj {

namespace driver_detail {

// Hairer's starting step (Solving ODEs I, II.4).
inline double initial_step(const Rhs& f, const StateVec& x0, const StateVec& f0, const StepControl& c) {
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
inline auto left_at(const Rhs& f, double lim) {
  return [&f, lim](double t, const StateVec& x) -> StateVec { return t >= lim ? f.left_limit(lim, x) : f(t, x); };
}

// The next time the step must end on: max_time or a breakpoint of the system or of its mode.
inline double step_limit(const Rhs& f, const SolverDef& sd, double t) {
  double lim = sd.max_time;
  for (const std::vector<double>* bs : {&f.sys.breakpoints(), &f.mode.breakpoints})
    for (double b : *bs)
      if (b > t && b < lim) lim = b;
  return lim;
}

// A table row predicted closer to the step's start than this fraction of the
// step is straddled rather than ended on (a step ending on a row lands near
// it, not on it: the next one would otherwise be a sliver, or below the
// resolution of t). Larger fractions straddle more rows near the start, which
// costs accuracy: on the G7 bullet at dop853 1e-11 (bench/, range error
// against a 1e-14 reference) 0.1 gave 364 nm in 1184 evaluations, 0.02 43 nm
// in 1220, this 0.34 nm in 1352; straddling every row, 116 nm in 3032.
inline constexpr double kRowMinFraction = 1e-6;

}  // namespace driver_detail

struct DriveCounts {
  long steps = 0;      // accepted steps
  long rhs_evals = 0;  // evaluations of the system
  long rejected = 0;   // attempts the error estimate rejected
};

// The state of one run of the loop and everything it does around a
// stepper's attempt: the step's size and limit before it, and after it the
// acceptance, the step-size control, the observer's events and the end of the
// run. drive() below attempts each step on one trajectory; the ensemble
// (ensemble.cpp) attempts the steps of kLanes trajectories at once in SIMD
// lanes and runs each lane's own DriveLoop around them: the same loop.
template <class Stepper, class Observer>
class DriveLoop {
 public:
  // f: the right-hand side in `mode`, the run's mode, which the loop changes as the observer reports.
  DriveLoop(const Problem& p, const Rhs& f, FlightMode& mode, Observer& observer)
      : sd_(p.solver), f_(f), mode_(mode), observer_(observer), ctl_(Stepper::control(sd_.rtol, sd_.atol)), pi_(init_pi()) {
    x_ = make_state(p.launch.position, p.launch.velocity, p.body.mass);
    k1_ = f(t_, x_);
    h_ = sd_.dt;
    if constexpr (Stepper::kAdaptive) {
      h_ = sd_.initial_step > 0.0 ? sd_.initial_step : driver_detail::initial_step(f, x_, k1_, ctl_);
      ++evals_;  // initial_step's evaluation (also counted for a user's initial_step, as before the loops merged)
    }
    done_ = observer.starts_on_target();
  }

  // Before an attempt: false when the run is over; otherwise the step to
  // attempt is from (t(), x(), k1()) by hs(), ending on a breakpoint when on_breakpoint().
  bool prepare() {
    if (done_ || stopped_) return false;
    if (t_ >= sd_.max_time) return stop(Status::max_time);
    if (steps_ >= sd_.max_steps) return stop(Status::max_steps);
    lim_ = driver_detail::step_limit(f_, sd_, t_);
    clipped_ = h_ >= lim_ - t_;
    hs_ = clipped_ ? lim_ - t_ : h_;
    // A step ending on a breakpoint sees the left limit there (the burn up to burnout).
    on_breakpoint_ = clipped_ && lim_ < sd_.max_time;
    // A table row (C_D against Mach or Re) the step would straddle, predicted
    // on the straight line x + hs f: the step ends there instead (the
    // right-hand side is continuous across it, so the derivative carries over).
    row_clipped_ = false;
    if constexpr (Stepper::kAdaptive) {
      if (f_.sys.has_rows()) {
        const double s = f_.sys.row_fraction(x_, x_ + hs_ * k1_);
        if (s < 1.0 && s > driver_detail::kRowMinFraction) {
          hs_ *= s;
          row_clipped_ = true;
          clipped_ = on_breakpoint_ = false;
        }
      }
    }
    return true;
  }

  double t() const { return t_; }
  const StateVec& x() const { return x_; }
  const StateVec& k1() const { return k1_; }
  double hs() const { return hs_; }
  double limit() const { return lim_; }
  bool on_breakpoint() const { return on_breakpoint_; }
  const StepControl& control() const { return ctl_; }

  // After the attempt of the step prepare() set: its error norm `en`, x1 =
  // x(t + hs) and k_end = f(t + hs, x1); build(seg) writes the step's dense
  // output into seg (called only when an event or an output sample needs it).
  template <class Build>
  [[gnu::always_inline]] inline void after(double en, const StateVec& x1, const StateVec& k_end, Build&& build) {
    evals_ += Stepper::kEvalsPerStep;
    const double hs = hs_;
    if (!std::isfinite(en) || !x1.allFinite()) {
      // An adaptive method retries smaller; a fixed step has no smaller one to try.
      // (!(hs > min_step) is also true for a NaN step: a non-finite derivative at the start.)
      if (!Stepper::kAdaptive || !(hs > sd_.min_step)) {
        stop(Status::non_finite);
        return;
      }
      h_ = hs * ctl_.fac_min;
      return;
    }
    if constexpr (Stepper::kAdaptive) {
      if (en > 1.0) {  // rejected: retry smaller
        ++rejected_;
        h_ = pi_.next(hs, en, false);
        if (!(h_ >= sd_.min_step)) stop(Status::step_underflow);
        return;
      }
    }
    double t1 = clipped_ ? lim_ : t_ + hs;
    if (!(t1 > t_)) {  // the step is below the resolution of t (h < ulp(t)): no progress is possible
      stop(Status::step_underflow);
      return;
    }
    bool built = false;
    auto dense = [&]() -> const DenseSegment& {
      if (!built) {
        build(seg_);
        evals_ += Stepper::kDenseEvals;
        built = true;
      }
      return seg_;
    };
    ++steps_;
    done_ = observer_.step(t_, t1, x_, k1_, x1, k_end, dense);
    for (const ModeChange& c : observer_.mode_changes()) apply(mode_, c);
    x_ = x1;  // the step's start is no longer needed (the dense output is built by now, if at all)
    // An event inside the step that changed the mode (a deployment) ends the step on it, at (t1, x_).
    const bool cut = !done_ && observer_.cut(t1, x_);
    if constexpr (Stepper::kAdaptive) {
      const double h_next = pi_.next(hs, en, true);
      h_ = clipped_ || row_clipped_ ? std::max(h_, h_next) : h_next;
    }
    t_ = t1;
    if (on_breakpoint_ || cut) {
      k1_ = f_(t_, x_);  // the derivative jumps at a breakpoint: FSAL does not carry over
      ++evals_;
    } else {
      k1_ = k_end;
    }
  }

  // The run is over (prepare() returned false): tells the observer why, when it has not ended the run itself.
  DriveCounts finish() {
    if (!done_) observer_.finish(why_, t_, x_);
    return {steps_, evals_, rejected_};
  }

 private:
  PiController init_pi() {
    if (sd_.initial_step > 0.0) ctl_.fac_max_first = ctl_.fac_max;  // the user's first step is not a guess
    return PiController(ctl_);
  }
  bool stop(Status why) {
    why_ = why;
    stopped_ = true;
    return false;
  }

  const SolverDef& sd_;
  const Rhs& f_;
  FlightMode& mode_;
  Observer& observer_;
  StepControl ctl_;
  PiController pi_;
  DenseSegment seg_;
  double t_ = 0.0, h_ = 0.0, hs_ = 0.0, lim_ = 0.0;
  StateVec x_, k1_;
  long evals_ = 1, steps_ = 0, rejected_ = 0;
  bool clipped_ = false, row_clipped_ = false, on_breakpoint_ = false, done_ = false, stopped_ = false;
  Status why_ = Status::max_time;
};

// Integrates p from its launch state with Stepper until the observer reports
// the end of the run, or max_time, max_steps, step-size underflow or a
// non-finite state ends it (then observer.finish(why, t, x)).
template <class Stepper, class Observer>
DriveCounts drive(const Problem& p, const Rhs& f, FlightMode& mode, Observer& observer) {
  DriveLoop<Stepper, Observer> loop(p, f, mode, observer);
  Stepper stepper;
  StateVec x1, k_end;
  while (loop.prepare()) {
    const double t = loop.t(), hs = loop.hs();
    const double en = loop.on_breakpoint()
                          ? stepper.attempt(driver_detail::left_at(f, loop.limit()), t, loop.x(), loop.k1(), hs,
                                            x1, k_end, loop.control())
                          : stepper.attempt(f, t, loop.x(), loop.k1(), hs, x1, k_end, loop.control());
    loop.after(en, x1, k_end, [&](DenseSegment& seg) { stepper.dense(f, t, hs, loop.x(), x1, seg); });
  }
  return loop.finish();
}

}  // namespace traj
