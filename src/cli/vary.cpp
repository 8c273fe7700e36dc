#include "vary.hpp"

#include "traj/batch.hpp"

#include "traj/io/columns.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iterator>

#include <fmt/format.h>

#include "traj/io/error.hpp"
#include "traj/io/scenario_keys.hpp"
#include "traj/io/tables.hpp"
#include "traj/io/writers.hpp"

namespace traj::cli {

struct Axis {
  std::string path;
  std::vector<double> list;  // explicit values (scenario units), or empty for a range
  double start = 0.0, step = 0.0;  // a range, as written
  double scale = 0.0;   // 10^decimals of start and step, when both are short decimals (0 otherwise)
  double factor = 1.0;  // the range's unit in the scenario's units (1: bare numbers)
  std::size_t count = 0;
  // Short decimals are stepped as integers, so 0:1:0.1 gives 0.3, not 0.30000000000000004;
  // a range with a unit steps in that unit ("50 mph:60 mph:2 mph": 52 mph is --set's "52 mph").
  double at(std::size_t k) const {
    if (!list.empty()) return list[k];
    if (scale > 0.0) {
      return (std::round(start * scale) + static_cast<double>(k) * std::round(step * scale)) / scale * factor;
    }
    return (start + static_cast<double>(k) * step) * factor;
  }
};

namespace {

// Digits after the decimal point of a plain decimal ("0.25" -> 2), or -1 (exponent, too long).
int decimals(std::string_view text) {
  if (text.find_first_of("eE") != std::string_view::npos) return -1;
  const std::size_t dot = text.find('.');
  const int d = dot == std::string_view::npos ? 0 : static_cast<int>(text.size() - dot - 1);
  return d <= 9 ? d : -1;
}

std::vector<std::string_view> split(std::string_view s, char sep) {
  std::vector<std::string_view> parts;
  for (std::size_t pos = 0;;) {
    const std::size_t c = s.find(sep, pos);
    parts.push_back(s.substr(pos, c == std::string_view::npos ? c : c - pos));
    if (c == std::string_view::npos) return parts;
    pos = c + 1;
  }
}

std::size_t path_end(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
    throw io::InputError(fmt::format("--vary {}: expected key.path=start:stop:step or key.path=a,b,c", text));
  }
  return eq;
}

// "path=start:stop:step" (inclusive) or "path=a,b,c"; path `index` of the varier.
Axis parse_axis(const std::string& text, std::size_t index, const io::Varier& v) {
  const std::size_t eq = path_end(text);
  Axis a;
  a.path = text.substr(0, eq);
  const std::string what = "--vary " + text;
  const std::string spec = text.substr(eq + 1);
  const bool range = spec.find(':') != std::string::npos;
  const std::vector<std::string_view> parts = split(spec, range ? ':' : ',');
  std::vector<io::QuantityText> q;
  std::size_t with_unit = 0;
  for (std::string_view part : parts) {
    const double value = v.value(index, part, what);  // throws for no number or a unit of another dimension
    q.push_back(*io::split_quantity(part));
    with_unit += !q.back().unit.empty();
    if (!range) a.list.push_back(value);
  }
  // Bare numbers are in the scenario's units: a unit on some values only is a slip ("50,60 mph").
  if (with_unit != 0 && with_unit != parts.size()) {
    throw io::InputError(fmt::format("{}: give a unit on every value or on none (bare numbers are in the scenario's "
                                     "{} units)",
                                     what, io::to_string(v.base().units)));
  }
  if (!range) {
    a.count = a.list.size();
    return a;
  }
  if (parts.size() != 3) throw io::InputError(fmt::format("{}: expected start:stop:step", what));
  if (q[0].unit != q[1].unit || q[1].unit != q[2].unit) {
    throw io::InputError(fmt::format("{}: give start, stop and step in one unit", what));
  }
  const double start = q[0].number, stop = q[1].number, step = q[2].number;
  if (step == 0.0 || (stop - start) * step < 0.0) {
    throw io::InputError(fmt::format("{}: the step must be non-zero and go from start toward stop", what));
  }
  const double n = std::floor((stop - start) / step * (1.0 + 1e-12) + 1e-9) + 1.0;
  if (!(n <= static_cast<double>(kMaxPoints))) throw io::InputError(fmt::format("{}: too many points", what));
  int places = 0;
  for (const io::QuantityText& p : q) {
    const int d = decimals(p.digits);
    places = d < 0 || places < 0 ? -1 : std::max(places, d);
  }
  a.start = start;
  a.step = step;
  if (!q[0].unit.empty()) a.factor = v.value(index, fmt::format("1 {}", q[0].unit), what);
  if (places >= 0 && std::fabs(start) * std::pow(10.0, places) < 1e15 && std::fabs(step) * std::pow(10.0, places) < 1e15) {
    a.scale = std::pow(10.0, places);
  }
  a.count = static_cast<std::size_t>(n);
  return a;
}

}  // namespace

std::vector<std::string> varied_paths(const std::vector<std::string>& specs) {
  std::vector<std::string> paths;
  for (const std::string& spec : specs) paths.push_back(spec.substr(0, path_end(spec)));
  return paths;
}

