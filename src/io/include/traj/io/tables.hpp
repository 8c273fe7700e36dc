#pragma once
// Cd tables: plain text, two columns (comma, tab or spaces), '#' comments, an
// optional header row naming the variable: "re,cd" (the default) or
// "mach,cd". Re strictly increasing and > 0, or Mach strictly increasing,
// >= 0 and <= kMaxTableMach; Cd finite and > 0. Errors name the file and line.
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "traj/forces/drag.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

// The largest Mach number a table may hold: beyond it the abscissae are taken
// for Reynolds numbers under a wrong header.
inline constexpr double kMaxTableMach = 50.0;

TableCd parse_cd_table(std::string_view text, const std::string& name);
TableCd load_cd_table(const std::string& path);  // throws IoError when unreadable

// The standard drag functions shipped in data/ and built into the program, in
// docs/physics.md order: "G1", "G2", "G5", "G6", "G7", "G8", "GI", "GS", "RA4".
std::span<const std::string_view> standard_drag_function_names();
// One of them by name (case-insensitive), its C_D against Mach; nullptr when
// there is none of that name. Each is parsed once, on its first use (thread-safe).
const TableCd* standard_drag_function(std::string_view name);
// Its name as listed ("g7" -> "G7"), or "" when there is none of that name.
std::string_view standard_drag_function_name(std::string_view name);

// Reads a whole file; throws IoError naming it.
std::string read_file(const std::string& path);

// Where a data file a scenario names (a C_D table, a motor) is: an absolute
// `name` as it is; a relative one in `base_dir` (the directory of the file that
// names it; "" for the current directory, as for --set), then in each
// directory of TRAJ_DATA_PATH (':'-separated), then in the installed
// share/traj/data (beside the executable's bin/, then the configured prefix's).
// The first that exists; none: `name` in `base_dir`, so the error names it.
std::string find_data_file(const std::string& name, const std::string& base_dir);
// The directories searched after `base_dir`, in order (for messages and docs).
std::vector<std::string> data_search_path();

}  // namespace io
}  // namespace traj
