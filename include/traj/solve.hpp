#pragma once
// The driver: picks the closed form or the integrator, owns step control,
// sampling and events, and returns a summary with the reason the run ended.
#include <functional>
#include <limits>
#include <string_view>

#include "traj/problem.hpp"
#include "traj/result.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {

// Rows at horizontal distances downrange of the launch point, along the
// launch azimuth (LaunchDef::downrange()): at k * every, k = 1, 2, ..., while
// that is <= to (k * every rounded to every's decimal digits, as the output
// grid's times are, so 0.1 gives 0.3, not 0.30000000000000004). Each is
// located inside its step on the step's dense output, like the impact; with
// a finite `to` the run ends on the last row (Status::downrange).
// With `along_sight` the distances are ranges along the problem's line of
// sight from the sight (traj::sightline): each row is where the flight
// crosses the plane perpendicular to the line at that range (a range table's).
struct DownrangeGrid {
  double every = 0.0;  // m; 0: no rows
  double to = std::numeric_limits<double>::infinity();  // m
  bool along_sight = false;
};

// Receives each downrange row, in order: its distance (m) and the state
// there (the position exactly `distance` downrange, or along the line of sight).
using DownrangeSink = std::function<void(double distance, const Sample&)>;

// Which solver runs is the problem's (SolverDef::force_numeric); the options say only what to record.
struct SolveOptions {
  double interval = 0.0;  // s between output samples (0: no samples except launch and impact)
};

// True when the closed form applies (gravity only). solve() uses it unless p.solver.force_numeric.
bool closed_form_applies(const Problem& p);
// Why it does not, for messages: "drag is on", "spin is on", "a rocket is on",
// "mass_rate is on", "the Earth's rotation is on"; empty when it applies.
std::string_view closed_form_blocker(const Problem& p);

// Solves the problem. `sink` (may be empty) receives the samples in time order:
// launch, every `interval` s, and the exact final row; `rows` (may be empty)
// the rows of `grid`.
// A target plane that is never reached ends the run on the ground (status ground), for both solvers.
Summary solve(const Problem& p, const SolveOptions& opt, const SampleSink& sink, const DownrangeGrid& grid = {},
              const DownrangeSink& rows = {});

// The numerical integrator alone (what solve() uses when there are air forces).
Summary integrate(const Problem& p, double interval, const SampleSink& sink, const DownrangeGrid& grid = {},
                  const DownrangeSink& rows = {});

}  // namespace traj
