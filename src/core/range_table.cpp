#include "traj/range_table.hpp"

#include <cmath>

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

Summary range_table(const Problem& p, const RangeTableOptions& o, const RangeRowSink& sink) {
  const Sightline los = sightline(p);
  const System sys(p);  // the Mach number of every row, closed form or not
  const Vec3 r0 = p.launch.position;
  const SolveOptions so;
  const DownrangeSink rows = [&](double distance, const Sample& s) {
    RangeRow r;
    r.distance = distance;
    r.t = s.t;
    r.x = s.x;
    const Vec3 pos = position(s.x), v = velocity(s.x);
    r.lateral = (pos - r0).dot(los.right);
    r.speed = v.norm();
    r.mach = sys.mach(s.x);
    const Vec3 rel = pos - los.origin;
    const double range = rel.dot(los.along);
    r.drop = -rel.dot(los.up);
    r.windage = rel.dot(los.right);
    r.drop_angle = std::atan2(r.drop, range);
    r.windage_angle = std::atan2(r.windage, range);
    r.energy = 0.5 * mass(s.x) * v.squaredNorm();
    r.path_angle = std::atan2(v.y(), std::hypot(v.x(), v.z()));
    r.spin_drift = spin_drift_at(p, s.t);  // the summary's function, at the row's time
    if (sink) sink(r);
  };
  return solve(p, so, nullptr, DownrangeGrid{o.every, o.to}, rows);
}

}  // namespace traj
