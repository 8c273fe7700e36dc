#pragma once
// Many trajectories at once: what Monte Carlo, sweeps and scans run.
#include <span>
#include <string_view>

#include "traj/problem.hpp"
#include "traj/result.hpp"
#include "traj/solve.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

// Solves each problem as solve(problems[i], SolveOptions{}, nullptr) does (no
// output samples, no downrange rows) into summaries[i]
// (the two spans have the same size). The problems integrated with dop853
// (lanes_accept) go kLanes at a time through SIMD lanes, every force model
// included (docs/many-runs.md "SIMD lanes"): each lane keeps its own step
// size and error control and runs the one driver loop, so it takes the same
// steps and finds the same events as solve(), to the last bit
// (tests/unit/ensemble_test.cpp). A batch's lanes hold problems of one kind
// (the same force models, air and wind models as the first); the others,
// the closed forms and the other methods are solved one by one, in place.
void solve_many(std::span<const Problem> problems, std::span<Summary> summaries);

// Whether solve_many integrates p in SIMD lanes (with problems of its kind).
bool lanes_accept(const Problem& p);

// The instructions the lanes run in on this CPU: "avx512", "avx2" or "baseline".
std::string_view ensemble_isa();

}  // namespace traj
