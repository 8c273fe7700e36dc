// traj plot: trajectories drawn as one SVG picture, one curve per scenario.
#include <filesystem>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "traj/io/batch.hpp"
#include "traj/io/columns.hpp"
#include "traj/io/error.hpp"
#include "traj/io/samples.hpp"
#include "traj/io/svg.hpp"
#include "usage.hpp"
#include "vary.hpp"

namespace traj::cli {

namespace {
struct PlotOptions {
  ScenarioInput input;
  std::string view = "side";
  std::string x_column;  // empty: from the view
  std::string y_column;
  double interval = 0.0;
  std::string title;
  std::string units;  // empty: the first scenario's
  int width = 800;
  int height = 600;
  bool equal = false;
  std::string csv;  // plot this trajectory CSV instead of solving scenarios
  std::vector<std::string> vary;  // a sweep: one curve per grid point of one scenario
  std::string montecarlo;          // plot this montecarlo --samples-out file instead of solving scenarios
  std::vector<std::string> hit;    // its --hit zones
  std::string histogram;           // a histogram of this figure of its samples instead
  std::string output;
};

const io::TrajectoryColumn& column(const std::string& name) {
  const io::TrajectoryColumn* c = io::find_trajectory_column(name);
  if (!c) throw io::InputError(fmt::format("unknown column '{}' (columns: {})", name, io::trajectory_column_names()));
  return *c;
}

// A CSV column's axis label: with the unit of `u` when the unit system is known, else the
// header's own unit (or none).
std::string label(const io::CsvTable& t, std::string_view name, std::optional<io::UnitSystem> u) {
  const io::TrajectoryColumn* c = io::find_trajectory_column(name);
  if (c && u) return io::column_label(*c, *u);
  const std::size_t col = t.column(name);
  const std::string_view unit = col < t.header.size() ? t.unit(col) : std::string_view();
  return unit.empty() ? std::string(name) : fmt::format("{} ({})", name, unit);
}

// The unit system a header's units say ("x[ft]": english), for the columns `names`; nullopt
// when none says (no units, or units both systems share, as t[s]). Throws for units of
// neither system, or of both in one header.
std::optional<io::UnitSystem> header_system(const io::CsvTable& t, const std::vector<std::string>& names) {
  std::optional<io::UnitSystem> found;
  std::string found_in;
  for (const std::string& name : names) {
    const std::size_t col = t.column(name);
    const io::TrajectoryColumn* c = io::find_trajectory_column(name);
    if (col == t.header.size() || !c) continue;
    const std::string_view unit = t.unit(col);
    if (unit.empty()) continue;
    const std::string_view si = io::unit_symbol(c->dim, io::UnitSystem::si);
    const std::string_view en = io::unit_symbol(c->dim, io::UnitSystem::english);
    if (unit != si && unit != en) {
      throw io::InputError(fmt::format("{}: column {}: unit \"{}\" is neither SI ({}) nor English ({})", t.source,
                                       t.header[col], io::one_line(unit), si, en));
    }
    if (si == en) continue;
    const io::UnitSystem u = unit == si ? io::UnitSystem::si : io::UnitSystem::english;
    if (found && *found != u) {
      throw io::InputError(fmt::format("{}: columns {} and {} are in different unit systems", t.source, found_in,
                                       t.header[col]));
    }
    found = u;
    found_in = t.header[col];
  }
  return found;
}

// --csv: the curves of a trajectory CSV; units as the header says (--header-units), else as
// --units says, else not known (the axes are labelled without a unit).
int run_csv(const PlotOptions& o) {
  if (!o.input.files.empty() || !o.input.sets.empty()) {
    throw io::InputError("--csv: plot either a CSV or scenarios (files, --set), not both");
  }
  const io::CsvTable table = io::load_csv(o.csv);
  // An empty picture would look like a flight that went nowhere.
  if (table.rows.empty()) throw io::InputError(fmt::format("{}: a header and no rows: nothing to plot", io::clip(o.csv)));
  const std::string x = !o.x_column.empty() ? o.x_column : "x";
  const std::string y = !o.y_column.empty() ? o.y_column : (o.view == "top" ? "z" : "y");
  const std::string stem = o.csv == "-" ? "stdin" : std::filesystem::path(o.csv).stem().string();
  const auto series = io::csv_series(table, x, y, stem);
  std::optional<io::UnitSystem> units = header_system(table, {x, y});
  if (!o.units.empty()) {
    const io::UnitSystem asked = o.units == "english" ? io::UnitSystem::english : io::UnitSystem::si;
    if (units && *units != asked) {
      throw io::InputError(fmt::format("--units {}: {}: the header's units are {}", o.units, io::clip(o.csv),
                                       io::to_string(*units)));
    }
    units = asked;
  }
  io::PlotOptions po;
  po.x_label = label(table, x, units);
  po.y_label = label(table, y, units);
  po.width = o.width;
  po.height = o.height;
  po.equal_scale = o.equal;
  po.y_down = y == "z";  // seen from above with downrange to the right: +z (right of the line of fire) down the page
  po.title = !o.title.empty() ? o.title : (series.size() == 1 ? series.front().name : stem);
  write_output(o.output, io::write_svg(series, po));
  return kOk;
}

// --montecarlo: the records of a montecarlo --samples-out file (JSON Lines), in the units they
// were written in (all the same).
std::vector<io::SampleRecord> read_samples(const std::string& file, io::UnitSystem& units) {
  io::DocumentReader reader(file);
  std::vector<io::SampleRecord> out;
  io::Document d;
  while (reader.next(d)) {
    const std::string where = d.line > 0 ? fmt::format("{}:{}", io::clip(file), d.line) : io::clip(file);
    std::optional<io::RunIdentity> id;
    out.push_back(io::parse_sample_json(d.text, where, id));
    if (out.size() == 1) units = out.front().units;
    if (out.back().units != units) {
      throw io::InputError(fmt::format("{}: units {}, unlike the first record's {}", where,
                                       io::to_string(out.back().units), io::to_string(units)));
    }
  }
  if (out.empty()) throw io::InputError(fmt::format("{}: no sample records: nothing to plot", io::clip(file)));
  return out;
}

// --montecarlo: the landing ellipse (or the target plane's) of a Monte Carlo run's samples.
int run_montecarlo(const PlotOptions& o) {
  if (!o.input.files.empty() || !o.input.sets.empty() || !o.csv.empty() || !o.vary.empty()) {
    throw io::InputError("--montecarlo: plot either a samples file or scenarios (files, --set, --csv, --vary), not both");
  }
  if (o.view != "side" || !o.x_column.empty() || !o.y_column.empty() || !o.units.empty()) {
    throw io::InputError("--montecarlo: the picture's axes and units are the samples' (no --view, --x, --y, --units)");
  }
  io::UnitSystem units = io::UnitSystem::si;
  const std::vector<io::SampleRecord> records = read_samples(o.montecarlo, units);
  if (!o.histogram.empty()) {
    if (!o.hit.empty()) throw io::InputError("--hit draws a zone on the ellipse picture, not on a --histogram");
    const io::FigureValues f = io::figure_values(records, o.histogram, units);
    if (f.values.empty()) {
      throw io::InputError(fmt::format("{}: none of its {} sample records has a {}: nothing to plot",
                                       io::clip(o.montecarlo), records.size(), o.histogram));
    }
    io::PlotOptions po;
    po.x_label = fmt::format("{} ({})", o.histogram, f.unit);
    po.y_label = "samples";
    po.width = o.width;
    po.height = o.height;
    po.title = !o.title.empty() ? o.title : fmt::format("{}: {} of {} samples", o.histogram, f.values.size(), records.size());
    write_output(o.output, io::write_histogram_svg(f.values, po));
    return kOk;
  }
  std::vector<io::HitZone> zones;
  for (const std::string& h : o.hit) zones.push_back(io::parse_hit_zone(h, units));
  const io::ScatterPlot plot = io::samples_scatter(records, units, zones, io::clip(o.montecarlo));
  io::PlotOptions po;
  po.x_label = plot.x_label;
  po.y_label = plot.y_label;
  po.width = o.width;
  po.height = o.height;
  po.y_down = true;  // seen from above (+z right of the line of fire) or from behind the gun (drop down)
  po.title = !o.title.empty() ? o.title
                              : fmt::format("{} Monte Carlo samples",
                                            o.montecarlo == "-" ? "stdin" : std::filesystem::path(o.montecarlo).stem().string());
  write_output(o.output, io::write_scatter_svg(plot, po));
  return kOk;
}

// --vary: the scenarios of a sweep grid, each named by its values ("launch.angle=30").
constexpr std::size_t kMaxCurves = 1000;

std::vector<io::Scenario> sweep_scenarios(const PlotOptions& o) {
  const std::vector<std::string> files = o.input.sources();
  if (files.size() > 1) throw io::InputError("plot --vary takes one scenario file");
  const io::Varier varier = load_varier(files.empty() ? "" : files[0], o.input, varied_paths(o.vary),
                                         vary_options(o.vary), "plot --vary");
  const Grid grid(o.vary, varier);
  if (grid.size() > kMaxCurves) {
    throw io::InputError(fmt::format("plot --vary: {} curves; at most {} fit in one picture", grid.size(), kMaxCurves));
  }
  std::vector<io::Scenario> out(grid.size());
  std::vector<double> values;
  for (std::size_t i = 0; i < grid.size(); ++i) {
    grid.point(i, values);
    varier.apply(values, out[i]);
    std::string name;
    for (std::size_t k = 0; k < values.size(); ++k)
      name += fmt::format("{}{}={}", k ? " " : "", grid.paths()[k], values[k]);
    out[i].name = name;
  }
  return out;
}

int run(const PlotOptions& o) {
  std::vector<std::string> inputs = o.input.files;
  inputs.push_back(o.csv);
  inputs.push_back(o.montecarlo);
  refuse_overwriting_inputs(o.output, inputs, "-o");
  if (!o.hit.empty() && o.montecarlo.empty()) throw io::InputError("--hit draws a zone of a --montecarlo picture");
  if (!o.histogram.empty() && o.montecarlo.empty()) throw io::InputError("--histogram draws a figure of a --montecarlo file");
  if (!o.montecarlo.empty()) return run_montecarlo(o);
  if (!o.csv.empty()) return run_csv(o);
  const io::TrajectoryColumn& xc = column(!o.x_column.empty() ? o.x_column : "x");
  const io::TrajectoryColumn& yc = column(!o.y_column.empty() ? o.y_column : (o.view == "top" ? "z" : "y"));
  const auto scenarios = o.vary.empty() ? o.input.load() : sweep_scenarios(o);
  for (const io::Scenario& s : scenarios) {
    for (const io::TrajectoryColumn* c : {&xc, &yc}) {
      if (!c->available(s)) {
        throw io::InputError(fmt::format("{}: scenario '{}': column '{}' ({}) needs {}", s.source, s.name, c->name,
                                         c->description, c->needs));
      }
    }
  }
  const io::UnitSystem units = !o.units.empty() ? (o.units == "english" ? io::UnitSystem::english : io::UnitSystem::si)
                               : scenarios.empty() ? io::UnitSystem::si
                                                   : scenarios.front().units;

  // As traj run: warning lines, and exit 5 or 6 when a curve is not the flight that was asked.
  Warnings warnings;
  for (const io::Scenario& s : scenarios) warnings.settings(s);
  std::vector<io::PlotSeries> series;
  for (const io::Scenario& s : scenarios) {
    std::vector<Sample> rows;
    const Summary sum =
        solve(s.problem, o.input.options_for(s, o.interval), [&](const Sample& row) { rows.push_back(row); });
    warnings.result(s, sum);
    series.push_back(io::trajectory_series(s, sum, rows, xc, yc, units));
  }

  io::PlotOptions po;
  po.x_label = io::column_label(xc, units);
  po.y_label = io::column_label(yc, units);
  po.width = o.width;
  po.height = o.height;
  po.equal_scale = o.equal;
  po.y_down = yc.name == "z";  // seen from above with downrange to the right: +z (right of the line of fire) down the page
  if (!o.title.empty()) {
    po.title = o.title;
  } else if (scenarios.size() == 1) {
    po.title = scenarios.front().name;
  } else {
    po.title = fmt::format("{} trajectories", scenarios.size());
  }
  write_output(o.output, io::write_svg(series, po));
  return warnings.exit_code(0);
}
}  // namespace

Action setup_plot(Command& app) {
  auto* sub = app.add_subcommand("plot", "Draw the trajectories as one SVG picture (one curve per scenario)");
  auto opt = std::make_shared<PlotOptions>();
  opt->input.add_options(*sub);
  sub->add_option("--view", opt->view, "side (y against x, the default) or top (z against x)")
      ->check(one_of({"side", "top"}));
  sub->add_option("--x", opt->x_column, "Column on the horizontal axis (default x): " + io::trajectory_column_names());
  sub->add_option("--y", opt->y_column, "Column on the vertical axis (default: y, or z for --view top)");
  sub->add_option("--csv", opt->csv,
                  "Plot a trajectory CSV (traj run's output; a 'scenario' column splits the curves) instead of "
                  "solving scenarios; '-' reads stdin. Units: the header's (--header-units), else --units, else none");
  sub->add_option("--montecarlo", opt->montecarlo,
                  "Draw a montecarlo --samples-out file (JSON Lines; '-' reads stdin) instead of solving scenarios: "
                  "the landing points (or the hits on the target plane), their 1-, 2- and 3-sigma ellipses and "
                  "centre, and the pad (or the point of aim)")
      ->type_name("FILE");
  sub->add_option("--hit", opt->hit,
                  "With --montecarlo: draw a zone, as montecarlo --hit takes it (target.circle=R, target.rect=W,H, "
                  "ground.circle=R[@X,Z], ground.polygon=X,Z;X,Z;X,Z...); repeatable")
      ->type_name("ZONE")
      ->allow_extra_args(false);
  sub->add_option("--histogram", opt->histogram,
                  "With --montecarlo: a histogram of this figure of the samples instead (range, lateral, apex, "
                  "time_of_flight, impact_speed, impact_x, impact_z, target_*)")
      ->type_name("FIGURE");
  sub->add_option("--vary", opt->vary,
                  "Draw a sweep of one scenario: key.path=start:stop:step or key.path=a,b,c (repeat for a grid), "
                  "one curve per point")
      ->type_name("KEY=SPEC")
      ->allow_extra_args(false);
  sub->add_option("--interval", opt->interval,
                  "Time between points: 0.05, \"50 ms\" (bare: seconds; default: scenario output.interval, else "
                  "100-250 points over the flight time without drag)")
      ->type_name("TIME")
      ->transform(positive_si_quantity("--interval", io::Dim::time));
  sub->add_option("--title", opt->title, "Title (default: the scenario's name, or 'N trajectories')");
  sub->add_option("--units", opt->units, "si or english (default: the first scenario's)")
      ->check(one_of({"si", "english"}));
  sub->add_option("--width", opt->width, "Picture width, px (200-10000)")->check(whole_number(200, 10000));
  sub->add_option("--height", opt->height, "Picture height, px (200-10000)")->check(whole_number(200, 10000));
  sub->add_flag("--equal", opt->equal, "Same scale on both axes (true shapes; for --view side/top)");
  add_output_option(*sub, opt->output, "Write the SVG picture");
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
