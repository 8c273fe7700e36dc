#pragma once
// The one event finder: locates the events of a list of definitions
// (event_def.hpp) inside each accepted step on the step's dense output, the
// same way for every definition of a form, and carries out their actions:
// a jump of the state it hands to the driver (cut()), a change of the
// flight's mode it reports (mode_changes(): the driver applies it, mode.hpp);
// the system itself it never changes. It knows no feature: the features register their events (flight_events.cpp,
// forces/thrust.cpp, forces/recovery.cpp). Private to the core.
//
// A step is searched in this order, so that each result can use the ones before:
//  1. the splitting event (the apex) on the whole step; its time splits the
//     step for the state levels below (a body that rises and falls within one step);
//  2. the events whose action deploys a device: a deployment inside the step
//     ends the step on it (the driver continues from there, cut());
//  3. the terminal planes (the impact plane, the ground: state levels; the
//     shooter's target plane: a distance along a direction, without levels):
//     the first crossing in time, then in the order of registration, ends the run;
//  4. the repeating levels (the downrange rows) up to that end; the last one may end the run;
//  5. when the run goes on, the other events at or before the step's end
//     (other state levels, the rail exit, fixed times, deployments), in the order of registration;
//     a terminal one ends the run at the step's end and the ones after it are not looked at.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "event_def.hpp"
#include "events.hpp"
#include "integrators/dense.hpp"
#include "mode.hpp"
#include "rhs.hpp"
#include "traj/forces/thrust.hpp"
#include "traj/result.hpp"
#include "traj/vec.hpp"

namespace traj {

class EventFinder {
 public:
  // An event to list (Summary::events, an output row): its time, state and name.
  struct Listed {
    double t;
    StateVec x;
    const std::string* name;
  };
  // How a step ended.
  struct Outcome {
    double t_end = 0.0;              // the step's end (an event may end it before t1)
    const StateVec* x1 = nullptr;    // the state at t1, the step's end after a cut
    const StateVec* f1 = nullptr;    // dx/dt there (the left limit at a breakpoint)
    std::optional<Status> ended;     // the run ended at t_end, at x_end
    bool located = false;            // ended by an event located inside the step (samples stop strictly before it)
    StateVec x_end;
  };

  // f: the right-hand side in the run's mode, at launch f.mode.
  EventFinder(std::vector<EventDef> defs, const Rhs& f, Summary& s)
      : defs_(std::move(defs)), f_(f), s_(s), occurred_(defs_.size(), false), listed_once_(defs_.size(), false),
        recovery_(f.sys.recovery()), deploy_at_(f.mode.deployed_at) {
    for (double at : deploy_at_) applied_.push_back(at < kNever);  // deployed from the start (a known time)
    for (std::size_t i = 0; i < defs_.size(); ++i) {
      const EventDef& e = defs_[i];
      if (e.splits) {
        if (split_ != kNone || !std::holds_alternative<StateLevel>(e.g))
          throw std::logic_error("EventFinder: one splitting event, a state level");
        split_ = i;
      } else if (std::holds_alternative<DeployDevice>(e.action)) {
        triggers_.push_back(i);
      } else if (e.terminal && (std::holds_alternative<StateLevel>(e.g) ||
                                (std::holds_alternative<DistanceAlong>(e.g) && !e.levels))) {
        planes_.push_back(i);
      } else if (std::holds_alternative<DistanceAlong>(e.g)) {
        if (rows_ != kNone || !e.levels) throw std::logic_error("EventFinder: one repeating level, with its levels");
        rows_ = i;
        level_ = e.levels(1);
      } else {
        at_end_.push_back(i);
      }
    }
    for (std::size_t i : triggers_) {
      if (const auto* w = std::get_if<WithEvent>(&defs_[i].g)) {
        if (split_ == kNone || defs_[split_].name != w->name)
          throw std::logic_error("EventFinder: an event with the unknown splitting event " + w->name);
      }
    }
  }

  // The events that occur at the launch (a fixed time 0: liftoff at once), recorded.
  std::vector<Listed> at_launch(const StateVec& x0) {
    std::vector<Listed> out;
    for (std::size_t i : at_end_) {
      const auto* at = std::get_if<AtTime>(&defs_[i].g);
      if (!at || at->t != 0.0) continue;
      occur(i, Occurrence{0.0, x0});
      if (defs_[i].listed) out.push_back({0.0, x0, &defs_[i].name});
    }
    return out;
  }

