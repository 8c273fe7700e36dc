// Dotted paths to the numeric scenario values that can be set directly
// (scenario_values.hpp, value_setter). Setting one is what --set does to the
// JSON document followed by a re-read, without the JSON: a key that --set
// would create marks its object present, and a number replaces a string
// ("cd": "smooth_sphere") just as it would in the document. The equivalence
// test (tests/unit/derive_equivalence_test.cpp) compares the two for every
// path of every shipped scenario.
#include <charconv>
#include <string_view>
#include <vector>

#include "scenario_values.hpp"
#include "traj/io/scenario_keys.hpp"

namespace traj::io::detail {

namespace {

using SetFn = void (*)(ScenarioValues&, double, std::size_t, std::size_t);

// The dimension of each path is the table's (traj/io/scenario_keys.hpp).
struct Scalar {
  std::string_view path;
  SetFn set;
  Dim dim() const { return find_scenario_key(path)->dim; }
};

#define TRAJ_SCALAR(PATH, OBJ, FIELD)                                                                   \
  Scalar {                                                                                              \
    PATH, [](ScenarioValues& v, double x, std::size_t, std::size_t) {                                   \
      v.OBJ.present = true;                                                                              \
      v.OBJ.FIELD = x;                                                                                   \
    }                                                                                                   \
  }

const Scalar kScalars[] = {
    {"gravity", [](ScenarioValues& v, double x, std::size_t, std::size_t) { v.gravity = x; }},
    {"target.height",
     [](ScenarioValues& v, double x, std::size_t, std::size_t) {
       v.target_present = true;
       v.target_height = x;
     }},
    {"output.interval",
     [](ScenarioValues& v, double x, std::size_t, std::size_t) {
       v.output_present = true;
       v.output_interval = x;
     }},
    {"drag.cd",
     [](ScenarioValues& v, double x, std::size_t, std::size_t) {
       v.drag.present = true;
       v.drag.smooth_sphere = false;
       v.drag.cd = x;
     }},
    TRAJ_SCALAR("body.mass", body, mass),
    TRAJ_SCALAR("body.weight", body, weight),
    TRAJ_SCALAR("body.diameter", body, diameter),
    TRAJ_SCALAR("body.radius", body, radius),
    TRAJ_SCALAR("body.area", body, area),
    TRAJ_SCALAR("body.length", body, length),
    TRAJ_SCALAR("body.twist", body, twist),
    TRAJ_SCALAR("launch.speed", launch, speed),
    TRAJ_SCALAR("launch.angle", launch, angle),
    TRAJ_SCALAR("launch.azimuth", launch, azimuth),
    TRAJ_SCALAR("launch.height", launch, height),
    TRAJ_SCALAR("launch.x", launch, x),
    TRAJ_SCALAR("launch.z", launch, z),
    TRAJ_SCALAR("launch.zero", launch, zero),
    TRAJ_SCALAR("launch.sight_height", launch, sight_height),
    TRAJ_SCALAR("launch.look_angle", launch, look_angle),
    TRAJ_SCALAR("drag.linear", drag, linear),
    TRAJ_SCALAR("drag.bc", drag, bc),
    TRAJ_SCALAR("drag.form_factor", drag, form_factor),
    TRAJ_SCALAR("drag.cd_scale", drag, cd_scale),
    TRAJ_SCALAR("atmosphere.density", atmosphere, density),
    TRAJ_SCALAR("atmosphere.viscosity", atmosphere, viscosity),
    TRAJ_SCALAR("atmosphere.kinematic_viscosity", atmosphere, kinematic_viscosity),
    TRAJ_SCALAR("atmosphere.site_altitude", atmosphere, site_altitude),
    TRAJ_SCALAR("atmosphere.temperature_offset", atmosphere, temperature_offset),
    TRAJ_SCALAR("atmosphere.temperature", atmosphere, temperature),
    TRAJ_SCALAR("atmosphere.pressure", atmosphere, pressure),
    TRAJ_SCALAR("atmosphere.humidity", atmosphere, humidity),
    TRAJ_SCALAR("spin.rate", spin, rate),
    TRAJ_SCALAR("spin.cl", spin, cl),
    TRAJ_SCALAR("spin.decay_time", spin, decay_time),
    TRAJ_SCALAR("solver.rtol", solver, rtol),
    TRAJ_SCALAR("solver.atol", solver, atol),
    TRAJ_SCALAR("solver.dt", solver, dt),
    TRAJ_SCALAR("solver.max_time", solver, max_time),
    TRAJ_SCALAR("solver.min_step", solver, min_step),
    TRAJ_SCALAR("solver.initial_step", solver, initial_step),
    TRAJ_SCALAR("rocket.initial_mass", rocket, initial_mass),
    TRAJ_SCALAR("rocket.propellant_mass", rocket, own.propellant_mass),
    TRAJ_SCALAR("rocket.burn_rate", rocket, own.burn_rate),
    TRAJ_SCALAR("rocket.exhaust_velocity", rocket, own.exhaust_velocity),
    TRAJ_SCALAR("rocket.isp", rocket, own.isp),
    TRAJ_SCALAR("rocket.burn_time", rocket, own.burn_time),
    TRAJ_SCALAR("rocket.rail_length", rocket, rail_length),
    TRAJ_SCALAR("rocket.delay", rocket, delay),
    TRAJ_SCALAR("rocket.thrust_scale", rocket, thrust_scale),
    TRAJ_SCALAR("mass_rate.rate", mass_rate, rate),
    TRAJ_SCALAR("mass_rate.min_mass", mass_rate, min_mass),
    TRAJ_SCALAR("mass_rate.max_mass", mass_rate, max_mass),
    TRAJ_SCALAR("mass_rate.duration", mass_rate, duration),
    TRAJ_SCALAR("earth.latitude", earth, latitude),
    TRAJ_SCALAR("earth.azimuth", earth, azimuth),
    TRAJ_SCALAR("earth.rotation", earth, rotation),
};

#undef TRAJ_SCALAR

std::vector<std::string_view> split(std::string_view path) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string_view::npos ? std::string_view::npos : dot - start));
    if (dot == std::string_view::npos) return parts;
    start = dot + 1;
  }
}