Grid::Grid(const std::vector<std::string>& specs, const io::Varier& varier) {
  for (std::size_t i = 0; i < specs.size(); ++i) {
    Axis a = parse_axis(specs[i], i, varier);
    if (size_ > kMaxPoints / a.count) throw io::InputError("--vary: more than 1e9 points");
    size_ *= a.count;
    paths_.push_back(a.path);
    axes_.push_back(std::make_unique<Axis>(std::move(a)));
  }
}

Grid::~Grid() = default;

void Grid::point(std::size_t index, std::vector<double>& values) const {
  values.resize(axes_.size());
  for (std::size_t i = axes_.size(); i-- > 0;) {  // the last axis changes fastest
    values[i] = axes_[i]->at(index % axes_[i]->count);
    index /= axes_[i]->count;
  }
}

std::vector<std::string> vary_options(const std::vector<std::string>& specs) {
  std::vector<std::string> out;
  for (const std::string& spec : specs) out.push_back("--vary " + spec);
  return out;
}

io::Varier load_varier(const std::string& path, const ScenarioInput& in, const std::vector<std::string>& paths,
                       const std::vector<std::string>& what, std::string_view command) {
  for (std::size_t i = 0; i < paths.size(); ++i) {
    io::check_key_path(paths[i], what.at(i));
    // Two values for one path: the later would silently overwrite the earlier at every point.
    for (std::size_t j = 0; j < i; ++j) {
      if (paths[j] == paths[i]) {
        throw io::InputError(fmt::format("{}: {} is varied twice (also by {})", what[i], paths[i], what[j]));
      }
    }
  }
  const std::vector<io::Override> overrides = in.overrides();
  io::SourceInfo src;
  std::string text = "{}";
  if (path.empty()) {
    if (in.sets.empty()) throw io::InputError("no scenario: give a file, '-' for stdin, or --set key=value");
    src.name = "--set";
  } else {
    src.name = path;
    if (path != "-") src.base_dir = std::filesystem::path(path).parent_path().string();
    // One scenario object: JSON Lines of several is a batch, refused as such (not as malformed JSON).
    io::DocumentReader reader(path);
    io::Document d;
    if (reader.next(d)) text = std::move(d.text);
    if (reader.json_lines() && reader.next(d)) {
      throw io::InputError(fmt::format("{}: JSON Lines of several scenarios (line {} is a second one); {} varies "
                                       "one scenario: give a file of one",
                                       path, d.line, command));
    }
  }
  io::Varier v(text, src, overrides, paths, what);
  if (in.solver == SolverChoice::analytic && !closed_form_applies(v.base().problem)) {
    throw io::InputError(fmt::format("{}: --solver analytic: the closed form does not apply ({})", src.name,
                                     closed_form_blocker(v.base().problem)));
  }
  return v;
}

void append_value_header(std::string& out, const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    out += p;
    out += ',';
  }
}

void append_value_header(std::string& out, const io::Varier& v, std::optional<io::UnitSystem> units) {
  if (!units) return append_value_header(out, v.paths());
  for (std::size_t i = 0; i < v.paths().size(); ++i) {
    const std::optional<io::Dim> d = v.dim(i);
    out += io::column_header(v.paths()[i], d.value_or(io::Dim::none), *units);
    out += ',';
  }
}

void append_value_fields(std::string& out, const std::vector<double>& values) {
  for (double v : values) {
    io::append_number(out, v, "");
    out += ',';
  }
}

std::string describe_values(const std::vector<std::string>& paths, const std::vector<double>& values) {
  std::string out;
  for (std::size_t i = 0; i < paths.size() && i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += paths[i];
    out += '=';
    io::append_number(out, values[i], "");
  }
  return out;
}

void summarize_points(std::string& out, const io::Varier& v,
                      const std::vector<std::vector<double>>& values, std::size_t first, bool csv, Warnings& warnings,
                      std::vector<std::string>& errors) {
  thread_local std::vector<io::Scenario> scen;
  thread_local std::vector<const Problem*> problems;  // each point's, or null for an invalid one
  thread_local std::vector<std::optional<Summary>> sums;
  const std::size_t n = values.size();
  scen.resize(n);
  errors.assign(n, std::string());
  problems.assign(n, nullptr);
  for (std::size_t k = 0; k < n; ++k) {
    try {
      v.apply(values[k], scen[k]);
      problems[k] = &scen[k].problem;
    } catch (const io::InputError& e) {
      errors[k] = e.what();
    }
  }
  sums.resize(n);
  solve_batch(problems, sums);
  for (std::size_t k = 0; k < n; ++k) {
    if (errors[k].empty()) {
      const io::Scenario& s = scen[k];
      const Summary& sum = *sums[k];
      warnings.result(s, sum);
      if (csv) {
        append_value_fields(out, values[k]);
        io::append_summary_csv(out, s, sum);
      } else {
        io::append_summary_json(out, s, sum, v.paths(), values[k]);
      }
      continue;
    }
    if (csv) {
      append_value_fields(out, values[k]);
      io::BatchEntry e;
      e.error = errors[k];
      io::append_error_csv(out, e);
    } else {
      io::append_point_error_json(out, v.paths(), values[k], first + k, errors[k]);
    }
  }
}

}  // namespace traj::cli
