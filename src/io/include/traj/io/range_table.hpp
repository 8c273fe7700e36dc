#pragma once
// Range tables (traj table): the distance options and the rows as CSV or
// JSON, in the scenario's unit system. The rows come from the core
// (traj/range_table.hpp, SI); here they are converted: MOA, mil, inches.
#include <string>
#include <string_view>
#include <vector>

#include "traj/io/scenario.hpp"
#include "traj/range_table.hpp"
#include "traj/result.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

// A table distance as given on the command line ("100 yd", or a bare number
// in the scenario's length unit) and the unit range and x are printed in:
// the one it was written with, or the scenario's length unit.
using TableDistance = GivenQuantity;
// Throws InputError naming `option` for a malformed value, another dimension, or a value <= 0.
TableDistance parse_table_distance(std::string_view text, const Scenario& s, std::string_view option);

// The columns, in order: range,x,t,y,z,speed,mach,drop,drop_moa,drop_mil,windage,windage_moa,windage_mil,
// energy (when the scenario gives a mass),angle_deg, then spin_drift when the scenario has a twist and drag
// (traj::stability_factor); none otherwise.
// --columns "x,drop,t": those, in that order (indices for the writers below; empty `list`: all).
// Throws InputError naming an unknown, unavailable or repeated column and listing the available ones.
using TableColumns = std::vector<std::size_t>;
TableColumns range_table_columns(const Scenario& s, std::string_view list = {});
// With `units` (--header-units), each name with the unit its JSON "columns" object gives: "x[yd]", "mach".
std::string range_table_csv_header(const Scenario& s, const TableColumns& c, const TableDistance& x_unit,
                                   bool units = false);
// range and x in `x_unit`; the other lengths as docs/many-runs.md "Range tables" says (y, z: m | ft; drop, windage, spin_drift: cm | in).
void append_range_table_csv_row(std::string& out, const Scenario& s, const TableColumns& c,
                                const TableDistance& x_unit, const RangeRow& r);
// One line: {"name":...,"units":...,"status":...,"columns":{"x":"yd",...},"table":[{...},...]}
void append_range_table_json(std::string& out, const Scenario& s, const TableColumns& c, const TableDistance& x_unit,
                             const Summary& sum, const std::vector<RangeRow>& rows);

}  // namespace io
}  // namespace traj
