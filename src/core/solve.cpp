#include "traj/solve.hpp"

#include <algorithm>
#include <cmath>

#include "events.hpp"
#include "force_model.hpp"
#include "integrators/dop853.hpp"
#include "integrators/dopri5.hpp"
#include "integrators/euler.hpp"
#include "integrators/rk4.hpp"
#include "integrators/step_control.hpp"
#include "traj/terminal.hpp"
#include "traj/vacuum.hpp"

namespace traj {

namespace {

constexpr int kY = 1;            // state index of altitude
constexpr int kVy = 4;           // state index of vertical velocity
constexpr double kEventTol = 1e-13;  // s, absolute tolerance of event times

double horizontal_distance(const StateVec& a, const StateVec& b) {
  return std::hypot(b[0] - a[0], b[2] - a[2]);
}

// Everything the driver tracks across accepted steps: samples, events, extremes.
class Tracker {
 public:
  Tracker(const Problem& p, const System& sys, double interval, const SampleSink& sink, const StateVec& x0)
      : sys_(sys), interval_(interval), sink_(sink), target_(p.target.height),
        ground_check_(p.target.height > 0.0), x0_(x0) {
    s_.solver = "numeric";
    s_.apex = {0.0, x0};
    s_.impact = {0.0, x0};
    s_.max_speed = velocity(x0).norm();
    if (p.rocket) init_rocket(p);
    emit(0.0, x0);
  }

  // Target plane at launch and descending (or at rest and not pushed up): impact at t = 0.
  // A rocket held on the pad is not falling.
  bool starts_on_target() {
    if (held_ > 0.0) return false;
    const bool falling = x0_[kVy] < 0.0 || (x0_[kVy] == 0.0 && sys_(0.0, x0_)[kVy] <= 0.0);
    if (x0_[kY] == target_ && falling) {
      finish(Status::impact, 0.0, x0_);
      return true;
    }
    return false;
  }

  // Processes one accepted step from (t0, x0) to (t1, x1), f1 = f(t1, x1);
  // returns true when the run has ended. `dense()` returns the step's dense
  // output (a const DenseSegment&); it is called only when an event or an
  // output sample falls inside the step, since building it has a cost
  // (DOP853: three more evaluations of the system).
  template <class Dense>
  bool step(double t0, double t1, const StateVec& x0, const StateVec& x1, const StateVec& f1, Dense&& dense) {
    double split = t1;  // the apex, if inside the step, splits it for the plane crossings
    if (x0[kVy] > 0.0 && x1[kVy] <= 0.0) {
      const DenseSegment& seg = dense();
      split = locate_crossing(seg, kVy, 0.0, t0, t1, kEventTol);
      const StateVec xa = split == t1 ? x1 : seg.at(split);
      if (xa[kY] > s_.apex.x[kY]) s_.apex = {split, xa};
    } else if (x1[kY] > s_.apex.x[kY] && x1[kVy] > 0.0) {
      s_.apex = {t1, x1};  // still climbing: the highest point so far
    }
    double t_hit = 0.0;
    Status why = Status::impact;
    bool hit;
    if (split < t1) {
      const double ys = dense().at(split, kY);
      hit = find_descent(dense, t0, split, x0[kY], ys, &t_hit, &why) ||
            find_descent(dense, split, t1, ys, x1[kY], &t_hit, &why);
    } else {
      hit = find_descent(dense, t0, t1, x0[kY], x1[kY], &t_hit, &why);
    }
    const double t_end = hit ? t_hit : t1;
    emit_grid(dense, t_end, hit);
    if (hit) {
      StateVec xh = t_hit == t1 ? x1 : dense().at(t_hit);
      xh[kY] = why == Status::impact ? target_ : 0.0;  // on the plane, without interpolation residue
      finish(why, t_hit, xh);
      return true;
    }
    s_.max_speed = std::max(s_.max_speed, velocity(x1).norm());
    // f1 is the left limit at a breakpoint (burnout): the acceleration just before it.
    s_.max_acceleration = std::max(s_.max_acceleration, f1.segment<3>(3).norm());
    if (s_.rocket) return rocket_events(t0, t1, x1, dense);
    return false;
  }

