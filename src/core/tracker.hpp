#pragma once
// The driver's observer: what it records across accepted steps (samples on
// the output grid, rows downrange, apex, impact or ground, burnout and rail exit, extremes),
// every event located inside the step on the step's dense output, the same
// way for every method. Private to the core (src/core/driver.hpp runs it).
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "events.hpp"
#include "force_model.hpp"
#include "integrators/dense.hpp"
#include "sample_grid.hpp"
#include "traj/problem.hpp"
#include "traj/result.hpp"
#include "traj/solve.hpp"
#include "traj/vec.hpp"

namespace traj {

// Everything the driver tracks across accepted steps: samples, events, extremes.
class Tracker {
 public:
  static constexpr double kEventTol = 1e-13;  // s, absolute tolerance of event times

  Tracker(const Problem& p, System& sys, double interval, const SampleSink& sink, const StateVec& x0,
          const DownrangeGrid& range = {}, const DownrangeSink& rows = {})
      : sys_(sys), interval_(interval), grid_(interval), sink_(sink), target_(p.target.height),
        ground_check_(p.target.height > 0.0), x0_(x0), rows_(rows), range_grid_(range.every),
        down_(p.launch.downrange()) {
    s_.solver = SolverKind::numeric;
    if (rows_ && range.every > 0.0) init_range(range);
    s_.final_state = {0.0, x0};
    s_.max_speed = velocity(x0).norm();
    if (p.drag) s_.max_mach = sys.mach(x0);
    if (p.rocket) init_rocket(p);
    recovery_ = sys_.recovery();
    if (recovery_) {
      pending_.assign(recovery_->devices().size(), kNever);
      names_.resize(pending_.size());
    }
    event_rows_ = p.rocket || !p.recovery.empty();
    const bool lifts_off_now = p.rocket && held_ == 0.0;
    emit(0.0, x0, lifts_off_now ? "liftoff" : "");
    if (lifts_off_now) s_.events.push_back({"liftoff", EventPoint{0.0, x0}});
  }

  // Target plane at launch and descending (or at rest and not pushed up): impact at t = 0;
  // on the ground below a higher target plane, the same way: ground at t = 0 (as the
  // closed form's). A rocket held on the pad is not falling.
  bool starts_on_target() {
    if (held_ > 0.0) return false;
    const bool falling = x0_[kVy] < 0.0 || (x0_[kVy] == 0.0 && sys_(0.0, x0_)[kVy] <= 0.0);
    if (!falling) return false;
    if (x0_[kY] == target_) {
      finish(Status::impact, 0.0, x0_);
      return true;
    }
    if (ground_check_ && x0_[kY] == 0.0) {
      finish(Status::ground, 0.0, x0_);
      return true;
    }
    return false;
  }