  // The terminal state level the launch state is on while heading through it
  // (its rate, or when that is 0 its second derivative, of the crossing's
  // sign): that event's status. `held`: the launch guide holds it (on the pad).
  std::optional<Status> at_launch_on_plane(const StateVec& x0, bool held) const {
    if (held) return std::nullopt;
    for (std::size_t i : planes_) {
      const EventDef& e = defs_[i];
      const StateLevel* level = std::get_if<StateLevel>(&e.g);
      if (!level) continue;  // a target plane ahead of the launch point (the scenario checks it)
      const StateLevel& lv = *level;
      if (lv.component >= 3 || x0[lv.component] != lv.level) continue;
      const int rate = lv.component + 3;  // d/dt of a position component: its velocity component
      const double v = x0[rate];
      const double sign = e.direction == Crossing::rising ? 1.0 : -1.0;
      const bool heading =
          sign * v > 0.0 || (v == 0.0 && (e.direction == Crossing::any || sign * f_(0.0, x0)[rate] >= 0.0));
      if (heading) return e.terminal;
    }
    return std::nullopt;
  }

  // One accepted step from (t0, x0) to (t1, x1), f1 = f(t1, x1); dense()
  // returns its dense output, built on the first call (it costs evaluations).
  template <class Dense>
  Outcome step(double t0, double t1_full, const StateVec& x0, const StateVec& x1_full, const StateVec& f1_full,
               Dense& dense) {
    listed_.clear();
    changes_.clear();
    jump_t_ = kNever;
    Outcome out;
    // 1. The splitting event on the whole step.
    double split = kNever;
    if (split_ != kNone && live(split_) && crosses(defs_[split_], x0, x1_full))
      split = locate_level(defs_[split_], dense, t0, t1_full);
    // 2. The deployments' triggers: one inside the step ends the step on it.
    double t1 = t1_full;
    for (std::size_t i : triggers_) {
      if (!live(i)) continue;
      const EventDef& e = defs_[i];
      double trig = kNever;
      if (std::holds_alternative<WithEvent>(e.g)) {
        if (split <= t1_full) trig = split;
      } else if (std::holds_alternative<StateLevel>(e.g)) {
        trig = find_level(e, dense, t0, t1_full, x0, x1_full, split);
      }
      if (trig == kNever) continue;
      occur(i, Occurrence{trig, StateVec::Zero()});
      const DeployDevice& d = *std::get_if<DeployDevice>(&e.action);
      const double at = trig + d.delay;
      deploy_at_[d.device] = at;
      if (at <= t1_full) {
        t1 = std::min(t1, at);
      } else {
        apply_deploy(d.device);  // later: a breakpoint from now on
      }
    }
    const bool cut = t1 < t1_full;
    if (cut) {
      cut_x_ = dense().at(t1);
      cut_f_ = f_(t1, cut_x_);
    }
    const StateVec& x1 = cut ? cut_x_ : x1_full;
    const StateVec& f1 = cut ? cut_f_ : f1_full;
    out.x1 = &x1;
    out.f1 = &f1;
    if (!(split <= t1)) split = kNever;
    split_t_ = split;
    // 3. The terminal planes: the earliest crossing of each part (ties: the order of registration).
    double t_hit = 0.0;
    std::size_t hit = kNone;
    {
      double a = t0;
      const double mid = split < t1 ? split : kNever;
      for (int part = 0; part < 2 && hit == kNone; ++part) {
        const double b = part == 0 ? std::min(mid, t1) : t1;
        if (part == 1 && mid == kNever) break;
        for (std::size_t i : planes_) {
          const EventDef& e = defs_[i];
          double tc = kNever;
          if (const auto* lv = std::get_if<StateLevel>(&e.g)) {
            const int c = lv->component;
            const double ya = part == 0 ? x0[c] : dense().at(a, c);
            const double yb = b == t1 ? x1[c] : dense().at(b, c);
            if (crosses(e, ya, yb)) tc = locate_level(e, dense, a, b);
          } else {
            const DistanceAlong& da = *std::get_if<DistanceAlong>(&e.g);
            const double ga = along_of(da, part == 0 ? x0 : dense().at(a)) - da.level;
            const double gb = along_of(da, b == t1 ? x1 : dense().at(b)) - da.level;
            if (crosses_values(e.direction, ga, gb)) tc = locate_along(da, da.level, dense(), a, b, ga, gb);
          }
          if (tc != kNever && (hit == kNone || tc < t_hit)) {
            t_hit = tc;
            hit = i;
          }
        }
        a = b;
      }
    }
    double t_end = hit != kNone ? t_hit : t1;
    // 4. The repeating levels up to the end.
    bool rows_ended = false;
    if (rows_ != kNone && level_) {
      const StateVec xe = hit == kNone || t_hit == t1 ? x1 : dense().at(t_hit);
      double t_last = 0.0;
      StateVec x_last;
      rows_ended = repeat_levels(dense, t0, x0, t_end, xe, &t_last, &x_last);
      if (rows_ended) {
        hit = kNone;
        t_end = t_last;
        out.ended = defs_[rows_].terminal;
        out.located = true;
        out.x_end = x_last;
      }
    }
    // The splitting event occurs only up to the step's end as it turned out: a
    // terminal plane crossed before it (a plate hit on the way up) ends the run first.
    if (split <= t_end) occur(split_, Occurrence{split, split == t1_full ? x1_full : dense().at(split)});
    if (hit != kNone) {
      const EventDef& e = defs_[hit];
      StateVec xh = t_hit == t1 ? x1 : dense().at(t_hit);
      if (e.snap) {  // on the plane, without interpolation residue
        if (const auto* lv = std::get_if<StateLevel>(&e.g)) {
          xh[lv->component] = lv->level;
        } else {
          const DistanceAlong& da = *std::get_if<DistanceAlong>(&e.g);
          xh.segment<3>(0) += (da.level - along_of(da, xh)) * da.direction;
        }
      }
      occur(hit, Occurrence{t_hit, xh});
      out.ended = e.terminal;
      out.located = true;
      out.x_end = xh;
    }
    out.t_end = t_end;
    // 5. The other events, when the run goes on.
    if (!out.ended) {
      for (std::size_t i : at_end_) {
        if (!live(i)) continue;
        if (at_step_end(i, dense, t0, t1, x0, x1)) {
          if (defs_[i].terminal) {
            out.ended = defs_[i].terminal;
            out.x_end = x1;
            break;
          }
        }
      }
      // The deployments inside the step take effect at its end (they cut it, above).
      for (std::size_t d = 0; d < deploy_at_.size(); ++d)
        if (!applied_[d] && deploy_at_[d] <= t1) apply_deploy(d);
      cut_pending_ = cut;
      cut_t_ = t1;
    }
    std::stable_sort(listed_.begin(), listed_.end(), [](const Listed& a, const Listed& b) { return a.t < b.t; });
    std::erase_if(listed_, [&](const Listed& l) { return l.t > t_end; });
    return out;
  }

