// traj sweep: one summary per point of a grid of varied scenario values
// (--vary launch.angle=5:85:1, repeatable: the last --vary changes fastest).
// The scenario is parsed once; points are set on the SI problem directly.
#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "parallel.hpp"
#include "progress.hpp"
#include "usage.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"
#include "vary.hpp"

namespace traj::cli {

namespace {

struct SweepOptions {
  ScenarioInput input;
  std::vector<std::string> vary;
  std::string format = "csv";
  std::string shard;
  std::string output;
  unsigned jobs = 0;
  bool header_units = false;
};

// A block of consecutive grid points: a thread's unit of work, solved together.
constexpr std::size_t kBlock = 256;
struct Point {
  std::size_t first = 0, count = 0;
};
struct Row {
  std::string text;
  std::vector<std::string> failed;  // the warning line of each point that failed ("" for a summary)
};

int run(const SweepOptions& o) {
  refuse_overwriting_inputs(o.output, o.input.files, "-o");
  const std::vector<std::string> files = o.input.sources();
  if (files.size() > 1) throw io::InputError("sweep takes one scenario file");
  const std::vector<std::string> paths = varied_paths(o.vary);
  const io::Varier varier = load_varier(files.empty() ? "" : files[0], o.input, paths, vary_options(o.vary), "sweep");
  const Grid grid(o.vary, varier);
  const Shard shard = parse_shard(o.shard);
  const std::size_t last = shard.end(grid.size());
  std::size_t next = shard.begin(grid.size());
  const std::size_t total = last - next;
  const bool csv = o.format == "csv";
  // One scenario: its unit system is every point's (units is no number --vary could change).
  const std::optional<io::UnitSystem> units = header_units(o.header_units, o.format, {varier.base().units});

  Output out(o.output);
  if (csv && shard.k == 0) {
    std::string h;
    append_value_header(h, varier, units);
    h += io::summary_csv_header(units);
    out.write(h);
  }
  Warnings warnings("grid points");
  warnings.settings(varier.base());
  Progress progress(total);
  auto produce = [&](Point& p) {
    if (next == last) return false;
    p.first = next;
    p.count = std::min(kBlock, last - next);
    next += p.count;
    return true;
  };
  auto work = [&](const Point& p, Row& r) {
    thread_local std::vector<std::vector<double>> values;
    thread_local std::vector<std::string> errors;
    values.resize(p.count);
    for (std::size_t k = 0; k < p.count; ++k) grid.point(p.first + k, values[k]);
    r.text.clear();
    summarize_points(r.text, varier, values, p.first, csv, warnings, errors);
    r.failed.assign(p.count, std::string());
    for (std::size_t k = 0; k < p.count; ++k) {
      if (!errors[k].empty()) {
        r.failed[k] = fmt::format("grid point {} ({}): {}", p.first + k, describe_values(paths, values[k]), errors[k]);
      }
    }
  };
  auto consume = [&](Row& r) {  // in grid order, so the lines shown are the first failures
    for (const std::string& f : r.failed) {
      if (!f.empty()) warnings.failed(f);
      progress.tick();
    }
    out.write(r.text);
  };
  ordered_parallel<Point, Row>(resolve_jobs(o.jobs), produce, work, consume);
  progress.finish();
  out.commit();
  return warnings.exit_code();
}

}  // namespace

Action setup_sweep(Command& app) {
  auto* sub = app.add_subcommand("sweep", "Summaries over a grid of varied scenario values (CSV, or JSON Lines)");
  auto opt = std::make_shared<SweepOptions>();
  opt->input.add_options(*sub, ScenarioInput::kOneToVary);
  sub->add_option("--vary", opt->vary, "key.path=start:stop:step (inclusive) or key.path=a,b,c; repeat for a grid")
      ->type_name("KEY=SPEC")
      ->allow_extra_args(false)  // one value per --vary: a scenario file after it stays positional
      ->required();
  sub->add_option("--format", opt->format, "csv (default) or json (JSON Lines)")->check(one_of({"csv", "json"}));
  add_shard_option(*sub, opt->shard, "grid points");
  add_header_units_option(*sub, opt->header_units);
  add_output_option(*sub, opt->output, "Write the summaries");
  add_jobs_option(*sub, opt->jobs);
  add_precision_option(*sub);
  add_pretty_option(*sub, &opt->format);
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
