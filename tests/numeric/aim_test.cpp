// Firing solutions against the vacuum closed form, and with drag and wind
// checked by flying the answer independently.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "traj/aim.hpp"
#include "traj/io/parameters.hpp"
#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kG = 9.8;               // m/s^2
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kMissTol = 1e-6;        // m, the solver's default hit tolerance
constexpr double kAngleTol = 1e-7;       // rad, against the closed form
constexpr double kMaxAngleTol = 1e-6;    // rad, maximum-range angle (flat top)

io::Scenario scenario(const std::string& text) { return io::parse_scenarios(text, io::SourceInfo{"test", ""}, {})[0]; }

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

io::Scenario vacuum(double speed, double angle_deg = 30.0, double height = 0.0) {
  return scenario("{\"gravity\":" + num(kG) + ",\"launch\":{\"speed\":" + num(speed) + ",\"angle\":" + num(angle_deg) +
                  ",\"height\":" + num(height) + "}}");
}

// A golf ball at 70 m/s and 12 deg, C_D 0.25; `wind` is a JSON value or "".
io::Scenario golf(const std::string& wind = "") {
  return scenario("{\"gravity\":9.8,\"launch\":{\"speed\":70,\"angle\":12},"
                  "\"body\":{\"mass\":0.0459,\"diameter\":0.0427},\"drag\":{\"cd\":0.25}" +
                  (wind.empty() ? std::string() : ",\"wind\":" + wind) + "}");
}

// The solver as traj aim calls it: each candidate derived from the scenario's values.
AimResult aim_angle(const io::Scenario& s, const AimTarget& t) { return traj::aim_angle(s.problem, io::launch_family(s), t); }
AimResult aim_speed(const io::Scenario& s, const AimTarget& t) { return traj::aim_speed(s.problem, io::launch_family(s), t); }
MaxRange max_range(const io::Scenario& s) { return traj::max_range(s.problem, io::launch_family(s)); }

// tan(theta) = (v^2 -+ sqrt(v^4 - g (g x^2 + 2 y v^2))) / (g x)
double closed_angle(double v, double x, double y, bool high) {
  const double disc = std::sqrt(v * v * v * v - kG * (kG * x * x + 2 * y * v * v));
  return std::atan((v * v + (high ? disc : -disc)) / (kG * x));
}

// Flies the answer again, independently of the solver's own check.
double fly_miss(const io::Scenario& sc, const AimSolution& s, const AimTarget& t) {
  const std::optional<Problem> q = io::launch_family(sc)(LaunchPolar{s.speed, s.angle, s.azimuth}, t.y);
  EXPECT_TRUE(q.has_value());
  if (!q) return 1e300;
  const Problem& p = *q;
  const Summary sum = solve(p, SolveOptions{}, nullptr);
  EXPECT_EQ(sum.status, Status::impact);
  const Vec3 d = position(sum.impact.value().x) - p.launch.position;
  if (t.z) return std::hypot(d.x() - t.x, d.z() - *t.z);
  return std::fabs(std::hypot(d.x(), d.z()) - t.x);
}

TEST(AimTest, VacuumLowAndHighArcMatchClosedForm) {
  const io::Scenario p = vacuum(50.0);
  const AimTarget t{200.0, 0.0, std::nullopt};
  const AimResult r = aim_angle(p, t);
  ASSERT_TRUE(r.reachable);
  ASSERT_EQ(r.solutions.size(), 2u);
  EXPECT_EQ(r.solutions[0].arc, "low");
  EXPECT_EQ(r.solutions[1].arc, "high");
  EXPECT_NEAR(r.solutions[0].angle, closed_angle(50, 200, 0, false), kAngleTol);
  EXPECT_NEAR(r.solutions[1].angle, closed_angle(50, 200, 0, true), kAngleTol);
  for (const AimSolution& s : r.solutions) {
    EXPECT_LE(s.miss, kMissTol);
    EXPECT_LE(fly_miss(p, s, t), kMissTol);
  }
  EXPECT_NEAR(r.max_range, 50.0 * 50.0 / kG, kMissTol);
}

TEST(AimTest, TargetAboveLaunchPoint) {
  const io::Scenario p = vacuum(50.0);
  const AimTarget t{150.0, 20.0, std::nullopt};
  const AimResult r = aim_angle(p, t);
  ASSERT_EQ(r.solutions.size(), 2u);
  EXPECT_NEAR(r.solutions[0].angle, closed_angle(50, 150, 20, false), kAngleTol);
  EXPECT_NEAR(r.solutions[1].angle, closed_angle(50, 150, 20, true), kAngleTol);
  for (const AimSolution& s : r.solutions) EXPECT_LE(fly_miss(p, s, t), kMissTol);
}

TEST(AimTest, TargetBelowLaunchPointFromACliff) {
  const io::Scenario p = vacuum(30.0, 30.0, 50.0);
  const AimTarget t{60.0, 0.0, std::nullopt};
  const AimResult r = aim_angle(p, t);
  ASSERT_EQ(r.solutions.size(), 2u);
  EXPECT_NEAR(r.solutions[0].angle, closed_angle(30, 60, -50, false), kAngleTol);  // below the horizontal
  EXPECT_LT(r.solutions[0].angle, 0.0);
  EXPECT_NEAR(r.solutions[1].angle, closed_angle(30, 60, -50, true), kAngleTol);
}