  // The run ended for another reason at (t, x).
  void finish(Status why, double t, const StateVec& x) {
    if (t > last_emitted_ || samples_ == 0) emit(t, x);
    s_.status = why;
    s_.time_of_flight = t;
    s_.impact = {t, x};
    s_.range = horizontal_distance(x0_, x);
    s_.max_speed = std::max(s_.max_speed, velocity(x).norm());
  }

  Summary& summary() { return s_; }

 private:
  void init_rocket(const Problem& p) {
    RocketSummary& r = s_.rocket.emplace();
    r.total_impulse = total_impulse(p.rocket->motor);
    r.propellant_mass = p.rocket->propellant_mass;
    burnout_ = burn_time(p.rocket->motor);
    if (sys_.guide()) {
      held_ = sys_.guide()->liftoff;
      rail_ = sys_.guide()->rail_length > 0.0;
    }
    if (held_ < kNever) r.liftoff_time = held_;
  }

  // Burnout (a breakpoint, so a step ends exactly on it) and leaving the rail.
  // Returns true when the run ends: the rocket never left the pad.
  template <class Dense>
  bool rocket_events(double t0, double t1, const StateVec& x1, Dense& dense) {
    RocketSummary& r = *s_.rocket;
    if (rail_ && !r.rail_exit && !sys_.guide()->on_rail(position(x1))) {
      const LaunchGuide& g = *sys_.guide();
      const DenseSegment& seg = dense();
      auto s = [&](double t) { return (seg.at(t).segment<3>(0) - g.origin).dot(g.direction) - g.rail_length; };
      const double te = brent_root(s, t0, t1, s(t0), s(t1), kEventTol);
      r.rail_exit = EventPoint{te, te == t1 ? x1 : seg.at(te)};
    }
    if (!r.burnout && t1 == burnout_) {
      r.burnout = EventPoint{t1, x1};
      if (held_ == kNever) {
        finish(Status::no_liftoff, t1, x1);
        return true;
      }
    }
    return false;
  }

  // A descending crossing of the target plane (or of the ground below a higher target) in [a, b].
  // ya, yb: altitudes at a and b.
  template <class Dense>
  bool find_descent(Dense& dense, double a, double b, double ya, double yb, double* t, Status* why) const {
    if (ya > target_ && yb <= target_) {
      *t = locate_crossing(dense(), kY, target_, a, b, kEventTol);
      *why = Status::impact;
      return true;
    }
    if (ground_check_ && ya > 0.0 && yb <= 0.0) {
      *t = locate_crossing(dense(), kY, 0.0, a, b, kEventTol);
      *why = Status::ground;
      return true;
    }
    return false;
  }

  // Grid samples k * interval up to t_end (excluded when an event row follows).
  template <class Dense>
  void emit_grid(Dense& dense, double t_end, bool strict_end) {
    if (!sink_ || interval_ <= 0.0) return;
    for (;;) {
      const double t = static_cast<double>(next_) * interval_;
      if (t > t_end || (strict_end && t >= t_end)) break;
      emit(t, dense().at(t));
      ++next_;
    }
  }

  void emit(double t, const StateVec& x) {
    ++samples_;
    last_emitted_ = t;
    if (sink_) sink_(Sample{t, x, sys_.diagnostics(t, x)});
  }

