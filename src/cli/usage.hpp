#pragma once
// The command line as an input like any other: CLI11 parses it, and every
// CLI11 outcome maps to traj's exit codes (parse_command_line, in
// command_line.cpp). A usage error (an unknown subcommand or option, a missing
// or malformed value, a value out of range, options that exclude each other, a
// missing required option, an extra argument) is exit 2 with ONE line on stderr
// naming the argument, with a "did you mean" when a name is close. --help,
// --version and `traj help [SUBCOMMAND]` print to stdout, exit 0. Here: the
// validators whose messages those lines carry, and the options several
// subcommands share.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "traj/io/units.hpp"

namespace traj::cli {

// The parse (parse_command_line) and the help are command_line.hpp's.

// `traj help [SUBCOMMAND]`.
Action setup_help(Command& app);

// Validators whose messages read as traj's own (CLI11 puts "--name: " before them):
// a value among `names` ("must be one of csv, json, got \"xml\"; did you mean ...").
Check one_of(std::vector<std::string> names);
// A list of columns: not empty ("--columns \"$COLS\"" with COLS unset is a slip, not "every column").
Check column_list();
// A whole number min..max, digits only.
Check whole_number(std::uint64_t min, std::uint64_t max);
// Option `name`'s quantity of dimension `d`, > 0: "0.5 ms", "0.5ms" or a bare
// number in SI units (--interval: seconds); the option receives the SI number.
Check positive_si_quantity(const std::string& name, io::Dim d);

// -j,--jobs N (0: all cores) on a subcommand that runs in parallel.
void add_jobs_option(Command& app, unsigned& jobs);

// --precision N on a subcommand that prints numbers: sets io's number format.
void add_precision_option(Command& app);

// --header-units on a subcommand with CSV output: the flag, and the unit system of the header
// (std::nullopt without the flag). InputError when the flag is given with another --format, or
// when `units` (the scenarios' unit systems) are not all one.
void add_header_units_option(Command& app, bool& flag);
std::optional<io::UnitSystem> header_units(bool flag, const std::string& format,
                                           const std::vector<io::UnitSystem>& units);

// --pretty on a subcommand with JSON output: indented JSON (io::set_pretty_json).
// With `format` (the subcommand's --format, added before this option, so that
// its value is set when --pretty's callback runs): InputError when it is not
// json, as --header-units is refused with JSON (CSV has nothing to indent).
void add_pretty_option(Command& app, const std::string* format = nullptr);

}  // namespace traj::cli
