// Recovery devices against closed forms: the descent under a canopy tends to
// sqrt(2 m g / (rho C_D A)), a deployment lands exactly on its trigger
// (altitude, apogee + delay, burnout + ejection delay), and in a constant wind
// the body drifts with the air.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kTerminalRel = 1e-4;  // landing speed vs the canopy's terminal speed (issue promise)
constexpr double kTimeTol = 1e-9;      // s, event times
constexpr double kAltTol = 1e-6;       // m, deployment altitude
constexpr double kG = 9.8, kRho = 1.2;

// A 2 kg body with drag C_D 0.5 on 0.01 m^2 dropped from h in constant air.
Problem drop(double h) {
  Problem p;
  p.gravity = kG;
  p.body.mass = 2.0;
  p.body.area = 0.01;
  p.body.diameter = 0.1;
  p.drag = DragDef{QuadraticDrag{ConstantCd{0.5}}};
  p.atmosphere.model = AtmosphereModel::constant;
  p.atmosphere.constant.density = kRho;
  p.launch.position = Vec3(0, h, 0);
  p.solver.max_time = 2000;
  return p;
}

RecoveryDevice chute(DeployKind k, double cd_area) {
  RecoveryDevice d;
  d.name = "main";
  d.kind = k;
  d.cd_area = cd_area;
  return d;
}

const FlightEvent* find(const Summary& s, std::string_view name) {
  for (const FlightEvent& e : s.events)
    if (e.name == name) return &e;
  return nullptr;
}

double terminal(double m, double cd_area) { return std::sqrt(2 * m * kG / (kRho * cd_area)); }

TEST(RecoveryTest, LandsAtTheCanopysTerminalSpeedAndDeploysAtItsAltitude) {
  Problem p = drop(1500);
  RecoveryDevice d = chute(DeployKind::altitude, 1.5 * 0.28);
  d.altitude = 400;
  p.recovery.push_back(d);
  const Summary s = solve(p, {}, nullptr);
  ASSERT_EQ(s.status, Status::impact);
  const FlightEvent* dep = find(s, "deploy:main");
  ASSERT_TRUE(dep && dep->point);
  EXPECT_NEAR(dep->point->x[1], 400.0, kAltTol);
  const double vt = terminal(2.0, 0.5 * 0.01 + 1.5 * 0.28);  // body and canopy in the same wind
  EXPECT_LE(std::fabs(velocity(s.impact->x).norm() - vt) / vt, kTerminalRel) << velocity(s.impact->x).norm();
}

TEST(RecoveryTest, ReplacingTheBodyDragLandsAtTheCanopyAlone) {
  Problem p = drop(1500);
  RecoveryDevice d = chute(DeployKind::time, 2.0);
  d.time = 3.0;
  d.inflation_time = 1.0;
  d.replaces_body_drag = true;
  p.recovery.push_back(d);
  const Summary s = solve(p, {}, nullptr);
  const FlightEvent* dep = find(s, "deploy:main");
  ASSERT_TRUE(dep && dep->point);
  EXPECT_EQ(dep->point->t, 3.0);
  const double vt = terminal(2.0, 2.0);
  EXPECT_LE(std::fabs(velocity(s.impact->x).norm() - vt) / vt, kTerminalRel);
}

TEST(RecoveryTest, ApogeePlusDelay) {
  Problem p = drop(0);
  p.launch.velocity = Vec3(10, 40, 0);
  RecoveryDevice d = chute(DeployKind::apogee, 0.5);
  d.delay = 1.25;
  p.recovery.push_back(d);
  const Summary s = solve(p, {}, nullptr);
  const FlightEvent* ap = find(s, "apogee");
  const FlightEvent* dep = find(s, "deploy:main");
  ASSERT_TRUE(ap && ap->point && dep && dep->point && s.apex);
  EXPECT_NEAR(dep->point->t, ap->point->t + 1.25, kTimeTol);
  EXPECT_NEAR(ap->point->x[4], 0.0, 1e-9);  // vertical speed at the apogee, m/s
  // The same flight without the device has the same apogee (it opens after it).
  Problem q = p;
  q.recovery.clear();
  EXPECT_NEAR(solve(q, {}, nullptr).apex->t, s.apex->t, kTimeTol);
}

TEST(RecoveryTest, EjectionAtBurnoutPlusDelay) {
  Problem p = drop(0);
  p.body.mass = 0.1;
  RocketDef r;
  r.stages = {make_stage(ConstantBurn{0.01, 800.0, 2.0}, 0.02)};
  r.ejection_delay = 4.0;
  p.rocket = r;
  p.launch.direction = Vec3(0, 1, 0);
  p.recovery.push_back(chute(DeployKind::ejection, 0.3));
  const Summary s = solve(p, {}, nullptr);
  const FlightEvent* ej = find(s, "ejection");
  const FlightEvent* dep = find(s, "deploy:main");
  ASSERT_TRUE(ej && ej->point && dep && dep->point);
  EXPECT_NEAR(ej->point->t, 6.0, kTimeTol);
  EXPECT_NEAR(dep->point->t, 6.0, kTimeTol);
  // In time order.
  for (std::size_t i = 1; i < s.events.size(); ++i) EXPECT_LE(s.events[i - 1].point->t, s.events[i].point->t);
}

TEST(RecoveryTest, DriftsWithAConstantWindUnderTheCanopy) {
  Problem p = drop(1000);
  p.wind.velocity = Vec3(5, 0, 2);
  p.recovery.push_back(chute(DeployKind::time, 1.0));
  const Summary s = solve(p, {}, nullptr);
  ASSERT_TRUE(s.impact);
  EXPECT_NEAR(s.impact->x[3], 5.0, 1e-6);  // m/s, horizontal speed = the wind's
  EXPECT_NEAR(s.impact->x[5], 2.0, 1e-6);
  EXPECT_GT(*s.range, 0.9 * std::hypot(5.0, 2.0) * s.impact->t);
}

TEST(RecoveryTest, AnAltitudeAboveTheApogeeNeverDeploys) {
  Problem p = drop(0);
  p.launch.velocity = Vec3(0, 20, 0);
  RecoveryDevice d = chute(DeployKind::altitude, 1.0);
  d.altitude = 500;
  p.recovery.push_back(d);
  const Summary s = solve(p, {}, nullptr);
  ASSERT_EQ(s.status, Status::impact);
  const FlightEvent* dep = find(s, "deploy:main");
  ASSERT_TRUE(dep);
  EXPECT_FALSE(dep->point);
  EXPECT_EQ(s.events.back().name, "deploy:main");
}

}  // namespace
}  // namespace traj
