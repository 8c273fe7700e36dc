// The running extremes located inside the step (src/core/extremes.hpp):
// the launch instant counts, and a maximum between two step ends is found
// where its derivative falls through zero, not taken at the nearest step end.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "traj/io/motor.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kLaunchAccelTol = 1e-12;  // m/s^2: g itself, f(0, x0) at rest
constexpr double kDenseRelTol = 1e-6;      // dimensionless: against a 1e-4 s sampling of the trajectory

TEST(ExtremesTest, ADropWithLinearDragHasGAtTheLaunch) {
  // At rest the linear drag is 0: |a| = g at t = 0 and less ever after.
  Problem p;
  p.body.mass = 1.0;
  p.body.diameter = 0.1;
  p.body.area = std::numbers::pi * 0.1 * 0.1 / 4;
  p.launch.position = Vec3(0, 100, 0);
  p.drag = DragDef{LinearDrag{0.05}};
  p.gravity = 9.8;
  const Summary s = solve(p, {}, nullptr);
  ASSERT_EQ(s.status, Status::impact);
  EXPECT_NEAR(s.max_acceleration, 9.8, kLaunchAccelTol);
}

// The M1670 rocket of the issue (no wind, no recovery): its speed peaks
// inside a step near burnout.
Problem m1670() {
  const std::filesystem::path motor = std::filesystem::path(TRAJ_SHARED_DIR) / "motors" / "Cesaroni_M1670.eng";
  const io::MotorFile m = io::load_motor(motor.string());
  Problem p;
  p.gravity = 9.80665;
  p.body.mass = 9.9 + m.total_mass;
  p.body.diameter = 0.098;
  p.body.area = std::numbers::pi * 0.098 * 0.098 / 4;
  p.drag = DragDef{QuadraticDrag{ConstantCd{0.5}}};
  p.atmosphere.constant.density = 1.225;
  const double angle = 85.0 * std::numbers::pi / 180.0;
  p.launch.direction = Vec3(std::cos(angle), std::sin(angle), 0.0);
  RocketDef r;
  r.stages = {make_stage(m.curve, m.propellant_mass)};
  r.rail_length = 3.6576;
  p.rocket = r;
  p.solver.max_time = 60.0;
  return p;
}

TEST(ExtremesTest, MaxSpeedIsTheTrajectorysOwnMaximum) {
  if (!std::filesystem::is_regular_file(std::filesystem::path(TRAJ_SHARED_DIR) / "motors" / "Cesaroni_M1670.eng"))
    GTEST_SKIP() << "no shared motors (configure with -DTRAJ_SHARED_DIR=...)";
  const Problem p = m1670();
  double sampled = 0.0;  // m/s, the largest speed of the samples every 1e-4 s
  const SampleSink sink = [&](const Sample& smp) { sampled = std::max(sampled, velocity(smp.x).norm()); };
  SolveOptions opt;
  opt.interval = 1e-4;
  const Summary s = solve(p, opt, sink);
  ASSERT_GT(sampled, 300.0);
  EXPECT_LE(std::fabs(s.max_speed - sampled) / sampled, kDenseRelTol);
  EXPECT_GE(s.max_speed, sampled * (1.0 - 1e-12));  // the located maximum is not below any sample
  // The samples do not move the integration: the same maximum without them.
  EXPECT_EQ(solve(p, {}, nullptr).max_speed, s.max_speed);
}

}  // namespace
}  // namespace traj
