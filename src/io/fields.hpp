#pragma once
// Output records as data. Every record traj prints (a summary, a trajectory
// row, a range-table row, a Monte Carlo sample and the statistics, an aim
// answer, a terminal velocity) is one table of fields {name, dimension,
// getter} over the record's type, and one CSV emitter and one JSON emitter
// print any table: the CSV and the JSON of a record hold the same fields,
// in the same order, and a new field is one row.
//
//   constexpr Field<Terminal> kTerminal[] = {
//       {.name = "terminal_velocity", .dim = Dim::speed, .get = [](const Terminal& t) -> FieldValue { return t.v; }},
//       ...};
//   append_json_record(out, std::span(kTerminal), record, units);
//
// A group (apex, impact, burnout) is a JSON object; in CSV its fields are
// flattened under the group's name ("impact" "x": "impact_x"). A list
// (a summary's events, a rocket's stages) is JSON only: a CSV has one header
// for every row, and a list has no fixed number of columns.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "traj/io/columns.hpp"
#include "traj/io/units.hpp"
#include "traj/io/writers.hpp"

namespace traj::io::detail {

// The field does not apply to this record: left out of the JSON, an empty CSV field.
struct Omitted {};
// A field's value in one record. A number (double) is SI when the field has a
// dimension; null (nullptr, or a non-finite number) is JSON null and an empty CSV field.
// For a group, `true` says it is there (nullptr: null, Omitted: left out).
using FieldValue = std::variant<Omitted, std::nullptr_t, double, std::int64_t, std::uint64_t, std::string_view, bool>;

inline FieldValue or_null(const std::optional<double>& v) { return v ? FieldValue(*v) : FieldValue(nullptr); }
inline FieldValue or_omitted(const std::optional<double>& v) { return v ? FieldValue(*v) : FieldValue(Omitted{}); }
inline FieldValue integer(long v) { return static_cast<std::int64_t>(v); }

template <class R>
struct Field {
  std::string_view name = {};  // the JSON key; in CSV after its groups' names: "impact_x"
  Dim dim = Dim::none;       // of a number: the getter gives SI, printed in the record's unit system
  FieldValue (*get)(const R&) = nullptr;
  // Instead of `dim`: the getter gives the number in this unit already ("deg", "MOA", "mph"),
  // for --header-units and the range table's "columns" object.
  std::string_view unit = {};
  std::string_view (*unit_of)(const R&) = nullptr;  // the same, when the unit depends on the record
  std::string_view (*unit_in)(UnitSystem) = nullptr;  // the same, when it depends on the unit system only ("in" or "cm")
  std::span<const Field> group = {};  // a group: these fields, when `get` gives true
  // A list (JSON only): writes the array's value; left out when `get` (if any) gives Omitted.
  void (*list)(JsonWriter&, const R&) = nullptr;
  // Several numbers, as many as the record has (a Monte Carlo sample's drawn values, a sweep
  // point's varied values): `count` of them, each named by its own key, in the record's units.
  std::size_t (*count)(const R&) = nullptr;
  std::string_view (*key_at)(const R&, std::size_t) = nullptr;
  double (*number_at)(const R&, std::size_t) = nullptr;
};

// The unit a field's numbers are printed in ("" for none). `r` gives the
// record-dependent units (unit_of); without it those are "".
template <class R>
std::string_view field_unit(const Field<R>& f, UnitSystem u, const R* r) {
  if (f.unit_in) return f.unit_in(u);
  if (f.unit_of) return r ? f.unit_of(*r) : std::string_view();
  if (!f.unit.empty()) return f.unit;
  return f.dim == Dim::none ? std::string_view() : unit_symbol(f.dim, u);
}

// One value: CSV (number formatted by append_number, text by append_csv_field) or JSON.
// `digits` as append_number's (-1: --precision; 0: shortest round-trip, for records read back).
void append_csv_value(std::string& out, const FieldValue& v, Dim dim, UnitSystem u, int digits = -1);
void write_json_value(JsonWriter& j, const FieldValue& v, Dim dim, UnitSystem u);

// The CSV header names of fields, comma-separated, after `prefix` ("impact_");
// with `units` each with its unit ("x[m]"). Lists have no column; the
// record-dependent names (`count`) and units (`unit_of`) need `r`.
template <class R>
void append_csv_names(std::string& out, std::span<const Field<R>> t, std::optional<UnitSystem> units,
                      const R* r = nullptr, const std::string& prefix = {});
template <class R>
void append_csv_name(std::string& out, const Field<R>& f, std::optional<UnitSystem> units, const R* r,
                     const std::string& prefix) {
  if (f.list) return;
  if (f.count) {
    for (std::size_t i = 0; r && i < f.count(*r); ++i) {
      if (!out.empty() && out.back() != '\n') out += ',';
      out += f.key_at(*r, i);
    }
    return;
  }
  if (!f.group.empty()) {
    append_csv_names(out, f.group, units, r, prefix + std::string(f.name) + "_");
    return;
  }
  if (!out.empty() && out.back() != '\n') out += ',';
  const std::string name = prefix + std::string(f.name);
  out += units ? column_header(name, field_unit(f, *units, r)) : name;
}
template <class R>
void append_csv_names(std::string& out, std::span<const Field<R>> t, std::optional<UnitSystem> units, const R* r,
                      const std::string& prefix) {
  for (const Field<R>& f : t) append_csv_name(out, f, units, r, prefix);
}

// The record's CSV fields, comma-separated (no newline); a group that is not
// there gives empty fields.
template <class R>
void append_csv_fields(std::string& out, std::span<const Field<R>> t, const R& r, UnitSystem u, int digits,
                       bool& first, bool present = true);
template <class R>
void append_csv_field_of(std::string& out, const Field<R>& f, const R& r, UnitSystem u, int digits, bool& first,
                         bool present) {
  if (f.list) return;
  if (f.count) {
    for (std::size_t i = 0; i < f.count(r); ++i) {
      if (!first) out += ',';
      first = false;
      append_csv_value(out, f.number_at(r, i), Dim::none, u, digits);
    }
    return;
  }
  if (!f.group.empty()) {
    bool there = false;
    if (present) {
      const FieldValue v = f.get(r);
      there = std::holds_alternative<bool>(v) && std::get<bool>(v);
    }
    append_csv_fields(out, f.group, r, u, digits, first, there);
    return;
  }
  if (!first) out += ',';
  first = false;
  if (present) append_csv_value(out, f.get(r), f.dim, u, digits);
}
template <class R>
void append_csv_fields(std::string& out, std::span<const Field<R>> t, const R& r, UnitSystem u, int digits,
                       bool& first, bool present) {
  for (const Field<R>& f : t) append_csv_field_of(out, f, r, u, digits, first, present);
}

// One CSV row, newline-terminated.
template <class R>
void append_csv_row(std::string& out, std::span<const Field<R>> t, const R& r, UnitSystem u, int digits = -1) {
  bool first = true;
  append_csv_fields(out, t, r, u, digits, first);
  out += '\n';
}

// The record's fields into the object `j` has open.
template <class R>
void write_json_fields(JsonWriter& j, std::span<const Field<R>> t, const R& r, UnitSystem u);
template <class R>
void write_json_field(JsonWriter& j, const Field<R>& f, const R& r, UnitSystem u) {
  if (f.count) {
    for (std::size_t i = 0; i < f.count(r); ++i) j.field(f.key_at(r, i), f.number_at(r, i));
    return;
  }
  if (f.list) {
    if (f.get && std::holds_alternative<Omitted>(f.get(r))) return;  // a list that does not apply
    j.key(f.name);
    f.list(j, r);
    return;
  }
  const FieldValue v = f.get(r);
  if (std::holds_alternative<Omitted>(v)) return;
  j.key(f.name);
  if (!f.group.empty() && std::holds_alternative<bool>(v)) {
    j.begin_object();
    write_json_fields(j, f.group, r, u);
    j.end_object();
    return;
  }
  write_json_value(j, v, f.dim, u);
}
template <class R>
void write_json_fields(JsonWriter& j, std::span<const Field<R>> t, const R& r, UnitSystem u) {
  for (const Field<R>& f : t) write_json_field(j, f, r, u);
}

// {fields}: one object.
template <class R>
void write_json_object(JsonWriter& j, std::span<const Field<R>> t, const R& r, UnitSystem u) {
  j.begin_object();
  write_json_fields(j, t, r, u);
  j.end_object();
}

// The same for the fields `picked` of a table (--columns: indices into `t`, in the output's order).
template <class R>
void append_csv_names(std::string& out, std::span<const Field<R>> t, std::span<const std::size_t> picked,
                      std::optional<UnitSystem> units, const R* r = nullptr) {
  for (std::size_t i : picked) append_csv_name(out, t[i], units, r, {});
}
template <class R>
void append_csv_row(std::string& out, std::span<const Field<R>> t, std::span<const std::size_t> picked, const R& r,
                    UnitSystem u, int digits = -1) {
  bool first = true;
  for (std::size_t i : picked) append_csv_field_of(out, t[i], r, u, digits, first, true);
  out += '\n';
}
template <class R>
void write_json_object(JsonWriter& j, std::span<const Field<R>> t, std::span<const std::size_t> picked, const R& r,
                       UnitSystem u) {
  j.begin_object();
  for (std::size_t i : picked) write_json_field(j, t[i], r, u);
  j.end_object();
}

}  // namespace traj::io::detail
