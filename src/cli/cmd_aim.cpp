// traj aim: firing solutions. The launch elevation(s) that hit a point (low
// and high arc), or the speed at the scenario's elevation, or the elevation
// of maximum range. The math is traj::aim_angle/aim_speed/max_range in the
// core; this file parses the target and prints the answer in the scenario's units.
#include <cmath>
#include <iterator>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "traj/aim.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"

namespace traj::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct AimCliOptions {
  ScenarioInput input;
  std::string target;
  std::string solve = "angle";
  bool max_range = false;
  double miss_tol = 1e-6;
  std::string output;
};

void num(std::string& out, std::string_view key, double v) {
  fmt::format_to(std::back_inserter(out), ",\"{}\":", key);
  if (std::isfinite(v)) {
    fmt::format_to(std::back_inserter(out), "{}", v == 0.0 ? 0.0 : v);
  } else {
    out += "null";
  }
}

AimTarget parse_target(const std::string& text, const io::Scenario& s) {
  std::vector<double> v;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t c = text.find(',', pos);
    const std::string part = text.substr(pos, c == std::string::npos ? c : c - pos);
    char* end = nullptr;
    const double x = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(x)) {
      throw io::InputError(fmt::format("--target {}: expected X[,Y[,Z]] as numbers in {}", text,
                                       io::unit_symbol(io::Dim::length, s.units)));
    }
    v.push_back(io::to_si(x, io::Dim::length, s.units));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  if (v.size() > 3) throw io::InputError(fmt::format("--target {}: expected at most X,Y,Z", text));
  AimTarget t;
  t.x = v[0];
  t.y = v.size() > 1 ? v[1] : s.problem.target.height;
  if (t.y < 0.0) throw io::InputError(fmt::format("--target {}: the height Y must be >= 0 (altitude above the ground)", text));
  if (v.size() > 2) t.z = v[2];
  return t;
}

void impact_fields(std::string& out, const io::Scenario& s, const Summary& f) {
  const auto len = [&](double m) { return io::from_si(m, io::Dim::length, s.units); };
  num(out, "time_of_flight", f.time_of_flight);
  out += ",\"impact\":{";
  fmt::format_to(std::back_inserter(out), "\"x\":{}", len(f.impact.x[0]) == 0.0 ? 0.0 : len(f.impact.x[0]));
  num(out, "y", len(f.impact.x[1]));
  num(out, "z", len(f.impact.x[2]));
  num(out, "speed", io::from_si(velocity(f.impact.x).norm(), io::Dim::speed, s.units));
  num(out, "angle_deg", impact_angle_deg(velocity(f.impact.x)));
  out += '}';
  num(out, "apex_height", len(f.apex.x[1]));
}

int run(const AimCliOptions& o) {
  const auto scenarios = o.input.load();
  if (scenarios.size() != 1) throw io::InputError("aim takes one scenario");
  const io::Scenario& s = scenarios[0];
  const auto len = [&](double m) { return io::from_si(m, io::Dim::length, s.units); };
  const auto spd = [&](double v) { return io::from_si(v, io::Dim::speed, s.units); };
  AimOptions ao;
  ao.force_numeric = o.input.options_for(s, 0.0).force_numeric;
  ao.miss_tol = io::to_si(o.miss_tol, io::Dim::length, s.units);

  std::string out = "{\"name\":";
  io::append_json_string(out, s.name);
  fmt::format_to(std::back_inserter(out), ",\"units\":\"{}\"", io::to_string(s.units));
  if (o.max_range) {
    if (!o.target.empty()) throw io::InputError("--max-range and --target: give one");
    try {
      const MaxRange m = max_range(s.problem, ao);
      out += ",\"status\":\"max_range\"";
      num(out, "angle_deg", m.angle * kDeg);
      num(out, "range", len(m.range));
      num(out, "speed", spd(launch_polar(s.problem).speed));
      impact_fields(out, s, m.flight);
    } catch (const std::domain_error&) {
      out += ",\"status\":\"unreachable\",\"message\":\"no elevation reaches the target plane\"";
    }
    out += "}\n";
    write_output(o.output, out);
    return kOk;
  }
  if (o.target.empty()) throw io::InputError("aim: give --target X[,Y[,Z]] or --max-range");
  const AimTarget t = parse_target(o.target, s);
  const bool by_speed = o.solve == "speed";
  const AimResult r = by_speed ? aim_speed(s.problem, t, ao) : aim_angle(s.problem, t, ao);

  fmt::format_to(std::back_inserter(out), ",\"solve\":\"{}\",\"target\":{{\"x\":{}", o.solve, len(t.x));
  num(out, "y", len(t.y));
  if (t.z) num(out, "z", len(*t.z));
  out += '}';
  fmt::format_to(std::back_inserter(out), ",\"status\":\"{}\"", r.reachable ? "hit" : "unreachable");
  if (!r.reachable) {
    std::string msg;
    const std::string_view lu = io::unit_symbol(io::Dim::length, s.units);
    if (by_speed) {
      msg = fmt::format("unreachable: no speed up to {:.1f} {} at {:.1f}° lands on the target (best {:.1f} {})",
                        spd(r.speed_tried), io::unit_symbol(io::Dim::speed, s.units),
                        launch_polar(s.problem).angle * kDeg, len(r.max_range), lu);
    } else if (r.max_range > 0.0) {
      msg = fmt::format("unreachable: maximum range at this speed is {:.1f} {} at {:.1f}°", len(r.max_range), lu,
                        r.max_range_angle * kDeg);
    } else {
      msg = fmt::format("unreachable: the target height {:.1f} {} is above every apex at this speed", len(t.y), lu);
    }
    out += ",\"message\":";
    io::append_json_string(out, msg);
  }
  out += ",\"solutions\":[";
  for (std::size_t i = 0; i < r.solutions.size(); ++i) {
    const AimSolution& a = r.solutions[i];
    if (i) out += ',';
    fmt::format_to(std::back_inserter(out), "{{\"arc\":\"{}\"", a.arc);
    num(out, "angle_deg", a.angle * kDeg);
    num(out, "azimuth_deg", a.azimuth * kDeg);
    num(out, "speed", spd(a.speed));
    num(out, "miss", len(a.miss));
    impact_fields(out, s, a.flight);
    out += '}';
  }
  out += ']';
  if (!by_speed) {
    num(out, "max_range", len(r.max_range));
    num(out, "max_range_angle_deg", r.max_range_angle * kDeg);
  }
  out += "}\n";
  write_output(o.output, out);
  return kOk;
}

}  // namespace

Action setup_aim(CLI::App& app) {
  auto* sub = app.add_subcommand("aim", "Firing solution: the elevation (or speed) that hits a target point");
  auto opt = std::make_shared<AimCliOptions>();
  opt->input.add_options(*sub);
  sub->add_option("--target", opt->target,
                  "X[,Y[,Z]] in the scenario's length unit: downrange, altitude (default target.height), lateral")
      ->type_name("X,Y,Z");
  sub->add_option("--solve", opt->solve, "angle (default: low and high arc at the scenario's speed) or speed")
      ->check(CLI::IsMember({"angle", "speed"}));
  sub->add_flag("--max-range", opt->max_range, "Find the elevation of maximum range instead");
  sub->add_option("--miss-tolerance", opt->miss_tol, "Largest miss (scenario length unit) accepted as a hit")
      ->check(CLI::PositiveNumber);
  add_output_option(*sub, opt->output, "Write the answer");
  return [sub, opt]() { return sub->parsed() ? run(*opt) : -1; };
}

}  // namespace traj::cli
