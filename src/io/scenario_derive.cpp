// The derivation: a scenario's typed values to its SI Problem. The one place
// where defaults are chosen, derived fields computed (launch velocity from
// speed/angle/azimuth, masses from body + propellant + motor, areas from
// diameters) and values checked against each other. Pure: no JSON, no files
// (tables and motors were loaded by the parser and are shared), so a sweep
// point costs one call.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include <fmt/format.h>

#include "scenario_derive.hpp"
#include "scenario_table.hpp"
#include "scenario_values.hpp"
#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "traj/io/tables.hpp"
#include "traj/flight_time.hpp"
#include "traj/range_table.hpp"
#include "traj/solve.hpp"
#include "traj/spin_drift.hpp"
#include "traj/vacuum.hpp"

namespace traj::io::detail {

constexpr double kPi = std::numbers::pi;

void Checker::fail(std::string_view path, std::string_view what) const {
  throw InputError(fmt::format("{}: {}", join_path(prefix, path), what));
}

void Checker::fail_file(std::string_view path, std::string_view what, bool unreadable) const {
  throw InputError(fmt::format("{}: {}", join_path(prefix, path), what), unreadable);
}

std::string Checker::show(double si, Dim d) const { return show_quantity(si, d, units); }

void Checker::positive(std::string_view path, double si, Dim d) const {
  if (!(si > 0.0)) fail(path, fmt::format("must be > 0, got {}", show(si, d)));
}

void Checker::non_negative(std::string_view path, double si, Dim d) const {
  if (!(si >= 0.0)) fail(path, fmt::format("must be >= 0, got {}", show(si, d)));
}

double Checker::required(std::string_view path, const OptD& v) const {
  if (!v) fail(path, "required");
  return *v;
}

namespace {

void derive_body(const Checker& c, const BodyValues& b, Problem& p, bool needs_mass) {
  p.body.mass = default_si(key("body.mass"), c.units);
  if (!b.present) {
    if (needs_mass) c.fail("body", "required when drag or spin is on (mass or weight, and a size)");
    return;
  }
  if (b.mass && b.weight) c.fail("body.weight", "give mass or weight, not both");
  if (b.diameter && b.radius) c.fail("body.radius", "give diameter or radius, not both");
  if (b.mass) {
    c.positive("body.mass", *b.mass, Dim::mass);
    p.body.mass = *b.mass;
  } else if (b.weight) {
    c.positive("body.weight", *b.weight, Dim::force);
    p.body.mass = *b.weight / p.gravity;  // the book: weight is m g
  } else if (needs_mass) {
    c.fail("body.mass", "required when drag or spin is on (or give weight)");
  }
  if (b.diameter) {
    c.positive("body.diameter", *b.diameter, Dim::length);
    p.body.diameter = *b.diameter;
  } else if (b.radius) {
    c.positive("body.radius", *b.radius, Dim::length);
    p.body.diameter = 2.0 * *b.radius;
  }
  if (b.area) {
    c.positive("body.area", *b.area, Dim::area);
    p.body.area = *b.area;
    if (p.body.diameter == 0.0) p.body.diameter = std::sqrt(4.0 * p.body.area / kPi);  // equivalent circle
  } else if (p.body.diameter > 0.0) {
    p.body.area = kPi * p.body.diameter * p.body.diameter / 4.0;
  }
  if (b.length) {
    c.positive("body.length", *b.length, Dim::length);
    p.body.length = *b.length;
  }
}

// The line of sight: its height above the bore and its angle above the horizontal.
void derive_sight(const Checker& c, const LaunchValues& l, Problem& p) {
  p.sight.height = or_default(l.sight_height, key("launch.sight_height"));
  c.non_negative("launch.sight_height", p.sight.height, Dim::length);
  p.sight.look_angle = or_default(l.look_angle, key("launch.look_angle"));
  if (!(std::fabs(p.sight.look_angle) < kPi / 2)) {
    c.fail("launch.look_angle",
           fmt::format("must be between -90 and 90 deg (exclusive), got {:g} deg", p.sight.look_angle * 180.0 / kPi));
  }
}

// A rocket may omit launch (vertical from the origin), speed (0) and angle (90 deg).
void derive_launch(const Checker& c, const LaunchValues& l, Problem& p, bool rocket) {
  if (!l.present) {
    if (!rocket) c.fail("launch", "required (speed and angle, or velocity)");
    p.launch.direction = Vec3::UnitY();
    return;
  }
  const double height = or_default(l.height, key("launch.height"));
  c.non_negative("launch.height", height, Dim::length);
  p.launch.position = Vec3(or_default(l.x, key("launch.x")), height, or_default(l.z, key("launch.z")));
  derive_sight(c, l, p);
  if (l.velocity) {
    if (l.zero) c.fail("launch.zero", "give velocity, or speed with zero, not both");
    if (l.speed) c.fail("launch.speed", "give velocity, or speed/angle/azimuth, not both");
    if (l.angle) c.fail("launch.angle", "give velocity, or speed/angle/azimuth, not both");
    if (l.azimuth) c.fail("launch.azimuth", "give velocity, or speed/angle/azimuth, not both");
    p.launch.velocity = *l.velocity;
    const double n = p.launch.velocity.norm();
    if (n > 0.0) p.launch.direction = p.launch.velocity / n;
    else if (rocket) c.fail("launch.velocity", "a rocket needs a direction: give a non-zero velocity, or angle");
    return;
  }
  if (!l.speed && !rocket) c.fail("launch.speed", "required (or give velocity)");
  const double speed = l.speed.value_or(0.0);
  c.non_negative("launch.speed", speed, Dim::speed);
  if (l.zero) {
    if (l.angle) c.fail("launch.zero", "give angle or zero, not both (zero solves for the angle)");
    if (rocket) c.fail("launch.zero", "not for a rocket (its flight is not a rifle's)");
    c.positive("launch.zero", *l.zero, Dim::length);
    if (!(speed > 0.0)) c.fail("launch.zero", fmt::format("needs a launch speed > 0, got {}", c.show(speed, Dim::speed)));
  }
  // With a zero, the line of sight until the zero is solved (scenario_zero.hpp).
  const double angle =
      l.zero ? p.sight.look_angle : (l.angle ? *l.angle : rocket ? kPi / 2 : default_si(key("launch.angle"), c.units));
  if (!(std::fabs(angle) <= kPi / 2 + 1e-15)) {
    c.fail("launch.angle", fmt::format("must be between -90 and 90 deg, got {:g} deg", angle * 180.0 / kPi));
  }
  const double azimuth = or_default(l.azimuth, key("launch.azimuth"));
  // Exact values at the common angles so vy = 0 really is 0 for a horizontal launch.
  const double ca = std::cos(angle), sa = angle == 0.0 ? 0.0 : std::sin(angle);
  const double cz = std::cos(azimuth), sz = azimuth == 0.0 ? 0.0 : std::sin(azimuth);
  p.launch.direction = Vec3(ca * cz, sa, ca * sz);
  if (std::fabs(angle) == kPi / 2) p.launch.direction = Vec3(0.0, angle > 0 ? 1.0 : -1.0, 0.0);
  p.launch.velocity = speed * p.launch.direction;
}

// A standard drag function by name ("G7"): its table, or an error listing the names.
const TableCd& drag_function(const Checker& c, const std::string& name) {
  if (const TableCd* t = standard_drag_function(name)) return *t;
  std::string list;
  const auto names = standard_drag_function_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += i == 0 ? "" : (i + 1 == names.size() ? " or " : ", ");
    list += names[i];
  }
  c.fail("drag.model", fmt::format("unknown standard drag function \"{}\" (expected {})", clip(name), list));
}

DragDef derive_drag(const Checker& c, const DragValues& d) {
  const bool table = !d.cd_table_path.empty();
  const int n = int(d.linear.has_value()) + int(d.cd.has_value() || d.smooth_sphere) + int(table) +
                int(d.model.has_value());
  if (n != 1) c.fail("drag", "give exactly one of linear, cd, cd_table, model");
  if (!d.model) {
    if (d.bc) c.fail("drag.bc", "a ballistic coefficient goes with a standard drag function (drag.model, e.g. \"G7\")");
    if (d.form_factor) c.fail("drag.form_factor", "a form factor goes with a standard drag function (drag.model)");
  }
  DragDef def;
  if (d.linear) {
    c.positive("drag.linear", *d.linear, Dim::mass_rate);
    def.model = LinearDrag{*d.linear};
  } else if (d.smooth_sphere) {
    def.model = QuadraticDrag{SmoothSphereCd{}};
  } else if (d.cd) {
    c.positive("drag.cd", *d.cd, Dim::none);
    def.model = QuadraticDrag{ConstantCd{*d.cd}};
  } else if (table) {
    if (!d.cd_table) c.fail_file("drag.cd_table", d.cd_table_error, d.cd_table_unreadable);
    def.model = QuadraticDrag{*d.cd_table};
  } else {
    StandardDrag sd;
    const TableCd& t = drag_function(c, *d.model);
    sd.cd = t;
    sd.function = std::string(standard_drag_function_name(*d.model));
    if (d.bc && d.form_factor) c.fail("drag.form_factor", "give bc, or form_factor with body.mass and body.diameter, not both");
    if (!d.bc && !d.form_factor) {
      c.fail("drag.model", fmt::format("\"{}\" needs a ballistic coefficient: drag.bc (lb/in^2), or drag.form_factor "
                                       "with body.mass and body.diameter",
                                       sd.function));
    }
    if (d.bc) {
      c.positive("drag.bc", *d.bc, Dim::areal_density);
      sd.bc = *d.bc;
    } else {
      c.positive("drag.form_factor", *d.form_factor, Dim::none);
      sd.form_factor = *d.form_factor;  // bc follows from the body (finish_standard_drag)
    }
    def.model = std::move(sd);
  }
  if (d.cd_scale) {
    if (d.linear) c.fail("drag.cd_scale", "scales a C_D, and drag.linear has none (vary drag.linear itself)");
    c.positive("drag.cd_scale", *d.cd_scale, Dim::none);
    if (!std::isfinite(*d.cd_scale)) c.fail("drag.cd_scale", "must be finite");
  }
  def.cd_scale = or_default(d.cd_scale, key("drag.cd_scale"));
  return def;
}

// After the body: a form factor gives BC = m / (i d^2); a BC with a known
// body gives the form factor i = m / (BC d^2) (only for the cd output).
void finish_standard_drag(const Checker& c, const BodyValues& b, Problem& p) {
  auto* sd = p.drag ? std::get_if<StandardDrag>(&p.drag->model) : nullptr;
  if (!sd) return;
  const double d = p.body.diameter, m = p.body.mass;
  const bool has_mass = b.mass.has_value() || b.weight.has_value();
  if (sd->bc == 0.0) {  // from form_factor
    if (!has_mass) c.fail("drag.form_factor", "needs body.mass (or body.weight) and body.diameter: BC = m / (i d^2)");
    if (!(d > 0.0)) c.fail("drag.form_factor", "needs body.diameter (or radius or area): BC = m / (i d^2)");
    sd->bc = m / (sd->form_factor * d * d);
    if (!std::isfinite(sd->bc) || !(sd->bc > 0.0)) {
      c.fail("drag.form_factor", fmt::format("gives a ballistic coefficient out of range ({:g} kg/m^2)", sd->bc));
    }
  } else if (has_mass && d > 0.0) {
    sd->form_factor = m / (sd->bc * d * d);
  }
}

void derive_atmosphere(const Checker& c, const AtmosphereValues& v, Problem& p, UnitSystem units) {
  AtmosphereDef& a = p.atmosphere;
  // The book's densities: 1.225 kg/m^3, and 0.00237 slug/ft^3 in English units.
  a.constant.density = default_si(key("atmosphere.density"), units);
  a.constant.viscosity = default_si(key("atmosphere.viscosity"), units);
  if (!v.present) return;
  const std::string model = or_default(v.model, key("atmosphere.model"));
  if (model == "isa") {
    a.model = AtmosphereModel::isa;
    constexpr std::string_view gives = "not used with model \"isa\" (it gives density and viscosity)";
    if (v.density) c.fail("atmosphere.density", gives);
    if (v.viscosity) c.fail("atmosphere.viscosity", gives);
    if (v.kinematic_viscosity) c.fail("atmosphere.kinematic_viscosity", gives);
    if (v.temperature) {
      c.fail("atmosphere.temperature", "not used with model \"isa\" (it gives the temperature; shift it with "
                                       "temperature_offset)");
    }
    if (v.pressure) c.fail("atmosphere.pressure", "not used with model \"isa\" (it gives the pressure)");
    if (v.humidity) c.fail("atmosphere.humidity", "only used with model \"constant\" (the standard atmosphere is dry air)");
    a.site_altitude = or_default(v.site_altitude, key("atmosphere.site_altitude"));
    // The standard's range is -5 km to 86 km; below it the layers are meaningless (and at -6356 km singular).
    if (!(a.site_altitude >= -5000.0 && a.site_altitude <= 86000.0)) {
      c.fail("atmosphere.site_altitude", fmt::format("must be between {} and {} (the 1976 standard's range), got {}",
                                                     c.show(-5000.0, Dim::length), c.show(86000.0, Dim::length),
                                                     c.show(a.site_altitude, Dim::length)));
    }
    a.temperature_offset = or_default(v.temperature_offset, key("atmosphere.temperature_offset"));
    // The coldest ISA air (186.9 K, above 84.852 km) must stay above absolute zero.
    const double coldest = isa1976(1e6).temperature;
    if (!(a.temperature_offset > -coldest)) {
      c.fail("atmosphere.temperature_offset",
             fmt::format("must be > {:.4g} K (the air would fall below absolute zero), got {:g} K", -coldest,
                         a.temperature_offset));
    }
    return;
  }
  if (model != "constant") c.fail("atmosphere.model", fmt::format("expected \"constant\" or \"isa\", got \"{}\"", model));
  if (v.site_altitude) c.fail("atmosphere.site_altitude", "only used with model \"isa\"");
  if (v.temperature_offset) c.fail("atmosphere.temperature_offset", "only used with model \"isa\"");
  // Temperature (speed of sound), pressure and humidity: moist air (traj/atmosphere.hpp).
  const double T = or_default(v.temperature, key("atmosphere.temperature"));
  if (!(T > 0.0)) {
    c.fail("atmosphere.temperature",
           fmt::format("must be above absolute zero ({}), got {}", c.show(0.0, Dim::temperature), c.show(T, Dim::temperature)));
  }
  const double phi = or_default(v.humidity, key("atmosphere.humidity"));
  if (!(phi >= 0.0 && phi <= 1.0)) {
    c.fail("atmosphere.humidity", fmt::format("must be between 0 and 1 (or \"0 %\" to \"100 %\"), got {:g}", phi));
  }
  if (v.pressure) c.positive("atmosphere.pressure", *v.pressure, Dim::pressure);
  if (v.density && v.pressure) {
    c.fail("atmosphere.pressure", "give density, or pressure (with temperature and humidity), not both");
  }
  const double pressure = or_default(v.pressure, key("atmosphere.pressure"));
  if (!(phi * saturation_vapour_pressure(T) < pressure)) {
    c.fail("atmosphere.humidity", fmt::format("the water vapour pressure at {} ({}) would exceed the pressure {}",
                                              c.show(T, Dim::temperature),
                                              c.show(phi * saturation_vapour_pressure(T), Dim::pressure),
                                              c.show(pressure, Dim::pressure)));
  }
  const AirState moist = moist_air(pressure, T, phi);
  a.constant.temperature = T;
  a.constant.pressure = pressure;
  a.constant.speed_of_sound = moist.speed_of_sound;
  if (v.temperature) a.constant.viscosity = moist.viscosity;  // Sutherland at T (default: the ISA sea-level value)
  if (v.pressure) a.constant.density = moist.density;
  a.constant.density = v.density.value_or(a.constant.density);
  c.positive("atmosphere.density", a.constant.density, Dim::density);
  if (v.viscosity && v.kinematic_viscosity) {
    c.fail("atmosphere.kinematic_viscosity", "give viscosity or kinematic_viscosity, not both");
  }
  if (v.viscosity) {
    c.positive("atmosphere.viscosity", *v.viscosity, Dim::dynamic_viscosity);
    a.constant.viscosity = *v.viscosity;
  } else if (v.kinematic_viscosity) {
    c.positive("atmosphere.kinematic_viscosity", *v.kinematic_viscosity, Dim::kinematic_viscosity);
    a.constant.viscosity = *v.kinematic_viscosity * a.constant.density;
  }
}

// cos and sin of an angle (rad), exact at the multiples of 90 deg: "from": 90
// arrives as 90 pi/180, whose cosine is 6e-17 rather than 0.
std::pair<double, double> cos_sin(double a) {
  const double quarter = std::nearbyint(a / (kPi / 2));
  if (std::fabs(a - quarter * (kPi / 2)) <= 1e-15 * std::max(1.0, std::fabs(a))) {
    switch (static_cast<int>(std::fmod(std::fmod(quarter, 4.0) + 4.0, 4.0))) {
      case 0: return {1.0, 0.0};
      case 1: return {0.0, 1.0};
      case 2: return {-1.0, 0.0};
      default: return {0.0, -1.0};
    }
  }
  return {std::cos(a), std::sin(a)};
}

// A wind given as `velocity`, or as `speed` and `from`: the direction it blows
// from, measured like launch.azimuth from +x (downrange) toward +z (right),
// so 0 is a headwind, 90 deg blows from the right toward -z, 180 deg is a
// tailwind. None when neither is given.
std::optional<Vec3> wind_vector(const Checker& c, const std::string& at, const std::optional<Vec3>& velocity,
                                const OptD& speed, const OptD& from) {
  const auto key = [&](std::string_view k) { return at.empty() ? std::string(k) : at + "." + std::string(k); };
  if (velocity && (speed || from)) {
    c.fail(key(speed ? "speed" : "from"), "give velocity, or speed and from, not both");
  }
  if (velocity) return *velocity;
  if (!speed && !from) return std::nullopt;
  if (!from) c.fail(key("from"), "required with speed (the direction the wind blows from)");
  if (!speed) c.fail(key("speed"), "required with from");
  c.non_negative(key("speed"), *speed, Dim::speed);
  const auto [cf, sf] = cos_sin(*from);
  return Vec3(-*speed * cf, 0.0, -*speed * sf);
}

void derive_wind(const Checker& c, const WindValues& w, Problem& p) {
  if (!w.present) return;
  if (const auto v = wind_vector(c, "wind", w.velocity, w.speed, w.from)) p.wind.velocity = *v;
  if (!w.layers.empty() && !w.segments.empty()) {
    c.fail("wind.segments", "give layers (by altitude) or segments (by downrange distance), not both");
  }
  for (std::size_t i = 0; i < w.layers.size(); ++i) {
    const WindLayerValues& l = w.layers[i];
    const std::string at = fmt::format("wind.layers[{}]", i);
    const double altitude = c.required(at + ".altitude", l.altitude);
    const auto velocity = wind_vector(c, at, l.velocity, l.speed, l.from);
    if (!velocity) c.fail(at + ".velocity", "required (or speed and from)");
    const WindLayer layer{altitude, *velocity};
    if (!p.wind.layers.empty() && !(layer.altitude > p.wind.layers.back().altitude)) {
      c.fail(at + ".altitude", "layers must be in strictly increasing altitude");
    }
    p.wind.layers.push_back(layer);
  }
  // Downrange distances are from the launch point; the core keys them by x.
  for (std::size_t i = 0; i < w.segments.size(); ++i) {
    const WindSegmentValues& g = w.segments[i];
    const std::string at = fmt::format("wind.segments[{}]", i);
    const bool last = i + 1 == w.segments.size();
    if (!g.until && !last) c.fail(at + ".until", "required (only the last segment may run to the end of the flight)");
    const double until = g.until.value_or(std::numeric_limits<double>::infinity());
    c.positive(at + ".until", until, Dim::length);
    if (!p.wind.segments.empty() && !(p.launch.position.x() + until > p.wind.segments.back().until)) {
      c.fail(at + ".until", "segments must be in strictly increasing downrange distance");
    }
    const auto velocity = wind_vector(c, at, g.velocity, g.speed, g.from);
    if (!velocity) c.fail(at + ".speed", "required (with from, or give velocity)");
    p.wind.segments.push_back({p.launch.position.x() + until, *velocity});
  }
}

void derive_earth(const Checker& c, const EarthValues& e, Problem& p) {
  if (!e.present) return;
  EarthDef d;
  d.latitude = c.required("earth.latitude", e.latitude);
  if (!(std::fabs(d.latitude) <= kPi / 2 + 1e-15)) {
    c.fail("earth.latitude", fmt::format("must be between -90 and 90 deg, got {:g} deg", d.latitude * 180.0 / kPi));
  }
  d.latitude = std::clamp(d.latitude, -kPi / 2, kPi / 2);
  d.azimuth = c.required("earth.azimuth", e.azimuth);
  d.rotation = or_default(e.rotation, key("earth.rotation"));
  c.non_negative("earth.rotation", d.rotation, Dim::angular_rate);
  p.earth = d;
}

// After body, drag, launch and atmosphere: p.twist, from body.twist.
void derive_twist(const Checker& c, const BodyValues& b, Problem& p) {
  if (!b.twist) {
    if (b.twist_direction) c.fail("body.twist_direction", "only used with body.twist");
    return;
  }
  c.positive("body.twist", *b.twist, Dim::length);
  const std::string_view why = "required with body.twist (Miller's stability factor needs mass, diameter and length)";
  if (!b.mass && !b.weight) c.fail("body.mass", why);
  if (p.body.diameter == 0.0) c.fail("body.diameter", why);
  if (!b.length) c.fail("body.length", why);
  TwistDef t;
  t.length = *b.twist;
  const std::string dir = or_default(b.twist_direction, key("body.twist_direction"));
  if (dir == "left") t.right_hand = false;
  else if (dir != "right") c.fail("body.twist_direction", fmt::format("expected \"right\" or \"left\", got \"{}\"", dir));
  p.twist = t;
}

void derive_solver(const Checker& c, const SolverValues& v, Problem& p) {
  SolverDef& s = p.solver;
  const std::string m = or_default(v.method, key("solver.method"));
  if (m == "dopri5") s.method = Method::dopri5;
  else if (m == "dop853") s.method = Method::dop853;
  else if (m == "rk4") s.method = Method::rk4;
  else if (m == "euler") s.method = Method::euler;
  else c.fail("solver.method", fmt::format("expected \"dopri5\", \"dop853\", \"rk4\" or \"euler\", got \"{}\"", m));
  if (m != key("solver.method").init.word) s.force_numeric = true;  // another method than the default: no closed form
  s.rtol = or_default(v.rtol, key("solver.rtol"));
  c.positive("solver.rtol", s.rtol, Dim::none);
  // A relative error below a few units in the last place of a double cannot be met:
  // the step shrinks to min_step and the run fails at once (step_underflow, non_finite).
  if (s.rtol < kMinRtol) {
    c.fail("solver.rtol", fmt::format("{:g} is below what double precision can meet (at least {:g})", s.rtol, kMinRtol));
  }
  s.atol = or_default(v.atol, key("solver.atol"));
  c.positive("solver.atol", s.atol, Dim::none);
  s.dt = or_default(v.dt, key("solver.dt"));
  c.positive("solver.dt", s.dt, Dim::time);
  s.max_time = v.max_time.value_or(s.max_time);
  c.positive("solver.max_time", s.max_time, Dim::time);
  s.min_step = or_default(v.min_step, key("solver.min_step"));
  c.positive("solver.min_step", s.min_step, Dim::time);
  s.initial_step = or_default(v.initial_step, key("solver.initial_step"));
  c.non_negative("solver.initial_step", s.initial_step, Dim::time);
  s.max_steps = v.max_steps.value_or(s.max_steps);
  if (s.max_steps <= 0) c.fail("solver.max_steps", fmt::format("must be > 0, got {}", s.max_steps));
  s.force_numeric = v.numeric.value_or(s.force_numeric);
}

// The shooter's frames: a scenario with a sight (launch.zero or
// launch.sight_height written) or a target plane (target.distance) has no
// ground unless target.height is written; its run ends on the target plane,
// a range table's last row, or solver.max_time. Any other scenario has the
// impact plane at target.height (0: the ground).
void derive_target_plane(const Checker& c, const ScenarioValues& v, Problem& p) {
  const bool shooter = v.launch.zero || v.launch.sight_height || v.target_distance;
  p.target.ground = !shooter || v.target_height.has_value();
  if (!v.target_distance) return;
  c.positive("target.distance", *v.target_distance, Dim::length);
  p.target.distance = *v.target_distance;
  const double ahead = target_plane_downrange(p);
  if (!(ahead > 0.0)) {
    c.fail("target.distance", fmt::format("the target plane {} along the line of sight lies {} downrange of the "
                                          "launch point, not ahead of it (look angle and sight height)",
                                          c.show(*v.target_distance, Dim::length), c.show(ahead, Dim::length)));
  }
}

std::optional<LaunchCase> declared_case(const Checker& c, const std::optional<std::string>& name) {
  if (!name) return std::nullopt;
  for (LaunchCase lc : {LaunchCase::same_level, LaunchCase::target_higher, LaunchCase::target_lower, LaunchCase::dropped})
    if (to_string(lc) == *name) return lc;
  const std::string hint = closest(*name, {"same_level", "target_higher", "target_lower", "dropped"});
  c.fail("case", hint.empty() ? fmt::format("unknown case \"{}\"", *name)
                              : fmt::format("unknown case \"{}\" (did you mean \"{}\"?)", *name, hint));
}

// Values the user gave that the flight cannot feel: a warning each, so a
// setting with no effect is never silent.
void note_inert_settings(const ScenarioValues& v, Scenario& s) {
  const Problem& p = s.problem;
  const auto note = [&](std::string_view path, std::string_view why) {
    s.warnings.push_back(fmt::format("{}: {}", join_path(v.prefix, path), why));
  };
  if (!p.has_air_forces()) {
    bool wind = p.wind.velocity != Vec3::Zero();
    for (const WindLayer& l : p.wind.layers) wind = wind || l.velocity != Vec3::Zero();
    for (const WindSegment& g : p.wind.segments) wind = wind || g.velocity != Vec3::Zero();
    if (wind) note("wind", "has no effect without drag or spin (nothing in the scenario feels the air)");
    if (v.atmosphere.present) note("atmosphere", "has no effect without drag or spin");
  }
  if (p.twist && !p.drag) note("body.twist", "has no effect without drag (spin drift is an aerodynamic effect)");
  if (const auto sg = stability_factor(p); sg && *sg < 1.0) {
    note("body.twist", fmt::format("stability factor {:.3g} < 1 at the muzzle: the bullet may tumble, and the spin "
                                   "drift estimate assumes it does not", *sg));
  }
  if (p.earth && !p.has_coriolis()) note("earth", "has no effect with rotation 0");
  if (p.rocket && p.rocket->track_spent_stages && p.rocket->stages.size() < 2) {
    note("rocket.track_spent_stages", "has no effect: a rocket of one stage drops nothing");
  }
  if (!p.wind.segments.empty() && std::isinf(p.wind.segments.back().until) && (v.wind.velocity || v.wind.speed)) {
    note(v.wind.velocity ? "wind.velocity" : "wind.speed",
         "has no effect: the last of wind.segments runs to the end of the flight");
  }
  const bool fixed = p.solver.method == Method::rk4 || p.solver.method == Method::euler;
  if (fixed) {
    for (const auto& [key, given] : {std::pair{"rtol", v.solver.rtol.has_value()}, {"atol", v.solver.atol.has_value()},
                                     {"min_step", v.solver.min_step.has_value()},
                                     {"initial_step", v.solver.initial_step.has_value()}}) {
      if (given) note(fmt::format("solver.{}", key), "only used by the adaptive methods (dopri5, dop853)");
    }
  } else if (v.solver.dt) {
    note("solver.dt", "only used by the fixed-step methods (rk4, euler)");
  }
}

}  // namespace

