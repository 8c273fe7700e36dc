// traj aim: firing solutions. The launch elevation(s) that hit a point (low
// and high arc), or the speed at the scenario's elevation, or the elevation
// of maximum range. The math is traj::aim_angle/aim_speed/max_range in the
// core; this file parses the target and prints the answer in the scenario's units.
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "commands.hpp"
#include "common.hpp"
#include "output.hpp"
#include "usage.hpp"
#include "traj/aim.hpp"
#include "traj/io/error.hpp"
#include "traj/io/parameters.hpp"
#include "traj/io/writers.hpp"

namespace traj::cli {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct AimCliOptions {
  ScenarioInput input;
  std::string target;
  std::string solve = "angle";
  bool max_range = false;
  std::string zero;      // a length; bare numbers in the scenario's unit
  std::string miss_tol;  // a length; bare numbers in the scenario's unit (default 1e-6)
  std::string output;
};

AimTarget parse_target(const std::string& text, const io::Scenario& s) {
  std::vector<double> v;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t c = text.find(',', pos);
    const std::string part = text.substr(pos, c == std::string::npos ? c : c - pos);
    if (part.empty()) {
      throw io::InputError(fmt::format("--target {}: expected X[,Y[,Z]], each a length (bare numbers in {})", text,
                                       io::unit_symbol(io::Dim::length, s.units)));
    }
    // A bare number is in the scenario's length unit; "200 m" or "250 yd" carry their own.
    v.push_back(io::parse_quantity(part, io::Dim::length, s.units, fmt::format("--target {}", text)));
    if (c == std::string::npos) break;
    pos = c + 1;
  }
  if (v.size() > 3) throw io::InputError(fmt::format("--target {}: expected at most X,Y,Z", text));
  AimTarget t;
  t.x = v[0];
  t.y = v.size() > 1 ? v[1] : s.problem.target.height;
  if (t.y < 0.0) throw io::InputError(fmt::format("--target {}: the height Y must be >= 0 (altitude above the ground)", text));
  if (v.size() > 2) t.z = v[2];
  // Behind the launcher (X < 0 on the line of fire): solve the azimuth too, so the answer faces it.
  if (!t.z && t.x < 0.0) t.z = 0.0;
  return t;
}

// time_of_flight, impact {x, y, z, speed, angle_deg}, apex_height: the flight that answers
// (it has an impact: the core returns only flights that reach the target plane). apex_height
// is null for a shot that never rises (aimed level or down at a lower target).
void impact_fields(io::JsonWriter& j, const io::Scenario& s, const Summary& f) {
  const auto len = [&](double m) { return io::from_si(m, io::Dim::length, s.units); };
  const EventPoint& hit = f.impact.value_or(f.final_state);
  j.field("time_of_flight", f.time_of_flight);
  j.key("impact").begin_object();
  j.field("x", len(hit.x[0]));
  j.field("y", len(hit.x[1]));
  j.field("z", len(hit.x[2]));
  j.field("speed", io::from_si(velocity(hit.x).norm(), io::Dim::speed, s.units));
  j.field("angle_deg", impact_angle_deg(velocity(hit.x)));
  j.end_object();
  j.field("apex_height", f.apex ? std::optional<double>(len(f.apex->x[1])) : std::nullopt);
}

// A length for a message: 0.1 resolution, or 4 digits when far beyond any range (1e+20).
std::string readable(double v) {
  if (!std::isfinite(v)) return "over 1.8e+308";  // hypot(1e308, 1e308)
  return std::fabs(v) < 1e9 ? fmt::format("{:.1f}", v) : fmt::format("{:.4g}", v);
}

std::string unreachable_message(const io::Scenario& s, const AimTarget& t, const AimResult& r, bool by_speed) {
  const auto len = [&](double m) { return io::from_si(m, io::Dim::length, s.units); };
  const std::string_view lu = io::unit_symbol(io::Dim::length, s.units);
  if (by_speed) {
    return fmt::format("unreachable: no speed up to {:.1f} {} at {:.1f}° lands on the target (best {:.1f} {})",
                       io::from_si(r.speed_tried, io::Dim::speed, s.units), io::unit_symbol(io::Dim::speed, s.units),
                       launch_polar(s.problem).angle * kDeg, len(r.max_range), lu);
  }
  if (r.max_range == 0.0) {
    // No range at all: the flights do not finish (a speed so large the state overflows), or
    // the shot has no speed to carry it, whatever the target's height.
    const Summary nominal = solve(s.problem, SolveOptions{}, {});
    if (nominal.status == Status::non_finite || nominal.status == Status::step_underflow) {
      return fmt::format("unreachable: no flight at this speed finishes (the scenario's own flight ends {} at t = {:g} s)",
                         to_string(nominal.status), nominal.final_state.t);
    }
  }
  const double d = t.z ? std::hypot(t.x, *t.z) : std::fabs(t.x);
  if (r.max_range == 0.0 && t.y <= s.problem.launch.position.y()) {  // the apex is the launch point, at least
    return fmt::format("unreachable: the target at {} {} is beyond the maximum range at this speed, 0 {}",
                       readable(len(d)), lu, lu);
  }
  if (r.max_range > 0.0) {
    return fmt::format("unreachable: the target at {} {} is beyond the maximum range at this speed, {:.1f} {} at "
                       "{:.1f}°",
                       readable(len(d)), lu, len(r.max_range), lu, r.max_range_angle * kDeg);
  }
  return fmt::format("unreachable: the target height {} {} is above every apex at this speed", readable(len(t.y)), lu);
}

