#include "traj/io/units.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "traj/io/error.hpp"

namespace traj::io {

namespace {

constexpr double kFt = 0.3048;
constexpr double kIn = 0.0254;
constexpr double kSlug = 14.593902937206364;  // kg
constexpr double kLbf = 4.4482216152605;      // N
constexpr double kLbm = 0.45359237;           // kg
constexpr double kPi = std::numbers::pi;
constexpr double kInHg = 3386.389;             // Pa, inch of mercury (conventional, at 0 degC)
constexpr double kPsi = kLbf / (kIn * kIn);    // Pa
constexpr double kZeroC = 273.15;              // K
constexpr double kZeroF = 459.67 * 5.0 / 9.0;  // K, 0 degF = 255.372 K

struct Unit {
  std::string_view name;
  Dim dim;
  double to_si;
  double offset = 0.0;  // si = value * to_si + offset (temperatures only)
};

// Every unit a scenario string may name. Spellings are exact (case matters: "N", "Pa").
constexpr std::array kUnits{
    Unit{"m", Dim::length, 1.0}, Unit{"cm", Dim::length, 0.01}, Unit{"mm", Dim::length, 0.001},
    Unit{"km", Dim::length, 1000.0}, Unit{"ft", Dim::length, kFt}, Unit{"in", Dim::length, kIn},
    Unit{"yd", Dim::length, 0.9144}, Unit{"mi", Dim::length, 1609.344},
    Unit{"s", Dim::time, 1.0}, Unit{"ms", Dim::time, 0.001}, Unit{"min", Dim::time, 60.0},
    Unit{"h", Dim::time, 3600.0},
    Unit{"kg", Dim::mass, 1.0}, Unit{"g", Dim::mass, 0.001}, Unit{"slug", Dim::mass, kSlug},
    Unit{"lbm", Dim::mass, kLbm}, Unit{"oz", Dim::mass, kLbm / 16.0}, Unit{"gr", Dim::mass, kLbm / 7000.0},
    Unit{"N", Dim::force, 1.0}, Unit{"kN", Dim::force, 1000.0}, Unit{"lb", Dim::force, kLbf},
    Unit{"lbf", Dim::force, kLbf}, Unit{"ozf", Dim::force, kLbf / 16.0},
    Unit{"m/s", Dim::speed, 1.0}, Unit{"km/h", Dim::speed, 1.0 / 3.6}, Unit{"kph", Dim::speed, 1.0 / 3.6},
    Unit{"ft/s", Dim::speed, kFt}, Unit{"fps", Dim::speed, kFt}, Unit{"mph", Dim::speed, 0.44704},
    Unit{"kn", Dim::speed, 1852.0 / 3600.0}, Unit{"knots", Dim::speed, 1852.0 / 3600.0},
    Unit{"m/s^2", Dim::acceleration, 1.0}, Unit{"m/s2", Dim::acceleration, 1.0},
    Unit{"ft/s^2", Dim::acceleration, kFt}, Unit{"ft/s2", Dim::acceleration, kFt},
    Unit{"deg", Dim::angle, kPi / 180.0}, Unit{"rad", Dim::angle, 1.0},
    Unit{"rad/s", Dim::angular_rate, 1.0}, Unit{"rpm", Dim::angular_rate, 2.0 * kPi / 60.0},
    Unit{"rps", Dim::angular_rate, 2.0 * kPi}, Unit{"deg/s", Dim::angular_rate, kPi / 180.0},
    Unit{"kg/m^3", Dim::density, 1.0}, Unit{"kg/m3", Dim::density, 1.0}, Unit{"g/cm^3", Dim::density, 1000.0},
    Unit{"slug/ft^3", Dim::density, kSlug / (kFt * kFt * kFt)},
    Unit{"slug/ft3", Dim::density, kSlug / (kFt * kFt * kFt)},
    Unit{"lbm/ft^3", Dim::density, kLbm / (kFt * kFt * kFt)},
    Unit{"m^2", Dim::area, 1.0}, Unit{"m2", Dim::area, 1.0}, Unit{"cm^2", Dim::area, 1e-4},
    Unit{"cm2", Dim::area, 1e-4}, Unit{"mm^2", Dim::area, 1e-6}, Unit{"mm2", Dim::area, 1e-6},
    Unit{"ft^2", Dim::area, kFt * kFt}, Unit{"ft2", Dim::area, kFt * kFt}, Unit{"in^2", Dim::area, kIn * kIn},
    Unit{"in2", Dim::area, kIn * kIn},
    Unit{"m^2/s", Dim::kinematic_viscosity, 1.0}, Unit{"m2/s", Dim::kinematic_viscosity, 1.0},
    Unit{"ft^2/s", Dim::kinematic_viscosity, kFt * kFt}, Unit{"ft2/s", Dim::kinematic_viscosity, kFt * kFt},
    Unit{"cSt", Dim::kinematic_viscosity, 1e-6},
    Unit{"Pa*s", Dim::dynamic_viscosity, 1.0}, Unit{"Pa.s", Dim::dynamic_viscosity, 1.0},
    Unit{"N*s/m^2", Dim::dynamic_viscosity, 1.0}, Unit{"cP", Dim::dynamic_viscosity, 1e-3},
    Unit{"lb*s/ft^2", Dim::dynamic_viscosity, kLbf / (kFt * kFt)},
    Unit{"slug/(ft*s)", Dim::dynamic_viscosity, kSlug / kFt},
    Unit{"kg/s", Dim::mass_rate, 1.0}, Unit{"g/s", Dim::mass_rate, 0.001},
    Unit{"slug/s", Dim::mass_rate, kSlug}, Unit{"lbm/s", Dim::mass_rate, kLbm},
    Unit{"N*s", Dim::impulse, 1.0}, Unit{"Ns", Dim::impulse, 1.0}, Unit{"lb*s", Dim::impulse, kLbf},
    Unit{"K", Dim::temperature_delta, 1.0}, Unit{"degC", Dim::temperature_delta, 1.0},
    Unit{"°C", Dim::temperature_delta, 1.0}, Unit{"degF", Dim::temperature_delta, 5.0 / 9.0},
    Unit{"°F", Dim::temperature_delta, 5.0 / 9.0},
    Unit{"K", Dim::temperature, 1.0}, Unit{"degC", Dim::temperature, 1.0, kZeroC},
    Unit{"°C", Dim::temperature, 1.0, kZeroC}, Unit{"degF", Dim::temperature, 5.0 / 9.0, kZeroF},
    Unit{"°F", Dim::temperature, 5.0 / 9.0, kZeroF},
    Unit{"Pa", Dim::pressure, 1.0}, Unit{"hPa", Dim::pressure, 100.0}, Unit{"kPa", Dim::pressure, 1000.0},
    Unit{"mbar", Dim::pressure, 100.0}, Unit{"bar", Dim::pressure, 1e5}, Unit{"atm", Dim::pressure, 101325.0},
    Unit{"inHg", Dim::pressure, kInHg}, Unit{"mmHg", Dim::pressure, 133.322387415},
    Unit{"psi", Dim::pressure, kPsi}, Unit{"lb/in^2", Dim::pressure, kPsi},
    Unit{"%", Dim::fraction, 0.01},
    Unit{"lb/in^2", Dim::areal_density, kLbm / (kIn * kIn)}, Unit{"lb/in2", Dim::areal_density, kLbm / (kIn * kIn)},
    Unit{"lbm/in^2", Dim::areal_density, kLbm / (kIn * kIn)}, Unit{"kg/m^2", Dim::areal_density, 1.0},
    Unit{"kg/m2", Dim::areal_density, 1.0}, Unit{"g/cm^2", Dim::areal_density, 10.0},
};

struct SystemUnits {
  Dim dim;
  std::string_view si, english;
  double english_to_si;
  double si_offset = 0.0, english_offset = 0.0;  // si = value * factor + offset (temperatures only)
};
constexpr std::array kSystem{
    SystemUnits{Dim::none, "", "", 1.0},
    SystemUnits{Dim::length, "m", "ft", kFt},
    SystemUnits{Dim::time, "s", "s", 1.0},
    SystemUnits{Dim::mass, "kg", "slug", kSlug},
    SystemUnits{Dim::force, "N", "lb", kLbf},
    SystemUnits{Dim::speed, "m/s", "ft/s", kFt},
    SystemUnits{Dim::acceleration, "m/s^2", "ft/s^2", kFt},
    SystemUnits{Dim::angle, "deg", "deg", kPi / 180.0},
    SystemUnits{Dim::angular_rate, "rad/s", "rad/s", 1.0},
    SystemUnits{Dim::density, "kg/m^3", "slug/ft^3", kSlug / (kFt * kFt * kFt)},
    SystemUnits{Dim::area, "m^2", "ft^2", kFt * kFt},
    SystemUnits{Dim::kinematic_viscosity, "m^2/s", "ft^2/s", kFt * kFt},
    SystemUnits{Dim::dynamic_viscosity, "Pa*s", "lb*s/ft^2", kLbf / (kFt * kFt)},
    SystemUnits{Dim::mass_rate, "kg/s", "slug/s", kSlug},
    SystemUnits{Dim::impulse, "N*s", "lb*s", kLbf},
    SystemUnits{Dim::temperature_delta, "K", "K", 1.0},
    SystemUnits{Dim::temperature, "degC", "degF", 5.0 / 9.0, kZeroC, kZeroF},
    SystemUnits{Dim::pressure, "Pa", "inHg", kInHg},
    SystemUnits{Dim::fraction, "", "", 1.0},
    // Ballistic coefficients are lb/in^2 in both systems (the universal convention).
    SystemUnits{Dim::areal_density, "lb/in^2", "lb/in^2", kLbm / (kIn * kIn)},
};
static_assert(kSystem.size() == static_cast<std::size_t>(Dim::areal_density) + 1, "one row per Dim, in order");

// "a length", "an angle".
std::string with_article(std::string_view noun) {
  return fmt::format("{} {}", std::string_view("aeiou").find(noun.front()) == std::string_view::npos ? "a" : "an", noun);
}

const SystemUnits& system_units(Dim d) { return kSystem[static_cast<std::size_t>(d)]; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string_view to_string(UnitSystem u) { return u == UnitSystem::si ? "si" : "english"; }

std::string_view dim_name(Dim d) {
  switch (d) {
    case Dim::none: return "dimensionless";
    case Dim::length: return "length";
    case Dim::time: return "time";
    case Dim::mass: return "mass";
    case Dim::force: return "force";
    case Dim::speed: return "speed";
    case Dim::acceleration: return "acceleration";
    case Dim::angle: return "angle";
    case Dim::angular_rate: return "angular rate";
    case Dim::density: return "density";
    case Dim::area: return "area";
    case Dim::kinematic_viscosity: return "kinematic viscosity";
    case Dim::dynamic_viscosity: return "dynamic viscosity";
    case Dim::mass_rate: return "mass rate";
    case Dim::impulse: return "impulse";
    case Dim::temperature_delta: return "temperature difference";
    case Dim::temperature: return "temperature";
    case Dim::pressure: return "pressure";
    case Dim::fraction: return "fraction";
    case Dim::areal_density: return "ballistic coefficient";
  }
  return "?";
}

double system_factor(Dim d, UnitSystem u) {
  const SystemUnits& s = system_units(d);
  // Bare angles are degrees, and bare ballistic coefficients lb/in^2, in both systems.
  if (d == Dim::angle || d == Dim::areal_density) return s.english_to_si;
  return u == UnitSystem::si ? 1.0 : s.english_to_si;
}

double system_offset(Dim d, UnitSystem u) {
  const SystemUnits& s = system_units(d);
  return u == UnitSystem::si ? s.si_offset : s.english_offset;
}

std::string_view unit_symbol(Dim d, UnitSystem u) {
  const SystemUnits& s = system_units(d);
  return u == UnitSystem::si ? s.si : s.english;
}

std::optional<QuantityText> split_quantity(std::string_view text) {
  const std::string_view t = trim(text);
  double value = 0.0;
  const char* begin = t.data();
  const char* end = t.data() + t.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ec != std::errc() || ptr == begin) return std::nullopt;
  return QuantityText{value, std::string_view(begin, static_cast<std::size_t>(ptr - begin)),
                      trim(std::string_view(ptr, static_cast<std::size_t>(end - ptr)))};
}

double parse_quantity(std::string_view text, Dim d, UnitSystem system, std::string_view path) {
  const std::optional<QuantityText> q = split_quantity(text);
  if (!q) {
    throw InputError(fmt::format("{}: expected a number with a unit (e.g. \"12 {}\"), got \"{}\"", path,
                                 d == Dim::fraction ? "%" : unit_symbol(d, UnitSystem::si), text));
  }
  const double value = q->number;
  if (!std::isfinite(value)) throw InputError(fmt::format("{}: must be finite, got \"{}\"", path, text));
  const std::string_view unit = q->unit;
  auto in_range = [&](double si) {  // "1e308" slug overflows on the way to kg
    if (!std::isfinite(si)) throw InputError(fmt::format("{}: value out of range, got \"{}\"", path, text));
    return si;
  };
  if (unit.empty()) return in_range(to_si(value, d, system));
  // A spelling may name units of several dimensions ("K": a temperature and a
  // temperature difference; "lb/in^2": a pressure and a ballistic coefficient).
  const Unit* other = nullptr;
  for (const Unit& u : kUnits) {
    if (u.name != unit) continue;
    if (u.dim == d) return in_range(value * u.to_si + u.offset);
    if (!other) other = &u;
  }
  if (d == Dim::fraction) {
    throw InputError(fmt::format("{}: expected a fraction (0.5) or a percentage (\"50 %\"), got \"{}\"", path, text));
  }
  if (other && d == Dim::none) {
    throw InputError(fmt::format("{}: unit \"{}\" is {}, expected a bare number (dimensionless)", path, unit,
                                 with_article(dim_name(other->dim))));
  }
  if (other) {
    throw InputError(fmt::format("{}: unit \"{}\" is {}, expected {} (e.g. {})", path, unit,
                                 with_article(dim_name(other->dim)), with_article(dim_name(d)),
                                 unit_symbol(d, UnitSystem::si)));
  }
  throw InputError(fmt::format("{}: unknown unit \"{}\" for a {} (try {} or {})", path, unit, dim_name(d),
                               unit_symbol(d, UnitSystem::si), unit_symbol(d, UnitSystem::english)));
}

GivenQuantity parse_given(std::string_view text, Dim d, UnitSystem u, std::string_view path) {
  GivenQuantity g;
  g.si = parse_quantity(text, d, u, path);
  const std::optional<QuantityText> q = split_quantity(text);
  if (q && !q->unit.empty()) {
    g.unit = std::string(q->unit);
    g.per_unit = parse_quantity(fmt::format("1 {}", q->unit), d, u, path);
  } else {
    g.unit = std::string(unit_symbol(d, u));
    g.per_unit = system_factor(d, u);
  }
  return g;
}

}  // namespace traj::io