Scenario derive(const ScenarioValues& v) {
  const Checker c{v.prefix, v.units};
  Scenario s;
  s.units = v.units;
  s.source = v.source;
  s.index = v.index;
  s.name = v.name.value_or(fmt::format("scenario{}", v.index + 1));
  Problem& p = s.problem;
  s.has_mass = v.body.mass || v.body.weight || v.rocket.initial_mass;
  p.gravity = or_default(v.gravity, key("gravity"), v.units);
  c.positive("gravity", p.gravity, Dim::acceleration);
  if (v.drag.present) p.drag = derive_drag(c, v.drag);
  const bool rocket_gives_mass = v.rocket.present && v.rocket.initial_mass.has_value();
  // A bare ballistic coefficient fixes the drag's deceleration: no body needed.
  const bool bare_bc = p.drag && std::holds_alternative<StandardDrag>(p.drag->model) && v.drag.bc.has_value();
  derive_body(c, v.body, p, ((p.drag.has_value() && !bare_bc) || v.spin.present) && !rocket_gives_mass);
  if (p.drag && std::holds_alternative<QuadraticDrag>(p.drag->model) && p.body.area == 0.0) {
    c.fail("body", "quadratic drag needs a size: diameter, radius or area");
  }
  finish_standard_drag(c, v.body, p);
  derive_spin(c, v.spin, p);
  derive_launch(c, v.launch, p, v.rocket.present);
  if (v.target_present) {
    p.target.height = or_default(v.target_height, key("target.height"));
    c.non_negative("target.height", p.target.height, Dim::length);
  }
  derive_target_plane(c, v, p);
  derive_rocket(c, v, p);
  derive_mass_rate(c, v, p);
  derive_recovery(c, v, s);
  derive_atmosphere(c, v.atmosphere, p, v.units);
  derive_wind(c, v.wind, p);
  derive_earth(c, v.earth, p);
  derive_twist(c, v.body, p);
  derive_solver(c, v.solver, p);
  if (v.output_present) {
    s.interval = v.output_interval.value_or(0.0);
    c.positive("output.interval", s.interval, Dim::time);
  }

  note_inert_settings(v, s);
  note_implausible(c, s);

  // Limits the user left out follow from the problem (traj/flight_time.hpp).
  s.explicit_max_time = v.solver.max_time.has_value();
  s.explicit_max_steps = v.solver.max_steps.has_value();
  if (!s.explicit_max_time) p.solver.max_time = default_max_time(p);
  if (!s.explicit_max_steps) p.solver.max_steps = default_max_steps(p);
  // A fixed step with no solver.max_steps: the default limit follows max_time / dt, so a
  // tiny dt would run without bound. Refused here, as output rows are (limits.hpp).
  const bool integrates = !closed_form_applies(p) || p.solver.force_numeric;
  if (!s.explicit_max_steps && integrates && (p.solver.method == Method::rk4 || p.solver.method == Method::euler)) {
    const double steps = p.solver.max_time / p.solver.dt;
    if (!(steps <= kMaxFixedSteps)) {
      c.fail("solver.dt", fmt::format("{} gives about {:.3g} steps over solver.max_time {}, more than the limit of {:g}; "
                                      "raise solver.dt, lower solver.max_time, or set solver.max_steps",
                                      c.show(p.solver.dt, Dim::time), steps, c.show(p.solver.max_time, Dim::time),
                                      kMaxFixedSteps));
    }
  }

  // A zero: the bore along the line of sight, until the zero is solved on this scenario
  // (scenario_zero.hpp). derive() calls no solver.
  if (v.launch.zero) return s;

  s.launch_case = classify(p);
  if (const auto declared = declared_case(c, v.declared_case)) {
    const bool ok = *declared == s.launch_case ||
                    (*declared == LaunchCase::target_lower && s.launch_case == LaunchCase::dropped);
    if (!ok) {
      c.fail("case", fmt::format("\"{}\" contradicts launch.height {} and target.height {} ({})", to_string(*declared),
                                 c.show(p.launch.position.y(), Dim::length), c.show(p.target.height, Dim::length),
                                 to_string(s.launch_case)));
    }
    if (*declared == LaunchCase::dropped && p.launch.velocity.y() != 0.0) {
      c.fail("case", "\"dropped\" needs a horizontal launch (angle 0)");
    }
  }
  return s;
}

}  // namespace traj::io::detail