// --zero DIST: the elevation whose trajectory crosses the line of sight DIST downrange (traj::aim_zero).
int zero(const AimCliOptions& o, const io::Scenario& s, const AimOptions& ao, io::JsonWriter& j, std::string& out) {
  const auto len = [&](double m) { return io::from_si(m, io::Dim::length, s.units); };
  const double d = io::parse_quantity(o.zero, io::Dim::length, s.units, "--zero");
  if (!(d > 0.0)) {
    throw io::InputError(
        fmt::format("--zero: must be > 0 {}, got {}", io::unit_symbol(io::Dim::length, s.units), o.zero));
  }
  const ZeroSolution z = aim_zero(s.problem, io::launch_family(s), d, ao);
  const bool too_steep = !z.found && z.miss <= ao.miss_tol;  // a zero, but tilted by the look angle past 90 deg
  const std::string why =
      too_steep ? fmt::format("unreachable: the zero's {:.4g}° above the line of sight and the look angle give {:.4g}°, "
                              "beyond 90°",
                              z.sight_angle * kDeg, z.angle * kDeg)
                : fmt::format("unreachable: no elevation at {:g} {} crosses the line of sight {} {} downrange",
                              io::from_si(launch_polar(s.problem).speed, io::Dim::speed, s.units),
                              io::unit_symbol(io::Dim::speed, s.units), readable(len(d)),
                              io::unit_symbol(io::Dim::length, s.units));
  j.field("solve", "zero").field("zero", len(d)).field("status", z.found ? "hit" : "unreachable");
  if (z.found) {
    j.field("angle_deg", z.angle * kDeg);
    j.field("sight_angle_deg", z.sight_angle * kDeg);
    j.field("sight_angle_moa", z.sight_angle * kDeg * 60.0);
    j.field("look_angle_deg", s.problem.sight.look_angle * kDeg);
    j.field("miss", len(z.miss));
    j.field("time", z.at_zero.t);
    j.field("speed", io::from_si(z.at_zero.speed, io::Dim::speed, s.units));
  } else {
    j.field("message", why);
  }
  j.end_object();
  out += '\n';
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
  if (scenarios.size() != 1) throw io::InputError("aim takes one scenario");
  const io::Scenario& s = scenarios[0];
  const auto len = [&](double m) { return io::from_si(m, io::Dim::length, s.units); };
  const auto spd = [&](double v) { return io::from_si(v, io::Dim::speed, s.units); };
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
  io::JsonWriter j(out);
  j.begin_object().field("name", s.name).field("units", io::to_string(s.units));
  if (o.max_range) {
    bool reached = true;
    if (!o.target.empty()) throw io::InputError("--max-range and --target: give one");
    if (!o.zero.empty()) throw io::InputError("--max-range and --zero: give one");
    try {
      const MaxRange m = max_range(s.problem, io::launch_family(s), ao);
      j.field("status", "max_range");
      j.field("angle_deg", m.angle * kDeg);
      j.field("range", len(m.range));
      j.field("speed", spd(launch_polar(s.problem).speed));
      impact_fields(j, s, m.flight);
    } catch (const std::domain_error&) {
      j.field("status", "unreachable").field("message", "no elevation reaches the target plane");
      reached = false;
    }
    j.end_object();
    out += '\n';
    write_output(o.output, out);
    if (!reached) std::fprintf(stderr, "traj: aim: no elevation reaches the target plane\n");
    return reached ? kOk : kNoSolution;
  }
  if (!o.zero.empty()) {
    if (!o.target.empty()) throw io::InputError("--zero and --target: give one");
    return zero(o, s, ao, j, out);
  }
  if (o.target.empty()) throw io::InputError("aim: give --target X[,Y[,Z]], --max-range or --zero DIST");
  const AimTarget t = parse_target(o.target, s);
  const bool by_speed = o.solve == "speed";
  const LaunchFamily family = io::launch_family(s);
  const AimResult r = by_speed ? aim_speed(s.problem, family, t, ao) : aim_angle(s.problem, family, t, ao);

  j.field("solve", o.solve);
  j.key("target").begin_object().field("x", len(t.x)).field("y", len(t.y));
  if (t.z) j.field("z", len(*t.z));
  j.end_object();
  j.field("status", r.reachable ? "hit" : "unreachable");
  if (!r.reachable) j.field("message", unreachable_message(s, t, r, by_speed));
  j.key("solutions").begin_array();
  for (const AimSolution& a : r.solutions) {
    j.begin_object();
    j.field("arc", a.arc);
    j.field("angle_deg", a.angle * kDeg);
    j.field("azimuth_deg", a.azimuth * kDeg);
    j.field("speed", spd(a.speed));
    j.field("miss", len(a.miss));
    impact_fields(j, s, a.flight);
    j.end_object();
  }
  j.end_array();
  if (!by_speed) {
    j.field("max_range", len(r.max_range));
    j.field("max_range_angle_deg", r.max_range_angle * kDeg);
  }
  j.end_object();
  out += '\n';
  write_output(o.output, out);
  if (!r.reachable) {
    std::fprintf(stderr, "traj: aim: %s\n", io::one_line(unreachable_message(s, t, r, by_speed)).c_str());
    return kNoSolution;
  }
  return kOk;
}

}  // namespace

Action setup_aim(Command& app) {
  auto* sub = app.add_subcommand("aim", "Firing solution: the elevation (or speed) that hits a target point");
  auto opt = std::make_shared<AimCliOptions>();
  opt->input.add_options(*sub);
  sub->add_option("--target", opt->target,
                  "X[,Y[,Z]] in the scenario's length unit: downrange, altitude (default target.height), lateral")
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
