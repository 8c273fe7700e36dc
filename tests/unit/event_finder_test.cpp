// The event finder (src/core/event_finder.hpp) over definitions given as
// data, driven by the real driver loop on a body in vacuum, whose height
// y(t) = v t - g t^2 / 2 has known roots (DOP853's dense output reproduces a
// quadratic to rounding): located to the tolerance, direction filtering, a
// terminal event ending the run with its status, a state jump and a mode
// change (a deployment) taking effect after the event.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "driver.hpp"
#include "event_finder.hpp"
#include "force_model.hpp"
#include "integrators/dop853.hpp"

namespace traj {
namespace {

constexpr double kTimeTol = 1e-12;   // s: kEventTol (1e-13) and the rounding of t ~ 1 s
constexpr double kStateTol = 1e-9;   // m, m/s: the integration's own error (rtol 1e-11)
constexpr double kVy = 10.0;         // m/s, launch speed, straight up
constexpr double kG = 9.8;           // m/s^2
constexpr double kMass = 2.0;        // kg

Problem vacuum_up() {
  Problem p;
  p.body.mass = kMass;
  p.body.diameter = 0.1;
  p.body.area = 0.00785;
  p.launch.velocity = Vec3(0.0, kVy, 0.0);
  p.gravity = kG;
  p.solver.force_numeric = true;
  p.solver.max_time = 3.0;
  return p;
}

// The times where y = level, rising and falling.
double rising_root(double level) { return (kVy - std::sqrt(kVy * kVy - 2 * kG * level)) / kG; }
double falling_root(double level) { return (kVy + std::sqrt(kVy * kVy - 2 * kG * level)) / kG; }

// One run's system and mode, and the right-hand side in that mode.
struct FlightRun {
  explicit FlightRun(const Problem& p) : sys(p), mode(sys.launch_mode()) {}
  const System sys;
  FlightMode mode;
  const Rhs f{sys, mode};
};

// The smallest observer around the finder: the events it lists, in order.
class TestObserver {
 public:
  TestObserver(std::vector<EventDef> defs, const Rhs& f) : finder_(std::move(defs), f, s_) {}
  bool starts_on_target() { return false; }
  template <class Dense>
  bool step(double t0, double t1, const StateVec& x0, const StateVec&, const StateVec& x1, const StateVec& f1,
            Dense&& dense) {
    const EventFinder::Outcome out = finder_.step(t0, t1, x0, x1, f1, dense);
    for (const EventFinder::Listed& e : finder_.listed()) s_.events.push_back({*e.name, EventPoint{e.t, e.x}});
    if (out.ended) finish(*out.ended, out.t_end, out.x_end);
    return out.ended.has_value();
  }
  bool cut(double& t, StateVec& x) { return finder_.cut(t, x); }
  const std::vector<ModeChange>& mode_changes() const { return finder_.mode_changes(); }
  void finish(Status why, double t, const StateVec& x) {
    s_.status = why;
    s_.final_state = {t, x};
  }
  const Summary& summary() const { return s_; }
  const FlightEvent* event(const std::string& name, int nth = 0) const {
    for (const FlightEvent& e : s_.events)
      if (e.name == name && nth-- == 0) return &e;
    return nullptr;
  }

