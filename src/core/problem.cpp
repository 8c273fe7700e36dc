#include "traj/problem.hpp"

namespace traj {

Vec3 WindDef::at(double altitude) const {
  Vec3 w = velocity;
  for (const WindLayer& layer : layers) {
    if (altitude < layer.altitude) break;
    w = layer.velocity;
  }
  return w;
}

}  // namespace traj
