#pragma once
// Many trajectories at once: what Monte Carlo, sweeps and scans run.
#include <span>
#include <string_view>

#include "traj/problem.hpp"
#include "traj/result.hpp"
#include "traj/solve.hpp"

namespace traj {

// Solves each problem as solve(problems[i], SolveOptions{}, nullptr) does (no
// output samples, no downrange rows) into summaries[i]
// (the two spans have the same size). Problems in constant air and a uniform wind with gravity, drag
// (linear, or a constant C_D) and a coefficient spin model, integrated with
// dop853, go kLanes at a time through SIMD lanes: each lane keeps its own
// step size and error control and runs the one driver loop, so it takes the
// same steps and finds the same events as solve(), to the rounding of the
// arithmetic (tests/unit/ensemble_test.cpp). The others are solved one by one.
void solve_many(std::span<const Problem> problems, std::span<Summary> summaries);

// The instructions the lanes run in on this CPU: "avx512", "avx2" or "baseline".
std::string_view ensemble_isa();

}  // namespace traj
