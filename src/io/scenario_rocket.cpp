// The derivation of the scenario's "rocket" (its stages, or its own motor as
// its one stage) and "mass_rate" objects (docs/scenario-format.md "Rockets and variable mass",
// "Staging").
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "scenario_derive.hpp"
#include "scenario_table.hpp"

namespace traj::io::detail {

namespace {


bool body_has_mass(const ScenarioValues& v) { return v.body.mass.has_value() || v.body.weight.has_value(); }

// A stage to derive: its values and the JSON path its messages name
// ("rocket" for a rocket's own motor, "rocket.stages[1]" for a stage).
struct StageAt {
  std::string path;
  const StageValues* values;
  std::string key(std::string_view k) const { return fmt::format("{}.{}", path, k); }
};

// The keys a motor file makes meaningless.
void check_motor_keys(const Checker& c, const StageAt& at) {
  const StageValues& s = *at.values;
  if (s.motor_path.empty()) return;
  const std::pair<const char*, const OptD*> unused[] = {
      {"propellant_mass", &s.propellant_mass}, {"burn_rate", &s.burn_rate}, {"exhaust_velocity", &s.exhaust_velocity},
      {"isp", &s.isp},                         {"burn_time", &s.burn_time}};
  for (const auto& [key, value] : unused) {
    if (*value) c.fail(at.key(key), "not used with motor (the motor file gives the thrust and the masses)");
  }
}

// A constant burn's rate and exhaust speed (checked before the masses).
ConstantBurn burn_of(const Checker& c, const StageAt& at) {
  const StageValues& r = *at.values;
  ConstantBurn cb;
  const bool none = !r.burn_rate && !r.exhaust_velocity && !r.isp && !r.propellant_mass && !r.burn_time;
  if (none && at.path != "rocket") {
    c.fail(at.path, "give motor (a thrust curve file) or a constant burn (burn_rate, exhaust_velocity or isp, and "
                    "propellant_mass or burn_time)");
  }
  if (!r.burn_rate) c.fail(at.key("burn_rate"), "required (or give motor: a thrust curve file)");
  cb.burn_rate = *r.burn_rate;
  c.positive(at.key("burn_rate"), cb.burn_rate, Dim::mass_rate);
  if (r.exhaust_velocity.has_value() == r.isp.has_value()) {
    c.fail(at.key("exhaust_velocity"), "give exactly one of exhaust_velocity, isp");
  }
  if (r.isp) {
    c.positive(at.key("isp"), *r.isp, Dim::time);
    cb.exhaust_velocity = *r.isp * kStandardGravity;
  } else {
    cb.exhaust_velocity = *r.exhaust_velocity;
    c.positive(at.key("exhaust_velocity"), cb.exhaust_velocity, Dim::speed);
  }
  if (!std::isfinite(cb.thrust())) c.fail(at.key("burn_rate"), "burn_rate * exhaust_velocity (the thrust) is not finite");
  return cb;
}

// One stage's motor: a thrust curve file, or the book's constant burn `cb`
// (its rate and exhaust speed from burn_of). Returns the mass the stage's
// motor or propellant adds at launch (kg).
double derive_motor(const Checker& c, const StageAt& at, ConstantBurn cb, StageDef& out) {
  const StageValues& r = *at.values;
  if (!r.motor_path.empty()) {
    if (!r.motor) c.fail_file(at.key("motor"), r.motor_error, r.motor_unreadable);
    const MotorFile& m = *r.motor;
    out.motor = m.curve;
    out.propellant_mass = m.propellant_mass;
    out.motor_name = m.name;
    return m.total_mass;
  }
  const OptD& prop_given = r.propellant_mass;
  const OptD& tb_given = r.burn_time;
  if (prop_given) c.positive(at.key("propellant_mass"), *prop_given, Dim::mass);
  if (tb_given) c.positive(at.key("burn_time"), *tb_given, Dim::time);
  double burned = 0.0;
  if (tb_given) {
    cb.burn_time = *tb_given;
    burned = cb.burn_rate * cb.burn_time;
    if (prop_given && burned > *prop_given * (1.0 + 1e-12)) {
      c.fail(at.key("burn_time"),
             fmt::format("burns {} at burn_rate {}, more than propellant_mass {}", c.show(burned, Dim::mass),
                         c.show(cb.burn_rate, Dim::mass_rate), c.show(*prop_given, Dim::mass)));
    }
  } else if (prop_given) {
    burned = *prop_given;
    cb.burn_time = burned / cb.burn_rate;
  } else if (at.path == "rocket") {  // with rocket.initial_mass (check_mass_source asks for propellant with body.mass)
    c.fail("rocket.burn_time", "required with initial_mass (or give propellant_mass)");
  } else {
    c.fail(at.key("propellant_mass"), "required (or give burn_time: the stage then carries what it burns)");
  }
  out.motor = cb;
  out.propellant_mass = burned;
  return prop_given ? *prop_given : burned;
}

// Where the launch mass comes from, checked before the motors: body.mass (the
// dry airframe of a one-motor rocket; with stages the part above them) or
// rocket.initial_mass (the whole rocket at launch).
void check_mass_source(const Checker& c, const ScenarioValues& v) {
  const RocketValues& r = v.rocket;
  const OptD& m0_given = r.initial_mass;
  if (r.stages_present) {
    if (m0_given) {
      if (body_has_mass(v)) {
        c.fail("rocket.initial_mass",
               "give rocket.initial_mass (the whole rocket at launch) or body.mass (the part above the stages), not both");
      }
      c.positive("rocket.initial_mass", *m0_given, Dim::mass);
    } else if (!body_has_mass(v)) {
      c.fail("body.mass", "required with rocket.stages: the mass above the stages (payload and upper airframe; each "
                          "stage adds its dry_mass and propellant or motor), or give rocket.initial_mass");
    }
    return;
  }
  if (!r.own.motor_path.empty()) {
    if (m0_given) c.fail("rocket.initial_mass", "not used with motor (the motor file gives the thrust and the masses)");
    if (!body_has_mass(v)) {
      c.fail("body.mass", "required with rocket.motor: the dry airframe mass (the motor's loaded mass is added)");
    }
    return;
  }
  if (m0_given) {
    if (body_has_mass(v)) {
      c.fail("rocket.initial_mass", "give rocket.initial_mass, or body.mass (dry) with rocket.propellant_mass, not both");
    }
    c.positive("rocket.initial_mass", *m0_given, Dim::mass);
  } else if (!body_has_mass(v)) {
    c.fail("rocket.initial_mass", "required (or give body.mass, the dry mass, and rocket.propellant_mass)");
  } else if (!r.own.propellant_mass) {
    c.fail("rocket.propellant_mass", "required with body.mass (the dry mass), or give rocket.initial_mass and burn_time");
  }
}

// The stages to derive: rocket.stages, or the rocket's own keys as its one stage.
std::vector<StageAt> stage_list(const Checker& c, const RocketValues& r) {
  std::vector<StageAt> out;
  if (!r.stages_present) {
    out.push_back({"rocket", &r.own});
    return out;
  }
  const std::pair<const char*, bool> own[] = {{"motor", !r.own.motor_path.empty()},
                                              {"propellant_mass", r.own.propellant_mass.has_value()},
                                              {"burn_rate", r.own.burn_rate.has_value()},
                                              {"exhaust_velocity", r.own.exhaust_velocity.has_value()},
                                              {"isp", r.own.isp.has_value()},
                                              {"burn_time", r.own.burn_time.has_value()}};
  for (const auto& [key, given] : own) {
    if (given) {
      c.fail(fmt::format("rocket.{}", key),
             fmt::format("not used with rocket.stages (each stage gives its own motor or burn: rocket.stages[i].{})", key));
    }
  }
  if (r.stages.empty()) c.fail("rocket.stages", "must list at least one stage (from the bottom up)");
  for (std::size_t i = 0; i < r.stages.size(); ++i) out.push_back({fmt::format("rocket.stages[{}]", i), &r.stages[i]});
  return out;
}

// The stages, bottom up, and the launch mass: with body.mass, body.mass + each
// stage's dry mass and motor or propellant; with rocket.initial_mass, that.
void derive_stages(const Checker& c, const ScenarioValues& v, Problem& p, RocketDef& def) {
  const RocketValues& r = v.rocket;
  const std::vector<StageAt> list = stage_list(c, r);
  std::vector<ConstantBurn> burns(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    check_motor_keys(c, list[i]);
    if (list[i].values->motor_path.empty()) burns[i] = burn_of(c, list[i]);
  }
  check_mass_source(c, v);
  double carried = 0.0;  // kg, what the stages add at launch
  for (std::size_t i = 0; i < list.size(); ++i) {
    const StageAt& at = list[i];
    const StageValues& sv = *at.values;
    StageDef st;
    const double loaded = derive_motor(c, at, burns[i], st);
    const double dry = or_default(sv.dry_mass, key("rocket.stages.N.dry_mass"));
    c.non_negative(at.key("dry_mass"), dry, Dim::mass);
    st.ignition_delay = or_default(sv.ignition_delay, key("rocket.stages.N.ignition_delay"));
    c.non_negative(at.key("ignition_delay"), st.ignition_delay, Dim::time);
    if (i == 0 && st.ignition_delay > 0.0) {
      c.fail(at.key("ignition_delay"), "not for the first stage: it ignites at launch (the delay counts from the "
                                       "previous stage's burnout)");
    }
    // The stage leaves behind all it brought but the propellant it burned.
    st.dropped_mass = dry + (loaded - st.propellant_mass);
    carried += dry + loaded;
    def.stages.push_back(std::move(st));
  }
  if (!r.initial_mass) {
    p.body.mass += carried;
    return;
  }
  const double m0 = *r.initial_mass;
  if (!(carried < m0)) {
    if (r.stages_present) {
      c.fail("rocket.initial_mass", fmt::format("{} is not more than the stages' masses {} (dry_mass + propellant or "
                                                "loaded motor, summed): nothing is left above the stages",
                                                c.show(m0, Dim::mass), c.show(carried, Dim::mass)));
    }
    if (r.own.propellant_mass) {
      c.fail("rocket.propellant_mass", fmt::format("must be less than initial_mass {}, got {}", c.show(m0, Dim::mass),
                                                   c.show(*r.own.propellant_mass, Dim::mass)));
    }
    c.fail("rocket.burn_time", fmt::format("burns {}, not less than the initial mass {}", c.show(carried, Dim::mass),
                                           c.show(m0, Dim::mass)));
  }
  p.body.mass = m0;
}

// rocket.thrust_scale s: the thrust times s at every instant of the same burn,
// the propellant unchanged, so the total impulse (and the effective exhaust
// speed I / m_prop) is s times the motor's: a motor that delivers more or
// less than its nominal impulse on the same load and burn time.
void scale_thrust(const Checker& c, const OptD& scale, RocketDef& def) {
  if (!scale) return;
  const double s = *scale;
  c.positive("rocket.thrust_scale", s, Dim::none);
  for (StageDef& st : def.stages) {  // every stage's motor: one motor lot's spread
    if (auto* cb = std::get_if<ConstantBurn>(&st.motor)) {
      cb->exhaust_velocity *= s;
      if (!std::isfinite(cb->thrust())) c.fail("rocket.thrust_scale", "makes the thrust not finite");
      continue;
    }
    ThrustCurve& curve = std::get<ThrustCurve>(st.motor);
    std::vector<double> thrust = curve.thrust;
    for (double& f : thrust) f *= s;
    curve = make_thrust_curve(curve.time, std::move(thrust), curve.propellant_mass);
    if (!std::isfinite(curve.total_impulse())) c.fail("rocket.thrust_scale", "makes the total impulse not finite");
  }
}

}  // namespace

void derive_rocket(const Checker& c, const ScenarioValues& v, Problem& p) {
  if (!v.rocket.present) return;
  if (v.mass_rate.present) c.fail("mass_rate", "not used with rocket (a rocket's mass change is its burn)");
  RocketDef def;
  derive_stages(c, v, p, def);
  scale_thrust(c, v.rocket.thrust_scale, def);
  def.rail_length = or_default(v.rocket.rail_length, key("rocket.rail_length"));
  c.non_negative("rocket.rail_length", def.rail_length, Dim::length);
  if (def.rail_length == 0.0 && std::fabs(p.launch.direction.y()) < 1.0) {
    c.fail("rocket.rail_length",
           fmt::format("0 (no launch guide) needs a vertical launch, got angle {:.6g} deg: off the vertical, gravity "
                       "tips an unguided rocket over before it has speed; give a rail length > 0 (default {})",
                       std::asin(std::clamp(p.launch.direction.y(), -1.0, 1.0)) * 180.0 / 3.14159265358979323846,
                       c.show(default_si(key("rocket.rail_length"), c.units), Dim::length)));
  }
  def.wait_for_liftoff = or_default(v.rocket.wait_for_liftoff, key("rocket.wait_for_liftoff"));
  if (p.launch.position.y() <= p.target.height && !(p.launch.direction.y() > 0.0)) {
    c.fail("launch.angle", "a rocket launched from the impact plane must point upwards (angle > 0)");
  }
  def.track_spent_stages = or_default(v.rocket.track_spent_stages, key("rocket.track_spent_stages"));
  if (def.track_spent_stages) {
    for (std::size_t i = 0; i + 1 < def.stages.size(); ++i) {
      if (!(def.stages[i].dropped_mass > 0.0)) {
        c.fail(fmt::format("rocket.stages[{}].dry_mass", i),
               "must be > 0 with rocket.track_spent_stages: the spent stage flies on with it (it drops nothing else)");
      }
    }
    if (p.drag && std::holds_alternative<StandardDrag>(p.drag->model) && def.stages.size() > 1) {
      c.fail("rocket.track_spent_stages", "needs drag by cd, cd_table or linear: a standard drag function's bc is "
                                          "the rocket's, not a spent stage's");
    }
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
