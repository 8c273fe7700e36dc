#pragma once
// Events as data (after CVODE's root functions): each feature says which
// events it has, next to its force or definition (flight_events.cpp for
// the apex, the impact plane, the ground, the shooter's target plane and the downrange rows;
// forces/thrust.cpp for the rocket's; forces/recovery.cpp for the recovery
// devices' triggers and deployments), and the one event finder
// (event_finder.hpp) locates them all inside each step on its dense output.
// Private to the core.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <variant>

#include "traj/result.hpp"
#include "traj/status.hpp"
#include "traj/vec.hpp"

namespace traj {

inline constexpr double kEventTol = 1e-13;  // s, absolute tolerance of event times

// g(t, x) = 0 and how it is located (each form has its own root finder, as
// before events became data, so outputs stay the same to the last bit):
struct StateLevel {  // x[component] - level: Newton on the dense polynomial (locate_crossing)
  int component = 0;
  double level = 0.0;
};
struct DistanceAlong {  // distance from `origin` along the unit `direction` (horizontal, or a line of sight),
  Vec3 origin;          // minus a level that advances at each occurrence (EventDef::levels), or,
  Vec3 direction;       // without levels, the fixed `level` (a plane: the target's, terminal):
  double level = 0.0;   // Newton with the slope, each from the previous occurrence
};
struct StateFunction {  // any g(x): Brent's method on the dense output
  std::function<double(const StateVec&)> g;
};
struct AtTime {  // a fixed time (a breakpoint of the system, so a step ends on it); 0: at the launch
  double t = 0.0;
};
struct AtDeployment {  // when recovery device `device` deploys (known once its trigger is located)
  std::size_t device = 0;
};
struct WithEvent {  // at the occurrence of the named splitting event (the apex)
  std::string name;
};
using EventFunction = std::variant<StateLevel, DistanceAlong, StateFunction, AtTime, AtDeployment, WithEvent>;

// Which sign changes of g count.
enum class Crossing { rising, falling, any };

// What happens at an event.
struct NoAction {};
struct DeployDevice {  // a mode change: recovery device `device` deploys `delay` s after the event
  std::size_t device = 0;
  double delay = 0.0;
};
struct LeaveRail {};  // a mode change: the rail no longer guides the rocket
struct DropMass {     // a jump of the state: a spent stage takes its mass away
  double kg = 0.0;
};
using EventAction = std::variant<NoAction, DeployDevice, LeaveRail, DropMass>;

// One located event: its time, the state there (after its jump) and, for a
// DistanceAlong event, the level reached.
struct Occurrence {
  double t = 0.0;
  StateVec x = StateVec::Zero();
  double level = 0.0;
};

struct EventDef {
  std::string name;
  EventFunction g;
  Crossing direction = Crossing::any;
  std::optional<Status> terminal;  // the run ends at the event, with this status
  EventAction action = NoAction{};
  bool once = true;           // located until it first occurs (else at every occurrence: the apex of a loop)
  bool listed = true;         // in Summary::events (and an output row) at its first occurrence
  bool list_missing = false;  // listed without a point when the run ends before it
  bool splits = false;        // its time splits the step for the state levels after it (at most one: the apex)
  bool snap = false;          // the located state is put exactly on the level (the planes, the rows)
  // DistanceAlong: the level of occurrence k (k >= 1); none: no more (the last one is terminal, if set).
  std::function<std::optional<double>(long k)> levels;
  // What the feature keeps of an occurrence in the summary.
  std::function<void(Summary&, const Occurrence&)> record;
};

}  // namespace traj
