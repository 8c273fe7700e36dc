#pragma once
// launch.zero, the rifle's. derive() calls no solver: it leaves the bore of
// a scenario with a zero along the line of sight. The zero is a solve asked
// for on that derived scenario: by the parser on each scenario it reads,
// and by io::Varier on each varied point.
// Private to traj_io.
#include "traj/io/scenario.hpp"

namespace traj::io::detail {

// The zero of `s` (derived from values with a zero, not yet zeroed): the
// bore's angle above the line of sight (rad) whose trajectory crosses a
// level line of sight at launch.zero (traj::aim_zero, each candidate derived
// from s.values by io::launch_family); then s is flown at it (fly_zeroed).
// Throws InputError (on launch.zero, or on launch.look_angle when the look
// angle tilts the bore past 90 deg) when there is none.
double solve_zero(Scenario& s);

// `s` (derived from values with a zero, not yet zeroed) flown with the bore
// `sight_angle` (rad) above its line of sight: derived again with
// launch.angle = sight_angle + launch.look_angle in place of the zero. s.values
// stay what the user wrote (with the zero). Throws InputError on
// launch.look_angle when that elevation is beyond 90 deg.
void fly_zeroed(Scenario& s, double sight_angle);

}  // namespace traj::io::detail
