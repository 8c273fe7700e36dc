#pragma once
// Units at the edges: bare numbers in a scenario are in its unit system
// (SI or English, as the book uses both); strings carry an explicit unit.
// Everything becomes SI here, once, and is converted back only for output.
#include <optional>
#include <string>
#include <string_view>

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

enum class UnitSystem { si, english };
std::string_view to_string(UnitSystem u);

// Physical dimensions a scenario value may have.
enum class Dim {
  none,                 // dimensionless
  length,               // m | ft
  time,                 // s | s
  mass,                 // kg | slug
  force,                // N | lb
  speed,                // m/s | ft/s
  acceleration,         // m/s^2 | ft/s^2
  angle,                // bare numbers are degrees in both systems; SI inside is rad
  angular_rate,         // rad/s | rad/s
  density,              // kg/m^3 | slug/ft^3
  area,                 // m^2 | ft^2
  kinematic_viscosity,  // m^2/s | ft^2/s
  dynamic_viscosity,    // Pa*s | lb*s/ft^2
  mass_rate,            // kg/s | slug/s (also the linear-drag coefficient k)
  impulse,              // N*s | lb*s
  temperature_delta,    // K | K (also degC, degF)
  temperature,          // degC | degF (affine: SI inside is K)
  pressure,             // Pa | inHg
  fraction,             // 0..1 in both systems; "50 %" is 0.5
  areal_density,        // lb/in^2 in both systems (ballistic coefficients); SI inside is kg/m^2
};
std::string_view dim_name(Dim d);

// Factor from the unit system's unit of `d` to SI.
double system_factor(Dim d, UnitSystem u);
// Offset of the unit system's unit of `d` in SI: si = v * factor + offset.
// Zero for every dimension but temperature (0 degC = 273.15 K, 0 degF = 255.372 K).
double system_offset(Dim d, UnitSystem u);
// The unit system's unit of `d`, for messages and headers ("m/s", "ft").
std::string_view unit_symbol(Dim d, UnitSystem u);

inline double to_si(double v, Dim d, UnitSystem u) { return v * system_factor(d, u) + system_offset(d, u); }
inline double from_si(double v, Dim d, UnitSystem u) { return (v - system_offset(d, u)) / system_factor(d, u); }

// Parses "190 ft/s", "2.88in", "45 deg" as a quantity of dimension `d`; SI
// result. A string with no unit is in the unit system `u`. Throws InputError
// naming `path` for an unknown unit, a unit of another dimension, or a
// malformed or non-finite number.
double parse_quantity(std::string_view text, Dim d, UnitSystem u, std::string_view path);

// A quantity as the user wrote it on the command line, to be echoed in the
// unit written ("200 yd" echoes 200 yd, not 600 ft), or in the unit system's
// for a bare number. For dimensions without an offset (not temperature).
struct GivenQuantity {
  double si = 0.0;        // SI value
  std::string unit;       // "yd", "m", "ft": the unit written, or the unit system's
  double per_unit = 1.0;  // SI per `unit`
  double echo() const { return si / per_unit; }  // the value in `unit`
};
// parse_quantity, keeping the unit written. Throws as parse_quantity does.
GivenQuantity parse_given(std::string_view text, Dim d, UnitSystem u, std::string_view path);

// How parse_quantity reads `text`: "50 mph" is {50, "50", "mph"}, "0.5ms"
// {0.5, "0.5", "ms"}, "12" {12, "12", ""} (the number may be non-finite:
// "inf"). std::nullopt when `text` does not start with a number.
struct QuantityText {
  double number;
  std::string_view digits;  // the number as written, without a leading '+'
  std::string_view unit;    // "" for a bare number
};
std::optional<QuantityText> split_quantity(std::string_view text);

}  // namespace io
}  // namespace traj
