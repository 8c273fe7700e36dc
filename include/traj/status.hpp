#pragma once
// Why a run ended (after REBOUND's REB_STATUS): a value that reaches the user.
#include <string_view>

#include "traj/api.hpp"

namespace traj TRAJ_API {

enum class Status {
  impact,          // crossed the target plane descending
  ground,          // fell to the ground (y = 0) without reaching a higher target plane
  max_time,        // reached solver.max_time before impact
  max_steps,       // used solver.max_steps before impact
  step_underflow,  // adaptive step fell below the minimum step
  non_finite,      // the state became NaN or infinite
  no_liftoff,      // a rocket held on the pad never had thrust above its weight; ends at burnout
  downrange,       // reached the last downrange distance asked for (a range table's --to)
  target,          // reached the shooter's vertical target plane (TargetDef::distance)
};

constexpr std::string_view to_string(Status s) {
  switch (s) {
    case Status::impact: return "impact";
    case Status::ground: return "ground";
    case Status::max_time: return "max_time";
    case Status::max_steps: return "max_steps";
    case Status::step_underflow: return "step_underflow";
    case Status::non_finite: return "non_finite";
    case Status::no_liftoff: return "no_liftoff";
    case Status::downrange: return "downrange";
    case Status::target: return "target";
  }
  return "unknown";
}

}  // namespace traj
