#include "forces/coriolis.hpp"

#include <cmath>

namespace traj {

Vec3 earth_rotation_vector(const EarthDef& e) {
  const double c = std::cos(e.latitude);
  return e.rotation * Vec3(c * std::cos(e.azimuth), std::sin(e.latitude), -c * std::sin(e.azimuth));
}

}  // namespace traj