  // Processes one accepted step from (t0, x0) to (t1, x1), f1 = f(t1, x1);
  // returns true when the run has ended. `dense()` returns the step's dense
  // output (a const DenseSegment&); it is called only when an event or an
  // output sample falls inside the step, since building it has a cost
  // (DOP853: three more evaluations of the system). Forced inline into the
  // driver's loop, its only caller: measured ~4% fewer instructions on
  // dopri5's golf trajectory than the compiler's own choice.
  template <class Dense>
  [[gnu::always_inline]] inline bool step(double t0, double t1_full, const StateVec& x0, const StateVec& x1_full,
                                          const StateVec& f1_full, Dense&& dense) {
    double split = kNever;  // the apex, if inside the step, splits it for the plane crossings
    if (x0[kVy] > 0.0 && x1_full[kVy] <= 0.0) split = locate_crossing(dense(), kVy, 0.0, t0, t1_full, kEventTol);
    // A recovery device triggered inside the step: the step ends on its deployment (cut_).
    double t1 = t1_full;
    if (recovery_) t1 = recovery_triggers(t0, t1_full, x0, x1_full, split, dense);
    const bool cut = t1 < t1_full;
    if (cut) {
      cut_x_ = dense().at(t1);
      cut_f_ = sys_(t1, cut_x_);
    }
    const StateVec& x1 = cut ? cut_x_ : x1_full;
    const StateVec& f1 = cut ? cut_f_ : f1_full;
    events_.clear();
    if (split <= t1) {
      const StateVec xa = split == t1_full ? x1_full : dense().at(split);
      if (!s_.apex || xa[kY] > s_.apex->x[kY]) s_.apex = EventPoint{split, xa};  // the highest of several (a loop)
      if (!apogee_seen_) events_.push_back({split, xa, "apogee"});
      apogee_seen_ = true;
    } else {
      split = t1;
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
    double t_end = hit ? t_hit : t1;
    // The downrange rows up to t_end; the last one asked for ends the run there.
    bool rows_done = false;
    double t_last = 0.0;
    StateVec x_last;
    if (range_next_ <= range_last_) {
      const StateVec xe = !hit || t_hit == t1 ? x1 : dense().at(t_hit);
      rows_done = emit_rows(dense, t0, x0, t_end, xe, &t_last, &x_last);
      if (rows_done) {
        hit = false;
        t_end = t_last;
      }
    }
    bool ended = false;
    if (!hit && !rows_done) {
      s_.max_speed = std::max(s_.max_speed, velocity(x1).norm());
      if (s_.max_mach) s_.max_mach = std::max(*s_.max_mach, sys_.mach(x1));
      // f1 is the left limit at a breakpoint (burnout): the acceleration just before it.
      s_.max_acceleration = std::max(s_.max_acceleration, f1.segment<3>(3).norm());
      if (s_.rocket) ended = rocket_events(t0, t1, x1, dense);
      if (recovery_) deploy_events(t1, x1);
      if (cut) {
        for (std::size_t i = 0; i < pending_.size(); ++i)
          if (pending_[i] == t1) sys_.deploy(i, t1);
        cut_pending_ = true;
      }
    }
    if (!events_.empty()) {
      std::stable_sort(events_.begin(), events_.end(), [](const Ev& a, const Ev& b) { return a.t < b.t; });
      for (const Ev& e : events_) {
        if (e.t > t_end) continue;
        if (event_rows_) {
          emit_grid(dense, e.t, true);
          emit(e.t, e.x, e.name);
        }
        s_.events.push_back({std::string(e.name), EventPoint{e.t, e.x}});
      }
    }
    if (rows_done) {
      emit_grid(dense, t_last, true);
      finish(Status::downrange, t_last, x_last);
      return true;
    }
    emit_grid(dense, t_end, hit);
    if (hit) {
      StateVec xh = t_hit == t1 ? x1 : dense().at(t_hit);
      xh[kY] = why == Status::impact ? target_ : 0.0;  // on the plane, without interpolation residue
      finish(why, t_hit, xh);
      return true;
    }
    if (ended) finish(Status::no_liftoff, t1, x1);
    return ended;
  }

  // After step(): whether an event inside the step ended it early, at (t, x),
  // where the system changed (a deployment): the driver continues from there.
  bool cut(double& t, StateVec& x) {
    if (sep_t_ == t) {  // a separation at the step's end: the state without the spent stage
      sep_t_ = kNever;
      x = sep_x_;
      return true;
    }
    if (!cut_pending_) return false;
    cut_pending_ = false;
    t = cut_x_t_;
    x = cut_x_;
    return true;
  }

  // The run ended at (t, x): on the target plane (impact), on the ground, or for another reason.
  void finish(Status why, double t, const StateVec& x) {
    const char* name = why == Status::impact ? "impact" : why == Status::ground ? "ground" : "";
    if (t > last_emitted_ || samples_ == 0) emit(t, x, name);
    if (*name) s_.events.push_back({name, EventPoint{t, x}});
    if (s_.rocket) {
      for (std::size_t i = 1; i < clock_.size(); ++i)
        if (!s_.rocket->stages[i].ignition) s_.events.push_back({std::string(stage_name(kIgnition, i)), std::nullopt});
    }
    if (recovery_) {
      for (std::size_t i = 0; i < pending_.size(); ++i)
        if (!(recovery_->deployed_at(i) <= t)) s_.events.push_back({"deploy:" + recovery_->devices()[i].name, std::nullopt});
    }
    s_.status = why;
    s_.final_state = {t, x};
    if (why == Status::impact) {
      s_.impact = s_.final_state;
      s_.time_of_flight = t;
      s_.range = std::hypot(x[0] - x0_[0], x[2] - x0_[2]);  // horizontal distance
    }
    s_.max_speed = std::max(s_.max_speed, velocity(x).norm());
    if (s_.max_mach) s_.max_mach = std::max(*s_.max_mach, sys_.mach(x));
  }

  Summary& summary() { return s_; }

 private:
  static constexpr int kY = 1;   // state index of altitude
  static constexpr int kVy = 4;  // state index of vertical velocity

  void init_rocket(const Problem& p) {
    const RocketDef& def = *p.rocket;
    RocketSummary& r = s_.rocket.emplace();
    r.total_impulse = total_impulse(def);
    r.propellant_mass = total_propellant(def);
    clock_ = stage_clock(def);
    const std::size_t n = clock_.size();
    r.stages.resize(n);
    r.stages[0].ignition = EventPoint{0.0, x0_};
    // One stage: "burnout"; several: burnout:N, separation:N (stage N drops off), ignition:N.
    for (std::size_t i = 0; i < n; ++i) {
      dropped_.push_back(def.stages[i].dropped_mass);
      stage_names_.push_back(n == 1 ? std::string("burnout") : fmt_stage("burnout", i));
      stage_names_.push_back(fmt_stage("separation", i));
      stage_names_.push_back(fmt_stage("ignition", i));
    }
    if (sys_.guide()) {
      held_ = sys_.guide()->liftoff;
      rail_ = sys_.guide()->rail_length > 0.0;
    }
    if (held_ < kNever) r.liftoff_time = held_;
  }

  static std::string fmt_stage(std::string_view what, std::size_t i) {
    return std::string(what) + ":" + std::to_string(i + 1);
  }
  std::string_view stage_name(int what, std::size_t i) const { return stage_names_[3 * i + what]; }
  static constexpr int kBurnout = 0, kSeparation = 1, kIgnition = 2;

  // The earliest deployment inside (t0, t1] of a device whose trigger (the
  // apogee at `apex`, or descending through its altitude) falls in the step;
  // a deployment later than t1 is scheduled now (a breakpoint). Returns t1
  // when none falls inside.
  template <class Dense>
  double recovery_triggers(double t0, double t1, const StateVec& x0, const StateVec& x1, double apex, Dense& dense) {
    double first = t1;
    bool any = false;
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      if (pending_[i] < kNever || recovery_->deployed_at(i) < kNever) continue;
      const RecoveryDevice& d = recovery_->devices()[i];
      double trig = kNever;
      if (d.kind == DeployKind::apogee && apex <= t1) {
        trig = apex;
      } else if (d.kind == DeployKind::altitude) {
        const double a = apex <= t1 ? apex : t0;
        const double ya = apex <= t1 ? dense().at(a, kY) : x0[kY];
        if (ya > d.altitude && x1[kY] <= d.altitude) trig = locate_crossing(dense(), kY, d.altitude, a, t1, kEventTol);
      }
      if (trig == kNever) continue;
      pending_[i] = trig + d.delay;
      if (pending_[i] <= t1) {
        first = std::min(first, pending_[i]);
        any = true;
      } else {
        sys_.deploy(i, pending_[i]);
      }
    }
    if (any) cut_x_t_ = first;
    return first;
  }

