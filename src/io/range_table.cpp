#include "traj/io/range_table.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "column_list.hpp"
#include "fields.hpp"
#include "sight_fields.hpp"
#include "traj/io/columns.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"
#include "traj/spin_drift.hpp"

namespace traj::io {

namespace {

using detail::Field;
using detail::FieldValue;

// A row of the table, in the scenario's unit system `u`, range and x in `x`'s
// unit; `mass`: the scenario gives one. Without a row it names the units only
// (the header, the "columns" object).
struct RangeView {
  const RangeRow* row;
  UnitSystem u;
  const TableDistance& x;
  bool mass = true;
  const RangeRow& r() const { return *row; }
};
const SightPoint& point_of(const RangeView& v) { return *v.row; }
UnitSystem units_of(const RangeView& v) { return v.u; }
bool mass_of(const RangeView& v) { return v.mass; }
std::string_view x_unit_of(const RangeView& v) { return v.x.unit; }

constexpr auto kSight = detail::sight_fields<RangeView, point_of, units_of, mass_of>();
constexpr Field<RangeView> sight(detail::SightField f) { return kSight[static_cast<std::size_t>(f)]; }
using detail::SightField;

// To add a column: one row. The optional ones (energy: a mass; spin_drift: a twist) are left out
// of a table that cannot have them (range_table_columns).
constexpr Field<RangeView> kColumns[] = {
    // The row's range along the line of sight (k * every), and its horizontal distance downrange.
    {.name = "range", .get = [](const RangeView& v) -> FieldValue { return v.r().distance / v.x.per_unit; }, .unit_of = x_unit_of},
    {.name = "x", .get = [](const RangeView& v) -> FieldValue { return v.r().horizontal / v.x.per_unit; }, .unit_of = x_unit_of},
    {.name = "t", .dim = Dim::time, .get = [](const RangeView& v) -> FieldValue { return v.r().t; }},
    {.name = "y", .dim = Dim::length, .get = [](const RangeView& v) -> FieldValue { return position(v.r().x).y(); }},
    {.name = "z", .dim = Dim::length, .get = [](const RangeView& v) -> FieldValue { return v.r().lateral; }},
    {.name = "speed", .dim = Dim::speed, .get = [](const RangeView& v) -> FieldValue { return v.r().speed; }},
    {.name = "mach", .get = [](const RangeView& v) -> FieldValue { return v.r().mach; }},
    sight(SightField::drop),
    sight(SightField::drop_moa),
    sight(SightField::drop_mil),
    sight(SightField::windage),
    sight(SightField::windage_moa),
    sight(SightField::windage_mil),
    sight(SightField::energy),
    sight(SightField::angle_deg),
    sight(SightField::spin_drift),
};
constexpr std::size_t kEnergy = 13, kSpinDrift = std::size(kColumns) - 1;
static_assert(kColumns[kEnergy].name == "energy" && kColumns[kSpinDrift].name == "spin_drift");

}  // namespace

TableDistance parse_table_distance(std::string_view text, const Scenario& s, std::string_view option) {
  const TableDistance d = parse_given(text, Dim::length, s.units, option);
  if (!(d.si > 0.0)) {
    throw InputError(fmt::format("{}: must be > 0 {}, got {}", option, unit_symbol(Dim::length, s.units), text));
  }
  return d;
}

TableColumns range_table_columns(const Scenario& s, std::string_view list) {
  TableColumns all;
  for (std::size_t i = 0; i < kSpinDrift; ++i)
    if (i != kEnergy || s.has_mass) all.push_back(i);
  if (stability_factor(s.problem)) all.push_back(kSpinDrift);
  if (list.empty()) return all;
  std::string names;
  for (std::size_t i : all) names += fmt::format("{}{}", names.empty() ? "" : ",", kColumns[i].name);
  return detail::pick_columns<std::size_t>(list, names, [&](std::string_view name) {
    const auto it = std::find_if(all.begin(), all.end(), [&](std::size_t i) { return kColumns[i].name == name; });
    if (it == all.end()) {
      const char* why = name == kColumns[kSpinDrift].name ? "not in this table (it needs body.twist and drag)"
                        : name == kColumns[kEnergy].name  ? "not in this table (it needs body.mass or body.weight)"
                                                          : "unknown column";
      throw InputError(fmt::format("--columns: \"{}\": {}; available: {}", one_line(name), why, names));
    }
    return *it;
  });
}

std::string range_table_csv_header(const Scenario& s, const TableColumns& c, const TableDistance& x_unit, bool units) {
  const RangeView names{nullptr, s.units, x_unit, s.has_mass};
  std::string h;
  detail::append_csv_names<RangeView>(h, kColumns, c, units ? std::optional(s.units) : std::nullopt, &names);
  return h + '\n';
}

void append_range_table_csv_row(std::string& out, const Scenario& s, const TableColumns& c,
                                const TableDistance& x_unit, const RangeRow& r) {
  detail::append_csv_row<RangeView>(out, kColumns, c, RangeView{&r, s.units, x_unit, s.has_mass}, s.units);
}

void append_range_table_json(std::string& out, const Scenario& s, const TableColumns& c, const TableDistance& x_unit,
                             const Summary& sum, const std::vector<RangeRow>& rows) {
  const RangeView names{nullptr, s.units, x_unit, s.has_mass};
  JsonWriter j(out);
  j.begin_object().field("name", s.name).field("units", to_string(s.units)).field("status", to_string(sum.status));
  j.key("columns").begin_object();
  for (std::size_t i : c) j.field(kColumns[i].name, detail::field_unit(kColumns[i], s.units, &names));
  j.end_object().key("table").begin_array();
  for (const RangeRow& r : rows) detail::write_json_object<RangeView>(j, kColumns, c, RangeView{&r, s.units, x_unit, s.has_mass}, s.units);
  j.end_array().end_object();
  out += '\n';
}

}  // namespace traj::io
