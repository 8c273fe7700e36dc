// traj table: a range table, one row at each multiple of --every downrange
// up to --to (default: the end of the flight). The rows are the core's
// (traj::range_table); io::append_range_table_* prints them in the
// scenario's units.
#include <cmath>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "usage.hpp"
#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "traj/io/range_table.hpp"
#include "traj/io/writers.hpp"

namespace traj::cli {

namespace {

struct TableOptions {
  ScenarioInput input;
  std::string every;
  std::string to;
  std::string format = "csv";
  std::string output;
  std::string columns;
  bool header_units = false;
};

// "812.5 yd" in the x column's unit.
std::string in_unit(double m, const io::TableDistance& u) { return fmt::format("{:g} {}", m / u.per_unit, u.unit); }

int run(const TableOptions& o) {
  refuse_overwriting_inputs(o.output, o.input.files, "-o");
  const auto scenarios = o.input.load();
  require_one_scenario(scenarios, "table");
  const io::Scenario& s = scenarios[0];
  const io::TableDistance every = io::parse_table_distance(o.every, s, "--every");
  const io::TableColumns columns = io::range_table_columns(s, o.columns);
  const bool units = header_units(o.header_units, o.format, {s.units}).has_value();
  RangeTableOptions ro;
  ro.every = every.si;
  const bool explicit_to = !o.to.empty();
  ro.through_target = explicit_to;  // up to --to the rows decide; without it the target plane ends the table
  if (explicit_to) {
    ro.to = io::parse_table_distance(o.to, s, "--to").si;
    if (ro.to < every.si) {
      throw io::InputError(fmt::format("--to: must be at least --every ({}), got {}", o.every, o.to));
    }
    if (ro.to / every.si > io::kMaxRows) {
      throw io::InputError(fmt::format("--every {}: gives about {:.3g} rows up to {}, more than the limit of {:g}; "
                                       "raise --every",
                                       o.every, ro.to / every.si, o.to, io::kMaxRows));
    }
  } else {
    ro.to = every.si * io::kMaxRows;  // the row limit
  }

  Warnings warnings;
  warnings.settings(s);
  std::vector<RangeRow> rows;
  const Summary sum = range_table(s.problem, ro, [&](const RangeRow& r) { rows.push_back(r); });
  // A default limit, an underflow, a target plane never reached: its own warning line (and exit code).
  const bool reported = warnings.result(s, sum);
  if (!reported && sum.status != Status::downrange && explicit_to) {
    const double reached = rows.empty() ? 0.0 : rows.back().distance;
    const Vec3 end = position(sum.final_state.x) - s.problem.launch.position;
    warnings.incomplete(s, fmt::format("the table ends at {} ({} at t = {:g} s, {} downrange), before --to {}",
                                       in_unit(reached, every), to_string(sum.status), sum.final_state.t,
                                       in_unit(end.dot(s.problem.launch.downrange()), every), o.to));
  } else if (sum.status == Status::downrange && !explicit_to) {
    warnings.incomplete(s, fmt::format("the table stops at the row limit of {:g} rows (give --to)", io::kMaxRows));
  }

  std::string out;
  if (o.format == "csv") {
    out = io::range_table_csv_header(s, columns, every, units);
    for (const RangeRow& r : rows) io::append_range_table_csv_row(out, s, columns, every, r);
  } else {
    io::append_range_table_json(out, s, columns, every, sum, rows);
  }
  write_output(o.output, out);
  return warnings.exit_code(0);
}

}  // namespace

Action setup_table(Command& app) {
  auto* sub = app.add_subcommand("table", "Write a range table: a row at each multiple of a distance downrange");
  auto opt = std::make_shared<TableOptions>();
  opt->input.add_options(*sub, ScenarioInput::kOne);
  sub->add_option("--every", opt->every,
                  "Distance between rows: \"100 yd\", 50 (bare: the scenario's length unit); x is printed in its unit")
      ->type_name("LENGTH")
      ->required();
  sub->add_option("--to", opt->to, "Last row (default: the end of the flight)")->type_name("LENGTH");
  sub->add_option("--format", opt->format, "csv or json")->check(one_of({"csv", "json"}));
  sub->add_option("--columns", opt->columns, "Only these columns, in this order: x,drop_moa,windage_moa (CSV and JSON)")
      ->type_name("LIST")
      ->check(column_list());
  add_header_units_option(*sub, opt->header_units);
  add_output_option(*sub, opt->output, "Write the table");
  add_precision_option(*sub);
  add_pretty_option(*sub, &opt->format);
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