  // deploy:NAME rows for deployments ending this step (t1).
  void deploy_events(double t1, const StateVec& x1) {
    for (std::size_t i = 0; i < pending_.size(); ++i) {
      const double at = recovery_->deployed_at(i) < kNever ? recovery_->deployed_at(i) : pending_[i];
      if (at == t1) {
        names_[i] = "deploy:" + recovery_->devices()[i].name;
        events_.push_back({t1, x1, names_[i]});
      }
    }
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
      events_.push_back({te, r.rail_exit->x, "rail_exit"});
      sys_.leave_rail(te);  // landing near the pad later is not back on the rail
    }
    if (held_ > t0 && held_ <= t1) events_.push_back({held_, held_ == t1 ? x1 : dense().at(held_), "liftoff"});
    // Each stage's burnout, and the next one's ignition, where the spent stage drops off: breakpoints,
    // so a step ends on them. Several fall on one step end when a delay is 0.
    const std::size_t n = clock_.size();
    for (std::size_t i = 0; i < n; ++i) {
      StageSummary& st = r.stages[i];
      if (!st.burnout && t1 == clock_[i].burnout) {
        st.burnout = EventPoint{t1, x1};
        if (i + 1 == n) r.burnout = st.burnout;
        events_.push_back({t1, x1, stage_name(kBurnout, i)});
        if (held_ == kNever) return true;  // the first stage burnt out on the pad
      }
      if (i + 1 < n && !st.separation && st.burnout && t1 == clock_[i + 1].ignition) {
        // The state jumps: the spent stage takes its mass with it; the step is cut here (cut()).
        sep_x_ = x1;
        sep_x_[6] -= dropped_[i];
        sep_t_ = t1;
        st.separation = EventPoint{t1, sep_x_};
        r.stages[i + 1].ignition = st.separation;
        events_.push_back({t1, sep_x_, stage_name(kSeparation, i)});
        events_.push_back({t1, sep_x_, stage_name(kIgnition, i + 1)});
      }
    }
    if (t1 == sys_.ejection_time()) events_.push_back({t1, x1, "ejection"});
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

  // The downrange rows: distances k * every up to the last one <= to.
  void init_range(const DownrangeGrid& r) {
    range_ends_run_ = std::isfinite(r.to);
    if (!range_ends_run_) {
      range_last_ = std::numeric_limits<long>::max() - 1;
      return;
    }
    const double n = std::floor(r.to / r.every);
    if (!(n >= 1.0)) return;  // no row (range_last_ stays 0)
    range_last_ = n >= 9e15 ? 9'000'000'000'000'000L : static_cast<long>(n);
    while (range_last_ > 0 && range_grid_.time(range_last_) > r.to) --range_last_;
    while (range_grid_.time(range_last_ + 1) <= r.to) ++range_last_;
  }

