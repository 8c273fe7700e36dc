#include "traj/io/range_table.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "column_list.hpp"
#include "fields.hpp"
#include "traj/io/columns.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"
#include "traj/spin_drift.hpp"

namespace traj::io {

namespace {

constexpr double kMoaPerRad = 180.0 * 60.0 / std::numbers::pi;  // true minutes of angle
constexpr double kMilPerRad = 1000.0;                            // milliradians
constexpr double kInch = 0.0254, kCm = 0.01;                     // m

using detail::Field;
using detail::FieldValue;

// A row of the table, in the scenario's unit system `u`, x in `x`'s unit.
// Without a row it names the units only (the header, the "columns" object).
struct RangeView {
  const RangeRow* row;
  UnitSystem u;
  const TableDistance& x;
  const RangeRow& r() const { return *row; }
};

std::string_view small_length(UnitSystem u) { return u == UnitSystem::english ? "in" : "cm"; }
double in_small(double m, UnitSystem u) { return m / (u == UnitSystem::english ? kInch : kCm); }
std::string_view small_length_of(const RangeView& v) { return small_length(v.u); }

// To add a column: one row (after the ones a user may have picked by number, so at the end).
const Field<RangeView> kColumns[] = {
    {.name = "x",
     .get = [](const RangeView& v) -> FieldValue { return v.r().distance / v.x.per_unit; },
     .unit_of = [](const RangeView& v) -> std::string_view { return v.x.unit; }},
    {.name = "t", .dim = Dim::time, .get = [](const RangeView& v) -> FieldValue { return v.r().t; }},
    {.name = "y", .dim = Dim::length, .get = [](const RangeView& v) -> FieldValue { return position(v.r().x).y(); }},
    {.name = "z", .dim = Dim::length, .get = [](const RangeView& v) -> FieldValue { return v.r().lateral; }},
    {.name = "speed", .dim = Dim::speed, .get = [](const RangeView& v) -> FieldValue { return v.r().speed; }},
    {.name = "mach", .get = [](const RangeView& v) -> FieldValue { return v.r().mach; }},
    {.name = "drop",
     .get = [](const RangeView& v) -> FieldValue { return in_small(v.r().drop, v.u); },
     .unit_of = small_length_of},
    {.name = "drop_moa", .get = [](const RangeView& v) -> FieldValue { return v.r().drop_angle * kMoaPerRad; }, .unit = "MOA"},
    {.name = "drop_mil", .get = [](const RangeView& v) -> FieldValue { return v.r().drop_angle * kMilPerRad; }, .unit = "mil"},
    {.name = "windage",
     .get = [](const RangeView& v) -> FieldValue { return in_small(v.r().windage, v.u); },
     .unit_of = small_length_of},
    {.name = "windage_moa",
     .get = [](const RangeView& v) -> FieldValue { return v.r().windage_angle * kMoaPerRad; },
     .unit = "MOA"},
    {.name = "windage_mil",
     .get = [](const RangeView& v) -> FieldValue { return v.r().windage_angle * kMilPerRad; },
     .unit = "mil"},
    // J, or ft*lbf: J / (lbf in N) / (ft in m).
    {.name = "energy",
     .get = [](const RangeView& v) -> FieldValue {
       return from_si(from_si(v.r().energy, Dim::force, v.u), Dim::length, v.u);
     },
     .unit_of = [](const RangeView& v) -> std::string_view { return v.u == UnitSystem::english ? "ft*lbf" : "J"; }},
    {.name = "angle_deg",
     .get = [](const RangeView& v) -> FieldValue { return v.r().path_angle * 180.0 / std::numbers::pi; },
     .unit = "deg"},
    // Litz's spin drift at the row's time, in the unit of windage (not included in it): only with a
    // twist (and drag), so a table without one keeps its columns (range_table_columns).
    {.name = "spin_drift",
     .get = [](const RangeView& v) -> FieldValue {
       return in_small(v.r().spin_drift.value_or(std::numeric_limits<double>::quiet_NaN()), v.u);
     },
     .unit_of = small_length_of},
};
constexpr std::size_t kSpinDrift = std::size(kColumns) - 1;

}  // namespace

TableDistance parse_table_distance(std::string_view text, const Scenario& s, std::string_view option) {
  TableDistance d;
  d.si = parse_quantity(text, Dim::length, s.units, option);
  if (!(d.si > 0.0)) {
    throw InputError(fmt::format("{}: must be > 0 {}, got {}", option, unit_symbol(Dim::length, s.units), text));
  }
  const std::optional<QuantityText> q = split_quantity(text);
  if (q && !q->unit.empty()) {
    d.unit = std::string(q->unit);
    d.per_unit = parse_quantity(fmt::format("1 {}", q->unit), Dim::length, s.units, option);
  } else {
    d.unit = std::string(unit_symbol(Dim::length, s.units));
    d.per_unit = system_factor(Dim::length, s.units);
  }
  return d;
}

TableColumns range_table_columns(const Scenario& s, std::string_view list) {
  TableColumns all(kSpinDrift);
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  if (stability_factor(s.problem)) all.push_back(kSpinDrift);
  if (list.empty()) return all;
  std::string names;
  for (std::size_t i : all) names += fmt::format("{}{}", names.empty() ? "" : ",", kColumns[i].name);
  return detail::pick_columns<std::size_t>(list, names, [&](std::string_view name) {
    const auto it = std::find_if(all.begin(), all.end(), [&](std::size_t i) { return kColumns[i].name == name; });
    if (it == all.end()) {
      const char* why =
          name == kColumns[kSpinDrift].name ? "not in this table (it needs body.twist and drag)" : "unknown column";
      throw InputError(fmt::format("--columns: \"{}\": {}; available: {}", one_line(name), why, names));
    }
    return *it;
  });
}

std::string range_table_csv_header(const Scenario& s, const TableColumns& c, const TableDistance& x_unit, bool units) {
  const RangeView names{nullptr, s.units, x_unit};
  std::string h;
  detail::append_csv_names<RangeView>(h, kColumns, c, units ? std::optional(s.units) : std::nullopt, &names);
  return h + '\n';
}

void append_range_table_csv_row(std::string& out, const Scenario& s, const TableColumns& c,
                                const TableDistance& x_unit, const RangeRow& r) {
  detail::append_csv_row<RangeView>(out, kColumns, c, RangeView{&r, s.units, x_unit}, s.units);
}

void append_range_table_json(std::string& out, const Scenario& s, const TableColumns& c, const TableDistance& x_unit,
                             const Summary& sum, const std::vector<RangeRow>& rows) {
  const RangeView names{nullptr, s.units, x_unit};
  JsonWriter j(out);
  j.begin_object().field("name", s.name).field("units", to_string(s.units)).field("status", to_string(sum.status));
  j.key("columns").begin_object();
  for (std::size_t i : c) j.field(kColumns[i].name, detail::field_unit(kColumns[i], s.units, &names));
  j.end_object().key("table").begin_array();
  for (const RangeRow& r : rows) detail::write_json_object<RangeView>(j, kColumns, c, RangeView{&r, s.units, x_unit}, s.units);
  j.end_array().end_object();
  out += '\n';
}

}  // namespace traj::io
