#include "traj/problem.hpp"

namespace traj {

Vec3 WindDef::at(const Vec3& position) const {
  for (const WindSegment& s : segments) {
    if (position.x() < s.until) return s.velocity;
  }
  if (!segments.empty()) return velocity;
  const double altitude = position.y();
  Vec3 w = velocity;
  for (const WindLayer& layer : layers) {
    if (altitude < layer.altitude) break;
    w = layer.velocity;
  }
  return w;
}

}  // namespace traj
