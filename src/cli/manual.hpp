#pragma once
// traj's manual, from the one definition of its command line: the man page
// (the hidden `traj manpage`, run by the build to write traj.1) lists the
// subcommands and options CLI11 was given, the exit codes of kExitStatuses
// and the examples of kExamples; --help shows the same examples (each
// subcommand's footer) and exit codes (the top level's footer).
#include <span>

#include "commands.hpp"

namespace traj::cli {

// One command line of the help and the man page, run as written (by the examples
// test) from the directory holding scenarios/ and data/: the source tree, or the
// installed examples directory.
struct Example {
  const char* subcommand;
  const char* command;  // a shell line starting "traj "
  const char* what;     // what it prints, one sentence
};
std::span<const Example> examples();

struct ExitStatus {
  int code;
  const char* meaning;
};
std::span<const ExitStatus> exit_statuses();

// The help footers: each subcommand of `app` its examples, `app` the exit codes.
void add_help_footers(Command& app);

// `traj manpage [-o FILE] [--examples]`: the roff of traj(1), or (--examples) the
// example command lines, one a line. Not listed by the help.
Action setup_manpage(Command& app);

}  // namespace traj::cli
