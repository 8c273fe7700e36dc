// The derivation of the scenario's "recovery" devices and the rocket's
// ejection delay (docs/scenario-format.md "Recovery: parachutes, ejection and the landing").
#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "scenario_derive.hpp"
#include "scenario_table.hpp"

namespace traj::io::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The delays a motor file lists ("3-5-7"), in s; "P" (plugged) lists none.
std::vector<double> listed_delays(const std::string& delays) {
  std::vector<double> out;
  std::stringstream ss(delays);
  std::string part;
  while (std::getline(ss, part, '-')) {
    char* end = nullptr;
    const double d = std::strtod(part.c_str(), &end);
    if (end != part.c_str() && *end == '\0' && std::isfinite(d)) out.push_back(d);
  }
  return out;
}

void derive_delay(const Checker& c, const ScenarioValues& v, Scenario& s) {
  const RocketValues& r = v.rocket;
  if (!r.delay || !s.problem.rocket) return;
  c.non_negative("rocket.delay", *r.delay, Dim::time);
  s.problem.rocket->ejection_delay = *r.delay;
  // The ejection charge is the last stage's motor's.
  const StageValues& last = r.stages_present && !r.stages.empty() ? r.stages.back() : r.own;
  const std::shared_ptr<const MotorFile>& motor = last.motor;
  if (!motor || motor->delays.empty()) return;
  const std::vector<double> listed = listed_delays(motor->delays);
  const bool ok = std::any_of(listed.begin(), listed.end(), [&](double d) { return std::fabs(d - *r.delay) < 1e-9; });
  if (!ok) {
    s.warnings.push_back(fmt::format("{}: {} is not one of the delays motor {} lists (\"{}\")",
                                     join_path(v.prefix, "rocket.delay"), c.show(*r.delay, Dim::time), motor->name,
                                     motor->delays));
  }
}

}  // namespace

void derive_recovery(const Checker& c, const ScenarioValues& v, Scenario& s) {
  derive_delay(c, v, s);
  Problem& p = s.problem;
  for (std::size_t i = 0; i < v.recovery.size(); ++i) {
    const RecoveryValues& r = v.recovery[i];
    const auto at = [&](std::string_view key) { return fmt::format("recovery[{}].{}", i, key); };
    RecoveryDevice d;
    d.name = r.name.value_or(fmt::format("{}", i + 1));
    if (d.name.empty()) c.fail(at("name"), "must not be empty");
    for (std::size_t j = 0; j < i; ++j) {
      if (p.recovery[j].name == d.name) c.fail(at("name"), fmt::format("\"{}\" is also recovery[{}]'s name", d.name, j));
    }
    const double cd = c.required(at("cd"), r.cd);
    c.positive(at("cd"), cd, Dim::none);
    if (r.diameter.has_value() == r.area.has_value()) c.fail(at("area"), "give exactly one of diameter, area");
    double area = 0.0;
    if (r.area) {
      area = *r.area;
      c.positive(at("area"), area, Dim::area);
    } else {
      c.positive(at("diameter"), *r.diameter, Dim::length);
      area = kPi / 4.0 * *r.diameter * *r.diameter;
    }
    d.cd_area = cd * area;
    if (!std::isfinite(d.cd_area)) c.fail(at("cd"), "cd * area is not finite");
    if (!r.kind) c.fail(at("deploy"), "required: \"apogee\", \"ejection\", {\"altitude\": ...} or {\"time\": ...}");
    d.kind = *r.kind;
    d.delay = or_default(r.delay, key("recovery.N.deploy.delay"));
    c.non_negative(at("deploy.delay"), d.delay, Dim::time);
    switch (d.kind) {
      case DeployKind::apogee: break;
      case DeployKind::ejection:
        if (!p.rocket || !p.rocket->ejection_delay) {
          c.fail(at("deploy"), "\"ejection\" needs a rocket with rocket.delay (s after the last stage's burnout)");
        }
        break;
      case DeployKind::altitude:
        d.altitude = *r.altitude;
        if (!std::isfinite(d.altitude)) c.fail(at("deploy.altitude"), "must be finite");
        break;
      case DeployKind::time:
        d.time = *r.time;
        c.non_negative(at("deploy.time"), d.time, Dim::time);
        break;
    }
    d.inflation_time = or_default(r.inflation_time, key("recovery.N.inflation_time"));
    c.non_negative(at("inflation_time"), d.inflation_time, Dim::time);
    d.replaces_body_drag = or_default(r.replaces_body_drag, key("recovery.N.replaces_body_drag"));
    if (d.replaces_body_drag && !p.drag) c.fail(at("replaces_body_drag"), "true needs the body's drag (a drag object)");
    p.recovery.push_back(std::move(d));
  }
}

}  // namespace traj::io::detail
