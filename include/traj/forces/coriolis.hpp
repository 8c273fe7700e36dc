#pragma once
// The Earth's rotation seen from traj's local frame, which turns with the
// Earth: x downrange (along the bearing `azimuth`), y up, z to the right
// (x cross y = z, so z points 90 deg clockwise of x seen from above).
//
// In that frame the Earth's angular velocity is
//   Omega = |Omega| (cos(lat) cos(az), sin(lat), -cos(lat) sin(az))
// (north = cos(az) x - sin(az) z, east = sin(az) x + cos(az) z), and a body
// moving at v (relative to the ground) feels the Coriolis acceleration
//   a = -2 Omega x v,
// whose vertical part for eastward motion, 2 |Omega| cos(lat) v_east, is the
// Eotvos effect. The centrifugal acceleration -Omega x (Omega x R) at the
// launch site is part of the local gravity g (g is measured, and defined, as
// the apparent gravity); its change over the flight, |Omega|^2 |r| = 5.3e-9
// s^-2 times the distance, is 1.6e-4 m/s^2 at 30 km and is left out, as are
// the change of g with height (2 g h / R: 0.03 m/s^2 at 10 km) and the
// Earth's curvature, which are larger.
#include "traj/vec.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

// rad/s, the Earth's sidereal rotation rate (WGS 84).
inline constexpr double kEarthRotationRate = 7.292115e-5;

struct EarthDef {
  double latitude = 0.0;                 // rad, north positive, in [-pi/2, pi/2]
  double azimuth = 0.0;                  // rad, bearing of +x from true north, clockwise seen from above
  double rotation = kEarthRotationRate;  // rad/s, the rotation rate (0: no Coriolis acceleration)
};

// Omega in traj's frame (rad/s), as above.
Vec3 earth_rotation_vector(const EarthDef& e);

}  // namespace traj
