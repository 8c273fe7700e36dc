// The parser: a scenario's JSON object to its typed values (scenario_values.hpp).
// Keys, types and units are checked here; everything that relates one value
// to another, and every default, is derive()'s (scenario_derive.cpp).
#include <filesystem>

#include <fmt/format.h>

#include "scenario_values.hpp"
#include "traj/io/error.hpp"
#include "traj/io/scenario_keys.hpp"
#include "traj/io/tables.hpp"

namespace traj::io::detail {

namespace {

std::string resolve(const SourceInfo& src, const std::string& rel) {
  const std::filesystem::path p(rel);
  if (p.is_absolute() || src.base_dir.empty()) return rel;
  return (std::filesystem::path(src.base_dir) / p).string();
}

// The object's keys, as the table of the format lists them (traj/io/scenario_keys.hpp).
std::span<const std::string_view> keys(ScenarioObjectId id) { return scenario_object(id).names; }

std::optional<Vec3> opt_vec3(const Reader& r, std::string_view key, Dim d) {
  if (!r.has(key)) return std::nullopt;
  return r.vec3(key, d);
}

std::optional<bool> opt_bool(const Reader& r, std::string_view key) {
  if (!r.has(key)) return std::nullopt;
  return r.boolean_or(key, false);
}

UnitSystem read_units(const Reader& r) {
  if (!r.has("units")) return UnitSystem::si;
  const std::string u = r.string("units");
  if (u == "si" || u == "SI") return UnitSystem::si;
  if (u == "english" || u == "English") return UnitSystem::english;
  r.fail("units", fmt::format("expected \"si\" or \"english\", got \"{}\"", u));
}

void read_body(const Reader& root, BodyValues& b) {
  if (!root.has("body")) return;
  const Reader r = root.object("body");
  r.allow(keys(ScenarioObjectId::body));
  b.present = true;
  b.mass = r.opt_quantity("mass", Dim::mass);
  b.weight = r.opt_quantity("weight", Dim::force);
  b.diameter = r.opt_quantity("diameter", Dim::length);
  b.radius = r.opt_quantity("radius", Dim::length);
  b.area = r.opt_quantity("area", Dim::area);
  b.length = r.opt_quantity("length", Dim::length);
  if (r.has("twist")) {
    // Shooters write a twist as "1:10 in" (one turn in 10 inches); "10 in" says the same.
    const json& t = r.at("twist");
    if (t.is_string() && t.get_ref<const std::string&>().starts_with("1:")) {
      const std::string text = t.get<std::string>();
      if (!split_quantity(text.substr(2))) {
        r.fail("twist", fmt::format("expected a length per turn (\"1:10 in\" or \"10 in\"), got \"{}\"", text));
      }
      b.twist = quantity_value(json(text.substr(2)), Dim::length, r.units(), r.path("twist"));
    } else {
      b.twist = r.quantity("twist", Dim::length);
    }
  }
  b.twist_direction = r.opt_string("twist_direction");
}

void read_launch(const Reader& root, LaunchValues& l) {
  if (!root.has("launch")) return;
  const Reader r = root.object("launch");
  r.allow(keys(ScenarioObjectId::launch));
  l.present = true;
  l.speed = r.opt_quantity("speed", Dim::speed);
  l.angle = r.opt_quantity("angle", Dim::angle);
  l.azimuth = r.opt_quantity("azimuth", Dim::angle);
  l.height = r.opt_quantity("height", Dim::length);
  l.x = r.opt_quantity("x", Dim::length);
  l.z = r.opt_quantity("z", Dim::length);
  l.velocity = opt_vec3(r, "velocity", Dim::speed);
  l.zero = r.opt_quantity("zero", Dim::length);
  l.sight_height = r.opt_quantity("sight_height", Dim::length);
  l.look_angle = r.opt_quantity("look_angle", Dim::angle);
}

void read_drag(const Reader& root, DragValues& d, const SourceInfo& src) {
  if (!root.has("drag")) return;
  const Reader r = root.object("drag");
  r.allow(keys(ScenarioObjectId::drag));
  d.present = true;
  d.linear = r.opt_quantity("linear", Dim::mass_rate);
  d.model = r.opt_string("model");
  d.bc = r.opt_quantity("bc", Dim::areal_density);
  d.form_factor = r.opt_quantity("form_factor", Dim::none);
  d.cd_scale = r.opt_quantity("cd_scale", Dim::none);
  if (r.has("cd")) {
    const json& v = r.at("cd");
    if (!v.is_string()) {
      d.cd = r.quantity("cd", Dim::none);
    } else if (v.get_ref<const std::string&>() == "smooth_sphere") {
      d.smooth_sphere = true;
    } else {
      r.fail("cd", fmt::format("expected a number or \"smooth_sphere\", got \"{}\"", v.get<std::string>()));
    }
  }
  if (r.has("cd_table")) {
    d.cd_table_path = r.string("cd_table");
    try {
      d.cd_table = std::make_shared<const TableCd>(load_cd_table(resolve(src, d.cd_table_path)));
    } catch (const IoError& e) {
      d.cd_table_error = e.what();
    } catch (const InputError& e) {  // a damaged table: the file and line
      d.cd_table_error = e.what();
    }
  }
}

void read_atmosphere(const Reader& root, AtmosphereValues& a) {
  if (!root.has("atmosphere")) return;
  const Reader r = root.object("atmosphere");
  r.allow(keys(ScenarioObjectId::atmosphere));
  a.present = true;
  a.model = r.opt_string("model");
  a.density = r.opt_quantity("density", Dim::density);
  a.viscosity = r.opt_quantity("viscosity", Dim::dynamic_viscosity);
  a.kinematic_viscosity = r.opt_quantity("kinematic_viscosity", Dim::kinematic_viscosity);
  a.site_altitude = r.opt_quantity("site_altitude", Dim::length);
  a.temperature_offset = r.opt_quantity("temperature_offset", Dim::temperature_delta);
  a.temperature = r.opt_quantity("temperature", Dim::temperature);
  a.pressure = r.opt_quantity("pressure", Dim::pressure);
  a.humidity = r.opt_quantity("humidity", Dim::fraction);
}

void read_wind(const Reader& root, WindValues& w) {
  if (!root.has("wind")) return;
  w.present = true;
  if (root.at("wind").is_array()) {
    w.array_form = true;
    w.velocity = root.vec3("wind", Dim::speed);
    return;
  }
  const Reader r = root.object("wind");
  r.allow(keys(ScenarioObjectId::wind));
  w.velocity = opt_vec3(r, "velocity", Dim::speed);
  w.speed = r.opt_quantity("speed", Dim::speed);
  w.from = r.opt_quantity("from", Dim::angle);
  const auto each = [&](std::string_view key, auto&& read) {
    if (!r.has(key)) return;
    const json& list = r.at(key);
    if (!list.is_array()) r.fail(key, fmt::format("expected an array, got {}", describe(list)));
    for (std::size_t i = 0; i < list.size(); ++i) read(Reader(list[i], fmt::format("{}[{}]", r.path(key), i), r.units()));
  };
  each("layers", [&](const Reader& l) {
    l.allow(keys(ScenarioObjectId::wind_layer));
    w.layers.push_back({l.opt_quantity("altitude", Dim::length), opt_vec3(l, "velocity", Dim::speed),
                        l.opt_quantity("speed", Dim::speed), l.opt_quantity("from", Dim::angle)});
  });
  each("segments", [&](const Reader& l) {
    l.allow(keys(ScenarioObjectId::wind_segment));
    w.segments.push_back({l.opt_quantity("until", Dim::length), opt_vec3(l, "velocity", Dim::speed),
                          l.opt_quantity("speed", Dim::speed), l.opt_quantity("from", Dim::angle)});
  });
}

void read_earth(const Reader& root, EarthValues& e) {
  if (!root.has("earth")) return;
  const Reader r = root.object("earth");
  r.allow(keys(ScenarioObjectId::earth));
  e.present = true;
  e.latitude = r.opt_quantity("latitude", Dim::angle);
  e.azimuth = r.opt_quantity("azimuth", Dim::angle);
  e.rotation = r.opt_quantity("rotation", Dim::angular_rate);
}

void read_spin(const Reader& root, SpinValues& s) {
  if (!root.has("spin")) return;
  const Reader r = root.object("spin");
  r.allow(keys(ScenarioObjectId::spin));
  s.present = true;
  s.rate = r.opt_quantity("rate", Dim::angular_rate);
  s.axis = opt_vec3(r, "axis", Dim::none);
  s.model = r.opt_string("model");
  s.cl = r.opt_quantity("cl", Dim::none);
  s.decay_time = r.opt_quantity("decay_time", Dim::time);
  s.use_model_cd = opt_bool(r, "use_model_cd");
}

void read_solver(const Reader& root, SolverValues& s) {
  if (!root.has("solver")) return;
  const Reader r = root.object("solver");
  r.allow(keys(ScenarioObjectId::solver));
  s.present = true;
  s.method = r.opt_string("method");
  s.rtol = r.opt_quantity("rtol", Dim::none);
  s.atol = r.opt_quantity("atol", Dim::none);
  s.dt = r.opt_quantity("dt", Dim::time);
  s.max_time = r.opt_quantity("max_time", Dim::time);
  if (r.has("max_steps")) s.max_steps = r.integer_or("max_steps", 0);
  s.min_step = r.opt_quantity("min_step", Dim::time);
  s.initial_step = r.opt_quantity("initial_step", Dim::time);
  s.numeric = opt_bool(r, "numeric");
}

// A motor's keys, in the rocket object or in one of its stages.
void read_stage(const Reader& r, StageValues& k, const SourceInfo& src) {
  if (r.has("motor")) {
    k.motor_path = r.string("motor");
    try {
      k.motor = std::make_shared<const MotorFile>(load_motor(resolve(src, k.motor_path)));
    } catch (const IoError& e) {
      k.motor_error = e.what();
    } catch (const InputError& e) {
      k.motor_error = e.what();
    }
  }
  k.propellant_mass = r.opt_quantity("propellant_mass", Dim::mass);
  k.burn_rate = r.opt_quantity("burn_rate", Dim::mass_rate);
  k.exhaust_velocity = r.opt_quantity("exhaust_velocity", Dim::speed);
  k.isp = r.opt_quantity("isp", Dim::time);
  k.burn_time = r.opt_quantity("burn_time", Dim::time);
}

void read_rocket(const Reader& root, RocketValues& k, const SourceInfo& src) {
  if (!root.has("rocket")) return;
  const Reader r = root.object("rocket");
  r.allow(keys(ScenarioObjectId::rocket));
  k.present = true;
  read_stage(r, k.own, src);
  if (r.has("stages")) {
    const json& list = r.at("stages");
    if (!list.is_array()) r.fail("stages", fmt::format("expected an array of stages (from the bottom up), got {}", describe(list)));
    k.stages_present = true;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const Reader sr(list[i], fmt::format("{}[{}]", r.path("stages"), i), r.units());
      sr.allow(keys(ScenarioObjectId::rocket_stage));
      StageValues st;
      read_stage(sr, st, src);
      st.dry_mass = sr.opt_quantity("dry_mass", Dim::mass);
      st.ignition_delay = sr.opt_quantity("ignition_delay", Dim::time);
      k.stages.push_back(std::move(st));
    }
  }
  k.initial_mass = r.opt_quantity("initial_mass", Dim::mass);
  k.rail_length = r.opt_quantity("rail_length", Dim::length);
  k.wait_for_liftoff = opt_bool(r, "wait_for_liftoff");
  k.delay = r.opt_quantity("delay", Dim::time);
  k.thrust_scale = r.opt_quantity("thrust_scale", Dim::none);
  k.track_spent_stages = opt_bool(r, "track_spent_stages");
}

// "deploy": "apogee" | "ejection" | {"event": "apogee" | "ejection"} | {"altitude": h} | {"time": t},
// an object with an optional "delay".
void read_deploy(const Reader& d, RecoveryValues& v) {
  const auto kind_of = [&](const std::string& k, const std::string& key) {
    if (k == "apogee") return DeployKind::apogee;
    if (k == "ejection") return DeployKind::ejection;
    d.fail(key, fmt::format("unknown deploy event \"{}\" (expected \"apogee\", \"ejection\", or an object with "
                            "altitude or time)", k));
  };
  if (d.at("deploy").is_string()) {
    v.kind = kind_of(d.string("deploy"), "deploy");
    return;
  }
  const Reader r = d.object("deploy");
  v.deploy_object = true;
  r.allow(keys(ScenarioObjectId::deploy));
  const int n = int(r.has("event")) + int(r.has("altitude")) + int(r.has("time"));
  if (n != 1) r.fail("", "give exactly one of event, altitude, time");
  if (r.has("event")) v.kind = kind_of(r.string("event"), "event");
  if (r.has("altitude")) {
    v.kind = DeployKind::altitude;
    v.altitude = r.quantity("altitude", Dim::length);
  }
  if (r.has("time")) {
    v.kind = DeployKind::time;
    v.time = r.quantity("time", Dim::time);
  }
  v.delay = r.opt_quantity("delay", Dim::time);
}

void read_recovery(const Reader& root, std::vector<RecoveryValues>& out) {
  if (!root.has("recovery")) return;
  const json& list = root.at("recovery");
  if (!list.is_array()) root.fail("recovery", fmt::format("expected an array of devices, got {}", describe(list)));
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Reader r(list[i], fmt::format("{}[{}]", root.path("recovery"), i), root.units());
    r.allow(keys(ScenarioObjectId::recovery));
    RecoveryValues v;
    v.name = r.opt_string("name");
    v.cd = r.opt_quantity("cd", Dim::none);
    v.diameter = r.opt_quantity("diameter", Dim::length);
    v.area = r.opt_quantity("area", Dim::area);
    if (r.has("deploy")) read_deploy(r, v);
    v.inflation_time = r.opt_quantity("inflation_time", Dim::time);
    v.replaces_body_drag = opt_bool(r, "replaces_body_drag");
    out.push_back(std::move(v));
  }
}

