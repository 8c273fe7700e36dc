#pragma once
// Scenario format v1 (JSON): parsing, --set overrides, validation, and the
// conversion to the core's SI Problem. See docs/scenario-format.md.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "traj/io/units.hpp"
#include "traj/problem.hpp"
#include "traj/vacuum.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

namespace detail {
struct ScenarioValues;
}

struct Scenario {
  std::string name;
  UnitSystem units = UnitSystem::si;
  Problem problem;
  LaunchCase launch_case = LaunchCase::same_level;  // from the heights (and declared case, if any)
  double interval = 0.0;        // s between output rows; 0 = chosen automatically
  bool explicit_max_time = false;   // solver.max_time given (else it follows from the problem)
  bool explicit_max_steps = false;  // solver.max_steps given
  bool has_mass = false;  // a mass written (body.mass, body.weight, rocket.initial_mass): energies are printed only then
  // Settings that cannot act in this scenario ("wind: has no effect without
  // drag or spin"), one line each without the source; the CLI prints them.
  std::vector<std::string> warnings;
  std::string source;           // file name, "-" for stdin, or "--set"
  std::size_t index = 0;        // position in its file's batch
  // What the user wrote (typed, SI), from which `problem` was derived; what
  // varies a scenario changes these and derives again (traj/io/parameters.hpp).
  std::shared_ptr<const detail::ScenarioValues> values;
};

// "--set key.path=value": value is JSON when it parses as JSON, else a string.
struct Override {
  std::string path;   // dotted, numeric parts index arrays: "wind.0"
  std::string value;  // raw text
};
Override parse_override(std::string_view text);  // throws InputError

struct SourceInfo {
  std::string name;      // shown in messages ("shot.json", "-")
  std::string base_dir;  // relative paths in the scenario (tables, motors) resolve here
};

// Parses one document: a scenario object, or an array of them (a batch).
// Overrides apply to each scenario before validation. Throws InputError
// naming the file, the JSON path, or the line and column of malformed JSON.
std::vector<Scenario> parse_scenarios(std::string_view text, const SourceInfo& src,
                                      const std::vector<Override>& overrides);

// Reads a file ("-" = stdin) and parses it. Throws IoError if unreadable.
std::vector<Scenario> load_scenarios(const std::string& path, const std::vector<Override>& overrides);

// Output interval when none is given: a 1-2-5 step giving 100-250 rows over the flight time
// without drag (flight_time_estimate); the flight itself may be shorter or longer.
double default_interval(const Scenario& s);

}  // namespace io
}  // namespace traj
