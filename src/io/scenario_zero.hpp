#pragma once
// launch.zero, the rifle's. derive() calls no solver: it leaves the bore of
// a scenario with a zero along the line of sight. The zero is a solve asked
// for once on that derived scenario (the parser asks for it on each
// scenario it reads); a varied point (io::Varier) flies with the nominal
// scenario's zero, the bore's angle above the line of sight, and re-solves
// it only when its values move the zero.
// Private to traj_io.
#include <optional>
#include <string_view>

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

// A varied point `s` (derived from values with a zero, not yet zeroed), as
// the rule says: flown with the base scenario's zero `nominal` (what
// solve_zero returned for it), or zeroed again when `rezero` (a varied path
// moves the zero) or there is no nominal. A scenario without a zero is left
// as it is.
void zero_point(Scenario& s, std::optional<double> nominal, bool rezero);

// Whether a varied value at `path` moves the zero: launch.zero itself and the
// sight height. Any other value flies with the rifle's zero as it is (a varied
// launch.look_angle tilts the line of sight and the bore together).
bool moves_zero(std::string_view path);

}  // namespace traj::io::detail
