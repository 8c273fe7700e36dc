#pragma once
// One file per subcommand: each registers its options and returns its action.
#include <functional>

#include <CLI/CLI.hpp>

namespace traj::cli {

using Action = std::function<int()>;

Action setup_run(CLI::App& app);
Action setup_summary(CLI::App& app);
Action setup_terminal(CLI::App& app);
Action setup_plot(CLI::App& app);
Action setup_sweep(CLI::App& app);
Action setup_aim(CLI::App& app);
Action setup_montecarlo(CLI::App& app);
Action setup_table(CLI::App& app);
Action setup_schema(CLI::App& app);
// Hidden: the shell completion script, generated from `app` (all its subcommands).
Action setup_completion(CLI::App& app);

}  // namespace traj::cli
