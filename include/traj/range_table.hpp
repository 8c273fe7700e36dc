#pragma once
// Range tables: the flight at each multiple of a distance downrange (located
// on the dense output inside the step, never the nearest step), measured
// against the shooter's line of sight (Problem::sight): drop and windage,
// their angles seen from the sight, energy, Mach number, flight-path angle,
// and Litz's spin drift when the problem has a twist.
// SI throughout; the io layer converts (MOA, mil, inches).
#include <functional>
#include <limits>
#include <optional>

#include "traj/problem.hpp"
#include "traj/result.hpp"

namespace traj {

// The line of sight of a problem.
struct Sightline {
  Vec3 origin = Vec3::Zero();   // m, the sight: sight.height above the muzzle, perpendicular to the line
  Vec3 along = Vec3::UnitX();   // unit vector of the line: look_angle above the horizontal, along the azimuth
  Vec3 up = Vec3::UnitY();      // unit vector perpendicular to it in the vertical plane, upward
  Vec3 right = Vec3::UnitZ();   // horizontal unit vector to the right of the azimuth
};
Sightline sightline(const Problem& p);

// One row of a range table.
struct RangeRow {
  double distance = 0.0;       // m, downrange of the launch point along the azimuth (k * every)
  double t = 0.0;              // s
  StateVec x = StateVec::Zero();  // the state there
  double lateral = 0.0;        // m, to the right of the vertical plane of the azimuth through the launch point
  double speed = 0.0;          // m/s, |v|
  double mach = 0.0;           // |v - wind| / c, at the body's altitude
  double drop = 0.0;           // m, below the line of sight (perpendicular to it, in the vertical plane)
  double windage = 0.0;        // m, to the right of the line of sight
  double drop_angle = 0.0;     // rad, the drop seen from the sight: atan2(drop, distance along the line)
  double windage_angle = 0.0;  // rad, likewise
  double energy = 0.0;         // J, m v^2 / 2
  double path_angle = 0.0;     // rad, flight-path angle above the horizontal (negative descending)
  // m, Litz's estimate at t (traj::spin_drift_at: + right for a right-hand twist), when the
  // problem has a twist and drag; else none. Not part of windage: the point-mass flight does not drift.
  std::optional<double> spin_drift;
};

struct RangeTableOptions {
  double every = 0.0;  // m, > 0
  double to = std::numeric_limits<double>::infinity();  // m, the last row (infinite: to the end of the flight)
};

using RangeRowSink = std::function<void(const RangeRow&)>;

// Flies p and passes each row at k * every (k = 1, 2, ...; the distances
// of DownrangeGrid) in order. The run ends on the last row <= to
// (Status::downrange), or earlier at the impact or a limit: the summary
// says which.
Summary range_table(const Problem& p, const RangeTableOptions& o, const RangeRowSink& sink);

}  // namespace traj