  // The events of the last step to list, in time order.
  const std::vector<Listed>& listed() const { return listed_; }

  // The changes of the flight's mode the last step's events made, in the
  // order they occurred: the driver applies them before the next step.
  const std::vector<ModeChange>& mode_changes() const { return changes_; }

  // A jump of the state inside the last step (a separation): its time (kNever: none) and the state after it.
  double jump_time() const { return jump_t_; }
  const StateVec& jump_state() const { return jump_x_; }

  // After step(): whether an event ended the step early or changed the state
  // at its end, at (t, x): the driver continues from there.
  bool cut(double& t, StateVec& x) {
    if (jump_t_ <= t) {  // at the step's end (a breakpoint), or inside it: the step ends there
      t = jump_t_;
      x = jump_x_;
      jump_t_ = kNever;
      return true;
    }
    if (!cut_pending_) return false;
    cut_pending_ = false;
    t = cut_t_;
    x = cut_x_;
    return true;
  }

  // The events the run ended before (t: its end), to list without a point.
  std::vector<const std::string*> missing(double t) const {
    std::vector<const std::string*> out;
    for (std::size_t i = 0; i < defs_.size(); ++i) {
      const EventDef& e = defs_[i];
      if (!e.list_missing) continue;
      const bool happened = std::holds_alternative<AtDeployment>(e.g)
                                ? deploy_at_[std::get_if<AtDeployment>(&e.g)->device] <= t
                                : static_cast<bool>(occurred_[i]);
      if (!happened) out.push_back(&e.name);
    }
    return out;
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

  bool live(std::size_t i) const { return !defs_[i].once || !occurred_[i]; }

  // Whether g goes from ga to gb in the event's direction (g = value - level).
  static bool crosses_values(Crossing c, double ga, double gb) {
    const bool falling = ga > 0.0 && gb <= 0.0, rising = ga < 0.0 && gb >= 0.0;
    return c == Crossing::falling ? falling : c == Crossing::rising ? rising : falling || rising;
  }
  static bool crosses(const EventDef& e, double ya, double yb) {
    const double level = std::get_if<StateLevel>(&e.g)->level;
    // ya > level, not ya - level > 0: the same comparisons as before events were data.
    const bool falling = ya > level && yb <= level, rising = ya < level && yb >= level;
    return e.direction == Crossing::falling ? falling : e.direction == Crossing::rising ? rising : falling || rising;
  }
  static bool crosses(const EventDef& e, const StateVec& xa, const StateVec& xb) {
    const int c = std::get_if<StateLevel>(&e.g)->component;
    return crosses(e, xa[c], xb[c]);
  }

  template <class Dense>
  static double locate_level(const EventDef& e, Dense& dense, double a, double b) {
    const StateLevel& lv = *std::get_if<StateLevel>(&e.g);
    return locate_crossing(dense(), lv.component, lv.level, a, b, kEventTol);
  }

  // The first crossing of a state level in [t0, split], then [split, t1] (kNever: none).
  template <class Dense>
  double find_level(const EventDef& e, Dense& dense, double t0, double t1, const StateVec& x0, const StateVec& x1,
                    double split) const {
    const int c = std::get_if<StateLevel>(&e.g)->component;
    if (split <= t1) {
      const double ys = dense().at(split, c);
      if (crosses(e, x0[c], ys)) return locate_level(e, dense, t0, split);
      if (crosses(e, ys, x1[c])) return locate_level(e, dense, split, t1);
      return kNever;
    }
    return crosses(e, x0[c], x1[c]) ? locate_level(e, dense, t0, t1) : kNever;
  }

  // Step 5 for event i: located and recorded when inside (t0, t1]; returns whether it occurred.
  template <class Dense>
  bool at_step_end(std::size_t i, Dense& dense, double t0, double t1, const StateVec& x0, const StateVec& x1) {
    const EventDef& e = defs_[i];
    double t = kNever;
    if (std::holds_alternative<StateLevel>(e.g)) {  // each crossing, on either side of the split
      const int c = std::get_if<StateLevel>(&e.g)->component;
      const double mid = split_t_ < t1 ? split_t_ : kNever;
      bool any = false;
      double a = t0;
      double ya = x0[c];
      for (int part = 0; part < 2; ++part) {
        if (part == 1 && mid == kNever) break;
        const double b = part == 0 ? std::min(mid, t1) : t1;
        const double yb = b == t1 ? x1[c] : dense().at(b, c);
        if (crosses(e, ya, yb)) {
          const double tc = locate_level(e, dense, a, b);
          occur(i, Occurrence{tc, tc == t1 ? x1 : dense().at(tc)});
          any = true;
          if (e.once) break;
        }
        a = b;
        ya = yb;
      }
      return any;
    }
    if (const auto* f = std::get_if<StateFunction>(&e.g)) {
      if (!crosses_values(e.direction, f->g(x0), f->g(x1))) return false;
      const DenseSegment& seg = dense();
      auto g = [&](double tt) { return f->g(seg.at(tt)); };
      t = brent_root(g, t0, t1, g(t0), g(t1), kEventTol);
    } else if (const auto* at = std::get_if<AtTime>(&e.g)) {
      t = at->t;
    } else if (const auto* dep = std::get_if<AtDeployment>(&e.g)) {
      t = deploy_at_[dep->device];
    } else {
      return false;
    }
    if (!(t > t0 && t <= t1)) return false;
    StateVec x = t == jump_t_ ? jump_x_ : t == t1 ? x1 : dense().at(t);
    if (const auto* drop = std::get_if<DropMass>(&e.action)) {
      set_mass(x, mass(x) - drop->kg);
      jump_t_ = t;
      jump_x_ = x;
    }
    if (std::holds_alternative<LeaveRail>(e.action)) changes_.push_back(LeftRail{t});
    occur(i, Occurrence{t, x});
    return true;
  }

  // The repeating level's occurrences reached by t_end (state xe), each
  // located from the previous one. Returns true, with the last one's time and
  // state, when the last level was among them and ends the run.
  template <class Dense>
  bool repeat_levels(Dense& dense, double t0, const StateVec& x0, double t_end, const StateVec& xe, double* t_last,
                     StateVec* x_last) {
    const EventDef& e = defs_[rows_];
    const DistanceAlong& da = *std::get_if<DistanceAlong>(&e.g);
    double ta = t0, pa = along_of(da, x0);
    const double pe = along_of(da, xe);
    while (level_) {
      const double d = *level_;
      if (!(pe >= d)) return false;
      double t = ta;
      if (pa < d) t = locate_along(da, d, dense(), ta, t_end, pa - d, pe - d);
      StateVec x = t == t_end ? xe : dense().at(t);
      if (e.snap) x.segment<3>(0) += (d - along_of(da, x)) * da.direction;  // exactly d along, without interpolation residue
      occur(rows_, Occurrence{t, x, d});
      level_ = e.levels(++row_k_);
      ta = t;
      pa = d;
      if (!level_ && e.terminal) {
        *t_last = t;
        *x_last = x;
        return true;
      }
    }
    return false;
  }

  // The distance of x along a DistanceAlong's direction from its origin (the
  // vertical term only for a direction that has one: a line of sight).
  static double along_of(const DistanceAlong& da, const StateVec& x) {
    const Vec3& o = da.origin;
    const Vec3& dir = da.direction;
    double a = (x[kPosX] - o[kPosX]) * dir.x() + (x[kPosZ] - o[kPosZ]) * dir.z();
    if (dir.y() != 0.0) a += (x[kPosY] - o[kPosY]) * dir.y();
    return a;
  }

  // Where the distance along da's direction reaches `level` in [ta, tb] (ga, gb: the
  // distance less the level at the ends, of opposite signs): Newton with the slope.
  static double locate_along(const DistanceAlong& da, double level, const DenseSegment& seg, double ta, double tb,
                             double ga, double gb) {
    const Vec3& o = da.origin;
    const Vec3& dir = da.direction;
    const auto g = [&](double tt) {
      const auto [x, vx] = seg.at_with_slope(tt, 0);
      std::pair<double, double> v{(x - o[0]) * dir.x() - level, vx * dir.x()};
      if (dir.z() != 0.0) {
        const auto [z, vz] = seg.at_with_slope(tt, 2);
        v = {(x - o[0]) * dir.x() + (z - o[2]) * dir.z() - level, vx * dir.x() + vz * dir.z()};
      }
      if (dir.y() != 0.0) {
        const auto [y, vy] = seg.at_with_slope(tt, 1);
        v.first += (y - o[1]) * dir.y();
        v.second += vy * dir.y();
      }
      return v;
    };
    return newton_root(g, ta, tb, ga, gb, kEventTol);
  }

  void occur(std::size_t i, const Occurrence& o) {
    const EventDef& e = defs_[i];
    occurred_[i] = true;
    if (e.record) e.record(s_, o);
    if (e.listed && !listed_once_[i]) {
      listed_once_[i] = true;
      listed_.push_back({o.t, o.x, &e.name});
    }
  }

  void apply_deploy(std::size_t d) {
    applied_[d] = true;
    changes_.push_back(Deployed{d, deploy_at_[d], recovery_->devices()[d].inflation_time});
  }

  // The lists below hold each definition by its form (the constructor sorts
  // them), so a get_if on a definition of a list never fails.
  std::vector<EventDef> defs_;
  const Rhs& f_;
  Summary& s_;
  std::vector<char> occurred_, listed_once_;
  std::size_t split_ = kNone, rows_ = kNone;
  std::vector<std::size_t> triggers_, planes_, at_end_;
  std::optional<double> level_;  // the repeating level's next level
  long row_k_ = 1;
  const RecoveryForce* recovery_;  // the devices (nullptr: none)
  std::vector<double> deploy_at_;  // s, each recovery device's deployment (infinity: not triggered)
  std::vector<char> applied_;      // whether it is in mode_changes() (or the launch mode) yet
  std::vector<ModeChange> changes_;
  std::vector<Listed> listed_;
  double split_t_ = kNever;  // s, the splitting event's time in the current step (kNever: none)
  double jump_t_ = kNever;
  StateVec jump_x_;
  bool cut_pending_ = false;
  double cut_t_ = 0.0;
  StateVec cut_x_, cut_f_;
};

}  // namespace traj
