// traj run: the sampled trajectory of each scenario, as CSV or JSON.
#include <memory>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "usage.hpp"
#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "traj/io/writers.hpp"

namespace traj::cli {

namespace {
struct RunOptions {
  ScenarioInput input;
  double interval = 0.0;
  std::string format = "csv";
  std::string output;
  std::string columns;
  bool header_units = false;
};

int run(const RunOptions& o) {
  refuse_overwriting_inputs(o.output, o.input.files, "-o");
  const auto scenarios = o.input.load();
  for (const auto& s : scenarios) {  // refuse billions of rows before computing any
    const char* origin = o.interval > 0.0   ? "--interval"
                         : s.interval > 0.0 ? "output.interval"
                                            : "output.interval (default)";
    io::check_row_count(s, o.input.options_for(s, o.interval).interval, origin);
  }
  const bool several = scenarios.size() > 1;
  const bool csv = o.format == "csv";
  std::vector<io::UnitSystem> systems;
  for (const auto& s : scenarios) systems.push_back(s.units);
  const std::optional<io::UnitSystem> units = header_units(o.header_units, o.format, systems);
  // One CSV column holds one unit: a batch in both systems is refused, not written in m and ft
  // under one header (JSON says each trajectory's units).
  if (csv) {
    for (const auto& s : scenarios) {
      if (s.units == scenarios.front().units) continue;
      const io::Scenario& f = scenarios.front();
      throw io::InputError(fmt::format("run: the scenarios mix unit systems ({} '{}' is {}, {} '{}' is {}) and a CSV "
                                       "column holds one unit: run them apart, or give --format json",
                                       f.source, f.name, io::to_string(f.units), s.source, s.name,
                                       io::to_string(s.units)));
    }
  }
  // One set of columns for all (--columns picks among them, in its order); with several
  // scenarios a trailing "scenario" column tells CSV rows apart.
  io::Columns cols;
  for (const auto& s : scenarios) cols.merge(io::Columns::of(s));
  if (!o.columns.empty()) cols.pick(o.columns, csv && several);
  Warnings warnings;
  for (const auto& s : scenarios) warnings.settings(s);
  std::string out;
  if (csv) {
    out = io::trajectory_csv_header(cols, several, units);
    for (const auto& s : scenarios) {
      const Summary sum = solve(s.problem, o.input.options_for(s, o.interval),
                                [&](const Sample& row) { io::append_trajectory_csv_row(out, s, cols, row, several); });
      warnings.result(s, sum);
    }
  } else {
    for (const auto& s : scenarios) {
      std::vector<Sample> rows;
      const Summary sum =
          solve(s.problem, o.input.options_for(s, o.interval), [&](const Sample& row) { rows.push_back(row); });
      io::append_run_json(out, s, sum, rows, o.columns.empty() ? nullptr : &cols);
      warnings.result(s, sum);
    }
  }
  write_output(o.output, out);
  return warnings.exit_code(0);
}
}  // namespace

Action setup_run(Command& app) {
  auto* sub = app.add_subcommand("run", "Write the sampled trajectory (CSV, or JSON with the summary)");
  auto opt = std::make_shared<RunOptions>();
  opt->input.add_options(*sub);
  sub->add_option("--interval", opt->interval,
                  "Time between rows: 0.05, \"50 ms\" (bare: seconds; default: scenario output.interval, else "
                  "100-250 rows over the flight time without drag)")
      ->type_name("TIME")
      ->transform(positive_si_quantity("--interval", io::Dim::time));
  sub->add_option("--format", opt->format, "csv or json")->check(one_of({"csv", "json"}));
  sub->add_option("--columns", opt->columns,
                  "Only these columns, in this order: t,x,y (CSV header and JSON rows; scenario and event too)")
      ->type_name("LIST")
      ->check(column_list());
  add_header_units_option(*sub, opt->header_units);
  add_output_option(*sub, opt->output, "Write the trajectory");
  add_precision_option(*sub);
  add_pretty_option(*sub, &opt->format);
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
