#pragma once
// The driver: picks the closed form or the integrator, owns step control,
// sampling and events, and returns a summary with the reason the run ended.
#include <string_view>

#include "traj/problem.hpp"
#include "traj/result.hpp"

namespace traj {

struct SolveOptions {
  double interval = 0.0;      // s between output samples (0: no samples except launch and impact)
  bool force_numeric = false; // integrate even where the closed form applies
};

// True when the closed form applies (gravity only).
bool closed_form_applies(const Problem& p);
// Why it does not, for messages: "drag is on", "spin is on", "a rocket is on",
// "mass_rate is on", "the Earth's rotation is on"; empty when it applies.
std::string_view closed_form_blocker(const Problem& p);

// Solves the problem. `sink` (may be empty) receives the samples in time order:
// launch, every `interval` s, and the exact final row.
// A target plane that is never reached ends the run on the ground (status ground), for both solvers.
Summary solve(const Problem& p, const SolveOptions& opt, const SampleSink& sink);

// The numerical integrator alone (what solve() uses when there are air forces).
Summary integrate(const Problem& p, double interval, const SampleSink& sink);

}  // namespace traj