  // Horizontal distance of x from the launch point along the azimuth.
  double along(const StateVec& x) const { return (x[0] - x0_[0]) * down_.x() + (x[2] - x0_[2]) * down_.z(); }

  // Rows whose distance is reached by t_end (state xe), each located on the
  // dense output. Returns true, with the last row's time and state, when the
  // last row asked for was among them and ends the run.
  template <class Dense>
  bool emit_rows(Dense& dense, double t0, const StateVec& x0, double t_end, const StateVec& xe, double* t_last,
                 StateVec* x_last) {
    double ta = t0, pa = along(x0);
    const double pe = along(xe);
    while (range_next_ <= range_last_) {
      const double d = range_grid_.time(range_next_);
      if (!(pe >= d)) return false;
      double t = ta;
      if (pa < d) {
        const DenseSegment& seg = dense();
        const auto g = [&](double tt) {
          const auto [x, vx] = seg.at_with_slope(tt, 0);
          if (down_.z() == 0.0) return std::pair<double, double>{(x - x0_[0]) * down_.x() - d, vx * down_.x()};
          const auto [z, vz] = seg.at_with_slope(tt, 2);
          return std::pair<double, double>{(x - x0_[0]) * down_.x() + (z - x0_[2]) * down_.z() - d,
                                           vx * down_.x() + vz * down_.z()};
        };
        t = newton_root(g, ta, t_end, pa - d, pe - d, kEventTol);
      }
      StateVec x = t == t_end ? xe : dense().at(t);
      x.segment<3>(0) += (d - along(x)) * down_;  // exactly d downrange, without interpolation residue
      rows_(d, Sample{t, x, sys_.diagnostics(t, x), {}});
      ++range_next_;
      ta = t;
      pa = d;
      if (range_next_ > range_last_ && range_ends_run_) {
        *t_last = t;
        *x_last = x;
        return true;
      }
    }
    return false;
  }

  // Grid samples k * interval (SampleGrid) up to t_end (excluded when an event row follows).
  template <class Dense>
  void emit_grid(Dense& dense, double t_end, bool strict_end) {
    if (!sink_ || interval_ <= 0.0) return;
    for (;;) {
      const double t = grid_.time(next_);
      if (t > t_end || (strict_end && t >= t_end)) break;
      emit(t, t == sep_t_ ? sep_x_ : dense().at(t));
      ++next_;
    }
  }

  void emit(double t, const StateVec& x, std::string_view event = {}) {
    ++samples_;
    last_emitted_ = t;
    if (sink_) sink_(Sample{t, x, sys_.diagnostics(t, x), std::string(event)});
  }

  struct Ev {
    double t;
    StateVec x;
    std::string_view name;
  };

  System& sys_;
  double interval_;
  SampleGrid grid_;
  const SampleSink& sink_;
  double target_;
  bool ground_check_;
  StateVec x0_;
  Summary s_;
  long next_ = 1;
  long samples_ = 0;
  double last_emitted_ = 0.0;
  const DownrangeSink& rows_;  // downrange rows (empty: none)
  SampleGrid range_grid_;     // their distances
  Vec3 down_;                 // horizontal unit vector of the azimuth
  long range_next_ = 1;       // the next row's k
  long range_last_ = 0;       // the last row's k (0: no rows)
  bool range_ends_run_ = false;
  std::vector<StageClock> clock_;         // each stage's ignition and burnout (rocket)
  std::vector<double> dropped_;           // kg, each stage's mass left behind at separation
  std::vector<std::string> stage_names_;  // burnout, separation, ignition names of each stage (event storage)
  double sep_t_ = kNever;                 // s, a separation at the end of the current step
  StateVec sep_x_;                        // the state just after it
  double held_ = 0.0;     // s, on the pad before this (rocket)
  bool rail_ = false;
  const RecoveryForce* recovery_ = nullptr;
  std::vector<double> pending_;     // s, each device's deployment once triggered (infinity: not yet)
  std::vector<std::string> names_;  // "deploy:NAME", the storage of the event rows' names
  std::vector<Ev> events_;          // the events of the current step
  bool apogee_seen_ = false;
  bool event_rows_ = false;  // a row at each event (a rocket or recovery devices), not only at the impact
  bool cut_pending_ = false;
  double cut_x_t_ = 0.0;
  StateVec cut_x_, cut_f_;
};

}  // namespace traj
