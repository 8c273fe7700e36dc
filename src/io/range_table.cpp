#include "traj/io/range_table.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "column_list.hpp"
#include "traj/io/columns.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"
#include "traj/spin_drift.hpp"

namespace traj::io {

namespace {

constexpr double kMoaPerRad = 180.0 * 60.0 / std::numbers::pi;  // true minutes of angle
constexpr double kMilPerRad = 1000.0;                            // milliradians
constexpr double kInch = 0.0254, kCm = 0.01;                     // m

// One column: its name, the unit it is printed in, and its value in that unit.
struct TableColumn {
  std::string_view name;
  std::string_view (*unit)(UnitSystem, const TableDistance&);
  double (*value)(const RangeRow&, UnitSystem, const TableDistance&);
};

std::string_view small_length(UnitSystem u) { return u == UnitSystem::english ? "in" : "cm"; }
double in_small(double m, UnitSystem u) { return m / (u == UnitSystem::english ? kInch : kCm); }

const std::array kColumns{
    TableColumn{"x", [](UnitSystem, const TableDistance& x) -> std::string_view { return x.unit; },
                [](const RangeRow& r, UnitSystem, const TableDistance& x) { return r.distance / x.per_unit; }},
    TableColumn{"t", [](UnitSystem, const TableDistance&) -> std::string_view { return "s"; },
                [](const RangeRow& r, UnitSystem, const TableDistance&) { return r.t; }},
    TableColumn{"y", [](UnitSystem u, const TableDistance&) { return unit_symbol(Dim::length, u); },
                [](const RangeRow& r, UnitSystem u, const TableDistance&) { return from_si(r.x[1], Dim::length, u); }},
    TableColumn{"z", [](UnitSystem u, const TableDistance&) { return unit_symbol(Dim::length, u); },
                [](const RangeRow& r, UnitSystem u, const TableDistance&) { return from_si(r.lateral, Dim::length, u); }},
    TableColumn{"speed", [](UnitSystem u, const TableDistance&) { return unit_symbol(Dim::speed, u); },
                [](const RangeRow& r, UnitSystem u, const TableDistance&) { return from_si(r.speed, Dim::speed, u); }},
    TableColumn{"mach", [](UnitSystem, const TableDistance&) -> std::string_view { return ""; },
                [](const RangeRow& r, UnitSystem, const TableDistance&) { return r.mach; }},
    TableColumn{"drop", [](UnitSystem u, const TableDistance&) { return small_length(u); },
                [](const RangeRow& r, UnitSystem u, const TableDistance&) { return in_small(r.drop, u); }},
    TableColumn{"drop_moa", [](UnitSystem, const TableDistance&) -> std::string_view { return "MOA"; },
                [](const RangeRow& r, UnitSystem, const TableDistance&) { return r.drop_angle * kMoaPerRad; }},
    TableColumn{"drop_mil", [](UnitSystem, const TableDistance&) -> std::string_view { return "mil"; },
                [](const RangeRow& r, UnitSystem, const TableDistance&) { return r.drop_angle * kMilPerRad; }},
    TableColumn{"windage", [](UnitSystem u, const TableDistance&) { return small_length(u); },
                [](const RangeRow& r, UnitSystem u, const TableDistance&) { return in_small(r.windage, u); }},
    TableColumn{"windage_moa", [](UnitSystem, const TableDistance&) -> std::string_view { return "MOA"; },
                [](const RangeRow& r, UnitSystem, const TableDistance&) { return r.windage_angle * kMoaPerRad; }},
    TableColumn{"windage_mil", [](UnitSystem, const TableDistance&) -> std::string_view { return "mil"; },
                [](const RangeRow& r, UnitSystem, const TableDistance&) { return r.windage_angle * kMilPerRad; }},
    // J, or ft*lbf: J / (lbf in N) / (ft in m).
    TableColumn{"energy",
                [](UnitSystem u, const TableDistance&) -> std::string_view { return u == UnitSystem::english ? "ft*lbf" : "J"; },
                [](const RangeRow& r, UnitSystem u, const TableDistance&) {
                  return from_si(from_si(r.energy, Dim::force, u), Dim::length, u);
                }},
    TableColumn{"angle_deg", [](UnitSystem, const TableDistance&) -> std::string_view { return "deg"; },
                [](const RangeRow& r, UnitSystem, const TableDistance&) {
                  return r.path_angle * 180.0 / std::numbers::pi;
                }},
};

// Litz's spin drift at the row's time, in the unit of windage (not included in it): only with a
// twist (and drag), so a table without one keeps its columns.
const TableColumn kSpinDrift{"spin_drift", [](UnitSystem u, const TableDistance&) { return small_length(u); },
                             [](const RangeRow& r, UnitSystem u, const TableDistance&) {
                               return in_small(r.spin_drift.value_or(std::numeric_limits<double>::quiet_NaN()), u);
                             }};

// The table's column i: kColumns, then kSpinDrift.
const TableColumn& column(std::size_t i) { return i < kColumns.size() ? kColumns[i] : kSpinDrift; }

// f(column) for each column of `c`, in order.
template <class F>
void for_each_column(const TableColumns& c, F&& f) {
  for (std::size_t i : c) f(column(i));
}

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
  TableColumns all(kColumns.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  if (stability_factor(s.problem)) all.push_back(kColumns.size());
  if (list.empty()) return all;
  std::string names;
  for (std::size_t i : all) names += fmt::format("{}{}", names.empty() ? "" : ",", column(i).name);
  return detail::pick_columns<std::size_t>(list, names, [&](std::string_view name) {
    const auto it = std::find_if(all.begin(), all.end(), [&](std::size_t i) { return column(i).name == name; });
    if (it == all.end()) {
      const char* why = name == kSpinDrift.name ? "not in this table (it needs body.twist and drag)" : "unknown column";
      throw InputError(fmt::format("--columns: \"{}\": {}; available: {}", one_line(name), why, names));
    }
    return *it;
  });
}

std::string range_table_csv_header(const Scenario& s, const TableColumns& c, const TableDistance& x_unit, bool units) {
  std::string h;
  for_each_column(c, [&](const TableColumn& col) {
    if (!h.empty()) h += ',';
    h += units ? column_header(col.name, col.unit(s.units, x_unit)) : std::string(col.name);
  });
  return h + '\n';
}

void append_range_table_csv_row(std::string& out, const Scenario& s, const TableColumns& c,
                                const TableDistance& x_unit, const RangeRow& r) {
  bool first = true;
  for_each_column(c, [&](const TableColumn& col) {
    if (!first) out += ',';
    first = false;
    append_number(out, col.value(r, s.units, x_unit), "");
  });
  out += '\n';
}

void append_range_table_json(std::string& out, const Scenario& s, const TableColumns& c, const TableDistance& x_unit,
                             const Summary& sum, const std::vector<RangeRow>& rows) {
  JsonWriter j(out);
  j.begin_object().field("name", s.name).field("units", to_string(s.units)).field("status", to_string(sum.status));
  j.key("columns").begin_object();
  for_each_column(c, [&](const TableColumn& col) { j.field(col.name, col.unit(s.units, x_unit)); });
  j.end_object().key("table").begin_array();
  for (const RangeRow& r : rows) {
    j.begin_object();
    for_each_column(c, [&](const TableColumn& col) { j.field(col.name, col.value(r, s.units, x_unit)); });
    j.end_object();
  }
  j.end_array().end_object();
  out += '\n';
}

}  // namespace traj::io
