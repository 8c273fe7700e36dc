#pragma once
// The scenario parser's steps, for the batch and parameter code in io:
// parse one JSON document, apply a --set override, build one scenario.
#include <cstddef>
#include <string>
#include <string_view>

#include "json_reader.hpp"
#include "traj/io/scenario.hpp"

namespace traj::io::detail {

// Throws InputError "name:line:col: malformed JSON: ...", the name being
// "source:line" for a line of a file (line > 0), else the source.
json parse_document(std::string_view text, std::string_view source, std::size_t line = 0);
// Validates one scenario object; errors name `prefix` + the JSON path (not the source).
// A scenario with launch.zero is zeroed (scenario_zero.hpp) unless `zero` is false:
// then its bore lies along the line of sight, for the caller to zero or aim.
Scenario build_scenario(const json& j, const std::string& prefix, const SourceInfo& src, std::size_t index,
                        bool zero = true);
void apply_scenario_override(json& doc, const Override& o);
// Whether the key of a dotted path names a data file (drag.cd_table, rocket.motor, a stage's motor).
bool names_file(std::string_view dotted_path);

}  // namespace traj::io::detail
