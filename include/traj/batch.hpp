#pragma once
// A batch with holes: what summary, sweep, montecarlo and aim's scan solve.
// Entry i is a problem, or none where the caller has none (an invalid
// scenario, a draw out of range, a launch the scenario does not allow). The
// problems are solved together (traj/ensemble.hpp: in SIMD lanes where they
// allow) and each summary lands in its entry's place, so a caller writes
// its records in input order, failures where they were.
#include <optional>
#include <span>

#include "traj/problem.hpp"
#include "traj/result.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

// summaries[i] becomes solve(*problems[i], SolveOptions{}, nullptr) (the
// solver the problem's SolverDef says), or empty where problems[i] is null.
// The two spans have the same size.
void solve_batch(std::span<const Problem* const> problems, std::span<std::optional<Summary>> summaries);

}  // namespace traj
