// traj aim: firing solutions. The launch elevation(s) that hit a point (low
// and high arc), or the speed at the scenario's elevation, or the elevation
// of maximum range. The math is traj::aim_angle/aim_speed/max_range in the
// core; this file parses the target and prints the answer in the scenario's units.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "usage.hpp"
#include "traj/aim.hpp"
#include "traj/io/error.hpp"
#include "traj/io/parameters.hpp"
#include "traj/io/answers.hpp"

namespace traj::cli {

namespace {

struct AimCliOptions {
  ScenarioInput input;
  std::string target;
  std::string solve = "angle";
  bool max_range = false;
  std::string zero;      // a length; bare numbers in the scenario's unit
  std::string miss_tol;  // a length; bare numbers in the scenario's unit (default 1e-6)
  std::string output;
};

// The target in SI, and the unit to echo it in: the one its parts were written in when they
// share one (bare parts take the scenario's), else the scenario's length unit.
AimTarget parse_target(const std::string& text, const io::Scenario& s, io::GivenQuantity& unit) {
  std::vector<double> v;
  std::vector<io::GivenQuantity> given;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t c = text.find(',', pos);
    const std::string part = text.substr(pos, c == std::string::npos ? c : c - pos);
    if (part.empty()) {
      throw io::InputError(fmt::format("--target {}: expected X[,Y[,Z]], each a length (bare numbers in {})", text,
                                       io::unit_symbol(io::Dim::length, s.units)));
    }
    // A bare number is in the scenario's length unit; "200 m" or "250 yd" carry their own.
    given.push_back(io::parse_given(part, io::Dim::length, s.units, fmt::format("--target {}", text)));
    v.push_back(given.back().si);
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  if (v.size() > 3) throw io::InputError(fmt::format("--target {}: expected at most X,Y,Z", text));
  unit = given[0];
  for (const io::GivenQuantity& g : given) {
    if (g.unit != unit.unit) unit = io::parse_given("1", io::Dim::length, s.units, "--target");
  }
  AimTarget t;
  t.x = v[0];
  t.y = v.size() > 1 ? v[1] : s.problem.target.height;
  if (t.y < 0.0) throw io::InputError(fmt::format("--target {}: the height Y must be >= 0 (altitude above the ground)", text));
  if (v.size() > 2) t.z = v[2];
  // Behind the launcher (X < 0 on the line of fire): solve the azimuth too, so the answer faces it.
  if (!t.z && t.x < 0.0) t.z = 0.0;
  return t;
}

int sight_answer(const AimCliOptions& o, const io::Scenario& s, const ZeroSolution& z, double d, const AimOptions& ao,
                 std::string_view solve, const std::optional<io::GivenQuantity>& given);

// --zero DIST: the elevation whose trajectory crosses the line of sight DIST downrange (traj::aim_zero).
int zero(const AimCliOptions& o, const io::Scenario& s, const AimOptions& ao) {
  const io::GivenQuantity given = io::parse_given(o.zero, io::Dim::length, s.units, "--zero");
  const double d = given.si;
  if (!(d > 0.0)) {
    throw io::InputError(
        fmt::format("--zero: must be > 0 {}, got {}", io::unit_symbol(io::Dim::length, s.units), o.zero));
  }
  const ZeroSolution z = aim_zero(s.problem, io::launch_family(s), d, ao);
  return sight_answer(o, s, z, d, ao, "zero", given);
}

// Aiming at the scenario's target plane (target.distance): the elevation that strikes it on the
// line of sight (traj::aim_target).
int at_target(const AimCliOptions& o, const io::Scenario& s, const AimOptions& ao) {
  const ZeroSolution z = aim_target(s.problem, io::launch_family(s), ao);
  return sight_answer(o, s, z, *s.problem.target.distance, ao, "target", std::nullopt);
}

// The answer of --zero or the target plane: the solution's figures, or why there is none (exit 6).
int sight_answer(const AimCliOptions& o, const io::Scenario& s, const ZeroSolution& z, double d, const AimOptions& ao,
                 std::string_view solve, const std::optional<io::GivenQuantity>& given) {
  const std::string why = z.found ? std::string() : io::zero_unreachable_message(s, z, d, ao.miss_tol);
  io::AimAnswer a{.s = s, .solve = solve, .status = z.found ? "hit" : "unreachable", .zero = given};
  if (z.found) {
    a.zero_solution = &z;
  } else {
    a.message = why;
  }
  std::string out;
  io::append_aim_json(out, a);
  write_output(o.output, out);
  if (!z.found) {
    std::fprintf(stderr, "traj: aim: %s\n", io::one_line(why).c_str());
    return kNoSolution;
  }
  return kOk;
}

int run(const AimCliOptions& o) {
  refuse_overwriting_inputs(o.output, o.input.files, "-o");
  const auto scenarios = o.input.load();
  require_one_scenario(scenarios, "aim");
  const io::Scenario& s = scenarios[0];
  AimOptions ao;
  ao.miss_tol = io::to_si(1e-6, io::Dim::length, s.units);
  if (!o.miss_tol.empty()) {
    ao.miss_tol = io::parse_quantity(o.miss_tol, io::Dim::length, s.units, "--miss-tolerance");
    if (!(ao.miss_tol > 0.0)) {
      throw io::InputError(fmt::format("--miss-tolerance: must be > 0 {}, got {}",
                                       io::unit_symbol(io::Dim::length, s.units), o.miss_tol));
    }
  }

  std::string out;
  if (o.max_range) {
    if (!o.target.empty()) throw io::InputError("--max-range and --target: give one");
    if (!o.zero.empty()) throw io::InputError("--max-range and --zero: give one");
    std::optional<MaxRange> m;
    try {
      m = max_range(s.problem, io::launch_family(s), ao);
    } catch (const std::domain_error&) {
    }
    const bool reached = m.has_value();
    io::AimAnswer a{.s = s, .status = reached ? "max_range" : "unreachable"};
    if (reached) {
      a.max_range = &*m;
    } else {
      a.message = "no elevation reaches the target plane";
    }
    io::append_aim_json(out, a);
    write_output(o.output, out);
    if (!reached) std::fprintf(stderr, "traj: aim: no elevation reaches the target plane\n");
    return reached ? kOk : kNoSolution;
  }
  if (!o.zero.empty()) {
    if (!o.target.empty()) throw io::InputError("--zero and --target: give one");
    return zero(o, s, ao);
  }
  if (o.target.empty()) {
    if (s.problem.target.distance) return at_target(o, s, ao);
    throw io::InputError("aim: give --target X[,Y[,Z]], --max-range or --zero DIST (or a scenario with target.distance)");
  }
  io::GivenQuantity unit;
  const AimTarget t = parse_target(o.target, s, unit);
  const bool by_speed = o.solve == "speed";
  const LaunchFamily family = io::launch_family(s);
  const AimResult r = by_speed ? aim_speed(s.problem, family, t, ao) : aim_angle(s.problem, family, t, ao);

  io::AimAnswer a{
      .s = s, .solve = o.solve, .status = r.reachable ? "hit" : "unreachable", .target = t, .target_unit = unit, .result = &r};
  if (!r.reachable) a.message = io::aim_unreachable_message(s, t, r, by_speed);
  io::append_aim_json(out, a);
  write_output(o.output, out);
  if (!r.reachable) {
    std::fprintf(stderr, "traj: aim: %s\n", io::one_line(io::aim_unreachable_message(s, t, r, by_speed)).c_str());
    return kNoSolution;
  }
  return kOk;
}

}  // namespace

Action setup_aim(Command& app) {
  auto* sub = app.add_subcommand("aim", "Firing solution: the elevation (or speed) that hits a target point");
  auto opt = std::make_shared<AimCliOptions>();
  opt->input.add_options(*sub, ScenarioInput::kOne);
  sub->add_option("--target", opt->target,
                  "X[,Y[,Z]] in the scenario's length unit: downrange, altitude (default target.height), lateral "
                  "(without it, --zero or --max-range: the scenario's target plane, target.distance)")
      ->type_name("X,Y,Z");
  sub->add_option("--solve", opt->solve, "angle (default: low and high arc at the scenario's speed) or speed")
      ->check(one_of({"angle", "speed"}));
  sub->add_flag("--max-range", opt->max_range, "Find the elevation of maximum range instead");
  sub->add_option("--zero", opt->zero,
                  "Zero: the elevation whose trajectory crosses the line of sight this far downrange (\"100 yd\"; "
                  "bare: the scenario's length unit)")
      ->type_name("LENGTH");
  sub->add_option("--miss-tolerance", opt->miss_tol,
                  "Largest miss accepted as a hit: a length (bare: the scenario's unit; default 1e-6)")
      ->type_name("LENGTH");
  add_output_option(*sub, opt->output, "Write the answer");
  add_precision_option(*sub);
  add_pretty_option(*sub);
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