  const System& sys_;
  double interval_;
  const SampleSink& sink_;
  double target_;
  bool ground_check_;
  StateVec x0_;
  Summary s_;
  long next_ = 1;
  long samples_ = 0;
  double last_emitted_ = 0.0;
  double burnout_ = 0.0;  // s (rocket)
  double held_ = 0.0;     // s, on the pad before this (rocket)
  bool rail_ = false;
};

// Hairer's starting step (Solving ODEs I, II.4).
double initial_step(const System& f, const StateVec& x0, const StateVec& f0, const StepControl& c) {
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
auto left_at(const System& sys, double lim) {
  return [&sys, lim](double t, const StateVec& x) -> StateVec {
    return t >= lim ? sys.left_limit(lim, x) : sys(t, x);
  };
}

// The next time the step must end on: max_time or a breakpoint of the system.
double step_limit(const System& sys, const SolverDef& sd, double t) {
  double lim = sd.max_time;
  for (double b : sys.breakpoints())
    if (b > t && b < lim) lim = b;
  return lim;
}

// Adaptive driver for a stepper with the interface of Dopri5 / Dop853:
// attempt() returns the scaled error norm, dense() fills the dense output of
// the last accepted step on demand.
template <class Stepper>
Summary integrate_adaptive(const Problem& p, const System& sys, Tracker& tr) {
  const SolverDef& sd = p.solver;
  StepControl ctl = Stepper::control(sd.rtol, sd.atol);
  if (sd.initial_step > 0.0) ctl.fac_max_first = ctl.fac_max;  // the user's first step is not a guess
  PiController pi(ctl);
  Stepper stepper;
  DenseSegment seg;

  double t = 0.0;
  StateVec x = make_state(p.launch.position, p.launch.velocity, p.body.mass);
  StateVec k1 = sys(t, x), x1, k7;
  long evals = 2, steps = 0;
  double h = sd.initial_step > 0.0 ? sd.initial_step : initial_step(sys, x, k1, ctl);
  Status why = Status::max_time;
  bool done = tr.starts_on_target();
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
    const double en = on_breakpoint ? stepper.attempt(left_at(sys, lim), t, x, k1, hs, x1, k7, ctl)
                                    : stepper.attempt(sys, t, x, k1, hs, x1, k7, ctl);
    evals += Stepper::kEvalsPerStep;
    if (!std::isfinite(en) || !x1.allFinite()) {
      if (!(hs > sd.min_step)) {  // also a NaN step (a non-finite derivative at the start)
        why = Status::non_finite;
        break;
      }
      h = hs * ctl.fac_min;
      continue;
    }
    if (en > 1.0) {
      h = pi.next(hs, en, false);
      if (!(h >= sd.min_step)) {
        why = Status::step_underflow;
        break;
      }
      continue;
    }
    const double t1 = clipped ? lim : t + hs;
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
    done = tr.step(t, t + hs, x, x1, k7, dense);
    const double h_next = pi.next(hs, en, true);
    h = clipped ? std::max(h, h_next) : h_next;
    t = t1;
    x = x1;
    if (clipped && lim < sd.max_time) {
      k1 = sys(t, x);  // the derivative jumps at a breakpoint: FSAL does not carry over
      ++evals;
    } else {
      k1 = k7;
    }
  }
  if (!done) tr.finish(why, t, x);
  Summary& s = tr.summary();
  s.steps = steps;
  s.rhs_evals = evals;
  return s;
}

template <class Stepper>
Summary integrate_fixed(const Problem& p, const System& sys, Tracker& tr) {
  const SolverDef& sd = p.solver;
  Stepper stepper;
  DenseSegment seg;
  double t = 0.0;
  StateVec x = make_state(p.launch.position, p.launch.velocity, p.body.mass);
  StateVec k1 = sys(t, x);
  long evals = 1, steps = 0;
  Status why = Status::max_time;
  bool done = tr.starts_on_target();
  while (!done) {
    if (t >= sd.max_time) break;
    if (steps >= sd.max_steps) {
      why = Status::max_steps;
      break;
    }
    const double lim = step_limit(sys, sd, t);
    const bool clipped = sd.dt >= lim - t;
    const double h = clipped ? lim - t : sd.dt;
    const auto f = left_at(sys, lim);
    const StateVec x1 = stepper.step(f, t, x, k1, h);
    const double t1 = clipped ? lim : t + h;
    if (!(t1 > t)) {  // dt below the resolution of t: stop instead of spinning to max_steps
      why = Status::step_underflow;
      break;
    }
    const StateVec f1 = f(t1, x1);
    evals += Stepper::kEvalsPerStep + 1;
    if (!x1.allFinite() || !f1.allFinite()) {
      why = Status::non_finite;
      break;
    }
    ++steps;
    bool built = false;
    auto dense = [&]() -> const DenseSegment& {
      if (!built) {
        seg.set_hermite(t, t1 - t, x, k1, x1, f1);
        built = true;
      }
      return seg;
    };
    done = tr.step(t, t1, x, x1, f1, dense);
    t = t1;
    x = x1;
    k1 = f1;
    if (clipped && lim < sd.max_time) {
      k1 = sys(t, x);  // past a breakpoint: the right-hand side from the right
      ++evals;
    }
  }
  if (!done) tr.finish(why, t, x);
  Summary& s = tr.summary();
  s.steps = steps;
  s.rhs_evals = evals;
  return s;
}

std::optional<double> terminal_for(const Problem& p) {
  if (!p.drag || magnus_owns_drag(p)) return std::nullopt;  // C_D varies with spin: no single value
  TerminalInput in;
  in.mass = p.rocket ? p.body.mass - p.rocket->propellant_mass : p.body.mass;  // a rocket descends dry
  in.gravity = p.gravity;
  in.area = p.body.area;
  in.diameter = p.body.diameter;
  in.drag = *p.drag;
  in.air = p.atmosphere.at(p.launch.position.y());
  const double v = terminal_velocity(in);
  if (!std::isfinite(v)) return std::nullopt;  // no air to balance gravity (density 0): no such speed
  return v;
}

// A result that overflowed double (a launch at 1e300 m/s) is reported as
// non_finite, so the nulls in the output have a stated reason.
void flag_overflow(Summary& s) {
  const bool finite = std::isfinite(s.time_of_flight) && std::isfinite(s.range) && s.apex.x.allFinite() &&
                      std::isfinite(s.apex.t) && s.impact.x.allFinite() && std::isfinite(s.impact.t) &&
                      std::isfinite(s.max_speed) && std::isfinite(s.max_acceleration);
  if (!finite) s.status = Status::non_finite;
}

}  // namespace

bool closed_form_applies(const Problem& p) { return !p.has_air_forces() && !p.has_mass_change(); }

Summary integrate(const Problem& p, double interval, const SampleSink& sink) {
  const System sys(p);
  const StateVec x0 = make_state(p.launch.position, p.launch.velocity, p.body.mass);
  Tracker tr(p, sys, interval, sink, x0);
  Summary s;
  switch (p.solver.method) {
    case Method::dopri5: s = integrate_adaptive<Dopri5>(p, sys, tr); break;
    case Method::dop853: s = integrate_adaptive<Dop853>(p, sys, tr); break;
    case Method::rk4: s = integrate_fixed<Rk4>(p, sys, tr); break;
    case Method::euler: s = integrate_fixed<Euler>(p, sys, tr); break;
  }
  s.terminal_velocity = terminal_for(p);
  if (p.spin) {
    s.launch_spin_factor = launch_spin_factor(p);
    if (magnus_owns_drag(p)) s.cd_model = lift_model_name(p.spin->model);
  }
  return s;
}

Summary solve(const Problem& p, const SolveOptions& opt, const SampleSink& sink) {
  Summary s = closed_form_applies(p) && !opt.force_numeric ? VacuumFlight(p).run(opt.interval, sink)
                                                            : integrate(p, opt.interval, sink);
  flag_overflow(s);
  return s;
}

}  // namespace traj
