#pragma once
// What the subcommands share: scenario inputs, output destinations, exit codes.
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "traj/io/scenario.hpp"
#include "traj/solve.hpp"

namespace traj::cli {

// Documented in README. CLI11's own usage errors use 100 and up.
enum ExitCode : int { kOk = 0, kInternal = 1, kInvalidInput = 2, kIoError = 3, kSomeFailed = 4 };

// --solver: which solver answers. On the command line: auto, analytic, numeric.
enum class SolverChoice {
  automatic,  // the closed form when it applies (and the scenario does not ask for the integrator)
  analytic,   // the closed form; an error when it does not apply
  numeric,    // the integrator, always
};

// Scenario sources shared by run, summary, ...: files, '-', --set, --solver.
struct ScenarioInput {
  std::vector<std::string> files;
  std::vector<std::string> sets;
  SolverChoice solver = SolverChoice::automatic;

  void add_options(CLI::App& app);
  // Loads and validates everything before any output is written.
  std::vector<io::Scenario> load() const;
  SolveOptions options_for(const io::Scenario& s, double interval_override) const;
};

}  // namespace traj::cli