TEST(AimTest, ShortTargetHasANearVerticalHighArc) {
  const io::Scenario p = vacuum(50.0);
  const AimTarget t{2.0, 0.0, std::nullopt};  // closer than the range at 89.5 deg (4.45 m)
  const AimResult r = aim_angle(p, t);
  ASSERT_EQ(r.solutions.size(), 2u);
  EXPECT_NEAR(r.solutions[1].angle, closed_angle(50, 2, 0, true), kAngleTol);
  EXPECT_GT(r.solutions[1].angle, 89.5 * kDeg);
  for (const AimSolution& s : r.solutions) EXPECT_LE(fly_miss(p, s, t), kMissTol);
}

TEST(AimTest, UnreachableReportsMaximumRange) {
  const io::Scenario p = vacuum(50.0);
  const AimResult r = aim_angle(p, AimTarget{300.0, 0.0, std::nullopt});
  EXPECT_FALSE(r.reachable);
  EXPECT_TRUE(r.solutions.empty());
  EXPECT_NEAR(r.max_range, 50.0 * 50.0 / kG, kMissTol);
  EXPECT_NEAR(r.max_range_angle, 45.0 * kDeg, kMaxAngleTol);
}

TEST(AimTest, TargetAboveEveryApexIsUnreachable) {
  const AimResult r = aim_angle(vacuum(10.0), AimTarget{5.0, 50.0, std::nullopt});
  EXPECT_FALSE(r.reachable);
}

TEST(AimTest, NearMaximumRangeBothArcsHit) {
  const io::Scenario p = vacuum(50.0);
  const double R = 50.0 * 50.0 / kG;
  const AimTarget t{R * (1.0 - 1e-6), 0.0, std::nullopt};
  const AimResult r = aim_angle(p, t);
  ASSERT_EQ(r.solutions.size(), 2u);
  EXPECT_NEAR(r.solutions[0].angle, closed_angle(50, t.x, 0, false), 1e-6);
  EXPECT_NEAR(r.solutions[1].angle, closed_angle(50, t.x, 0, true), 1e-6);
  EXPECT_LT(r.solutions[0].angle, 45.0 * kDeg);
  EXPECT_GT(r.solutions[1].angle, 45.0 * kDeg);
  for (const AimSolution& s : r.solutions) EXPECT_LE(fly_miss(p, s, t), kMissTol);
  // Exactly at maximum range the arcs merge into one answer at 45 deg.
  const AimResult at = aim_angle(p, AimTarget{R, 0.0, std::nullopt});
  ASSERT_EQ(at.solutions.size(), 1u);
  EXPECT_EQ(at.solutions[0].arc, "max");
  EXPECT_NEAR(at.solutions[0].angle, 45.0 * kDeg, kMaxAngleTol);
  EXPECT_LE(at.solutions[0].miss, kMissTol);
}

TEST(AimTest, MaxRangeIs45DegInVacuumAndLessWithDrag) {
  const MaxRange v = max_range(vacuum(50.0));
  EXPECT_NEAR(v.angle, 45.0 * kDeg, kMaxAngleTol);
  EXPECT_NEAR(v.range, 50.0 * 50.0 / kG, 1e-9);
  const MaxRange d = max_range(golf());
  EXPECT_LT(d.angle, 44.0 * kDeg);  // drag lowers the best elevation
  EXPECT_LT(d.range, 70.0 * 70.0 / kG);
}

TEST(AimTest, WithDragBothArcsLandOnTarget) {
  const io::Scenario p = golf();
  const AimTarget t{120.0, 0.0, std::nullopt};
  const AimResult r = aim_angle(p, t);
  ASSERT_EQ(r.solutions.size(), 2u);
  for (const AimSolution& s : r.solutions) {
    EXPECT_LE(s.miss, kMissTol);
    EXPECT_LE(fly_miss(p, s, t), kMissTol);
  }
  // Drag: the low arc must be steeper than in vacuum.
  EXPECT_GT(r.solutions[0].angle, closed_angle(70, 120, 0, false));
}

TEST(AimTest, CrosswindIsCorrectedByAzimuth) {
  const io::Scenario p = golf("[-3, 0, 5]");  // head- and crosswind, m/s
  const AimTarget t{100.0, 0.0, 0.0};      // straight downrange: the azimuth must lean into the wind
  const AimResult r = aim_angle(p, t);
  ASSERT_EQ(r.solutions.size(), 2u);
  for (const AimSolution& s : r.solutions) {
    EXPECT_LE(s.miss, kMissTol);
    EXPECT_LE(fly_miss(p, s, t), kMissTol);
    EXPECT_LT(s.azimuth, 0.0);  // wind toward +z: aim toward -z
  }
}

TEST(AimTest, SpeedForTheScenarioAngle) {
  const io::Scenario p = vacuum(10.0, 30.0);
  const AimTarget t{150.0, 10.0, std::nullopt};
  const AimResult r = aim_speed(p, t);
  ASSERT_EQ(r.solutions.size(), 1u);
  const double th = 30.0 * kDeg;
  const double v = std::sqrt(kG * t.x * t.x / (2 * std::cos(th) * std::cos(th) * (t.x * std::tan(th) - t.y)));
  EXPECT_NEAR(r.solutions[0].speed, v, 1e-8);
  EXPECT_LE(fly_miss(p, r.solutions[0], t), kMissTol);
  // At 5 deg a target 20 m up is never hit descending.
  EXPECT_FALSE(aim_speed(vacuum(10.0, 5.0), AimTarget{10.0, 20.0, std::nullopt}).reachable);
}

TEST(AimTest, SpeedWithDrag) {
  const io::Scenario p = golf();
  const AimTarget t{100.0, 0.0, std::nullopt};
  const AimResult r = aim_speed(p, t);
  ASSERT_EQ(r.solutions.size(), 1u);
  EXPECT_LE(fly_miss(p, r.solutions[0], t), kMissTol);
}

}  // namespace
}  // namespace traj
