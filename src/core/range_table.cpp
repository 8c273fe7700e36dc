#include "traj/range_table.hpp"

#include <cmath>
#include <limits>

#include "force_model.hpp"
#include "traj/solve.hpp"
#include "traj/spin_drift.hpp"

namespace traj {

Sightline sightline(const Problem& p) {
  const Vec3 down = p.launch.downrange();
  const double a = p.sight.look_angle;
  const double ca = std::cos(a), sa = a == 0.0 ? 0.0 : std::sin(a);
  Sightline s;
  s.along = ca * down + sa * Vec3::UnitY();
  s.up = -sa * down + ca * Vec3::UnitY();
  s.right = Vec3(-down.z(), 0.0, down.x());
  s.origin = p.launch.position + p.sight.height * s.up;
  return s;
}

SightPoint sight_point(const Problem& p, const Sightline& los, double t, const StateVec& x, double mach) {
  SightPoint r;
  r.t = t;
  r.x = x;
  const Vec3 pos = position(x), v = velocity(x);
  const Vec3 from_launch = pos - p.launch.position;
  r.horizontal = from_launch.dot(p.launch.downrange());
  r.lateral = from_launch.dot(los.right);
  r.speed = v.norm();
  r.mach = mach;
  const Vec3 rel = pos - los.origin;
  r.distance = rel.dot(los.along);
  r.drop = -rel.dot(los.up);
  r.windage = rel.dot(los.right);
  r.drop_angle = std::atan2(r.drop, r.distance);
  r.windage_angle = std::atan2(r.windage, r.distance);
  r.energy = 0.5 * mass(x) * v.squaredNorm();
  r.path_angle = std::atan2(v.y(), std::hypot(v.x(), v.z()));
  r.spin_drift = spin_drift_at(p, t);  // the summary's function, at the point's time
  return r;
}

double target_plane_downrange(const Problem& p) {
  if (!p.target.distance) return std::numeric_limits<double>::quiet_NaN();
  const double a = p.sight.look_angle;
  return *p.target.distance * std::cos(a) - p.sight.height * (a == 0.0 ? 0.0 : std::sin(a));
}

Summary range_table(const Problem& problem, const RangeTableOptions& o, const RangeRowSink& sink) {
  // The rows end the flight, through the target plane.
  Problem flown;
  const bool through_target = o.through_target && problem.target.distance;
  if (through_target) {
    flown = problem;
    flown.target.distance.reset();
  }
  const Problem& p = through_target ? flown : problem;
  const Sightline los = sightline(p);
  const System sys(p);  // the Mach number of every row, closed form or not
  const SolveOptions so;
  const DownrangeSink rows = [&](double distance, const Sample& s) {
    RangeRow r = sight_point(p, los, s.t, s.x, sys.mach(s.x));
    r.distance = distance;  // exactly k * every (the state was put on its plane)
    if (sink) sink(r);
  };
  return solve(p, so, nullptr, DownrangeGrid{o.every, o.to, true}, rows);
}

}  // namespace traj
