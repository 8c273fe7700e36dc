// The whole path a user's file takes: parse -> solve -> write CSV and JSON.
// The solver is bounded (max_time, max_steps, row count) so one input stays
// fast. Checks: no exception but io::InputError, every number written is
// finite, and numbers are missing (JSON null, empty CSV field) only when the
// run's status says why (non_finite).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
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
  traj::fuzz::check_csv(csv, 0, degraded);

  std::string json;
  traj::io::append_run_json(json, s, sum, rows);
  traj::io::append_summary_json(json, s, sum);
  traj::fuzz::check_json_lines(json, degraded);

  s.name = "fuzz";  // a quoted name would need a real CSV reader; JSON already covers its escaping
  std::string summary_csv = traj::io::summary_csv_header();
  traj::io::append_summary_csv(summary_csv, s, sum);
  // Empty without drag, spin or a rocket; the impact's without an impact, the apex's without an apex.
  std::vector<std::string_view> optional{"terminal_velocity", "spin_factor",  "max_acceleration", "liftoff_time",
                                         "burnout_time",      "burnout_speed", "burnout_altitude", "burnout_mass",
                                         "total_impulse",     "max_mach"};
  if (!sum.impact) {
    for (std::string_view c : {"time_of_flight", "range", "impact_time", "impact_x", "impact_y", "impact_z", "impact_vx",
                               "impact_vy", "impact_vz", "impact_speed", "impact_angle_deg"})
      optional.push_back(c);
  }
  if (!sum.apex) {
    for (std::string_view c : {"apex_time", "apex_height", "apex_x", "apex_z"}) optional.push_back(c);
  }
  traj::fuzz::check_csv(summary_csv, 5, degraded, optional);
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
