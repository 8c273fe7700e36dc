// The one driver loop (src/core/driver.hpp) serves every method the same way:
// events are placed inside a step on its dense output (the stepper's own, or
// the cubic Hermite for rk4 and euler), steps end on breakpoints, and samples
// fall on the output grid whatever the step size.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "traj/solve.hpp"
#include "traj/vacuum.hpp"

namespace traj {
namespace {

constexpr double kExactRel = 1e-12;  // relative: rk4, dopri5, dop853 and the cubic Hermite are exact on a parabola
// s, euler's impact time at dt = 0.25 s: first order, its altitude lags by about
// g dt T / 2 = 7.7 m at impact, 0.25 s at the impact speed (31 m/s down).
constexpr double kEulerTimeTol = 0.3;
constexpr double kTimeTol = 1e-12;   // s, event times that must be exact (breakpoints, grid samples)

const Method kMethods[] = {Method::dopri5, Method::dop853, Method::rk4, Method::euler};

std::string name(Method m) {
  switch (m) {
    case Method::dopri5: return "dopri5";
    case Method::dop853: return "dop853";
    case Method::rk4: return "rk4";
    case Method::euler: return "euler";
  }
  return "?";
}

// A vacuum shot, integrated (the closed form is the reference), with a
// coarse fixed step so every event falls well inside a step.
Problem vacuum_shot(Method m) {
  Problem p;
  p.gravity = 9.8;
  const double a = 50 * std::numbers::pi / 180;
  p.launch.velocity = 40.0 * Vec3(std::cos(a), std::sin(a), 0.0);
  p.launch.position = Vec3(0, 2, 0);
  p.solver.method = m;
  p.solver.dt = 0.25;  // s; impact at ~6.3 s and apex at ~3.1 s are far from a multiple
  p.solver.force_numeric = true;  // integrated, not the closed form
  return p;
}

double rel(double a, double b) { return std::fabs(a - b) / std::fabs(b); }

TEST(DriverTest, EveryMethodPlacesApexAndImpactInsideTheStep) {
  const VacuumFlight exact(vacuum_shot(Method::dopri5));
  for (Method m : {Method::dopri5, Method::dop853, Method::rk4}) {
    SCOPED_TRACE(name(m));
    const Summary s = solve(vacuum_shot(m), {}, nullptr);
    EXPECT_EQ(s.status, Status::impact);
    EXPECT_EQ(s.solver, SolverKind::numeric);
    EXPECT_LE(rel(s.time_of_flight.value(), exact.end_time()), kExactRel);
    EXPECT_LE(rel(s.range.value(), exact.range()), kExactRel);
    EXPECT_LE(rel(s.apex.value().t, exact.apex_time()), kExactRel);
    EXPECT_LE(rel(s.apex.value().x[1], exact.apex_height()), kExactRel);
    EXPECT_EQ(s.impact.value().x[1], 0.0);  // on the plane
  }
  // Euler is first order, but its impact is still placed inside the step, not at a step end.
  const Summary e = solve(vacuum_shot(Method::euler), {}, nullptr);
  EXPECT_EQ(e.status, Status::impact);
  EXPECT_NEAR(e.time_of_flight.value(), exact.end_time(), kEulerTimeTol);
  EXPECT_GT(std::fabs(std::remainder(e.time_of_flight.value(), 0.25)), 1e-3);
  EXPECT_EQ(e.impact.value().x[1], 0.0);
}

TEST(DriverTest, EveryMethodSamplesTheSameGrid) {
  for (Method m : kMethods) {
    SCOPED_TRACE(name(m));
    std::vector<double> times;
    const Summary s = solve(vacuum_shot(m), {0.1}, [&](const Sample& r) { times.push_back(r.t); });
    ASSERT_GE(times.size(), 3u);
    EXPECT_EQ(times.front(), 0.0);
    for (std::size_t i = 1; i + 1 < times.size(); ++i) EXPECT_NEAR(times[i], 0.1 * static_cast<double>(i), kTimeTol);
    EXPECT_EQ(times.back(), s.time_of_flight.value());  // the exact final row
  }
}

TEST(DriverTest, EveryMethodEndsAStepOnBurnoutAndFindsTheRailExit) {
  Problem p;
  p.gravity = 9.8;
  const double a = 80 * std::numbers::pi / 180;
  p.launch.direction = Vec3(std::cos(a), std::sin(a), 0.0);
  RocketDef r;
  r.stages = {make_stage(ConstantBurn{0.02, 800.0, 1.5}, 0.03)};  // kg/s, m/s, s: 16 N for 1.5 s
  r.rail_length = 1.0;  // m
  p.rocket = r;
  p.body.mass = 0.5;
  p.solver.max_time = 100;
  p.solver.dt = 1e-3;
  p.solver.method = Method::dop853;
  const Summary ref = solve(p, {}, nullptr);
  ASSERT_TRUE(ref.rocket && ref.rocket->rail_exit && ref.rocket->burnout);
  for (Method m : kMethods) {
    SCOPED_TRACE(name(m));
    p.solver.method = m;
    const Summary s = solve(p, {}, nullptr);
    ASSERT_TRUE(s.rocket && s.rocket->burnout && s.rocket->rail_exit);
    EXPECT_EQ(s.rocket->burnout->t, 1.5);  // a breakpoint: the step ends exactly there
    // The rail exit on the dense output: rk4's error at dt = 1 ms is far below 1e-9 s,
    // euler's is first order in dt.
    const double tol = m == Method::euler ? 1e-3 : 1e-9;  // s
    EXPECT_NEAR(s.rocket->rail_exit->t, ref.rocket->rail_exit->t, tol);
    EXPECT_EQ(s.status, Status::impact);
  }
}

}  // namespace
}  // namespace traj