// A JSON array index as --set reads one: digits only, fewer than 9.
std::optional<std::size_t> index_of(std::string_view part) {
  if (part.empty() || part.size() >= 9 || part.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  std::size_t i = 0;
  std::from_chars(part.data(), part.data() + part.size(), i);
  return i;
}

// recovery.N.KEY and recovery.N.deploy.KEY: the dimension and the field.
using RecoveryField = OptD RecoveryValues::*;
std::optional<std::pair<Dim, RecoveryField>> recovery_dimension(const std::vector<std::string_view>& p) {
  if (p.size() == 3) {
    if (p[2] == "cd") return std::pair{Dim::none, &RecoveryValues::cd};
    if (p[2] == "diameter") return std::pair{Dim::length, &RecoveryValues::diameter};
    if (p[2] == "area") return std::pair{Dim::area, &RecoveryValues::area};
    if (p[2] == "inflation_time") return std::pair{Dim::time, &RecoveryValues::inflation_time};
  }
  if (p.size() == 4 && p[2] == "deploy") {
    if (p[3] == "altitude") return std::pair{Dim::length, &RecoveryValues::altitude};
    if (p[3] == "time") return std::pair{Dim::time, &RecoveryValues::time};
    if (p[3] == "delay") return std::pair{Dim::time, &RecoveryValues::delay};
  }
  return std::nullopt;
}

// rocket.stages.N.KEY: the dimension and the field.
using StageField = OptD StageValues::*;
std::optional<std::pair<Dim, StageField>> stage_dimension(const std::vector<std::string_view>& p) {
  if (p.size() != 4 || p[0] != "rocket" || p[1] != "stages" || !index_of(p[2])) return std::nullopt;
  if (p[3] == "propellant_mass") return std::pair{Dim::mass, &StageValues::propellant_mass};
  if (p[3] == "burn_rate") return std::pair{Dim::mass_rate, &StageValues::burn_rate};
  if (p[3] == "exhaust_velocity") return std::pair{Dim::speed, &StageValues::exhaust_velocity};
  if (p[3] == "isp") return std::pair{Dim::time, &StageValues::isp};
  if (p[3] == "burn_time") return std::pair{Dim::time, &StageValues::burn_time};
  if (p[3] == "dry_mass") return std::pair{Dim::mass, &StageValues::dry_mass};
  if (p[3] == "ignition_delay") return std::pair{Dim::time, &StageValues::ignition_delay};
  return std::nullopt;
}

}  // namespace

std::vector<std::string_view> scalar_value_paths() {
  std::vector<std::string_view> out;
  for (const Scalar& s : kScalars) out.push_back(s.path);
  return out;
}

