// solve_batch (traj/batch.hpp) against solve(), one problem at a time: the
// entries without a problem stay empty in their place, every other entry is
// what solve() gives for its problem, to the last bit, and the solver is the
// problem's own (SolverDef::force_numeric).
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "traj/batch.hpp"
#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj {
namespace {

Problem problem_of(const std::string& json) { return io::parse_scenarios(json, {"batch_test", "."}, {}).at(0).problem; }

// A golf ball with what `extra` adds (JSON members after the launch).
std::string golf(const std::string& extra) {
  return R"({"body": {"mass": 0.0459, "diameter": 0.0427}, "launch": {"speed": 70, "angle": 12})" +
         (extra.empty() ? "" : ", " + extra) + "}";
}

void expect_same(const Summary& a, const Summary& b, std::size_t i) {
  EXPECT_EQ(a.status, b.status) << i;
  EXPECT_EQ(a.solver, b.solver) << i;
  EXPECT_EQ(a.steps, b.steps) << i;
  EXPECT_EQ(a.rhs_evals, b.rhs_evals) << i;
  EXPECT_EQ(a.final_state.t, b.final_state.t) << i;
  EXPECT_EQ(a.final_state.x, b.final_state.x) << i;
  EXPECT_EQ(a.range, b.range) << i;
  EXPECT_EQ(a.time_of_flight, b.time_of_flight) << i;
}

TEST(BatchTest, HolesStayInPlaceAndEachEntryIsSolve) {
  // Lane kinds (a constant C_D, two speeds of wind), one solve() hands back to
  // itself (ISA air), and vacuum flights: closed form, and forced numeric.
  std::vector<Problem> problems{
      problem_of(golf(R"("drag": {"cd": 0.25})")),
      problem_of(golf(R"("drag": {"cd": 0.25}, "wind": [3, 0, -2])")),
      problem_of(golf(R"("drag": {"cd": 0.25}, "atmosphere": {"model": "isa"})")),
      problem_of(golf("")),
      problem_of(golf(R"("solver": {"numeric": true})")),
      problem_of(golf(R"("drag": {"cd": 0.3}, "wind": [-4, 0, 0])")),
  };
  // Entries 1, 4 and 7 have no problem; entry 8 repeats problem 0.
  const std::vector<int> of{0, -1, 1, 2, -1, 3, 4, -1, 0, 5};
  std::vector<const Problem*> entries;
  for (int k : of) entries.push_back(k < 0 ? nullptr : &problems[static_cast<std::size_t>(k)]);
  std::vector<std::optional<Summary>> sums(entries.size(), Summary{});  // filled before: holes are reset
  solve_batch(entries, sums);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (!entries[i]) {
      EXPECT_FALSE(sums[i].has_value()) << i;
      continue;
    }
    ASSERT_TRUE(sums[i].has_value()) << i;
    expect_same(*sums[i], solve(*entries[i], SolveOptions{}, nullptr), i);
  }
  EXPECT_EQ(sums[5]->solver, SolverKind::analytic);  // vacuum: the closed form
  EXPECT_EQ(sums[6]->solver, SolverKind::numeric);   // solver.numeric: the problem's own choice
}

TEST(BatchTest, AnEmptyBatchAndAllHoles) {
  solve_batch({}, {});
  std::vector<const Problem*> entries(3, nullptr);
  std::vector<std::optional<Summary>> sums(3);
  solve_batch(entries, sums);
  for (const auto& s : sums) EXPECT_FALSE(s.has_value());
}

}  // namespace
}  // namespace traj
