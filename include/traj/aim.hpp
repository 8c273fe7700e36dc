#pragma once
// Firing solutions: the launch elevation (or speed) that puts the impact on a
// given point, with whatever forces the problem has (each candidate is flown
// with solve()). Bracket by scanning, then Brent; the maximum-range angle is
// found first so the low and high arcs are solved separately, even where
// they merge. Every answer is flown once more and its miss distance reported.
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "traj/problem.hpp"
#include "traj/range_table.hpp"
#include "traj/result.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

struct AimTarget {
  double x = 0.0;           // m, downrange offset from the launch point (along +x)
  double y = 0.0;           // m, altitude of the target (the impact plane)
  std::optional<double> z;  // m, lateral offset (+z); when given the azimuth is solved too
};

struct AimOptions {
  double angle_tol = 1e-11;       // rad, root and maximum tolerance on the elevation
  double speed_tol = 1e-10;       // m/s, root tolerance on the speed
  double miss_tol = 1e-6;         // m, a flown answer missing by more is not a hit
  double min_angle = -1.5707963267948966;  // rad (-90 deg), scanned elevations
  double max_angle = 1.5707963267948966;   // rad (90 deg): short high arcs need near-vertical shots
  int scan_points = 181;          // elevations in the bracketing scan (1 deg apart)
  double max_speed = 1e4;         // m/s, the largest speed tried by aim_speed
};

struct AimSolution {
  std::string_view arc;  // "low", "high", "max" (the arcs merge at maximum range), or "speed"
  double angle = 0.0;    // rad, elevation
  double azimuth = 0.0;  // rad, from +x toward +z
  double speed = 0.0;    // m/s
  Summary flight;        // the verifying flight
  double miss = 0.0;     // m, horizontal distance from the impact to the target
};

struct AimResult {
  bool reachable = false;
  std::vector<AimSolution> solutions;  // ascending elevation (angle mode)
  double max_range = 0.0;              // m, angle mode: the best horizontal distance at this speed
  double max_range_angle = 0.0;        // rad, where it is reached
  double speed_tried = 0.0;            // m/s, speed mode: the largest speed flown
};

// The launch as speed, elevation and azimuth (what aim varies).
struct LaunchPolar {
  double speed = 0.0, angle = 0.0, azimuth = 0.0;  // m/s, rad, rad
};
// The problem's launch; a launch at rest (a rocket) gives the angles of its direction.
LaunchPolar launch_polar(const Problem& p);

// How each candidate becomes a problem: the scenario with the launch `l` and
// the impact plane at `target_height` (m; none: the scenario's own planes,
// a shooter's scenario perhaps without a ground), or empty when the scenario
// does not allow that launch. A scenario's family comes from its typed values and
// the one derivation (io::launch_family), so a rocket's direction, a
// declared launch case and every derived field follow the candidate.
using LaunchFamily = std::function<std::optional<Problem>(const LaunchPolar& l, std::optional<double> target_height)>;

// Elevation(s) at the problem's launch speed (and azimuth, unless target.z is given).
AimResult aim_angle(const Problem& p, const LaunchFamily& family, const AimTarget& t, const AimOptions& o = {});
// Speed at the problem's elevation (and azimuth, unless target.z is given).
AimResult aim_speed(const Problem& p, const LaunchFamily& family, const AimTarget& t, const AimOptions& o = {});

struct MaxRange {
  double angle = 0.0;  // rad
  double range = 0.0;  // m, horizontal distance to the impact on the target plane
  Summary flight;
};
// The elevation of maximum range at the problem's speed, azimuth and target height.
// Throws std::domain_error when no elevation reaches the target plane.
MaxRange max_range(const Problem& p, const LaunchFamily& family, const AimOptions& o = {});

// Zeroing: the elevation whose trajectory crosses the line of sight
// (Problem::sight) `distance` downrange, on the low arc (the lowest such
// elevation: a rifle's zero, never a lobbed shot). The zero is the rifle's,
// found with the line of sight level (look_angle 0, everything else as the
// problem has it); a look angle then tilts rifle and sight together, so
// `angle` = look_angle + `sight_angle`. Brent's method on the drop at
// `distance` (a range-table row, located on the dense output), bracketed
// from the vacuum estimate; the answer is flown once more and found when
// its |drop| <= o.miss_tol.
struct ZeroSolution {
  bool found = false;
  double angle = 0.0;        // rad, launch elevation above the horizontal
  double sight_angle = 0.0;  // rad, the bore above the line of sight
  double miss = 0.0;         // m, |drop| at `distance` of the verifying flight (line of sight level); NaN: not reached
  RangeRow at_zero;          // that flight's row at `distance` (aim_target: its hit on the target plane)
};
ZeroSolution aim_zero(const Problem& p, const LaunchFamily& family, double distance, const AimOptions& o = {});

// Aiming at the target plane (TargetDef::distance): the elevation, at the
// problem's speed and azimuth and with its look angle, whose flight strikes
// the target plane on the line of sight (drop 0), the lowest such; found as
// the zero is (the same bracket and Brent's method), on the hit of each
// candidate's flight (Summary::target). `at_zero` is the verifying hit,
// `miss` its |drop|; not found without a target distance.
ZeroSolution aim_target(const Problem& p, const LaunchFamily& family, const AimOptions& o = {});

}  // namespace traj