std::optional<Dim> path_dimension(std::string_view path) {
  for (const Scalar& s : kScalars)
    if (s.path == path) return s.dim();
  const std::vector<std::string_view> p = split(path);
  const auto component = [&](std::string_view part) {
    const auto i = index_of(part);
    return i && *i < 3;
  };
  if (p.size() == 3 && p[0] == "launch" && p[1] == "velocity" && component(p[2])) return Dim::speed;
  if (p.size() == 3 && p[0] == "spin" && p[1] == "axis" && component(p[2])) return Dim::none;
  if (p.size() == 2 && p[0] == "wind" && component(p[1])) return Dim::speed;
  if (p.size() == 3 && p[0] == "wind" && p[1] == "velocity" && component(p[2])) return Dim::speed;
  if (p.size() == 4 && p[0] == "wind" && p[1] == "layers" && index_of(p[2]) && p[3] == "altitude") return Dim::length;
  if (p.size() >= 3 && p[0] == "recovery" && index_of(p[1])) {
    if (const auto d = recovery_dimension(p)) return d->first;
  }
  if (const auto d = stage_dimension(p)) return d->first;
  if (p.size() == 2 && p[0] == "wind" && p[1] == "speed") return Dim::speed;
  if (p.size() == 2 && p[0] == "wind" && p[1] == "from") return Dim::angle;
  if (p.size() == 4 && p[0] == "wind" && (p[1] == "layers" || p[1] == "segments") && index_of(p[2])) {
    if (p[3] == "speed") return Dim::speed;
    if (p[3] == "from") return Dim::angle;
    if (p[1] == "segments" && p[3] == "until") return Dim::length;
  }
  if (p.size() == 5 && p[0] == "wind" && p[1] == "segments" && index_of(p[2]) && p[3] == "velocity" && component(p[4])) {
    return Dim::speed;
  }
  if (p.size() == 5 && p[0] == "wind" && p[1] == "layers" && index_of(p[2]) && p[3] == "velocity" && component(p[4])) {
    return Dim::speed;
  }
  return std::nullopt;
}

