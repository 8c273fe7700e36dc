#pragma once
// The command line as an input like any other: CLI11 parses it, and every
// CLI11 outcome maps here to traj's exit codes. A usage error (an unknown
// subcommand or option, a missing or malformed value, a value out of range,
// options that exclude each other, a missing required option, an extra
// argument) is exit 2 with ONE line on stderr naming the argument, with a
// "did you mean" when a name is close. --help, --version and `traj help
// [SUBCOMMAND]` print to stdout, exit 0.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "traj/io/units.hpp"

namespace traj::cli {

// Parses argv into `app`. std::nullopt: a subcommand's action is to run;
// otherwise the exit code (what was printed: help, version or the error line).
std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv);

// `traj help [SUBCOMMAND]`.
Action setup_help(CLI::App& app);

// Validators whose messages read as traj's own (CLI11 puts "--name: " before them):
// a value among `names` ("must be one of csv, json, got \"xml\"; did you mean ...").
CLI::Validator one_of(std::vector<std::string> names);
// A whole number min..max, digits only.
CLI::Validator whole_number(std::uint64_t min, std::uint64_t max);
// Option `name`'s quantity of dimension `d`, > 0: "0.5 ms", "0.5ms" or a bare
// number in SI units (--interval: seconds); the option receives the SI number.
CLI::Validator positive_si_quantity(const std::string& name, io::Dim d);

// -j,--jobs N (0: all cores) on a subcommand that runs in parallel.
void add_jobs_option(CLI::App& app, unsigned& jobs);

// --precision N on a subcommand that prints numbers: sets io's number format.
void add_precision_option(CLI::App& app);

// --header-units on a subcommand with CSV output: the flag, and the unit system of the header
// (std::nullopt without the flag). InputError when the flag is given with another --format, or
// when `units` (the scenarios' unit systems) are not all one.
void add_header_units_option(CLI::App& app, bool& flag);
std::optional<io::UnitSystem> header_units(bool flag, const std::string& format,
                                           const std::vector<io::UnitSystem>& units);

// --pretty on a subcommand with JSON output: indented JSON (io::set_pretty_json).
void add_pretty_option(CLI::App& app);

}  // namespace traj::cli
