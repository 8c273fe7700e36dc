#include "traj/io/columns.hpp"

#include <array>
#include <utility>
#include <variant>

#include "records.hpp"

#include <fmt/format.h>

namespace traj::io {

namespace {

bool always(const Scenario&) { return true; }
bool has_drag(const Scenario& s) { return s.problem.drag.has_value(); }
// With a standard drag function and a bare BC the body may be unknown: Re
// needs its diameter, the body's C_D its form factor (mass and diameter).
const StandardDrag* standard_drag(const Scenario& s) {
  return s.problem.drag ? std::get_if<StandardDrag>(&s.problem.drag->model) : nullptr;
}
bool has_drag_re(const Scenario& s) {
  return has_drag(s) && (!standard_drag(s) || s.problem.body.diameter > 0.0);
}
bool has_drag_cd(const Scenario& s) { return has_drag(s) && (!standard_drag(s) || standard_drag(s)->form_factor > 0.0); }
bool has_spin(const Scenario& s) { return s.problem.spin.has_value(); }
bool has_mass(const Scenario& s) { return s.problem.has_mass_change(); }
bool has_thrust(const Scenario& s) { return s.problem.rocket.has_value(); }

// To add a column: one row here (and its CSV writer in writers.cpp).
const std::array kColumns{
    TrajectoryColumn{"t", "time since launch", Dim::time, [](const Sample& s) { return s.t; }, always, "", true},
    TrajectoryColumn{"x", "downrange position", Dim::length, [](const Sample& s) { return s.x[kPosX]; }, always, "", true},
    TrajectoryColumn{"y", "altitude", Dim::length, [](const Sample& s) { return s.x[kPosY]; }, always, "", true},
    TrajectoryColumn{"z", "cross-range position", Dim::length, [](const Sample& s) { return s.x[kPosZ]; }, always, "",
                     true},
    TrajectoryColumn{"vx", "downrange velocity", Dim::speed, [](const Sample& s) { return s.x[kVelX]; }, always, "",
                     true},
    TrajectoryColumn{"vy", "vertical velocity", Dim::speed, [](const Sample& s) { return s.x[kVelY]; }, always, "", true},
    TrajectoryColumn{"vz", "cross-range velocity", Dim::speed, [](const Sample& s) { return s.x[kVelZ]; }, always, "",
                     true},
    TrajectoryColumn{"speed", "speed", Dim::speed, [](const Sample& s) { return speed_of(s.x); }, always, "",
                     true},
    TrajectoryColumn{"re", "Reynolds number", Dim::none, [](const Sample& s) { return s.diag.reynolds; }, has_drag_re,
                     "drag (with drag.model: body.diameter)", false},
    TrajectoryColumn{"cd", "drag coefficient", Dim::none, [](const Sample& s) { return s.diag.cd; }, has_drag_cd,
                     "drag (with drag.model: body.mass and body.diameter)", false},
    TrajectoryColumn{"mach", "Mach number", Dim::none, [](const Sample& s) { return s.diag.mach; }, has_drag, "drag",
                     false},
    TrajectoryColumn{"spin", "spin rate", Dim::angular_rate, [](const Sample& s) { return s.diag.spin; }, has_spin,
                     "spin", false},
    TrajectoryColumn{"cl", "lift coefficient", Dim::none, [](const Sample& s) { return s.diag.cl; }, has_spin, "spin",
                     false},
    TrajectoryColumn{"mass", "mass", Dim::mass, [](const Sample& s) { return mass(s.x); }, has_mass, "a rocket or mass_rate",
                     false},
    TrajectoryColumn{"thrust", "thrust", Dim::force, [](const Sample& s) { return s.diag.thrust; }, has_thrust,
                     "a rocket", false},
};

static_assert(kColumns.size() <= 32, "io::Columns keeps the selection in a 32-bit mask");

// The trajectory row's field table: one field per column (its value through the column's
// getter), then the scenario's name and the row's event.
using detail::Field;
using detail::FieldValue;
using detail::TrajectoryRow;
template <std::size_t I>
FieldValue column_field(const TrajectoryRow& r) {
  return kColumns[I].value(r.row);
}
template <std::size_t... I>
auto make_fields(std::index_sequence<I...>) {
  return std::array<Field<TrajectoryRow>, sizeof...(I) + 2>{
      Field<TrajectoryRow>{.name = kColumns[I].name, .dim = kColumns[I].dim, .get = column_field<I>}...,
      Field<TrajectoryRow>{.name = "scenario",
                           .get = [](const TrajectoryRow& r) -> FieldValue { return std::string_view(r.s.name); }},
      Field<TrajectoryRow>{.name = "event", .get = [](const TrajectoryRow& r) -> FieldValue {
                             if (r.row.event.empty()) return detail::Omitted{};
                             return std::string_view(r.row.event);
                           }}};
}
const auto kFields = make_fields(std::make_index_sequence<kColumns.size()>{});

}  // namespace

std::span<const Field<TrajectoryRow>> detail::trajectory_fields() { return kFields; }
std::size_t detail::trajectory_scenario_field() { return kColumns.size(); }
std::size_t detail::trajectory_event_field() { return kColumns.size() + 1; }

std::span<const TrajectoryColumn> trajectory_columns() { return kColumns; }

const TrajectoryColumn* find_trajectory_column(std::string_view name) {
  for (const TrajectoryColumn& c : kColumns) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

std::string trajectory_column_names() {
  std::string out;
  for (const TrajectoryColumn& c : kColumns) {
    if (!out.empty()) out += ", ";
    out += c.name;
  }
  return out;
}

std::string column_label(const TrajectoryColumn& c, UnitSystem u) {
  const std::string_view unit = unit_symbol(c.dim, u);
  if (unit.empty()) return std::string(c.name);
  return fmt::format("{} ({})", c.name, unit);
}

std::string column_header(std::string_view name, std::string_view unit) {
  if (unit.empty()) return std::string(name);
  return fmt::format("{}[{}]", name, unit);
}

std::string column_header(std::string_view name, Dim d, UnitSystem u) {
  return column_header(name, d == Dim::none ? std::string_view() : unit_symbol(d, u));
}

}  // namespace traj::io
