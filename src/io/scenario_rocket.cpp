// The derivation of the scenario's "rocket" and "mass_rate" objects (README
// "Rockets and variable mass").
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "scenario_derive.hpp"

namespace traj::io::detail {

namespace {

constexpr double kDefaultRailLength = 1.0;  // m, a launch rod (OpenRocket's default)

bool body_has_mass(const ScenarioValues& v) { return v.body.mass.has_value() || v.body.weight.has_value(); }

RocketDef motor_rocket(const Checker& c, const ScenarioValues& v, Problem& p) {
  const RocketValues& r = v.rocket;
  const std::pair<const char*, const OptD*> unused[] = {
      {"initial_mass", &r.initial_mass},         {"propellant_mass", &r.propellant_mass}, {"burn_rate", &r.burn_rate},
      {"exhaust_velocity", &r.exhaust_velocity}, {"isp", &r.isp},                          {"burn_time", &r.burn_time}};
  for (const auto& [key, value] : unused) {
    if (*value) {
      c.fail(fmt::format("rocket.{}", key), "not used with motor (the motor file gives the thrust and the masses)");
    }
  }
  if (!body_has_mass(v)) {
    c.fail("body.mass", "required with rocket.motor: the dry airframe mass (the motor's loaded mass is added)");
  }
  if (!r.motor) c.fail("rocket.motor", r.motor_error);
  const MotorFile& m = *r.motor;
  RocketDef def;
  def.motor = m.curve;
  def.propellant_mass = m.propellant_mass;
  def.motor_name = m.name;
  p.body.mass += m.total_mass;
  return def;
}

RocketDef constant_burn(const Checker& c, const ScenarioValues& v, Problem& p) {
  const RocketValues& r = v.rocket;
  ConstantBurn cb;
  if (!r.burn_rate) c.fail("rocket.burn_rate", "required (or give motor: a thrust curve file)");
  cb.burn_rate = *r.burn_rate;
  c.positive("rocket.burn_rate", cb.burn_rate, Dim::mass_rate);
  if (r.exhaust_velocity.has_value() == r.isp.has_value()) {
    c.fail("rocket.exhaust_velocity", "give exactly one of exhaust_velocity, isp");
  }
  if (r.isp) {
    c.positive("rocket.isp", *r.isp, Dim::time);
    cb.exhaust_velocity = *r.isp * kStandardGravity;
  } else {
    cb.exhaust_velocity = *r.exhaust_velocity;
    c.positive("rocket.exhaust_velocity", cb.exhaust_velocity, Dim::speed);
  }
  if (!std::isfinite(cb.thrust())) c.fail("rocket.burn_rate", "burn_rate * exhaust_velocity (the thrust) is not finite");
  const OptD& m0_given = r.initial_mass;
  const OptD& prop_given = r.propellant_mass;
  const OptD& tb_given = r.burn_time;
  if (m0_given) {
    if (body_has_mass(v)) {
      c.fail("rocket.initial_mass", "give rocket.initial_mass, or body.mass (dry) with rocket.propellant_mass, not both");
    }
    c.positive("rocket.initial_mass", *m0_given, Dim::mass);
  } else if (!body_has_mass(v)) {
    c.fail("rocket.initial_mass", "required (or give body.mass, the dry mass, and rocket.propellant_mass)");
  } else if (!prop_given) {
    c.fail("rocket.propellant_mass", "required with body.mass (the dry mass), or give rocket.initial_mass and burn_time");
  }
  if (prop_given) c.positive("rocket.propellant_mass", *prop_given, Dim::mass);
  if (tb_given) c.positive("rocket.burn_time", *tb_given, Dim::time);
  const double m0 = m0_given ? *m0_given : p.body.mass + *prop_given;
  if (m0_given && prop_given && !(*prop_given < m0)) {
    c.fail("rocket.propellant_mass", fmt::format("must be less than initial_mass {}, got {}", c.show(m0, Dim::mass),
                                                 c.show(*prop_given, Dim::mass)));
  }
  double burned = 0.0;
  if (tb_given) {
    cb.burn_time = *tb_given;
    burned = cb.burn_rate * cb.burn_time;
    if (prop_given && burned > *prop_given * (1.0 + 1e-12)) {
      c.fail("rocket.burn_time",
             fmt::format("burns {} at burn_rate {}, more than propellant_mass {}", c.show(burned, Dim::mass),
                         c.show(cb.burn_rate, Dim::mass_rate), c.show(*prop_given, Dim::mass)));
    }
    if (!(burned < m0)) {
      c.fail("rocket.burn_time", fmt::format("burns {}, not less than the initial mass {}", c.show(burned, Dim::mass),
                                             c.show(m0, Dim::mass)));
    }
  } else if (prop_given) {
    burned = *prop_given;
    cb.burn_time = burned / cb.burn_rate;
  } else {
    c.fail("rocket.burn_time", "required with initial_mass (or give propellant_mass)");
  }
  RocketDef def;
  def.motor = cb;
  def.propellant_mass = burned;
  p.body.mass = m0;
  return def;
}

// rocket.thrust_scale s: the thrust times s at every instant of the same burn,
// the propellant unchanged, so the total impulse (and the effective exhaust
// speed I / m_prop) is s times the motor's: a motor that delivers more or
// less than its nominal impulse on the same load and burn time.
void scale_thrust(const Checker& c, const OptD& scale, RocketDef& def) {
  if (!scale) return;
  const double s = *scale;
  c.positive("rocket.thrust_scale", s, Dim::none);
  if (auto* cb = std::get_if<ConstantBurn>(&def.motor)) {
    cb->exhaust_velocity *= s;
    if (!std::isfinite(cb->thrust())) c.fail("rocket.thrust_scale", "makes the thrust not finite");
    return;
  }
  ThrustCurve& curve = std::get<ThrustCurve>(def.motor);
  std::vector<double> thrust = curve.thrust;
  for (double& f : thrust) f *= s;
  curve = make_thrust_curve(curve.time, std::move(thrust), curve.propellant_mass);
  if (!std::isfinite(curve.total_impulse())) c.fail("rocket.thrust_scale", "makes the total impulse not finite");
}

}  // namespace

void derive_rocket(const Checker& c, const ScenarioValues& v, Problem& p) {
  if (!v.rocket.present) return;
  if (v.mass_rate.present) c.fail("mass_rate", "not used with rocket (a rocket's mass change is its burn)");
  RocketDef def = !v.rocket.motor_path.empty() ? motor_rocket(c, v, p) : constant_burn(c, v, p);
  scale_thrust(c, v.rocket.thrust_scale, def);
  def.rail_length = v.rocket.rail_length.value_or(kDefaultRailLength);
  c.non_negative("rocket.rail_length", def.rail_length, Dim::length);
  if (def.rail_length == 0.0 && std::fabs(p.launch.direction.y()) < 1.0) {
    c.fail("rocket.rail_length",
           fmt::format("0 (no launch guide) needs a vertical launch, got angle {:.6g} deg: off the vertical, gravity "
                       "tips an unguided rocket over before it has speed; give a rail length > 0 (default {})",
                       std::asin(std::clamp(p.launch.direction.y(), -1.0, 1.0)) * 180.0 / 3.14159265358979323846,
                       c.show(kDefaultRailLength, Dim::length)));
  }
  def.wait_for_liftoff = v.rocket.wait_for_liftoff.value_or(true);
  if (p.launch.position.y() <= p.target.height && !(p.launch.direction.y() > 0.0)) {
    c.fail("launch.angle", "a rocket launched from the impact plane must point upwards (angle > 0)");
  }
  p.rocket = std::move(def);
}

void derive_mass_rate(const Checker& c, const ScenarioValues& v, Problem& p) {
  const MassRateValues& r = v.mass_rate;
  if (!r.present) return;
  if (!body_has_mass(v)) c.fail("body.mass", "required with mass_rate (the mass at launch)");
  MassRateDef def;
  def.rate = c.required("mass_rate.rate", r.rate);
  if (def.rate == 0.0) c.fail("mass_rate.rate", "must not be 0 (> 0 gathers mass, < 0 sheds it)");
  const double m0 = p.body.mass;
  def.duration = kNever;
  if (r.duration) {
    def.duration = *r.duration;
    c.positive("mass_rate.duration", def.duration, Dim::time);
  }
  if (def.rate < 0.0) {
    if (r.max_mass) c.fail("mass_rate.max_mass", "only with rate > 0 (use min_mass when shedding)");
    if (r.min_mass) {
      const double lo = *r.min_mass;
      if (!(lo > 0.0 && lo < m0)) {
        c.fail("mass_rate.min_mass",
               fmt::format("must be > 0 and < body.mass {}, got {}", c.show(m0, Dim::mass), c.show(lo, Dim::mass)));
      }
      def.duration = std::min(def.duration, (lo - m0) / def.rate);
    } else if (!r.duration) {
      c.fail("mass_rate.min_mass", "required when rate < 0 (the mass must stay > 0), or give duration");
    }
    if (!(m0 + def.rate * def.duration > 0.0)) {
      c.fail("mass_rate.duration", fmt::format("sheds {}, all of body.mass {}", c.show(-def.rate * def.duration, Dim::mass),
                                               c.show(m0, Dim::mass)));
    }
  } else {
    if (r.min_mass) c.fail("mass_rate.min_mass", "only with rate < 0 (use max_mass when gathering)");
    if (r.max_mass) {
      const double hi = *r.max_mass;
      if (!(hi > m0)) {
        c.fail("mass_rate.max_mass", fmt::format("must be > body.mass {}, got {}", c.show(m0, Dim::mass), c.show(hi, Dim::mass)));
      }
      def.duration = std::min(def.duration, (hi - m0) / def.rate);
    }
  }
  p.mass_rate = def;
}

}  // namespace traj::io::detail
