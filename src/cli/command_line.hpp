#pragma once
// The command line without CLI11: a Command is traj or one of its subcommands,
// an Option one of its options, a Check a validator. Each definition goes,
// unchanged and in the same order, to the CLI11 definition behind it, so the
// parse, --help, the man page and the completions are what CLI11 makes of
// them. CLI11 is header-only and costs 11-12 s in every file that includes it:
// command_line.cpp is the one file that does (the tests/layering test holds
// it). It defines the options, parses, maps every CLI11 outcome to an exit code
// and one line, prints the help, and describes what it was given as data
// (OptionSpec, for the man page and the completions).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace traj::cli {

enum class SolverChoice;  // common.hpp

// A validator (CLI::Validator): `test` returns "" when the text is accepted, else why
// not; it may rewrite the text (Option::transform). `description` is what the help
// shows after the option's type ("{csv,json}"; "": nothing).
struct Check {
  std::function<std::string(std::string&)> test;
  std::string description;
};

class Option {
 public:
  Option* type_name(std::string name);
  Option* check(Check c);      // the value must pass
  Option* transform(Check c);  // the value must pass, and may be rewritten first
  Option* required();
  Option* allow_extra_args(bool allow);
  Option* excludes(Option* other);

 private:
  friend class Command;
  explicit Option(CLI::Option* o) : o_(o) {}
  CLI::Option* o_;
};

// An option as the command line holds it (what CLI11 reports of it), read by the man
// page and the completion scripts.
struct OptionSpec {
  std::string name;             // how messages name it: "--jobs"; a positional's "scenarios"
  std::string all_names;        // "-j,--jobs"; a positional's "scenarios"
  std::string positional_name;  // "scenarios" ("" for an option)
  std::vector<std::string> short_names;  // "j"
  std::vector<std::string> long_names;   // "jobs"
  std::string description;
  std::string type_name;  // "UINT", "TEXT:{csv,json}"
  std::string group;      // "": hidden
  bool positional = false;
  bool required = false;
  int type_size = 0;          // 0: a flag
  int expected_max = 0;       // the values it takes at most (0: a flag)
  bool repeats = false;       // as many values as given
  std::vector<std::string> excludes;  // the names of the options it excludes
  std::vector<std::string> needs;     // and of those it needs
};

class Command {
 public:
  Command(std::string description, std::string name);  // the top level
  ~Command();
  Command(const Command&) = delete;
  Command& operator=(const Command&) = delete;

  Command* add_subcommand(std::string name, std::string description);
  Command* group(std::string name);  // "": hidden from the help
  Command* require_subcommand(int n);
  void set_version_flag(std::string name, std::string version);
  // The help's footer: fixed text, and a callback whose text comes first, run only
  // when the help is printed.
  void footer(std::string text);
  void footer(std::function<std::string()> text);

  Option* add_option(std::string name, std::string& into, std::string help);
  Option* add_option(std::string name, std::vector<std::string>& into, std::string help);
  Option* add_option(std::string name, double& into, std::string help);
  Option* add_option(std::string name, int& into, std::string help);
  Option* add_option(std::string name, unsigned& into, std::string help);
  Option* add_option(std::string name, std::uint64_t& into, std::string help);
  Option* add_option(std::string name, SolverChoice& into, std::string help);
  Option* add_option_function(std::string name, std::function<void(const int&)> f, std::string help);
  Option* add_flag(std::string name, bool& into, std::string help);
  Option* add_flag_function(std::string name, std::function<void(std::int64_t)> f, std::string help);

  bool parsed() const;  // the command line selected this subcommand

  // What it was given, as data.
  std::string name() const;
  std::string description() const;
  std::string group_name() const;  // "": hidden
  std::string version() const;     // the top level's --version text
  std::vector<OptionSpec> options() const;
  std::vector<const Command*> subcommands() const;  // in the order they were added
  std::vector<Command*> subcommands();

 private:
  friend std::optional<int> parse_command_line(Command& app, int argc, const char* const* argv);
  friend int print_help(const Command& app, const std::string& subcommand);
  explicit Command(CLI::App* app);
  Option* wrap(CLI::Option* o);

  std::unique_ptr<CLI::App> own_;  // the top level's; a subcommand's belongs to its parent
  CLI::App* app_;
  std::vector<std::unique_ptr<Command>> subs_;
  std::vector<std::unique_ptr<Option>> options_;
};

// Parses argv into `app`. std::nullopt: a subcommand's action is to run;
// otherwise the exit code (what was printed: help, version or the error line).
std::optional<int> parse_command_line(Command& app, int argc, const char* const* argv);

// `traj help [SUBCOMMAND]`: prints the help of `app`, or of the subcommand named.
// The exit code: kOk, or kInvalidInput (an unknown name, one line on stderr).
int print_help(const Command& app, const std::string& subcommand);

}  // namespace traj::cli
