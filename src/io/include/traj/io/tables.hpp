#pragma once
// Cd(Re) tables: plain text, two columns "re,cd" (comma, tab or spaces),
// '#' comments, an optional header row. Re strictly increasing and > 0,
// Cd finite and > 0. Errors name the file and line.
#include <string>
#include <string_view>

#include "traj/forces/drag.hpp"

namespace traj::io {

TableCd parse_cd_table(std::string_view text, const std::string& name);
TableCd load_cd_table(const std::string& path);  // throws IoError when unreadable

// Reads a whole file; throws IoError naming it.
std::string read_file(const std::string& path);

}  // namespace traj::io
