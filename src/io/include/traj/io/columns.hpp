#pragma once
// The trajectory columns a plot (or any other consumer) can pick by name:
// one table row per column, so a new quantity (spin, cl, mass, thrust) is one
// new row in src/io/columns.cpp. Values are SI; the dimension converts them
// to the scenario's unit system and names the unit in axis labels.
#include <span>
#include <string>
#include <string_view>

#include "traj/io/scenario.hpp"
#include "traj/io/units.hpp"
#include "traj/result.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

struct TrajectoryColumn {
  std::string_view name;         // as in the CSV header: "t", "vy", "re"
  std::string_view description;  // "vertical velocity", for --help and messages
  Dim dim;                       // of the value; Dim::none for dimensionless
  double (*value)(const Sample&);          // SI
  bool (*available)(const Scenario&);      // false: the scenario has no such column
  std::string_view needs;        // what `available` requires, for messages ("drag")
  bool from_state;               // value depends on (t, state) only, so events can be placed
};

// Every column, in CSV order.
std::span<const TrajectoryColumn> trajectory_columns();

// The column named `name`, or nullptr.
const TrajectoryColumn* find_trajectory_column(std::string_view name);

// "t, x, y, ..." for messages and help.
std::string trajectory_column_names();

// Axis label with the unit of `u`: "x (m)", "vy (ft/s)", "re".
std::string column_label(const TrajectoryColumn& c, UnitSystem u);

// CSV header name with the unit of `u`: "x[m]", "vy[ft/s]", "re" (--header-units).
std::string column_header(std::string_view name, Dim d, UnitSystem u);
std::string column_header(std::string_view name, std::string_view unit);

// The column's value at `s`, in the unit system `u`.
inline double column_value(const TrajectoryColumn& c, const Sample& s, UnitSystem u) {
  return from_si(c.value(s), c.dim, u);
}

}  // namespace io
}  // namespace traj
