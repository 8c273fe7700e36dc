// The whole path a user's file takes: parse -> solve -> write CSV and JSON.
// The solver is bounded (max_time, max_steps, row count) so one input stays
// fast. Checks: no exception but io::InputError, every number written is
// finite, and numbers are missing (JSON null, empty CSV field) only when the
// run's status says why (non_finite), or, in the summary CSV, when the JSON
// summary of the same run has no such number (a field the run does not have).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_check.hpp"
#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "traj/io/scenario.hpp"
#include "traj/io/writers.hpp"
#include "traj/solve.hpp"

namespace {

constexpr long kMaxSteps = 20'000;      // per scenario, keeps one input well under a second
constexpr double kMaxTime = 1e6;        // s
constexpr double kMaxRows = 2'000.0;    // trajectory rows per scenario
constexpr std::size_t kMaxScenarios = 4;

void check_summary(const traj::Summary& s, std::string_view text) {
  if (s.status == traj::Status::non_finite) return;
  using traj::fuzz::check;
  const traj::EventPoint& end = s.final_state;
  check(std::isfinite(end.t) && end.t >= 0.0 && end.x.allFinite(), "bad final state", text);
  // An impact exactly when the status says so; then it is the final state.
  check(s.impact.has_value() == (s.status == traj::Status::impact), "impact without status impact", text);
  check(s.time_of_flight.has_value() == s.impact.has_value() && s.range.has_value() == s.impact.has_value(),
        "time_of_flight or range without an impact", text);
  if (s.impact) {
    check(*s.time_of_flight == end.t && s.impact->t == end.t, "impact is not the final state", text);
    check(std::isfinite(*s.range) && *s.range >= 0.0, "bad range", text);
  }
  if (s.apex) {
    check(s.apex->x.allFinite(), "non-finite apex", text);
    check(s.apex->t > 0.0 && s.apex->t <= end.t + 1e-9 * std::max(1.0, end.t), "apex outside the flight", text);
  }
  check(std::isfinite(s.max_speed), "non-finite max_speed", text);
}

// The numbers of a JSON summary by the name of their CSV column: nested keys joined
// with '_' ({"apex":{"height":..}} -> "apex_height").
void numbers_by_column(const nlohmann::json& j, const std::string& prefix, std::set<std::string>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string name = prefix.empty() ? it.key() : prefix + "_" + it.key();
    if (it->is_object()) numbers_by_column(*it, name, out);
    else if (it->is_number()) out.insert(name);
  }
}

void run_one(traj::io::Scenario s, std::string_view text) {
  traj::SolverDef& sd = s.problem.solver;
  sd.max_steps = std::min(sd.max_steps, kMaxSteps);
  sd.max_time = std::min(sd.max_time, kMaxTime);
  if (s.problem.solver.method != traj::Method::dopri5) sd.dt = std::max(sd.dt, sd.max_time / kMaxSteps);
  const double interval = s.interval > 0.0 ? s.interval : traj::io::default_interval(s);
  traj::fuzz::check(std::isfinite(interval) && interval > 0.0, "default_interval is not a positive number", text);
  traj::io::check_row_count(s, interval, "output.interval");  // InputError past the documented cap
  if (traj::io::time_bound(s) / interval > kMaxRows) return;  // legal, but too slow to fuzz

  traj::SolveOptions opt;
  opt.interval = interval;
  const traj::io::Columns cols = traj::io::Columns::of(s);
  std::string csv = traj::io::trajectory_csv_header(cols, false);
  std::vector<traj::Sample> rows;
  double last_t = -1.0;
  const traj::Summary sum = traj::solve(s.problem, opt, [&](const traj::Sample& row) {
    traj::fuzz::check(row.t >= last_t, "samples out of time order", text);
    last_t = row.t;
    rows.push_back(row);
    traj::io::append_trajectory_csv_row(csv, s, cols, row, false);
  });
  traj::fuzz::check(!rows.empty(), "no trajectory row", text);
  check_summary(sum, text);
  const bool degraded = sum.status == traj::Status::non_finite;
  traj::fuzz::check_csv(csv, 0, degraded, {}, {"event"});  // event: the word of a row at an event, else empty

  std::string json;
  traj::io::append_run_json(json, s, sum, rows);
  traj::io::append_summary_json(json, s, sum);
  traj::fuzz::check_json_lines(json, degraded);

  s.name = "fuzz";  // a quoted name would need a real CSV reader; JSON already covers its escaping
  std::string summary_csv = traj::io::summary_csv_header();
  traj::io::append_summary_csv(summary_csv, s, sum);
  // A summary CSV column is empty for a field the run does not have (no drag: no
  // terminal_velocity; no impact: no impact_x). The same record in JSON says which:
  // it leaves the field out or writes null. So the columns that may be empty are
  // those with no number in the JSON summary ("apex_height" is apex.height), and no
  // list here has to follow the summary's fields as they are added.
  std::string summary_json;
  traj::io::append_summary_json(summary_json, s, sum);
  std::set<std::string> numbers;
  numbers_by_column(nlohmann::json::parse(summary_json), "", numbers);
  std::vector<std::string> absent;
  const std::string header = traj::io::summary_csv_header();
  for (std::string_view c : traj::fuzz::split(std::string_view(header).substr(0, header.find('\n')), ','))
    if (!numbers.count(std::string(c))) absent.emplace_back(c);
  const std::vector<std::string_view> optional(absent.begin(), absent.end());
  // Text beside the five leading words: the names of the models the run used.
  traj::fuzz::check_csv(summary_csv, 5, degraded, optional, {"spin_model", "cd_model"});
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<traj::io::Scenario> scenarios;
  try {
    scenarios = traj::io::parse_scenarios(text, traj::io::SourceInfo{"fuzz.json", ""}, {});
    for (std::size_t i = 0; i < std::min(scenarios.size(), kMaxScenarios); ++i) run_one(scenarios[i], text);
  } catch (const traj::io::InputError&) {
  }
  return 0;
}
