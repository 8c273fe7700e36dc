#include "fields.hpp"

#include <fmt/format.h>

namespace traj::io::detail {

namespace {
double printed(double v, Dim dim, UnitSystem u) { return dim == Dim::none ? v : from_si(v, dim, u); }
}  // namespace

void append_csv_value(std::string& out, const FieldValue& v, Dim dim, UnitSystem u, int digits) {
  if (const auto* d = std::get_if<double>(&v)) {
    append_number(out, printed(*d, dim, u), "", digits);
  } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
    const fmt::format_int text(*i);
    out.append(text.data(), text.size());
  } else if (const auto* n = std::get_if<std::uint64_t>(&v)) {
    const fmt::format_int text(*n);
    out.append(text.data(), text.size());
  } else if (const auto* t = std::get_if<std::string_view>(&v)) {
    append_csv_field(out, *t);
  } else if (const auto* b = std::get_if<bool>(&v)) {
    out += *b ? "true" : "false";
  }  // Omitted, null: an empty field
}

void write_json_value(JsonWriter& j, const FieldValue& v, Dim dim, UnitSystem u) {
  if (const auto* d = std::get_if<double>(&v)) {
    j.value(printed(*d, dim, u));
  } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
    j.value(*i);
  } else if (const auto* n = std::get_if<std::uint64_t>(&v)) {
    j.value(*n);
  } else if (const auto* t = std::get_if<std::string_view>(&v)) {
    j.value(*t);
  } else if (const auto* b = std::get_if<bool>(&v)) {
    j.value(*b);
  } else {
    j.value(nullptr);
  }
}

}  // namespace traj::io::detail
