#pragma once
// Field rows of a point measured against the shooter's line of sight
// (traj::SightPoint), shared by every record that prints one: a range
// table's row (range_table.cpp) and the summary's target (summary_record.cpp).
// Drop, windage and spin drift in inches (English) or centimetres (SI), as
// shooters give them; their angles in MOA and mil.
#include <array>
#include <cstddef>
#include <limits>
#include <numbers>
#include <string_view>

#include "fields.hpp"
#include "traj/result.hpp"

namespace traj::io::detail {

inline constexpr double kMoaPerRad = 180.0 * 60.0 / std::numbers::pi;  // true minutes of angle
inline constexpr double kMilPerRad = 1000.0;                            // milliradians

// The small length of a unit system: in (English) or cm (SI).
inline std::string_view small_length(UnitSystem u) { return u == UnitSystem::english ? "in" : "cm"; }
inline double in_small(double m, UnitSystem u) { return m / (u == UnitSystem::english ? 0.0254 : 0.01); }
inline std::string_view energy_unit(UnitSystem u) { return u == UnitSystem::english ? "ft*lbf" : "J"; }

// The figures of the point `At(r)` of a record in unit system `Units(r)`;
// `Mass(r)`: whether the scenario gives a mass (energy is left out without one).
template <class R, const SightPoint& (*At)(const R&), UnitSystem (*Units)(const R&), bool (*Mass)(const R&)>
struct Sight {
  static FieldValue drop(const R& r) { return in_small(At(r).drop, Units(r)); }
  static FieldValue drop_moa(const R& r) { return At(r).drop_angle * kMoaPerRad; }
  static FieldValue drop_mil(const R& r) { return At(r).drop_angle * kMilPerRad; }
  static FieldValue windage(const R& r) { return in_small(At(r).windage, Units(r)); }
  static FieldValue windage_moa(const R& r) { return At(r).windage_angle * kMoaPerRad; }
  static FieldValue windage_mil(const R& r) { return At(r).windage_angle * kMilPerRad; }
  // J, or ft*lbf: J / (lbf in N) / (ft in m).
  static FieldValue energy(const R& r) {
    if (!Mass(r)) return Omitted{};
    return from_si(from_si(At(r).energy, Dim::force, Units(r)), Dim::length, Units(r));
  }
  static FieldValue angle_deg(const R& r) { return At(r).path_angle * 180.0 / std::numbers::pi; }
  static FieldValue spin_drift(const R& r) {
    if (!At(r).spin_drift) return Omitted{};
    return in_small(*At(r).spin_drift, Units(r));
  }
};

// {drop, drop_moa, drop_mil, windage, windage_moa, windage_mil, energy, angle_deg (the
// flight-path angle above the horizontal), spin_drift}: the one list behind a
// range table's columns and the summary's target.
enum class SightField : std::size_t { drop, drop_moa, drop_mil, windage, windage_moa, windage_mil, energy, angle_deg, spin_drift };
template <class R, const SightPoint& (*At)(const R&), UnitSystem (*Units)(const R&), bool (*Mass)(const R&)>
constexpr std::array<Field<R>, 9> sight_fields() {
  using S = Sight<R, At, Units, Mass>;
  return {{
      {.name = "drop", .get = S::drop, .unit_in = small_length},
      {.name = "drop_moa", .get = S::drop_moa, .unit = "MOA"},
      {.name = "drop_mil", .get = S::drop_mil, .unit = "mil"},
      {.name = "windage", .get = S::windage, .unit_in = small_length},
      {.name = "windage_moa", .get = S::windage_moa, .unit = "MOA"},
      {.name = "windage_mil", .get = S::windage_mil, .unit = "mil"},
      {.name = "energy", .get = S::energy, .unit_in = energy_unit},
      {.name = "angle_deg", .get = S::angle_deg, .unit = "deg"},
      // Litz's spin drift at the point's time, in the unit of windage (not included in it):
      // only with a twist (and drag).
      {.name = "spin_drift", .get = S::spin_drift, .unit_in = small_length},
  }};
}

}  // namespace traj::io::detail