 private:
  Summary s_;
  EventFinder finder_;
};

// The apex, as flight_events() registers it: it splits the step, so that a
// level crossed rising and falling within one step is seen both times.
EventDef apex() {
  EventDef e;
  e.name = "apex";
  e.g = StateLevel{4, 0.0};
  e.direction = Crossing::falling;
  e.once = false;
  e.splits = true;
  e.listed = false;
  return e;
}

EventDef level(std::string name, double y, Crossing c) {
  EventDef e;
  e.name = std::move(name);
  e.g = StateLevel{1, y};
  e.direction = c;
  return e;
}

TEST(EventFinderTest, LocatesAKnownRootToTheTolerance) {
  const Problem p = vacuum_up();
  FlightRun run(p);
  TestObserver obs({apex(), level("up", 3.0, Crossing::rising), level("down", 3.0, Crossing::falling)}, run.f);
  drive<Dop853>(p, run.f, run.mode, obs);
  ASSERT_NE(obs.event("up"), nullptr);
  ASSERT_NE(obs.event("down"), nullptr);
  EXPECT_NEAR(obs.event("up")->point->t, rising_root(3.0), kTimeTol);
  EXPECT_NEAR(obs.event("down")->point->t, falling_root(3.0), kTimeTol);
  EXPECT_NEAR(position(obs.event("down")->point->x).y(), 3.0, kStateTol);
  EXPECT_EQ(obs.summary().status, Status::max_time);  // no terminal event: the run goes on
}

TEST(EventFinderTest, DirectionFiltersTheCrossings) {
  const Problem p = vacuum_up();
  FlightRun run(p);
  EventDef any = level("any", 2.0, Crossing::any);
  any.once = false;
  any.listed = false;  // listed once only: counted through record
  int count = 0;
  std::vector<double> times;
  any.record = [&](Summary&, const Occurrence& o) {
    ++count;
    times.push_back(o.t);
  };
  TestObserver obs({apex(), level("rising", 2.0, Crossing::rising), level("falling", 2.0, Crossing::falling), any}, run.f);
  drive<Dop853>(p, run.f, run.mode, obs);
  ASSERT_NE(obs.event("rising"), nullptr);
  ASSERT_NE(obs.event("falling"), nullptr);
  EXPECT_NEAR(obs.event("rising")->point->t, rising_root(2.0), kTimeTol);
  EXPECT_NEAR(obs.event("falling")->point->t, falling_root(2.0), kTimeTol);
  EXPECT_EQ(obs.event("rising", 1), nullptr);  // once: no second occurrence
  ASSERT_EQ(count, 2);                          // "any" sees both
  EXPECT_NEAR(times[0], rising_root(2.0), kTimeTol);
  EXPECT_NEAR(times[1], falling_root(2.0), kTimeTol);
}

TEST(EventFinderTest, ATerminalPlaneBeforeTheApexEndsTheRunWithoutIt) {
  // A plate crossed on the way up, in the step that also holds the apex (found by
  // fuzz_pipeline: a rifle zeroed far beyond its target kept an apex after its end).
  const Problem p = vacuum_up();
  FlightRun run(p);
  EventDef apex_listed = apex();
  apex_listed.record = [](Summary& s, const Occurrence& o) { s.apex = EventPoint{o.t, o.x}; };  // as flight_events
  const double h_apex = kVy * kVy / (2 * kG), level_y = h_apex - 1e-6;  // crossed just before the apex
  EventDef plate = level("plate", level_y, Crossing::rising);
  plate.terminal = Status::target;
  TestObserver obs({apex_listed, plate}, run.f);
  drive<Dop853>(p, run.f, run.mode, obs);
  EXPECT_EQ(obs.summary().status, Status::target);
  EXPECT_NEAR(obs.summary().final_state.t, rising_root(level_y), 1e-6);  // a root near the apex is flat in t
  EXPECT_FALSE(obs.summary().apex.has_value()) << obs.summary().apex->t;  // the run ended before it
}

TEST(EventFinderTest, ATerminalEventEndsTheRunWithItsStatus) {
  const Problem p = vacuum_up();
  FlightRun run(p);
  EventDef plane = level("plane", 1.0, Crossing::falling);
  plane.terminal = Status::ground;
  plane.snap = true;
  TestObserver obs({apex(), plane, level("later", -1.0, Crossing::falling)}, run.f);
  drive<Dop853>(p, run.f, run.mode, obs);
  EXPECT_EQ(obs.summary().status, Status::ground);
  EXPECT_NEAR(obs.summary().final_state.t, falling_root(1.0), kTimeTol);
  EXPECT_EQ(position(obs.summary().final_state.x).y(), 1.0);  // snapped onto the level
  EXPECT_EQ(obs.event("later"), nullptr);                      // nothing after the end
}

TEST(EventFinderTest, AStateJumpTakesEffectAtItsTime) {
  const Problem p = vacuum_up();
  FlightRun run(p);
  EventDef drop;
  drop.name = "drop";
  drop.g = AtTime{0.5};
  drop.action = DropMass{0.5};
  TestObserver obs({drop}, run.f);
  drive<Dop853>(p, run.f, run.mode, obs);
  ASSERT_NE(obs.event("drop"), nullptr);
  EXPECT_EQ(obs.event("drop")->point->t, 0.5);
  EXPECT_EQ(mass(obs.event("drop")->point->x), kMass - 0.5);  // its point: after the jump
  EXPECT_EQ(mass(obs.summary().final_state.x), kMass - 0.5);  // and the run goes on from it
}

TEST(EventFinderTest, AModeChangeTakesEffectAfterTheEvent) {
  // A parachute deployed when descending through 3 m: free fall before, drag after.
  Problem p = vacuum_up();
  RecoveryDevice chute;
  chute.name = "chute";
  chute.cd_area = 0.5;
  chute.kind = DeployKind::altitude;
  chute.altitude = 3.0;
  p.recovery.push_back(chute);
  p.atmosphere.constant.density = 1.225;
  EventDef trigger = level("trigger", 3.0, Crossing::falling);
  trigger.action = DeployDevice{0, 0.0};
  trigger.listed = false;
  EventDef deployed;
  deployed.name = "deployed";
  deployed.g = AtDeployment{0};
  EventDef plane = level("ground", 0.0, Crossing::falling);
  plane.terminal = Status::impact;
  FlightRun run(p);
  TestObserver obs({apex(), trigger, deployed, plane}, run.f);
  drive<Dop853>(p, run.f, run.mode, obs);
  const double t3 = falling_root(3.0);
  ASSERT_NE(obs.event("deployed"), nullptr);
  EXPECT_NEAR(obs.event("deployed")->point->t, t3, kTimeTol);
  EXPECT_NEAR(run.mode.deployed_at[0], t3, kTimeTol);  // the run's mode, changed by the driver
  // Up to the event the fall is free: the speed there is vacuum's.
  EXPECT_NEAR(velocity(obs.event("deployed")->point->x).y(), kVy - kG * t3, kStateTol);
  // After it the chute's drag slows the fall: the ground is reached later than in vacuum.
  EXPECT_EQ(obs.summary().status, Status::impact);
  EXPECT_GT(obs.summary().final_state.t, falling_root(0.0) + 0.01);
  EXPECT_GT(velocity(obs.summary().final_state.x).y(), -(kVy + 0.0));  // slower than vacuum's -10 m/s
}

}  // namespace
}  // namespace traj
