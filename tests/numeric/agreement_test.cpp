// The integrator against the closed form on the book's four launch cases.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "traj/solve.hpp"
#include "traj/vacuum.hpp"

namespace traj {
namespace {

constexpr double kAgreeRel = 1e-9;  // numeric vs analytic, relative (issue promise)

Problem make(double v0, double phi_deg, double y0, double yt, double az_deg = 0.0) {
  Problem p;
  const double phi = phi_deg * std::numbers::pi / 180, az = az_deg * std::numbers::pi / 180;
  p.launch.velocity = v0 * Vec3(std::cos(phi) * std::cos(az), std::sin(phi), std::cos(phi) * std::sin(az));
  p.launch.position = Vec3(0, y0, 0);
  p.target.height = yt;
  return p;
}

struct Case {
  const char* name;
  Problem p;
};

class AgreementTest : public ::testing::TestWithParam<int> {};

TEST(AgreementTest, FourLaunchCasesAgreeWithClosedForm) {
  const Case cases[] = {{"same_level", make(50, 45, 0, 0)},
                        {"target_higher", make(60, 40, 0, 20, 10)},
                        {"target_lower", make(30, 30, 50, 0)},
                        {"dropped", make(50, 0, 100, 0)}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Problem numeric = c.p;
    numeric.solver.force_numeric = true;
    const Summary a = solve(c.p, {}, nullptr);
    const Summary n = solve(numeric, {}, nullptr);
    EXPECT_EQ(a.solver, SolverKind::analytic);
    EXPECT_EQ(n.solver, SolverKind::numeric);
    EXPECT_EQ(n.status, Status::impact);
    EXPECT_NEAR(n.time_of_flight.value(), a.time_of_flight.value(), kAgreeRel * a.time_of_flight.value());
    EXPECT_NEAR(n.range.value(), a.range.value(), kAgreeRel * a.range.value());
    ASSERT_EQ(n.apex.has_value(), a.apex.has_value());  // none for the level launch ("dropped")
    EXPECT_EQ(a.apex.has_value(), c.p.launch.velocity.y() > 0.0);
    if (a.apex) {
      EXPECT_NEAR(n.apex->x[1], a.apex->x[1], kAgreeRel * a.apex->x[1]);
      EXPECT_NEAR(n.apex->t, a.apex->t, kAgreeRel * std::max(a.apex->t, 1.0));
    }
    EXPECT_NEAR(velocity(n.impact.value().x).norm(), velocity(a.impact.value().x).norm(), kAgreeRel * a.max_speed);
    EXPECT_GT(n.steps, 0);
    EXPECT_GT(n.rhs_evals, n.steps);
  }
}

}  // namespace
}  // namespace traj
