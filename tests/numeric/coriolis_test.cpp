// The Earth's rotation: traj's numeric solver with the Coriolis acceleration
// against the textbook first-order results (e.g. Landau & Lifshitz,
// Mechanics, section 39, problem 1; J. R. Taylor, Classical Mechanics,
// section 9.8), in vacuum so that the deflection is the rotation's alone.
//
// The textbook formulas are first order in Omega. The exact flight differs
// from them by relative terms of order (Omega t)^2 (5.5e-7 at t = 10 s) or,
// where a first-order change of the flight time enters, Omega t times
// Omega v / g: each tolerance below names the term it covers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "force_model.hpp"
#include "traj/forces/coriolis.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kW = kEarthRotationRate;
constexpr double kG = 9.8;
// Relative, textbook vs numeric for ~10 s flights: the neglected (Omega t)^2 = 5.5e-7.
constexpr double kFirstOrderRel = 1e-6;

Problem vacuum(double latitude_deg, double azimuth_deg) {
  Problem p;
  p.gravity = kG;
  EarthDef e;
  e.latitude = latitude_deg * kPi / 180.0;
  e.azimuth = azimuth_deg * kPi / 180.0;
  p.earth = e;
  return p;
}

Summary run(const Problem& p) {
  const Summary s = solve(p, SolveOptions{}, nullptr);
  EXPECT_EQ(s.status, Status::impact);
  if (!s.impact) throw std::runtime_error("no impact");  // gtest reports it as a failure
  EXPECT_EQ(s.solver, SolverKind::numeric);  // the closed form has no Coriolis term
  return s;
}

TEST(CoriolisTest, RotationVectorInTheFrame) {
  // At 45 deg N with +x pointing east: Omega = |Omega| (0, sin 45, -cos 45), i.e.
  // no component east, the north component along -z (z is to the right of east: south).
  EarthDef e;
  e.latitude = kPi / 4;
  e.azimuth = kPi / 2;
  const Vec3 w = earth_rotation_vector(e);
  EXPECT_NEAR(w.x(), 0.0, 1e-20);
  EXPECT_NEAR(w.y(), kW * std::sqrt(0.5), 1e-20);
  EXPECT_NEAR(w.z(), -kW * std::sqrt(0.5), 1e-20);
  // At the north pole the axis is straight up whatever the azimuth.
  e.latitude = kPi / 2;
  e.azimuth = 1.234;
  EXPECT_NEAR((earth_rotation_vector(e) - Vec3(0, kW, 0)).norm(), 0.0, 1e-20);
}

TEST(CoriolisTest, DroppedBodyFallsEast) {
  // Dropped from h at latitude phi: east deflection (1/3) Omega g t^3 cos(phi), t = sqrt(2 h / g).
  for (const double lat : {0.0, 30.0, 45.0, -60.0}) {
    Problem p = vacuum(lat, 90.0);  // +x east
    const double h = 500.0;
    p.launch.position = Vec3(0, h, 0);
    const Summary s = run(p);
    const double t = std::sqrt(2 * h / kG);
    const double east = kW * kG * t * t * t * std::cos(lat * kPi / 180) / 3.0;
    SCOPED_TRACE(lat);
    EXPECT_NEAR(s.impact->x[0], east, kFirstOrderRel * east);
  }
}

TEST(CoriolisTest, VerticalShotLandsWest) {
  // Shot straight up at v0 and back down: west deflection (4/3) Omega cos(phi) v0^3 / g^2.
  for (const double az : {90.0, 0.0, 200.0}) {
    Problem p = vacuum(45.0, az);
    const double v0 = 50.0;
    p.launch.velocity = Vec3(0, v0, 0);
    p.launch.direction = Vec3::UnitY();
    const Summary s = run(p);
    const double west = 4.0 / 3.0 * kW * std::cos(kPi / 4) * v0 * v0 * v0 / (kG * kG);
    // The west unit vector in the frame, from the bearing of +x: east = sin(az) x + cos(az) z.
    const double a = az * kPi / 180;
    const Vec3 west_dir(-std::sin(a), 0.0, -std::cos(a));
    const Vec3 r(s.impact->x[0], 0.0, s.impact->x[2]);
    SCOPED_TRACE(az);
    EXPECT_NEAR(r.dot(west_dir), west, kFirstOrderRel * west);
    // Nothing north-south at first order: the residual is second order, (Omega t) of the west one.
    EXPECT_LT((r - r.dot(west_dir) * west_dir).norm(), 1e-3 * west);
  }
}

// Fired horizontally at v from height h, at 45 deg N. To first order in Omega
// the lateral (rightward) offset at time t is
//   z1(t) = Omega_y v t^2 + Omega_x g t^3 / 3,
// with Omega_y = |Omega| sin(phi) and Omega_x = |Omega| cos(phi) cos(az).
double linear_drift(double t, double v, double lat, double az) {
  return kW * std::sin(lat) * v * t * t + kW * std::cos(lat) * std::cos(az) * kG * t * t * t / 3.0;
}