void read_mass_rate(const Reader& root, MassRateValues& m) {
  if (!root.has("mass_rate")) return;
  const Reader r = root.object("mass_rate");
  r.allow(keys(ScenarioObjectId::mass_rate));
  m.present = true;
  m.rate = r.opt_quantity("rate", Dim::mass_rate);
  m.min_mass = r.opt_quantity("min_mass", Dim::mass);
  m.max_mass = r.opt_quantity("max_mass", Dim::mass);
  m.duration = r.opt_quantity("duration", Dim::time);
}

}  // namespace

ScenarioValues read_values(const json& j, const std::string& prefix, const SourceInfo& src, std::size_t index) {
  const Reader top(j, prefix, UnitSystem::si);
  top.allow(keys(ScenarioObjectId::root));
  ScenarioValues v;
  v.prefix = prefix;
  v.source = src.name;
  v.index = index;
  v.units = read_units(top);
  const Reader r(j, prefix, v.units);
  v.name = r.opt_string("name");
  v.declared_case = r.opt_string("case");
  v.gravity = r.opt_quantity("gravity", Dim::acceleration);
  read_body(r, v.body);
  read_launch(r, v.launch);
  if (r.has("target")) {
    const Reader t = r.object("target");
    t.allow(keys(ScenarioObjectId::target));
    v.target_present = true;
    v.target_height = t.opt_quantity("height", Dim::length);
  }
  read_drag(r, v.drag, src);
  read_atmosphere(r, v.atmosphere);
  read_wind(r, v.wind);
  read_spin(r, v.spin);
  read_solver(r, v.solver);
  if (r.has("output")) {
    const Reader o = r.object("output");
    o.allow(keys(ScenarioObjectId::output));
    v.output_present = true;
    v.output_interval = o.opt_quantity("interval", Dim::time);
  }
  read_rocket(r, v.rocket, src);
  read_mass_rate(r, v.mass_rate);
  read_recovery(r, v.recovery);
  read_earth(r, v.earth);
  return v;
}

}  // namespace traj::io::detail