std::optional<ValueSetter> value_setter(const ScenarioValues& v, std::string_view path) {
  for (const Scalar& s : kScalars)
    if (s.path == path) return ValueSetter{s.dim(), s.set};
  // Components of a vector the scenario already gives as an array of three.
  const std::vector<std::string_view> p = split(path);
  const auto component = [&](std::string_view part) {
    const auto i = index_of(part);
    return i && *i < 3 ? i : std::nullopt;
  };
  if (p.size() == 3 && p[0] == "launch" && p[1] == "velocity" && v.launch.velocity) {
    if (const auto i = component(p[2])) {
      return ValueSetter{Dim::speed, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           (*w.launch.velocity)[static_cast<int>(a)] = x;
                         }, *i};
    }
  }
  if (p.size() == 3 && p[0] == "spin" && p[1] == "axis" && v.spin.axis) {
    if (const auto i = component(p[2])) {
      return ValueSetter{Dim::none, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           (*w.spin.axis)[static_cast<int>(a)] = x;
                         }, *i};
    }
  }
  if (p.size() == 2 && p[0] == "wind" && v.wind.array_form) {
    if (const auto i = component(p[1])) {
      return ValueSetter{Dim::speed, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           (*w.wind.velocity)[static_cast<int>(a)] = x;
                         }, *i};
    }
  }
  if (p.size() == 3 && p[0] == "wind" && p[1] == "velocity" && !v.wind.array_form && v.wind.velocity) {
    if (const auto i = component(p[2])) {
      return ValueSetter{Dim::speed, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           (*w.wind.velocity)[static_cast<int>(a)] = x;
                         }, *i};
    }
  }
  // The wind's speed and from, at the top and in each layer or segment (not on "wind": [x, y, z]).
  if (p.size() == 2 && p[0] == "wind" && !v.wind.array_form) {
    if (p[1] == "speed") {
      return ValueSetter{Dim::speed, [](ScenarioValues& w, double x, std::size_t, std::size_t) {
                           w.wind.present = true;
                           w.wind.speed = x;
                         }};
    }
    if (p[1] == "from") {
      return ValueSetter{Dim::angle, [](ScenarioValues& w, double x, std::size_t, std::size_t) {
                           w.wind.present = true;
                           w.wind.from = x;
                         }};
    }
  }
  if (p.size() >= 4 && p[0] == "wind" && p[1] == "layers" && !v.wind.array_form) {
    const auto n = index_of(p[2]);
    if (!n || *n >= v.wind.layers.size()) return std::nullopt;
    if (p.size() == 4 && p[3] == "altitude") {
      return ValueSetter{Dim::length, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           w.wind.layers[a].altitude = x;
                         }, *n};
    }
    if (p.size() == 4 && p[3] == "speed") {
      return ValueSetter{Dim::speed, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           w.wind.layers[a].speed = x;
                         }, *n};
    }
    if (p.size() == 4 && p[3] == "from") {
      return ValueSetter{Dim::angle, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           w.wind.layers[a].from = x;
                         }, *n};
    }
    if (p.size() == 5 && p[3] == "velocity" && v.wind.layers[*n].velocity) {
      if (const auto i = component(p[4])) {
        return ValueSetter{Dim::speed, [](ScenarioValues& w, double x, std::size_t a, std::size_t b) {
                             (*w.wind.layers[a].velocity)[static_cast<int>(b)] = x;
                           }, *n, *i};
      }
    }
  }
  if (p.size() >= 3 && p[0] == "recovery") {
    // A device the scenario has, and a key --set would set the same way: the
    // deploy object's own altitude or time, its delay only in the object form.
    const auto n = index_of(p[1]);
    const auto f = recovery_dimension(p);
    if (!n || *n >= v.recovery.size() || !f) return std::nullopt;
    const RecoveryValues& r = v.recovery[*n];
    if (p.size() == 4) {
      if (!r.deploy_object) return std::nullopt;
      if (p[3] == "altitude" && r.kind != DeployKind::altitude) return std::nullopt;
      if (p[3] == "time" && r.kind != DeployKind::time) return std::nullopt;
    }
    static constexpr SetFn kSet[] = {
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.recovery[a].cd = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.recovery[a].diameter = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.recovery[a].area = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.recovery[a].inflation_time = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.recovery[a].altitude = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.recovery[a].time = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.recovery[a].delay = x; },
    };
    const RecoveryField fields[] = {&RecoveryValues::cd,       &RecoveryValues::diameter, &RecoveryValues::area,
                                    &RecoveryValues::inflation_time, &RecoveryValues::altitude,
                                    &RecoveryValues::time,     &RecoveryValues::delay};
    for (std::size_t k = 0; k < std::size(fields); ++k)
      if (fields[k] == f->second) return ValueSetter{f->first, kSet[k], *n};
  }
  if (const auto f = stage_dimension(p)) {
    // A stage the scenario has.
    const auto n = index_of(p[2]);
    if (*n >= v.rocket.stages.size()) return std::nullopt;
    static constexpr SetFn kSet[] = {
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.rocket.stages[a].propellant_mass = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.rocket.stages[a].burn_rate = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.rocket.stages[a].exhaust_velocity = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.rocket.stages[a].isp = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.rocket.stages[a].burn_time = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.rocket.stages[a].dry_mass = x; },
        [](ScenarioValues& w, double x, std::size_t a, std::size_t) { w.rocket.stages[a].ignition_delay = x; },
    };
    const StageField fields[] = {&StageValues::propellant_mass, &StageValues::burn_rate, &StageValues::exhaust_velocity,
                                 &StageValues::isp,             &StageValues::burn_time, &StageValues::dry_mass,
                                 &StageValues::ignition_delay};
    for (std::size_t k = 0; k < std::size(fields); ++k)
      if (fields[k] == f->second) return ValueSetter{f->first, kSet[k], *n};
  }
  if (p.size() >= 4 && p[0] == "wind" && p[1] == "segments" && !v.wind.array_form) {
    const auto n = index_of(p[2]);
    if (!n || *n >= v.wind.segments.size()) return std::nullopt;
    if (p.size() == 4 && p[3] == "until") {
      return ValueSetter{Dim::length, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           w.wind.segments[a].until = x;
                         }, *n};
    }
    if (p.size() == 4 && p[3] == "speed") {
      return ValueSetter{Dim::speed, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           w.wind.segments[a].speed = x;
                         }, *n};
    }
    if (p.size() == 4 && p[3] == "from") {
      return ValueSetter{Dim::angle, [](ScenarioValues& w, double x, std::size_t a, std::size_t) {
                           w.wind.segments[a].from = x;
                         }, *n};
    }
    if (p.size() == 5 && p[3] == "velocity" && v.wind.segments[*n].velocity) {
      if (const auto i = component(p[4])) {
        return ValueSetter{Dim::speed, [](ScenarioValues& w, double x, std::size_t a, std::size_t b) {
                             (*w.wind.segments[a].velocity)[static_cast<int>(b)] = x;
                           }, *n, *i};
      }
    }
  }
  return std::nullopt;
}

}  // namespace traj::io::detail
