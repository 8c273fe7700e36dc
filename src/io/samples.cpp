#include "traj/io/samples.hpp"

#include <cmath>
#include <iterator>
#include <limits>

#include <fmt/format.h>

#include "scenario_detail.hpp"
#include "traj/io/error.hpp"
#include "traj/io/writers.hpp"

namespace traj::io {

using detail::json;

namespace {
void num(std::string& out, double v) {
  if (std::isfinite(v)) {
    fmt::format_to(std::back_inserter(out), "{}", v == 0.0 ? 0.0 : v);
  } else {
    out += "null";
  }
}
constexpr const char* kFields[] = {"range", "drift", "apex", "time_of_flight", "impact_speed", "impact_x", "impact_z"};
}  // namespace

void append_sample_json(std::string& out, const SampleRecord& r, const std::vector<std::string>& paths) {
  JsonWriter j(out, true);  // exact whatever --precision says: --merge reads these back
  j.begin_object().field("sample", r.sample).field("units", r.units);
  for (std::size_t i = 0; i < paths.size() && i < r.values.size(); ++i) j.field(paths[i], r.values[i]);
  j.field("status", r.status);
  if (r.status == "error") {
    j.field("error", r.error);
  } else {
    const double v[] = {r.range, r.drift, r.apex, r.time_of_flight, r.impact_speed, r.impact_x, r.impact_z};
    for (std::size_t i = 0; i < std::size(v); ++i) j.field(kFields[i], v[i]);
  }
  j.end_object();
  out += '\n';
}

std::string sample_csv_header(const std::vector<std::string>& paths) {
  std::string h = "sample";
  for (const std::string& p : paths) h += "," + p;
  for (const char* f : kFields) h += std::string(",") + f;
  return h + ",status,error\n";
}

void append_sample_csv(std::string& out, const SampleRecord& r) {
  fmt::format_to(std::back_inserter(out), "{}", r.sample);
  for (double v : r.values) {
    out += ',';
    if (std::isfinite(v)) num(out, v);
  }
  const bool err = r.status == "error";
  const double v[] = {r.range, r.drift, r.apex, r.time_of_flight, r.impact_speed, r.impact_x, r.impact_z};
  for (double x : v) {
    out += ',';
    if (!err && std::isfinite(x)) num(out, x);
  }
  out += ',';
  out += r.status;
  out += ',';
  if (err) append_csv_field(out, r.error);
  out += '\n';
}

SampleRecord parse_sample_json(std::string_view line, const std::string& where) {
  const json j = detail::parse_document(line, where);
  if (!j.is_object()) throw InputError(fmt::format("{}: expected a sample record object", where));
  SampleRecord r;
  auto field = [&](const char* key) -> const json& {
    auto it = j.find(key);
    if (it == j.end()) throw InputError(fmt::format("{}: {}: required in a sample record", where, key));
    return *it;
  };
  const json& s = field("sample");
  if (!s.is_number_unsigned()) throw InputError(fmt::format("{}: sample: expected a non-negative integer", where));
  r.sample = s.get<std::uint64_t>();
  const json& st = field("status");
  const json& u = field("units");
  if (!st.is_string() || !u.is_string()) throw InputError(fmt::format("{}: status and units must be strings", where));
  r.status = st.get<std::string>();
  r.units = u.get<std::string>();
  if (r.status == "error") return r;
  double* out[] = {&r.range, &r.drift, &r.apex, &r.time_of_flight, &r.impact_speed, &r.impact_x, &r.impact_z};
  for (std::size_t i = 0; i < std::size(kFields); ++i) {
    const json& v = field(kFields[i]);
    if (v.is_null()) {  // absent: no impact (or no apex)
      *out[i] = std::numeric_limits<double>::quiet_NaN();
      continue;
    }
    if (!v.is_number()) throw InputError(fmt::format("{}: {}: expected a number or null", where, kFields[i]));
    *out[i] = v.get<double>();
  }
  return r;
}

}  // namespace traj::io
