// A rocket's attitude (docs/physics.md "Rocket attitude"): off the rail it
// points into the air-relative wind (weathercocking), on the pad and the
// rail along the launch direction, and at low airspeed it turns gradually.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kUnchangedRel = 1e-9;  // relative: the no-wind flight is the gravity turn it was
// A railless rocket's apogee in a 2 m/s crosswind, relative to the calm one:
// it turns into the wind as it gathers speed (measured 0.894: 506.8 m against 566.9 m).
constexpr double kApogeeWindLow = 0.85, kApogeeWindHigh = 0.95;

const std::string kMotors = std::string(TRAJ_SHARED_DIR) + "/motors";

bool have_motors() { return std::filesystem::is_regular_file(kMotors + "/Cesaroni_M1670.eng"); }

Summary fly(const std::string& json) {
  const io::Scenario s = io::parse_scenarios(json, io::SourceInfo{"test.json", kMotors}, {}).at(0);
  return solve(s.problem, {}, nullptr);
}

// The issue's M1670 rocket, 5 degrees off vertical toward +x, dual deploy; `wind` a JSON vector.
std::string m1670(const std::string& wind) {
  return R"({"gravity":9.80665,"body":{"mass":9.9,"diameter":0.098},"drag":{"cd":0.5},"atmosphere":{"density":1.225},)"
         R"("rocket":{"motor":"Cesaroni_M1670.eng","rail_length":3.6576},"launch":{"angle":85,"azimuth":0},"wind":)" +
         wind +
         R"(,"recovery":[{"name":"drogue","cd":1.5,"diameter":"24 in","deploy":"apogee","replaces_body_drag":true},)"
         R"({"name":"main","cd":2.2,"diameter":"72 in","deploy":{"altitude":150}}]})";
}

TEST(WeathercockTest, ATailwindTurnsTheRocketUpwind) {
  if (!have_motors()) GTEST_SKIP() << "no shared motors";
  const Summary s = fly(m1670("[5,0,0]"));
  ASSERT_EQ(s.status, Status::impact);
  ASSERT_TRUE(s.apex && s.impact);
  // Thrust along the ground-relative velocity put the apogee 747 m downwind and the landing 1885 m out.
  EXPECT_LT(s.apex->x[0], -300.0) << "the apogee lies upwind of the pad";
  EXPECT_LT(s.impact->x[0], 1000.0) << "the landing is well short of the no-weathercock 1885 m";
  EXPECT_GT(s.impact->x[0], 0.0) << "under the chutes it drifts back downwind";
}

TEST(WeathercockTest, WithoutWindTheTiltedFlightIsAGravityTurn) {
  if (!have_motors()) GTEST_SKIP() << "no shared motors";
  // Without wind v_rel = v: off the rail (at 34 m/s, above the 15 m/s of
  // full weathercocking) the thrust follows the velocity, whose direction
  // the apogee (vx / |v| there, the flight path's) reflects exactly. The
  // shipped no-wind figure (golden) is 4128.638983861533 m at x = 686.0631725296 m.
  const Summary s = fly(m1670("[0,0,0]"));
  ASSERT_TRUE(s.apex);
  EXPECT_NEAR(s.apex->x[1], 4128.638983861533, kUnchangedRel * 4128.64);
  EXPECT_NEAR(s.apex->x[0], 686.0631725296, kUnchangedRel * 4128.64);
}

TEST(WeathercockTest, ARaillessRocketInAWindLiftsOff) {
  if (!have_motors()) GTEST_SKIP() << "no shared motors";
  // It "landed" 4.8 ms after liftoff: the thrust followed the wind-blown ground velocity.
  const std::string body = R"({"body":{"mass":"450 g","diameter":"41.6 mm"},"drag":{"cd":0.55},)";
  const std::string rocket = R"("rocket":{"motor":"AeroTech_F40.eng","rail_length":0}})";
  const Summary calm = fly(body + rocket);
  const Summary windy = fly(body + R"("wind":{"speed":"2 m/s","from":0},)" + rocket);
  ASSERT_TRUE(calm.apex && windy.apex);
  EXPECT_NEAR(calm.apex->x[1], 566.9, 0.1);
  EXPECT_GT(windy.apex->x[1], kApogeeWindLow * calm.apex->x[1]);
  EXPECT_LT(windy.apex->x[1], kApogeeWindHigh * calm.apex->x[1]);
  EXPECT_GT(windy.apex->x[0], 100.0) << "the apogee lies upwind (the wind blows from +x)";
  EXPECT_GT(windy.time_of_flight, 20.0);
}

}  // namespace
}  // namespace traj
