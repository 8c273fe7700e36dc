// traj: projectile trajectories from JSON scenarios. main only parses the
// command line (usage.cpp maps its errors) and maps exceptions to the
// documented exit codes.
#include <cstdio>
#include <cstring>
#include <exception>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "manual.hpp"
#include "signals.hpp"
#include "usage.hpp"
#include "traj/io/error.hpp"

namespace {
struct Subcommand {
  const char* name;
  traj::cli::Action (*setup)(traj::cli::Command&);
  bool needs_all = false;  // works on the other subcommands' definitions
};
constexpr Subcommand kCommands[] = {{"run", traj::cli::setup_run},     {"summary", traj::cli::setup_summary},
                                 {"terminal", traj::cli::setup_terminal}, {"plot", traj::cli::setup_plot},
                                 {"sweep", traj::cli::setup_sweep}, {"aim", traj::cli::setup_aim},
                                 {"montecarlo", traj::cli::setup_montecarlo}, {"table", traj::cli::setup_table},
                                 {"schema", traj::cli::setup_schema}, {"help", traj::cli::setup_help, true},
                                 {"completion", traj::cli::setup_completion, true},
                                 {"manpage", traj::cli::setup_manpage, true}};
}  // namespace

int main(int argc, char** argv) {
  using namespace traj::cli;
  install_signal_cleanup();
  Command app{"traj: projectile trajectory calculator (closed forms, drag, spin, rockets)", "traj"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "traj 0.1.0");
  // Start-up: when argv[1] names a subcommand (other than help), only its
  // options are built; the parse is the same, since exactly one subcommand is
  // taken. Otherwise (--help, --version, help, completion, manpage, a typo)
  // all of them are, for the help text, the completion script, the man page
  // and the "did you mean".
  const Subcommand* invoked = nullptr;
  for (const Subcommand& c : kCommands) {
    if (argc > 1 && std::strcmp(argv[1], c.name) == 0 && !c.needs_all) invoked = &c;
  }
  std::vector<Action> actions;
  for (const Subcommand& c : kCommands) {
    if (!invoked || invoked == &c) actions.push_back(c.setup(app));
  }
  add_help_footers(app);
  try {
    if (const std::optional<int> rc = parse_command_line(app, argc, argv)) return *rc;
    for (const Action& a : actions) {
      const int rc = a();
      if (rc >= 0) return rc;
    }
    return kInternal;
  } catch (const traj::io::InputError& e) {
    fmt::print(stderr, "traj: {}\n", e.what());
    return e.unreadable_file ? kIoError : kInvalidInput;
  } catch (const traj::io::IoError& e) {
    fmt::print(stderr, "traj: {}\n", e.what());
    return kIoError;
  } catch (const std::exception& e) {
    fmt::print(stderr, "traj: internal error: {}\n", e.what());
    return kInternal;
  }
}
