#pragma once
// One file per subcommand: each registers its options and returns its action.
#include <functional>

#include "command_line.hpp"

namespace traj::cli {

using Action = std::function<int()>;

Action setup_run(Command& app);
Action setup_summary(Command& app);
Action setup_terminal(Command& app);
Action setup_plot(Command& app);
Action setup_sweep(Command& app);
Action setup_aim(Command& app);
Action setup_montecarlo(Command& app);
Action setup_table(Command& app);
Action setup_schema(Command& app);
// Hidden: the shell completion script, generated from `app` (all its subcommands).
Action setup_completion(Command& app);

}  // namespace traj::cli
