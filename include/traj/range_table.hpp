#pragma once
// Range tables: the flight at each multiple of a distance along the line of
// sight (located on the dense output inside the step, never the nearest
// step), measured against the shooter's line of sight (Problem::sight): drop and windage,
// their angles seen from the sight, energy, Mach number, flight-path angle,
// and Litz's spin drift when the problem has a twist.
// SI throughout; the io layer converts (MOA, mil, inches).
#include <functional>
#include <limits>
#include <optional>

#include "traj/problem.hpp"
#include "traj/result.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

// The line of sight of a problem.
struct Sightline {
  Vec3 origin = Vec3::Zero();   // m, the sight: sight.height above the muzzle, perpendicular to the line
  Vec3 along = Vec3::UnitX();   // unit vector of the line: look_angle above the horizontal, along the azimuth
  Vec3 up = Vec3::UnitY();      // unit vector perpendicular to it in the vertical plane, upward
  Vec3 right = Vec3::UnitZ();   // horizontal unit vector to the right of the azimuth
};
Sightline sightline(const Problem& p);

// The state x at time t measured against the line of sight `los` of p
// (`mach`: the caller's, from its system); `distance` is x's range along the line.
SightPoint sight_point(const Problem& p, const Sightline& los, double t, const StateVec& x, double mach);

// Where the vertical target plane (TargetDef::distance, a slant range along
// the line of sight) lies: its horizontal distance downrange of the launch
// point along the azimuth, D cos(look) - sight.height sin(look). NaN without a target distance.
double target_plane_downrange(const Problem& p);

// One row of a range table: the flight where it crosses the plane
// perpendicular to the line of sight at the row's range (SightPoint::distance).
using RangeRow = SightPoint;

struct RangeTableOptions {
  double every = 0.0;  // m, > 0
  double to = std::numeric_limits<double>::infinity();  // m, the last row (infinite: to the end of the flight)
  bool through_target = false;  // the rows end the flight, not the target plane (a table asked up to a distance)
};

using RangeRowSink = std::function<void(const RangeRow&)>;

// Flies p and passes each row at k * every (k = 1, 2, ...; the distances
// of DownrangeGrid, along the line of sight) in order. The run ends on the
// last row <= to (Status::downrange), or earlier at the impact, the target
// plane (unless through_target: then the flight passes it, the rows decide)
// or a limit: the summary says which.
Summary range_table(const Problem& p, const RangeTableOptions& o, const RangeRowSink& sink);

}  // namespace traj
