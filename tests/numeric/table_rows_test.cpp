// Steps that respect the data: the driver ends a step on a C_D table's row
// instead of straddling it (src/core/driver.hpp), so dop853's error estimate
// no longer rejects the steps across the interpolant's kinks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

constexpr double kMaxRejectedShare = 0.10;  // of the attempts, at the default tolerance (the goal)
constexpr double kRangeRel = 1e-9;          // the default's documented accuracy against dop853 at 1e-13

io::Scenario shipped(const std::string& name) {
  return io::load_scenarios(std::string(TRAJ_SOURCE_DIR) + "/scenarios/" + name, {}).at(0);
}

class TableRowsTest : public ::testing::TestWithParam<const char*> {};

TEST_P(TableRowsTest, FewRejectionsAndTheDocumentedAccuracy) {
  const io::Scenario s = shipped(GetParam());
  const Summary sum = solve(s.problem, {}, nullptr);
  ASSERT_EQ(sum.status, Status::target);  // the shooters' scenarios end on their target plate
  const double attempts = static_cast<double>(sum.steps + sum.rejected_steps);
  EXPECT_LT(sum.rejected_steps / attempts, kMaxRejectedShare)
      << sum.rejected_steps << " rejected of " << attempts << " attempts";
  Problem fine = s.problem;
  fine.solver.rtol = fine.solver.atol = 1e-13;
  const Summary ref = solve(fine, {}, nullptr);
  ASSERT_EQ(ref.status, Status::target);
  ASSERT_TRUE(sum.target && ref.target);
  // The drop at the target, relative to the distance (1e-9 of 1000 yd: 0.9 um), and the time of flight.
  EXPECT_NEAR(sum.target->drop, ref.target->drop, kRangeRel * ref.target->distance);
  EXPECT_NEAR(sum.target->t, ref.target->t, kRangeRel * ref.target->t);
}

// The shooters' scenarios with a standard drag function (G1, G7: a table against Mach).
INSTANTIATE_TEST_SUITE_P(StandardDrag, TableRowsTest,
                         ::testing::Values("rifle_65cm_g7.json", "rifle_308_g1.json", "rifle_223_55gr_transonic.json",
                                           "rimfire_22lr_subsonic.json"),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           std::string n = i.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace traj