TEST(CoriolisTest, HorizontalShotDriftsRightInTheNorth) {
  const double v = 800.0, h = 20.0, lat = kPi / 4;
  // Fired north: the second-order terms of z vanish (they carry sin(az)), so the
  // first neglected ones are third order, (Omega t)^2 = 2e-8 relative at t = 2 s;
  // evaluating at the numeric impact time removes the flight time's own
  // second-order change (2 (Omega t)(Omega v / g) sin cos = 6e-7 otherwise).
  {
    Problem p = vacuum(45.0, 0.0);
    p.launch.position = Vec3(0, h, 0);
    p.launch.velocity = Vec3(v, 0, 0);
    const Summary s = run(p);
    const double z = linear_drift(s.impact->t, v, lat, 0.0);
    EXPECT_GT(s.impact->x[2], 0.16);  // right, about 17 cm
    EXPECT_NEAR(s.impact->x[2], z, 1e-7 * z);
    // The flight time differs from the vacuum one at second order only.
    EXPECT_NEAR(s.impact->t, std::sqrt(2 * h / kG), 1e-6 * s.impact->t);
  }
  // Fired east: the Eotvos effect lifts the shot (first order), so the time
  // changes; at that time z1 still holds to the second-order term
  // Omega g t^2 cos(phi) / (6 v) = 4e-7 relative.
  {
    Problem p = vacuum(45.0, 90.0);
    p.launch.position = Vec3(0, h, 0);
    p.launch.velocity = Vec3(v, 0, 0);
    const Summary s = run(p);
    const double z = linear_drift(s.impact->t, v, lat, kPi / 2);
    EXPECT_NEAR(s.impact->x[2], z, 2e-6 * z);
    // Eotvos: the flight is longer than in vacuum by about Omega cos(phi) v t / g.
    const double t0 = std::sqrt(2 * h / kG);
    EXPECT_NEAR(s.impact->t - t0, kW * std::cos(lat) * v * t0 / kG, 0.05 * (s.impact->t - t0));
  }
  // South of the equator the drift is to the left.
  {
    Problem p = vacuum(-45.0, 0.0);
    p.launch.position = Vec3(0, h, 0);
    p.launch.velocity = Vec3(v, 0, 0);
    const Summary s = run(p);
    const double z = linear_drift(s.impact->t, v, -lat, 0.0);
    EXPECT_LT(s.impact->x[2], -0.16);
    EXPECT_NEAR(s.impact->x[2], z, 1e-7 * std::fabs(z));
  }
}

TEST(CoriolisTest, ZeroRotationIsNoEarth) {
  // rotation 0 adds no force: the flight is bit for bit the one without an Earth block,
  // on the fast drag path and on the general one (ISA air).
  for (const bool isa : {false, true}) {
    Problem p;
    p.body.mass = 43.5;
    p.body.diameter = 0.155;
    p.body.area = kPi * 0.155 * 0.155 / 4;
    p.drag = DragDef{QuadraticDrag{ConstantCd{0.3}}};
    if (isa) p.atmosphere.model = AtmosphereModel::isa;
    p.launch.velocity = 800.0 * Vec3(std::cos(kPi / 4), std::sin(kPi / 4), 0);
    p.solver.max_time = 300.0;  // a 70 s flight
    const Summary a = solve(p, SolveOptions{}, nullptr);
    ASSERT_TRUE(a.impact.has_value());
    EarthDef e;
    e.latitude = 0.7;
    e.azimuth = 1.1;
    e.rotation = 0.0;
    p.earth = e;
    const Summary b = solve(p, SolveOptions{}, nullptr);
    ASSERT_TRUE(b.impact.has_value());
    EXPECT_EQ(a.impact->x, b.impact->x);
    EXPECT_EQ(a.steps, b.steps);
    // And with the rotation on, it does move.
    p.earth->rotation = kEarthRotationRate;
    const Summary c = solve(p, SolveOptions{}, nullptr);
    ASSERT_TRUE(c.impact.has_value());
    EXPECT_GT(std::fabs(c.impact->x[2] - a.impact->x[2]), 1.0);
  }
}

TEST(CoriolisTest, CoriolisDoesNoWork) {
  // -2 Omega x v is perpendicular to v: in vacuum the energy is conserved.
  Problem p = vacuum(45.0, 30.0);
  p.launch.velocity = Vec3(500, 500, 0);
  p.solver.max_time = 200.0;  // a 72 s flight
  const Summary s = run(p);
  const double v0 = p.launch.velocity.norm();
  EXPECT_NEAR(velocity(s.impact->x).norm(), v0, 1e-9 * v0);  // impact at the launch height
}

}  // namespace
}  // namespace traj
