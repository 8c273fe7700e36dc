#pragma once
// The driver's observer for a flight (src/core/driver.hpp runs it): the
// event finder over the features' event definitions, the sampler of the
// output rows and the running extremes, around each accepted step. It knows
// no feature itself: each registers its events (flight_events.hpp,
// forces/thrust.hpp, forces/recovery.hpp). It changes neither the system nor
// the mode: it reports the mode's changes (mode_changes()) to the driver.
// Private to the core.
#include <string>
#include <vector>

#include "event_finder.hpp"
#include "extremes.hpp"
#include "flight_events.hpp"
#include "mode.hpp"
#include "rhs.hpp"
#include "sampler.hpp"
#include "traj/problem.hpp"
#include "traj/result.hpp"
#include "traj/solve.hpp"
#include "traj/vec.hpp"

namespace traj {

class FlightObserver {
 public:
  // f: the right-hand side in the run's mode (the driver's, which it changes between steps).
  FlightObserver(const Problem& p, const Rhs& f, double interval, const SampleSink& sink, const StateVec& x0,
                 const DownrangeGrid& range = {}, const DownrangeSink& rows = {})
      : x0_(x0), finder_(events_of(p, f, x0, range, rows), f, s_), sampler_(f, interval, sink), extremes_(p, f, x0) {
    s_.solver = SolverKind::numeric;
    s_.final_state = {0.0, x0};
    const LaunchGuide* guide = f.sys.guide() ? &*f.sys.guide() : nullptr;
    if (p.rocket) s_.rocket = rocket_summary(*p.rocket, guide, x0);
    held_ = guide && guide->liftoff > 0.0;
    event_rows_ = p.rocket || !p.recovery.empty();
    const std::vector<EventFinder::Listed> now = finder_.at_launch(x0);
    sampler_.emit(0.0, x0, now.empty() ? std::string_view() : std::string_view(*now.front().name));
    for (const EventFinder::Listed& e : now) s_.events.push_back({*e.name, EventPoint{0.0, x0}});
  }

  // On a terminal plane at launch, heading through it: the run ends at t = 0
  // (as the closed form's). A rocket held on the pad is not falling.
  bool starts_on_target() {
    const std::optional<Status> why = finder_.at_launch_on_plane(x0_, held_);
    if (why) finish(*why, 0.0, x0_);
    return why.has_value();
  }

  // Processes one accepted step from (t0, x0), f0 = f(t0, x0), to (t1, x1), f1 = f(t1, x1);
  // returns true when the run has ended. `dense()` returns the step's dense
  // output (a const DenseSegment&); it is called only when an event or an
  // output sample falls inside the step, since building it has a cost
  // (DOP853: three more evaluations of the system). Forced inline into the
  // driver's loop, its only caller.
  template <class Dense>
  [[gnu::always_inline]] inline bool step(double t0, double t1, const StateVec& x0, const StateVec& f0,
                                          const StateVec& x1, const StateVec& f1, Dense&& dense) {
    const EventFinder::Outcome out = finder_.step(t0, t1, x0, x1, f1, dense);
    // Up to the step's end (a cut ends it early); a step that ends the run on a located event counts only at its end.
    if (!out.located) extremes_.step(t0, out.t_end, x0, f0, *out.x1, *out.f1, dense);
    const double jt = finder_.jump_time();
    for (const EventFinder::Listed& e : finder_.listed()) {
      if (event_rows_) {
        sampler_.grid(dense, e.t, true, jt, finder_.jump_state());
        sampler_.emit(e.t, e.x, *e.name);
      }
      s_.events.push_back({*e.name, EventPoint{e.t, e.x}});
    }
    sampler_.grid(dense, out.t_end, out.located, jt, finder_.jump_state());
    if (out.ended) finish(*out.ended, out.t_end, out.x_end);
    return out.ended.has_value();
  }

  // After step(): whether an event ended the step early or changed the state
  // at its end, at (t, x): the driver continues from there.
  bool cut(double& t, StateVec& x) { return finder_.cut(t, x); }

  // After step(): the changes of the flight's mode its events made, for the driver to apply.
  const std::vector<ModeChange>& mode_changes() const { return finder_.mode_changes(); }

  // The run ended at (t, x): on the impact plane (impact), on the ground, on the target plane, or for another reason.
  void finish(Status why, double t, const StateVec& x) {
    const char* name = why == Status::impact   ? "impact"
                       : why == Status::ground ? "ground"
                       : why == Status::target ? "target"
                                               : "";
    if (t > sampler_.last_time() || sampler_.samples() == 0) sampler_.emit(t, x, name);
    if (*name) s_.events.push_back({name, EventPoint{t, x}});
    for (const std::string* e : finder_.missing(t)) s_.events.push_back({*e, std::nullopt});
    s_.status = why;
    s_.final_state = {t, x};
    if (why == Status::impact) {
      s_.impact = s_.final_state;
      s_.time_of_flight = t;
      s_.range = std::hypot(x[kPosX] - x0_[kPosX], x[kPosZ] - x0_[kPosZ]);  // horizontal distance
    }
    extremes_.finish(x, s_);
  }

  Summary& summary() { return s_; }

 private:
  static std::vector<EventDef> events_of(const Problem& p, const Rhs& f, const StateVec& x0,
                                         const DownrangeGrid& range, const DownrangeSink& rows) {
    const System& sys = f.sys;
    std::vector<EventDef> defs = flight_events(p, f);
    auto add = [&](std::vector<EventDef> more) {
      for (EventDef& e : more) defs.push_back(std::move(e));
    };
    add(downrange_events(p, f, x0, range, rows));
    if (p.rocket) add(rocket_events(*p.rocket, sys.guide() ? &*sys.guide() : nullptr, sys.ejection_time()));
    if (const RecoveryForce* r = sys.recovery()) add(recovery_events(r->devices()));
    return defs;
  }

  StateVec x0_;
  Summary s_;
  EventFinder finder_;
  Sampler sampler_;
  Extremes extremes_;
  bool held_ = false;
  bool event_rows_ = false;
};

}  // namespace traj
