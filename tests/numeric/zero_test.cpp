// The zero belongs to the rifle (traj/io/parameters.hpp): launch.zero is
// solved once, on the nominal scenario, and each varied point flies with
// that elevation, so a muzzle-velocity spread strikes high and low at the
// zero distance; only a varied zero or sight solves the zero again.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "traj/aim.hpp"
#include "traj/io/parameters.hpp"
#include "traj/io/scenario.hpp"
#include "traj/range_table.hpp"
#include "traj/solve.hpp"

namespace traj::io {
namespace {

constexpr double kYd = 0.9144, kIn = 0.0254;  // m
constexpr double kLengthRound = 1e-15;  // m, a length through the unit conversions (in -> ft -> m)
constexpr double kZeroTol = 1e-6;  // m, |drop| at the zero of a solved launch.zero (the zero's own tolerance)
// m: the least drop at 100 yd that 50 ft/s of muzzle velocity makes on the .308 (about 2 mm: the
// bullet arrives ~2 ms earlier or later, and falls g t dt further or less).
constexpr double kSpreadAtZero = 1e-3;
// rad: an elevation through the launch direction and back (atan2 of a unit vector's components).
constexpr double kAngleRound = 1e-15;
// rad: what re-zeroing at 2600 instead of 2650 ft/s would raise the bore by at least (about 3e-5 rad:
// the 2 mm of kSpreadAtZero over 100 yd); far above the zero's own 1e-6 m / 100 yd = 1.1e-8 rad.
constexpr double kRezeroShift = 1e-5;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

const std::string kRifle = "rifle_308_g1.json";  // 2650 ft/s, 1.5 in sight, zero 100 yd

std::filesystem::path scenarios() { return std::filesystem::path(TRAJ_SOURCE_DIR) / "scenarios"; }

std::string text_of(const std::string& name) {
  std::ifstream f(scenarios() / name);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

Varier rifle(const std::vector<std::string>& paths) {
  return Varier(text_of(kRifle), SourceInfo{kRifle, scenarios().string()}, {}, paths);
}

Scenario parsed(const std::vector<Override>& overrides) {
  return parse_scenarios(text_of(kRifle), SourceInfo{kRifle, scenarios().string()}, overrides).at(0);
}

double elevation(const Scenario& s) { return launch_polar(s.problem).angle; }

Scenario point(const Varier& v, const std::string& value) {
  Scenario s;
  v.apply({v.value(0, value, "--vary")}, s);
  return s;
}

// Drop below the line of sight at `distance` (m; > 0 below), NaN when the flight ends before it.
double drop_at(const Problem& p, double distance) {
  double drop = std::numeric_limits<double>::quiet_NaN();
  range_table(p, RangeTableOptions{distance, distance}, [&](const RangeRow& r) { drop = r.drop; });
  return drop;
}

TEST(ZeroTest, TheZeroSolvedOnceIsTheScenariosZero) {
  // The elevation a Varier's points fly with is the one aim --zero finds for the scenario as read.
  const Scenario s = parsed({});
  AimOptions o;
  o.miss_tol = kZeroTol;
  const ZeroSolution z = aim_zero(s.problem, launch_family(s), 100 * kYd, o);
  ASSERT_TRUE(z.found);
  EXPECT_NEAR(elevation(s), z.angle, kAngleRound);
  const Varier v = rifle({"launch.speed"});
  EXPECT_EQ(v.base().problem.launch.direction, s.problem.launch.direction);
  EXPECT_EQ(point(v, "2600").problem.launch.direction, s.problem.launch.direction);
}

TEST(ZeroTest, AFixedZeroIsNotTheOldPerPointZero) {
  // Before, each point was parsed as --set launch.speed=2600 and zeroed at that speed: a higher bore.
  const Scenario fixed = point(rifle({"launch.speed"}), "2600");
  const Scenario rezeroed = parsed({Override{"launch.speed", "2600"}});
  EXPECT_GT(elevation(rezeroed) - elevation(fixed), kRezeroShift);
  EXPECT_LE(std::fabs(drop_at(rezeroed.problem, 100 * kYd)), kZeroTol);
  EXPECT_GT(drop_at(fixed.problem, 100 * kYd), kSpreadAtZero);
}

TEST(ZeroTest, AVariedLookAngleTiltsTheZeroedRifle) {
  // The bore keeps its angle to the line of sight: the elevation is the look angle above the level zero,
  // as the parser gives it for --set launch.look_angle.
  const double level = elevation(parsed({}));
  const Varier v = rifle({"launch.look_angle"});
  for (const char* look : {"-20", "10", "30"}) {  // deg
    const Scenario s = point(v, look);
    EXPECT_NEAR(elevation(s), level + std::stod(look) * kDeg, kAngleRound) << look;
    EXPECT_NEAR(elevation(s), elevation(parsed({Override{"launch.look_angle", look}})), kAngleRound) << look;
  }
}

TEST(ZeroTest, AFixedZeroSpreadsTheSpeedsAtTheZero) {
  const Varier v = rifle({"launch.speed"});
  const Problem& base = v.base().problem;
  std::vector<double> drop;
  for (const char* speed : {"2600", "2650", "2700"}) {  // ft/s
    const Scenario s = point(v, speed);
    EXPECT_EQ(s.problem.launch.direction, base.launch.direction) << speed;  // the rifle's elevation, not re-zeroed
    drop.push_back(drop_at(s.problem, 100 * kYd));
  }
  EXPECT_LE(std::fabs(drop[1]), kZeroTol);  // the nominal speed hits its zero
  EXPECT_GT(drop[0], kSpreadAtZero);        // slower strikes low
  EXPECT_LT(drop[2], -kSpreadAtZero);       // faster strikes high
}

TEST(ZeroTest, AVariedZeroIsSolvedAgainAtEachPoint) {
  const Varier v = rifle({"launch.zero"});
  std::vector<Vec3> directions;
  for (double yd : {100.0, 200.0, 300.0}) {
    const Scenario s = point(v, std::to_string(yd) + " yd");
    EXPECT_LE(std::fabs(drop_at(s.problem, yd * kYd)), kZeroTol) << yd << " yd";
    directions.push_back(s.problem.launch.direction);
  }
  EXPECT_LT(directions[0].y(), directions[1].y());  // a farther zero, a higher elevation
  EXPECT_LT(directions[1].y(), directions[2].y());
}

TEST(ZeroTest, AVariedSightIsSolvedAgainAtEachPoint) {
  const Varier v = rifle({"launch.sight_height"});
  for (const char* h : {"1 in", "2.5 in"}) {
    const Scenario s = point(v, h);
    EXPECT_NEAR(s.problem.sight.height, std::stod(h) * kIn, kLengthRound) << h;
    EXPECT_LE(std::fabs(drop_at(s.problem, 100 * kYd)), kZeroTol) << h;
  }
}

TEST(ZeroTest, TheNominalPointIsTheNominalScenario) {
  // A speed sweep's point at the scenario's own speed is the scenario as parsed, to the bit.
  const Varier v = rifle({"launch.speed"});
  const Scenario s = point(v, "2650");
  const Scenario p = parsed({});
  EXPECT_EQ(s.problem.launch.velocity, p.problem.launch.velocity);
  const Summary a = solve(s.problem, SolveOptions{}, nullptr), b = solve(p.problem, SolveOptions{}, nullptr);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.final_state.t, b.final_state.t);
  EXPECT_EQ(a.final_state.x, b.final_state.x);
}

}  // namespace
}  // namespace traj::io
