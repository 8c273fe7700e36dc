// The rifle's zero through the CLI (traj/io/parameters.hpp): a sweep of a
// zeroed rifle flies every point with the nominal scenario's zero, so the
// point at the nominal speed is the nominal summary, byte for byte, and the
// other speeds land elsewhere; a sweep of the zero itself solves each point.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "run_traj.hpp"

namespace traj::test {
namespace {

const std::string kRifle = "scenarios/rifle_308_g1.json";  // 2650 ft/s, zero 100 yd

// A rifle in a vacuum, where the bore angle can be read back from the summary
// and the zero has a closed form: 800 m/s, the sight 5 cm above the bore, over
// a ground (given: a shooter's scenario has none of its own).
constexpr double kG = 9.80665;        // m/s^2
constexpr double kSight = 0.05;       // m
constexpr double kNominalSpeed = 800;  // m/s
const std::vector<std::string> kVacuumRifle{"--set", "gravity=9.80665", "--set", "launch.speed=800",
                                            "--set", "launch.sight_height=0.05", "--set", "launch.zero=100",
                                            "--set", "target.height=0"};
// rad: the elevation read back from the printed apex time (17 digits) and the
// one Brent's method finds for the zero (|drop| <= 1e-6 m at 100 m or more: 1e-8 rad).
constexpr double kAngleTol = 1e-8;

// The elevation of a vacuum flight from its apex time: v sin(theta) = g t.
double elevation(double speed, double apex_time) { return std::asin(kG * apex_time / speed); }

// The closed-form zero in a vacuum: the lower elevation whose trajectory
// crosses a level line of sight `sight` above the muzzle at `distance`:
// D u - a (1 + u^2) = h with u = tan(theta), a = g D^2 / (2 v^2).
double vacuum_zero(double speed, double distance) {
  const double a = kG * distance * distance / (2.0 * speed * speed);
  const double u = (distance - std::sqrt(distance * distance - 4.0 * a * (kSight + a))) / (2.0 * a);
  return std::atan(u);
}

RunResult sweep(const std::vector<std::string>& vary) {
  std::vector<std::string> args{"sweep"};
  args.insert(args.end(), kVacuumRifle.begin(), kVacuumRifle.end());
  args.insert(args.end(), vary.begin(), vary.end());
  return run_traj(args);
}

TEST(ZeroCliTest, ASpeedSweepKeepsTheBoreAngle) {
  const RunResult r = sweep({"--vary", "launch.speed=700,800,900"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::vector<std::string> rows = lines(r.out);
  ASSERT_EQ(rows.size(), 4u) << r.out;
  const double zeroed = vacuum_zero(kNominalSpeed, 100.0);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double speed = csv_value(rows[0], rows[i], "launch.speed");
    const double theta = elevation(speed, csv_value(rows[0], rows[i], "apex_time"));
    EXPECT_NEAR(theta, zeroed, kAngleTol) << rows[i];  // the rifle's zero at every speed
  }
  // Re-zeroed (the old behaviour), 700 m/s would shoot about 2.3e-4 rad higher.
  const double at700 = elevation(700, csv_value(rows[0], rows[1], "apex_time"));
  EXPECT_GT(vacuum_zero(700, 100.0) - at700, 100 * kAngleTol);
}

TEST(ZeroCliTest, ASweepOfTheZeroSolvesEachPoint) {
  const RunResult r = sweep({"--vary", "launch.zero=100,200,300"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const std::vector<std::string> rows = lines(r.out);
  ASSERT_EQ(rows.size(), 4u) << r.out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double zero = csv_value(rows[0], rows[i], "launch.zero");
    const double theta = elevation(kNominalSpeed, csv_value(rows[0], rows[i], "apex_time"));
    EXPECT_NEAR(theta, vacuum_zero(kNominalSpeed, zero), kAngleTol) << rows[i];
  }
  // Each its own elevation: 300 m is about 1.2e-3 rad above 100 m.
  const double first = elevation(kNominalSpeed, csv_value(rows[0], rows[1], "apex_time"));
  const double last = elevation(kNominalSpeed, csv_value(rows[0], rows[3], "apex_time"));
  EXPECT_GT(last - first, 100 * kAngleTol);
}

TEST(ZeroCliTest, ASpeedSweepPointIsTheNominalSummary) {
  const std::string rifle = source_path(kRifle);
  const RunResult sweep = run_traj({"sweep", rifle, "--vary", "launch.speed=2600,2650,2700"});
  const RunResult summary = run_traj({"summary", rifle, "--format", "csv"});
  ASSERT_EQ(sweep.rc, 0) << sweep.err;
  ASSERT_EQ(summary.rc, 0) << summary.err;
  const std::vector<std::string> points = lines(sweep.out), nominal = lines(summary.out);
  ASSERT_EQ(points.size(), 4u) << sweep.out;
  ASSERT_EQ(nominal.size(), 2u) << summary.out;
  EXPECT_EQ(points[0], "launch.speed," + nominal[0]);
  EXPECT_EQ(points[2], "2650," + nominal[1]);
  // The same bore at other speeds: on the target plane (1000 yd) a slower bullet strikes lower, a faster one higher.
  const double drop = csv_value(nominal[0], nominal[1], "target_drop");
  EXPECT_GT(csv_value(points[0], points[1], "target_drop"), drop);
  EXPECT_LT(csv_value(points[0], points[3], "target_drop"), drop);
}

}  // namespace
}  // namespace traj::test
